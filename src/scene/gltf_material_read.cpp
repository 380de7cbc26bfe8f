#include "scene/gltf_material_read.h"

#include "phongrast/error.h"
#include "scene/gltf_material.h"
#include "scene/text_reader.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace phongrast {

Material readGltfMaterial(const tinygltf::Material& m, int index, const std::string& path, LoadWarnings& warnings)
{
    const std::string where = "materials[" + std::to_string(index) + "]";
    const auto bad = [&](const std::string& what) {
        throw Error(path + ": material " + std::to_string(index) + ": " + what);
    };
    const auto warn = [&](const std::string& place, const std::string& feature, const std::string& message) {
        warnings.add(path, place, feature, message);
    };
    // Factors: finite numbers; colours also >= 0.
    const auto number = [&](const tinygltf::Value& v, const char* what, double fallback) {
        if (!v.IsNumber()) return fallback;
        const double d = v.GetNumberAsDouble();
        if (!std::isfinite(d) || d < 0) bad(std::string(what) + " must be finite and >= 0");
        return std::min(d, 1e30); // then a float (a double beyond float range would not convert)
    };
    const auto colour = [&](const std::vector<double>& v, glm::vec3 fallback) {
        if (v.size() >= 3) fallback = glm::vec3(toFloatOrNaN(v[0]), toFloatOrNaN(v[1]), toFloatOrNaN(v[2]));
        if (!std::isfinite(fallback.x + fallback.y + fallback.z) || glm::any(glm::lessThan(fallback, glm::vec3(0.0f))))
            bad("colour factors must be finite and >= 0");
        return fallback;
    };
    const auto valueColour = [&](const tinygltf::Value& v, glm::vec3 fallback) {
        std::vector<double> c;
        if (v.IsArray())
            for (std::size_t i = 0; i < v.ArrayLen() && i < 3; ++i)
                c.push_back(v.Get(int(i)).IsNumber() ? v.Get(int(i)).GetNumberAsDouble() : -1.0);
        return colour(c, fallback);
    };
    const auto texture = [&](int textureIndex, const std::string& name) {
        if (textureIndex >= 0)
            warn(where + "." + name, "texture", "textures are not supported; the material's factors alone are used");
    };
    const glm::vec3 emissive = colour(m.emissiveFactor, glm::vec3(0.0f));
    float strength = 1.0f;
    Material out;
    for (const auto& [name, value] : m.extensions) {
        if (name == "KHR_materials_emissive_strength")
            strength = float(number(value.Get("emissiveStrength"), "emissiveStrength", 1.0));
        else if (name != "KHR_materials_pbrSpecularGlossiness")
            warn(where + ".extensions", printable(name, 80), "material extension not supported, ignored");
    }
    if (const auto sg = m.extensions.find("KHR_materials_pbrSpecularGlossiness"); sg != m.extensions.end()) {
        const tinygltf::Value& v = sg->second;
        GltfSpecularGlossiness g;
        g.diffuse = valueColour(v.Get("diffuseFactor"), glm::vec3(1.0f));
        g.specular = valueColour(v.Get("specularFactor"), glm::vec3(1.0f));
        g.glossiness = float(number(v.Get("glossinessFactor"), "glossinessFactor", 1.0));
        g.emissive = emissive;
        g.emissiveStrength = strength;
        for (const char* t : {"diffuseTexture", "specularGlossinessTexture"})
            if (v.Has(t)) texture(0, std::string("extensions.KHR_materials_pbrSpecularGlossiness.") + t);
        out = phongOf(g);
    } else {
        const tinygltf::PbrMetallicRoughness& pbr = m.pbrMetallicRoughness;
        GltfMetallicRoughness g;
        g.baseColor = colour(pbr.baseColorFactor, glm::vec3(1.0f));
        if (!std::isfinite(pbr.metallicFactor) || !std::isfinite(pbr.roughnessFactor))
            bad("metallicFactor and roughnessFactor must be finite");
        g.metallic = float(std::clamp(pbr.metallicFactor, 0.0, 1.0));
        g.roughness = float(std::clamp(pbr.roughnessFactor, 0.0, 1.0));
        g.emissive = emissive;
        g.emissiveStrength = strength;
        texture(pbr.baseColorTexture.index, "pbrMetallicRoughness.baseColorTexture");
        texture(pbr.metallicRoughnessTexture.index, "pbrMetallicRoughness.metallicRoughnessTexture");
        out = phongOf(g);
    }
    if (!std::isfinite(out.ke.x + out.ke.y + out.ke.z)) bad("emissive colour is not finite in single precision");
    texture(m.normalTexture.index, "normalTexture");
    texture(m.occlusionTexture.index, "occlusionTexture");
    texture(m.emissiveTexture.index, "emissiveTexture");
    if (!m.alphaMode.empty() && m.alphaMode != "OPAQUE")
        warn(where + ".alphaMode", "transparency (alphaMode " + printable(m.alphaMode) + ")", "not supported, drawn opaque");
    return out;
}

} // namespace phongrast

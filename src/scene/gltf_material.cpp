#include "scene/gltf_material.h"

#include <algorithm>
#include <cmath>

namespace phongrast {
namespace {

constexpr float kMaxExponent = 4096.0f;

// F0 and roughness to (ks, n), the rule of the header.
void specular(const glm::vec3& f0, float roughness, Material& out)
{
    out.n = exponentOfRoughness(roughness);
    out.ks = glm::min(f0 * ((out.n + 2.0f) / 2.0f), glm::vec3(1.0f));
}

} // namespace

float exponentOfRoughness(float roughness)
{
    const double r = std::clamp(double(roughness), 0.0, 1.0);
    const double alpha = r * r;
    if (alpha * alpha < 1e-12) return kMaxExponent;
    const double n = (2.0 / (alpha * alpha) - 2.0) / 4.0;
    return float(std::clamp(n, 1.0, double(kMaxExponent)));
}

Material phongOf(const GltfMetallicRoughness& m)
{
    Material out;
    const float metallic = std::clamp(m.metallic, 0.0f, 1.0f);
    out.kd = m.baseColor * (1.0f - metallic);
    out.ka = 0.1f * m.baseColor;
    specular(glm::mix(glm::vec3(0.04f), m.baseColor, metallic), m.roughness, out);
    out.ke = m.emissive * m.emissiveStrength;
    return out;
}

Material phongOf(const GltfSpecularGlossiness& m)
{
    Material out;
    out.kd = m.diffuse;
    out.ka = 0.1f * m.diffuse;
    specular(m.specular, 1.0f - m.glossiness, out);
    out.ke = m.emissive * m.emissiveStrength;
    return out;
}

} // namespace phongrast

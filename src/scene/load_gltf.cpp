// glTF 2.0 (.gltf with external or embedded buffers, .glb) through tinygltf.
//
// What is read: the default scene (or scene 0, or, with no scenes at all,
// every root node) walked through its node hierarchy (strict trees, as glTF
// requires: a node reached twice is an error); each triangle primitive
// (list, strip or fan; indexed or not) becomes one Mesh with the node's world
// matrix (T * R * S, or "matrix") as Mesh.model. POSITION and NORMAL must be
// float VEC3 (the core glTF rule); indices are unsigned byte/short/int.
// Points and lines are skipped. Textures are not decoded: a material that
// has one gets a warning naming it, as do skins (drawn in their bind pose),
// morph targets (drawn without) and extensions the file uses that are not
// read here. extensionsRequired is checked before anything else, so a file
// that needs one we lack (Draco, mesh quantization, ...) is refused by its
// name rather than by the accessor errors it would cause.
//
// Cameras: the nodes with a camera, in the order of the hierarchy walk;
// LoadOptions::gltfCamera picks one (the first by default) for the scene
// (gltf_camera.h maps it).
//
// Errors read "file: what", naming the glTF object (mesh, primitive,
// accessor, node); tinygltf's own parse errors are passed on.
//
// Material mapping (gltf_material.h, docs/SCENE_FORMAT.md): metallic-
// roughness or KHR_materials_pbrSpecularGlossiness to kd, ks, n, ka;
// ke = emissiveFactor times KHR_materials_emissive_strength; a primitive
// without a material gets the quick-look material. COLOR_0 (VEC3 or VEC4,
// float or normalised unsigned byte/short, alpha ignored) times the mapped
// kd becomes Mesh::colors (each vertex's kd = ka).
//
// A NORMAL of zero length is repaired (normal_repair.h) with a warning.
//
// Every accessor is checked against its buffer view and buffer before it is
// read, so a corrupt file is an Error, never an out-of-bounds read.
//
// Instancing: nodes may share a mesh, and each node's instance becomes a Mesh
// of its own (a Mesh owns its arrays). So that a small file cannot multiply
// one mesh into more than the scene's budget, every instance is counted from
// the accessors' counts (checked, not read) before any geometry is copied;
// each glTF mesh is then read once and copied per instance.
//
// Files: tinygltf is given no base directory, so its file callbacks see each
// buffer and image URI as the file wrote it (percent-decoded) and
// LoadContext resolves it against this file's name, applying the path rules
// (tinygltf would also have looked in the working directory). A refused path
// or a file beyond the budget fails the load even for an image, whose
// absence tinygltf otherwise only warns about.
#include "phongrast/error.h"
#include "phongrast/load_scene.h"
#include "scene/gltf_camera.h"
#include "scene/gltf_material_read.h"
#include "scene/load_context.h"
#include "scene/normal_repair.h"
#include "scene/quick_look.h"
#include "scene/text_reader.h"

#include <tiny_gltf.h>

#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

namespace phongrast {
namespace {

// Images are not used; skipping them avoids decoding textures (and failing on
// ones stb_image cannot read).
bool ignoreImage(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*)
{
    return true;
}

// Extensions this loader reads, or whose absence changes nothing it draws
// (texture transforms, when textures are not drawn): a file may require
// these. Any other required extension refuses the file.
bool isSupportedExtension(const std::string& name)
{
    return name == "KHR_materials_emissive_strength" || name == "KHR_materials_pbrSpecularGlossiness" ||
           name == "KHR_texture_transform";
}

class GltfReader {
public:
    GltfReader(std::string_view bytes, const std::string& path, LoadContext& context)
        : bytes_(bytes), path_(path), context_(context)
    {
    }
    ~GltfReader() { context_.budget().release(heldBytes_); }
    GltfReader(const GltfReader&) = delete;
    GltfReader& operator=(const GltfReader&) = delete;

    std::vector<Mesh> read()
    {
        load();
        warnUnsupported();
        std::vector<CameraNode> cameras;
        const std::vector<Instance> instances = visitScene(rootNodes(), cameras);
        requireBudget(instances);
        makeMeshes(instances);
        if (meshes_.empty()) throw Error(path_ + ": no triangle primitives in the scene");
        pickCamera(cameras);
        return std::move(meshes_);
    }

private:
    [[noreturn]] void fail(const std::string& what) const { throw Error(path_ + ": " + what); }

    // tinygltf turns JSON values (extras, extensions) into its own values by
    // recursion, so deeply nested JSON overflows the stack; glTF itself needs
    // a handful of levels.
    static constexpr std::size_t kMaxJsonDepth = 64;

    void load()
    {
        if (bytes_.size() > UINT32_MAX) fail("file is larger than the 4 GiB tinygltf can read");
        const bool binary = lowerExtension(path_) == ".glb";
        checkJsonDepth(bytes_, binary);
        checkVersion(binary);
        checkRequiredExtensions(binary);
        tinygltf::TinyGLTF loader;
        loader.SetImageLoader(ignoreImage, nullptr);
        loader.SetFsCallbacks(fileSystem());
        std::string err, warn;
        const bool ok = binary ? loader.LoadBinaryFromMemory(&model_, &err, &warn,
                                                             reinterpret_cast<const unsigned char*>(bytes_.data()),
                                                             unsigned(bytes_.size()), "")
                               : loader.LoadASCIIFromString(&model_, &err, &warn, bytes_.data(), unsigned(bytes_.size()),
                                                            "");
        if (!refusal_.empty()) throw Error(refusal_);
        if (!ok || !err.empty()) {
            while (!err.empty() && (err.back() == '\n' || err.back() == ' ')) err.pop_back();
            fail("cannot load glTF: " + (err.empty() ? std::string("unknown error") : err));
        }
    }

    // The JSON of a .gltf is the whole file; that of a .glb its first chunk
    // (12-byte header, then chunk length and type). A malformed .glb header
    // is left to tinygltf to report.
    // The JSON text and its offset in the file; empty for a .glb whose
    // header tinygltf will report.
    static std::pair<std::string_view, std::size_t> jsonOf(std::string_view bytes, bool binary)
    {
        if (!binary) return {bytes, 0};
        if (bytes.size() < 20 || bytes.substr(0, 4) != "glTF") return {{}, 0};
        std::uint32_t length;
        std::memcpy(&length, bytes.data() + 12, 4); // little-endian, as glTF requires
        const std::size_t base = 20;
        return {bytes.substr(base, std::min<std::size_t>(length, bytes.size() - base)), base};
    }

    void checkJsonDepth(std::string_view bytes, bool binary) const
    {
        const auto [json, base] = jsonOf(bytes, binary);
        if (const std::size_t at = jsonNestingBeyond(json, kMaxJsonDepth); at != std::string_view::npos)
            throwByteError(path_, base + at, "JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    }

    // glTF 1.0 files (which tinygltf half reads, to "no triangle
    // primitives" or "Invalid glTF binary") are refused as what they are.
    void checkVersion(bool binary) const
    {
        if (binary && bytes_.size() >= 8 && bytes_.substr(0, 4) == "glTF") {
            std::uint32_t version;
            std::memcpy(&version, bytes_.data() + 4, 4);
            if (version != 2) fail("binary glTF version " + std::to_string(version) + " is not supported (only glTF 2.0)");
        }
        const auto json = nlohmann::json::parse(jsonOf(bytes_, binary).first, nullptr, false);
        if (json.is_discarded() || !json.is_object()) return;
        const auto asset = json.find("asset");
        if (asset == json.end() || !asset->is_object()) return;
        const auto version = asset->find("version");
        if (version != asset->end() && version->is_string() && version->get<std::string>().substr(0, 2) != "2.")
            fail("glTF version " + printable(version->get<std::string>()) + " is not supported (only glTF 2.0)");
    }

    // "requires KHR_draco_mesh_compression, which is not supported", before
    // tinygltf parses (and complains about the accessors such an extension
    // leaves without data). JSON that does not parse is left to tinygltf.
    void checkRequiredExtensions(bool binary) const
    {
        const auto json = nlohmann::json::parse(jsonOf(bytes_, binary).first, nullptr, false);
        if (json.is_discarded() || !json.is_object()) return;
        const auto required = json.find("extensionsRequired");
        if (required == json.end() || !required->is_array()) return;
        for (const auto& e : *required)
            if (e.is_string() && !isSupportedExtension(e.get<std::string>()))
                fail("requires " + printable(e.get<std::string>(), 80) + ", which is not supported");
    }

    void warn(const std::string& where, const std::string& feature, const std::string& message) const
    {
        context_.warnings().add(path_, where, feature, message);
    }

    // What the file uses that is not drawn: extensions, skins, animations.
    void warnUnsupported() const
    {
        for (const std::string& e : model_.extensionsUsed)
            if (!isSupportedExtension(e) && e != "KHR_lights_punctual")
                warn("extensionsUsed", printable(e, 80), "extension not supported, ignored");
        if (std::find(model_.extensionsUsed.begin(), model_.extensionsUsed.end(), "KHR_lights_punctual") !=
            model_.extensionsUsed.end())
            warn("extensionsUsed", "KHR_lights_punctual", "the file's lights are not used (the quick-look lighting applies)");
        if (!model_.skins.empty()) warn("skins", "skin", "not supported; meshes drawn in their bind pose");
        if (!model_.animations.empty()) warn("animations", "animation", "not supported; the scene is drawn unanimated");
    }

    // Buffers and images through LoadContext (see the top of the file).
    // Existence is left to the read, so FileExists says yes to everything.
    tinygltf::FsCallbacks fileSystem()
    {
        tinygltf::FsCallbacks fs{};
        fs.FileExists = [](const std::string&, void*) { return true; };
        fs.ExpandFilePath = [](const std::string& path, void*) { return path; };
        fs.ReadWholeFile = [](std::vector<unsigned char>* out, std::string* err, const std::string& uri, void* self) {
            return static_cast<GltfReader*>(self)->readFile(*out, err, uri);
        };
        fs.WriteWholeFile = [](std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
            if (err) *err += "the glTF loader does not write files";
            return false;
        };
        fs.user_data = this;
        return fs;
    }

    bool readFile(std::vector<unsigned char>& out, std::string* err, const std::string& uri)
    {
        const std::string what = "buffer or image uri";
        std::string path;
        try {
            path = context_.resolvePath(path_, uri, what);
        } catch (const Error& e) {
            if (refusal_.empty()) refusal_ = e.what();
            if (err) *err += e.what();
            return false;
        }
        try {
            const std::string bytes = context_.readResolved(path, [&](std::uint64_t size) {
                if (context_.budget().fits({}, size)) return;
                try {
                    context_.budget().require(path, {}, size);
                } catch (const Error& e) {
                    if (refusal_.empty()) refusal_ = path_ + ": " + what + ": " + e.what();
                    throw;
                }
            });
            context_.budget().hold(bytes.size());
            heldBytes_ += bytes.size();
            out.assign(bytes.begin(), bytes.end());
            return true;
        } catch (const Error& e) {
            if (err) *err += e.what();
            return false;
        }
    }

    std::vector<int> rootNodes() const
    {
        if (!model_.scenes.empty()) {
            int s = model_.defaultScene >= 0 ? model_.defaultScene : 0;
            if (std::size_t(s) >= model_.scenes.size()) fail("default scene " + std::to_string(s) + " does not exist");
            return model_.scenes[std::size_t(s)].nodes;
        }
        // No scenes: draw every node that is nobody's child.
        std::vector<bool> isChild(model_.nodes.size(), false);
        for (const tinygltf::Node& n : model_.nodes)
            for (int c : n.children)
                if (c >= 0 && std::size_t(c) < isChild.size()) isChild[std::size_t(c)] = true;
        std::vector<int> roots;
        for (std::size_t i = 0; i < isChild.size(); ++i)
            if (!isChild[i]) roots.push_back(int(i));
        return roots;
    }

    // A node's number as a float (checked in double: see toFloatOrNaN).
    float nodeFloat(const std::vector<double>& values, std::size_t i, const std::string& what) const
    {
        const float v = toFloatOrNaN(values[i]);
        if (!std::isfinite(v)) fail(what + " is not finite in single precision");
        return v;
    }

    glm::mat4 localMatrix(const tinygltf::Node& node, int index) const
    {
        const std::string where = "node " + std::to_string(index) + ": ";
        if (!node.matrix.empty()) {
            if (node.matrix.size() != 16) fail(where + "matrix needs 16 numbers");
            glm::mat4 m;
            for (std::size_t i = 0; i < 16; ++i) glm::value_ptr(m)[i] = nodeFloat(node.matrix, i, where + "matrix"); // column-major
            return m;
        }
        glm::mat4 m(1.0f);
        if (!node.translation.empty()) {
            if (node.translation.size() != 3) fail(where + "translation needs 3 numbers");
            const auto t = [&](std::size_t i) { return nodeFloat(node.translation, i, where + "translation"); };
            m[3] = glm::vec4(t(0), t(1), t(2), 1.0f);
        }
        if (!node.rotation.empty()) {
            if (node.rotation.size() != 4) fail(where + "rotation needs 4 numbers (a quaternion x, y, z, w)");
            const auto r = [&](std::size_t i) { return nodeFloat(node.rotation, i, where + "rotation"); };
            const glm::quat q(r(3), r(0), r(1), r(2));
            const float len = glm::length(q);
            if (!(len > 0.0f) || !std::isfinite(len)) fail(where + "rotation quaternion is zero or not finite");
            m = m * glm::mat4_cast(q / len);
        }
        if (!node.scale.empty()) {
            if (node.scale.size() != 3) fail(where + "scale needs 3 numbers");
            const auto c = [&](std::size_t i) { return nodeFloat(node.scale, i, where + "scale"); };
            m = m * glm::mat4(glm::vec4(c(0), 0, 0, 0), glm::vec4(0, c(1), 0, 0), glm::vec4(0, 0, c(2), 0),
                              glm::vec4(0, 0, 0, 1));
        }
        for (int i = 0; i < 16; ++i)
            if (!std::isfinite(glm::value_ptr(m)[i])) fail(where + "transform is not finite");
        return m;
    }

    // A node's mesh and world matrix.
    struct Instance {
        int mesh;
        glm::mat4 world;
    };

    // A node's camera and world matrix.
    struct CameraNode {
        int node, camera;
        glm::mat4 world;
    };

    // Walks the hierarchy with an explicit stack (a chain of 100k nodes would
    // overflow the call stack), listing the nodes with a mesh in depth-first,
    // child-list order. glTF nodes form disjoint strict trees: a node
    // reached a second time has two parents or is its own ancestor, and
    // walking such a graph could take exponential time (each node listing
    // the next one twice), so it is an error.
    std::vector<Instance> visitScene(const std::vector<int>& roots, std::vector<CameraNode>& cameras) const
    {
        std::vector<Instance> instances;
        std::vector<bool> reached(model_.nodes.size(), false);
        std::vector<std::pair<int, glm::mat4>> stack;
        const auto push = [&](int index, const glm::mat4& parent, const std::string& via) {
            if (index < 0 || std::size_t(index) >= model_.nodes.size())
                fail("node " + std::to_string(index) + " does not exist");
            if (reached[std::size_t(index)])
                fail("node " + std::to_string(index) + " is reached a second time " + via +
                     " (cyclic hierarchy, or a node with two parents)");
            reached[std::size_t(index)] = true;
            stack.emplace_back(index, parent);
        };
        // Reversed, so that meshes come out in depth-first, child-list order.
        for (auto r = roots.rbegin(); r != roots.rend(); ++r) push(*r, glm::mat4(1.0f), "as a scene root");
        while (!stack.empty()) {
            const auto [index, parent] = stack.back();
            stack.pop_back();
            const tinygltf::Node& node = model_.nodes[std::size_t(index)];
            const glm::mat4 world = parent * localMatrix(node, index);
            if (node.mesh >= 0) {
                if (std::size_t(node.mesh) >= model_.meshes.size())
                    fail("node " + std::to_string(index) + " uses mesh " + std::to_string(node.mesh) +
                         ", which does not exist");
                instances.push_back({node.mesh, world});
            }
            if (node.camera >= 0) cameras.push_back({index, node.camera, world});
            for (auto c = node.children.rbegin(); c != node.children.rend(); ++c)
                push(*c, world, "as a child of node " + std::to_string(index));
        }
        return instances;
    }

    // ---- accessors ------------------------------------------------------

    struct View {
        const unsigned char* data = nullptr;
        std::size_t stride = 0, count = 0;
    };

    // Checks that every element of accessor a lies inside its buffer view and
    // buffer, and that it has the expected type.
    View accessorView(int a, int type, const std::string& what) const
    {
        if (a < 0 || std::size_t(a) >= model_.accessors.size()) fail(what + ": accessor " + std::to_string(a) + " does not exist");
        const tinygltf::Accessor& acc = model_.accessors[std::size_t(a)];
        const std::string where = what + " (accessor " + std::to_string(a) + ")";
        if (acc.type != type) fail(where + ": wrong accessor type " + std::to_string(acc.type));
        if (acc.sparse.isSparse) fail(where + ": sparse accessors are not supported");
        if (acc.bufferView < 0 || std::size_t(acc.bufferView) >= model_.bufferViews.size())
            fail(where + ": has no valid bufferView");
        const tinygltf::BufferView& bv = model_.bufferViews[std::size_t(acc.bufferView)];
        if (bv.buffer < 0 || std::size_t(bv.buffer) >= model_.buffers.size())
            fail(where + ": buffer view " + std::to_string(acc.bufferView) + " has no valid buffer");
        const std::vector<unsigned char>& buffer = model_.buffers[std::size_t(bv.buffer)].data;
        const int componentSize = tinygltf::GetComponentSizeInBytes(std::uint32_t(acc.componentType));
        const int components = tinygltf::GetNumComponentsInType(std::uint32_t(acc.type));
        if (componentSize <= 0 || components <= 0) fail(where + ": bad component type " + std::to_string(acc.componentType));
        const std::size_t elementSize = std::size_t(componentSize) * std::size_t(components);
        const std::size_t stride = bv.byteStride == 0 ? elementSize : bv.byteStride;
        // glTF limits byteStride to 4 .. 252; the bound also keeps the size
        // arithmetic below from overflowing.
        if (stride < elementSize || stride > 252)
            fail(where + ": byteStride " + std::to_string(stride) + " is outside " + std::to_string(elementSize) + " .. 252");
        if (acc.count > kMaxLoadedVertices * 3) fail(where + ": count " + std::to_string(acc.count) + " is beyond the limit");
        if (bv.byteOffset > buffer.size() || bv.byteLength > buffer.size() - bv.byteOffset)
            fail(where + ": buffer view " + std::to_string(acc.bufferView) + " (bytes " + std::to_string(bv.byteOffset) +
                 " + " + std::to_string(bv.byteLength) + ") lies outside its buffer of " + std::to_string(buffer.size()) +
                 " bytes");
        if (acc.byteOffset > bv.byteLength)
            fail(where + ": byteOffset " + std::to_string(acc.byteOffset) + " lies outside buffer view " +
                 std::to_string(acc.bufferView) + " of " + std::to_string(bv.byteLength) + " bytes");
        if (acc.count > 0) {
            // No overflow: count, stride and the offset are bounded above.
            const std::size_t last = acc.byteOffset + (acc.count - 1) * stride + elementSize;
            if (last > bv.byteLength)
                fail(where + ": " + std::to_string(acc.count) + " elements from byte " + std::to_string(acc.byteOffset) +
                     " need " + std::to_string(last) + " bytes, buffer view " + std::to_string(acc.bufferView) + " has " +
                     std::to_string(bv.byteLength));
        }
        return {buffer.data() + bv.byteOffset + acc.byteOffset, stride, acc.count};
    }

    std::vector<glm::vec3> readVec3(int a, const std::string& what) const
    {
        const View v = accessorView(a, TINYGLTF_TYPE_VEC3, what);
        if (model_.accessors[std::size_t(a)].componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
            fail(what + " (accessor " + std::to_string(a) + "): components must be float");
        std::vector<glm::vec3> out(v.count);
        for (std::size_t i = 0; i < v.count; ++i) {
            std::memcpy(&out[i], v.data + i * v.stride, sizeof(glm::vec3));
            if (!std::isfinite(out[i].x) || !std::isfinite(out[i].y) || !std::isfinite(out[i].z))
                fail(what + " (accessor " + std::to_string(a) + "): element " + std::to_string(i) + " is not finite");
        }
        return out;
    }

    // COLOR_0: VEC3 or VEC4 (alpha ignored) of float, or of unsigned byte or
    // short normalised (divided by 255 or 65535), as glTF 3.7.2.1 allows.
    std::vector<glm::vec3> readColors(int a, const std::string& what) const
    {
        if (a < 0 || std::size_t(a) >= model_.accessors.size()) fail(what + ": accessor " + std::to_string(a) + " does not exist");
        const tinygltf::Accessor& acc = model_.accessors[std::size_t(a)];
        const std::string where = what + " (accessor " + std::to_string(a) + ")";
        const int type = acc.type == TINYGLTF_TYPE_VEC4 ? TINYGLTF_TYPE_VEC4 : TINYGLTF_TYPE_VEC3;
        const View v = accessorView(a, type, what);
        const int ct = acc.componentType;
        if (ct != TINYGLTF_COMPONENT_TYPE_FLOAT && ct != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
            ct != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT)
            fail(where + ": components must be float, unsigned byte or unsigned short");
        std::vector<glm::vec3> out(v.count);
        for (std::size_t i = 0; i < v.count; ++i) {
            const unsigned char* p = v.data + i * v.stride;
            for (int k = 0; k < 3; ++k) {
                if (ct == TINYGLTF_COMPONENT_TYPE_FLOAT) std::memcpy(&out[i][k], p + 4 * k, 4);
                else if (ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE) out[i][k] = float(p[k]) / 255.0f;
                else {
                    std::uint16_t s;
                    std::memcpy(&s, p + 2 * k, 2);
                    out[i][k] = float(s) / 65535.0f;
                }
            }
            if (!std::isfinite(out[i].x) || !std::isfinite(out[i].y) || !std::isfinite(out[i].z) ||
                glm::any(glm::lessThan(out[i], glm::vec3(0.0f))))
                fail(where + ": element " + std::to_string(i) + " is not finite and >= 0");
        }
        return out;
    }

    std::vector<std::uint32_t> readIndices(int a, const std::string& what) const
    {
        const View v = accessorView(a, TINYGLTF_TYPE_SCALAR, what);
        const int ct = model_.accessors[std::size_t(a)].componentType;
        std::vector<std::uint32_t> out(v.count);
        for (std::size_t i = 0; i < v.count; ++i) {
            const unsigned char* p = v.data + i * v.stride;
            if (ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE) out[i] = *p;
            else if (ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) {
                std::uint16_t s;
                std::memcpy(&s, p, 2);
                out[i] = s;
            } else if (ct == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) std::memcpy(&out[i], p, 4);
            else fail(what + " (accessor " + std::to_string(a) + "): indices must be unsigned byte, short or int");
        }
        return out;
    }

    // ---- meshes ---------------------------------------------------------

    // Each material mapped once (gltf_material.h), its warnings given once.
    Material material(int index) const
    {
        if (index < 0) return quickLookMaterial();
        if (std::size_t(index) >= model_.materials.size()) fail("material " + std::to_string(index) + " does not exist");
        if (materials_.size() != model_.materials.size()) materials_.resize(model_.materials.size());
        std::optional<Material>& cached = materials_[std::size_t(index)];
        if (!cached) cached = readGltfMaterial(model_.materials[std::size_t(index)], index, path_, context_.warnings());
        return *cached;
    }

    // The camera LoadOptions::gltfCamera picks, for a scene that wants one.
    void pickCamera(const std::vector<CameraNode>& cameras) const
    {
        if (!context_.cameraWanted()) return;
        const int wanted = context_.options().gltfCamera;
        if (wanted == LoadOptions::kQuickLookCamera || (cameras.empty() && wanted == 0)) return;
        if (wanted < 0 || std::size_t(wanted) >= cameras.size())
            fail("camera " + std::to_string(wanted) + " asked for (LoadOptions::gltfCamera, --gltf-camera), but the scene has " +
                 std::to_string(cameras.size()) + " camera node" + (cameras.size() == 1 ? "" : "s") + " (counting from 0)");
        const CameraNode& c = cameras[std::size_t(wanted)];
        const std::string where = "node " + std::to_string(c.node) + " camera " + std::to_string(c.camera);
        if (std::size_t(c.camera) >= model_.cameras.size()) fail(where + ": camera does not exist");
        const tinygltf::Camera& gc = model_.cameras[std::size_t(c.camera)];
        GltfCamera g;
        if (gc.type == "orthographic") {
            g.orthographic = true;
            g.ymag = gc.orthographic.ymag;
            g.znear = gc.orthographic.znear;
            g.zfar = gc.orthographic.zfar;
        } else if (gc.type == "perspective") {
            g.yfov = gc.perspective.yfov;
            g.znear = gc.perspective.znear;
            if (gc.perspective.zfar > 0) g.zfar = gc.perspective.zfar;
        } else {
            fail(where + ": type '" + printable(gc.type) + "' is neither perspective nor orthographic");
        }
        std::vector<PlacedPositions> placed;
        for (const Mesh& m : meshes_) placed.push_back({m.positions, &m.model});
        context_.offerCamera(cameraOf(g, c.world, boundingSphere(placed), path_ + ": " + where));
    }

    // Triangles of a list, strip or fan, with the winding rules of the glTF
    // specification (3.7.2.1): strip triangle i is (i, i + 1 + i % 2,
    // i + 2 - i % 2), fan triangle i is (i + 1, i + 2, 0).
    std::vector<glm::uvec3> assemble(int mode, const std::vector<std::uint32_t>& v, const std::string& where) const
    {
        std::vector<glm::uvec3> out;
        if (mode == TINYGLTF_MODE_TRIANGLES) {
            if (v.size() % 3 != 0) fail(where + ": " + std::to_string(v.size()) + " indices is not a multiple of 3");
            out.reserve(v.size() / 3);
            for (std::size_t i = 0; i < v.size(); i += 3) out.push_back({v[i], v[i + 1], v[i + 2]});
            return out;
        }
        if (v.size() < 3) return out;
        out.reserve(v.size() - 2);
        for (std::size_t i = 0; i + 2 < v.size(); ++i) {
            if (mode == TINYGLTF_MODE_TRIANGLE_STRIP)
                out.push_back({v[i], v[i + 1 + i % 2], v[i + 2 - i % 2]});
            else
                out.push_back({v[i + 1], v[i + 2], v[0]});
        }
        return out;
    }

    static int modeOf(const tinygltf::Primitive& prim) { return prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode; } // absent means triangles

    static bool isTriangleMode(int mode)
    {
        return mode == TINYGLTF_MODE_TRIANGLES || mode == TINYGLTF_MODE_TRIANGLE_STRIP || mode == TINYGLTF_MODE_TRIANGLE_FAN;
    }

    static std::string primitiveLabel(int meshIndex, std::size_t pi)
    {
        return "mesh " + std::to_string(meshIndex) + " primitive " + std::to_string(pi);
    }

    int positionAccessor(const tinygltf::Primitive& prim, const std::string& where) const
    {
        const auto pos = prim.attributes.find("POSITION");
        if (pos == prim.attributes.end()) fail(where + ": no POSITION attribute");
        return pos->second;
    }

    // What one instance of mesh meshIndex adds to the scene, from the
    // accessors' counts (checked against their buffers, not read); a
    // primitive that makes no triangles adds nothing (it is skipped).
    GeometryCount instanceCount(int meshIndex) const
    {
        GeometryCount count;
        const tinygltf::Mesh& gm = model_.meshes[std::size_t(meshIndex)];
        for (std::size_t pi = 0; pi < gm.primitives.size(); ++pi) {
            const tinygltf::Primitive& prim = gm.primitives[pi];
            const int mode = modeOf(prim);
            if (!isTriangleMode(mode)) continue;
            const std::string where = primitiveLabel(meshIndex, pi);
            const std::size_t vertices = accessorView(positionAccessor(prim, where), TINYGLTF_TYPE_VEC3, where + " POSITION").count;
            const std::size_t indices =
                prim.indices >= 0 ? accessorView(prim.indices, TINYGLTF_TYPE_SCALAR, where + " indices").count : vertices;
            const std::size_t triangles = mode == TINYGLTF_MODE_TRIANGLES ? indices / 3 : indices >= 3 ? indices - 2 : 0;
            if (triangles == 0) continue;
            count.vertices += vertices;
            if (const auto nrm = prim.attributes.find("NORMAL"); nrm != prim.attributes.end())
                count.normals += accessorView(nrm->second, TINYGLTF_TYPE_VEC3, where + " NORMAL").count;
            count.triangles += triangles;
        }
        return count;
    }

    // Every instance counted against the scene's budget before any is made.
    void requireBudget(const std::vector<Instance>& instances) const
    {
        std::vector<std::uint64_t> uses(model_.meshes.size(), 0);
        for (const Instance& i : instances) ++uses[std::size_t(i.mesh)];
        GeometryCount total;
        std::uint64_t meshes = 0; // primitives times instances: the Meshes made
        for (std::size_t m = 0; m < uses.size(); ++m) {
            if (uses[m] == 0) continue;
            const GeometryCount one = instanceCount(int(m));
            // No overflow: counts are below 3e8 (accessorView) and uses below 2^32 (nodes of a 4 GiB file).
            total += GeometryCount{one.vertices * uses[m], one.normals * uses[m], one.triangles * uses[m]};
            meshes += model_.meshes[m].primitives.size() * uses[m];
        }
        context_.budget().require(path_ + ": " + std::to_string(instances.size()) + " mesh instance" +
                                      (instances.size() == 1 ? "" : "s") + " (nodes with a mesh)",
                                  total, meshes * kFrameBytesPerMesh);
    }

    // One Mesh per triangle primitive and instance, in instance order. Each
    // glTF mesh is read once; its last instance takes the read meshes, the
    // others copy them.
    void makeMeshes(const std::vector<Instance>& instances)
    {
        std::vector<std::size_t> usesLeft(model_.meshes.size(), 0);
        for (const Instance& i : instances) ++usesLeft[std::size_t(i.mesh)];
        std::vector<std::optional<std::vector<Mesh>>> read(model_.meshes.size());
        for (const Instance& instance : instances) {
            const std::size_t m = std::size_t(instance.mesh);
            if (!read[m]) read[m] = readMesh(instance.mesh, usesLeft[m]); // all its uses are still left
            const bool last = --usesLeft[m] == 0;
            for (Mesh& prototype : *read[m]) {
                meshes_.push_back(last ? std::move(prototype) : prototype);
                meshes_.back().model = instance.world;
            }
            if (last) read[m].reset();
        }
    }

    // The triangle primitives of mesh meshIndex, with an identity model, for
    // `instances` instances (what they add beyond the budget already counted
    // is counted for each).
    std::vector<Mesh> readMesh(int meshIndex, std::uint64_t instances) const
    {
        std::vector<Mesh> out;
        const tinygltf::Mesh& gm = model_.meshes[std::size_t(meshIndex)];
        const std::string meshName = gm.name.empty() ? "mesh " + std::to_string(meshIndex) : gm.name;
        for (std::size_t pi = 0; pi < gm.primitives.size(); ++pi) {
            const tinygltf::Primitive& prim = gm.primitives[pi];
            const int mode = modeOf(prim);
            if (!isTriangleMode(mode)) continue;
            const std::string where = primitiveLabel(meshIndex, pi);
            const int positions = positionAccessor(prim, where);
            bool repair = false;
            if (!prim.targets.empty()) warn(where + " targets", "morph targets", "not supported; drawn without them");
            Mesh mesh;
            mesh.name = fileNameOf(path_) + ": " + meshName;
            if (gm.primitives.size() > 1) mesh.name.append("#").append(std::to_string(pi));
            mesh.material = material(prim.material);
            mesh.positions = readVec3(positions, where + " POSITION");
            if (mesh.positions.size() > kMaxLoadedVertices) fail(where + ": too many vertices");
            if (const auto nrm = prim.attributes.find("NORMAL"); nrm != prim.attributes.end()) {
                mesh.normals = readVec3(nrm->second, where + " NORMAL");
                if (mesh.normals.size() != mesh.positions.size())
                    fail(where + ": " + std::to_string(mesh.normals.size()) + " normals for " +
                         std::to_string(mesh.positions.size()) + " positions");
                for (std::size_t i = 0; i < mesh.normals.size(); ++i) {
                    const std::optional<glm::vec3> n = unitInDouble(mesh.normals[i]); // finite, checked above
                    if (!n) {
                        warn(where + " NORMAL: element " + std::to_string(i), "zero-length normal",
                             "replaced by the averaged normal of its corners");
                        repair = true;
                    }
                    mesh.normals[i] = n ? *n : glm::vec3(0.0f); // the mark of normal_repair.h
                }
            }
            if (const auto col = prim.attributes.find("COLOR_0"); col != prim.attributes.end()) {
                // The base colour is baseColorFactor times COLOR_0 (glTF 3.9.2):
                // the vertex's kd = ka (a primitive without material: factor 1).
                mesh.colors = readColors(col->second, where + " COLOR_0");
                if (mesh.colors.size() != mesh.positions.size())
                    fail(where + ": " + std::to_string(mesh.colors.size()) + " COLOR_0 colours for " +
                         std::to_string(mesh.positions.size()) + " positions");
                const glm::vec3 factor = prim.material >= 0 ? mesh.material.kd : glm::vec3(1.0f);
                for (glm::vec3& c : mesh.colors) c *= factor;
                // A metal's colour is its specular (F0), which a per-vertex kd
                // = ka cannot carry: said, not dropped in silence.
                if (prim.material >= 0 && std::size_t(prim.material) < model_.materials.size() &&
                    model_.materials[std::size_t(prim.material)].pbrMetallicRoughness.metallicFactor > 0.0)
                    warn(where + " COLOR_0", "vertex colours on a metallic material",
                         "they tint only the diffuse part (kd = ka = COLOR_0 base (1 - metallic)); the metallic "
                         "part is drawn uncoloured (glTF's default metallicFactor is 1)");
            }
            std::vector<std::uint32_t> indices;
            if (prim.indices >= 0) indices = readIndices(prim.indices, where + " indices");
            else {
                indices.resize(mesh.positions.size());
                for (std::size_t i = 0; i < indices.size(); ++i) indices[i] = std::uint32_t(i);
            }
            for (std::size_t i = 0; i < indices.size(); ++i)
                if (indices[i] >= mesh.positions.size())
                    fail(where + " indices: index " + std::to_string(indices[i]) + " at position " + std::to_string(i) +
                         " is out of range (" + std::to_string(mesh.positions.size()) + " vertices)");
            mesh.triangles = assemble(mode, indices, where);
            if (mesh.triangles.size() > kMaxLoadedTriangles) fail(where + ": too many triangles");
            // A primitive without triangles (a strip of two vertices, an
            // empty list) is skipped like points and lines: a mesh that
            // draws nothing, and may have no normals to draw with.
            if (mesh.triangles.empty()) continue;
            if (repair) {
                const std::size_t before = mesh.positions.size();
                repairMarkedNormals(mesh, path_ + ": " + where);
                const std::uint64_t grown = mesh.positions.size() - before;
                // Each instance is a copy: the new vertices are made once per instance.
                context_.budget().require(path_ + ": " + where + " (vertices of repaired normals, " +
                                              std::to_string(instances) + " instance" + (instances == 1 ? "" : "s") + ")",
                                          {grown * instances, grown * instances, 0});
            }
            out.push_back(std::move(mesh));
        }
        return out;
    }

    std::string_view bytes_;
    const std::string& path_;
    LoadContext& context_;
    std::uint64_t heldBytes_ = 0; // of the files read through the callbacks
    std::string refusal_;         // the first file the callbacks refused
    tinygltf::Model model_;
    std::vector<Mesh> meshes_;
    mutable std::vector<std::optional<Material>> materials_; // mapped on first use
};

} // namespace

std::vector<Mesh> loadGltfBytes(std::string_view bytes, const std::string& name, LoadContext& context)
{
    return GltfReader(bytes, name, context).read();
}

} // namespace phongrast

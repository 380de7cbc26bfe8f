// The C API's meshes: a phongrast_mesh_desc becomes a phongrast::Mesh, and a
// mesh handle's edits go to its scene's PreparedScene by MeshId.
#include "capi/capi_internal.h"

using namespace phongrast;
using namespace phongrast::capi;

static_assert(int(Shading::Flat) == PHONGRAST_SHADING_FLAT && int(Shading::Gouraud) == PHONGRAST_SHADING_GOURAUD &&
              int(Shading::Phong) == PHONGRAST_SHADING_PHONG);

namespace {

Material toMaterial(const phongrast_material& m)
{
    Material material;
    material.ke = vec3(m.ke);
    material.ka = vec3(m.ka);
    material.kd = vec3(m.kd);
    material.ks = vec3(m.ks);
    material.n = m.n;
    return material;
}

Shading toShading(const phongrast_shading& s, const char* name)
{
    return checkedEnum<Shading>(s, PHONGRAST_SHADING_PHONG, name, "phongrast_shading");
}

Mesh toMesh(const phongrast_mesh_desc& d)
{
    Mesh mesh;
    if (d.name) mesh.name = d.name;
    mesh.positions = vec3s(d.positions, d.vertex_count, "desc->positions");
    if (d.normals) mesh.normals = vec3s(d.normals, d.vertex_count, "desc->normals");
    if (d.colors) mesh.colors = vec3s(d.colors, d.vertex_count, "desc->colors");
    if (d.triangle_count > std::vector<glm::uvec3>().max_size())
        throw ArgumentError("desc->indices: " + std::to_string(d.triangle_count) +
                            " triangles of 3 indices are more than memory can hold");
    const auto indices = arrayOf(d.indices, d.triangle_count, "desc->indices");
    mesh.triangles.resize(indices.size());
    for (std::size_t t = 0; t < indices.size(); ++t)
        mesh.triangles[t] = glm::uvec3(d.indices[3 * t], d.indices[3 * t + 1], d.indices[3 * t + 2]);
    mesh.model = mat4(d.model);
    mesh.material = toMaterial(d.material);
    mesh.shading = toShading(d.shading, "desc->shading");
    mesh.creaseDegrees = d.crease_degrees;
    return mesh;
}

} // namespace

extern "C" {

void phongrast_material_init(phongrast_material* material) noexcept
{
    if (!material) return;
    const Material m;
    store(material->ke, m.ke);
    store(material->ka, m.ka);
    store(material->kd, m.kd);
    store(material->ks, m.ks);
    material->n = m.n;
}

void phongrast_mesh_desc_init(phongrast_mesh_desc* desc) noexcept
{
    if (!desc) return;
    const Mesh m;
    desc->name = nullptr;
    desc->positions = nullptr;
    desc->normals = nullptr;
    desc->vertex_count = 0;
    desc->indices = nullptr;
    desc->triangle_count = 0;
    store(desc->model, m.model);
    phongrast_material_init(&desc->material);
    desc->shading = static_cast<phongrast_shading>(m.shading);
    desc->crease_degrees = m.creaseDegrees;
    desc->colors = nullptr;
}

phongrast_error phongrast_scene_add_mesh(phongrast_scene* scene, const phongrast_mesh_desc* desc,
                                         phongrast_mesh** out) noexcept
{
    return guarded(__func__, [&] {
        phongrast_scene& s = deref(scene, "scene");
        const MeshId id = s.prepared.addMesh(toMesh(deref(desc, "desc")));
        phongrast_mesh* handle;
        try {
            handle = s.addHandle(id);
        } catch (...) {
            s.prepared.removeMesh(id); // a failed call leaves the scene as it was
            throw;
        }
        if (out) *out = handle;
    });
}

phongrast_error phongrast_scene_remove_mesh(phongrast_scene* scene, phongrast_mesh* mesh) noexcept
{
    return guarded(__func__, [&] {
        phongrast_scene& s = deref(scene, "scene");
        if (&sceneOf(mesh) != &s)
            throw ArgumentError("mesh (id " + std::to_string(mesh->id) + ") belongs to another scene");
        s.prepared.removeMesh(mesh->id);
        mesh->removed = true;
        s.live.erase(mesh->id);
    });
}

phongrast_error phongrast_mesh_index(const phongrast_mesh* mesh, std::size_t* out) noexcept
{
    return guarded(__func__, [&] { deref(out, "out") = sceneOf(mesh).prepared.meshIndex(mesh->id); });
}

phongrast_error phongrast_mesh_vertex_count(const phongrast_mesh* mesh, std::size_t* out) noexcept
{
    return guarded(__func__, [&] { deref(out, "out") = sceneOf(mesh).prepared.mesh(mesh->id).positions.size(); });
}

phongrast_error phongrast_mesh_triangle_count(const phongrast_mesh* mesh, std::size_t* out) noexcept
{
    return guarded(__func__, [&] { deref(out, "out") = sceneOf(mesh).prepared.mesh(mesh->id).triangles.size(); });
}

phongrast_error phongrast_mesh_set_model(phongrast_mesh* mesh, const float model[16]) noexcept
{
    return guarded(__func__, [&] { sceneOf(mesh).prepared.setModel(mesh->id, mat4(&deref(model, "model"))); });
}

phongrast_error phongrast_mesh_set_material(phongrast_mesh* mesh, const phongrast_material* material) noexcept
{
    return guarded(__func__, [&] {
        sceneOf(mesh).prepared.setMaterial(mesh->id, toMaterial(deref(material, "material")));
    });
}

phongrast_error phongrast_mesh_set_shading(phongrast_mesh* mesh, phongrast_shading shading) noexcept
{
    return guarded(__func__, [&] {
        PreparedScene& scene = sceneOf(mesh).prepared;
        scene.setShading(mesh->id, toShading(shading, "shading"));
    });
}

phongrast_error phongrast_mesh_set_crease(phongrast_mesh* mesh, float crease_degrees) noexcept
{
    return guarded(__func__, [&] { sceneOf(mesh).prepared.setCrease(mesh->id, crease_degrees); });
}

phongrast_error phongrast_mesh_set_positions(phongrast_mesh* mesh, std::size_t first, std::size_t count,
                                             const float* xyz) noexcept
{
    return guarded(__func__, [&] {
        PreparedScene& scene = sceneOf(mesh).prepared;
        scene.setPositions(mesh->id, first, vec3s(xyz, count, "xyz"));
    });
}

phongrast_error phongrast_mesh_set_normals(phongrast_mesh* mesh, std::size_t first, std::size_t count,
                                           const float* xyz) noexcept
{
    return guarded(__func__, [&] {
        PreparedScene& scene = sceneOf(mesh).prepared;
        scene.setNormals(mesh->id, first, vec3s(xyz, count, "xyz"));
    });
}

} // extern "C"

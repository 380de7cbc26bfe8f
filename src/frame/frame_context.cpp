#include "frame/frame_context.h"

#include "frame/validate_scene.h"
#include "phongrast/error.h"
#include "scene/geometry_hash.h"
#include "scene/quick_look.h"
#include "scene/vertex_normals.h"

#include <glm/gtc/matrix_transform.hpp>

#include <optional>

namespace phongrast {

namespace {

const Mesh& deriveNormals(const Mesh& source, DerivedNormals& d)
{
    const std::uint64_t hash = geometryHash(source);
    const bool current = d.valid && d.geometryHash == hash && d.positionCount == source.positions.size() &&
                         d.triangleCount == source.triangles.size() && d.creaseDegrees == source.creaseDegrees;
    if (!current) {
        d.valid = false; // until derived (computeVertexNormals may throw)
        d.mesh = source;
        computeVertexNormals(d.mesh, source.creaseDegrees);
        d.geometryHash = hash;
        d.positionCount = source.positions.size();
        d.triangleCount = source.triangles.size();
        d.creaseDegrees = source.creaseDegrees;
        d.valid = true;
    }
    d.mesh.name = source.name;
    d.mesh.model = source.model;
    d.mesh.material = source.material;
    d.mesh.shading = source.shading;
    d.mesh.creaseDegrees = source.creaseDegrees;
    return d.mesh;
}

} // namespace

void makeFrameContext(const Scene& scene, const RenderOptions& options, FrameContext& f)
{
    std::optional<glm::vec4> fittedSphere;
    validateScene(scene, options, fittedSphere);
    const glm::vec4 sphere = (scene.camera && scene.lighting) ? glm::vec4(0, 0, 0, 1)
                             : fittedSphere                   ? *fittedSphere
                                                              : boundingSphere(scene);
    f.camera = scene.camera ? *scene.camera : quickLookCamera(sphere);
    const Lighting lighting = scene.lighting ? *scene.lighting : quickLookLighting(sphere.w);

    f.eyeFromWorld = glm::lookAtRH(f.camera.eye, f.camera.target, f.camera.up);
    f.clipFromEye = glm::perspectiveRH_ZO(glm::radians(f.camera.fovyDegrees),
                                          float(options.width) / float(options.height), f.camera.near,
                                          f.camera.far);

    f.lights = {};
    f.lights.ambient = lighting.ambient;
    for (const PointLight& p : lighting.points) {
        const glm::vec3 pos = p.space == Space::Eye ? p.position : glm::vec3(f.eyeFromWorld * glm::vec4(p.position, 1.0f));
        f.lights.points.push_back({pos, p.intensity, p.c1, p.c2, p.c3});
    }
    for (const DirectionalLight& d : lighting.directionals) {
        const glm::vec3 dir = d.space == Space::Eye ? d.towardsLight : glm::mat3(f.eyeFromWorld) * d.towardsLight;
        f.lights.directionals.push_back({glm::normalize(dir), d.intensity});
    }

    f.meshes.clear();
    f.derivedNormals.resize(scene.meshes.size()); // entries stay where they are for this frame
    for (std::size_t i = 0; i < scene.meshes.size(); ++i) {
        const Mesh* mesh = &scene.meshes[i];
        if (mesh->normals.empty() && !mesh->triangles.empty()) {
            try {
                mesh = &deriveNormals(*mesh, f.derivedNormals[i]);
            } catch (const Error& e) {
                throw Error(meshLabel(*mesh, i) + ": " + e.what());
            }
        }
        MeshFrame m;
        m.mesh = mesh;
        m.eyeFromObject = f.eyeFromWorld * mesh->model;
        m.clipFromObject = f.clipFromEye * m.eyeFromObject;
        m.normalToEye = glm::transpose(glm::inverse(glm::mat3(m.eyeFromObject)));
        m.shading = options.shading.value_or(mesh->shading);
        m.objectId = std::uint32_t(i);
        f.meshes.push_back(m);
    }
    f.viewport = {options.width, options.height, options.cull, options.interpolation};
    f.planes = makeClipPlanes(options.width, options.height);
    f.background = scene.background;
}

} // namespace phongrast

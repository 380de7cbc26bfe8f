#include "frame/frame_context.h"

#include "frame/validate_scene.h"
#include "geometry/clip_triangle.h"
#include "phongrast/error.h"
#include "scene/averaged_mesh.h"
#include "scene/geometry_hash.h"
#include "scene/prepared_scene_impl.h"
#include "scene/quick_look.h"

namespace phongrast {

namespace {

const Mesh& deriveNormals(const Mesh& source, std::size_t index, DerivedNormals& d)
{
    const std::uint64_t hash = geometryHash(source);
    const bool current = d.valid && d.geometryHash == hash && d.positionCount == source.positions.size() &&
                         d.triangleCount == source.triangles.size() && d.creaseDegrees == source.creaseDegrees;
    if (!current) {
        d.valid = false; // until derived (averaging may throw)
        d.mesh = *averagedNormals(source, source.positions, source.creaseDegrees, meshLabel(source, index));
        d.geometryHash = hash;
        d.positionCount = source.positions.size();
        d.triangleCount = source.triangles.size();
        d.creaseDegrees = source.creaseDegrees;
        d.valid = true;
    }
    copySettings(source, d.mesh);
    return d.mesh;
}

// The camera, the lights in eye space and the image's clip planes.
void setView(FrameContext& f, const View& view, const Lighting& lighting, const glm::vec3& background,
             const RenderOptions& options)
{
    f.view = view;
    f.eyeFromWorld = view.eyeFromWorld;
    f.clipFromEye = view.clipFromEye;
    f.lights = {};
    f.lights.ambient = lighting.ambient;
    f.lights.eyeFromPixel = makeEyeFromPixel(view);
    for (const PointLight& p : lighting.points) {
        const glm::vec3 pos = p.space == Space::Eye ? p.position : glm::vec3(f.eyeFromWorld * glm::vec4(p.position, 1.0f));
        f.lights.points.push_back({pos, p.intensity, p.c1, p.c2, p.c3});
    }
    for (const DirectionalLight& d : lighting.directionals) {
        const glm::vec3 dir = d.space == Space::Eye ? d.towardsLight : glm::mat3(f.eyeFromWorld) * d.towardsLight;
        f.lights.directionals.push_back({glm::normalize(dir), d.intensity});
    }
    f.viewport = {options.width, options.height, options.cull, options.interpolation};
    f.planes = makeClipPlanes(options.width, options.height);
    f.background = background;
    f.meshes.clear();
}

void addMesh(FrameContext& f, const Mesh& mesh, std::size_t index, const RenderOptions& options)
{
    MeshFrame m;
    m.mesh = &mesh;
    m.eyeFromObject = f.eyeFromWorld * mesh.model;
    m.clipFromObject = f.clipFromEye * m.eyeFromObject;
    m.normalToEye = glm::transpose(glm::inverse(glm::mat3(m.eyeFromObject)));
    m.shading = options.shading.value_or(mesh.shading);
    m.objectId = std::uint32_t(index);
    f.meshes.push_back(m);
}

const glm::vec4 kUnitSphere(0.0f, 0.0f, 0.0f, 1.0f);

} // namespace

void makeFrameContext(const Scene& scene, const RenderOptions& options, FrameContext& f)
{
    std::optional<glm::vec4> sphere;
    const View view = validateScene(scene, options, sphere);
    setView(f, view, scene.lighting ? *scene.lighting : quickLookLighting(sphere.value_or(kUnitSphere).w),
            scene.background, options);
    f.derivedNormals.resize(scene.meshes.size()); // entries stay where they are for this frame
    for (std::size_t i = 0; i < scene.meshes.size(); ++i) {
        const Mesh& mesh = scene.meshes[i];
        const bool average = mesh.normals.empty() && !mesh.triangles.empty();
        addMesh(f, average ? deriveNormals(mesh, i, f.derivedNormals[i]) : mesh, i, options);
    }
}

void makeFrameContext(const PreparedScene& prepared, const RenderOptions& options, FrameContext& f)
{
    validateOptions(options);
    const PreparedScene::Impl& scene = PreparedSceneAccess::of(prepared);
    const glm::vec4 sphere = needsSphere(scene.camera, scene.lighting) ? scene.sphere() : kUnitSphere;
    const View view = sceneView(scene.camera, sphere, scene.quickLookSphere.has_value(), options.width, options.height);
    setView(f, view, scene.lighting ? *scene.lighting : quickLookLighting(sphere.w), scene.background, options);
    f.derivedNormals.clear();
    for (std::size_t i = 0; i < scene.meshes.size(); ++i) addMesh(f, scene.meshes[i]->drawn(), i, options);
}

} // namespace phongrast

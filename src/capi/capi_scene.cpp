// The C API's scenes: creating and loading them, their camera, lights and
// background, and finding their meshes' handles.
#include "capi/capi_internal.h"

#include "phongrast/load_scene.h"

#include <utility>

using namespace phongrast;
using namespace phongrast::capi;

static_assert(int(Projection::Perspective) == PHONGRAST_PROJECTION_PERSPECTIVE &&
              int(Projection::Orthographic) == PHONGRAST_PROJECTION_ORTHOGRAPHIC);
static_assert(int(Space::World) == PHONGRAST_SPACE_WORLD && int(Space::Eye) == PHONGRAST_SPACE_EYE);

phongrast_mesh* phongrast_scene::addHandle(MeshId id)
{
    auto handle = std::make_unique<phongrast_mesh>();
    handle->scene = this;
    handle->id = id;
    // Room first, so that once the map holds the pointer nothing can throw.
    if (handles.size() == handles.capacity()) handles.reserve(2 * handles.size() + 4);
    live.emplace(id, handle.get());
    handles.push_back(std::move(handle));
    return handles.back().get();
}

phongrast_mesh* phongrast_scene::handleOf(MeshId id) const
{
    const auto it = live.find(id);
    if (it == live.end()) throw std::logic_error("mesh id " + std::to_string(id) + " has no handle"); // a bug
    return it->second;
}

Camera phongrast::capi::toCamera(const phongrast_camera& c)
{
    Camera camera;
    camera.eye = vec3(c.eye);
    camera.target = vec3(c.target);
    camera.up = vec3(c.up);
    camera.fovyDegrees = c.fovy_degrees;
    camera.near = c.near_plane;
    camera.far = c.far_plane;
    camera.projection = checkedEnum<Projection>(c.projection, PHONGRAST_PROJECTION_ORTHOGRAPHIC,
                                                "camera->projection", "phongrast_projection");
    camera.orthoHeight = c.ortho_height;
    if (c.use_matrices) camera.matrices = CameraMatrices{mat4(c.eye_from_world), mat4(c.clip_from_eye)};
    return camera;
}

void phongrast::capi::storeCamera(phongrast_camera* out, const Camera& c)
{
    store(out->eye, c.eye);
    store(out->target, c.target);
    store(out->up, c.up);
    out->fovy_degrees = c.fovyDegrees;
    out->near_plane = c.near;
    out->far_plane = c.far;
    out->projection = static_cast<phongrast_projection>(c.projection);
    out->ortho_height = c.orthoHeight;
    out->use_matrices = c.matrices.has_value();
    const CameraMatrices m = c.matrices.value_or(CameraMatrices{});
    store(out->eye_from_world, m.eyeFromWorld);
    store(out->clip_from_eye, m.clipFromEye);
}

namespace {

Space toSpace(const phongrast_space& s, const std::string& name)
{
    return checkedEnum<Space>(s, PHONGRAST_SPACE_EYE, name.c_str(), "phongrast_space");
}

Lighting toLighting(const phongrast_lighting& l)
{
    Lighting lighting;
    lighting.ambient = vec3(l.ambient);
    const auto points = arrayOf(l.points, l.point_count, "lighting->points");
    const auto directionals = arrayOf(l.directionals, l.directional_count, "lighting->directionals");
    lighting.points.reserve(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
        const phongrast_point_light& p = points[i];
        PointLight light;
        light.position = vec3(p.position);
        light.intensity = vec3(p.intensity);
        light.c1 = p.c1;
        light.c2 = p.c2;
        light.c3 = p.c3;
        light.space = toSpace(p.space, "lighting->points[" + std::to_string(i) + "].space");
        lighting.points.push_back(light);
    }
    lighting.directionals.reserve(directionals.size());
    for (std::size_t i = 0; i < directionals.size(); ++i) {
        const phongrast_directional_light& d = directionals[i];
        DirectionalLight light;
        light.towardsLight = vec3(d.towards_light);
        light.intensity = vec3(d.intensity);
        light.space = toSpace(d.space, "lighting->directionals[" + std::to_string(i) + "].space");
        lighting.directionals.push_back(light);
    }
    return lighting;
}

} // namespace

extern "C" {

phongrast_error phongrast_scene_create(phongrast_scene** out) noexcept
{
    return guarded(__func__, [&] {
        // Checked first: in `clearedOut(...) = new ...` the new is sequenced
        // before the check (C++17) and would leak when out is NULL.
        phongrast_scene*& o = clearedOut(out, "out");
        o = new phongrast_scene;
    });
}

namespace {

// Both loading entry points, each naming itself in its errors.
phongrast_error loadWithFlags(const char* function, const char* scene, int width, int height, unsigned flags,
                              phongrast_scene** out) noexcept
{
    return guarded(function, [&] {
        phongrast_scene*& o = clearedOut(out, "out");
        notNull(scene, "scene");
        if ((flags & ~(PHONGRAST_LOAD_STRICT | PHONGRAST_LOAD_QUICK_LOOK_CAMERA)) != 0)
            throw capi::ArgumentError("flags " + std::to_string(flags) + " has bits that are no PHONGRAST_LOAD_ flag");
        std::vector<LoadWarning> warnings;
        LoadOptions options;
        options.warnings = &warnings;
        options.strict = (flags & PHONGRAST_LOAD_STRICT) != 0;
        if (flags & PHONGRAST_LOAD_QUICK_LOOK_CAMERA) options.gltfCamera = LoadOptions::kQuickLookCamera;
        auto s = std::make_unique<phongrast_scene>();
        s->prepared = PreparedScene(loadScene(scene, width, height, options));
        for (std::size_t i = 0; i < s->prepared.meshCount(); ++i) s->addHandle(s->prepared.meshId(i));
        for (const LoadWarning& w : warnings) s->loadWarnings.push_back(describe(w));
        o = s.release();
    });
}

} // namespace

phongrast_error phongrast_scene_load(const char* scene, int width, int height, phongrast_scene** out) noexcept
{
    return loadWithFlags(__func__, scene, width, height, 0, out);
}

phongrast_error phongrast_scene_load_with_flags(const char* scene, int width, int height, unsigned flags,
                                                phongrast_scene** out) noexcept
{
    return loadWithFlags(__func__, scene, width, height, flags, out);
}

phongrast_error phongrast_scene_load_warning_count(const phongrast_scene* scene, std::size_t* out) noexcept
{
    return guarded(__func__, [&] { deref(out, "out") = deref(scene, "scene").loadWarnings.size(); });
}

phongrast_error phongrast_scene_load_warning(const phongrast_scene* scene, std::size_t index, const char** out) noexcept
{
    return guarded(__func__, [&] {
        const char*& o = deref(out, "out");
        const phongrast_scene& s = deref(scene, "scene");
        if (index >= s.loadWarnings.size())
            throw capi::ArgumentError("index " + std::to_string(index) + " is beyond the scene's " +
                                      std::to_string(s.loadWarnings.size()) + " load warnings");
        o = s.loadWarnings[index].c_str();
    });
}

void phongrast_scene_destroy(phongrast_scene* scene) noexcept { delete scene; }

phongrast_error phongrast_scene_mesh_count(const phongrast_scene* scene, std::size_t* out) noexcept
{
    return guarded(__func__, [&] { deref(out, "out") = deref(scene, "scene").prepared.meshCount(); });
}

phongrast_error phongrast_scene_get_mesh(phongrast_scene* scene, std::size_t index, phongrast_mesh** out) noexcept
{
    return guarded(__func__, [&] {
        phongrast_mesh*& o = deref(out, "out");
        phongrast_scene& s = deref(scene, "scene");
        o = s.handleOf(s.prepared.meshId(index));
    });
}

void phongrast_camera_init(phongrast_camera* camera) noexcept
{
    if (camera) storeCamera(camera, Camera{});
}

phongrast_error phongrast_scene_set_camera(phongrast_scene* scene, const phongrast_camera* camera) noexcept
{
    return guarded(__func__, [&] {
        phongrast_scene& s = deref(scene, "scene");
        s.prepared.setCamera(camera ? std::optional<Camera>(toCamera(*camera)) : std::nullopt);
    });
}

void phongrast_point_light_init(phongrast_point_light* light) noexcept
{
    if (!light) return;
    const PointLight p;
    store(light->position, p.position);
    store(light->intensity, p.intensity);
    light->c1 = p.c1;
    light->c2 = p.c2;
    light->c3 = p.c3;
    light->space = static_cast<phongrast_space>(p.space);
}

void phongrast_directional_light_init(phongrast_directional_light* light) noexcept
{
    if (!light) return;
    const DirectionalLight d;
    store(light->towards_light, d.towardsLight);
    store(light->intensity, d.intensity);
    light->space = static_cast<phongrast_space>(d.space);
}

void phongrast_lighting_init(phongrast_lighting* lighting) noexcept
{
    if (!lighting) return;
    store(lighting->ambient, Lighting().ambient);
    lighting->points = nullptr;
    lighting->point_count = 0;
    lighting->directionals = nullptr;
    lighting->directional_count = 0;
}

phongrast_error phongrast_scene_set_lighting(phongrast_scene* scene, const phongrast_lighting* lighting) noexcept
{
    return guarded(__func__, [&] {
        phongrast_scene& s = deref(scene, "scene");
        s.prepared.setLighting(lighting ? std::optional<Lighting>(toLighting(*lighting)) : std::nullopt);
    });
}

phongrast_error phongrast_scene_set_background(phongrast_scene* scene, float r, float g, float b) noexcept
{
    return guarded(__func__, [&] { deref(scene, "scene").prepared.setBackground(glm::vec3(r, g, b)); });
}

phongrast_error phongrast_scene_set_quick_look_sphere(phongrast_scene* scene, const float sphere[4]) noexcept
{
    return guarded(__func__, [&] {
        phongrast::PreparedScene& s = deref(scene, "scene").prepared;
        if (sphere) s.setQuickLookSphere(glm::vec4(sphere[0], sphere[1], sphere[2], sphere[3]));
        else s.setQuickLookSphere(std::nullopt);
    });
}

} // extern "C"

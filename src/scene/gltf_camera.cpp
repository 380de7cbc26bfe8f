#include "scene/gltf_camera.h"

#include "phongrast/error.h"
#include "scene/text_reader.h"

#include <cmath>
#include <numbers>

namespace phongrast {

Camera cameraOf(const GltfCamera& g, const glm::mat4& world, const glm::vec4& sphere, const std::string& where)
{
    const auto fail = [&](const std::string& what) -> void { throw Error(where + ": " + what); };
    Camera c;
    c.eye = glm::vec3(world[3]);
    const glm::vec3 forward = glm::mat3(world) * glm::vec3(0, 0, -1), up = glm::mat3(world) * glm::vec3(0, 1, 0);
    const float length = glm::length(forward);
    if (!(length > 0.0f) || !std::isfinite(length) || !(glm::length(glm::cross(forward, up)) > 0.0f))
        fail("the node's transform has no view direction (a zero or singular scale)");
    c.target = c.eye + forward / length;
    c.up = glm::normalize(up);
    if (!g.orthographic) {
        if (!(g.yfov > 0 && g.yfov < std::numbers::pi)) fail("perspective yfov must be in (0, pi)");
        if (!(g.znear > 0 && std::isfinite(g.znear))) fail("perspective znear must be positive");
        c.projection = Projection::Perspective;
        c.fovyDegrees = float(g.yfov * 180.0 / std::numbers::pi);
    } else {
        if (!(g.ymag != 0 && std::isfinite(g.ymag))) fail("orthographic ymag must not be zero");
        if (!(g.znear >= 0 && std::isfinite(g.znear))) fail("orthographic znear must be at least 0");
        if (!g.zfar) fail("orthographic zfar is required");
        c.projection = Projection::Orthographic;
        c.orthoHeight = toFloatOrNaN(2.0 * std::abs(g.ymag));
        if (!std::isfinite(c.orthoHeight)) fail("orthographic ymag is beyond float range");
    }
    c.near = toFloatOrNaN(g.znear);
    if (!std::isfinite(c.near)) fail("znear is beyond float range");
    if (g.zfar) {
        if (!(*g.zfar > g.znear && std::isfinite(*g.zfar))) fail("zfar must be greater than znear");
        c.far = toFloatOrNaN(*g.zfar);
        if (!std::isfinite(c.far) || !(c.far > c.near)) fail("zfar is beyond float range or rounds to znear");
    } else {
        // Just beyond everything there is to see, and never at the near plane.
        const float reach = glm::length(glm::vec3(sphere) - c.eye) + sphere.w;
        c.far = std::max(reach * 1.01f, c.near * 2.0f);
    }
    return c;
}

} // namespace phongrast

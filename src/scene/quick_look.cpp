#include "scene/quick_look.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace phongrast {

glm::vec4 boundingSphere(const Scene& scene)
{
    if (scene.quickLookSphere) return *scene.quickLookSphere;
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    for (const Mesh& mesh : scene.meshes)
        for (const glm::vec3& p : mesh.positions) {
            const glm::vec3 w = glm::vec3(mesh.model * glm::vec4(p, 1.0f));
            lo = glm::min(lo, w);
            hi = glm::max(hi, w);
        }
    if (lo.x > hi.x) return {0.0f, 0.0f, 0.0f, 1.0f}; // no vertices: the unit sphere
    const glm::vec3 c = 0.5f * (lo + hi);
    float r2 = 0.0f;
    for (const Mesh& mesh : scene.meshes)
        for (const glm::vec3& p : mesh.positions) {
            const glm::vec3 d = glm::vec3(mesh.model * glm::vec4(p, 1.0f)) - c;
            r2 = std::max(r2, glm::dot(d, d));
        }
    const float r = std::sqrt(r2);
    return {c, r > 0.0f ? r : 1.0f}; // a single point still gets a usable camera
}

Camera quickLookCamera(const glm::vec4& sphere)
{
    const glm::vec3 c(sphere);
    const float r = sphere.w;
    const float d = r / std::sin(glm::radians(22.5f));
    Camera cam;
    cam.eye = c + glm::vec3(0.0f, 0.0f, d);
    cam.target = cam.eye - glm::vec3(0.0f, 0.0f, 1.0f);
    cam.up = {0.0f, 1.0f, 0.0f};
    cam.fovyDegrees = 45.0f;
    cam.near = d - 1.01f * r;
    cam.far = d + 1.01f * r;
    return cam;
}

Lighting quickLookLighting(float r)
{
    Lighting l;
    l.ambient = glm::vec3(0.2f);
    PointLight p;
    p.position = {r, r, 0.0f};
    p.intensity = glm::vec3(1.0f);
    p.c1 = 1.0f;
    p.c2 = 0.1f / r;
    p.c3 = 0.01f / (r * r);
    p.space = Space::Eye;
    l.points.push_back(p);
    DirectionalLight d;
    d.towardsLight = glm::normalize(glm::vec3(-1.0f, 1.0f, 1.0f));
    d.intensity = {0.25f, 0.30f, 0.45f};
    d.space = Space::Eye;
    l.directionals.push_back(d);
    return l;
}

Material quickLookMaterial()
{
    Material m;
    m.ke = glm::vec3(0.0f);
    m.ka = glm::vec3(0.1f);
    m.kd = glm::vec3(0.7f);
    m.ks = glm::vec3(0.5f);
    m.n = 32.0f;
    return m;
}

} // namespace phongrast

#include "pick/pick_hit.h"

namespace phongrast {
namespace {

// Unit vector, or fallback when n is zero (opposite normals cancelling).
glm::vec3 unitOr(const glm::vec3& n, const glm::vec3& fallback)
{
    const float len = glm::length(n);
    return len > 0.0f ? n / len : glm::normalize(fallback);
}

} // namespace

PickHit makePickHit(const PickInstance& instance, std::uint32_t objectId, std::uint32_t triangleId, float u, float v,
                    const glm::mat4& eyeFromWorld)
{
    const PickMesh& mesh = *instance.mesh;
    const glm::uvec3 t = mesh.triangle(triangleId);
    PickHit hit;
    hit.objectId = objectId;
    hit.triangleId = triangleId;
    hit.barycentric = glm::vec3(1.0f - u - v, u, v);
    const glm::vec3 b = hit.barycentric;
    const glm::vec3 p0 = mesh.position(t.x), p1 = mesh.position(t.y), p2 = mesh.position(t.z);
    const glm::vec3 objectPosition = b.x * p0 + b.y * p1 + b.z * p2;
    hit.worldPosition = glm::vec3(instance.model * glm::vec4(objectPosition, 1.0f));
    hit.eyePosition = glm::vec3(eyeFromWorld * glm::vec4(hit.worldPosition, 1.0f));
    const glm::vec3 objectNormal = b.x * mesh.normal(t.x) + b.y * mesh.normal(t.y) + b.z * mesh.normal(t.z);
    // Fallback as in the renderer: the geometric normal (counter-clockwise front).
    const glm::vec3 geometric = glm::cross(p1 - p0, p2 - p0);
    hit.worldNormal = unitOr(instance.normalToWorld * objectNormal, instance.normalToWorld * geometric);
    hit.eyeNormal = unitOr(instance.normalToEye * objectNormal, instance.normalToEye * geometric);
    // The view matrix is rigid and puts the eye at the origin.
    hit.distance = glm::length(hit.eyePosition);
    hit.depth = -hit.eyePosition.z;
    return hit;
}

} // namespace phongrast

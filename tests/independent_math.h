// Hand-written geometry and lighting for the independent checks
// (test_independent_checks.cpp): everything the reference renderer shares
// with the fast path (frame set-up, lights to eye space, the normal matrix,
// clipping, triangle set-up, the flat colour) recomputed here in double, in
// world space, from the definitions in phongrast/scene.h and PHONG_SPEC.md,
// without calling any of that code. Lighting is invariant under the rigid
// view transform, so the world-space value equals the renderer's eye-space
// one; a wrong transform of a light, a normal or a vertex in the library
// moves the renderer's value and not this one.
#pragma once

#include "phongrast/scene.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

namespace phongrast::test {

// A perspective Camera (eye, target, up, fovyDegrees: phongrast/scene.h) as
// its world-space frame: right s = normalize(f x up), true up u = s x f,
// forward f = normalize(target - eye); eye space has x = s, y = u, z = -f.
struct HandCamera {
    glm::dvec3 eye, right, up, forward;
    double tanHalfFovy, aspect;
    int width, height;

    HandCamera(const Camera& c, int w, int h)
        : eye(c.eye), tanHalfFovy(std::tan(double(c.fovyDegrees) * 3.14159265358979323846 / 360.0)),
          aspect(double(w) / double(h)), width(w), height(h)
    {
        forward = glm::normalize(glm::dvec3(c.target) - eye);
        right = glm::normalize(glm::cross(forward, glm::dvec3(c.up)));
        up = glm::cross(right, forward);
    }

    // World-space direction (not unit) of the ray through the centre of
    // pixel (x, y), y down from the top row.
    glm::dvec3 ray(int x, int y) const
    {
        const double ndcX = 2.0 * (x + 0.5) / width - 1.0, ndcY = 1.0 - 2.0 * (y + 0.5) / height;
        return forward + (ndcX * aspect * tanHalfFovy) * right + (ndcY * tanHalfFovy) * up;
    }

    // An eye-space point in world space.
    glm::dvec3 worldFromEye(const glm::dvec3& p) const { return eye + p.x * right + p.y * up - p.z * forward; }

    // Distance of a world point in front of the eye along the view axis
    // (eye-space -z): what near and far are measured in.
    double viewDepth(const glm::dvec3& p) const { return glm::dot(p - eye, forward); }
};

// Where the ray eye + t dir (t > 0) meets the plane through p0 with normal n.
inline std::optional<glm::dvec3> hitPlane(const glm::dvec3& eye, const glm::dvec3& dir, const glm::dvec3& p0,
                                          const glm::dvec3& n)
{
    const double along = glm::dot(n, dir);
    if (std::abs(along) < 1e-12) return std::nullopt;
    const double t = glm::dot(n, p0 - eye) / along;
    if (!(t > 0.0)) return std::nullopt;
    return eye + t * dir;
}

// Barycentric coordinates of p (on the plane of a, b, c) by signed areas.
inline glm::dvec3 barycentric(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c)
{
    const glm::dvec3 n = glm::cross(b - a, c - a);
    const double area = glm::dot(n, n);
    return {glm::dot(glm::cross(c - b, p - b), n) / area, glm::dot(glm::cross(a - c, p - c), n) / area,
            glm::dot(glm::cross(b - a, p - a), n) / area};
}

// A light in world space, the hand computation's own form.
struct HandLight {
    bool point;
    glm::dvec3 where;     // point: position; directional: towards the light (any length)
    glm::dvec3 intensity; // Ip
    double c1 = 1.0, c2 = 0.0, c3 = 0.0;
};

// PHONG_SPEC.md section 1, per channel, at world point P with unit normal
// N, seen from `eye`:
//   I = ke + Ia ka + sum_j fatt_j Ip_j (kd max(N.L, 0) + ks max(R.V, 0)^n [N.L > 0]),
//   R = 2 (N.L) N - L, fatt = min(1 / (c1 + c2 d + c3 d^2), 1) for a point light, 1 for a directional one.
inline glm::dvec3 handPhong(const Material& m, const glm::dvec3& ambient, const std::vector<HandLight>& lights,
                            const glm::dvec3& P, const glm::dvec3& N, const glm::dvec3& eye)
{
    const glm::dvec3 ka(m.ka), kd(m.kd), ks(m.ks);
    glm::dvec3 I = glm::dvec3(m.ke) + ambient * ka;
    const glm::dvec3 V = glm::normalize(eye - P);
    for (const HandLight& light : lights) {
        glm::dvec3 L;
        double fatt = 1.0;
        if (light.point) {
            const double d = glm::length(light.where - P);
            L = (light.where - P) / d;
            fatt = std::min(1.0 / (light.c1 + light.c2 * d + light.c3 * d * d), 1.0);
        } else {
            L = glm::normalize(light.where);
        }
        const double nDotL = glm::dot(N, L);
        if (!(nDotL > 0.0)) continue;
        const glm::dvec3 R = 2.0 * nDotL * N - L;
        const double rDotV = std::max(glm::dot(R, V), 0.0);
        I += fatt * light.intensity * (kd * nDotL + ks * std::pow(rDotV, double(m.n)));
    }
    return I;
}

// The largest per-channel difference between a rendered colour and a hand one.
inline double channelError(const glm::vec3& got, const glm::dvec3& want)
{
    return std::max({std::abs(double(got.x) - want.x), std::abs(double(got.y) - want.y),
                     std::abs(double(got.z) - want.z)});
}

} // namespace phongrast::test

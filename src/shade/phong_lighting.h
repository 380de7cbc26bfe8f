// The illumination equation of PHONG_SPEC.md section 1, one point at a time.
// This is the definition: the SIMD lighting kernels are tested against it.
//
//   I = ke + Ia ka + sum_j fatt_j Ip_j (kd max(N.Lj, 0) + ks max(Rj.V, 0)^n [N.Lj > 0])
//
// with Rj = 2 (N.Lj) N - Lj and V the unit vector towards the viewer (the
// eye-space origin). Per RGB channel, unclamped.
#pragma once

#include "phongrast/scene.h"
#include "shade/eye_lights.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>

namespace phongrast {

// fatt for a point light at distance d; 1 / 0 = inf is clamped to 1 too.
inline float attenuation(const EyePointLight& light, float d)
{
    return std::min(1.0f / (light.c1 + light.c2 * d + light.c3 * d * d), 1.0f);
}

// Diffuse plus specular of one light of unit direction L, before fatt and Ip.
inline glm::vec3 reflectedTerms(const Material& m, const glm::vec3& N, const glm::vec3& L,
                                const glm::vec3& V)
{
    const float nDotL = glm::dot(N, L);
    if (!(nDotL > 0.0f)) return glm::vec3(0.0f); // light behind the surface adds nothing
    const glm::vec3 R = 2.0f * nDotL * N - L;
    const float rDotV = std::max(glm::dot(R, V), 0.0f);
    return m.kd * nDotL + m.ks * std::pow(rDotV, m.n);
}

// The coefficients at a vertex (or a point between vertices) of a mesh with
// colours (Mesh::colors): its colour is both kd and ka, the material gives
// ke, ks and n.
inline Material withVertexColor(Material m, const glm::vec3& color)
{
    m.kd = color;
    m.ka = color;
    return m;
}

// P: eye-space position, N: unit eye-space normal.
inline glm::vec3 shadePoint(const Material& m, const EyeLights& lights, const glm::vec3& P,
                            const glm::vec3& N)
{
    glm::vec3 I = m.ke + lights.ambient * m.ka;
    const float pLen = glm::length(P);
    const glm::vec3 V = pLen > 0.0f ? -P / pLen : glm::vec3(0.0f, 0.0f, 1.0f);
    for (const EyePointLight& light : lights.points) {
        const glm::vec3 toLight = light.position - P;
        const float d = glm::length(toLight);
        // A light inside the surface has no direction; nor has one whose
        // distance overflows float (a finite but enormous scene), where
        // toLight / d would be 0 and fatt inf / inf.
        if (!(d > 0.0f) || std::isinf(d)) continue;
        const glm::vec3 L = toLight / d;
        I += attenuation(light, d) * light.intensity * reflectedTerms(m, N, L, V);
    }
    for (const EyeDirectionalLight& light : lights.directionals)
        I += light.intensity * reflectedTerms(m, N, light.towardsLight, V);
    return I;
}

} // namespace phongrast

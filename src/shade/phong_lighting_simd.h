// The illumination equation of shade/phong_lighting.h (the definition) for W
// points at once, written once over W on the ISA header included before it.
//
//   I = ke + Ia ka + sum_j fatt_j Ip_j (kd max(N.Lj, 0) + ks max(Rj.V, 0)^n [N.Lj > 0])
//
// Same cases as the scalar code: V = (0, 0, 1) at the eye itself, a point
// light at the lit point adds nothing, fatt = min(1 / (c1 + c2 d + c3 d^2), 1)
// (division, so 1 / 0 = inf clamps to 1 as in the scalar code). Differences:
// lengths use rsqrt with one Newton step (relative error < 2^-21), dot
// products may use FMA, and the power is fastPow (absolute error < 5e-7, see
// simd/vmath.h). Together far below the 1/255 colour tolerance.
#pragma once

#ifndef PHONGRAST_ISA_NAMESPACE
#error "include an ISA header (simd/vfloat*_*.h) before shade/phong_lighting_simd.h"
#endif

#include "phongrast/scene.h"
#include "shade/eye_lights.h"
#include "simd/vmath.h"

namespace phongrast::PHONGRAST_ISA_NAMESPACE {

// Adds fatt Ip (kd N.L + ks (R.V)^n) where N.L > 0 and `valid`.
template<int W>
inline void addLight(const Material& m, const vvec3<W>& N, const vvec3<W>& L, const vvec3<W>& V,
                     vfloat<W> fatt, const glm::vec3& Ip, vbool<W> valid, vvec3<W>& I)
{
    using F = vfloat<W>;
    const F nDotL = dot(N, L);
    const vbool<W> lit = valid & (nDotL > F(0.0f));
    if (none(lit)) return;
    const F twoNDotL = nDotL + nDotL;
    const vvec3<W> R = {madd(twoNDotL, N.x, -L.x), madd(twoNDotL, N.y, -L.y), madd(twoNDotL, N.z, -L.z)};
    const F rDotV = max(dot(R, V), F(0.0f));
    const F spec = fastPow(rDotV, m.n);
    const F scale = select(lit, fatt, F(0.0f));
    I.x = madd(scale * F(Ip.x), madd(F(m.kd.x), nDotL, F(m.ks.x) * spec), I.x);
    I.y = madd(scale * F(Ip.y), madd(F(m.kd.y), nDotL, F(m.ks.y) * spec), I.y);
    I.z = madd(scale * F(Ip.z), madd(F(m.kd.z), nDotL, F(m.ks.z) * spec), I.z);
}

// P: eye-space positions, N: unit eye-space normals. Unclamped RGB.
template<int W>
inline vvec3<W> shadePoints(const Material& m, const EyeLights& lights, const vvec3<W>& P, const vvec3<W>& N)
{
    using F = vfloat<W>;
    vvec3<W> I = {F(m.ke.x + lights.ambient.x * m.ka.x), F(m.ke.y + lights.ambient.y * m.ka.y),
                  F(m.ke.z + lights.ambient.z * m.ka.z)};
    const F p2 = dot(P, P);
    const vbool<W> away = p2 > F(0.0f);
    const F invP = rsqrt(select(away, p2, F(1.0f)));
    const vvec3<W> V = select(away, vvec3<W>{-P.x * invP, -P.y * invP, -P.z * invP},
                              vvec3<W>{F(0.0f), F(0.0f), F(1.0f)});
    const EyePointLight* points = lights.points.data();
    const std::size_t pointCount = lights.points.size();
    for (std::size_t j = 0; j < pointCount; ++j) {
        const EyePointLight& light = points[j];
        const vvec3<W> toLight = {F(light.position.x) - P.x, F(light.position.y) - P.y, F(light.position.z) - P.z};
        const F d2 = dot(toLight, toLight);
        const vbool<W> valid = d2 > F(0.0f);
        const F invD = rsqrt(select(valid, d2, F(1.0f)));
        const F d = d2 * invD;
        const F fatt = min(F(1.0f) / madd(madd(F(light.c3), d, F(light.c2)), d, F(light.c1)), F(1.0f));
        addLight(m, N, toLight * invD, V, fatt, light.intensity, valid, I);
    }
    const EyeDirectionalLight* directionals = lights.directionals.data();
    const std::size_t directionalCount = lights.directionals.size();
    for (std::size_t j = 0; j < directionalCount; ++j) {
        const EyeDirectionalLight& light = directionals[j];
        const vvec3<W> L = {F(light.towardsLight.x), F(light.towardsLight.y), F(light.towardsLight.z)};
        addLight(m, N, L, V, F(1.0f), light.intensity, vbool<W>(true), I);
    }
    return I;
}

} // namespace phongrast::PHONGRAST_ISA_NAMESPACE

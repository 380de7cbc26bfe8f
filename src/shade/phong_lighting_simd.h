// The illumination equation of shade/phong_lighting.h (the definition) for W
// points at once, written once over W on the ISA header included before it.
//
//   I = ke + Ia ka + sum_j fatt_j Ip_j (kd max(N.Lj, 0) + ks max(Rj.V, 0)^n [N.Lj > 0])
//
// Same cases as the scalar code: V = (0, 0, 1) at the eye itself, a point
// light at the lit point adds nothing, fatt = min(1 / (c1 + c2 d + c3 d^2), 1)
// with 1 / 0 = inf clamped to 1. Differences, each far below the 1/255 colour
// tolerance (a relative error e in one term, all terms being >= 0, moves the
// clamped colour by at most e / (1 - e)):
// - lengths use rsqrt and fatt uses rcp, each with one Newton step (relative
//   error < 2^-21); dot products may use FMA;
// - R.V is computed as 2 (N.L)(N.V) - L.V, which is R.V for R = 2 (N.L) N - L
//   without forming R (N.V is shared by all lights);
// - the power is fastPow (simd/vmath.h): relative error <= (n - 1) 2^-24 for
//   an integer n <= 1024, absolute error < 5e-7 otherwise.
#pragma once

#ifndef PHONGRAST_ISA_NAMESPACE
#error "include an ISA header (simd/vfloat*_*.h) before shade/phong_lighting_simd.h"
#endif

#include "phongrast/scene.h"
#include "shade/eye_lights.h"
#include "simd/vmath.h"

namespace phongrast::PHONGRAST_ISA_NAMESPACE {

// What every light of one shadePoints call shares.
template<int W> struct LitPoints {
    vvec3<W> N, V;     // unit normal, unit vector towards the viewer
    vfloat<W> nDotV;
    PowExponent n;
    const Material* material;
};

// Adds fatt Ip (kd N.L + ks (R.V)^n) where N.L > 0, for a unit L (or L = 0,
// which is never lit).
template<int W>
inline void addLight(const LitPoints<W>& s, const vvec3<W>& L, vfloat<W> fatt, const glm::vec3& Ip, vvec3<W>& I)
{
    using F = vfloat<W>;
    const F nDotL = dot(s.N, L);
    const vbool<W> lit = nDotL > F(0.0f);
    if (none(lit)) return; // the light is behind every point: no work
    const F rDotV = max(madd(nDotL + nDotL, s.nDotV, -dot(L, s.V)), F(0.0f));
    const F diffuse = select(lit, fatt * nDotL, F(0.0f));
    const F specular = select(lit, fatt * fastPow(rDotV, s.n), F(0.0f));
    // kd Ip and ks Ip are per light: two multiply-adds per channel.
    const glm::vec3 kdIp = s.material->kd * Ip, ksIp = s.material->ks * Ip;
    I.x = madd(diffuse, F(kdIp.x), madd(specular, F(ksIp.x), I.x));
    I.y = madd(diffuse, F(kdIp.y), madd(specular, F(ksIp.y), I.y));
    I.z = madd(diffuse, F(kdIp.z), madd(specular, F(ksIp.z), I.z));
}

// fatt = min(1 / den, 1) with den = c1 + c2 d + c3 d^2 >= 0 (the
// coefficients are validated >= 0), computed as 1 / max(den, 1): the same
// value for den >= 1, and 1 for den < 1 including den = 0 (where the scalar
// 1 / 0 = inf is clamped to 1). The cap at FLT_MAX keeps rcp's Newton step,
// 0 (2 - inf 0), from giving NaN when den overflows; 1 / FLT_MAX ~ 3e-39
// stands for 0 there.
template<int W> inline vfloat<W> attenuation(const EyePointLight& light, vfloat<W> d)
{
    using F = vfloat<W>;
    const F den = madd(madd(F(light.c3), d, F(light.c2)), d, F(light.c1));
    return rcp(min(max(den, F(1.0f)), F(3.40282347e38f)));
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
    LitPoints<W> s;
    s.N = N;
    s.V = select(away, vvec3<W>{-P.x * invP, -P.y * invP, -P.z * invP}, vvec3<W>{F(0.0f), F(0.0f), F(1.0f)});
    s.nDotV = dot(N, s.V);
    s.n = powExponent(m.n);
    s.material = &m;
    const EyePointLight* points = lights.points.data();
    const std::size_t pointCount = lights.points.size();
    for (std::size_t j = 0; j < pointCount; ++j) {
        const EyePointLight& light = points[j];
        const vvec3<W> toLight = {F(light.position.x) - P.x, F(light.position.y) - P.y, F(light.position.z) - P.z};
        // At the light itself toLight = 0, and so L = 0: never lit. d^2 is
        // raised to the smallest normal float so that rsqrt stays finite
        // (closer than 1.1e-19, L is shorter than unit: the float reference
        // has no precision left there either).
        const F d2 = max(dot(toLight, toLight), F(1.17549435e-38f));
        const F invD = rsqrt(d2);
        addLight(s, toLight * invD, attenuation(light, d2 * invD), light.intensity, I);
    }
    const EyeDirectionalLight* directionals = lights.directionals.data();
    const std::size_t directionalCount = lights.directionals.size();
    for (std::size_t j = 0; j < directionalCount; ++j) {
        const EyeDirectionalLight& light = directionals[j];
        const vvec3<W> L = {F(light.towardsLight.x), F(light.towardsLight.y), F(light.towardsLight.z)};
        addLight(s, L, F(1.0f), light.intensity, I);
    }
    return I;
}

} // namespace phongrast::PHONGRAST_ISA_NAMESPACE

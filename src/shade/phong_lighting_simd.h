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
//   an integer n <= 1024, absolute error < 5e-7 otherwise;
// - with per-point kd = ka = c (vertex colours, shadePointsColored), the
//   diffuse and ambient terms are summed before the one product with c:
//   ke + c (Ia + sum fatt Ip N.L) + sum fatt Ip ks (R.V)^n, the same terms
//   in another order.
#pragma once

#ifndef PHONGRAST_ISA_NAMESPACE
#error "include an ISA header (simd/vfloat*_*.h) before shade/phong_lighting_simd.h"
#endif

#include "phongrast/scene.h"
#include "shade/eye_lights.h"
#include "simd/vmath.h"

namespace phongrast::PHONGRAST_ISA_NAMESPACE {

// One light's constants broadcast to W lanes. kd Ip and ks Ip are products
// of the material and the light, the same for every point: formed once here
// (the same float products the per-point code formed), not per vector.
template<int W> struct PointLightLanes {
    vvec3<W> position, kdIp, ksIp;
    vfloat<W> c1, c2, c3;
};
template<int W> struct DirectionalLightLanes {
    vvec3<W> towardsLight, kdIp, ksIp;
};

// A value in every lane (kernels_impl.h adds the overload for a Plane).
template<int W> inline vfloat<W> broadcast(float v) { return vfloat<W>(v); }
template<int W> inline vvec3<W> broadcast(const glm::vec3& v) { return {vfloat<W>(v.x), vfloat<W>(v.y), vfloat<W>(v.z)}; }

// a * b, per component in plain floats: glm's operators, templates outside
// this namespace, would be compiled with this instruction set's flags, and
// the linker could keep that copy for baseline code too.
template<int W> inline vvec3<W> broadcastProduct(const glm::vec3& a, const glm::vec3& b)
{
    return {vfloat<W>(a.x * b.x), vfloat<W>(a.y * b.y), vfloat<W>(a.z * b.z)};
}

// kd: the material's, or 1 for per-point colours (kdIp is then Ip).
template<int W>
inline PointLightLanes<W> pointLightLanes(const glm::vec3& kd, const Material& m, const EyePointLight& light)
{
    return {broadcast<W>(light.position), broadcastProduct<W>(kd, light.intensity), broadcastProduct<W>(m.ks, light.intensity),
            vfloat<W>(light.c1), vfloat<W>(light.c2), vfloat<W>(light.c3)};
}
template<int W>
inline DirectionalLightLanes<W> directionalLightLanes(const glm::vec3& kd, const Material& m,
                                                      const EyeDirectionalLight& light)
{
    return {broadcast<W>(light.towardsLight), broadcastProduct<W>(kd, light.intensity),
            broadcastProduct<W>(m.ks, light.intensity)};
}

// Lights held broadcast in LightingLanes, per kind; the lights after these
// are broadcast on the fly per call, with the same arithmetic (so a colour
// does not depend on where its light was held). Four cover every built-in
// scene and keep the struct a few kB on the stack even at W = 16.
inline constexpr int kLaneLights = 4;

// Everything shadePoints needs that does not depend on the point, for one
// material under one set of lights, broadcast once: built per tile or per
// triangle by the kernels, then reused for every vector lit with that
// material (the kernels' stores to float planes could alias the material's
// and lights' floats, so the compiler cannot hoist these itself).
// EyeFromPixel broadcast: a pixel's lit point (shade/eye_from_pixel.h).
template<int W> struct EyeFromPixelLanes {
    bool perspective;
    vvec3<W> rx, ry;   // perspective
    vfloat<W> shiftX, shiftY;
    vfloat<W> row[3][4]; // affine

    void prepare(const EyeFromPixel& e)
    {
        perspective = e.perspective;
        rx = broadcast<W>(e.rx);
        ry = broadcast<W>(e.ry);
        shiftX = vfloat<W>(e.shift.x);
        shiftY = vfloat<W>(e.shift.y);
        for (int k = 0; k < 3; ++k)
            for (int c = 0; c < 4; ++c) row[k][c] = vfloat<W>(e.row[k][c]);
    }

    // EyeFromPixel::at for W pixels centred at (px, py), at eye depth w
    // (perspective) or window depth d (affine).
    vvec3<W> at(vfloat<W> px, vfloat<W> py, vfloat<W> w, vfloat<W> d) const
    {
        if (perspective)
            return {madd(w, madd(rx.x, px, madd(rx.y, py, rx.z)), shiftX),
                    madd(w, madd(ry.x, px, madd(ry.y, py, ry.z)), shiftY), -w};
        const auto component = [&](int k) { return madd(row[k][0], px, madd(row[k][1], py, madd(row[k][2], d, row[k][3]))); };
        return {component(0), component(1), component(2)};
    }
};

template<int W> struct LightingLanes {
    const Material* material;
    const EyeLights* lights;
    // Prepared for per-point kd = ka (vertex colours, shadePointsColored):
    // base is ke, ambient Ia, and each light's kdIp its Ip.
    bool vertexColors;
    glm::vec3 kd; // the kd the lights' kdIp hold: the material's, or 1
    EyeFromPixelLanes<W> eyeFromPixel;
    vvec3<W> base;    // ke + Ia ka (vertexColors: ke)
    vvec3<W> ambient; // vertexColors: Ia
    PowExponent n;
    int points, directionals;           // lights held below: min(count, kLaneLights)
    std::size_t pointCount, directionalCount; // all the lights
    PointLightLanes<W> point[kLaneLights];
    DirectionalLightLanes<W> directional[kLaneLights];

    // Unset until prepare().
    void prepare(const Material& m, const EyeLights& l, bool colors = false)
    {
        material = &m;
        lights = &l;
        vertexColors = colors;
        eyeFromPixel.prepare(l.eyeFromPixel);
        if (colors) {
            kd = glm::vec3(1.0f);
            base = broadcast<W>(m.ke);
            ambient = broadcast<W>(l.ambient);
        } else {
            kd = m.kd;
            base = {vfloat<W>(m.ke.x + l.ambient.x * m.ka.x), vfloat<W>(m.ke.y + l.ambient.y * m.ka.y),
                    vfloat<W>(m.ke.z + l.ambient.z * m.ka.z)};
        }
        n = powExponent(m.n);
        pointCount = l.points.size();
        directionalCount = l.directionals.size();
        points = int(pointCount < std::size_t(kLaneLights) ? pointCount : std::size_t(kLaneLights));
        directionals = int(directionalCount < std::size_t(kLaneLights) ? directionalCount : std::size_t(kLaneLights));
        for (int j = 0; j < points; ++j) point[j] = pointLightLanes<W>(kd, m, l.points[std::size_t(j)]);
        for (int j = 0; j < directionals; ++j)
            directional[j] = directionalLightLanes<W>(kd, m, l.directionals[std::size_t(j)]);
    }
};

// What every light of one shadePoints call shares.
template<int W> struct LitPoints {
    vvec3<W> N, V;     // unit normal, unit vector towards the viewer
    vfloat<W> nDotV;
};

// Adds fatt Ip (kd N.L + ks (R.V)^n) where N.L > 0, for a unit L (or L = 0,
// which is never lit), with kdIp = kd Ip and ksIp = ks Ip; pow raises to n
// (one of vmath.h's fastPow paths). Colored (per-point kd, kdIp = Ip): the
// diffuse part goes to D instead, to be multiplied by kd once all lights are in.
template<bool Colored, int W, class Pow>
inline void addLight(const LitPoints<W>& s, const Pow& pow, const vvec3<W>& L, vfloat<W> fatt, const vvec3<W>& kdIp,
                     const vvec3<W>& ksIp, vvec3<W>& I, vvec3<W>& D)
{
    using F = vfloat<W>;
    const F nDotL = dot(s.N, L);
    const vbool<W> lit = nDotL > F(0.0f);
    if (none(lit)) return; // the light is behind every point: no work
    const F rDotV = max(madd(nDotL + nDotL, s.nDotV, -dot(L, s.V)), F(0.0f));
    const F diffuse = select(lit, fatt * nDotL, F(0.0f));
    const F specular = select(lit, fatt * pow(rDotV), F(0.0f));
    if constexpr (Colored) {
        D.x = madd(diffuse, kdIp.x, D.x), D.y = madd(diffuse, kdIp.y, D.y), D.z = madd(diffuse, kdIp.z, D.z);
        I.x = madd(specular, ksIp.x, I.x), I.y = madd(specular, ksIp.y, I.y), I.z = madd(specular, ksIp.z, I.z);
    } else {
        I.x = madd(diffuse, kdIp.x, madd(specular, ksIp.x, I.x));
        I.y = madd(diffuse, kdIp.y, madd(specular, ksIp.y, I.y));
        I.z = madd(diffuse, kdIp.z, madd(specular, ksIp.z, I.z));
    }
}

// fatt = min(1 / den, 1) with den = c1 + c2 d + c3 d^2 >= 0 (the
// coefficients are validated >= 0), computed as 1 / max(den, 1): the same
// value for den >= 1, and 1 for den < 1 including den = 0 (where the scalar
// 1 / 0 = inf is clamped to 1). The cap at FLT_MAX keeps rcp's Newton step,
// 0 (2 - inf 0), from giving NaN when den overflows; 1 / FLT_MAX ~ 3e-39
// stands for 0 there.
template<int W> inline vfloat<W> attenuation(const PointLightLanes<W>& light, vfloat<W> d)
{
    using F = vfloat<W>;
    const F den = madd(madd(light.c3, d, light.c2), d, light.c1);
    return rcp(min(max(den, F(1.0f)), F(3.40282347e38f)));
}

template<bool Colored, int W, class Pow>
inline void addPointLight(const LitPoints<W>& s, const Pow& pow, const vvec3<W>& P, const PointLightLanes<W>& light,
                          vvec3<W>& I, vvec3<W>& D)
{
    using F = vfloat<W>;
    const vvec3<W> toLight = light.position - P;
    // At the light itself toLight = 0, and so L = 0: never lit. d^2 is
    // raised to the smallest normal float so that rsqrt stays finite
    // (closer than 1.1e-19, L is shorter than unit: the float reference
    // has no precision left there either).
    const F d2 = max(dot(toLight, toLight), F(1.17549435e-38f));
    const F invD = rsqrt(d2);
    addLight<Colored>(s, pow, toLight * invD, attenuation(light, d2 * invD), light.kdIp, light.ksIp, I, D);
}

template<bool Colored, int W, class Pow>
inline void addDirectionalLight(const LitPoints<W>& s, const Pow& pow, const DirectionalLightLanes<W>& light,
                                vvec3<W>& I, vvec3<W>& D)
{
    addLight<Colored>(s, pow, light.towardsLight, vfloat<W>(1.0f), light.kdIp, light.ksIp, I, D);
}

// shadePoints with the power's path chosen (pow); Colored: kd = ka = color
// per point, c prepared for it (LightingLanes::vertexColors).
template<bool Colored, int W, class Pow>
inline vvec3<W> shadePointsWith(const LightingLanes<W>& c, const Pow& pow, const vvec3<W>& P, const vvec3<W>& N,
                                const vvec3<W>& color)
{
    using F = vfloat<W>;
    vvec3<W> I = c.base;
    vvec3<W> D; // Colored: Ia + sum fatt Ip N.L, the factor of kd = ka
    if constexpr (Colored) D = c.ambient;
    const F p2 = dot(P, P);
    const vbool<W> away = p2 > F(0.0f);
    const F invP = rsqrt(select(away, p2, F(1.0f)));
    LitPoints<W> s;
    s.N = N;
    s.V = select(away, vvec3<W>{-P.x * invP, -P.y * invP, -P.z * invP}, vvec3<W>{F(0.0f), F(0.0f), F(1.0f)});
    s.nDotV = dot(N, s.V);
    for (int j = 0; j < c.points; ++j) addPointLight<Colored>(s, pow, P, c.point[j], I, D);
    for (int j = 0; j < c.directionals; ++j) addDirectionalLight<Colored>(s, pow, c.directional[j], I, D);
    // Lights beyond kLaneLights (rare): broadcast here, the same arithmetic.
    for (std::size_t j = std::size_t(c.points); j < c.pointCount; ++j)
        addPointLight<Colored>(s, pow, P, pointLightLanes<W>(c.kd, *c.material, c.lights->points[j]), I, D);
    for (std::size_t j = std::size_t(c.directionals); j < c.directionalCount; ++j)
        addDirectionalLight<Colored>(s, pow, directionalLightLanes<W>(c.kd, *c.material, c.lights->directionals[j]), I,
                                     D);
    if constexpr (Colored) I = {madd(color.x, D.x, I.x), madd(color.y, D.y, I.y), madd(color.z, D.z, I.z)};
    return I;
}

// P: eye-space positions, N: unit eye-space normals. Unclamped RGB.
template<int W> inline vvec3<W> shadePoints(const LightingLanes<W>& c, const vvec3<W>& P, const vvec3<W>& N)
{
    return withPow<W>(c.n, [&](const auto& pow) { return shadePointsWith<false>(c, pow, P, N, N); });
}

// The same with kd = ka = color per point (vertex colours), for c prepared
// with vertexColors.
template<int W>
inline vvec3<W> shadePointsColored(const LightingLanes<W>& c, const vvec3<W>& P, const vvec3<W>& N,
                                   const vvec3<W>& color)
{
    return withPow<W>(c.n, [&](const auto& pow) { return shadePointsWith<true>(c, pow, P, N, color); });
}

} // namespace phongrast::PHONGRAST_ISA_NAMESPACE

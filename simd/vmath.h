// Math written once over the width W, on the types of the ISA header included
// before it (it opens that ISA's namespace): 3-vectors of lanes, and the fast
// logarithm, exponential and power used by the specular term.
//
// Error bounds (tested in tests/test_simd_ops.cpp against double precision):
// - fastLog(x), x normal and > 0: Cephes logf polynomial on the mantissa in
//   [sqrt(1/2), sqrt(2)): absolute error <= 2^-22 |ln x| + 2^-24, i.e. a few
//   ulp.
// - fastExp(y), y in [-87.3, 88]: Cephes expf, relative error <= 2^-22.
//   Below -87.3 the result is flushed to 0 (true value < 1.2e-38).
// - fastPow(x, n) for x in [0, 1] and a uniform n >= 1 takes one of two
//   paths, chosen once per call (PowExponent), never per lane:
//   * n an integer in [1, kMaxSquaringExponent = 1024]: repeated squaring,
//     floor(log2 n) squarings and popcount(n) - 1 multiplies by x (n = 32:
//     5 multiplies, n = 1023: 18). Every multiply rounds once, and a squaring
//     doubles the relative error it is given, so by induction on the bits the
//     result is x^n (1 + e) with |e| <= gamma(n - 1) = (n - 1) u / (1 - (n - 1) u),
//     u = 2^-24 (Higham, "Accuracy and Stability", section 3.1): relative
//     error <= 6.1e-5 for n <= 1024, absolute <= 6.1e-5 as x^n <= 1. Results
//     below the smallest normal float add at most ~1e-38 absolute.
//   * otherwise exp(n ln x): with t = n |ln x|, e^-t carries a relative error
//     of about t 2^-22 + 2^-22, so the absolute error is at most
//     max_t e^-t (t + 1) 2^-22 = 2^-22 ~ 2.4e-7 independent of n (up to the
//     rounding of n ln x, included in the test; tested bound 5e-7 for n up
//     to 1e6).
//   Every term of the illumination equation is >= 0, so a relative error e
//   in one term moves the colour, clamped to [0, 1], by at most e / (1 - e)
//   whatever ks Ip is: both paths stay far below the 1/255 tolerance.
//   x = 0 gives 0 (like std::pow).
#pragma once

#ifndef PHONGRAST_ISA_NAMESPACE
#error "include an ISA header (simd/vfloat*_*.h) before simd/vmath.h"
#endif

#include <bit>
#include <cmath>
#include <cstdint>

namespace phongrast::PHONGRAST_ISA_NAMESPACE {

template<int W> struct vvec3 {
    vfloat<W> x, y, z;
};
template<int W> inline vvec3<W> operator+(const vvec3<W>& a, const vvec3<W>& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
template<int W> inline vvec3<W> operator-(const vvec3<W>& a, const vvec3<W>& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
template<int W> inline vvec3<W> operator*(const vvec3<W>& a, vfloat<W> s) { return {a.x * s, a.y * s, a.z * s}; }
template<int W> inline vfloat<W> dot(const vvec3<W>& a, const vvec3<W>& b) { return madd(a.x, b.x, madd(a.y, b.y, a.z * b.z)); }
template<int W> inline vvec3<W> select(vbool<W> m, const vvec3<W>& t, const vvec3<W>& f)
{
    return {select(m, t.x, f.x), select(m, t.y, f.y), select(m, t.z, f.z)};
}
// b0 a0 + b1 a1 + b2 a2 for three per-vertex scalars a (broadcast).
template<int W> inline vfloat<W> interpolate(vfloat<W> b0, vfloat<W> b1, vfloat<W> b2, float a0, float a1, float a2)
{
    return madd(b0, vfloat<W>(a0), madd(b1, vfloat<W>(a1), b2 * vfloat<W>(a2)));
}

// Natural logarithm for normal x > 0 (Cephes logf).
template<int W> inline vfloat<W> fastLog(vfloat<W> x)
{
    using F = vfloat<W>;
    using I = vint<W>;
    const I bitsX = asInt(x);
    I e = srl(bitsX, 23) - I(127);
    F m = asFloat((bitsX & I(0x007fffff)) | I(0x3f800000)); // mantissa in [1, 2)
    const vbool<W> high = m > F(1.41421356f);               // move to [sqrt(1/2), sqrt(2))
    m = select(high, m * F(0.5f), m);
    e = select(high, e + I(1), e);
    const F fe = toFloat(e);
    const F t = m - F(1.0f); // exact (Sterbenz)
    const F z = t * t;
    F p(7.0376836292e-2f);
    p = madd(p, t, F(-1.1514610310e-1f));
    p = madd(p, t, F(1.1676998740e-1f));
    p = madd(p, t, F(-1.2420140846e-1f));
    p = madd(p, t, F(1.4249322787e-1f));
    p = madd(p, t, F(-1.6668057665e-1f));
    p = madd(p, t, F(2.0000714765e-1f));
    p = madd(p, t, F(-2.4999993993e-1f));
    p = madd(p, t, F(3.3333331174e-1f));
    F y = p * t * z;
    y = madd(fe, F(-2.12194440e-4f), y); // ln 2 split in two for the exponent
    y = nmadd(F(0.5f), z, y);
    return madd(fe, F(0.693359375f), t + y);
}

// e^y (Cephes expf); 0 below -87.3, clamped above 88.
template<int W> inline vfloat<W> fastExp(vfloat<W> y)
{
    using F = vfloat<W>;
    const vbool<W> tiny = y < F(-87.3f);
    const F x0 = min(max(y, F(-87.3f)), F(88.0f));
    const F k = round(x0 * F(1.44269504088896341f)); // y = k ln 2 + r, |r| <= ln 2 / 2
    F r = nmadd(k, F(0.693359375f), x0);
    r = nmadd(k, F(-2.12194440e-4f), r);
    const F z = r * r;
    F p(1.9875691500e-4f);
    p = madd(p, r, F(1.3981999507e-3f));
    p = madd(p, r, F(8.3334519073e-3f));
    p = madd(p, r, F(4.1665795894e-2f));
    p = madd(p, r, F(1.6666665459e-1f));
    p = madd(p, r, F(5.0000001201e-1f));
    const F e = madd(p, z, r) + F(1.0f);
    const F scale = asFloat((toInt(k) + vint<W>(127)) << 23); // 2^k, k in [-126, 127]
    return select(tiny, F(0.0f), e * scale);
}

// x^n for x in [0, ~1] (a clamped cosine) and n >= 0 as exp(n ln x); 0 for
// x <= 0.
template<int W> inline vfloat<W> powByExpLog(vfloat<W> x, float n)
{
    using F = vfloat<W>;
    // Below the smallest normal float the result is below 1.2e-38 for n >= 1
    // (and fastLog needs a normal argument).
    const vbool<W> positive = x >= F(1.17549435e-38f);
    const F safe = select(positive, x, F(1.0f));
    return select(positive, fastExp(F(n) * fastLog(safe)), F(0.0f));
}

// x^n for an integer n >= 1, left to right over the bits of n below its
// highest, firstBit = bit_floor(n) / 2 (0 for n = 1). The loop runs on the
// scalar n, the same for every lane.
template<int W> inline vfloat<W> powBySquaring(vfloat<W> x, std::uint32_t n, std::uint32_t firstBit)
{
    vfloat<W> r = x;
    for (std::uint32_t bit = firstBit; bit != 0; bit >>= 1) {
        r = r * r;
        if (n & bit) r = r * x;
    }
    return r;
}

// Above this, repeated squaring would lose more than the 6.1e-5 relative
// error stated in the header (it grows like (n - 1) 2^-24).
inline constexpr std::uint32_t kMaxSquaringExponent = 1024;

// A uniform exponent sorted once, outside the lane math.
struct PowExponent {
    float n;
    std::uint32_t integer;  // n when n is an integer in [1, kMaxSquaringExponent], else 0
    std::uint32_t firstBit; // bit_floor(integer) / 2: where powBySquaring starts
};
inline PowExponent powExponent(float n)
{
    const bool small = n >= 1.0f && n <= float(kMaxSquaringExponent) && n == std::floor(n);
    const std::uint32_t integer = small ? std::uint32_t(n) : 0u;
    return {n, integer, std::bit_floor(integer) >> 1};
}

// x^(2^k) for k in [0, 10]: the k squarings powBySquaring does for n = 2^k,
// unrolled (one jump, then the multiplies; no test per bit).
template<int W> inline vfloat<W> powByRepeatedSquaring(vfloat<W> x, int k)
{
    switch (k) {
    case 10: x = x * x; [[fallthrough]];
    case 9: x = x * x; [[fallthrough]];
    case 8: x = x * x; [[fallthrough]];
    case 7: x = x * x; [[fallthrough]];
    case 6: x = x * x; [[fallthrough]];
    case 5: x = x * x; [[fallthrough]];
    case 4: x = x * x; [[fallthrough]];
    case 3: x = x * x; [[fallthrough]];
    case 2: x = x * x; [[fallthrough]];
    case 1: x = x * x; [[fallthrough]];
    default: break;
    }
    return x;
}

// fastPow's paths as callables x -> x^n for one uniform n.
template<int W> struct PowPowerOfTwo {
    int k; // n = 2^k
    vfloat<W> operator()(vfloat<W> x) const { return powByRepeatedSquaring(x, k); }
};
template<int W> struct PowInteger {
    std::uint32_t n, firstBit;
    vfloat<W> operator()(vfloat<W> x) const { return powBySquaring(x, n, firstBit); }
};
template<int W> struct PowExpLog {
    float n;
    vfloat<W> operator()(vfloat<W> x) const { return powByExpLog(x, n); }
};

// Calls body(pow) with the path of e: a caller that raises many vectors to
// one exponent picks the path once, and its loop then holds only that
// path's code and constants. A power of two is the integer path without its
// per-bit tests (the same multiplies, so the same results).
template<int W, class Body> inline decltype(auto) withPow(const PowExponent& e, Body&& body)
{
    if (e.integer == 0) return body(PowExpLog<W>{e.n});
    if ((e.integer & (e.integer - 1)) == 0) return body(PowPowerOfTwo<W>{std::countr_zero(e.integer)});
    return body(PowInteger<W>{e.integer, e.firstBit});
}

template<int W> inline vfloat<W> fastPow(vfloat<W> x, const PowExponent& e)
{
    return withPow<W>(e, [&](const auto& pow) { return pow(x); });
}
template<int W> inline vfloat<W> fastPow(vfloat<W> x, float n) { return fastPow(x, powExponent(n)); }

} // namespace phongrast::PHONGRAST_ISA_NAMESPACE

// W = 1: the vector types as plain scalars (thin wrappers over float,
// int32_t and bool, so that kernels written over W compile unchanged), in
// namespace phongrast::scalar. Conventions: see simd/vtypes.h.
//
// Precision: sqrt, rsqrt = 1 / sqrt and rcp = 1 / x are correctly rounded
// IEEE operations here (no estimate instructions), so W = 1 is the most
// accurate width.
#pragma once

#if defined(__AVX__)
#error "simd/vfloat1_scalar.h is the baseline x86-64 path: compile it without -mavx/-mavx2/-mavx512*"
#endif
#ifdef PHONGRAST_ISA_NAMESPACE
#error "one ISA header per translation unit"
#endif
#define PHONGRAST_ISA_NAMESPACE scalar
#include "simd/vtypes.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace phongrast::scalar {

template<> struct vbool<1> {
    bool m;
    vbool() = default;
    vbool(bool b) : m(b) {}
    static constexpr int size = 1;
};
inline vbool<1> operator&(vbool<1> a, vbool<1> b) { return a.m && b.m; }
inline vbool<1> operator|(vbool<1> a, vbool<1> b) { return a.m || b.m; }
inline vbool<1> operator^(vbool<1> a, vbool<1> b) { return a.m != b.m; }
inline vbool<1> operator!(vbool<1> a) { return !a.m; }
inline vbool<1> andnot(vbool<1> a, vbool<1> b) { return !a.m && b.m; } // !a & b
inline bool any(vbool<1> a) { return a.m; }
inline bool none(vbool<1> a) { return !a.m; }
inline bool all(vbool<1> a) { return a.m; }
inline int popcount(vbool<1> a) { return a.m ? 1 : 0; }
inline unsigned bits(vbool<1> a) { return a.m ? 1u : 0u; } // lane i -> bit i
inline vbool<1> firstLanes(int n) { return n > 0; }      // lanes [0, n)

template<> struct vint<1> {
    std::int32_t m;
    vint() = default;
    vint(std::int32_t v) : m(v) {}
    static constexpr int size = 1;
    static vint load(const std::int32_t* p) { return *p; }
    static vint load(const std::uint32_t* p) { return std::int32_t(*p); }
    static vint iota() { return 0; } // lane i holds i
    void store(std::int32_t* p) const { *p = m; }
    void store(std::uint32_t* p) const { *p = std::uint32_t(m); }
};
// Integer arithmetic wraps (two's complement), as in the vector ISAs.
inline vint<1> operator+(vint<1> a, vint<1> b) { return std::int32_t(std::uint32_t(a.m) + std::uint32_t(b.m)); }
inline vint<1> operator-(vint<1> a, vint<1> b) { return std::int32_t(std::uint32_t(a.m) - std::uint32_t(b.m)); }
inline vint<1> operator*(vint<1> a, vint<1> b) { return std::int32_t(std::uint32_t(a.m) * std::uint32_t(b.m)); }
inline vint<1> operator&(vint<1> a, vint<1> b) { return a.m & b.m; }
inline vint<1> operator|(vint<1> a, vint<1> b) { return a.m | b.m; }
inline vint<1> operator^(vint<1> a, vint<1> b) { return a.m ^ b.m; }
inline vint<1> operator<<(vint<1> a, int n) { return std::int32_t(std::uint32_t(a.m) << n); }
inline vint<1> operator>>(vint<1> a, int n) { return a.m >> n; } // arithmetic
inline vint<1> srl(vint<1> a, int n) { return std::int32_t(std::uint32_t(a.m) >> n); } // logical
inline vbool<1> operator==(vint<1> a, vint<1> b) { return a.m == b.m; }
inline vbool<1> operator!=(vint<1> a, vint<1> b) { return a.m != b.m; }
inline vbool<1> operator<(vint<1> a, vint<1> b) { return a.m < b.m; }
inline vbool<1> operator>(vint<1> a, vint<1> b) { return a.m > b.m; }
inline vint<1> select(vbool<1> m, vint<1> t, vint<1> f) { return m.m ? t : f; }
inline vint<1> min(vint<1> a, vint<1> b) { return a.m < b.m ? a : b; }
inline vint<1> max(vint<1> a, vint<1> b) { return a.m > b.m ? a : b; }

template<> struct vfloat<1> {
    float m;
    vfloat() = default;
    vfloat(float v) : m(v) {}
    static constexpr int size = 1;
    static vfloat load(const float* p) { return *p; }
    void store(float* p) const { *p = m; }
};
inline vfloat<1> operator+(vfloat<1> a, vfloat<1> b) { return a.m + b.m; }
inline vfloat<1> operator-(vfloat<1> a, vfloat<1> b) { return a.m - b.m; }
inline vfloat<1> operator*(vfloat<1> a, vfloat<1> b) { return a.m * b.m; }
inline vfloat<1> operator/(vfloat<1> a, vfloat<1> b) { return a.m / b.m; }
inline vfloat<1> operator-(vfloat<1> a) { return -a.m; }
inline vbool<1> operator<(vfloat<1> a, vfloat<1> b) { return a.m < b.m; }
inline vbool<1> operator<=(vfloat<1> a, vfloat<1> b) { return a.m <= b.m; }
inline vbool<1> operator>(vfloat<1> a, vfloat<1> b) { return a.m > b.m; }
inline vbool<1> operator>=(vfloat<1> a, vfloat<1> b) { return a.m >= b.m; }
inline vbool<1> operator==(vfloat<1> a, vfloat<1> b) { return a.m == b.m; }
inline vbool<1> operator!=(vfloat<1> a, vfloat<1> b) { return a.m != b.m; }
inline vfloat<1> select(vbool<1> m, vfloat<1> t, vfloat<1> f) { return m.m ? t : f; }
inline vfloat<1> min(vfloat<1> a, vfloat<1> b) { return a.m < b.m ? a : b; }
// Across the lanes (the one lane).
inline std::int32_t reduceMin(vint<1> a) { return a.m; }
inline std::int32_t reduceMax(vint<1> a) { return a.m; }
inline std::int32_t reduceAdd(vint<1> a) { return a.m; }
inline float reduceMin(vfloat<1> a) { return a.m; }
inline vfloat<1> max(vfloat<1> a, vfloat<1> b) { return a.m > b.m ? a : b; }
// No FMA at baseline: a b + c with two roundings.
inline vfloat<1> madd(vfloat<1> a, vfloat<1> b, vfloat<1> c) { return a.m * b.m + c.m; }
inline vfloat<1> nmadd(vfloat<1> a, vfloat<1> b, vfloat<1> c) { return c.m - a.m * b.m; } // c - a b
inline vfloat<1> sqrt(vfloat<1> a) { return std::sqrt(a.m); }
inline vfloat<1> rsqrt(vfloat<1> a) { return 1.0f / std::sqrt(a.m); }
inline vfloat<1> rcp(vfloat<1> a) { return 1.0f / a.m; }
inline vfloat<1> abs(vfloat<1> a) { return std::fabs(a.m); }
inline vfloat<1> floor(vfloat<1> a) { return std::floor(a.m); }
inline vfloat<1> round(vfloat<1> a) { return std::nearbyint(a.m); } // to nearest even
inline vfloat<1> toFloat(vint<1> a) { return float(a.m); }
inline vint<1> toInt(vfloat<1> a) { return std::int32_t(a.m); } // truncates; in range only
inline vint<1> asInt(vfloat<1> a) { std::int32_t i; __builtin_memcpy(&i, &a.m, 4); return i; }
inline vfloat<1> asFloat(vint<1> a) { float f; __builtin_memcpy(&f, &a.m, 4); return f; }

// Masked memory access: lanes outside the mask are neither read nor written
// (loads give 0 there).
inline vfloat<1> maskedLoad(vbool<1> m, const float* p) { return m.m ? *p : 0.0f; }
inline vint<1> maskedLoad(vbool<1> m, const std::uint32_t* p) { return m.m ? std::int32_t(*p) : 0; }
inline void maskedStore(vbool<1> m, float* p, vfloat<1> v) { if (m.m) *p = v.m; }
inline void maskedStore(vbool<1> m, std::uint32_t* p, vint<1> v) { if (m.m) *p = std::uint32_t(v.m); }

// storeWhere: p[i] = v[i] in the lanes of m, the others as they were; old
// is p's vector as the caller loaded it. A select and a store, no
// branch.
inline void storeWhere(vbool<1> m, float* p, vfloat<1> v, vfloat<1> old) { select(m, v, old).store(p); }
inline void storeWhere(vbool<1> m, std::uint32_t* p, vint<1> v, vint<1> old) { select(m, v, old).store(p); }

// Gathers: lane i reads p[index_i] (indices in elements, >= 0 and < 2^29 so
// that the byte offset fits int32); gatherBytes reads the byte p[index_i]
// (through a 4-byte load: p must be readable 3 bytes past the last index).
inline vint<1> gather(const std::int32_t* p, vint<1> index) { return p[index.m]; }
inline vint<1> gather(const std::uint32_t* p, vint<1> index) { return std::int32_t(p[index.m]); }
inline vint<1> gatherBytes(const std::uint8_t* p, vint<1> index) { return p[index.m]; }
inline vfloat<1> gather(const float* p, vint<1> index) { return p[index.m]; }

// loadTriples: 3 W packed words p[0 .. 3W) as three vectors, lane i of
// v[j] holding p[3 i + j] (W index triangles, say): three loads and a
// shuffle instead of three gathers.
inline void loadTriples(const std::uint32_t* p, vint<1> v[3])
{
    for (int j = 0; j < 3; ++j) v[j] = std::int32_t(p[j]);
}
inline void loadTriples(const float* p, vfloat<1> v[3])
{
    for (int j = 0; j < 3; ++j) v[j] = p[j];
}

// storeTriples: p[3 i + j] = v[j] lane i (the SIMD headers interleave W).
inline void storeTriples(float* p, vfloat<1> a, vfloat<1> b, vfloat<1> c)
{
    a.store(p), b.store(p + 1), c.store(p + 2);
}

// transposeRows16: rows[k][j] = lane k of v[j] (the SIMD headers transpose
// W lanes).
inline void transposeRows16(const vint<1> v[16], std::uint32_t (*rows)[16])
{
    for (int j = 0; j < 16; ++j) rows[0][j] = std::uint32_t(v[j].m);
}

// storeQuads: p[4 i + j] = lane i of plane j (a, b, c, d), j < 4 (the SIMD
// headers transpose W); by memcpy: the words may hold integers.
inline void storeQuads(float* p, vfloat<1> a, vfloat<1> b, vfloat<1> c, vfloat<1> d)
{
    __builtin_memcpy(p, &a.m, 4), __builtin_memcpy(p + 1, &b.m, 4);
    __builtin_memcpy(p + 2, &c.m, 4), __builtin_memcpy(p + 3, &d.m, 4);
}

// storeRecords13: p[13 i + j] = v[j] lane i, j < 13 (the SIMD headers
// transpose W).
inline void storeRecords13(float* p, const vfloat<1> v[13])
{
    for (int j = 0; j < 13; ++j) v[j].store(p + j);
}

// packBytes: lane i = c0[i] | c1[i] << 8 | c2[i] << 16 | c3[i] << 24, each
// c saturated to [0, 255] first (below 0 gives 0, above 255 gives 255): four
// channels of 8-bit pixels.
inline vint<1> packBytes(vint<1> c0, vint<1> c1, vint<1> c2, vint<1> c3)
{
    const auto byte = [](vint<1> c) { return std::uint32_t(std::clamp(c.m, 0, 255)); };
    return vint<1>(std::int32_t(byte(c0) | byte(c1) << 8 | byte(c2) << 16 | byte(c3) << 24));
}

// storeBytes: p[i] = the low byte of lane i (std::uint8_t(lane), truncating).
inline void storeBytes(std::uint8_t* p, vint<1> v) { *p = std::uint8_t(v.m); }

// loadRows4 / storeRows4 (see the SIMD headers): lane k is
// p[(k / 4) stride + k % 4], here just p[0] (the kernels use them at W >= 4).
inline vfloat<1> loadRows4(const float* p, std::size_t) { return vfloat<1>(*p); }
inline vint<1> loadRows4(const std::uint32_t* p, std::size_t) { return vint<1>(std::int32_t(*p)); }
inline void storeRows4(float* p, std::size_t, vfloat<1> v) { v.store(p); }
inline void storeRows4(std::uint32_t* p, std::size_t, vint<1> v) { v.store(p); }

// storeRows4Where: storeRows4 of v in the lanes of m, the others as they
// were; old is the window as the caller loaded it (loadRows4). A select and
// storeRows4.
inline void storeRows4Where(vbool<1> m, float* p, std::size_t stride, vfloat<1> v, vfloat<1> old)
{
    storeRows4(p, stride, select(m, v, old));
}
inline void storeRows4Where(vbool<1> m, std::uint32_t* p, std::size_t stride, vint<1> v, vint<1> old)
{
    storeRows4(p, stride, select(m, v, old));
}

// gatherQuadsStrided: lane i of v[j] reads p[stride index_i + j], j < 4:
// W runs of 16 bytes (a ScreenVertex at stride 4, a ClipVertex's eye
// position at 13) by one 16-byte load each and a transpose, instead of four
// gathers.
inline void gatherQuadsStrided(const float* p, vint<1> index, std::size_t stride, vfloat<1> v[4])
{
    for (int j = 0; j < 4; ++j) { // by memcpy: the words may hold integers
        float f;
        __builtin_memcpy(&f, p + stride * std::size_t(index.m) + std::size_t(j), 4);
        v[j] = f;
    }
}
// gatherQuads: the records packed, stride 4.
inline void gatherQuads(const float* p, vint<1> index, vfloat<1> v[4]) { gatherQuadsStrided(p, index, 4, v); }

// Doubles, for set-up's exact plane arithmetic (geometry/triangle_setup.cpp
// computes the same values one triangle at a time): N = size lanes, loaded
// from int32 or float (exact conversions) and stored rounded to float. No
// FMA: every product and sum is rounded on its own, as in the scalar code.
struct vdouble {
    double m;
    vdouble() = default;
    vdouble(double v) : m(v) {}
    static constexpr int size = 1;
    static vdouble load(const std::int32_t* p) { return double(*p); }
    static vdouble load(const float* p) { return double(*p); }
    void storeFloat(float* p) const { *p = float(m); }
};
inline vdouble operator+(vdouble a, vdouble b) { return a.m + b.m; }
inline vdouble operator*(vdouble a, vdouble b) { return a.m * b.m; }
inline vdouble operator/(vdouble a, vdouble b) { return a.m / b.m; }

} // namespace phongrast::scalar

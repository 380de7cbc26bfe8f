// W = 4 on SSE4.1: vbool<4>, vint<4>, vfloat<4> in namespace phongrast::sse4.
// Conventions: see simd/vtypes.h. Masks are all-ones/all-zeros float lanes.
//
// Precision: rsqrt and rcp start from RSQRTPS / RCPPS (relative error
// <= 1.5 2^-12) and take one Newton-Raphson step, which squares the error:
// about 3.4 2^-24 plus the step's own rounding, below 2^-21 relative.
#pragma once

#ifndef __SSE4_1__
#error "simd/vfloat4_sse4.h needs -msse4.1: include it only from *.sse4.cpp files"
#endif
#ifdef PHONGRAST_ISA_NAMESPACE
#error "one ISA header per translation unit"
#endif
#define PHONGRAST_ISA_NAMESPACE sse4
#include "simd/vtypes.h"

#include <smmintrin.h>

#include <cstddef>
#include <cstdint>

namespace phongrast::sse4 {

template<> struct vbool<4> {
    __m128 m;
    vbool() = default;
    explicit vbool(__m128 v) : m(v) {}
    vbool(bool b) : m(_mm_castsi128_ps(_mm_set1_epi32(b ? -1 : 0))) {}
    static constexpr int size = 4;
};
inline vbool<4> operator&(vbool<4> a, vbool<4> b) { return vbool<4>(_mm_and_ps(a.m, b.m)); }
inline vbool<4> operator|(vbool<4> a, vbool<4> b) { return vbool<4>(_mm_or_ps(a.m, b.m)); }
inline vbool<4> operator^(vbool<4> a, vbool<4> b) { return vbool<4>(_mm_xor_ps(a.m, b.m)); }
inline vbool<4> operator!(vbool<4> a) { return vbool<4>(_mm_xor_ps(a.m, vbool<4>(true).m)); }
inline vbool<4> andnot(vbool<4> a, vbool<4> b) { return vbool<4>(_mm_andnot_ps(a.m, b.m)); } // !a & b
inline unsigned bits(vbool<4> a) { return unsigned(_mm_movemask_ps(a.m)); } // lane i -> bit i
inline bool any(vbool<4> a) { return bits(a) != 0; }
inline bool none(vbool<4> a) { return bits(a) == 0; }
inline bool all(vbool<4> a) { return bits(a) == 0xfu; }
inline int popcount(vbool<4> a) { return __builtin_popcount(bits(a)); }
inline vbool<4> firstLanes(int n) // lanes [0, n)
{
    return vbool<4>(_mm_castsi128_ps(_mm_cmpgt_epi32(_mm_set1_epi32(n), _mm_set_epi32(3, 2, 1, 0))));
}

template<> struct vint<4> {
    __m128i m;
    vint() = default;
    explicit vint(__m128i v) : m(v) {}
    vint(std::int32_t v) : m(_mm_set1_epi32(v)) {}
    static constexpr int size = 4;
    static vint load(const std::int32_t* p) { return vint(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p))); }
    static vint load(const std::uint32_t* p) { return vint(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p))); }
    static vint iota() { return vint(_mm_set_epi32(3, 2, 1, 0)); }
    void store(std::int32_t* p) const { _mm_storeu_si128(reinterpret_cast<__m128i*>(p), m); }
    void store(std::uint32_t* p) const { _mm_storeu_si128(reinterpret_cast<__m128i*>(p), m); }
};
inline vint<4> operator+(vint<4> a, vint<4> b) { return vint<4>(_mm_add_epi32(a.m, b.m)); }
inline vint<4> operator-(vint<4> a, vint<4> b) { return vint<4>(_mm_sub_epi32(a.m, b.m)); }
inline vint<4> operator*(vint<4> a, vint<4> b) { return vint<4>(_mm_mullo_epi32(a.m, b.m)); }
inline vint<4> operator&(vint<4> a, vint<4> b) { return vint<4>(_mm_and_si128(a.m, b.m)); }
inline vint<4> operator|(vint<4> a, vint<4> b) { return vint<4>(_mm_or_si128(a.m, b.m)); }
inline vint<4> operator^(vint<4> a, vint<4> b) { return vint<4>(_mm_xor_si128(a.m, b.m)); }
inline vint<4> operator<<(vint<4> a, int n) { return vint<4>(_mm_slli_epi32(a.m, n)); }
inline vint<4> operator>>(vint<4> a, int n) { return vint<4>(_mm_srai_epi32(a.m, n)); } // arithmetic
inline vint<4> srl(vint<4> a, int n) { return vint<4>(_mm_srli_epi32(a.m, n)); }        // logical
inline vbool<4> operator==(vint<4> a, vint<4> b) { return vbool<4>(_mm_castsi128_ps(_mm_cmpeq_epi32(a.m, b.m))); }
inline vbool<4> operator!=(vint<4> a, vint<4> b) { return !(a == b); }
inline vbool<4> operator<(vint<4> a, vint<4> b) { return vbool<4>(_mm_castsi128_ps(_mm_cmplt_epi32(a.m, b.m))); }
inline vbool<4> operator>(vint<4> a, vint<4> b) { return vbool<4>(_mm_castsi128_ps(_mm_cmpgt_epi32(a.m, b.m))); }
inline vint<4> select(vbool<4> m, vint<4> t, vint<4> f)
{
    return vint<4>(_mm_castps_si128(_mm_blendv_ps(_mm_castsi128_ps(f.m), _mm_castsi128_ps(t.m), m.m)));
}
inline vint<4> min(vint<4> a, vint<4> b) { return vint<4>(_mm_min_epi32(a.m, b.m)); }
inline vint<4> max(vint<4> a, vint<4> b) { return vint<4>(_mm_max_epi32(a.m, b.m)); }

template<> struct vfloat<4> {
    __m128 m;
    vfloat() = default;
    explicit vfloat(__m128 v) : m(v) {}
    vfloat(float v) : m(_mm_set1_ps(v)) {}
    static constexpr int size = 4;
    static vfloat load(const float* p) { return vfloat(_mm_loadu_ps(p)); }
    void store(float* p) const { _mm_storeu_ps(p, m); }
};
inline vfloat<4> operator+(vfloat<4> a, vfloat<4> b) { return vfloat<4>(_mm_add_ps(a.m, b.m)); }
inline vfloat<4> operator-(vfloat<4> a, vfloat<4> b) { return vfloat<4>(_mm_sub_ps(a.m, b.m)); }
inline vfloat<4> operator*(vfloat<4> a, vfloat<4> b) { return vfloat<4>(_mm_mul_ps(a.m, b.m)); }
inline vfloat<4> operator/(vfloat<4> a, vfloat<4> b) { return vfloat<4>(_mm_div_ps(a.m, b.m)); }
inline vfloat<4> operator-(vfloat<4> a) { return vfloat<4>(_mm_xor_ps(a.m, _mm_set1_ps(-0.0f))); }
inline vbool<4> operator<(vfloat<4> a, vfloat<4> b) { return vbool<4>(_mm_cmplt_ps(a.m, b.m)); }
inline vbool<4> operator<=(vfloat<4> a, vfloat<4> b) { return vbool<4>(_mm_cmple_ps(a.m, b.m)); }
inline vbool<4> operator>(vfloat<4> a, vfloat<4> b) { return vbool<4>(_mm_cmpgt_ps(a.m, b.m)); }
inline vbool<4> operator>=(vfloat<4> a, vfloat<4> b) { return vbool<4>(_mm_cmpge_ps(a.m, b.m)); }
inline vbool<4> operator==(vfloat<4> a, vfloat<4> b) { return vbool<4>(_mm_cmpeq_ps(a.m, b.m)); }
inline vbool<4> operator!=(vfloat<4> a, vfloat<4> b) { return vbool<4>(_mm_cmpneq_ps(a.m, b.m)); }
inline vfloat<4> select(vbool<4> m, vfloat<4> t, vfloat<4> f) { return vfloat<4>(_mm_blendv_ps(f.m, t.m, m.m)); }
inline vfloat<4> min(vfloat<4> a, vfloat<4> b) { return vfloat<4>(_mm_min_ps(a.m, b.m)); }
// Across the lanes: the least, the greatest, the (wrapping) sum; pairs,
// then the last two.
inline std::int32_t reduceMin(vint<4> a)
{
    const __m128i v = _mm_min_epi32(a.m, _mm_shuffle_epi32(a.m, _MM_SHUFFLE(1, 0, 3, 2)));
    return _mm_cvtsi128_si32(_mm_min_epi32(v, _mm_shuffle_epi32(v, _MM_SHUFFLE(2, 3, 0, 1))));
}
inline std::int32_t reduceMax(vint<4> a)
{
    const __m128i v = _mm_max_epi32(a.m, _mm_shuffle_epi32(a.m, _MM_SHUFFLE(1, 0, 3, 2)));
    return _mm_cvtsi128_si32(_mm_max_epi32(v, _mm_shuffle_epi32(v, _MM_SHUFFLE(2, 3, 0, 1))));
}
inline std::int32_t reduceAdd(vint<4> a)
{
    const __m128i v = _mm_add_epi32(a.m, _mm_shuffle_epi32(a.m, _MM_SHUFFLE(1, 0, 3, 2)));
    return _mm_cvtsi128_si32(_mm_add_epi32(v, _mm_shuffle_epi32(v, _MM_SHUFFLE(2, 3, 0, 1))));
}
inline float reduceMin(vfloat<4> a)
{
    const __m128 v = _mm_min_ps(a.m, _mm_shuffle_ps(a.m, a.m, _MM_SHUFFLE(1, 0, 3, 2)));
    return _mm_cvtss_f32(_mm_min_ps(v, _mm_shuffle_ps(v, v, _MM_SHUFFLE(2, 3, 0, 1))));
}
inline vfloat<4> max(vfloat<4> a, vfloat<4> b) { return vfloat<4>(_mm_max_ps(a.m, b.m)); }
// SSE4.1 has no FMA: a b + c with two roundings.
inline vfloat<4> madd(vfloat<4> a, vfloat<4> b, vfloat<4> c) { return a * b + c; }
inline vfloat<4> nmadd(vfloat<4> a, vfloat<4> b, vfloat<4> c) { return c - a * b; } // c - a b
inline vfloat<4> sqrt(vfloat<4> a) { return vfloat<4>(_mm_sqrt_ps(a.m)); }
inline vfloat<4> rsqrt(vfloat<4> a)
{
    const vfloat<4> r(_mm_rsqrt_ps(a.m));
    return r * (vfloat<4>(1.5f) - vfloat<4>(0.5f) * a * r * r); // one Newton-Raphson step
}
inline vfloat<4> rcp(vfloat<4> a)
{
    const vfloat<4> r(_mm_rcp_ps(a.m));
    return r * (vfloat<4>(2.0f) - a * r); // one Newton-Raphson step
}
inline vfloat<4> abs(vfloat<4> a) { return vfloat<4>(_mm_andnot_ps(_mm_set1_ps(-0.0f), a.m)); }
inline vfloat<4> floor(vfloat<4> a) { return vfloat<4>(_mm_floor_ps(a.m)); }
inline vfloat<4> round(vfloat<4> a) { return vfloat<4>(_mm_round_ps(a.m, _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC)); }
inline vfloat<4> toFloat(vint<4> a) { return vfloat<4>(_mm_cvtepi32_ps(a.m)); }
inline vint<4> toInt(vfloat<4> a) { return vint<4>(_mm_cvttps_epi32(a.m)); } // truncates
inline vint<4> asInt(vfloat<4> a) { return vint<4>(_mm_castps_si128(a.m)); }
inline vfloat<4> asFloat(vint<4> a) { return vfloat<4>(_mm_castsi128_ps(a.m)); }

// Masked memory access: lanes outside the mask are neither read nor written
// (loads give 0 there). SSE has no masked load; MASKMOVDQU is a slow
// non-temporal store, so both go lane by lane.
inline vfloat<4> maskedLoad(vbool<4> m, const float* p)
{
    alignas(16) float v[4] = {0, 0, 0, 0};
    for (unsigned b = bits(m); b; b &= b - 1) v[__builtin_ctz(b)] = p[__builtin_ctz(b)];
    return vfloat<4>::load(v);
}
inline vint<4> maskedLoad(vbool<4> m, const std::uint32_t* p)
{
    alignas(16) std::uint32_t v[4] = {0, 0, 0, 0};
    for (unsigned b = bits(m); b; b &= b - 1) v[__builtin_ctz(b)] = p[__builtin_ctz(b)];
    return vint<4>::load(v);
}
inline void maskedStore(vbool<4> m, float* p, vfloat<4> v)
{
    alignas(16) float s[4];
    v.store(s);
    for (unsigned b = bits(m); b; b &= b - 1) p[__builtin_ctz(b)] = s[__builtin_ctz(b)];
}
inline void maskedStore(vbool<4> m, std::uint32_t* p, vint<4> v)
{
    alignas(16) std::uint32_t s[4];
    v.store(s);
    for (unsigned b = bits(m); b; b &= b - 1) p[__builtin_ctz(b)] = s[__builtin_ctz(b)];
}

// storeWhere: p[i] = v[i] in the lanes of m, the others as they were; old
// is p's vector as the caller loaded it. A blend with old and a whole
// store (SSE's only masked store, maskmovdqu, bypasses the cache).
inline void storeWhere(vbool<4> m, float* p, vfloat<4> v, vfloat<4> old) { select(m, v, old).store(p); }
inline void storeWhere(vbool<4> m, std::uint32_t* p, vint<4> v, vint<4> old) { select(m, v, old).store(p); }

// Gathers: lane i reads p[index_i] (indices in elements, >= 0 and < 2^29 so
// that the byte offset fits int32); gatherBytes reads the byte p[index_i]
// (through a 4-byte load: p must be readable 3 bytes past the last index).
// (SSE has no gather instruction: lane by lane.)
template<class T> inline vint<4> gatherLanes(const T* p, vint<4> index)
{
    alignas(16) std::int32_t i[4], v[4];
    index.store(i);
    for (int k = 0; k < 4; ++k) v[k] = std::int32_t(p[i[k]]);
    return vint<4>::load(v);
}
inline vint<4> gather(const std::int32_t* p, vint<4> index) { return gatherLanes(p, index); }
inline vint<4> gather(const std::uint32_t* p, vint<4> index) { return gatherLanes(p, index); }
inline vint<4> gatherBytes(const std::uint8_t* p, vint<4> index) { return gatherLanes(p, index); }
inline vfloat<4> gather(const float* p, vint<4> index)
{
    alignas(16) std::int32_t i[4];
    alignas(16) float v[4];
    index.store(i);
    for (int k = 0; k < 4; ++k) v[k] = p[i[k]];
    return vfloat<4>::load(v);
}

// loadTriples: 3 W packed words p[0 .. 3W) as three vectors, lane i of
// v[j] holding p[3 i + j] (W index triangles, say): three loads and a
// shuffle instead of three gathers.
inline void loadTriples(const std::uint32_t* p, vint<4> v[3])
{
    const __m128i a = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p));
    const __m128i b = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + 4));
    const __m128i c = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + 8));
    // Word 3 i + j sits at position (3 i + j) mod 4 of a, b or c.
    const __m128i m0 = _mm_blend_epi16(_mm_blend_epi16(a, b, 0x30), c, 0x0c);  // a0 c1 b2 a3
    const __m128i m1 = _mm_blend_epi16(_mm_blend_epi16(a, b, 0xc3), c, 0x30);  // b0 a1 c2 b3
    const __m128i m2 = _mm_blend_epi16(_mm_blend_epi16(a, b, 0x0c), c, 0xc3);  // c0 b1 a2 c3
    v[0] = vint<4>(_mm_shuffle_epi32(m0, _MM_SHUFFLE(1, 2, 3, 0)));
    v[1] = vint<4>(_mm_shuffle_epi32(m1, _MM_SHUFFLE(2, 3, 0, 1)));
    v[2] = vint<4>(_mm_shuffle_epi32(m2, _MM_SHUFFLE(3, 0, 1, 2)));
}

// The same on floats (packed glm::vec3 positions, say), in the float domain.
inline void loadTriples(const float* p, vfloat<4> v[3])
{
    const __m128 a = _mm_loadu_ps(p), b = _mm_loadu_ps(p + 4), c = _mm_loadu_ps(p + 8);
    const __m128 m0 = _mm_blend_ps(_mm_blend_ps(a, b, 0b0100), c, 0b0010); // a0 c1 b2 a3
    const __m128 m1 = _mm_blend_ps(_mm_blend_ps(a, b, 0b1001), c, 0b0100); // b0 a1 c2 b3
    const __m128 m2 = _mm_blend_ps(_mm_blend_ps(a, b, 0b0010), c, 0b1001); // c0 b1 a2 c3
    v[0] = vfloat<4>(_mm_shuffle_ps(m0, m0, _MM_SHUFFLE(1, 2, 3, 0)));
    v[1] = vfloat<4>(_mm_shuffle_ps(m1, m1, _MM_SHUFFLE(2, 3, 0, 1)));
    v[2] = vfloat<4>(_mm_shuffle_ps(m2, m2, _MM_SHUFFLE(3, 0, 1, 2)));
}

// gatherQuadsStrided: lane i of v[j] reads p[stride index_i + j], j < 4:
// W runs of 16 bytes (a ScreenVertex at stride 4, a ClipVertex's eye
// position at 13) by one 16-byte load each and a transpose, instead of four
// gathers.
inline void gatherQuadsStrided(const float* p, vint<4> index, std::size_t stride, vfloat<4> v[4])
{
    alignas(16) std::int32_t i[4];
    index.store(i);
    __m128 r0 = _mm_loadu_ps(p + stride * std::size_t(i[0])), r1 = _mm_loadu_ps(p + stride * std::size_t(i[1]));
    __m128 r2 = _mm_loadu_ps(p + stride * std::size_t(i[2])), r3 = _mm_loadu_ps(p + stride * std::size_t(i[3]));
    _MM_TRANSPOSE4_PS(r0, r1, r2, r3);
    v[0] = vfloat<4>(r0), v[1] = vfloat<4>(r1), v[2] = vfloat<4>(r2), v[3] = vfloat<4>(r3);
}
// gatherQuads: the records packed, stride 4.
inline void gatherQuads(const float* p, vint<4> index, vfloat<4> v[4]) { gatherQuadsStrided(p, index, 4, v); }

// storeTriples: p[3 i + j] = v[j] lane i, i < W: three planes of W values
// interleaved (RGB pixels, say) by permutes instead of 3 W scalar stores.
inline void storeTriples(float* p, vfloat<4> a, vfloat<4> b, vfloat<4> c)
{
    // a0 b0 c0 a1 | b1 c1 a2 b2 | c2 a3 b3 c3
    const __m128 abLow = _mm_unpacklo_ps(a.m, b.m), abHigh = _mm_unpackhi_ps(a.m, b.m);
    const __m128 caLow = _mm_unpacklo_ps(c.m, a.m), caHigh = _mm_unpackhi_ps(c.m, a.m);
    const __m128 bcLow = _mm_unpacklo_ps(b.m, c.m), bcHigh = _mm_unpackhi_ps(b.m, c.m);
    _mm_storeu_ps(p, _mm_shuffle_ps(abLow, caLow, _MM_SHUFFLE(3, 0, 1, 0)));
    _mm_storeu_ps(p + 4, _mm_shuffle_ps(bcLow, abHigh, _MM_SHUFFLE(1, 0, 3, 2)));
    _mm_storeu_ps(p + 8, _mm_shuffle_ps(caHigh, bcHigh, _MM_SHUFFLE(3, 2, 3, 0)));
}

// transposeRows16: rows[k][j] = lane k of v[j], for the 16 vectors v[0 .. 16)
// and every lane k < W: W records of 16 words (a 64-byte line each) built
// from their fields' lanes, by shuffles instead of 16 W scalar moves.
// rows: 64-byte aligned.
inline void transposeRows16(const vint<4> v[16], std::uint32_t (*rows)[16])
{
    for (int g = 0; g < 4; ++g) { // words 4 g .. 4 g + 3 of every record
        const vint<4>* r = v + 4 * g;
        const __m128i t0 = _mm_unpacklo_epi32(r[0].m, r[1].m), t1 = _mm_unpackhi_epi32(r[0].m, r[1].m);
        const __m128i t2 = _mm_unpacklo_epi32(r[2].m, r[3].m), t3 = _mm_unpackhi_epi32(r[2].m, r[3].m);
        _mm_store_si128(reinterpret_cast<__m128i*>(rows[0] + 4 * g), _mm_unpacklo_epi64(t0, t2));
        _mm_store_si128(reinterpret_cast<__m128i*>(rows[1] + 4 * g), _mm_unpackhi_epi64(t0, t2));
        _mm_store_si128(reinterpret_cast<__m128i*>(rows[2] + 4 * g), _mm_unpacklo_epi64(t1, t3));
        _mm_store_si128(reinterpret_cast<__m128i*>(rows[3] + 4 * g), _mm_unpackhi_epi64(t1, t3));
    }
}

// storeQuads: p[4 i + j] = lane i of plane j (a, b, c, d), j < 4: four
// planes as W contiguous 16-byte records (ScreenVertex, say; integer words
// bit-cast to float), the inverse of gatherQuads' transpose.
inline void storeQuads(float* p, vfloat<4> a, vfloat<4> b, vfloat<4> c, vfloat<4> d)
{
    _MM_TRANSPOSE4_PS(a.m, b.m, c.m, d.m);
    _mm_storeu_ps(p, a.m), _mm_storeu_ps(p + 4, b.m), _mm_storeu_ps(p + 8, c.m), _mm_storeu_ps(p + 12, d.m);
}

// storeRecords13: p[13 i + j] = v[j] lane i, j < 13: thirteen planes as W
// contiguous 52-byte records (ClipVertex, say). Planes 0 .. 11 by three
// 4 x 4 transposes, stored 4 words at a time; plane 12 word by word.
inline void storeRecords13(float* p, const vfloat<4> v[13])
{
    for (int g = 0; g < 3; ++g) {
        __m128 r0 = v[4 * g].m, r1 = v[4 * g + 1].m, r2 = v[4 * g + 2].m, r3 = v[4 * g + 3].m;
        _MM_TRANSPOSE4_PS(r0, r1, r2, r3); // r[i]: planes 4 g .. 4 g + 3 of lane i
        _mm_storeu_ps(p + 4 * g, r0), _mm_storeu_ps(p + 13 + 4 * g, r1);
        _mm_storeu_ps(p + 26 + 4 * g, r2), _mm_storeu_ps(p + 39 + 4 * g, r3);
    }
    _mm_store_ss(p + 12, v[12].m);
    const int w1 = _mm_extract_ps(v[12].m, 1), w2 = _mm_extract_ps(v[12].m, 2), w3 = _mm_extract_ps(v[12].m, 3);
    __builtin_memcpy(p + 25, &w1, 4), __builtin_memcpy(p + 38, &w2, 4), __builtin_memcpy(p + 51, &w3, 4);
}

// packBytes: lane i = c0[i] | c1[i] << 8 | c2[i] << 16 | c3[i] << 24, each
// c saturated to [0, 255] first (below 0 gives 0, above 255 gives 255): four
// channels of 8-bit pixels. Two saturating packs put the bytes
// channel by channel, a byte shuffle interleaves them.
inline vint<4> packBytes(vint<4> c0, vint<4> c1, vint<4> c2, vint<4> c3)
{
    const __m128i bytes = _mm_packus_epi16(_mm_packs_epi32(c0.m, c1.m), _mm_packs_epi32(c2.m, c3.m));
    const __m128i interleave = _mm_setr_epi8(0, 4, 8, 12, 1, 5, 9, 13, 2, 6, 10, 14, 3, 7, 11, 15);
    return vint<4>(_mm_shuffle_epi8(bytes, interleave));
}

// storeBytes: p[i] = the low byte of lane i (std::uint8_t(lane), truncating),
// i < W: outcodes, say. A byte shuffle gathers the four low bytes.
inline void storeBytes(std::uint8_t* p, vint<4> v)
{
    const __m128i lowBytes = _mm_setr_epi8(0, 4, 8, 12, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1);
    const int bytes = _mm_cvtsi128_si32(_mm_shuffle_epi8(v.m, lowBytes));
    __builtin_memcpy(p, &bytes, 4);
}

// loadRows4 / storeRows4: a window of pixels 4 wide in consecutive rows of
// a row-major plane (row pitch `stride` elements), W / 4 rows per vector:
// lane k is p[(k / 4) stride + k % 4]. A tiny triangle's few pixels in one
// or two vectors, instead of one vector per row.
inline vfloat<4> loadRows4(const float* p, std::size_t) { return vfloat<4>(_mm_loadu_ps(p)); }
inline vint<4> loadRows4(const std::uint32_t* p, std::size_t)
{
    return vint<4>(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p)));
}
inline void storeRows4(float* p, std::size_t, vfloat<4> v) { _mm_storeu_ps(p, v.m); }
inline void storeRows4(std::uint32_t* p, std::size_t, vint<4> v) { _mm_storeu_si128(reinterpret_cast<__m128i*>(p), v.m); }

// storeRows4Where: storeRows4 of v in the lanes of m, the others as they
// were; old is the window as the caller loaded it (loadRows4). A blend and
// storeRows4 (see storeWhere).
inline void storeRows4Where(vbool<4> m, float* p, std::size_t stride, vfloat<4> v, vfloat<4> old)
{
    storeRows4(p, stride, select(m, v, old));
}
inline void storeRows4Where(vbool<4> m, std::uint32_t* p, std::size_t stride, vint<4> v, vint<4> old)
{
    storeRows4(p, stride, select(m, v, old));
}

// Doubles, for set-up's exact plane arithmetic (geometry/triangle_setup.cpp
// computes the same values one triangle at a time): N = size lanes, loaded
// from int32 or float (exact conversions) and stored rounded to float. No
// FMA: every product and sum is rounded on its own, as in the scalar code.
struct vdouble {
    __m128d m;
    vdouble() = default;
    explicit vdouble(__m128d v) : m(v) {}
    vdouble(double v) : m(_mm_set1_pd(v)) {}
    static constexpr int size = 2;
    static vdouble load(const std::int32_t* p) { return vdouble(_mm_cvtepi32_pd(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(p)))); }
    static vdouble load(const float* p) { return vdouble(_mm_cvtps_pd(_mm_castpd_ps(_mm_load_sd(reinterpret_cast<const double*>(p))))); }
    void storeFloat(float* p) const { _mm_store_sd(reinterpret_cast<double*>(p), _mm_castps_pd(_mm_cvtpd_ps(m))); }
};
inline vdouble operator+(vdouble a, vdouble b) { return vdouble(_mm_add_pd(a.m, b.m)); }
inline vdouble operator*(vdouble a, vdouble b) { return vdouble(_mm_mul_pd(a.m, b.m)); }
inline vdouble operator/(vdouble a, vdouble b) { return vdouble(_mm_div_pd(a.m, b.m)); }

} // namespace phongrast::sse4

// W = 16 on AVX-512 F/BW/DQ/VL: vbool<16>, vint<16>, vfloat<16> in namespace
// phongrast::avx512. Conventions: see simd/vtypes.h. Masks are opmask
// registers (__mmask16), so select and masked stores are single instructions.
//
// Precision: rsqrt and rcp start from VRSQRT14PS / VRCP14PS (relative error
// < 2^-14) and take one Newton-Raphson step: below 2^-22 relative.
#pragma once

#if !defined(__AVX512F__) || !defined(__AVX512BW__) || !defined(__AVX512DQ__) || !defined(__AVX512VL__)
#error "simd/vfloat16_avx512.h needs -mavx512f -mavx512bw -mavx512dq -mavx512vl: include it only from *.avx512.cpp files"
#endif
#ifdef PHONGRAST_ISA_NAMESPACE
#error "one ISA header per translation unit"
#endif
#define PHONGRAST_ISA_NAMESPACE avx512
#include "simd/vtypes.h"

#include <immintrin.h>

#include <cstddef>
#include <cstdint>

namespace phongrast::avx512 {

template<> struct vbool<16> {
    __mmask16 m;
    vbool() = default;
    explicit vbool(__mmask16 v) : m(v) {}
    vbool(bool b) : m(b ? 0xffff : 0) {}
    static constexpr int size = 16;
};
inline vbool<16> operator&(vbool<16> a, vbool<16> b) { return vbool<16>(__mmask16(a.m & b.m)); }
inline vbool<16> operator|(vbool<16> a, vbool<16> b) { return vbool<16>(__mmask16(a.m | b.m)); }
inline vbool<16> operator^(vbool<16> a, vbool<16> b) { return vbool<16>(__mmask16(a.m ^ b.m)); }
inline vbool<16> operator!(vbool<16> a) { return vbool<16>(__mmask16(~a.m)); }
inline vbool<16> andnot(vbool<16> a, vbool<16> b) { return vbool<16>(__mmask16(~a.m & b.m)); } // !a & b
inline unsigned bits(vbool<16> a) { return a.m; } // lane i -> bit i
inline bool any(vbool<16> a) { return a.m != 0; }
inline bool none(vbool<16> a) { return a.m == 0; }
inline bool all(vbool<16> a) { return a.m == 0xffff; }
inline int popcount(vbool<16> a) { return __builtin_popcount(a.m); }
inline vbool<16> firstLanes(int n) // lanes [0, n)
{
    return vbool<16>(__mmask16(n >= 16 ? 0xffff : (n <= 0 ? 0 : (1u << n) - 1)));
}

template<> struct vint<16> {
    __m512i m;
    vint() = default;
    explicit vint(__m512i v) : m(v) {}
    vint(std::int32_t v) : m(_mm512_set1_epi32(v)) {}
    static constexpr int size = 16;
    static vint load(const std::int32_t* p) { return vint(_mm512_loadu_si512(p)); }
    static vint load(const std::uint32_t* p) { return vint(_mm512_loadu_si512(p)); }
    static vint iota() { return vint(_mm512_set_epi32(15, 14, 13, 12, 11, 10, 9, 8, 7, 6, 5, 4, 3, 2, 1, 0)); }
    void store(std::int32_t* p) const { _mm512_storeu_si512(p, m); }
    void store(std::uint32_t* p) const { _mm512_storeu_si512(p, m); }
};
inline vint<16> operator+(vint<16> a, vint<16> b) { return vint<16>(_mm512_add_epi32(a.m, b.m)); }
inline vint<16> operator-(vint<16> a, vint<16> b) { return vint<16>(_mm512_sub_epi32(a.m, b.m)); }
inline vint<16> operator*(vint<16> a, vint<16> b) { return vint<16>(_mm512_mullo_epi32(a.m, b.m)); }
inline vint<16> operator&(vint<16> a, vint<16> b) { return vint<16>(_mm512_and_si512(a.m, b.m)); }
inline vint<16> operator|(vint<16> a, vint<16> b) { return vint<16>(_mm512_or_si512(a.m, b.m)); }
inline vint<16> operator^(vint<16> a, vint<16> b) { return vint<16>(_mm512_xor_si512(a.m, b.m)); }
inline vint<16> operator<<(vint<16> a, int n) { return vint<16>(_mm512_slli_epi32(a.m, unsigned(n))); }
inline vint<16> operator>>(vint<16> a, int n) { return vint<16>(_mm512_srai_epi32(a.m, unsigned(n))); } // arithmetic
inline vint<16> srl(vint<16> a, int n) { return vint<16>(_mm512_srli_epi32(a.m, unsigned(n))); }        // logical
inline vbool<16> operator==(vint<16> a, vint<16> b) { return vbool<16>(_mm512_cmpeq_epi32_mask(a.m, b.m)); }
inline vbool<16> operator!=(vint<16> a, vint<16> b) { return vbool<16>(_mm512_cmpneq_epi32_mask(a.m, b.m)); }
inline vbool<16> operator<(vint<16> a, vint<16> b) { return vbool<16>(_mm512_cmplt_epi32_mask(a.m, b.m)); }
inline vbool<16> operator>(vint<16> a, vint<16> b) { return vbool<16>(_mm512_cmpgt_epi32_mask(a.m, b.m)); }
inline vint<16> select(vbool<16> m, vint<16> t, vint<16> f) { return vint<16>(_mm512_mask_blend_epi32(m.m, f.m, t.m)); }
inline vint<16> min(vint<16> a, vint<16> b) { return vint<16>(_mm512_min_epi32(a.m, b.m)); }
inline vint<16> max(vint<16> a, vint<16> b) { return vint<16>(_mm512_max_epi32(a.m, b.m)); }

template<> struct vfloat<16> {
    __m512 m;
    vfloat() = default;
    explicit vfloat(__m512 v) : m(v) {}
    vfloat(float v) : m(_mm512_set1_ps(v)) {}
    static constexpr int size = 16;
    static vfloat load(const float* p) { return vfloat(_mm512_loadu_ps(p)); }
    void store(float* p) const { _mm512_storeu_ps(p, m); }
};
inline vfloat<16> operator+(vfloat<16> a, vfloat<16> b) { return vfloat<16>(_mm512_add_ps(a.m, b.m)); }
inline vfloat<16> operator-(vfloat<16> a, vfloat<16> b) { return vfloat<16>(_mm512_sub_ps(a.m, b.m)); }
inline vfloat<16> operator*(vfloat<16> a, vfloat<16> b) { return vfloat<16>(_mm512_mul_ps(a.m, b.m)); }
inline vfloat<16> operator/(vfloat<16> a, vfloat<16> b) { return vfloat<16>(_mm512_div_ps(a.m, b.m)); }
inline vfloat<16> operator-(vfloat<16> a)
{
    return vfloat<16>(_mm512_castsi512_ps(_mm512_xor_si512(_mm512_castps_si512(a.m), _mm512_set1_epi32(int(0x80000000u)))));
}
inline vbool<16> operator<(vfloat<16> a, vfloat<16> b) { return vbool<16>(_mm512_cmp_ps_mask(a.m, b.m, _CMP_LT_OQ)); }
inline vbool<16> operator<=(vfloat<16> a, vfloat<16> b) { return vbool<16>(_mm512_cmp_ps_mask(a.m, b.m, _CMP_LE_OQ)); }
inline vbool<16> operator>(vfloat<16> a, vfloat<16> b) { return vbool<16>(_mm512_cmp_ps_mask(a.m, b.m, _CMP_GT_OQ)); }
inline vbool<16> operator>=(vfloat<16> a, vfloat<16> b) { return vbool<16>(_mm512_cmp_ps_mask(a.m, b.m, _CMP_GE_OQ)); }
inline vbool<16> operator==(vfloat<16> a, vfloat<16> b) { return vbool<16>(_mm512_cmp_ps_mask(a.m, b.m, _CMP_EQ_OQ)); }
inline vbool<16> operator!=(vfloat<16> a, vfloat<16> b) { return vbool<16>(_mm512_cmp_ps_mask(a.m, b.m, _CMP_NEQ_UQ)); }
inline vfloat<16> select(vbool<16> m, vfloat<16> t, vfloat<16> f) { return vfloat<16>(_mm512_mask_blend_ps(m.m, f.m, t.m)); }
// VMINPS/VMAXPS semantics (second operand on NaN), like SSE and AVX2.
inline vfloat<16> min(vfloat<16> a, vfloat<16> b) { return vfloat<16>(_mm512_min_ps(a.m, b.m)); }
// Across the lanes: the least, the greatest, the (wrapping) sum.
inline std::int32_t reduceMin(vint<16> a) { return _mm512_reduce_min_epi32(a.m); }
inline std::int32_t reduceMax(vint<16> a) { return _mm512_reduce_max_epi32(a.m); }
// Not _mm512_reduce_add_epi32: GCC adds its lanes as signed ints, which
// UBSan reports as overflow where the sum wraps; these intrinsics wrap.
inline std::int32_t reduceAdd(vint<16> a)
{
    const __m256i half = _mm256_add_epi32(_mm512_castsi512_si256(a.m), _mm512_extracti64x4_epi64(a.m, 1));
    __m128i v = _mm_add_epi32(_mm256_castsi256_si128(half), _mm256_extracti128_si256(half, 1));
    v = _mm_add_epi32(v, _mm_shuffle_epi32(v, _MM_SHUFFLE(1, 0, 3, 2)));
    return _mm_cvtsi128_si32(_mm_add_epi32(v, _mm_shuffle_epi32(v, _MM_SHUFFLE(2, 3, 0, 1))));
}
inline float reduceMin(vfloat<16> a) { return _mm512_reduce_min_ps(a.m); }
inline vfloat<16> max(vfloat<16> a, vfloat<16> b) { return vfloat<16>(_mm512_max_ps(a.m, b.m)); }
inline vfloat<16> madd(vfloat<16> a, vfloat<16> b, vfloat<16> c) { return vfloat<16>(_mm512_fmadd_ps(a.m, b.m, c.m)); }
inline vfloat<16> nmadd(vfloat<16> a, vfloat<16> b, vfloat<16> c) { return vfloat<16>(_mm512_fnmadd_ps(a.m, b.m, c.m)); } // c - a b
inline vfloat<16> sqrt(vfloat<16> a) { return vfloat<16>(_mm512_sqrt_ps(a.m)); }
inline vfloat<16> rsqrt(vfloat<16> a)
{
    const vfloat<16> r(_mm512_rsqrt14_ps(a.m));
    return r * nmadd(vfloat<16>(0.5f) * a, r * r, vfloat<16>(1.5f)); // one Newton-Raphson step
}
inline vfloat<16> rcp(vfloat<16> a)
{
    const vfloat<16> r(_mm512_rcp14_ps(a.m));
    return r * nmadd(a, r, vfloat<16>(2.0f)); // one Newton-Raphson step
}
inline vfloat<16> abs(vfloat<16> a) { return vfloat<16>(_mm512_abs_ps(a.m)); }
inline vfloat<16> floor(vfloat<16> a) { return vfloat<16>(_mm512_roundscale_ps(a.m, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC)); }
inline vfloat<16> round(vfloat<16> a) { return vfloat<16>(_mm512_roundscale_ps(a.m, _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC)); }
inline vfloat<16> toFloat(vint<16> a) { return vfloat<16>(_mm512_cvtepi32_ps(a.m)); }
inline vint<16> toInt(vfloat<16> a) { return vint<16>(_mm512_cvttps_epi32(a.m)); } // truncates
inline vint<16> asInt(vfloat<16> a) { return vint<16>(_mm512_castps_si512(a.m)); }
inline vfloat<16> asFloat(vint<16> a) { return vfloat<16>(_mm512_castsi512_ps(a.m)); }

// Masked memory access: lanes outside the mask are neither read nor written
// and do not fault; loads give 0 there.
inline vfloat<16> maskedLoad(vbool<16> m, const float* p) { return vfloat<16>(_mm512_maskz_loadu_ps(m.m, p)); }
inline vint<16> maskedLoad(vbool<16> m, const std::uint32_t* p) { return vint<16>(_mm512_maskz_loadu_epi32(m.m, p)); }
inline void maskedStore(vbool<16> m, float* p, vfloat<16> v) { _mm512_mask_storeu_ps(p, m.m, v.m); }
inline void maskedStore(vbool<16> m, std::uint32_t* p, vint<16> v) { _mm512_mask_storeu_epi32(p, m.m, v.m); }

// storeWhere: p[i] = v[i] in the lanes of m, the others as they were; old
// is p's vector as the caller loaded it. A masked store, which needs no
// old (the compiler drops a load made only for it): one store instead of a
// load, a blend and a store.
inline void storeWhere(vbool<16> m, float* p, vfloat<16> v, vfloat<16>) { maskedStore(m, p, v); }
inline void storeWhere(vbool<16> m, std::uint32_t* p, vint<16> v, vint<16>) { maskedStore(m, p, v); }

// Gathers: lane i reads p[index_i] (indices in elements, >= 0 and < 2^29 so
// that the byte offset fits int32); gatherBytes reads the byte p[index_i]
// (through a 4-byte load: p must be readable 3 bytes past the last index).
inline vint<16> gather(const std::int32_t* p, vint<16> index) { return vint<16>(_mm512_i32gather_epi32(index.m, p, 4)); }
inline vint<16> gather(const std::uint32_t* p, vint<16> index) { return vint<16>(_mm512_i32gather_epi32(index.m, p, 4)); }
inline vfloat<16> gather(const float* p, vint<16> index) { return vfloat<16>(_mm512_i32gather_ps(index.m, p, 4)); }
inline vint<16> gatherBytes(const std::uint8_t* p, vint<16> index)
{
    return vint<16>(_mm512_i32gather_epi32(index.m, p, 1)) & vint<16>(0xff);
}

// Output vector k of a fixed permutation of the 48 words of three vectors
// a, b, c: first from a:b (b's lanes numbered 16 ..), then from that and c
// (c's lanes numbered 16 ..). loadTriples and storeTriples, inverses of
// each other, are two such permutations.
struct ThreeVectorPermute {
    alignas(64) std::int32_t fromAB[3][16];
    alignas(64) std::int32_t fromC[3][16];
};
inline __m512i permuteThree(__m512i a, __m512i b, __m512i c, const ThreeVectorPermute& t, int k)
{
    const __m512i ab = _mm512_permutex2var_epi32(a, _mm512_load_si512(t.fromAB[k]), b);
    return _mm512_permutex2var_epi32(ab, _mm512_load_si512(t.fromC[k]), c);
}
// The same on floats (no move between the integer and float domains).
inline __m512 permuteThree(__m512 a, __m512 b, __m512 c, const ThreeVectorPermute& t, int k)
{
    const __m512 ab = _mm512_permutex2var_ps(a, _mm512_load_si512(t.fromAB[k]), b);
    return _mm512_permutex2var_ps(ab, _mm512_load_si512(t.fromC[k]), c);
}

// loadTriples: 3 W packed words p[0 .. 3W) as three vectors, lane i of
// v[j] holding p[3 i + j] (W index triangles, say): three loads and a
// shuffle instead of three gathers. Lane i of v[j] is word e = 3 i + j, of
// a:b when e < 32, else of c.
inline constexpr ThreeVectorPermute kTripleShuffle = [] {
    ThreeVectorPermute t{};
    for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 16; ++i) {
            const int e = 3 * i + j;
            t.fromAB[j][i] = e < 32 ? e : 0;
            t.fromC[j][i] = e < 32 ? i : 16 + (e - 32);
        }
    return t;
}();

inline void loadTriples(const std::uint32_t* p, vint<16> v[3])
{
    const __m512i a = _mm512_loadu_si512(p), b = _mm512_loadu_si512(p + 16), c = _mm512_loadu_si512(p + 32);
    for (int j = 0; j < 3; ++j) v[j] = vint<16>(permuteThree(a, b, c, kTripleShuffle, j));
}

// The same on floats (packed glm::vec3 positions, say), in the float domain.
inline void loadTriples(const float* p, vfloat<16> v[3])
{
    const __m512 a = _mm512_loadu_ps(p), b = _mm512_loadu_ps(p + 16), c = _mm512_loadu_ps(p + 32);
    for (int j = 0; j < 3; ++j) v[j] = vfloat<16>(permuteThree(a, b, c, kTripleShuffle, j));
}

// gatherQuadsStrided: lane i of v[j] reads p[stride index_i + j], j < 4:
// W runs of 16 bytes (a ScreenVertex at stride 4, a ClipVertex's eye
// position at 13) by one 16-byte load each and a transpose, instead of four
// gathers.
inline void gatherQuadsStrided(const float* p, vint<16> index, std::size_t stride, vfloat<16> v[4])
{
    alignas(64) std::int32_t i[16];
    index.store(i);
    // Row r holds the records of lanes r, r + 4, r + 8, r + 12, one per 128-bit part.
    __m512 row[4];
    for (int r = 0; r < 4; ++r) {
        __m512 q = _mm512_castps128_ps512(_mm_loadu_ps(p + stride * std::size_t(i[r])));
        q = _mm512_insertf32x4(q, _mm_loadu_ps(p + stride * std::size_t(i[r + 4])), 1);
        q = _mm512_insertf32x4(q, _mm_loadu_ps(p + stride * std::size_t(i[r + 8])), 2);
        row[r] = _mm512_insertf32x4(q, _mm_loadu_ps(p + stride * std::size_t(i[r + 12])), 3);
    }
    // A 4 x 4 transpose in each 128-bit part: part k then holds field j of
    // lanes 4 k .. 4 k + 3.
    const __m512 t0 = _mm512_unpacklo_ps(row[0], row[1]), t1 = _mm512_unpackhi_ps(row[0], row[1]);
    const __m512 t2 = _mm512_unpacklo_ps(row[2], row[3]), t3 = _mm512_unpackhi_ps(row[2], row[3]);
    const auto lo = [](__m512 a, __m512 b) {
        return _mm512_castpd_ps(_mm512_unpacklo_pd(_mm512_castps_pd(a), _mm512_castps_pd(b)));
    };
    const auto hi = [](__m512 a, __m512 b) {
        return _mm512_castpd_ps(_mm512_unpackhi_pd(_mm512_castps_pd(a), _mm512_castps_pd(b)));
    };
    v[0] = vfloat<16>(lo(t0, t2));
    v[1] = vfloat<16>(hi(t0, t2));
    v[2] = vfloat<16>(lo(t1, t3));
    v[3] = vfloat<16>(hi(t1, t3));
}
// gatherQuads: the records packed, stride 4.
inline void gatherQuads(const float* p, vint<16> index, vfloat<16> v[4]) { gatherQuadsStrided(p, index, 4, v); }

// storeTriples: p[3 i + j] = v[j] lane i, i < W: three planes of W values
// interleaved (RGB pixels, say) by permutes instead of 3 W scalar stores.
// Output word e = 16 k + i is lane e / 3 of plane e % 3.
inline constexpr ThreeVectorPermute kTripleInterleave = [] {
    ThreeVectorPermute t{};
    for (int k = 0; k < 3; ++k)
        for (int i = 0; i < 16; ++i) {
            const int e = 16 * k + i, lane = e / 3, plane = e % 3;
            t.fromAB[k][i] = plane == 0 ? lane : plane == 1 ? 16 + lane : 0;
            t.fromC[k][i] = plane == 2 ? 16 + lane : i;
        }
    return t;
}();

inline void storeTriples(float* p, vfloat<16> a, vfloat<16> b, vfloat<16> c)
{
    for (int k = 0; k < 3; ++k) _mm512_storeu_ps(p + 16 * k, permuteThree(a.m, b.m, c.m, kTripleInterleave, k));
}

// transposeRows16: rows[k][j] = lane k of v[j], for the 16 vectors v[0 .. 16)
// and every lane k < W: W records of 16 words (a 64-byte line each) built
// from their fields' lanes, by shuffles instead of 16 W scalar moves.
// rows: 64-byte aligned.
inline void transposeRows16(const vint<16> v[16], std::uint32_t (*rows)[16])
{
    // 4 x 4 transposes within each 128-bit part: u[4 g + m]'s part p holds
    // words 4 g .. 4 g + 3 of record 4 p + m.
    __m512i u[16];
    for (int g = 0; g < 4; ++g) {
        const __m512i t0 = _mm512_unpacklo_epi32(v[4 * g].m, v[4 * g + 1].m);
        const __m512i t1 = _mm512_unpackhi_epi32(v[4 * g].m, v[4 * g + 1].m);
        const __m512i t2 = _mm512_unpacklo_epi32(v[4 * g + 2].m, v[4 * g + 3].m);
        const __m512i t3 = _mm512_unpackhi_epi32(v[4 * g + 2].m, v[4 * g + 3].m);
        u[4 * g + 0] = _mm512_unpacklo_epi64(t0, t2), u[4 * g + 1] = _mm512_unpackhi_epi64(t0, t2);
        u[4 * g + 2] = _mm512_unpacklo_epi64(t1, t3), u[4 * g + 3] = _mm512_unpackhi_epi64(t1, t3);
    }
    // Then a 4 x 4 transpose of 128-bit parts: record 4 p + m is part p of
    // u[m], u[4 + m], u[8 + m], u[12 + m].
    for (int m = 0; m < 4; ++m) {
        const __m512i a = _mm512_shuffle_i32x4(u[m], u[4 + m], 0x44), b = _mm512_shuffle_i32x4(u[m], u[4 + m], 0xee);
        const __m512i c = _mm512_shuffle_i32x4(u[8 + m], u[12 + m], 0x44), d = _mm512_shuffle_i32x4(u[8 + m], u[12 + m], 0xee);
        _mm512_store_si512(rows[m], _mm512_shuffle_i32x4(a, c, 0x88));
        _mm512_store_si512(rows[4 + m], _mm512_shuffle_i32x4(a, c, 0xdd));
        _mm512_store_si512(rows[8 + m], _mm512_shuffle_i32x4(b, d, 0x88));
        _mm512_store_si512(rows[12 + m], _mm512_shuffle_i32x4(b, d, 0xdd));
    }
}

// storeQuads: p[4 i + j] = lane i of plane j (a, b, c, d), j < 4: four
// planes as W contiguous 16-byte records (ScreenVertex, say; integer words
// bit-cast to float), the inverse of gatherQuads' transpose. Output vector k
// holds lanes 4 k .. 4 k + 3, its word w lane 4 k + w / 4 of plane w % 4: one
// permute takes a and b (at even and odd w), the same permute c and d, and a
// blend takes w % 4 >= 2 from the second.
struct QuadInterleave {
    alignas(64) std::int32_t lane[4][16]; // the source of output word 16 k + w, b's (d's) lanes numbered 16 ..
};
inline constexpr QuadInterleave kQuadInterleave = [] {
    QuadInterleave t{};
    for (int k = 0; k < 4; ++k)
        for (int w = 0; w < 16; ++w) t.lane[k][w] = 4 * k + w / 4 + (w % 2 ? 16 : 0);
    return t;
}();

inline void storeQuads(float* p, vfloat<16> a, vfloat<16> b, vfloat<16> c, vfloat<16> d)
{
    for (int k = 0; k < 4; ++k) {
        const __m512i lane = _mm512_load_si512(kQuadInterleave.lane[k]);
        const __m512 ab = _mm512_permutex2var_ps(a.m, lane, b.m), cd = _mm512_permutex2var_ps(c.m, lane, d.m);
        _mm512_storeu_ps(p + 16 * k, _mm512_mask_blend_ps(__mmask16(0xcccc), ab, cd));
    }
}

// A 4 x 4 transpose in each 128-bit part: word j of part k of s[m] is
// plane j (a, b, c, d) of lane 4 k + m.
inline void transpose4InParts(__m512 a, __m512 b, __m512 c, __m512 d, __m512 s[4])
{
    const auto lo = [](__m512 x, __m512 y) {
        return _mm512_castpd_ps(_mm512_unpacklo_pd(_mm512_castps_pd(x), _mm512_castps_pd(y)));
    };
    const auto hi = [](__m512 x, __m512 y) {
        return _mm512_castpd_ps(_mm512_unpackhi_pd(_mm512_castps_pd(x), _mm512_castps_pd(y)));
    };
    const __m512 t0 = _mm512_unpacklo_ps(a, b), t1 = _mm512_unpackhi_ps(a, b);
    const __m512 t2 = _mm512_unpacklo_ps(c, d), t3 = _mm512_unpackhi_ps(c, d);
    s[0] = lo(t0, t2), s[1] = hi(t0, t2), s[2] = lo(t1, t3), s[3] = hi(t1, t3);
}

// storeRecords13: p[13 i + j] = v[j] lane i, j < 13: thirteen planes as W
// contiguous 52-byte records (ClipVertex, say). A 16 x 16 transpose with
// planes 13 .. 15 left out puts lane i's record in words 0 .. 12 of one
// vector (words 13 .. 15 junk); the vectors are stored at p + 13 i in lane
// order, so that each record's store overwrites the junk of the one before,
// and the last as 8 + 4 + 1 words: nothing outside p[0 .. 13 W) is written.
// (Plain stores: a masked store of the last costs more than the three.)
inline void storeRecords13(float* p, const vfloat<16> v[13])
{
    // Planes 4 g .. 4 g + 3 of lane 4 k + m in part k of u[4 g + m].
    __m512 u[16];
    for (int g = 0; g < 3; ++g) transpose4InParts(v[4 * g].m, v[4 * g + 1].m, v[4 * g + 2].m, v[4 * g + 3].m, u + 4 * g);
    // Plane 12 alone: word 0 of part k of u[12 + m] is lane 4 k + m.
    u[12] = v[12].m;
    u[13] = _mm512_permute_ps(v[12].m, 1);
    u[14] = _mm512_permute_ps(v[12].m, 2);
    u[15] = _mm512_permute_ps(v[12].m, 3);
    // A 4 x 4 transpose of the 128-bit parts of u[m], u[4 + m], u[8 + m],
    // u[12 + m]: record[4 k + m] is part k of each.
    __m512 record[16];
    for (int m = 0; m < 4; ++m) {
        const __m512 ab01 = _mm512_shuffle_f32x4(u[m], u[4 + m], _MM_SHUFFLE(1, 0, 1, 0));
        const __m512 ab23 = _mm512_shuffle_f32x4(u[m], u[4 + m], _MM_SHUFFLE(3, 2, 3, 2));
        const __m512 cd01 = _mm512_shuffle_f32x4(u[8 + m], u[12 + m], _MM_SHUFFLE(1, 0, 1, 0));
        const __m512 cd23 = _mm512_shuffle_f32x4(u[8 + m], u[12 + m], _MM_SHUFFLE(3, 2, 3, 2));
        record[m] = _mm512_shuffle_f32x4(ab01, cd01, _MM_SHUFFLE(2, 0, 2, 0));
        record[4 + m] = _mm512_shuffle_f32x4(ab01, cd01, _MM_SHUFFLE(3, 1, 3, 1));
        record[8 + m] = _mm512_shuffle_f32x4(ab23, cd23, _MM_SHUFFLE(2, 0, 2, 0));
        record[12 + m] = _mm512_shuffle_f32x4(ab23, cd23, _MM_SHUFFLE(3, 1, 3, 1));
    }
    for (int i = 0; i < 15; ++i) _mm512_storeu_ps(p + 13 * i, record[i]);
    float* last = p + 13 * 15;
    _mm256_storeu_ps(last, _mm512_castps512_ps256(record[15]));
    _mm_storeu_ps(last + 8, _mm512_extractf32x4_ps(record[15], 2));
    _mm_store_ss(last + 12, _mm512_extractf32x4_ps(record[15], 3));
}

// packBytes: lane i = c0[i] | c1[i] << 8 | c2[i] << 16 | c3[i] << 24, each
// c saturated to [0, 255] first (below 0 gives 0, above 255 gives 255): four
// channels of 8-bit pixels. Two saturating packs put the bytes
// channel by channel in each 128-bit quarter (lanes 4q to 4q + 3), a byte
// shuffle interleaves them there.
inline vint<16> packBytes(vint<16> c0, vint<16> c1, vint<16> c2, vint<16> c3)
{
    const __m512i bytes = _mm512_packus_epi16(_mm512_packs_epi32(c0.m, c1.m), _mm512_packs_epi32(c2.m, c3.m));
    const __m512i interleave = _mm512_broadcast_i32x4(_mm_setr_epi8(0, 4, 8, 12, 1, 5, 9, 13, 2, 6, 10, 14, 3, 7, 11, 15));
    return vint<16>(_mm512_shuffle_epi8(bytes, interleave));
}

// storeBytes: p[i] = the low byte of lane i (std::uint8_t(lane), truncating),
// i < W: outcodes, say.
inline void storeBytes(std::uint8_t* p, vint<16> v)
{
    _mm_storeu_si128(reinterpret_cast<__m128i*>(p), _mm512_cvtepi32_epi8(v.m));
}

// loadRows4 / storeRows4: a window of pixels 4 wide in consecutive rows of
// a row-major plane (row pitch `stride` elements), W / 4 rows per vector:
// lane k is p[(k / 4) stride + k % 4]. A tiny triangle's few pixels in one
// or two vectors, instead of one vector per row.
inline vfloat<16> loadRows4(const float* p, std::size_t stride)
{
    __m512 v = _mm512_castps128_ps512(_mm_loadu_ps(p));
    v = _mm512_insertf32x4(v, _mm_loadu_ps(p + stride), 1);
    v = _mm512_insertf32x4(v, _mm_loadu_ps(p + 2 * stride), 2);
    return vfloat<16>(_mm512_insertf32x4(v, _mm_loadu_ps(p + 3 * stride), 3));
}
inline vint<16> loadRows4(const std::uint32_t* p, std::size_t stride)
{
    const auto row = [&](std::size_t r) { return _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + r * stride)); };
    __m512i v = _mm512_castsi128_si512(row(0));
    v = _mm512_inserti32x4(v, row(1), 1);
    v = _mm512_inserti32x4(v, row(2), 2);
    return vint<16>(_mm512_inserti32x4(v, row(3), 3));
}
inline void storeRows4(float* p, std::size_t stride, vfloat<16> v)
{
    _mm_storeu_ps(p, _mm512_castps512_ps128(v.m));
    _mm_storeu_ps(p + stride, _mm512_extractf32x4_ps(v.m, 1));
    _mm_storeu_ps(p + 2 * stride, _mm512_extractf32x4_ps(v.m, 2));
    _mm_storeu_ps(p + 3 * stride, _mm512_extractf32x4_ps(v.m, 3));
}
inline void storeRows4(std::uint32_t* p, std::size_t stride, vint<16> v)
{
    const auto row = [&](std::size_t r, __m128i x) { _mm_storeu_si128(reinterpret_cast<__m128i*>(p + r * stride), x); };
    row(0, _mm512_castsi512_si128(v.m));
    row(1, _mm512_extracti32x4_epi32(v.m, 1));
    row(2, _mm512_extracti32x4_epi32(v.m, 2));
    row(3, _mm512_extracti32x4_epi32(v.m, 3));
}

// storeRows4Where: storeRows4 of v in the lanes of m, the others as they
// were; old is the window as the caller loaded it (loadRows4). A masked
// store per row (no old needed, as storeWhere).
inline void storeRows4Where(vbool<16> m, float* p, std::size_t stride, vfloat<16> v, vfloat<16>)
{
    const unsigned k = m.m;
    _mm_mask_storeu_ps(p, __mmask8(k & 15), _mm512_castps512_ps128(v.m));
    _mm_mask_storeu_ps(p + stride, __mmask8(k >> 4 & 15), _mm512_extractf32x4_ps(v.m, 1));
    _mm_mask_storeu_ps(p + 2 * stride, __mmask8(k >> 8 & 15), _mm512_extractf32x4_ps(v.m, 2));
    _mm_mask_storeu_ps(p + 3 * stride, __mmask8(k >> 12), _mm512_extractf32x4_ps(v.m, 3));
}
inline void storeRows4Where(vbool<16> m, std::uint32_t* p, std::size_t stride, vint<16> v, vint<16>)
{
    const unsigned k = m.m;
    const auto row = [&](std::size_t r, __m128i x) {
        _mm_mask_storeu_epi32(p + r * stride, __mmask8(k >> (4 * r) & 15), x);
    };
    row(0, _mm512_castsi512_si128(v.m));
    row(1, _mm512_extracti32x4_epi32(v.m, 1));
    row(2, _mm512_extracti32x4_epi32(v.m, 2));
    row(3, _mm512_extracti32x4_epi32(v.m, 3));
}

// Doubles, for set-up's exact plane arithmetic (geometry/triangle_setup.cpp
// computes the same values one triangle at a time): N = size lanes, loaded
// from int32 or float (exact conversions) and stored rounded to float. No
// FMA: every product and sum is rounded on its own, as in the scalar code.
struct vdouble {
    __m512d m;
    vdouble() = default;
    explicit vdouble(__m512d v) : m(v) {}
    vdouble(double v) : m(_mm512_set1_pd(v)) {}
    static constexpr int size = 8;
    static vdouble load(const std::int32_t* p) { return vdouble(_mm512_cvtepi32_pd(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(p)))); }
    static vdouble load(const float* p) { return vdouble(_mm512_cvtps_pd(_mm256_loadu_ps(p))); }
    void storeFloat(float* p) const { _mm256_storeu_ps(p, _mm512_cvtpd_ps(m)); }
};
inline vdouble operator+(vdouble a, vdouble b) { return vdouble(_mm512_add_pd(a.m, b.m)); }
inline vdouble operator*(vdouble a, vdouble b) { return vdouble(_mm512_mul_pd(a.m, b.m)); }
inline vdouble operator/(vdouble a, vdouble b) { return vdouble(_mm512_div_pd(a.m, b.m)); }

} // namespace phongrast::avx512

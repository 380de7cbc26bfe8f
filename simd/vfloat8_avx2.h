// W = 8 on AVX2 with FMA: vbool<8>, vint<8>, vfloat<8> in namespace
// phongrast::avx2. Conventions: see simd/vtypes.h. Masks are
// all-ones/all-zeros float lanes.
//
// Precision: rsqrt and rcp start from VRSQRTPS / VRCPPS (relative error
// <= 1.5 2^-12) and take one Newton-Raphson step: below 2^-21 relative.
#pragma once

#if !defined(__AVX2__) || !defined(__FMA__)
#error "simd/vfloat8_avx2.h needs -mavx2 -mfma: include it only from *.avx2.cpp files"
#endif
#ifdef PHONGRAST_ISA_NAMESPACE
#error "one ISA header per translation unit"
#endif
#define PHONGRAST_ISA_NAMESPACE avx2
#include "simd/vtypes.h"

#include <immintrin.h>

#include <cstddef>
#include <cstdint>

namespace phongrast::avx2 {

template<> struct vbool<8> {
    __m256 m;
    vbool() = default;
    explicit vbool(__m256 v) : m(v) {}
    vbool(bool b) : m(_mm256_castsi256_ps(_mm256_set1_epi32(b ? -1 : 0))) {}
    static constexpr int size = 8;
};
inline vbool<8> operator&(vbool<8> a, vbool<8> b) { return vbool<8>(_mm256_and_ps(a.m, b.m)); }
inline vbool<8> operator|(vbool<8> a, vbool<8> b) { return vbool<8>(_mm256_or_ps(a.m, b.m)); }
inline vbool<8> operator^(vbool<8> a, vbool<8> b) { return vbool<8>(_mm256_xor_ps(a.m, b.m)); }
inline vbool<8> operator!(vbool<8> a) { return vbool<8>(_mm256_xor_ps(a.m, vbool<8>(true).m)); }
inline vbool<8> andnot(vbool<8> a, vbool<8> b) { return vbool<8>(_mm256_andnot_ps(a.m, b.m)); } // !a & b
inline unsigned bits(vbool<8> a) { return unsigned(_mm256_movemask_ps(a.m)); } // lane i -> bit i
inline bool any(vbool<8> a) { return !_mm256_testz_ps(a.m, a.m); }
inline bool none(vbool<8> a) { return _mm256_testz_ps(a.m, a.m); }
inline bool all(vbool<8> a) { return bits(a) == 0xffu; }
inline int popcount(vbool<8> a) { return __builtin_popcount(bits(a)); }
inline vbool<8> firstLanes(int n) // lanes [0, n)
{
    return vbool<8>(_mm256_castsi256_ps(_mm256_cmpgt_epi32(_mm256_set1_epi32(n), _mm256_set_epi32(7, 6, 5, 4, 3, 2, 1, 0))));
}

template<> struct vint<8> {
    __m256i m;
    vint() = default;
    explicit vint(__m256i v) : m(v) {}
    vint(std::int32_t v) : m(_mm256_set1_epi32(v)) {}
    static constexpr int size = 8;
    static vint load(const std::int32_t* p) { return vint(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(p))); }
    static vint load(const std::uint32_t* p) { return vint(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(p))); }
    static vint iota() { return vint(_mm256_set_epi32(7, 6, 5, 4, 3, 2, 1, 0)); }
    void store(std::int32_t* p) const { _mm256_storeu_si256(reinterpret_cast<__m256i*>(p), m); }
    void store(std::uint32_t* p) const { _mm256_storeu_si256(reinterpret_cast<__m256i*>(p), m); }
};
inline vint<8> operator+(vint<8> a, vint<8> b) { return vint<8>(_mm256_add_epi32(a.m, b.m)); }
inline vint<8> operator-(vint<8> a, vint<8> b) { return vint<8>(_mm256_sub_epi32(a.m, b.m)); }
inline vint<8> operator*(vint<8> a, vint<8> b) { return vint<8>(_mm256_mullo_epi32(a.m, b.m)); }
inline vint<8> operator&(vint<8> a, vint<8> b) { return vint<8>(_mm256_and_si256(a.m, b.m)); }
inline vint<8> operator|(vint<8> a, vint<8> b) { return vint<8>(_mm256_or_si256(a.m, b.m)); }
inline vint<8> operator^(vint<8> a, vint<8> b) { return vint<8>(_mm256_xor_si256(a.m, b.m)); }
inline vint<8> operator<<(vint<8> a, int n) { return vint<8>(_mm256_slli_epi32(a.m, n)); }
inline vint<8> operator>>(vint<8> a, int n) { return vint<8>(_mm256_srai_epi32(a.m, n)); } // arithmetic
inline vint<8> srl(vint<8> a, int n) { return vint<8>(_mm256_srli_epi32(a.m, n)); }        // logical
inline vbool<8> operator==(vint<8> a, vint<8> b) { return vbool<8>(_mm256_castsi256_ps(_mm256_cmpeq_epi32(a.m, b.m))); }
inline vbool<8> operator!=(vint<8> a, vint<8> b) { return !(a == b); }
inline vbool<8> operator>(vint<8> a, vint<8> b) { return vbool<8>(_mm256_castsi256_ps(_mm256_cmpgt_epi32(a.m, b.m))); }
inline vbool<8> operator<(vint<8> a, vint<8> b) { return b > a; }
inline vint<8> select(vbool<8> m, vint<8> t, vint<8> f)
{
    return vint<8>(_mm256_castps_si256(_mm256_blendv_ps(_mm256_castsi256_ps(f.m), _mm256_castsi256_ps(t.m), m.m)));
}
inline vint<8> min(vint<8> a, vint<8> b) { return vint<8>(_mm256_min_epi32(a.m, b.m)); }
inline vint<8> max(vint<8> a, vint<8> b) { return vint<8>(_mm256_max_epi32(a.m, b.m)); }

template<> struct vfloat<8> {
    __m256 m;
    vfloat() = default;
    explicit vfloat(__m256 v) : m(v) {}
    vfloat(float v) : m(_mm256_set1_ps(v)) {}
    static constexpr int size = 8;
    static vfloat load(const float* p) { return vfloat(_mm256_loadu_ps(p)); }
    void store(float* p) const { _mm256_storeu_ps(p, m); }
};
inline vfloat<8> operator+(vfloat<8> a, vfloat<8> b) { return vfloat<8>(_mm256_add_ps(a.m, b.m)); }
inline vfloat<8> operator-(vfloat<8> a, vfloat<8> b) { return vfloat<8>(_mm256_sub_ps(a.m, b.m)); }
inline vfloat<8> operator*(vfloat<8> a, vfloat<8> b) { return vfloat<8>(_mm256_mul_ps(a.m, b.m)); }
inline vfloat<8> operator/(vfloat<8> a, vfloat<8> b) { return vfloat<8>(_mm256_div_ps(a.m, b.m)); }
inline vfloat<8> operator-(vfloat<8> a) { return vfloat<8>(_mm256_xor_ps(a.m, _mm256_set1_ps(-0.0f))); }
inline vbool<8> operator<(vfloat<8> a, vfloat<8> b) { return vbool<8>(_mm256_cmp_ps(a.m, b.m, _CMP_LT_OQ)); }
inline vbool<8> operator<=(vfloat<8> a, vfloat<8> b) { return vbool<8>(_mm256_cmp_ps(a.m, b.m, _CMP_LE_OQ)); }
inline vbool<8> operator>(vfloat<8> a, vfloat<8> b) { return vbool<8>(_mm256_cmp_ps(a.m, b.m, _CMP_GT_OQ)); }
inline vbool<8> operator>=(vfloat<8> a, vfloat<8> b) { return vbool<8>(_mm256_cmp_ps(a.m, b.m, _CMP_GE_OQ)); }
inline vbool<8> operator==(vfloat<8> a, vfloat<8> b) { return vbool<8>(_mm256_cmp_ps(a.m, b.m, _CMP_EQ_OQ)); }
inline vbool<8> operator!=(vfloat<8> a, vfloat<8> b) { return vbool<8>(_mm256_cmp_ps(a.m, b.m, _CMP_NEQ_UQ)); }
inline vfloat<8> select(vbool<8> m, vfloat<8> t, vfloat<8> f) { return vfloat<8>(_mm256_blendv_ps(f.m, t.m, m.m)); }
inline vfloat<8> min(vfloat<8> a, vfloat<8> b) { return vfloat<8>(_mm256_min_ps(a.m, b.m)); }
// Across the lanes: the least, the greatest, the (wrapping) sum; halves,
// then pairs, then the last two.
inline std::int32_t reduceMin(vint<8> a)
{
    __m128i v = _mm_min_epi32(_mm256_castsi256_si128(a.m), _mm256_extracti128_si256(a.m, 1));
    v = _mm_min_epi32(v, _mm_shuffle_epi32(v, _MM_SHUFFLE(1, 0, 3, 2)));
    return _mm_cvtsi128_si32(_mm_min_epi32(v, _mm_shuffle_epi32(v, _MM_SHUFFLE(2, 3, 0, 1))));
}
inline std::int32_t reduceMax(vint<8> a)
{
    __m128i v = _mm_max_epi32(_mm256_castsi256_si128(a.m), _mm256_extracti128_si256(a.m, 1));
    v = _mm_max_epi32(v, _mm_shuffle_epi32(v, _MM_SHUFFLE(1, 0, 3, 2)));
    return _mm_cvtsi128_si32(_mm_max_epi32(v, _mm_shuffle_epi32(v, _MM_SHUFFLE(2, 3, 0, 1))));
}
inline std::int32_t reduceAdd(vint<8> a)
{
    __m128i v = _mm_add_epi32(_mm256_castsi256_si128(a.m), _mm256_extracti128_si256(a.m, 1));
    v = _mm_add_epi32(v, _mm_shuffle_epi32(v, _MM_SHUFFLE(1, 0, 3, 2)));
    return _mm_cvtsi128_si32(_mm_add_epi32(v, _mm_shuffle_epi32(v, _MM_SHUFFLE(2, 3, 0, 1))));
}
inline float reduceMin(vfloat<8> a)
{
    __m128 v = _mm_min_ps(_mm256_castps256_ps128(a.m), _mm256_extractf128_ps(a.m, 1));
    v = _mm_min_ps(v, _mm_shuffle_ps(v, v, _MM_SHUFFLE(1, 0, 3, 2)));
    return _mm_cvtss_f32(_mm_min_ps(v, _mm_shuffle_ps(v, v, _MM_SHUFFLE(2, 3, 0, 1))));
}
inline vfloat<8> max(vfloat<8> a, vfloat<8> b) { return vfloat<8>(_mm256_max_ps(a.m, b.m)); }
inline vfloat<8> madd(vfloat<8> a, vfloat<8> b, vfloat<8> c) { return vfloat<8>(_mm256_fmadd_ps(a.m, b.m, c.m)); }
inline vfloat<8> nmadd(vfloat<8> a, vfloat<8> b, vfloat<8> c) { return vfloat<8>(_mm256_fnmadd_ps(a.m, b.m, c.m)); } // c - a b
inline vfloat<8> sqrt(vfloat<8> a) { return vfloat<8>(_mm256_sqrt_ps(a.m)); }
inline vfloat<8> rsqrt(vfloat<8> a)
{
    const vfloat<8> r(_mm256_rsqrt_ps(a.m));
    return r * nmadd(vfloat<8>(0.5f) * a, r * r, vfloat<8>(1.5f)); // one Newton-Raphson step
}
inline vfloat<8> rcp(vfloat<8> a)
{
    const vfloat<8> r(_mm256_rcp_ps(a.m));
    return r * nmadd(a, r, vfloat<8>(2.0f)); // one Newton-Raphson step
}
inline vfloat<8> abs(vfloat<8> a) { return vfloat<8>(_mm256_andnot_ps(_mm256_set1_ps(-0.0f), a.m)); }
inline vfloat<8> floor(vfloat<8> a) { return vfloat<8>(_mm256_floor_ps(a.m)); }
inline vfloat<8> round(vfloat<8> a) { return vfloat<8>(_mm256_round_ps(a.m, _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC)); }
inline vfloat<8> toFloat(vint<8> a) { return vfloat<8>(_mm256_cvtepi32_ps(a.m)); }
inline vint<8> toInt(vfloat<8> a) { return vint<8>(_mm256_cvttps_epi32(a.m)); } // truncates
inline vint<8> asInt(vfloat<8> a) { return vint<8>(_mm256_castps_si256(a.m)); }
inline vfloat<8> asFloat(vint<8> a) { return vfloat<8>(_mm256_castsi256_ps(a.m)); }

// Masked memory access (VMASKMOVPS): lanes outside the mask are neither read
// nor written and do not fault; loads give 0 there.
inline vfloat<8> maskedLoad(vbool<8> m, const float* p) { return vfloat<8>(_mm256_maskload_ps(p, _mm256_castps_si256(m.m))); }
inline vint<8> maskedLoad(vbool<8> m, const std::uint32_t* p)
{
    return vint<8>(_mm256_maskload_epi32(reinterpret_cast<const int*>(p), _mm256_castps_si256(m.m)));
}
inline void maskedStore(vbool<8> m, float* p, vfloat<8> v) { _mm256_maskstore_ps(p, _mm256_castps_si256(m.m), v.m); }
inline void maskedStore(vbool<8> m, std::uint32_t* p, vint<8> v)
{
    _mm256_maskstore_epi32(reinterpret_cast<int*>(p), _mm256_castps_si256(m.m), v.m);
}

// storeWhere: p[i] = v[i] in the lanes of m, the others as they were; old
// is p's vector as the caller loaded it. A blend with old and a whole
// store: vpmaskmovd stores are microcoded on AMD's Zen 2 and 3 (42 uops, one
// per 12 cycles, per uops.info; even with the blend on Zen 5, README).
inline void storeWhere(vbool<8> m, float* p, vfloat<8> v, vfloat<8> old) { select(m, v, old).store(p); }
inline void storeWhere(vbool<8> m, std::uint32_t* p, vint<8> v, vint<8> old) { select(m, v, old).store(p); }

// Gathers: lane i reads p[index_i] (indices in elements, >= 0 and < 2^29 so
// that the byte offset fits int32); gatherBytes reads the byte p[index_i]
// (through a 4-byte load: p must be readable 3 bytes past the last index).
inline vint<8> gather(const std::int32_t* p, vint<8> index) { return vint<8>(_mm256_i32gather_epi32(p, index.m, 4)); }
inline vint<8> gather(const std::uint32_t* p, vint<8> index)
{
    return vint<8>(_mm256_i32gather_epi32(reinterpret_cast<const int*>(p), index.m, 4));
}
inline vfloat<8> gather(const float* p, vint<8> index) { return vfloat<8>(_mm256_i32gather_ps(p, index.m, 4)); }
inline vint<8> gatherBytes(const std::uint8_t* p, vint<8> index)
{
    return vint<8>(_mm256_i32gather_epi32(reinterpret_cast<const int*>(p), index.m, 1)) & vint<8>(0xff);
}

// loadTriples: 3 W packed words p[0 .. 3W) as three vectors, lane i of
// v[j] holding p[3 i + j] (W vec3 positions or index triangles, say): three
// loads and a shuffle instead of three gathers.
inline void loadTriples(const float* p, vfloat<8> v[3])
{
    const __m256 a = _mm256_loadu_ps(p), b = _mm256_loadu_ps(p + 8), c = _mm256_loadu_ps(p + 16);
    // Word 3 i + j sits at position (3 i + j) mod 8 of a, b or c: blend the
    // three by position, then put lane i's word in place.
    const __m256 m0 = _mm256_blend_ps(_mm256_blend_ps(a, b, 0b10010010), c, 0b00100100);
    const __m256 m1 = _mm256_blend_ps(_mm256_blend_ps(a, b, 0b00100100), c, 0b01001001);
    const __m256 m2 = _mm256_blend_ps(_mm256_blend_ps(a, b, 0b01001001), c, 0b10010010);
    v[0] = vfloat<8>(_mm256_permutevar8x32_ps(m0, _mm256_setr_epi32(0, 3, 6, 1, 4, 7, 2, 5)));
    v[1] = vfloat<8>(_mm256_permutevar8x32_ps(m1, _mm256_setr_epi32(1, 4, 7, 2, 5, 0, 3, 6)));
    v[2] = vfloat<8>(_mm256_permutevar8x32_ps(m2, _mm256_setr_epi32(2, 5, 0, 3, 6, 1, 4, 7)));
}

inline void loadTriples(const std::uint32_t* p, vint<8> v[3])
{
    vfloat<8> f[3];
    loadTriples(reinterpret_cast<const float*>(p), f); // blends and permutes move bits: no float arithmetic
    for (int j = 0; j < 3; ++j) v[j] = vint<8>(_mm256_castps_si256(f[j].m));
}

// gatherQuadsStrided: lane i of v[j] reads p[stride index_i + j], j < 4:
// W runs of 16 bytes (a ScreenVertex at stride 4, a ClipVertex's eye
// position at 13) by one 16-byte load each and a transpose, instead of four
// gathers.
inline void gatherQuadsStrided(const float* p, vint<8> index, std::size_t stride, vfloat<8> v[4])
{
    alignas(32) std::int32_t i[8];
    index.store(i);
    // Row r holds the records of lanes r and r + 4, one per 128-bit half.
    __m256 row[4];
    for (int r = 0; r < 4; ++r)
        row[r] = _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_loadu_ps(p + stride * std::size_t(i[r]))),
                                      _mm_loadu_ps(p + stride * std::size_t(i[r + 4])), 1);
    const __m256 t0 = _mm256_unpacklo_ps(row[0], row[1]), t1 = _mm256_unpackhi_ps(row[0], row[1]);
    const __m256 t2 = _mm256_unpacklo_ps(row[2], row[3]), t3 = _mm256_unpackhi_ps(row[2], row[3]);
    v[0] = vfloat<8>(_mm256_shuffle_ps(t0, t2, _MM_SHUFFLE(1, 0, 1, 0)));
    v[1] = vfloat<8>(_mm256_shuffle_ps(t0, t2, _MM_SHUFFLE(3, 2, 3, 2)));
    v[2] = vfloat<8>(_mm256_shuffle_ps(t1, t3, _MM_SHUFFLE(1, 0, 1, 0)));
    v[3] = vfloat<8>(_mm256_shuffle_ps(t1, t3, _MM_SHUFFLE(3, 2, 3, 2)));
}
// gatherQuads: the records packed, stride 4.
inline void gatherQuads(const float* p, vint<8> index, vfloat<8> v[4]) { gatherQuadsStrided(p, index, 4, v); }

// storeTriples: p[3 i + j] = v[j] lane i, i < W: three planes of W values
// interleaved (RGB pixels, say) by permutes instead of 3 W scalar stores.
struct TripleInterleave {
    alignas(32) std::int32_t lane[3][8];      // the source lane of output element 8 k + i
    alignas(32) std::int32_t fromB[3][8];     // -1 where that element is b's
    alignas(32) std::int32_t fromC[3][8];     // -1 where it is c's
};
inline constexpr TripleInterleave kTripleInterleave = [] {
    TripleInterleave t{};
    for (int k = 0; k < 3; ++k)
        for (int i = 0; i < 8; ++i) {
            const int e = 8 * k + i;
            t.lane[k][i] = e / 3;
            t.fromB[k][i] = e % 3 == 1 ? -1 : 0;
            t.fromC[k][i] = e % 3 == 2 ? -1 : 0;
        }
    return t;
}();

inline void storeTriples(float* p, vfloat<8> a, vfloat<8> b, vfloat<8> c)
{
    for (int k = 0; k < 3; ++k) {
        const __m256i lane = _mm256_load_si256(reinterpret_cast<const __m256i*>(kTripleInterleave.lane[k]));
        const __m256 fromB = _mm256_castsi256_ps(_mm256_load_si256(reinterpret_cast<const __m256i*>(kTripleInterleave.fromB[k])));
        const __m256 fromC = _mm256_castsi256_ps(_mm256_load_si256(reinterpret_cast<const __m256i*>(kTripleInterleave.fromC[k])));
        __m256 v = _mm256_blendv_ps(_mm256_permutevar8x32_ps(a.m, lane), _mm256_permutevar8x32_ps(b.m, lane), fromB);
        v = _mm256_blendv_ps(v, _mm256_permutevar8x32_ps(c.m, lane), fromC);
        _mm256_storeu_ps(p + 8 * k, v);
    }
}

// transposeRows16: rows[k][j] = lane k of v[j], for the 16 vectors v[0 .. 16)
// and every lane k < W: W records of 16 words (a 64-byte line each) built
// from their fields' lanes, by shuffles instead of 16 W scalar moves.
// rows: 64-byte aligned.
inline void transposeRows16(const vint<8> v[16], std::uint32_t (*rows)[16])
{
    for (int half = 0; half < 2; ++half) { // words 8 half .. 8 half + 7 of every record
        // 4 x 4 transposes within each 128-bit part: u[4 g + m]'s part p
        // holds words 8 half + 4 g .. + 3 of record 4 p + m.
        __m256i u[8];
        for (int g = 0; g < 2; ++g) {
            const vint<8>* r = v + 8 * half + 4 * g;
            const __m256i t0 = _mm256_unpacklo_epi32(r[0].m, r[1].m), t1 = _mm256_unpackhi_epi32(r[0].m, r[1].m);
            const __m256i t2 = _mm256_unpacklo_epi32(r[2].m, r[3].m), t3 = _mm256_unpackhi_epi32(r[2].m, r[3].m);
            u[4 * g + 0] = _mm256_unpacklo_epi64(t0, t2), u[4 * g + 1] = _mm256_unpackhi_epi64(t0, t2);
            u[4 * g + 2] = _mm256_unpacklo_epi64(t1, t3), u[4 * g + 3] = _mm256_unpackhi_epi64(t1, t3);
        }
        for (int m = 0; m < 4; ++m) {
            _mm256_store_si256(reinterpret_cast<__m256i*>(rows[m] + 8 * half), _mm256_permute2x128_si256(u[m], u[4 + m], 0x20));
            _mm256_store_si256(reinterpret_cast<__m256i*>(rows[4 + m] + 8 * half), _mm256_permute2x128_si256(u[m], u[4 + m], 0x31));
        }
    }
}

// A 4 x 4 transpose in each 128-bit half: word j of half h of s[m] is
// plane j (a, b, c, d) of lane 4 h + m.
inline void transpose4InHalves(__m256 a, __m256 b, __m256 c, __m256 d, __m256 s[4])
{
    const __m256 t0 = _mm256_unpacklo_ps(a, b), t1 = _mm256_unpackhi_ps(a, b);
    const __m256 t2 = _mm256_unpacklo_ps(c, d), t3 = _mm256_unpackhi_ps(c, d);
    s[0] = _mm256_shuffle_ps(t0, t2, _MM_SHUFFLE(1, 0, 1, 0));
    s[1] = _mm256_shuffle_ps(t0, t2, _MM_SHUFFLE(3, 2, 3, 2));
    s[2] = _mm256_shuffle_ps(t1, t3, _MM_SHUFFLE(1, 0, 1, 0));
    s[3] = _mm256_shuffle_ps(t1, t3, _MM_SHUFFLE(3, 2, 3, 2));
}

// storeQuads: p[4 i + j] = lane i of plane j (a, b, c, d), j < 4: four
// planes as W contiguous 16-byte records (ScreenVertex, say; integer words
// bit-cast to float), the inverse of gatherQuads' transpose. After the
// transpose in halves, output vector k holds the records of lanes 2 k and 2 k + 1.
inline void storeQuads(float* p, vfloat<8> a, vfloat<8> b, vfloat<8> c, vfloat<8> d)
{
    __m256 s[4];
    transpose4InHalves(a.m, b.m, c.m, d.m, s);
    _mm256_storeu_ps(p, _mm256_permute2f128_ps(s[0], s[1], 0x20));
    _mm256_storeu_ps(p + 8, _mm256_permute2f128_ps(s[2], s[3], 0x20));
    _mm256_storeu_ps(p + 16, _mm256_permute2f128_ps(s[0], s[1], 0x31));
    _mm256_storeu_ps(p + 24, _mm256_permute2f128_ps(s[2], s[3], 0x31));
}

// storeRecords13: p[13 i + j] = v[j] lane i, j < 13: thirteen planes as W
// contiguous 52-byte records (ClipVertex, say). An 8 x 8 transpose of planes
// 0 .. 7 gives lane i's words 0 .. 7, another of planes 8 .. 12 (13 .. 15
// left out) its words 8 .. 12 and 3 junk words; these are stored at
// p + 13 i + 8 before the next record, which overwrites the junk. The last
// record's words 8 .. 12 are stored as 4 + 1, so nothing outside
// p[0 .. 13 W) is written.
inline void storeRecords13(float* p, const vfloat<8> v[13])
{
    __m256 s[16];
    for (int g = 0; g < 3; ++g) // planes 4 g .. 4 g + 3 of lane 4 h + m in half h of s[4 g + m]
        transpose4InHalves(v[4 * g].m, v[4 * g + 1].m, v[4 * g + 2].m, v[4 * g + 3].m, s + 4 * g);
    // Plane 12 alone: word 0 of half h of s[12 + m] is lane 4 h + m.
    s[12] = v[12].m;
    s[13] = _mm256_permute_ps(v[12].m, 1);
    s[14] = _mm256_permute_ps(v[12].m, 2);
    s[15] = _mm256_permute_ps(v[12].m, 3);
    // Lane i is half i / 4 of s[.. + m] (the permute's selector must be a
    // literal: a variable one compiles only when the loop is unrolled).
    const auto halves = [](int i, __m256 a, __m256 b) {
        return i < 4 ? _mm256_permute2f128_ps(a, b, 0x20) : _mm256_permute2f128_ps(a, b, 0x31);
    };
    for (int i = 0; i < 8; ++i) {
        const int m = i % 4;
        _mm256_storeu_ps(p + 13 * i, halves(i, s[m], s[4 + m]));
        if (i < 7) {
            _mm256_storeu_ps(p + 13 * i + 8, halves(i, s[8 + m], s[12 + m]));
        } else {
            _mm_storeu_ps(p + 13 * i + 8, _mm256_extractf128_ps(s[8 + m], 1));
            _mm_store_ss(p + 13 * i + 12, _mm256_extractf128_ps(s[12 + m], 1));
        }
    }
}

// packBytes: lane i = c0[i] | c1[i] << 8 | c2[i] << 16 | c3[i] << 24, each
// c saturated to [0, 255] first (below 0 gives 0, above 255 gives 255): four
// channels of 8-bit pixels. Two saturating packs put the bytes
// channel by channel in each 128-bit half (lanes 0-3, 4-7), a byte shuffle
// interleaves them there.
inline vint<8> packBytes(vint<8> c0, vint<8> c1, vint<8> c2, vint<8> c3)
{
    const __m256i bytes = _mm256_packus_epi16(_mm256_packs_epi32(c0.m, c1.m), _mm256_packs_epi32(c2.m, c3.m));
    const __m256i interleave = _mm256_setr_epi8(0, 4, 8, 12, 1, 5, 9, 13, 2, 6, 10, 14, 3, 7, 11, 15, 0, 4, 8, 12, 1,
                                                5, 9, 13, 2, 6, 10, 14, 3, 7, 11, 15);
    return vint<8>(_mm256_shuffle_epi8(bytes, interleave));
}

// storeBytes: p[i] = the low byte of lane i (std::uint8_t(lane), truncating),
// i < W: outcodes, say. A byte shuffle gathers each half's four low bytes.
inline void storeBytes(std::uint8_t* p, vint<8> v)
{
    const __m256i lowBytes = _mm256_setr_epi8(0, 4, 8, 12, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1,
                                              0, 4, 8, 12, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1);
    const __m256i low = _mm256_shuffle_epi8(v.m, lowBytes);
    const __m128i bytes = _mm_unpacklo_epi32(_mm256_castsi256_si128(low), _mm256_extracti128_si256(low, 1));
    _mm_storel_epi64(reinterpret_cast<__m128i*>(p), bytes);
}

// loadRows4 / storeRows4: a window of pixels 4 wide in consecutive rows of
// a row-major plane (row pitch `stride` elements), W / 4 rows per vector:
// lane k is p[(k / 4) stride + k % 4]. A tiny triangle's few pixels in one
// or two vectors, instead of one vector per row.
inline vfloat<8> loadRows4(const float* p, std::size_t stride)
{
    return vfloat<8>(_mm256_insertf128_ps(_mm256_castps128_ps256(_mm_loadu_ps(p)), _mm_loadu_ps(p + stride), 1));
}
inline vint<8> loadRows4(const std::uint32_t* p, std::size_t stride)
{
    const __m128i r0 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p));
    const __m128i r1 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + stride));
    return vint<8>(_mm256_inserti128_si256(_mm256_castsi128_si256(r0), r1, 1));
}
inline void storeRows4(float* p, std::size_t stride, vfloat<8> v)
{
    _mm_storeu_ps(p, _mm256_castps256_ps128(v.m));
    _mm_storeu_ps(p + stride, _mm256_extractf128_ps(v.m, 1));
}
inline void storeRows4(std::uint32_t* p, std::size_t stride, vint<8> v)
{
    _mm_storeu_si128(reinterpret_cast<__m128i*>(p), _mm256_castsi256_si128(v.m));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(p + stride), _mm256_extracti128_si256(v.m, 1));
}

// storeRows4Where: storeRows4 of v in the lanes of m, the others as they
// were; old is the window as the caller loaded it (loadRows4). A blend and
// storeRows4 (see storeWhere).
inline void storeRows4Where(vbool<8> m, float* p, std::size_t stride, vfloat<8> v, vfloat<8> old)
{
    storeRows4(p, stride, select(m, v, old));
}
inline void storeRows4Where(vbool<8> m, std::uint32_t* p, std::size_t stride, vint<8> v, vint<8> old)
{
    storeRows4(p, stride, select(m, v, old));
}

// Doubles, for set-up's exact plane arithmetic (geometry/triangle_setup.cpp
// computes the same values one triangle at a time): N = size lanes, loaded
// from int32 or float (exact conversions) and stored rounded to float. No
// FMA: every product and sum is rounded on its own, as in the scalar code.
struct vdouble {
    __m256d m;
    vdouble() = default;
    explicit vdouble(__m256d v) : m(v) {}
    vdouble(double v) : m(_mm256_set1_pd(v)) {}
    static constexpr int size = 4;
    static vdouble load(const std::int32_t* p) { return vdouble(_mm256_cvtepi32_pd(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p)))); }
    static vdouble load(const float* p) { return vdouble(_mm256_cvtps_pd(_mm_loadu_ps(p))); }
    void storeFloat(float* p) const { _mm_storeu_ps(p, _mm256_cvtpd_ps(m)); }
};
inline vdouble operator+(vdouble a, vdouble b) { return vdouble(_mm256_add_pd(a.m, b.m)); }
inline vdouble operator*(vdouble a, vdouble b) { return vdouble(_mm256_mul_pd(a.m, b.m)); }
inline vdouble operator/(vdouble a, vdouble b) { return vdouble(_mm256_div_pd(a.m, b.m)); }

} // namespace phongrast::avx2

// The vector types every instruction set provides, declared once per ISA
// namespace. Included only by an ISA header (vfloat1_scalar.h,
// vfloat4_sse4.h, vfloat8_avx2.h, vfloat16_avx512.h), after it has defined
// PHONGRAST_ISA_NAMESPACE.
//
// Conventions (all widths W):
// - vfloat<W>: W floats; vint<W>: W signed 32-bit integers; vbool<W>: a mask
//   of W lanes (all-ones/all-zeros lanes on SSE/AVX2, a __mmask16 on AVX-512,
//   a bool for W = 1).
// - Operations are lower-case free functions (select, any, none, madd, min,
//   max, sqrt, rsqrt, rcp, ...) and the usual operators, Embree style.
// - Float compares are ordered (false when either side is NaN), except !=.
// - min(a, b) = a < b ? a : b and max(a, b) = a > b ? a : b, lane by lane,
//   exactly as written (so max(0, z) keeps a NaN z, like x86 MINPS/MAXPS).
// - madd(a, b, c) = a b + c, fused where the ISA has FMA: never use it where
//   results must be bit-identical to a plain multiply and add (depth).
// - rsqrt and rcp are refined with one Newton-Raphson step: relative error
//   below 2^-21 (see the ISA headers; tested in tests/test_simd_ops.cpp).
//
// Every type lives in phongrast::<isa> so that inline functions compiled with
// one instruction set's flags never merge (ODR) with another's.
#pragma once

#ifndef PHONGRAST_ISA_NAMESPACE
#error "include an ISA header (simd/vfloat*_*.h) instead of simd/vtypes.h"
#endif

namespace phongrast::PHONGRAST_ISA_NAMESPACE {

template<int W> struct vfloat;
template<int W> struct vint;
template<int W> struct vbool;

template<int W> inline vfloat<W>& operator+=(vfloat<W>& a, vfloat<W> b) { return a = a + b; }
template<int W> inline vfloat<W>& operator-=(vfloat<W>& a, vfloat<W> b) { return a = a - b; }
template<int W> inline vfloat<W>& operator*=(vfloat<W>& a, vfloat<W> b) { return a = a * b; }
template<int W> inline vint<W>& operator+=(vint<W>& a, vint<W> b) { return a = a + b; }
template<int W> inline vbool<W>& operator&=(vbool<W>& a, vbool<W> b) { return a = a & b; }
template<int W> inline vbool<W>& operator|=(vbool<W>& a, vbool<W> b) { return a = a | b; }

} // namespace phongrast::PHONGRAST_ISA_NAMESPACE

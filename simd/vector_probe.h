// The vector operations of every instruction set, callable from baseline code
// over arrays: how tests/test_simd_ops.cpp checks each operation against
// plain C (in the spirit of llvmpipe's lp_test_arit) without being compiled
// with any instruction set's flags itself.
//
// Every function processes n elements, n a multiple of 16, W lanes at a time.
#pragma once

#include "phongrast/render.h"

#include <cstddef>
#include <cstdint>

namespace phongrast {

enum class FloatOp1 : std::uint8_t { Neg, Abs, Sqrt, Rsqrt, Rcp, Floor, Round, Log, Exp };
enum class FloatOp2 : std::uint8_t { Add, Sub, Mul, Div, Min, Max };
enum class FloatOp3 : std::uint8_t { Madd, Nmadd };
enum class CompareOp : std::uint8_t { Lt, Le, Gt, Ge, Eq, Ne };
enum class IntOp : std::uint8_t { Add, Sub, Mul, And, Or, Xor, Shl, Sra, Srl, Min, Max, Eq, Lt, Gt };

struct VectorProbe {
    int lanes;
    void (*float1)(FloatOp1 op, const float* a, float* out, std::size_t n);
    void (*float2)(FloatOp2 op, const float* a, const float* b, float* out, std::size_t n);
    void (*float3)(FloatOp3 op, const float* a, const float* b, const float* c, float* out, std::size_t n);
    void (*pow)(const float* x, float exponent, float* out, std::size_t n);
    // out = select(a op b, 1, 0): compares and integer select together.
    void (*compare)(CompareOp op, const float* a, const float* b, std::int32_t* out, std::size_t n);
    // Shifts use `shift` as the count; compares give select(m, -1, 0).
    void (*int2)(IntOp op, const std::int32_t* a, const std::int32_t* b, int shift, std::int32_t* out,
                 std::size_t n);
    void (*toFloat)(const std::int32_t* a, float* out, std::size_t n);
    void (*toInt)(const float* a, std::int32_t* out, std::size_t n); // truncation
    // Per vector of W lanes (mask lane i = on[i] != 0): any, none, all, popcount,
    // and the first-n-lanes mask of n = on[first lane of the vector] & 31.
    void (*maskReduce)(const std::int32_t* on, std::int32_t* anyOut, std::int32_t* noneOut, std::int32_t* allOut,
                       std::int32_t* countOut, std::int32_t* firstLanesOut, std::size_t n);
    // loaded = maskedLoad(on, src); maskedStore(on, stored, src), float and uint32.
    void (*masked)(const std::int32_t* on, const float* src, float* loaded, float* stored,
                   const std::uint32_t* srcInt, std::uint32_t* loadedInt, std::uint32_t* storedInt, std::size_t n);
    // loadTriples over 3 n packed words: out[j n + i] = word j of triple i.
    void (*triples)(const std::uint32_t* words, std::uint32_t* out, std::size_t n);
    // gatherQuads of records[4 index[i] .. + 4) for i < n: out[j n + i] = word j;
    // gatherQuadsStrided at stride 13 of records + 2 into strided[j n + i].
    void (*quads)(const float* records, const std::int32_t* index, float* out, float* strided, std::size_t n);
    // storeTriples of planes[j n + i] (j < 3, i < n) into out[3 i + j].
    void (*interleave)(const float* planes, float* out, std::size_t n);
    // loadTriples on floats over 3 n packed floats: out[j n + i] = float j of triple i.
    void (*floatTriples)(const float* words, float* out, std::size_t n);
    // storeQuads of planes[j n + i] (j < 4, i < n) into out[4 i + j].
    void (*quadInterleave)(const float* planes, float* out, std::size_t n);
    // storeRecords13 of planes[j n + i] (j < 13, i < n) into out[13 i + j].
    void (*records13)(const float* planes, float* out, std::size_t n);
    // storeBytes of a[i] into out[i].
    void (*bytes)(const std::int32_t* a, std::uint8_t* out, std::size_t n);
    // The window of loadRows4 at plane + at, stride elements a row: loaded
    // into out[0 .. W), float and uint32; then storeRows4 of the loaded
    // lanes + 1 into the same window of the planes.
    void (*rows4)(float* plane, std::uint32_t* planeInt, std::size_t at, std::size_t stride, float* out,
                  std::uint32_t* outInt);
    // transposeRows16 of words[j n + i] (j < 16, i < n) into out[16 i + j].
    void (*rows16)(const std::uint32_t* words, std::uint32_t* out, std::size_t n);
    // Per vector of W lanes: reduceMin, reduceMax and reduceAdd of a, and
    // reduceMin of f, into out[4 v + 0 .. 3] (the float's bits last).
    void (*lanesReduce)(const std::int32_t* a, const float* f, std::int32_t* out, std::size_t n);
    // packBytes of c[0 n + i], c[1 n + i], c[2 n + i], c[3 n + i] into out[i].
    void (*packBytes)(const std::int32_t* c, std::uint32_t* out, std::size_t n);
    // The W lanes at plane + at (rows4: the window of loadRows4 there, stride
    // elements a row) loaded, then written back + 1 by storeWhere
    // (storeRows4Where) in the lanes k with on[k] != 0, float and uint32.
    void (*storeWhere)(const std::int32_t* on, bool rows4, float* plane, std::uint32_t* planeInt, std::size_t at,
                       std::size_t stride);
};

// The probe of a supported instruction set, nullptr otherwise (Auto: the
// resolved one).
const VectorProbe* vectorProbe(Isa isa);

} // namespace phongrast

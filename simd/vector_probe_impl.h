// The VectorProbe (simd/vector_probe.h) written once over W; each
// vector_probe.<isa>.cpp includes its ISA header and then this file.
#pragma once

#ifndef PHONGRAST_ISA_NAMESPACE
#error "include an ISA header (simd/vfloat*_*.h) before simd/vector_probe_impl.h"
#endif

#include "simd/vector_probe.h"
#include "simd/vmath.h"

#include <cstring>

namespace phongrast::PHONGRAST_ISA_NAMESPACE {

template<int W> struct ProbeImpl {
    using F = vfloat<W>;
    using I = vint<W>;
    using B = vbool<W>;

    static void float1(FloatOp1 op, const float* a, float* out, std::size_t n)
    {
        for (std::size_t i = 0; i < n; i += W) {
            const F x = F::load(a + i);
            F r;
            switch (op) {
            case FloatOp1::Neg: r = -x; break;
            case FloatOp1::Abs: r = abs(x); break;
            case FloatOp1::Sqrt: r = sqrt(x); break;
            case FloatOp1::Rsqrt: r = rsqrt(x); break;
            case FloatOp1::Rcp: r = rcp(x); break;
            case FloatOp1::Floor: r = floor(x); break;
            case FloatOp1::Round: r = round(x); break;
            case FloatOp1::Log: r = fastLog(x); break;
            case FloatOp1::Exp: r = fastExp(x); break;
            }
            r.store(out + i);
        }
    }
    static void float2(FloatOp2 op, const float* a, const float* b, float* out, std::size_t n)
    {
        for (std::size_t i = 0; i < n; i += W) {
            const F x = F::load(a + i), y = F::load(b + i);
            F r;
            switch (op) {
            case FloatOp2::Add: r = x + y; break;
            case FloatOp2::Sub: r = x - y; break;
            case FloatOp2::Mul: r = x * y; break;
            case FloatOp2::Div: r = x / y; break;
            case FloatOp2::Min: r = min(x, y); break;
            case FloatOp2::Max: r = max(x, y); break;
            }
            r.store(out + i);
        }
    }
    static void float3(FloatOp3 op, const float* a, const float* b, const float* c, float* out, std::size_t n)
    {
        for (std::size_t i = 0; i < n; i += W) {
            const F x = F::load(a + i), y = F::load(b + i), z = F::load(c + i);
            (op == FloatOp3::Madd ? madd(x, y, z) : nmadd(x, y, z)).store(out + i);
        }
    }
    static void pow(const float* x, float e, float* out, std::size_t n)
    {
        for (std::size_t i = 0; i < n; i += W) fastPow(F::load(x + i), e).store(out + i);
    }
    static void compare(CompareOp op, const float* a, const float* b, std::int32_t* out, std::size_t n)
    {
        for (std::size_t i = 0; i < n; i += W) {
            const F x = F::load(a + i), y = F::load(b + i);
            B m;
            switch (op) {
            case CompareOp::Lt: m = x < y; break;
            case CompareOp::Le: m = x <= y; break;
            case CompareOp::Gt: m = x > y; break;
            case CompareOp::Ge: m = x >= y; break;
            case CompareOp::Eq: m = x == y; break;
            case CompareOp::Ne: m = x != y; break;
            }
            select(m, I(1), I(0)).store(out + i);
        }
    }
    static void int2(IntOp op, const std::int32_t* a, const std::int32_t* b, int shift, std::int32_t* out,
                     std::size_t n)
    {
        for (std::size_t i = 0; i < n; i += W) {
            const I x = I::load(a + i), y = I::load(b + i);
            I r;
            switch (op) {
            case IntOp::Add: r = x + y; break;
            case IntOp::Sub: r = x - y; break;
            case IntOp::Mul: r = x * y; break;
            case IntOp::And: r = x & y; break;
            case IntOp::Or: r = x | y; break;
            case IntOp::Xor: r = x ^ y; break;
            case IntOp::Shl: r = x << shift; break;
            case IntOp::Sra: r = x >> shift; break;
            case IntOp::Srl: r = srl(x, shift); break;
            case IntOp::Min: r = min(x, y); break;
            case IntOp::Max: r = max(x, y); break;
            case IntOp::Eq: r = select(x == y, I(-1), I(0)); break;
            case IntOp::Lt: r = select(x < y, I(-1), I(0)); break;
            case IntOp::Gt: r = select(x > y, I(-1), I(0)); break;
            }
            r.store(out + i);
        }
    }
    static void toFloatArray(const std::int32_t* a, float* out, std::size_t n)
    {
        for (std::size_t i = 0; i < n; i += W) toFloat(I::load(a + i)).store(out + i);
    }
    static void toIntArray(const float* a, std::int32_t* out, std::size_t n)
    {
        for (std::size_t i = 0; i < n; i += W) toInt(F::load(a + i)).store(out + i);
    }
    static void maskReduce(const std::int32_t* on, std::int32_t* anyOut, std::int32_t* noneOut,
                           std::int32_t* allOut, std::int32_t* countOut, std::int32_t* firstOut, std::size_t n)
    {
        for (std::size_t i = 0; i < n; i += W) {
            const B m = I::load(on + i) != I(0);
            const std::size_t v = i / W;
            anyOut[v] = any(m);
            noneOut[v] = none(m);
            allOut[v] = all(m);
            countOut[v] = popcount(m);
            select(firstLanes(on[i] & 31), I(1), I(0)).store(firstOut + i);
        }
    }
    static void masked(const std::int32_t* on, const float* src, float* loaded, float* stored,
                       const std::uint32_t* srcInt, std::uint32_t* loadedInt, std::uint32_t* storedInt, std::size_t n)
    {
        for (std::size_t i = 0; i < n; i += W) {
            const B m = I::load(on + i) != I(0);
            maskedLoad(m, src + i).store(loaded + i);
            maskedStore(m, stored + i, F::load(src + i));
            maskedLoad(m, srcInt + i).store(loadedInt + i);
            maskedStore(m, storedInt + i, I::load(srcInt + i));
        }
    }

    static void triples(const std::uint32_t* words, std::uint32_t* out, std::size_t n)
    {
        for (std::size_t i = 0; i < n; i += W) {
            I v[3];
            loadTriples(words + 3 * i, v);
            for (int j = 0; j < 3; ++j) v[j].store(out + std::size_t(j) * n + i);
        }
    }

    static void quads(const float* records, const std::int32_t* index, float* out, float* strided, std::size_t n)
    {
        for (std::size_t i = 0; i < n; i += W) {
            F v[4];
            gatherQuads(records, I::load(index + i), v);
            for (int j = 0; j < 4; ++j) v[j].store(out + std::size_t(j) * n + i);
            gatherQuadsStrided(records + 2, I::load(index + i), 13, v);
            for (int j = 0; j < 4; ++j) v[j].store(strided + std::size_t(j) * n + i);
        }
    }

    static void interleave(const float* planes, float* out, std::size_t n)
    {
        for (std::size_t i = 0; i < n; i += W)
            storeTriples(out + 3 * i, F::load(planes + i), F::load(planes + n + i), F::load(planes + 2 * n + i));
    }

    static void floatTriples(const float* words, float* out, std::size_t n)
    {
        for (std::size_t i = 0; i < n; i += W) {
            F v[3];
            loadTriples(words + 3 * i, v);
            for (int j = 0; j < 3; ++j) v[j].store(out + std::size_t(j) * n + i);
        }
    }

    static void quadInterleave(const float* planes, float* out, std::size_t n)
    {
        for (std::size_t i = 0; i < n; i += W)
            storeQuads(out + 4 * i, F::load(planes + i), F::load(planes + n + i), F::load(planes + 2 * n + i),
                       F::load(planes + 3 * n + i));
    }

    static void records13(const float* planes, float* out, std::size_t n)
    {
        for (std::size_t i = 0; i < n; i += W) {
            F v[13];
            for (int j = 0; j < 13; ++j) v[j] = F::load(planes + std::size_t(j) * n + i);
            storeRecords13(out + 13 * i, v);
        }
    }

    static void bytes(const std::int32_t* a, std::uint8_t* out, std::size_t n)
    {
        for (std::size_t i = 0; i < n; i += W) storeBytes(out + i, I::load(a + i));
    }

    static void rows4(float* plane, std::uint32_t* planeInt, std::size_t at, std::size_t stride, float* out,
                      std::uint32_t* outInt)
    {
        const F v = loadRows4(plane + at, stride);
        const I vi = loadRows4(planeInt + at, stride);
        v.store(out);
        vi.store(outInt);
        storeRows4(plane + at, stride, v + F(1.0f));
        storeRows4(planeInt + at, stride, vi + I(1));
    }

    static void rows16(const std::uint32_t* words, std::uint32_t* out, std::size_t n)
    {
        for (std::size_t i = 0; i < n; i += W) {
            I v[16];
            for (int j = 0; j < 16; ++j) v[j] = I::load(words + std::size_t(j) * n + i);
            alignas(64) std::uint32_t rows[W][16];
            transposeRows16(v, rows);
            for (int k = 0; k < W; ++k)
                for (int j = 0; j < 16; ++j) out[16 * (i + std::size_t(k)) + std::size_t(j)] = rows[k][j];
        }
    }

    static void lanesReduce(const std::int32_t* a, const float* f, std::int32_t* out, std::size_t n)
    {
        for (std::size_t i = 0; i < n; i += W) {
            const I v = I::load(a + i);
            std::int32_t* o = out + 4 * (i / W);
            o[0] = reduceMin(v);
            o[1] = reduceMax(v);
            o[2] = reduceAdd(v);
            const float least = reduceMin(F::load(f + i));
            std::memcpy(&o[3], &least, sizeof least);
        }
    }

    static void packBytesArray(const std::int32_t* c, std::uint32_t* out, std::size_t n)
    {
        for (std::size_t i = 0; i < n; i += W)
            packBytes(I::load(c + i), I::load(c + n + i), I::load(c + 2 * n + i), I::load(c + 3 * n + i)).store(out + i);
    }

    static void storeWhereProbe(const std::int32_t* on, bool rows4, float* plane, std::uint32_t* planeInt,
                                std::size_t at, std::size_t stride)
    {
        const vbool<W> m = I::load(on) != I(0);
        if (rows4) {
            const F v = loadRows4(plane + at, stride);
            const I vi = loadRows4(planeInt + at, stride);
            storeRows4Where(m, plane + at, stride, v + F(1.0f), v);
            storeRows4Where(m, planeInt + at, stride, vi + I(1), vi);
        } else {
            const F v = F::load(plane + at);
            const I vi = I::load(planeInt + at);
            storeWhere(m, plane + at, v + F(1.0f), v);
            storeWhere(m, planeInt + at, vi + I(1), vi);
        }
    }

    static constexpr VectorProbe table()
    {
        return {W, &float1, &float2, &float3, &pow, &compare, &int2, &toFloatArray, &toIntArray, &maskReduce,
                &masked, &triples, &quads, &interleave, &floatTriples, &quadInterleave, &records13, &bytes, &rows4,
                &rows16, &lanesReduce, &packBytesArray, &storeWhereProbe};
    }
};

} // namespace phongrast::PHONGRAST_ISA_NAMESPACE

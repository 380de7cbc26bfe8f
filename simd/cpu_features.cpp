#include "simd/cpu_features.h"

#include <cpuid.h>
#include <cstdint>

namespace phongrast {
namespace {

// XGETBV without -mxsave: the raw instruction (0f 01 d0), valid once CPUID
// reports OSXSAVE.
std::uint64_t readXcr0()
{
    std::uint32_t lo = 0, hi = 0;
    __asm__ volatile(".byte 0x0f, 0x01, 0xd0" : "=a"(lo), "=d"(hi) : "c"(0));
    return (std::uint64_t(hi) << 32) | lo;
}

CpuFeatures detect()
{
    CpuFeatures f;
    unsigned a = 0, b = 0, c = 0, d = 0;
    if (!__get_cpuid(0, &a, &b, &c, &d)) return f;
    const unsigned maxLeaf = a;
    __cpuid(1, a, b, c, d);
    f.sse41 = (c >> 19) & 1;
    f.fma = (c >> 12) & 1;
    f.f16c = (c >> 29) & 1;
    f.avx = (c >> 28) & 1;
    const bool osxsave = (c >> 27) & 1;
    if (osxsave) {
        const std::uint64_t xcr0 = readXcr0();
        f.osYmm = (xcr0 & 0x6) == 0x6;
        f.osZmm = f.osYmm && (xcr0 & 0xe0) == 0xe0;
    }
    if (maxLeaf >= 7) {
        __cpuid_count(7, 0, a, b, c, d);
        f.bmi1 = (b >> 3) & 1;
        f.avx2 = (b >> 5) & 1;
        f.bmi2 = (b >> 8) & 1;
        f.avx512f = (b >> 16) & 1;
        f.avx512dq = (b >> 17) & 1;
        f.avx512bw = (b >> 30) & 1;
        f.avx512vl = (b >> 31) & 1;
    }
    if (__get_cpuid(0x80000001u, &a, &b, &c, &d)) f.lzcnt = (c >> 5) & 1;
    return f;
}

} // namespace

const CpuFeatures& cpuFeatures()
{
    static const CpuFeatures features = detect();
    return features;
}

} // namespace phongrast

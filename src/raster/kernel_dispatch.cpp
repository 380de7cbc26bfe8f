// Choosing the kernels at run time (baseline x86-64 code).
//
// Auto means the best instruction set CPUID and XGETBV report, optionally
// capped by the environment variable PHONGRAST_ISA = scalar | sse4 | avx2 |
// avx512 | auto (for CI: run the whole suite as an older CPU would). An
// explicit request is capped to what the machine supports and falls back
// AVX-512 -> AVX2 -> SSE4.1 -> scalar; the variable does not lower it.
#include "raster/kernel_isa_tables.h"

#include "phongrast/error.h"
#include "simd/cpu_features.h"

#include <algorithm>
#include <cstdlib>
#include <string>

namespace phongrast {
namespace {

Isa envCap()
{
    const char* value = std::getenv("PHONGRAST_ISA");
    if (!value || !*value) return Isa::Avx512;
    const std::optional<Isa> isa = parseIsa(value);
    if (!isa)
        throw Error(std::string("environment variable PHONGRAST_ISA='") + value +
                    "': expected scalar, sse4, avx2, avx512 or auto");
    return *isa == Isa::Auto ? Isa::Avx512 : *isa;
}

} // namespace

Isa detectIsa()
{
    const CpuFeatures& f = cpuFeatures();
    if (f.hasAvx512()) return Isa::Avx512;
    if (f.hasAvx2()) return Isa::Avx2;
    if (f.hasSse4()) return Isa::Sse4;
    return Isa::Scalar;
}

bool isaSupported(Isa isa)
{
    switch (isa) {
    case Isa::Scalar: return true;
    case Isa::Sse4: return cpuFeatures().hasSse4();
    case Isa::Avx2: return cpuFeatures().hasAvx2();
    case Isa::Avx512: return cpuFeatures().hasAvx512();
    case Isa::Auto: return true;
    }
    return false;
}

Isa resolveIsa(Isa requested)
{
    // The enumerators are ordered Scalar < Sse4 < Avx2 < Avx512.
    Isa isa = requested == Isa::Auto ? std::min(detectIsa(), envCap()) : requested;
    while (!isaSupported(isa)) isa = Isa(std::uint8_t(isa) - 1);
    return isa;
}

const KernelTable& kernelTable(Isa resolved)
{
    // Never hand out kernels the CPU cannot run, whatever the caller passed.
    switch (resolveIsa(resolved)) {
    case Isa::Avx512: return avx512::kKernels;
    case Isa::Avx2: return avx2::kKernels;
    case Isa::Sse4: return sse4::kKernels;
    default: return scalar::kKernels;
    }
}

} // namespace phongrast

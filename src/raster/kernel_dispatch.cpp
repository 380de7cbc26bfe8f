// Choosing the kernels at run time (baseline x86-64 code).
//
// The machine's instruction set is the best one CPUID and XGETBV report,
// capped by the environment variable PHONGRAST_ISA = scalar | sse4 | avx2 |
// avx512 | auto, so that a test run on a new CPU can behave as an older
// one would, in every part: kernels, tests' checks of what is supported, and
// the picker's Embree device and packet width. Auto means the machine's; an
// explicit request is capped to it and falls back AVX-512 -> AVX2 ->
// SSE4.1 -> scalar.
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

// The enumerators are ordered Scalar < Sse4 < Avx2 < Avx512, and a CPU that
// runs one runs those below it.
Isa machineIsa() { return std::min(detectIsa(), envCap()); }

bool isaSupported(Isa isa) { return isa == Isa::Auto || isa <= machineIsa(); }

Isa resolveIsa(Isa requested)
{
    const Isa machine = machineIsa();
    return requested == Isa::Auto ? machine : std::min(requested, machine);
}

const KernelTable& kernelTable(Isa resolved)
{
    // Never hand out kernels the CPU cannot run, whatever the caller passed
    // (the environment's cap aside: tests force an ISA below it).
    switch (std::min(resolved == Isa::Auto ? machineIsa() : resolved, detectIsa())) {
    case Isa::Avx512: return avx512::kKernels;
    case Isa::Avx2: return avx2::kKernels;
    case Isa::Sse4: return sse4::kKernels;
    default: return scalar::kKernels;
    }
}

} // namespace phongrast

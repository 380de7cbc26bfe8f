// The kernels for avx512 (W = 16), compiled with avx512's flags only. Reachable only
// through kernelTable() once CPUID has said yes (raster/kernel_dispatch.cpp).
// GCC 12 warns inside its own AVX-512 intrinsics (_mm512_undefined_*, GCC bug
// 105593): a false positive, silenced for this file only.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"
#include "simd/vfloat16_avx512.h"
#include "raster/kernels_impl.h"

#include "raster/kernel_isa_tables.h"

namespace phongrast::avx512 {
// constinit: no initialiser compiled with this ISA's flags runs at start-up.
constinit const KernelTable kKernels = makeKernelTable<16>(Isa::Avx512, "avx512");
} // namespace phongrast::avx512

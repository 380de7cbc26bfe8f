// The kernels for avx2 (W = 8), compiled with avx2's flags only. Reachable only
// through kernelTable() once CPUID has said yes (raster/kernel_dispatch.cpp).
#include "simd/vfloat8_avx2.h"
#include "raster/kernels_impl.h"

#include "raster/kernel_isa_tables.h"

namespace phongrast::avx2 {
// constinit: no initialiser compiled with this ISA's flags runs at start-up.
constinit const KernelTable kKernels = makeKernelTable<8>(Isa::Avx2, "avx2");
} // namespace phongrast::avx2

// The kernels for sse4 (W = 4), compiled with sse4's flags only. Reachable only
// through kernelTable() once CPUID has said yes (raster/kernel_dispatch.cpp).
#include "simd/vfloat4_sse4.h"
#include "raster/kernels_impl.h"

#include "raster/kernel_isa_tables.h"

namespace phongrast::sse4 {
// constinit: no initialiser compiled with this ISA's flags runs at start-up.
constinit const KernelTable kKernels = makeKernelTable<4>(Isa::Sse4, "sse4");
} // namespace phongrast::sse4

// The kernel table of each instruction set, defined in that set's own
// translation unit (kernels.<isa>.cpp, kernels_scalar.cpp). Only
// kernel_dispatch.cpp may name them: everything else goes through
// kernelTable(resolveIsa(...)), which checks CPUID first.
#pragma once

#include "raster/kernel_table.h"

namespace phongrast {
namespace scalar { extern const KernelTable kKernels; }
namespace sse4 { extern const KernelTable kKernels; }
namespace avx2 { extern const KernelTable kKernels; }
namespace avx512 { extern const KernelTable kKernels; }
} // namespace phongrast

// The kernels at W = 1 (plain scalars), compiled for baseline x86-64: what
// runs when CPUID offers nothing better, and the width the others are
// compared with.
#include "simd/vfloat1_scalar.h"
#include "raster/kernels_impl.h"

#include "raster/kernel_isa_tables.h"

namespace phongrast::scalar {
constinit const KernelTable kKernels = makeKernelTable<1>(Isa::Scalar, "scalar");
} // namespace phongrast::scalar

// The VectorProbe of W = 1 (baseline x86-64) and the choice among them.
#include "simd/vfloat1_scalar.h"
#include "simd/vector_probe_impl.h"

#include "raster/kernel_table.h"

namespace phongrast {
namespace sse4 { extern const VectorProbe kVectorProbe; }
namespace avx2 { extern const VectorProbe kVectorProbe; }
namespace avx512 { extern const VectorProbe kVectorProbe; }
namespace scalar {
constinit const VectorProbe kVectorProbe = ProbeImpl<1>::table();
} // namespace scalar

const VectorProbe* vectorProbe(Isa isa)
{
    if (isa == Isa::Auto) isa = resolveIsa(Isa::Auto);
    if (!isaSupported(isa)) return nullptr;
    switch (isa) {
    case Isa::Scalar: return &scalar::kVectorProbe;
    case Isa::Sse4: return &sse4::kVectorProbe;
    case Isa::Avx2: return &avx2::kVectorProbe;
    case Isa::Avx512: return &avx512::kVectorProbe;
    case Isa::Auto: break;
    }
    return nullptr;
}

} // namespace phongrast

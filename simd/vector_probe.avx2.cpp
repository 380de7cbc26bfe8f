// The VectorProbe of avx2 (W = 8), compiled with avx2's flags only.
#include "simd/vfloat8_avx2.h"
#include "simd/vector_probe_impl.h"

namespace phongrast::avx2 {
// constinit: no initialiser compiled with this ISA's flags may run at start-up.
extern const VectorProbe kVectorProbe;
constinit const VectorProbe kVectorProbe = ProbeImpl<8>::table();
} // namespace phongrast::avx2

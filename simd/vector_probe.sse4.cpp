// The VectorProbe of sse4 (W = 4), compiled with sse4's flags only.
#include "simd/vfloat4_sse4.h"
#include "simd/vector_probe_impl.h"

namespace phongrast::sse4 {
// constinit: no initialiser compiled with this ISA's flags may run at start-up.
extern const VectorProbe kVectorProbe;
constinit const VectorProbe kVectorProbe = ProbeImpl<4>::table();
} // namespace phongrast::sse4

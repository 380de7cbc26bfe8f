// The VectorProbe of avx512 (W = 16), compiled with avx512's flags only.
// GCC 12 warns inside its own AVX-512 intrinsics (_mm512_undefined_*, GCC bug
// 105593): a false positive, silenced for this file only.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"
#include "simd/vfloat16_avx512.h"
#include "simd/vector_probe_impl.h"

namespace phongrast::avx512 {
// constinit: no initialiser compiled with this ISA's flags may run at start-up.
extern const VectorProbe kVectorProbe;
constinit const VectorProbe kVectorProbe = ProbeImpl<16>::table();
} // namespace phongrast::avx512

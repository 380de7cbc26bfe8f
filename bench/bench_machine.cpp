// The machine's own arithmetic peak, the floor under any lighting kernel:
// fused multiply-adds per second on one core, 12 independent chains of
// 16-lane (AVX-512) or 8-lane (AVX2) FMAs and nothing else in the loop. The
// lighting's multiplies per pixel divided by this rate is the least time a
// frame's lighting can take here (README, "The speed targets").
//
//   build/phongrast_bench --benchmark_filter=Machine/
//
// Each kernel is compiled for its instruction set alone (a target attribute)
// and runs only where CPUID reports it.
#include "simd/cpu_features.h"

#include <benchmark/benchmark.h>

#include <immintrin.h>

#include <cstdint>

using namespace phongrast;

namespace {

constexpr std::int64_t kSteps = 1 << 20; // per iteration
constexpr int kChains = 12;               // FMAs per step

// Twelve chains cover the FMA latency of every x86 core so far (4-5 cycles
// on 2 pipes needs 8-10) and leave AVX2 two of its 16 registers for the
// constants. The asm barriers keep the chains in registers and the loop
// from being folded. A macro, not a template: a template's body would be
// compiled without the caller's target attribute, and the intrinsics would
// not inline into it.
#define PHONGRAST_FMA_CHAINS(fma)                                                                                      \
    for (std::int64_t k = 0; k < kSteps; ++k) {                                                                      \
        a0 = fma(a0, m, c), a1 = fma(a1, m, c), a2 = fma(a2, m, c), a3 = fma(a3, m, c);                              \
        a4 = fma(a4, m, c), a5 = fma(a5, m, c), a6 = fma(a6, m, c), a7 = fma(a7, m, c);                              \
        a8 = fma(a8, m, c), a9 = fma(a9, m, c), a10 = fma(a10, m, c), a11 = fma(a11, m, c);                          \
        asm volatile("" : "+v"(a0), "+v"(a1), "+v"(a2), "+v"(a3), "+v"(a4), "+v"(a5), "+v"(a6), "+v"(a7));           \
        asm volatile("" : "+v"(a8), "+v"(a9), "+v"(a10), "+v"(a11));                                                \
    }                                                                                                                  \
    return ((a0 + a1 + a2 + a3 + a4 + a5) + (a6 + a7 + a8 + a9 + a10 + a11))[0];

// A float, not a vector: baseline callers have no vector return ABI for it.
[[gnu::target("avx512f")]] float fmaChains512()
{
    const __m512 m = _mm512_set1_ps(0.999999f), c = _mm512_set1_ps(1e-7f);
    __m512 a0 = _mm512_set1_ps(1.0f), a1 = a0, a2 = a0, a3 = a0, a4 = a0, a5 = a0, a6 = a0, a7 = a0;
    __m512 a8 = a0, a9 = a0, a10 = a0, a11 = a0;
    PHONGRAST_FMA_CHAINS(_mm512_fmadd_ps)
}

[[gnu::target("avx2,fma")]] float fmaChains256()
{
    const __m256 m = _mm256_set1_ps(0.999999f), c = _mm256_set1_ps(1e-7f);
    __m256 a0 = _mm256_set1_ps(1.0f), a1 = a0, a2 = a0, a3 = a0, a4 = a0, a5 = a0, a6 = a0, a7 = a0;
    __m256 a8 = a0, a9 = a0, a10 = a0, a11 = a0;
    PHONGRAST_FMA_CHAINS(_mm256_fmadd_ps)
}

#undef PHONGRAST_FMA_CHAINS

template<class Chains> void fmaPeak(benchmark::State& state, bool supported, int lanes, Chains chains)
{
    if (!supported) {
        state.SkipWithError("this CPU lacks the instruction set");
        return;
    }
    for (auto _ : state) benchmark::DoNotOptimize(chains());
    state.counters["lane_fma/s"] = benchmark::Counter(double(kChains * kSteps * lanes), benchmark::Counter::kIsIterationInvariantRate);
    state.counters["fma/s"] = benchmark::Counter(double(kChains * kSteps), benchmark::Counter::kIsIterationInvariantRate);
}

void fma512(benchmark::State& state) { fmaPeak(state, cpuFeatures().hasAvx512(), 16, fmaChains512); }
void fma256(benchmark::State& state) { fmaPeak(state, cpuFeatures().hasAvx2(), 8, fmaChains256); }

BENCHMARK(fma512)->Name("Machine/fma/avx512");
BENCHMARK(fma256)->Name("Machine/fma/avx2");

} // namespace

// What this CPU and its operating system support, from CPUID and XGETBV.
// Compiled for baseline x86-64: this is what decides, before any AVX or
// AVX-512 instruction runs, whether those kernels may be used.
//
// An instruction set counts as usable only when the CPU reports it AND the OS
// saves its register state on context switches (XCR0, read with XGETBV once
// CPUID reports OSXSAVE): XMM+YMM state for AVX2, plus opmask and both halves
// of the ZMM state for AVX-512.
#pragma once

namespace phongrast {

struct CpuFeatures {
    bool sse41 = false;
    bool avx = false, avx2 = false, fma = false, bmi1 = false, bmi2 = false, lzcnt = false, f16c = false;
    bool avx512f = false, avx512bw = false, avx512dq = false, avx512vl = false;
    bool osYmm = false; // XCR0 bits 1-2: the OS saves XMM and YMM state
    bool osZmm = false; // XCR0 bits 5-7: the OS saves opmask and ZMM state

    // What the kernels of each instruction set need (the flags they are
    // compiled with, see CMakeLists.txt).
    bool hasSse4() const { return sse41; }
    bool hasAvx2() const { return avx && avx2 && fma && bmi1 && bmi2 && lzcnt && f16c && osYmm; }
    bool hasAvx512() const { return hasAvx2() && avx512f && avx512bw && avx512dq && avx512vl && osZmm; }
};

// Queried once, then cached.
const CpuFeatures& cpuFeatures();

} // namespace phongrast

// Checks of the hot paths' invariants (indices, slot counts, tile bounds),
// in pbrt's DCHECK style: on in the sanitizer build and in debug builds,
// compiled out of release builds.
//
//   PHONGRAST_DCHECK(cond)          cond must hold
//   PHONGRAST_DCHECK_LT(a, b)       a < b, and likewise _LE, _GT, _GE, _EQ, _NE
//
// They are on when PHONGRAST_DCHECKS is defined to 1 (CMake sets it for
// PHONGRAST_SANITIZE, PHONGRAST_DCHECK and the fuzz build), or when it is
// not defined and NDEBUG is not (a Debug build); PHONGRAST_DCHECKS=0 turns
// them off whatever NDEBUG says. On, a failing check prints
//     file:line: DCHECK failed: a < b (7 vs 3)
// to stderr and aborts. Off, the condition is not evaluated and no code is
// generated: it sits in an unevaluated sizeof, so it must still compile and
// the names it uses count as used, but nothing is instantiated for it (a
// template named there, even unevaluated, was seen to change the release
// build's register allocation). A block of statements that only feeds checks
// goes under `if constexpr (dcheck::kOn)`, so that in a template it is not
// even instantiated.
//
// Why not assert(): the sanitizer build is RelWithDebInfo, where NDEBUG is
// set, and these checks exist for exactly that build: a vector gather or
// store through a bad index is invisible to AddressSanitizer (the
// intrinsics are not instrumented), and an index that is wrong but within
// some buffer is invisible to it anyway.
//
// The kernels' headers are compiled once per instruction set: everything
// here that such a header instantiates has internal linkage (static), so the
// linker cannot pick one instruction set's copy for every caller; the
// failure path is one out-of-line function compiled for baseline x86-64.
#pragma once

#include <cstdint>
#include <type_traits>

#if defined(PHONGRAST_DCHECKS)
#define PHONGRAST_DCHECKS_ON (PHONGRAST_DCHECKS)
#elif !defined(NDEBUG)
#define PHONGRAST_DCHECKS_ON 1
#else
#define PHONGRAST_DCHECKS_ON 0
#endif

namespace phongrast::dcheck {

// Whether this translation unit's checks are on: for a block of statements
// that only feed checks, `if constexpr (dcheck::kOn) { ... }`.
inline constexpr bool kOn = PHONGRAST_DCHECKS_ON != 0;

// Whether the library itself was compiled with the checks on (its tests
// skip what needs them otherwise).
bool compiledIn();

// An operand, as the failure message prints it.
struct Value {
    enum Kind : std::uint8_t { Signed, Unsigned, Floating, Pointer, Boolean } kind;
    std::int64_t s;
    std::uint64_t u;
    double f;
    const void* p;
};

template<class T> static inline Value valueOf(const T& v)
{
    Value r{Value::Signed, 0, 0, 0.0, nullptr};
    if constexpr (std::is_same_v<T, bool>) r.kind = Value::Boolean, r.u = v ? 1 : 0;
    else if constexpr (std::is_enum_v<T>) r.kind = Value::Signed, r.s = std::int64_t(v);
    else if constexpr (std::is_integral_v<T> && std::is_signed_v<T>) r.kind = Value::Signed, r.s = v;
    else if constexpr (std::is_integral_v<T>) r.kind = Value::Unsigned, r.u = v;
    else if constexpr (std::is_floating_point_v<T>) r.kind = Value::Floating, r.f = double(v);
    else if constexpr (std::is_pointer_v<T>) r.kind = Value::Pointer, r.p = static_cast<const void*>(v);
    else static_assert(std::is_integral_v<T>, "PHONGRAST_DCHECK_xx compares numbers, enums and pointers");
    return r;
}

// The comparisons, exact across signedness for integers (std::cmp_less's
// rule: a negative int is less than any unsigned), so that an index of one
// type checks against a size of another without a cast in the check.
template<class A, class B> static constexpr bool less(const A& a, const B& b)
{
    if constexpr (std::is_integral_v<A> && std::is_integral_v<B> && std::is_signed_v<A> != std::is_signed_v<B>) {
        if constexpr (std::is_signed_v<A>) return a < 0 || std::make_unsigned_t<A>(a) < b;
        else return b >= 0 && a < std::make_unsigned_t<B>(b);
    } else {
        return a < b;
    }
}
template<class A, class B> static constexpr bool equal(const A& a, const B& b)
{
    if constexpr (std::is_integral_v<A> && std::is_integral_v<B> && std::is_signed_v<A> != std::is_signed_v<B>) {
        if constexpr (std::is_signed_v<A>) return a >= 0 && std::make_unsigned_t<A>(a) == b;
        else return b >= 0 && a == std::make_unsigned_t<B>(b);
    } else {
        return a == b;
    }
}

// Prints "file:line: DCHECK failed: expression" (with " (a vs b)" when
// given operands) to stderr and aborts.
[[noreturn, gnu::cold]] void fail(const char* file, int line, const char* expression);
[[noreturn, gnu::cold]] void fail(const char* file, int line, const char* expression, const Value& a, const Value& b);

} // namespace phongrast::dcheck

#if PHONGRAST_DCHECKS_ON
#define PHONGRAST_DCHECK(cond)                                                                                  \
    do {                                                                                                        \
        if (!(cond)) [[unlikely]]                                                                               \
            ::phongrast::dcheck::fail(__FILE__, __LINE__, #cond);                                               \
    } while (0)
#define PHONGRAST_DCHECK_OP_(a, b, holds, text)                                                                 \
    do {                                                                                                        \
        const auto& dcheckA_ = (a);                                                                             \
        const auto& dcheckB_ = (b);                                                                             \
        if (!(holds)) [[unlikely]]                                                                              \
            ::phongrast::dcheck::fail(__FILE__, __LINE__, text, ::phongrast::dcheck::valueOf(dcheckA_),        \
                                      ::phongrast::dcheck::valueOf(dcheckB_));                                  \
    } while (0)
#else
#define PHONGRAST_DCHECK(cond) static_cast<void>(sizeof(!(cond)))
#define PHONGRAST_DCHECK_OP_(a, b, holds, text) static_cast<void>(sizeof(a) + sizeof(b))
#endif

#define PHONGRAST_DCHECK_LT(a, b)                                                                              \
    PHONGRAST_DCHECK_OP_(a, b, ::phongrast::dcheck::less(dcheckA_, dcheckB_), #a " < " #b)
#define PHONGRAST_DCHECK_LE(a, b)                                                                              \
    PHONGRAST_DCHECK_OP_(a, b, !::phongrast::dcheck::less(dcheckB_, dcheckA_), #a " <= " #b)
#define PHONGRAST_DCHECK_GT(a, b)                                                                              \
    PHONGRAST_DCHECK_OP_(a, b, ::phongrast::dcheck::less(dcheckB_, dcheckA_), #a " > " #b)
#define PHONGRAST_DCHECK_GE(a, b)                                                                              \
    PHONGRAST_DCHECK_OP_(a, b, !::phongrast::dcheck::less(dcheckA_, dcheckB_), #a " >= " #b)
#define PHONGRAST_DCHECK_EQ(a, b)                                                                              \
    PHONGRAST_DCHECK_OP_(a, b, ::phongrast::dcheck::equal(dcheckA_, dcheckB_), #a " == " #b)
#define PHONGRAST_DCHECK_NE(a, b)                                                                              \
    PHONGRAST_DCHECK_OP_(a, b, !::phongrast::dcheck::equal(dcheckA_, dcheckB_), #a " != " #b)

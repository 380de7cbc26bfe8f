// The failure path of the hot paths' checks (debug/dcheck.h), compiled for
// baseline x86-64 like every file but the kernels.
#include "debug/dcheck.h"

#include <cinttypes>
#include <cstdio>
#include <cstdlib>

namespace phongrast::dcheck {
namespace {

void print(const Value& v)
{
    switch (v.kind) {
    case Value::Signed: std::fprintf(stderr, "%" PRId64, v.s); break;
    case Value::Unsigned: std::fprintf(stderr, "%" PRIu64, v.u); break;
    case Value::Floating: std::fprintf(stderr, "%.9g", v.f); break;
    case Value::Pointer: std::fprintf(stderr, "%p", v.p); break;
    case Value::Boolean: std::fputs(v.u ? "true" : "false", stderr); break;
    }
}

} // namespace

bool compiledIn() { return kOn; }

void fail(const char* file, int line, const char* expression)
{
    std::fprintf(stderr, "%s:%d: DCHECK failed: %s\n", file, line, expression);
    std::fflush(stderr);
    std::abort();
}

void fail(const char* file, int line, const char* expression, const Value& a, const Value& b)
{
    std::fprintf(stderr, "%s:%d: DCHECK failed: %s (", file, line, expression);
    print(a);
    std::fputs(" vs ", stderr);
    print(b);
    std::fputs(")\n", stderr);
    std::fflush(stderr);
    std::abort();
}

} // namespace phongrast::dcheck

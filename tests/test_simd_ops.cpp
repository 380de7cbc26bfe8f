// Every vector operation of every width against plain C, in the spirit of
// llvmpipe's lp_test_arit: exact where IEEE defines the result (add, sub, mul,
// div, sqrt, min, max, compares, floor, round, conversions, integer ops),
// within a stated bound where the operation is an approximation:
//   rsqrt, rcp (one Newton-Raphson step):      relative error <= 2^-21
//   fastLog (Cephes logf):                     |error| <= 2^-22 |ln x| + 2^-24
//   fastExp (Cephes expf), y in [-87, 88]:     relative error <= 2^-22
//   fastPow(x, n), x in [0, 1]:
//     integer n in [1, 1024] (squaring):       relative error <= (n - 1) 2^-24
//     other n in [1, 1e6] (exp(n ln x)):       |error| <= 5e-7 absolute
//   madd:                                      |error| <= 2^-23 (|a b| + |c|)
// An instruction set this machine lacks is reported as skipped.
#include "raster/kernel_table.h"
#include "simd/vector_probe.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

using namespace phongrast;

namespace {

constexpr std::size_t kN = 4096; // a multiple of 16

class SimdOps : public ::testing::TestWithParam<Isa> {
protected:
    void SetUp() override
    {
        if (!isaSupported(GetParam()))
            GTEST_SKIP() << isaName(GetParam()) << " is not supported by this CPU/OS (CPUID/XGETBV): not tested here";
        probe = vectorProbe(GetParam());
        ASSERT_NE(probe, nullptr);
    }
    const VectorProbe* probe = nullptr;
};

std::vector<float> uniform(unsigned seed, float lo, float hi)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> d(lo, hi);
    std::vector<float> v(kN);
    for (float& x : v) x = d(rng);
    return v;
}

// Positive floats spread over many binades: 2^u, u uniform in [lo, hi].
std::vector<float> logUniform(unsigned seed, float lo, float hi)
{
    std::vector<float> v = uniform(seed, lo, hi);
    for (float& x : v) x = std::exp2(x);
    return v;
}

bool sameBits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST_P(SimdOps, WidthMatchesTheIsa)
{
    const int expected[] = {1, 4, 8, 16};
    EXPECT_EQ(probe->lanes, expected[int(GetParam())]);
    EXPECT_EQ(kernelTable(GetParam()).lanes, probe->lanes);
    EXPECT_EQ(kernelTable(GetParam()).isa, GetParam());
}

TEST_P(SimdOps, ArithmeticIsExactIeee)
{
    std::vector<float> a = uniform(1, -100.0f, 100.0f), b = uniform(2, -100.0f, 100.0f), out(kN);
    b[0] = 0.0f, a[1] = -0.0f, b[1] = 0.0f; // division by zero, signed zeros
    const auto check = [&](FloatOp2 op, auto ref, const char* name) {
        probe->float2(op, a.data(), b.data(), out.data(), kN);
        for (std::size_t i = 0; i < kN; ++i)
            ASSERT_TRUE(sameBits(out[i], ref(a[i], b[i]))) << name << "(" << a[i] << ", " << b[i] << ") = " << out[i];
    };
    check(FloatOp2::Add, [](float x, float y) { return x + y; }, "add");
    check(FloatOp2::Sub, [](float x, float y) { return x - y; }, "sub");
    check(FloatOp2::Mul, [](float x, float y) { return x * y; }, "mul");
    check(FloatOp2::Div, [](float x, float y) { return x / y; }, "div");
    check(FloatOp2::Min, [](float x, float y) { return x < y ? x : y; }, "min");
    check(FloatOp2::Max, [](float x, float y) { return x > y ? x : y; }, "max");

    const std::vector<float> pos = logUniform(3, -60.0f, 60.0f);
    probe->float1(FloatOp1::Sqrt, pos.data(), out.data(), kN);
    for (std::size_t i = 0; i < kN; ++i) ASSERT_TRUE(sameBits(out[i], std::sqrt(pos[i]))) << "sqrt " << pos[i];
    probe->float1(FloatOp1::Neg, a.data(), out.data(), kN);
    for (std::size_t i = 0; i < kN; ++i) ASSERT_TRUE(sameBits(out[i], -a[i]));
    probe->float1(FloatOp1::Abs, a.data(), out.data(), kN);
    for (std::size_t i = 0; i < kN; ++i) ASSERT_TRUE(sameBits(out[i], std::fabs(a[i])));
    probe->float1(FloatOp1::Floor, a.data(), out.data(), kN);
    for (std::size_t i = 0; i < kN; ++i) ASSERT_TRUE(sameBits(out[i], std::floor(a[i]))) << "floor " << a[i];
    std::vector<float> halves(kN);
    for (std::size_t i = 0; i < kN; ++i) halves[i] = float(int(i) - int(kN / 2)) * 0.5f; // ties
    probe->float1(FloatOp1::Round, halves.data(), out.data(), kN);
    for (std::size_t i = 0; i < kN; ++i) ASSERT_EQ(out[i], std::nearbyint(halves[i])) << "round " << halves[i];
}

TEST_P(SimdOps, MaddWithinOneRoundingPerOperation)
{
    const std::vector<float> a = uniform(4, -10, 10), b = uniform(5, -10, 10), c = uniform(6, -10, 10);
    std::vector<float> out(kN);
    for (FloatOp3 op : {FloatOp3::Madd, FloatOp3::Nmadd}) {
        probe->float3(op, a.data(), b.data(), c.data(), out.data(), kN);
        for (std::size_t i = 0; i < kN; ++i) {
            const double ab = double(a[i]) * double(b[i]);
            const double exact = op == FloatOp3::Madd ? ab + c[i] : c[i] - ab;
            ASSERT_LE(std::fabs(out[i] - exact), std::ldexp(std::fabs(ab) + std::fabs(c[i]), -23)) << i;
        }
    }
}

TEST_P(SimdOps, RsqrtAndRcpHave21Bits)
{
    const std::vector<float> x = logUniform(7, -100.0f, 100.0f);
    std::vector<float> out(kN);
    double worstRsqrt = 0, worstRcp = 0;
    probe->float1(FloatOp1::Rsqrt, x.data(), out.data(), kN);
    for (std::size_t i = 0; i < kN; ++i) {
        const double exact = 1.0 / std::sqrt(double(x[i]));
        worstRsqrt = std::max(worstRsqrt, std::fabs(out[i] - exact) / exact);
    }
    probe->float1(FloatOp1::Rcp, x.data(), out.data(), kN);
    for (std::size_t i = 0; i < kN; ++i) {
        const double exact = 1.0 / double(x[i]);
        worstRcp = std::max(worstRcp, std::fabs(out[i] - exact) / exact);
    }
    EXPECT_LE(worstRsqrt, std::ldexp(1.0, -21)) << "rsqrt: " << -std::log2(worstRsqrt) << " bits";
    EXPECT_LE(worstRcp, std::ldexp(1.0, -21)) << "rcp: " << -std::log2(worstRcp) << " bits";
}

TEST_P(SimdOps, FastLogAndExpWithinTheirBounds)
{
    const std::vector<float> x = logUniform(8, -126.0f, 127.0f);
    std::vector<float> out(kN);
    probe->float1(FloatOp1::Log, x.data(), out.data(), kN);
    for (std::size_t i = 0; i < kN; ++i) {
        const double exact = std::log(double(x[i]));
        ASSERT_LE(std::fabs(out[i] - exact), std::ldexp(std::fabs(exact), -22) + std::ldexp(1.0, -24)) << "log " << x[i];
    }
    const std::vector<float> y = uniform(9, -87.0f, 88.0f);
    probe->float1(FloatOp1::Exp, y.data(), out.data(), kN);
    for (std::size_t i = 0; i < kN; ++i) {
        const double exact = std::exp(double(y[i]));
        ASSERT_LE(std::fabs(out[i] - exact), std::ldexp(exact, -22)) << "exp " << y[i];
    }
    std::vector<float> deep(kN, -100.0f);
    probe->float1(FloatOp1::Exp, deep.data(), out.data(), kN);
    for (float v : out) ASSERT_EQ(v, 0.0f); // flushed below -87.3
}

// Arguments of the specular power: uniform on [0, 1], the highlight's peak
// just below 1 (where x^n is largest and most sensitive), zero, one and a
// denormal at [64], [65], [66].
std::vector<float> cosines()
{
    std::vector<float> x = uniform(10, 0.0f, 1.0f);
    for (std::size_t i = 0; i < 64; ++i) x[i] = 1.0f - float(i) * 1e-5f;
    for (std::size_t i = 0; i < 64; ++i) x[100 + i] = std::nextafter(1.0f, 0.0f) - float(i) * 0x1p-24f; // last ulps
    x[64] = 0.0f, x[65] = 1.0f, x[66] = 1e-39f;
    return x;
}

void recordWorst(const char* name, double worst)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", worst);
    ::testing::Test::RecordProperty(name, text);
}

// exp(n ln x) path (n not an integer, or above kMaxSquaringExponent = 1024):
// absolute error <= 5e-7 whatever n, see simd/vmath.h.
TEST_P(SimdOps, FastPowByExpLogAbsoluteErrorBelow5e7)
{
    const std::vector<float> x = cosines();
    std::vector<float> out(kN);
    double worst = 0;
    for (float n : {1.5f, 2.25f, 8.5f, 31.9f, 100.7f, 999.5f, 1024.5f, 1025.0f, 2000.0f, 65536.0f, 1e6f}) {
        probe->pow(x.data(), n, out.data(), kN);
        for (std::size_t i = 0; i < kN; ++i) {
            const double exact = std::pow(double(x[i]), double(n));
            worst = std::max(worst, std::fabs(out[i] - exact));
            ASSERT_LE(std::fabs(out[i] - exact), 5e-7) << x[i] << "^" << n << " = " << out[i] << ", exact " << exact;
        }
        EXPECT_EQ(out[64], 0.0f);
        EXPECT_NEAR(out[65], 1.0f, 5e-7f);
    }
    recordWorst("worstExpLogPowError", worst);
}

// Repeated squaring (integer n in [1, 1024]): x^n (1 + e) with
// |e| <= (n - 1) 2^-24 / (1 - (n - 1) 2^-24), plus 1e-37 absolute for results
// near the underflow threshold; so at most 6.1e-5 absolute, 1/64 of the
// 1/255 colour tolerance.
TEST_P(SimdOps, FastPowBySquaringRelativeErrorBelowNMinus1Ulp)
{
    const std::vector<float> x = cosines();
    std::vector<float> out(kN);
    std::vector<std::uint32_t> exponents;
    for (std::uint32_t n = 1; n <= 64; ++n) exponents.push_back(n);
    for (std::uint32_t n : {100u, 127u, 128u, 200u, 255u, 256u, 511u, 512u, 767u, 800u, 1000u, 1023u, 1024u})
        exponents.push_back(n);
    double worstAbsolute = 0, worstRelativeInUlps = 0;
    for (std::uint32_t n : exponents) {
        probe->pow(x.data(), float(n), out.data(), kN);
        const double u = std::ldexp(1.0, -24), k = double(n - 1) * u;
        const double bound = k / (1.0 - k);
        for (std::size_t i = 0; i < kN; ++i) {
            const double exact = std::pow(double(x[i]), double(n));
            const double error = std::fabs(out[i] - exact);
            worstAbsolute = std::max(worstAbsolute, error);
            if (exact > 1e-30) worstRelativeInUlps = std::max(worstRelativeInUlps, error / exact / u);
            ASSERT_LE(error, bound * exact + 1e-37) << x[i] << "^" << n << " = " << out[i] << ", exact " << exact;
            ASSERT_LE(error, 6.1e-5) << x[i] << "^" << n;
        }
        EXPECT_EQ(out[64], 0.0f);
        EXPECT_EQ(out[65], 1.0f); // 1^n is exact
    }
    recordWorst("worstSquaringPowError", worstAbsolute);
    recordWorst("worstSquaringPowErrorUlps", worstRelativeInUlps);
}

// min(a, b) is a < b ? a : b and max(a, b) is a > b ? a : b to the bit, NaN
// and signed zeros included: the second operand on NaN. The depth clamp
// (raster/depth_simd.h) and the 8-bit packer (raster/pixels8_simd.h) rely
// on that operand order to keep a NaN.
TEST_P(SimdOps, MinAndMaxGiveTheSecondOperandOnNaN)
{
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    const float values[] = {nan, -nan, 0.0f, -0.0f, 1.0f, -1.0f, inf, -inf, 0.5f, std::numeric_limits<float>::denorm_min()};
    std::vector<float> a(kN, 2.0f), b(kN, 3.0f), out(kN);
    std::size_t i = 0;
    for (float x : values)
        for (float y : values) a[i] = x, b[i] = y, ++i;
    for (const auto& [op, name] : {std::pair{FloatOp2::Min, "min"}, std::pair{FloatOp2::Max, "max"}}) {
        probe->float2(op, a.data(), b.data(), out.data(), kN);
        for (std::size_t k = 0; k < kN; ++k) {
            const float want = op == FloatOp2::Min ? (a[k] < b[k] ? a[k] : b[k]) : (a[k] > b[k] ? a[k] : b[k]);
            ASSERT_TRUE(sameBits(out[k], want)) << name << "(" << a[k] << ", " << b[k] << ") = " << out[k];
        }
    }
}

TEST_P(SimdOps, ComparesAndSelectFollowCIncludingNaN)
{
    std::vector<float> a = uniform(11, -2, 2), b = uniform(12, -2, 2);
    for (std::size_t i = 0; i < kN; i += 7) b[i] = a[i];                         // equality
    for (std::size_t i = 3; i < kN; i += 13) a[i] = std::numeric_limits<float>::quiet_NaN();
    std::vector<std::int32_t> out(kN);
    const auto check = [&](CompareOp op, auto ref, const char* name) {
        probe->compare(op, a.data(), b.data(), out.data(), kN);
        for (std::size_t i = 0; i < kN; ++i) ASSERT_EQ(out[i], ref(a[i], b[i]) ? 1 : 0) << name << " " << a[i] << " " << b[i];
    };
    check(CompareOp::Lt, [](float x, float y) { return x < y; }, "<");
    check(CompareOp::Le, [](float x, float y) { return x <= y; }, "<=");
    check(CompareOp::Gt, [](float x, float y) { return x > y; }, ">");
    check(CompareOp::Ge, [](float x, float y) { return x >= y; }, ">=");
    check(CompareOp::Eq, [](float x, float y) { return x == y; }, "==");
    check(CompareOp::Ne, [](float x, float y) { return x != y; }, "!=");
}

TEST_P(SimdOps, IntegerOpsWrapLikeTwosComplement)
{
    std::mt19937 rng(13);
    std::uniform_int_distribution<std::int32_t> d(INT32_MIN, INT32_MAX);
    std::vector<std::int32_t> a(kN), b(kN), out(kN);
    for (std::size_t i = 0; i < kN; ++i) a[i] = d(rng), b[i] = (i % 5 == 0) ? a[i] : d(rng);
    const auto u = [](std::int32_t v) { return std::uint32_t(v); };
    const auto check = [&](IntOp op, int shift, auto ref, const char* name) {
        probe->int2(op, a.data(), b.data(), shift, out.data(), kN);
        for (std::size_t i = 0; i < kN; ++i) ASSERT_EQ(out[i], ref(a[i], b[i])) << name << " " << a[i] << " " << b[i];
    };
    check(IntOp::Add, 0, [&](std::int32_t x, std::int32_t y) { return std::int32_t(u(x) + u(y)); }, "+");
    check(IntOp::Sub, 0, [&](std::int32_t x, std::int32_t y) { return std::int32_t(u(x) - u(y)); }, "-");
    check(IntOp::Mul, 0, [&](std::int32_t x, std::int32_t y) { return std::int32_t(u(x) * u(y)); }, "*");
    check(IntOp::And, 0, [](std::int32_t x, std::int32_t y) { return x & y; }, "&");
    check(IntOp::Or, 0, [](std::int32_t x, std::int32_t y) { return x | y; }, "|");
    check(IntOp::Xor, 0, [](std::int32_t x, std::int32_t y) { return x ^ y; }, "^");
    for (int s : {0, 1, 8, 23, 31}) {
        check(IntOp::Shl, s, [&](std::int32_t x, std::int32_t) { return std::int32_t(u(x) << s); }, "<<");
        check(IntOp::Sra, s, [&](std::int32_t x, std::int32_t) { return x >> s; }, ">>");
        check(IntOp::Srl, s, [&](std::int32_t x, std::int32_t) { return std::int32_t(u(x) >> s); }, "srl");
    }
    check(IntOp::Min, 0, [](std::int32_t x, std::int32_t y) { return x < y ? x : y; }, "min");
    check(IntOp::Max, 0, [](std::int32_t x, std::int32_t y) { return x > y ? x : y; }, "max");
    check(IntOp::Eq, 0, [](std::int32_t x, std::int32_t y) { return x == y ? -1 : 0; }, "==");
    check(IntOp::Lt, 0, [](std::int32_t x, std::int32_t y) { return x < y ? -1 : 0; }, "<");
    check(IntOp::Gt, 0, [](std::int32_t x, std::int32_t y) { return x > y ? -1 : 0; }, ">");
}

TEST_P(SimdOps, ConversionsAreExact)
{
    std::mt19937 rng(14);
    std::uniform_int_distribution<std::int32_t> d(-(1 << 24), 1 << 24);
    std::vector<std::int32_t> ints(kN), back(kN);
    std::vector<float> floats(kN);
    for (std::int32_t& v : ints) v = d(rng);
    probe->toFloat(ints.data(), floats.data(), kN);
    for (std::size_t i = 0; i < kN; ++i) ASSERT_EQ(floats[i], float(ints[i]));
    const std::vector<float> f = uniform(15, -1e6f, 1e6f);
    probe->toInt(f.data(), back.data(), kN);
    for (std::size_t i = 0; i < kN; ++i) ASSERT_EQ(back[i], std::int32_t(f[i])) << f[i]; // truncation
}

// Across a vector's lanes: least, greatest and wrapping sum of int32 (the
// extremes and wrap-around included), least of floats (signed zeros and
// infinities included: the least is some lane's value, any zero for zeros).
TEST_P(SimdOps, LaneReductions)
{
    const int W = probe->lanes;
    std::mt19937 rng(18);
    std::vector<std::int32_t> a(kN);
    for (std::int32_t& x : a) x = std::int32_t(rng());
    for (int i = 0; i < W; ++i) a[std::size_t(i)] = i == W / 2 ? INT32_MIN : INT32_MAX; // both extremes, and wrapping
    std::vector<float> f = uniform(19, -1000, 1000);
    f[std::size_t(W)] = -std::numeric_limits<float>::infinity();
    for (int i = 0; i < W; ++i) f[std::size_t(2 * W + i)] = i % 2 ? 0.0f : -0.0f;
    const std::size_t vectors = kN / std::size_t(W);
    std::vector<std::int32_t> out(4 * vectors);
    probe->lanesReduce(a.data(), f.data(), out.data(), kN);
    for (std::size_t v = 0; v < vectors; ++v) {
        const std::int32_t* x = a.data() + v * std::size_t(W);
        const float* y = f.data() + v * std::size_t(W);
        std::uint32_t sum = 0;
        for (int i = 0; i < W; ++i) sum += std::uint32_t(x[i]);
        ASSERT_EQ(out[4 * v], *std::min_element(x, x + W)) << "vector " << v;
        ASSERT_EQ(out[4 * v + 1], *std::max_element(x, x + W)) << "vector " << v;
        ASSERT_EQ(std::uint32_t(out[4 * v + 2]), sum) << "vector " << v;
        float least;
        std::memcpy(&least, &out[4 * v + 3], sizeof least);
        ASSERT_EQ(least, *std::min_element(y, y + W)) << "vector " << v;
    }
}

TEST_P(SimdOps, MaskReductionsAndMaskedMemory)
{
    const int W = probe->lanes;
    std::mt19937 rng(16);
    std::vector<std::int32_t> on(kN);
    for (std::size_t i = 0; i < kN; ++i) on[i] = std::int32_t(rng() % 3 == 0 ? 0 : (rng() & 31) | 32);
    for (int i = 0; i < W; ++i) on[std::size_t(i)] = 0;          // one vector all off
    for (int i = 0; i < W; ++i) on[std::size_t(W + i)] = 32 + i; // one vector all on
    const std::size_t vectors = kN / std::size_t(W);
    std::vector<std::int32_t> anyOut(vectors), noneOut(vectors), allOut(vectors), countOut(vectors), first(kN);
    probe->maskReduce(on.data(), anyOut.data(), noneOut.data(), allOut.data(), countOut.data(), first.data(), kN);
    for (std::size_t v = 0; v < vectors; ++v) {
        int count = 0;
        for (int i = 0; i < W; ++i) count += on[v * std::size_t(W) + std::size_t(i)] != 0;
        ASSERT_EQ(countOut[v], count);
        ASSERT_EQ(anyOut[v] != 0, count > 0);
        ASSERT_EQ(noneOut[v] != 0, count == 0);
        ASSERT_EQ(allOut[v] != 0, count == W);
        const int n = on[v * std::size_t(W)] & 31;
        for (int i = 0; i < W; ++i) ASSERT_EQ(first[v * std::size_t(W) + std::size_t(i)], i < n ? 1 : 0);
    }
    const std::vector<float> src = uniform(17, 1, 2);
    std::vector<float> loaded(kN, -1.0f), stored(kN, -7.0f);
    std::vector<std::uint32_t> srcInt(kN), loadedInt(kN, 1u), storedInt(kN, 7u);
    for (std::size_t i = 0; i < kN; ++i) srcInt[i] = std::uint32_t(rng()) | 0x80000000u;
    probe->masked(on.data(), src.data(), loaded.data(), stored.data(), srcInt.data(), loadedInt.data(),
                  storedInt.data(), kN);
    for (std::size_t i = 0; i < kN; ++i) {
        ASSERT_EQ(loaded[i], on[i] ? src[i] : 0.0f);
        ASSERT_EQ(stored[i], on[i] ? src[i] : -7.0f);
        ASSERT_EQ(loadedInt[i], on[i] ? srcInt[i] : 0u);
        ASSERT_EQ(storedInt[i], on[i] ? srcInt[i] : 7u);
    }
}

TEST_P(SimdOps, GatherQuadsTransposesRecords)
{
    const VectorProbe* probe = vectorProbe(GetParam());
    constexpr std::size_t kRecords = 1000;
    // Exactly the words of the strided reads (stride 13 from word 2): the
    // last record's run ends the buffer, so a read past it would show under
    // AddressSanitizer. The stride-4 reads (gatherQuads) lie inside it.
    std::vector<float> records(13 * (kRecords - 1) + 2 + 4);
    for (std::size_t w = 0; w < records.size(); ++w) records[w] = float(w) + 0.25f;
    std::vector<std::int32_t> index(kN);
    for (std::size_t i = 0; i < kN; ++i) index[i] = std::int32_t((i * 7919 + i / 3) % kRecords); // scattered, some repeated
    index[0] = std::int32_t(kRecords - 1); // the last record
    std::vector<float> out(4 * kN, -1.0f), strided(4 * kN, -1.0f);
    probe->quads(records.data(), index.data(), out.data(), strided.data(), kN);
    for (std::size_t i = 0; i < kN; ++i)
        for (std::size_t j = 0; j < 4; ++j) {
            ASSERT_EQ(out[j * kN + i], records[4 * std::size_t(index[i]) + j]) << "lane " << i << ", word " << j;
            ASSERT_EQ(strided[j * kN + i], records[13 * std::size_t(index[i]) + 2 + j])
                << "strided: lane " << i << ", word " << j;
        }
}

TEST_P(SimdOps, StoreTriplesInterleavesThreePlanes)
{
    const VectorProbe* probe = vectorProbe(GetParam());
    std::vector<float> planes(3 * kN), out(3 * kN, -1.0f);
    for (std::size_t w = 0; w < planes.size(); ++w) planes[w] = float(w) * 0.5f + 0.25f; // all distinct
    probe->interleave(planes.data(), out.data(), kN);
    for (std::size_t i = 0; i < kN; ++i)
        for (std::size_t j = 0; j < 3; ++j)
            ASSERT_EQ(out[3 * i + j], planes[j * kN + i]) << "element " << i << ", plane " << j;
}

TEST_P(SimdOps, Rows4ReadAndWriteAWindowOfRowsFourWide)
{
    const VectorProbe* probe = vectorProbe(GetParam());
    const int W = probe->lanes;
    constexpr std::size_t kStride = 16, kRowsInPlane = 6;
    for (std::size_t at : {std::size_t(0), std::size_t(5), kStride + 12, 2 * kStride + 3}) {
        std::vector<float> plane(kStride * kRowsInPlane);
        std::vector<std::uint32_t> planeInt(plane.size());
        for (std::size_t k = 0; k < plane.size(); ++k) plane[k] = float(k) + 0.5f, planeInt[k] = std::uint32_t(1000 + k);
        std::vector<float> out(std::size_t(W), -1.0f);
        std::vector<std::uint32_t> outInt(std::size_t(W), 0u);
        probe->rows4(plane.data(), planeInt.data(), at, kStride, out.data(), outInt.data());
        std::vector<bool> inWindow(plane.size(), false);
        for (int k = 0; k < W; ++k) {
            const std::size_t p = at + std::size_t(k / 4) * kStride + std::size_t(k % 4);
            inWindow[p] = true;
            EXPECT_EQ(out[std::size_t(k)], float(p) + 0.5f) << "lane " << k << " at " << at;
            EXPECT_EQ(outInt[std::size_t(k)], std::uint32_t(1000 + p)) << "lane " << k << " at " << at;
        }
        // The store wrote exactly the window (lane + 1), nothing around it.
        for (std::size_t p = 0; p < plane.size(); ++p) {
            EXPECT_EQ(plane[p], float(p) + 0.5f + (inWindow[p] ? 1.0f : 0.0f)) << "element " << p << " at " << at;
            EXPECT_EQ(planeInt[p], std::uint32_t(1000 + p + (inWindow[p] ? 1 : 0))) << "element " << p << " at " << at;
        }
    }
}

// storeWhere and storeRows4Where write the lanes of the mask and nothing
// else: every single lane, a row of four, alternate lanes and random masks,
// contiguous and as windows.
TEST_P(SimdOps, StoreWhereWritesTheMaskedLanesOnly)
{
    const VectorProbe* probe = vectorProbe(GetParam());
    const int W = probe->lanes;
    constexpr std::size_t kStride = 16, kRowsInPlane = 6, kAt = kStride + 3;
    std::vector<std::vector<std::int32_t>> masks;
    for (int k = 0; k < W; ++k) {
        masks.emplace_back(std::size_t(W), 0);
        masks.back()[std::size_t(k)] = -1;
    }
    masks.emplace_back(std::size_t(W), 0);
    for (int k = 0; k < std::min(W, 4); ++k) masks.back()[std::size_t(W - 1 - k)] = 1;
    masks.emplace_back(std::size_t(W), 0);
    for (int k = 0; k < W; k += 2) masks.back()[std::size_t(k)] = 7;
    std::mt19937 rng(13);
    for (int r = 0; r < 32; ++r) {
        masks.emplace_back(std::size_t(W), 0);
        for (std::int32_t& on : masks.back()) on = std::int32_t(rng() % 2);
    }
    for (bool rows4 : {false, true}) {
        for (const std::vector<std::int32_t>& on : masks) {
            std::vector<float> plane(kStride * kRowsInPlane);
            std::vector<std::uint32_t> planeInt(plane.size());
            for (std::size_t p = 0; p < plane.size(); ++p) plane[p] = float(p) + 0.5f, planeInt[p] = std::uint32_t(1000 + p);
            probe->storeWhere(on.data(), rows4, plane.data(), planeInt.data(), kAt, kStride);
            std::vector<bool> written(plane.size(), false);
            for (int k = 0; k < W; ++k) {
                const std::size_t p = rows4 ? kAt + std::size_t(k / 4) * kStride + std::size_t(k % 4) : kAt + std::size_t(k);
                written[p] = on[std::size_t(k)] != 0;
            }
            for (std::size_t p = 0; p < plane.size(); ++p) {
                ASSERT_EQ(plane[p], float(p) + 0.5f + (written[p] ? 1.0f : 0.0f)) << "element " << p << (rows4 ? ", rows of four" : "");
                ASSERT_EQ(planeInt[p], std::uint32_t(1000 + p + (written[p] ? 1 : 0))) << "element " << p << (rows4 ? ", rows of four" : "");
            }
        }
    }
}

TEST_P(SimdOps, LoadTriplesSplitsPackedTriangles)
{
    const VectorProbe* probe = vectorProbe(GetParam());
    std::vector<std::uint32_t> words(3 * kN), out(3 * kN, 0u);
    for (std::size_t w = 0; w < words.size(); ++w) words[w] = std::uint32_t(w) * 2654435761u; // all distinct
    probe->triples(words.data(), out.data(), kN);
    for (std::size_t i = 0; i < kN; ++i)
        for (std::size_t j = 0; j < 3; ++j) ASSERT_EQ(out[j * kN + i], words[3 * i + j]) << "triple " << i << ", word " << j;
}

TEST_P(SimdOps, TransposeRows16BuildsOneRecordPerLane)
{
    const VectorProbe* probe = vectorProbe(GetParam());
    std::vector<std::uint32_t> words(16 * kN), out(16 * kN, 0u);
    for (std::size_t w = 0; w < words.size(); ++w) words[w] = std::uint32_t(w) * 2654435761u + 1u; // all distinct
    probe->rows16(words.data(), out.data(), kN);
    for (std::size_t i = 0; i < kN; ++i)
        for (std::size_t j = 0; j < 16; ++j) ASSERT_EQ(out[16 * i + j], words[j * kN + i]) << "lane " << i << ", word " << j;
}

// Words of every bit pattern (NaNs with payloads, signalling ones, denormals,
// integers seen as floats: the vertex stage moves ScreenVertex's int32 x, y
// as floats), all distinct: the data movers must carry bits, not values.
std::vector<float> distinctWords(std::size_t n, std::uint32_t seed)
{
    std::vector<float> w(n);
    for (std::size_t k = 0; k < n; ++k) {
        const std::uint32_t bits = (std::uint32_t(k) * 2654435761u) ^ seed; // odd multiplier: a bijection of k
        std::memcpy(&w[k], &bits, 4);
    }
    return w;
}

std::uint32_t bitsOf(float f)
{
    std::uint32_t b;
    std::memcpy(&b, &f, 4);
    return b;
}

TEST_P(SimdOps, LoadTriplesOnFloatsSplitsPackedVectors)
{
    const std::vector<float> words = distinctWords(3 * kN, 0x7fc00001u);
    std::vector<float> out(3 * kN, 0.0f);
    probe->floatTriples(words.data(), out.data(), kN);
    for (std::size_t i = 0; i < kN; ++i)
        for (std::size_t j = 0; j < 3; ++j)
            ASSERT_EQ(bitsOf(out[j * kN + i]), bitsOf(words[3 * i + j])) << "triple " << i << ", float " << j;
}

// The record stores write p[0 .. R n) exactly: guard words on either side
// stay as they were (the AVX-512 and AVX2 forms store overlapping vectors and
// the last record in shorter pieces). n = 16 is one vector at W = 16.
TEST_P(SimdOps, StoreQuadsAndRecords13InterleavePlanesIntoRecords)
{
    constexpr std::size_t kGuard = 32;
    const float sentinel = std::bit_cast<float>(0xdeadbeefu);
    for (std::size_t n : {std::size_t(16), kN}) {
        for (std::size_t R : {std::size_t(4), std::size_t(13)}) {
            const std::vector<float> planes = distinctWords(R * n, 0xff800003u ^ std::uint32_t(R));
            std::vector<float> out(kGuard + R * n + kGuard, sentinel);
            (R == 4 ? probe->quadInterleave : probe->records13)(planes.data(), out.data() + kGuard, n);
            for (std::size_t i = 0; i < n; ++i)
                for (std::size_t j = 0; j < R; ++j)
                    ASSERT_EQ(bitsOf(out[kGuard + R * i + j]), bitsOf(planes[j * n + i]))
                        << R << "-word record " << i << " of " << n << ", word " << j;
            for (std::size_t k = 0; k < kGuard; ++k) {
                ASSERT_EQ(bitsOf(out[k]), 0xdeadbeefu) << R << "-word records: guard word " << k << " before";
                ASSERT_EQ(bitsOf(out[kGuard + R * n + k]), 0xdeadbeefu) << R << "-word records: guard word " << k << " after";
            }
        }
    }
}

TEST_P(SimdOps, StoreBytesKeepsEachLanesLowByte)
{
    std::vector<std::int32_t> a(kN);
    std::mt19937 rng(11);
    for (std::int32_t& x : a) x = std::int32_t(rng());
    const std::int32_t edges[] = {0, 1, 127, 128, 255, 256, -1, -128, -129, 0x7fffffff, std::numeric_limits<std::int32_t>::min(), 0x1234abcd};
    std::copy(std::begin(edges), std::end(edges), a.begin() + 3);
    for (std::size_t i = 0; i < 64; ++i) a[100 + i] = std::int32_t(i); // small values, each lane position
    std::vector<std::uint8_t> out(kN + 16, 0x5a);
    probe->bytes(a.data(), out.data(), kN);
    for (std::size_t i = 0; i < kN; ++i) ASSERT_EQ(int(out[i]), int(std::uint8_t(a[i]))) << "lane " << i << " = " << a[i];
    for (std::size_t k = kN; k < out.size(); ++k) ASSERT_EQ(int(out[k]), 0x5a) << "byte " << k << " past the end";
}

// Each channel saturated on its own, at its byte: the edges of both packs'
// saturation (int16, then uint8) in every lane position and every channel.
TEST_P(SimdOps, PackBytesSaturatesEachChannelIntoItsByte)
{
    std::vector<std::int32_t> c(4 * kN);
    std::mt19937 rng(12);
    for (std::int32_t& x : c) x = std::int32_t(rng()) >> (rng() % 32); // every magnitude, both signs
    const std::int32_t edges[] = {0,      1,      127,     128,    254,     255,   256,
                                  -1,     -128,   -129,    -255,   -256,    32767, 32768,
                                  -32768, -32769, 65535,   65536,  0x7fffffff, std::numeric_limits<std::int32_t>::min()};
    for (std::size_t e = 0; e < std::size(edges); ++e)
        for (std::size_t j = 0; j < 4; ++j) c[j * kN + 16 * e + (e + j) % 16] = edges[e];
    std::vector<std::uint32_t> out(kN);
    probe->packBytes(c.data(), out.data(), kN);
    for (std::size_t i = 0; i < kN; ++i) {
        std::uint32_t want = 0;
        for (std::size_t j = 0; j < 4; ++j) want |= std::uint32_t(std::clamp(c[j * kN + i], 0, 255)) << (8 * j);
        ASSERT_EQ(out[i], want) << std::hex << "lane " << i << ": " << c[i] << " " << c[kN + i] << " "
                                << c[2 * kN + i] << " " << c[3 * kN + i];
    }
}

INSTANTIATE_TEST_SUITE_P(AllIsas, SimdOps, ::testing::Values(Isa::Scalar, Isa::Sse4, Isa::Avx2, Isa::Avx512),
                         [](const ::testing::TestParamInfo<Isa>& i) { return std::string(isaName(i.param)); });

TEST(CpuDispatch, ResolveCapsAndFallsBack)
{
    const Isa best = machineIsa(); // the CPU's, or lower under PHONGRAST_ISA
    EXPECT_LE(int(best), int(detectIsa()));
    EXPECT_TRUE(isaSupported(best));
    EXPECT_TRUE(isaSupported(Isa::Scalar));
    for (Isa isa : {Isa::Scalar, Isa::Sse4, Isa::Avx2, Isa::Avx512}) {
        const Isa r = resolveIsa(isa);
        EXPECT_TRUE(isaSupported(r));
        EXPECT_LE(int(r), int(isa));
        EXPECT_LE(int(r), int(best));
        if (isaSupported(isa)) {
            EXPECT_EQ(r, isa);
        }
        EXPECT_EQ(kernelTable(r).isa, r);
        EXPECT_STREQ(kernelTable(r).name, isaName(r));
    }
}

TEST(CpuDispatch, EnvironmentCapsEverything)
{
    const char* old = std::getenv("PHONGRAST_ISA");
    const std::string saved = old ? old : "";
    setenv("PHONGRAST_ISA", "scalar", 1);
    EXPECT_EQ(resolveIsa(Isa::Auto), Isa::Scalar);
    EXPECT_EQ(machineIsa(), Isa::Scalar);
    EXPECT_FALSE(isaSupported(Isa::Sse4));
    setenv("PHONGRAST_ISA", "sse4", 1);
    const Isa sse4 = detectIsa() >= Isa::Sse4 ? Isa::Sse4 : Isa::Scalar;
    EXPECT_EQ(resolveIsa(Isa::Auto), sse4);
    EXPECT_EQ(resolveIsa(Isa::Avx2), sse4) << "explicit requests are capped too";
    EXPECT_FALSE(isaSupported(Isa::Avx2));
    EXPECT_EQ(kernelTable(Isa::Sse4).isa, sse4);
    setenv("PHONGRAST_ISA", "auto", 1);
    EXPECT_EQ(resolveIsa(Isa::Auto), detectIsa());
    setenv("PHONGRAST_ISA", "avx9000", 1);
    EXPECT_THROW(resolveIsa(Isa::Auto), std::runtime_error);
    if (old) setenv("PHONGRAST_ISA", saved.c_str(), 1);
    else unsetenv("PHONGRAST_ISA");
}

} // namespace

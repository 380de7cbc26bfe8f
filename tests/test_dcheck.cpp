// The hot paths' checks (debug/dcheck.h): a failing check aborts with its
// file, line, expression and operands; off, a check evaluates nothing.
//
// The death tests need a build with the checks on (-DPHONGRAST_SANITIZE=ON,
// as scripts/test.sh's sanitizer run builds it, -DPHONGRAST_DCHECK=ON, or a
// Debug build) and are skipped, saying so, in a release build.
#include "debug/dcheck.h"

#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>

using namespace phongrast;

namespace {

constexpr const char* kOffReason =
    "the hot-path checks are compiled out of this build (they are on with -DPHONGRAST_SANITIZE=ON, "
    "-DPHONGRAST_DCHECK=ON or CMAKE_BUILD_TYPE=Debug)";

} // namespace

// The comparisons hold across signedness as std::cmp_less's do: a size
// checks against an int index without a cast, and -1 is not a huge unsigned.
TEST(Dcheck, ComparisonsAreExactAcrossSignedness)
{
    EXPECT_TRUE(dcheck::less(-1, std::size_t(3)));
    EXPECT_FALSE(dcheck::less(std::size_t(3), -1));
    EXPECT_TRUE(dcheck::less(2u, 3));
    EXPECT_FALSE(dcheck::less(std::uint32_t(0xffffffffu), 0));
    EXPECT_TRUE(dcheck::equal(3u, 3));
    EXPECT_FALSE(dcheck::equal(-1, 0xffffffffu));
    EXPECT_FALSE(dcheck::equal(0xffffffffu, -1));
    EXPECT_TRUE(dcheck::less(0.5f, 1));
}

// On, each operand is evaluated exactly once; off, not at all (the
// condition sits in an unevaluated sizeof).
TEST(Dcheck, OperandsAreEvaluatedOnceWhenOnAndNeverWhenOff)
{
    int n = 0;
    PHONGRAST_DCHECK(++n > 0);
    PHONGRAST_DCHECK_LT(++n, 10);
    PHONGRAST_DCHECK_EQ(++n, 3);
    EXPECT_EQ(n, dcheck::kOn ? 3 : 0);
}

TEST(Dcheck, AFailingCheckAbortsWithFileLineExpressionAndValues)
{
    if (!dcheck::kOn) GTEST_SKIP() << kOffReason;
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    const int index = 7;
    const std::size_t size = 3;
    EXPECT_DEATH(PHONGRAST_DCHECK_LT(index, size), "test_dcheck\\.cpp:[0-9]+: DCHECK failed: index < size \\(7 vs 3\\)");
    EXPECT_DEATH(PHONGRAST_DCHECK(index == 3), "test_dcheck\\.cpp:[0-9]+: DCHECK failed: index == 3");
    EXPECT_DEATH(PHONGRAST_DCHECK_GE(-0.25, 0.0), "DCHECK failed: -0\\.25 >= 0\\.0 \\(-0\\.25 vs 0\\)");
}

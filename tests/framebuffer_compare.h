// Comparing two framebuffers the way the project promises: coverage and ids
// exactly, depth exactly (every path computes it with the same float
// operations), colour within a number of 8-bit units per channel.
#pragma once

#include "phongrast/image_io.h"
#include "phongrast/render.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>
#include <string>

namespace phongrast::testing {

inline ::testing::AssertionResult sameImage(const Framebuffer& expected, const Framebuffer& actual, int colorUnits)
{
    if (expected.width != actual.width || expected.height != actual.height)
        return ::testing::AssertionFailure() << "sizes differ";
    std::size_t idMismatch = 0, depthMismatch = 0, colorMismatch = 0;
    std::ostringstream first;
    for (int y = 0; y < expected.height; ++y)
        for (int x = 0; x < expected.width; ++x) {
            const std::size_t p = expected.index(x, y);
            if (expected.triangleId[p] != actual.triangleId[p] || expected.objectId[p] != actual.objectId[p]) {
                if (idMismatch++ == 0)
                    first << " first id mismatch at (" << x << "," << y << "): " << expected.triangleId[p] << "/"
                          << expected.objectId[p] << " vs " << actual.triangleId[p] << "/" << actual.objectId[p];
                continue;
            }
            if (expected.depth[p] != actual.depth[p] && depthMismatch++ == 0)
                first << " first depth mismatch at (" << x << "," << y << "): " << expected.depth[p] << " vs "
                      << actual.depth[p];
            for (int c = 0; c < 3; ++c) {
                const int a = toByte(expected.color[3 * p + c]), b = toByte(actual.color[3 * p + c]);
                if (std::abs(a - b) > colorUnits) {
                    if (colorMismatch++ == 0)
                        first << " first colour mismatch at (" << x << "," << y << ") channel " << c << ": " << a
                              << " vs " << b;
                    break;
                }
            }
        }
    if (idMismatch || depthMismatch || colorMismatch)
        return ::testing::AssertionFailure() << idMismatch << " id, " << depthMismatch << " depth, " << colorMismatch
                                             << " colour mismatches (tolerance " << colorUnits << "/255)." << first.str();
    return ::testing::AssertionSuccess();
}

inline ::testing::AssertionResult identicalImage(const Framebuffer& a, const Framebuffer& b)
{
    if (a.width != b.width || a.height != b.height) return ::testing::AssertionFailure() << "sizes differ";
    if (a.triangleId != b.triangleId) return ::testing::AssertionFailure() << "triangle ids differ";
    if (a.objectId != b.objectId) return ::testing::AssertionFailure() << "object ids differ";
    if (a.depth != b.depth) return ::testing::AssertionFailure() << "depth differs";
    if (a.color != b.color) return ::testing::AssertionFailure() << "colour differs";
    return ::testing::AssertionSuccess();
}

} // namespace phongrast::testing

// Comparing two framebuffers the way the project promises: coverage and ids
// exactly, depth exactly (every path computes it with the same float
// operations), colour within a number of 8-bit units per channel.
#pragma once

#include "phongrast/image_io.h"
#include "phongrast/render.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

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

// The pixels of an Rgba8 target (phongrast/target.h) are fb's colours
// through toByte, byte for byte, alpha 255: what a Renderer must write into
// one for the frame it writes into fb.
inline ::testing::AssertionResult sameAsRgba8(const Framebuffer& fb, const std::vector<std::uint32_t>& pixels)
{
    if (pixels.size() != std::size_t(fb.width) * std::size_t(fb.height))
        return ::testing::AssertionFailure() << "sizes differ";
    for (int y = 0; y < fb.height; ++y)
        for (int x = 0; x < fb.width; ++x) {
            const std::size_t p = fb.index(x, y);
            std::uint32_t want = 0xff000000u;
            for (int c = 0; c < 3; ++c) want |= std::uint32_t(toByte(fb.color[3 * p + c])) << (8 * c);
            if (pixels[p] != want) {
                char message[96];
                std::snprintf(message, sizeof message, "pixel (%d,%d) is %08x, toByte of the colour gives %08x", x, y,
                              unsigned(pixels[p]), unsigned(want));
                return ::testing::AssertionFailure() << message;
            }
        }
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

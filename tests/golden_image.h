// Golden images: a frame as it was once checked by eye, kept in the
// repository (tests/data/golden/) and compared with every new frame.
//
// A golden frame is two files: NAME.png, the 8-bit colour (toByte of each
// channel, what an 8-bit target gets), and NAME_ids.tif, two 32-bit channels
// per pixel, triangle id + 1 and object id + 1 (0 = background), zip
// compressed. A frame matches when every id is the same and every colour
// channel is within a stated number of 8-bit units.
#pragma once

#include "phongrast/render.h"
#include "phongrast/target.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace phongrast::testing {

struct GoldenImage {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgb;   // 3 per pixel, row-major from the top row
    std::vector<std::uint32_t> ids;  // 2 per pixel: triangle id + 1, object id + 1
};

inline GoldenImage goldenFrom(const Framebuffer& fb)
{
    GoldenImage g;
    g.width = fb.width, g.height = fb.height;
    const std::size_t n = std::size_t(fb.width) * std::size_t(fb.height);
    g.rgb.resize(3 * n);
    g.ids.resize(2 * n);
    for (std::size_t p = 0; p < n; ++p) {
        for (int c = 0; c < 3; ++c) g.rgb[3 * p + std::size_t(c)] = toByte(fb.color[3 * p + std::size_t(c)]);
        g.ids[2 * p] = fb.triangleId[p];
        g.ids[2 * p + 1] = fb.objectId[p];
    }
    return g;
}

// Writes one image file; returns an error message, empty on success.
inline std::string writeImage(const std::string& path, int w, int h, int channels, OIIO::TypeDesc type,
                              const void* data, const char* compression = nullptr)
{
    auto out = OIIO::ImageOutput::create(path);
    if (!out) return "cannot create " + path + ": " + OIIO::geterror();
    OIIO::ImageSpec spec(w, h, channels, type);
    if (compression) spec.attribute("compression", compression);
    if (!out->open(path, spec) || !out->write_image(type, data) || !out->close())
        return "cannot write " + path + ": " + out->geterror();
    return {};
}

// Reads one image file of exactly w x h pixels and `channels` channels.
inline std::string readImage(const std::string& path, int& w, int& h, int channels, OIIO::TypeDesc type,
                             std::vector<unsigned char>& bytes)
{
    auto in = OIIO::ImageInput::open(path);
    if (!in) return "cannot read " + path + ": " + OIIO::geterror();
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.nchannels != channels)
        return path + " has " + std::to_string(spec.nchannels) + " channels, not " + std::to_string(channels);
    w = spec.width, h = spec.height;
    bytes.resize(std::size_t(w) * std::size_t(h) * std::size_t(channels) * type.size());
    if (!in->read_image(0, 0, 0, channels, type, bytes.data())) return "cannot read " + path + ": " + in->geterror();
    in->close();
    return {};
}

inline std::string writeGolden(const GoldenImage& g, const std::string& colorPath, const std::string& idPath)
{
    std::string error = writeImage(colorPath, g.width, g.height, 3, OIIO::TypeDesc::UINT8, g.rgb.data());
    if (error.empty()) error = writeImage(idPath, g.width, g.height, 2, OIIO::TypeDesc::UINT32, g.ids.data(), "zip");
    return error;
}

// The golden frame of two files, or nullopt with `error` saying why not.
inline std::optional<GoldenImage> readGolden(const std::string& colorPath, const std::string& idPath, std::string& error)
{
    GoldenImage g;
    std::vector<unsigned char> rgb, ids;
    int w = 0, h = 0;
    error = readImage(colorPath, g.width, g.height, 3, OIIO::TypeDesc::UINT8, rgb);
    if (error.empty()) error = readImage(idPath, w, h, 2, OIIO::TypeDesc::UINT32, ids);
    if (error.empty() && (w != g.width || h != g.height)) error = colorPath + " and " + idPath + " differ in size";
    if (!error.empty()) return std::nullopt;
    g.rgb.assign(rgb.begin(), rgb.end());
    g.ids.resize(ids.size() / 4);
    std::memcpy(g.ids.data(), ids.data(), ids.size());
    return g;
}

inline ::testing::AssertionResult matchesGolden(const GoldenImage& golden, const Framebuffer& fb, int colorUnits)
{
    if (golden.width != fb.width || golden.height != fb.height)
        return ::testing::AssertionFailure() << "golden " << golden.width << "x" << golden.height << ", frame " << fb.width
                                             << "x" << fb.height;
    std::size_t idMismatch = 0, colorMismatch = 0;
    int worst = 0;
    std::ostringstream first;
    for (int y = 0; y < fb.height; ++y)
        for (int x = 0; x < fb.width; ++x) {
            const std::size_t p = fb.index(x, y);
            if (golden.ids[2 * p] != fb.triangleId[p] || golden.ids[2 * p + 1] != fb.objectId[p]) {
                if (idMismatch++ == 0)
                    first << " first id mismatch at (" << x << "," << y << "): golden " << golden.ids[2 * p] << "/"
                          << golden.ids[2 * p + 1] << ", frame " << fb.triangleId[p] << "/" << fb.objectId[p] << ";";
                continue;
            }
            for (int c = 0; c < 3; ++c) {
                const int want = golden.rgb[3 * p + std::size_t(c)], got = toByte(fb.color[3 * p + std::size_t(c)]);
                worst = std::max(worst, std::abs(got - want));
                if (std::abs(got - want) > colorUnits) {
                    if (colorMismatch++ == 0)
                        first << " first colour mismatch at (" << x << "," << y << ") channel " << c << ": golden "
                              << want << ", frame " << got << ";";
                    break;
                }
            }
        }
    if (idMismatch || colorMismatch)
        return ::testing::AssertionFailure() << idMismatch << " id and " << colorMismatch
                                             << " colour mismatches (tolerance " << colorUnits << "/255, worst "
                                             << worst << ")." << first.str();
    return ::testing::AssertionSuccess() << "worst colour difference " << worst << "/255";
}

} // namespace phongrast::testing

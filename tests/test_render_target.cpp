// Rendering into caller-owned planes (phongrast/target.h): every format
// against the float Framebuffer frame, byte for byte, at every instruction
// set and thread count; strides, odd sizes and the extremes of the image
// size; planes that are too small, misaligned or overlapping are refused
// before a byte is written; planes nobody asked for are never written.
#include "framebuffer_compare.h"
#include "random_soup.h"
#include "reference_test_util.h"

#include "frame/srgb_table.h"
#include "phongrast/error.h"
#include "phongrast/procedural.h"
#include "phongrast/renderer.h"
#include "raster/kernel_table.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <vector>

using namespace phongrast;

namespace {

const PixelFormat kFormats[] = {PixelFormat::Rgba8, PixelFormat::Bgra8, PixelFormat::Rgba8Srgb, PixelFormat::Bgra8Srgb,
                                PixelFormat::RgbFloat};

// Bytes never written by a frame keep this value.
constexpr unsigned char kSentinel = 0xa5;

// Caller memory for all four planes with rows of `pad` extra bytes, filled
// with the sentinel.
struct Planes {
    int width, height;
    std::size_t pad;
    std::vector<std::uint32_t> color, depth, triangleIds, objectIds; // uint32 storage: 4-byte aligned
    RenderTarget target;

    Planes(int w, int h, PixelFormat format, std::size_t padBytes = 0, bool all = true) : width(w), height(h), pad(padBytes)
    {
        target.colorFormat = format;
        const auto plane = [&](std::vector<std::uint32_t>& storage, std::size_t pixelBytes, PlaneView& view) {
            view.rowBytes = std::size_t(w) * pixelBytes + pad;
            view.sizeBytes = view.rowBytes * std::size_t(h);
            storage.resize(view.sizeBytes / 4);
            std::memset(storage.data(), kSentinel, view.sizeBytes);
            view.data = storage.data();
        };
        plane(color, bytesPerPixel(format), target.color);
        if (all) {
            plane(depth, 4, target.depth);
            plane(triangleIds, 4, target.triangleIds);
            plane(objectIds, 4, target.objectIds);
        }
    }
    const unsigned char* bytes(const PlaneView& v, int x, int y, std::size_t pixelBytes) const
    {
        return static_cast<const unsigned char*>(v.data) + std::size_t(y) * v.rowBytes + std::size_t(x) * pixelBytes;
    }
};

// Every byte of each plane against fb converted as target.h says; the rows'
// padding still the sentinel.
::testing::AssertionResult matches(const Planes& p, const Framebuffer& fb)
{
    const RenderTarget& t = p.target;
    const std::size_t colorBytes = bytesPerPixel(t.colorFormat);
    for (int y = 0; y < p.height; ++y) {
        for (int x = 0; x < p.width; ++x) {
            const std::size_t i = fb.index(x, y);
            const unsigned char* c = p.bytes(t.color, x, y, colorBytes);
            if (t.colorFormat == PixelFormat::RgbFloat) {
                if (std::memcmp(c, &fb.color[3 * i], 12) != 0)
                    return ::testing::AssertionFailure() << "float colour differs at (" << x << "," << y << ")";
            } else {
                const bool bgra = t.colorFormat == PixelFormat::Bgra8 || t.colorFormat == PixelFormat::Bgra8Srgb;
                const bool srgb = t.colorFormat == PixelFormat::Rgba8Srgb || t.colorFormat == PixelFormat::Bgra8Srgb;
                for (int k = 0; k < 3; ++k) {
                    const float v = fb.color[3 * i + std::size_t(k)];
                    const std::uint8_t want = srgb ? toSrgbByte(v) : toByte(v);
                    const std::uint8_t got = c[bgra ? 2 - k : k];
                    if (got != want)
                        return ::testing::AssertionFailure() << pixelFormatName(t.colorFormat) << " channel " << k
                                                             << " at (" << x << "," << y << ") is " << int(got)
                                                             << ", toByte gives " << int(want);
                }
                if (c[3] != 255) return ::testing::AssertionFailure() << "alpha " << int(c[3]) << " at (" << x << "," << y << ")";
            }
            if (t.depth.data && std::memcmp(p.bytes(t.depth, x, y, 4), &fb.depth[i], 4) != 0)
                return ::testing::AssertionFailure() << "depth differs at (" << x << "," << y << ")";
            if (t.triangleIds.data && std::memcmp(p.bytes(t.triangleIds, x, y, 4), &fb.triangleId[i], 4) != 0)
                return ::testing::AssertionFailure() << "triangle id differs at (" << x << "," << y << ")";
            if (t.objectIds.data && std::memcmp(p.bytes(t.objectIds, x, y, 4), &fb.objectId[i], 4) != 0)
                return ::testing::AssertionFailure() << "object id differs at (" << x << "," << y << ")";
        }
        for (const auto& [view, pixelBytes] : {std::pair{&t.color, colorBytes}, std::pair{&t.depth, std::size_t(4)},
                                               std::pair{&t.triangleIds, std::size_t(4)},
                                               std::pair{&t.objectIds, std::size_t(4)}}) {
            if (!view->data) continue;
            const unsigned char* padding = p.bytes(*view, p.width, y, pixelBytes);
            for (std::size_t b = 0; b < p.pad; ++b)
                if (padding[b] != kSentinel)
                    return ::testing::AssertionFailure() << "row " << y << "'s padding was written";
        }
    }
    return ::testing::AssertionSuccess();
}

// A scene with a lit background, several meshes and every shading.
Scene mixedScene(int w, int h)
{
    Scene s = phongrast::testing::randomSoup(5, 300, 0.25f, w, h);
    s.background = {0.2f, 0.05f, 0.6f};
    Mesh sphere = makeSphere(600);
    sphere.model = glm::mat4(0.4f);
    sphere.model[3] = glm::vec4(0.2f, 0.1f, -2.0f, 1.0f);
    sphere.shading = Shading::Gouraud;
    s.meshes.push_back(sphere);
    s.meshes[0].shading = Shading::Phong;
    Mesh flat = makeTorus(200);
    flat.model = glm::mat4(0.3f);
    flat.model[3] = glm::vec4(-0.5f, -0.3f, -1.5f, 1.0f);
    flat.shading = Shading::Flat;
    s.meshes.push_back(flat);
    return s;
}

class RenderTargetIsa : public ::testing::TestWithParam<Isa> {
protected:
    void SetUp() override
    {
        if (!isaSupported(GetParam())) GTEST_SKIP() << "this CPU does not run " << isaName(GetParam());
    }
};

} // namespace

// Flat shading everywhere too: tiles of flat colours alone are drawn into
// 8-bit pixels in the forward pass (TileBuffers::pixels8), the others into
// float planes packed at the write-out; the mixed scene has both kinds.
TEST_P(RenderTargetIsa, EveryFormatIsTheFramebufferFrameByteForByte)
{
    const int w = 157, h = 93; // odd: partial tiles and vectors on both sides
    const Scene scene = mixedScene(w, h);
    for (std::optional<Shading> shading : {std::optional<Shading>(), std::optional<Shading>(Shading::Flat)}) {
        for (int threads : {1, 2, 5}) {
            RenderOptions o = phongrast::test::smallOptions(w, h);
            o.isa = GetParam();
            o.threads = threads;
            o.raiseThreadLimit = true;
            o.tileWidth = o.tileHeight = 32;
            o.shading = shading;
            Renderer renderer(o);
            Framebuffer fb;
            renderer.render(scene, fb);
            for (PixelFormat f : kFormats) {
                Planes planes(w, h, f, 12);
                renderer.render(scene, planes.target);
                EXPECT_TRUE(matches(planes, fb)) << pixelFormatName(f) << ", " << threads << " threads"
                                                 << (shading ? ", all flat" : ", every shading");
            }
        }
    }
}

// The write-out's packer (KernelTable::packColor8) against toByte on every
// float that decides a byte: each rounding boundary k + 0.5 of c 255 and the
// floats either side of it, the clamps' ends, zeros, infinities, NaNs and
// the denormals; in both byte orders, with the background where a pixel's
// slot is 0.
TEST_P(RenderTargetIsa, ThePackerConvertsEveryFloatAsToByteDoes)
{
    std::vector<float> values = {0.0f, -0.0f, 1.0f, -1.0f, 2.0f, std::numeric_limits<float>::max(),
                                 -std::numeric_limits<float>::max(), std::numeric_limits<float>::infinity(),
                                 -std::numeric_limits<float>::infinity(), std::numeric_limits<float>::quiet_NaN(),
                                 -std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::denorm_min(),
                                 -std::numeric_limits<float>::denorm_min(), std::numeric_limits<float>::min(),
                                 std::nextafter(1.0f, 2.0f), std::nextafter(1.0f, 0.0f)};
    for (int k = 0; k < 255; ++k) {
        const float boundary = (float(k) + 0.5f) / 255.0f;
        for (float v : {std::nextafter(boundary, 0.0f), boundary, std::nextafter(boundary, 1.0f)}) values.push_back(v);
    }
    const KernelTable& kernels = kernelTable(GetParam());
    const int width = 64, stride = tileRowStride(width);
    const std::size_t n = values.size();
    const int rows = int((n + width - 1) / width);
    std::vector<float> depth(std::size_t(stride) * std::size_t(rows), 1.0f);
    std::vector<float> red(depth.size()), green(depth.size()), blue(depth.size());
    std::vector<std::uint32_t> slot(depth.size());
    for (std::size_t i = 0; i < depth.size(); ++i) {
        // Each value in every channel, the others shifted; every seventh pixel empty.
        red[i] = values[i % n];
        green[i] = values[(i + 1) % n];
        blue[i] = values[(i + 2) % n];
        slot[i] = i % 7 == 3 ? 0 : 1;
    }
    TileBuffers tile;
    tile.x0 = tile.y0 = 0;
    tile.width = width;
    tile.height = rows;
    tile.stride = stride;
    tile.depth = depth.data();
    tile.slot = slot.data();
    tile.red = red.data();
    tile.green = green.data();
    tile.blue = blue.data();
    const std::uint32_t background = 0x80402010u;
    for (const bool bgra : {false, true}) {
        const std::array<int, 3> order = bgra ? std::array<int, 3>{2, 1, 0} : std::array<int, 3>{0, 1, 2};
        for (int y = 0; y < rows; ++y) {
            std::vector<std::uint32_t> pixels(static_cast<std::size_t>(stride));
            kernels.packColor8(tile, y, background, bgra, pixels.data());
            for (int x = 0; x < width; ++x) {
                const std::size_t i = std::size_t(y) * std::size_t(stride) + std::size_t(x);
                std::uint32_t want = background;
                if (slot[i] != 0) {
                    want = 0xff000000u;
                    const float c[3] = {red[i], green[i], blue[i]};
                    for (int k = 0; k < 3; ++k) want |= std::uint32_t(toByte(c[k])) << (8 * order[std::size_t(k)]);
                }
                ASSERT_EQ(pixels[std::size_t(x)], want)
                    << std::hex << "pixel (" << x << "," << y << "), colour " << red[i] << " " << green[i] << " "
                    << blue[i] << ", channel offsets " << order[0] << order[1] << order[2];
            }
        }
    }
}

INSTANTIATE_TEST_SUITE_P(AllIsas, RenderTargetIsa, ::testing::Values(Isa::Scalar, Isa::Sse4, Isa::Avx2, Isa::Avx512),
                         [](const ::testing::TestParamInfo<Isa>& i) { return std::string(isaName(i.param)); });

TEST(RenderTarget, ReferenceRendererConvertsTheSameWay)
{
    const int w = 64, h = 40;
    const Scene scene = mixedScene(w, h);
    const RenderOptions o = phongrast::test::smallOptions(w, h);
    const Framebuffer fb = phongrast::test::render(scene, o);
    for (PixelFormat f : kFormats) {
        Planes planes(w, h, f, 4);
        renderReference(scene, o, planes.target);
        EXPECT_TRUE(matches(planes, fb)) << pixelFormatName(f);
    }
}

// Only the planes given are drawn; without colour the tiles resolve
// visibility alone and must give the same depth and ids.
TEST(RenderTarget, PlanesAreWrittenOnlyWhenGiven)
{
    const int w = 120, h = 80;
    const Scene scene = mixedScene(w, h);
    RenderOptions o = phongrast::test::smallOptions(w, h);
    Renderer renderer(o);
    Framebuffer fb;
    renderer.render(scene, fb);

    Planes idsOnly(w, h, PixelFormat::Rgba8);
    RenderTarget t = idsOnly.target;
    t.color = {};
    t.depth = {};
    renderer.render(scene, t);
    for (std::uint32_t word : idsOnly.color) ASSERT_EQ(word, 0xa5a5a5a5u);
    for (std::uint32_t word : idsOnly.depth) ASSERT_EQ(word, 0xa5a5a5a5u);
    std::vector<std::uint32_t> expected(fb.triangleId.begin(), fb.triangleId.end());
    EXPECT_EQ(idsOnly.triangleIds, expected);
    expected.assign(fb.objectId.begin(), fb.objectId.end());
    EXPECT_EQ(idsOnly.objectIds, expected);

    // Either id plane alone: the tiles fill its table without the other's.
    Planes triangleIdsOnly(w, h, PixelFormat::Rgba8), objectIdsOnly(w, h, PixelFormat::Rgba8);
    t = RenderTarget{};
    t.triangleIds = triangleIdsOnly.target.triangleIds;
    renderer.render(scene, t);
    expected.assign(fb.triangleId.begin(), fb.triangleId.end());
    EXPECT_EQ(triangleIdsOnly.triangleIds, expected);
    t = RenderTarget{};
    t.objectIds = objectIdsOnly.target.objectIds;
    renderer.render(scene, t);
    expected.assign(fb.objectId.begin(), fb.objectId.end());
    EXPECT_EQ(objectIdsOnly.objectIds, expected);

    Planes depthOnly(w, h, PixelFormat::Rgba8);
    t = RenderTarget{};
    t.depth = depthOnly.target.depth;
    renderer.render(scene, t);
    EXPECT_EQ(std::memcmp(depthOnly.depth.data(), fb.depth.data(), fb.depth.size() * sizeof(float)), 0);

    // An empty target is a frame of nothing, and no error.
    EXPECT_NO_THROW(renderer.render(scene, RenderTarget{}));
}

TEST(RenderTarget, StridesAndTheExtremesOfTheImageSize)
{
    for (auto [w, h, pad] : {std::tuple{1, 1, std::size_t(0)}, {1, 1, std::size_t(60)}, {3, 7, std::size_t(4)},
                             {1023, 5, std::size_t(4096)}, {16384, 2, std::size_t(0)}, {2, 700, std::size_t(8)}}) {
        const Scene scene = *makeProceduralScene("sphere:3000", w, h);
        RenderOptions o = phongrast::test::smallOptions(w, h);
        Renderer renderer(o);
        Framebuffer fb;
        renderer.render(scene, fb);
        for (PixelFormat f : {PixelFormat::Rgba8, PixelFormat::Bgra8Srgb, PixelFormat::RgbFloat}) {
            Planes planes(w, h, f, pad);
            renderer.render(scene, planes.target);
            EXPECT_TRUE(matches(planes, fb)) << w << "x" << h << " pad " << pad << " " << pixelFormatName(f);
        }
    }
}

// A plane that cannot take the frame is an Error naming it, and nothing is
// written to any plane.
TEST(RenderTarget, PlanesThatCannotTakeTheFrameAreRefused)
{
    const int w = 40, h = 30;
    const Scene scene = *makeProceduralScene("sphere:500", w, h);
    Renderer renderer(phongrast::test::smallOptions(w, h));
    struct Case {
        const char* message;
        void (*spoil)(RenderTarget&);
    };
    const Case cases[] = {
        {"color plane: sizeBytes 4796 is less than the 4800 bytes", [](RenderTarget& t) { t.color.sizeBytes -= 4; }},
        {"color plane: rowBytes 156 is less than a row of 40 pixels (160 bytes)", [](RenderTarget& t) {
             t.color.rowBytes = 156;
         }},
        {"color plane: its address is not a multiple of 4 bytes", [](RenderTarget& t) {
             t.color.data = static_cast<unsigned char*>(t.color.data) + 2;
             t.color.sizeBytes -= 4;
         }},
        {"depth plane: rowBytes 162 is not a multiple of 4", [](RenderTarget& t) { t.depth.rowBytes = 162; }},
        {"the color and depth planes overlap", [](RenderTarget& t) { t.depth.data = t.color.data; }},
        {"objectIds plane: rowBytes 18446744073709551612 puts the last row past the end of memory",
         [](RenderTarget& t) { t.objectIds.rowBytes = std::numeric_limits<std::size_t>::max() - 3; }},
        {"colour format 9 is not a PixelFormat", [](RenderTarget& t) { t.colorFormat = PixelFormat(9); }},
    };
    for (const Case& c : cases) {
        Planes planes(w, h, PixelFormat::Rgba8);
        RenderTarget t = planes.target;
        c.spoil(t);
        try {
            renderer.render(scene, t);
            ADD_FAILURE() << "accepted; expected: " << c.message;
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
        }
        for (const auto* storage : {&planes.color, &planes.depth, &planes.triangleIds, &planes.objectIds})
            for (std::uint32_t word : *storage) ASSERT_EQ(word, 0xa5a5a5a5u) << c.message << ": a plane was written";
    }
    // The renderer stays usable, at another size too.
    Planes good(w, h, PixelFormat::Rgba8);
    EXPECT_NO_THROW(renderer.render(scene, good.target));
    RenderOptions bigger = renderer.options();
    bigger.width = 2 * w;
    renderer.setOptions(bigger);
    EXPECT_THROW(renderer.render(scene, good.target), Error); // now too small
}

TEST(RenderTarget, ColorTargetDescribesAPackedPlane)
{
    std::vector<std::uint32_t> pixels(6 * 4);
    const RenderTarget t = colorTarget(pixels.data(), 6, 4, PixelFormat::Bgra8);
    EXPECT_EQ(t.color.rowBytes, 24u);
    EXPECT_EQ(t.color.sizeBytes, 96u);
    EXPECT_EQ(t.colorFormat, PixelFormat::Bgra8);
    EXPECT_FALSE(t.empty());
    EXPECT_TRUE(RenderTarget{}.empty());
    EXPECT_EQ(colorTarget(pixels.data(), 2, 2, PixelFormat::RgbFloat).color.rowBytes, 24u);
}

// toSrgbByte against the definition in double precision, at and around
// every step and at spread samples of [0, 1]; and the edges.
TEST(RenderTarget, SrgbEncodingIsExact)
{
    const auto exact = [](float c) {
        const double v = c <= 0.0f ? 0.0 : c >= 1.0f ? 1.0 : double(c);
        const double s = v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
        return int(std::floor(255.0 * s + 0.5));
    };
    const SrgbTable& table = srgbTable();
    for (int b = 0; b < 255; ++b) {
        float c = table.step[b];
        for (int k = 0; k < 3; ++k) c = std::nextafter(c, -1.0f);
        for (int k = 0; k < 7; ++k, c = std::nextafter(c, 2.0f)) ASSERT_EQ(int(toSrgbByte(c)), exact(c)) << c;
    }
    for (std::uint32_t bits = 0; bits <= 0x3f800000u; bits += 997) {
        float c;
        std::memcpy(&c, &bits, sizeof c);
        ASSERT_EQ(int(toSrgbByte(c)), exact(c)) << c;
    }
    EXPECT_EQ(toSrgbByte(0.0f), 0);
    EXPECT_EQ(toSrgbByte(1.0f), 255);
    EXPECT_EQ(toSrgbByte(-2.0f), 0);
    EXPECT_EQ(toSrgbByte(5.0f), 255);
    EXPECT_EQ(toSrgbByte(std::numeric_limits<float>::infinity()), 255);
    EXPECT_EQ(toSrgbByte(std::numeric_limits<float>::quiet_NaN()), 0);
    EXPECT_EQ(toSrgbByte(0.5f), 188); // 255 (1.055 0.5^(1/2.4) - 0.055) = 187.52
    EXPECT_EQ(toSrgbByte(0.001f), 3);  // 255 12.92 0.001 = 3.29, on the linear segment
}

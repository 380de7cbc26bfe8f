// Image files: PNG written through libpng holds exactly the pixels that
// OpenImageIO's formats hold for the same frame, and a program that writes
// PNG never loads OpenImageIO (src/io/oiio_file_writer.h says why).
#include "cli_fixture.h"

#include "phongrast/error.h"
#include "phongrast/image_io.h"
#include "phongrast/target.h"

#include <OpenImageIO/imageio.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

using namespace phongrast;
using phongrast::testing::Cli;
using phongrast::testing::CliRun;

namespace {

struct ReadImage {
    int width = 0, height = 0, channels = 0;
    std::string colorSpace;
    std::vector<std::uint16_t> values; // every channel, widened
};

ReadImage readImage(const std::string& path, OIIO::TypeDesc as)
{
    auto in = OIIO::ImageInput::open(path);
    if (!in) return {};
    ReadImage r;
    const OIIO::ImageSpec& spec = in->spec();
    r.width = spec.width, r.height = spec.height, r.channels = spec.nchannels;
    r.colorSpace = spec.get_string_attribute("oiio:ColorSpace");
    const std::size_t n = std::size_t(r.width) * std::size_t(r.height) * std::size_t(r.channels);
    if (as == OIIO::TypeDesc::UINT8) {
        std::vector<std::uint8_t> bytes(n);
        if (!in->read_image(0, 0, 0, r.channels, as, bytes.data())) return {};
        r.values.assign(bytes.begin(), bytes.end());
    } else {
        r.values.resize(n);
        if (!in->read_image(0, 0, 0, r.channels, as, r.values.data())) return {};
    }
    return r;
}

class ImageFiles : public ::testing::Test {
protected:
    void SetUp() override
    {
        const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
        dir = std::filesystem::temp_directory_path() /
              ("phongrast-images-" + std::string(test->name()) + "-" + std::to_string(::getpid()));
        std::filesystem::remove_all(dir);
        std::filesystem::create_directories(dir);
    }
    void TearDown() override { std::filesystem::remove_all(dir); }
    std::string file(const std::string& name) const { return (dir / name).string(); }
    std::filesystem::path dir;
};

constexpr int kWidth = 13, kHeight = 7; // odd sizes: no row is a multiple of anything

// A frame of every byte value, in a plane whose rows have padding.
std::vector<std::uint8_t> patternPlane(std::size_t rowBytes)
{
    std::vector<std::uint8_t> plane(rowBytes * kHeight, 0xEE);
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth * 4; ++x) plane[std::size_t(y) * rowBytes + std::size_t(x)] = std::uint8_t(37 * (y * 52 + x) + 11);
    return plane;
}

} // namespace

// Each 8-bit format, padded rows: the PNG (libpng) and the TIFF (OpenImageIO)
// hold the same R G B bytes, the plane's own (B G R A reordered), and only
// the sRGB formats' PNG has an sRGB chunk.
TEST_F(ImageFiles, PngHoldsTheSameBytesAsOpenImageIOsTiff)
{
    const std::size_t rowBytes = kWidth * 4 + 12;
    std::vector<std::uint8_t> plane = patternPlane(rowBytes);
    for (PixelFormat format : {PixelFormat::Rgba8, PixelFormat::Bgra8, PixelFormat::Rgba8Srgb, PixelFormat::Bgra8Srgb}) {
        SCOPED_TRACE(pixelFormatName(format));
        RenderTarget target = colorTarget(plane.data(), kWidth, kHeight, format);
        target.color.rowBytes = rowBytes;
        target.color.sizeBytes = plane.size();
        writeColorImage(target, kWidth, kHeight, file("c.png"));
        writeColorImage(target, kWidth, kHeight, file("c.tif"));
        const ReadImage png = readImage(file("c.png"), OIIO::TypeDesc::UINT8);
        const ReadImage tif = readImage(file("c.tif"), OIIO::TypeDesc::UINT8);
        ASSERT_EQ(png.width, kWidth);
        ASSERT_EQ(png.height, kHeight);
        ASSERT_EQ(png.channels, 3);
        EXPECT_EQ(png.values, tif.values);
        const bool bgra = format == PixelFormat::Bgra8 || format == PixelFormat::Bgra8Srgb;
        for (int y = 0; y < kHeight; ++y)
            for (int x = 0; x < kWidth; ++x)
                for (int c = 0; c < 3; ++c) {
                    const int from = bgra ? 2 - c : c;
                    ASSERT_EQ(png.values[std::size_t(3 * (y * kWidth + x) + c)],
                              plane[std::size_t(y) * rowBytes + std::size_t(4 * x + from)])
                        << x << "," << y << " channel " << c;
                }
        // The chunk itself: OpenImageIO reads an unmarked 8-bit PNG as sRGB too.
        const bool srgb = format == PixelFormat::Rgba8Srgb || format == PixelFormat::Bgra8Srgb;
        EXPECT_EQ(phongrast::testing::slurp(dir / "c.png").find("sRGB") != std::string::npos, srgb);
        if (srgb) {
            EXPECT_EQ(png.colorSpace, "sRGB");
        }
    }
}

// Float colour into PNG: PHONG_SPEC.md's 8-bit rule (toByte).
TEST_F(ImageFiles, FloatColourIsRoundedByTheEightBitRule)
{
    Framebuffer fb;
    fb.resize(kWidth, kHeight);
    for (std::size_t i = 0; i < fb.color.size(); ++i) fb.color[i] = float(int(i % 300) - 20) / 255.0f;
    writeColorImage(fb, file("f.png"));
    const ReadImage png = readImage(file("f.png"), OIIO::TypeDesc::UINT8);
    ASSERT_EQ(png.values.size(), fb.color.size());
    for (std::size_t i = 0; i < fb.color.size(); ++i) ASSERT_EQ(png.values[i], toByte(fb.color[i])) << i;
}

// Depth in PNG: 16 bits, round(clamp(z) 65535), byte order and all.
TEST_F(ImageFiles, DepthPngHoldsSixteenBitWords)
{
    Framebuffer fb;
    fb.resize(kWidth, kHeight);
    for (std::size_t i = 0; i < fb.depth.size(); ++i) fb.depth[i] = float(i) / float(fb.depth.size() - 1) * 1.2f - 0.1f;
    writeDepthImage(fb, file("d.png"));
    const ReadImage png = readImage(file("d.png"), OIIO::TypeDesc::UINT16);
    ASSERT_EQ(png.channels, 1);
    ASSERT_EQ(png.values.size(), fb.depth.size());
    for (std::size_t i = 0; i < fb.depth.size(); ++i) {
        const float z = std::clamp(fb.depth[i], 0.0f, 1.0f);
        ASSERT_EQ(png.values[i], std::uint16_t(z * 65535.0f + 0.5f)) << i;
    }
}

// A PNG that cannot be written leaves nothing behind and says where.
TEST_F(ImageFiles, AFailedPngWriteLeavesNoFile)
{
    std::vector<std::uint8_t> plane(kWidth * kHeight * 4, 0);
    const RenderTarget target = colorTarget(plane.data(), kWidth, kHeight);
    const std::string path = file("missing/c.png");
    try {
        writeColorImage(target, kWidth, kHeight, path);
        FAIL() << "wrote into a missing directory";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
    EXPECT_TRUE(std::filesystem::is_empty(dir));
    EXPECT_THROW(checkImageOutput(path, ImageKind::Color), Error);
    EXPECT_NO_THROW(checkImageOutput(file("ok.png"), ImageKind::Depth));
    EXPECT_TRUE(std::filesystem::is_empty(dir)); // the check's trial file is gone too
}

// The command line of a shared build loads OpenImageIO only for a format
// that needs it (the dynamic linker's own log says what it loads).
TEST_F(Cli, WritingPngLoadsNoOpenImageIO)
{
    if (!PHONGRAST_SHARED_BUILD) GTEST_SKIP() << "a static build links OpenImageIO into the command itself";
    const CliRun png = run("render quads:1 --size 64x48 -o c.png --depth d.png", "LD_DEBUG=files ");
    ASSERT_EQ(png.exitCode, 0) << png.err;
    EXPECT_EQ(png.err.find("libOpenImageIO"), std::string::npos) << "OpenImageIO was loaded to write PNG";
    const CliRun tif = run("render quads:1 --size 64x48 -o c.tif --depth d.exr", "LD_DEBUG=files ");
    ASSERT_EQ(tif.exitCode, 0) << tif.err;
    EXPECT_NE(tif.err.find("phongrast_oiio.so"), std::string::npos) << "the module was not what wrote the TIFF";
    EXPECT_NE(tif.err.find("libOpenImageIO"), std::string::npos);
    EXPECT_EQ(readImage((dir / "c.tif").string(), OIIO::TypeDesc::UINT8).width, 64);
}

// Without its OpenImageIO module (libphongrast_io copied where the module is
// not), PNG is still written and the other formats fail, naming the module,
// before anything is rendered.
TEST_F(Cli, AMissingOpenImageIOModuleFailsOnlyItsFormats)
{
    if (!PHONGRAST_SHARED_BUILD) GTEST_SKIP() << "a static build has no module to miss";
    const std::filesystem::path lib = dir / "lib";
    std::filesystem::create_directories(lib);
    const std::filesystem::path io = std::filesystem::path(PHONGRAST_IO_LIBRARY);
    std::filesystem::copy_file(io, lib / io.filename().string());
    // The soname the command asks for; the copy's own name may carry the patch version.
    const std::string soname = "libphongrast_io.so." + std::string(PHONGRAST_SOVERSION);
    if (io.filename() != soname) std::filesystem::copy_file(io, lib / soname);
    const std::string env = "LD_LIBRARY_PATH='" + lib.string() + "' ";
    const CliRun tif = run("render quads:1 --size 64x48 -o c.tif", env);
    EXPECT_EQ(tif.exitCode, 1);
    EXPECT_NE(tif.err.find("c.tif: this format is written through OpenImageIO"), std::string::npos) << tif.err;
    EXPECT_NE(tif.err.find((lib / "phongrast_modules" / "phongrast_oiio.so").string()), std::string::npos) << tif.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "c.tif"));
    const CliRun png = run("render quads:1 --size 64x48 -o c.png", env);
    EXPECT_EQ(png.exitCode, 0) << png.err;
    EXPECT_EQ(readImage((dir / "c.png").string(), OIIO::TypeDesc::UINT8).width, 64);
}

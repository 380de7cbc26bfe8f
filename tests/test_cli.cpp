// The command line end to end: the no-argument demo, render with its
// outputs, and clear errors with non-zero exits for bad input.
#include "cli_fixture.h"
#include "gltf_writer.h"

#include <OpenImageIO/imageio.h>
#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>
#include <sys/wait.h>

using phongrast::testing::Cli;
using phongrast::testing::CliRun;

namespace {

struct ImageInfo {
    int width = 0, height = 0, channels = 0;
    OIIO::TypeDesc format;
};

ImageInfo readSpec(const fs::path& p)
{
    auto in = OIIO::ImageInput::open(p.string());
    if (!in) return {};
    const OIIO::ImageSpec& s = in->spec();
    return {s.width, s.height, s.nchannels, s.format};
}

} // namespace

TEST_F(Cli, NoArgumentsRendersTheDemoAndSaysWhere)
{
    const CliRun r = run("");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    // On stderr, like every message for people: stdout is for what was asked for.
    EXPECT_NE(r.err.find("wrote phongrast-demo.png"), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "");
    const ImageInfo info = readSpec(dir / "phongrast-demo.png");
    EXPECT_EQ(info.width, 1920);
    EXPECT_EQ(info.height, 1080);
    EXPECT_EQ(info.channels, 3);
}

TEST_F(Cli, RenderWritesColourDepthAndIds)
{
    const CliRun r = run("render sphere:500 --size 64x48 --shading gouraud -o c.png --depth d.exr --ids ids.tif");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const ImageInfo c = readSpec(dir / "c.png"), d = readSpec(dir / "d.exr"), ids = readSpec(dir / "ids.tif");
    EXPECT_EQ(c.width, 64);
    EXPECT_EQ(c.height, 48);
    EXPECT_EQ(d.channels, 1);
    EXPECT_EQ(d.format, OIIO::TypeDesc::FLOAT);
    EXPECT_EQ(ids.channels, 2);
    EXPECT_EQ(ids.format, OIIO::TypeDesc::UINT32);
    // The centre pixel is on the sphere, the corner is background.
    auto in = OIIO::ImageInput::open((dir / "ids.tif").string());
    ASSERT_TRUE(in);
    std::vector<std::uint32_t> px(64 * 48 * 2);
    ASSERT_TRUE(in->read_image(0, 0, 0, 2, OIIO::TypeDesc::UINT32, px.data()));
    EXPECT_GT(px[2 * (24 * 64 + 32)], 0u);
    EXPECT_EQ(px[2 * (24 * 64 + 32) + 1], 1u); // object id 0 + 1
    EXPECT_EQ(px[0], 0u);
}

TEST_F(Cli, ReferenceAndFastPathWriteTheSameEightBitImage)
{
    ASSERT_EQ(run("render torus:800 --size 80x60 -o fast.png").exitCode, 0);
    ASSERT_EQ(run("render torus:800 --size 80x60 -o ref.png --reference").exitCode, 0);
    auto a = OIIO::ImageInput::open((dir / "fast.png").string()), b = OIIO::ImageInput::open((dir / "ref.png").string());
    ASSERT_TRUE(a && b);
    std::vector<unsigned char> pa(80 * 60 * 3), pb(80 * 60 * 3);
    ASSERT_TRUE(a->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, pa.data()));
    ASSERT_TRUE(b->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, pb.data()));
    for (std::size_t i = 0; i < pa.size(); ++i) ASSERT_LE(std::abs(int(pa[i]) - int(pb[i])), 1) << "byte " << i;
}

TEST_F(Cli, FramesAndStats)
{
    const CliRun r = run("render quads:4 --size 64x64 --frames 3 --threads 2 --stats=json -o q.png");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("frames: 3  median"), std::string::npos) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out); // stdout is the JSON alone
    EXPECT_EQ(j["triangles"]["in"], 8);
    EXPECT_EQ(j["threads"], 2);
    EXPECT_GT(j["pixels"]["shaded"].get<int>(), 0);
    const CliRun text = run("render quads:4 --size 64x64 --stats -o q.png");
    EXPECT_NE(text.out.find("triangles in   8"), std::string::npos) << text.out;
    // The tile size the Renderer chose (the first frame: 64x64), or the one given.
    EXPECT_EQ(j["tile"]["width"], 64);
    EXPECT_NE(text.out.find("tiles touched  1 (64x64 pixels)"), std::string::npos) << text.out;
    const CliRun given = run("render quads:4 --size 64x64 --tile 32x16 --stats=json -o q.png");
    ASSERT_EQ(given.exitCode, 0) << given.err;
    const nlohmann::json g = nlohmann::json::parse(given.out);
    EXPECT_EQ(g["tile"]["width"], 32);
    EXPECT_EQ(g["tile"]["height"], 16);
    EXPECT_EQ(run("render quads:4 --size 64x64 --tile auto -o q.png").exitCode, 0);
}

// --frames renders one image again and again with one Renderer: from the
// second frame on, the tile size follows what the frame before drew.
TEST_F(Cli, FramesChooseTheTileSizeFromTheFrameBefore)
{
    const CliRun r = run("render sphere:5000 --size 480x320 --threads 1 --frames 2 --stats=json -o s.png");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(nlohmann::json::parse(r.out)["tile"]["width"], 128) << r.out; // the last frame's
    const CliRun big = run("render sphere:200 --size 480x320 --threads 1 --frames 2 --stats=json -o s.png");
    ASSERT_EQ(big.exitCode, 0) << big.err;
    EXPECT_EQ(nlohmann::json::parse(big.out)["tile"]["width"], 64) << big.out; // triangles of hundreds of pixels
}

TEST_F(Cli, HelpIsThereForANewcomer)
{
    const CliRun r = run("--help");
    EXPECT_EQ(r.exitCode, 0);
    EXPECT_NE(r.out.find("phongrast render SCENE"), std::string::npos);
    EXPECT_NE(r.out.find("--shading flat|gouraud|phong"), std::string::npos);
    EXPECT_EQ(run("render --help").exitCode, 0);
}

TEST_F(Cli, BadArgumentsAreUsageErrors)
{
    for (const char* args : {"render", "render sphere:10 --size 0x10", "render sphere:10 --size 20000x10",
                             "render sphere:10 --size abc", "render sphere:10 --shading glossy",
                             "render sphere:10 --frobnicate", "render sphere:10 --threads -1",
                             "render sphere:10 --tile 12x12", "render sphere:10 --tile automatic", "render sphere:10 --isa neon", "frobnicate",
                             "pick sphere:10 --at 1,1 --threads 0"}) {
        const CliRun r = run(args);
        EXPECT_EQ(r.exitCode, 2) << args;
        EXPECT_NE(r.err.find("phongrast:"), std::string::npos) << args << ": " << r.err;
    }
}

// A malformed size names the whole value and, when one side is wrong, which.
TEST_F(Cli, ABadSizeSaysWhichSideIsWrong)
{
    const std::string render = "render sphere:10 -o s.png --size ";
    expectFailures({{render + "3x", "phongrast: --size: '3x' is not WIDTHxHEIGHT (e.g. 1920x1080)"},
                    {render + "x3", "phongrast: --size: 'x3' is not WIDTHxHEIGHT (e.g. 1920x1080)"},
                    {render + "0x10", "phongrast: --size: the width in '0x10' is not a whole number from 1 to 16384"},
                    {render + "64x1e3", "phongrast: --size: the height in '64x1e3' is not a whole number from 1 to 16384"}},
                   2);
}

TEST_F(Cli, BadInputIsAClearErrorAndLeavesNoFile)
{
    {
        const CliRun r = run("render missing.obj -o out.png");
        EXPECT_EQ(r.exitCode, 1);
        EXPECT_NE(r.err.find("missing.obj"), std::string::npos) << r.err;
    }
    {
        std::ofstream(dir / "bad.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n";
        const CliRun r = run("render bad.obj -o out.png");
        EXPECT_EQ(r.exitCode, 1);
        EXPECT_NE(r.err.find("bad.obj:4"), std::string::npos) << r.err;
    }
    {
        std::ofstream(dir / "bad.json") << "{\"meshes\": [ {\"source\": \"sphere:10\"} ";
        const CliRun r = run("render bad.json -o out.png");
        EXPECT_EQ(r.exitCode, 1);
        EXPECT_NE(r.err.find("bad.json"), std::string::npos) << r.err;
    }
    {
        const CliRun r = run("render sphere:abc -o out.png");
        EXPECT_EQ(r.exitCode, 1);
        EXPECT_NE(r.err.find("sphere:abc"), std::string::npos) << r.err;
    }
    {
        const CliRun r = run("render sphere:10 --size 16x16 -o out.png --ids ids.png");
        EXPECT_EQ(r.exitCode, 1);
        EXPECT_NE(r.err.find(".tif"), std::string::npos) << r.err;
    }
    {
        const CliRun r = run("render sphere:10 --size 16x16 -o out.unknownformat");
        EXPECT_EQ(r.exitCode, 1);
        EXPECT_FALSE(fs::exists(dir / "out.unknownformat"));
    }
    {
        const CliRun r = run("render sphere:10 --size 16x16 -o no/such/dir/out.png");
        EXPECT_EQ(r.exitCode, 1);
        EXPECT_NE(r.err.find("no/such/dir/out.png"), std::string::npos) << r.err;
    }
    EXPECT_FALSE(fs::exists(dir / "out.png"));
    // No temporary files left behind either.
    for (const auto& e : fs::directory_iterator(dir))
        EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
}

// An image the machine has no memory for (the largest allowed, 16384 a side,
// needs 6 GiB of framebuffer): an error that says what was asked for, exit 1,
// no file. The address-space limit makes the allocation fail at once, whatever
// the machine's memory.
TEST_F(Cli, OutOfMemoryNamesTheFrameAndLeavesNoFile)
{
    // The colour plane alone (RGBA8, what -o out.png renders) is 1 GiB.
    const CliRun r = run("render sphere:100 --size 16384x16384 -o out.png", "ulimit -v 1000000 && ");
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("out of memory rendering a 16384x16384 frame (its images alone are 1024 MiB) of 120 triangles"),
              std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(dir / "out.png"));
    for (const auto& e : fs::directory_iterator(dir))
        EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
}

namespace {

void expectNoTemporaryFiles(const fs::path& dir)
{
    for (const auto& e : fs::directory_iterator(dir))
        EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
}

} // namespace

// "--reference=no" once meant --reference.
TEST_F(Cli, FlagsTakeNoValue)
{
    for (const char* flag : {"--reference", "--linear"}) {
        const CliRun r = run(std::string("render sphere:10 --size 8x8 -o out.png ") + flag + "=no");
        EXPECT_EQ(r.exitCode, 2) << flag;
        EXPECT_NE(r.err.find(std::string(flag) + " takes no value"), std::string::npos) << r.err;
    }
    EXPECT_FALSE(fs::exists(dir / "out.png"));
}

// The depth image once silently replaced the colour image.
TEST_F(Cli, TwoImagesToOneFileAreRefused)
{
    const CliRun r = run("render sphere:10 --size 8x8 -o same.exr --depth ./same.exr");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("-o 'same.exr' and --depth './same.exr' name the same file"), std::string::npos) << r.err;
    const CliRun ids = run("render sphere:10 --size 8x8 -o c.png --depth sub/../same.tif --ids same.tif");
    EXPECT_EQ(ids.exitCode, 2);
    EXPECT_NE(ids.err.find("name the same file"), std::string::npos) << ids.err;
    EXPECT_FALSE(fs::exists(dir / "same.exr"));
    EXPECT_FALSE(fs::exists(dir / "c.png"));
}

// An output the format cannot hold (one channel in .hdr, 16-bit depth in an
// 8-bit .jpg) or a directory nothing can be created in is
// refused before rendering: the colour image is not written either.
TEST_F(Cli, AnUnwritableOutputIsRefusedBeforeAnyImageIsWritten)
{
    const std::string render = "render sphere:10 --size 8x8 -o c.png ";
    expectFailures({{render + "--depth d.hdr", "d.hdr: cannot write this image: HDR can only support 3-channel images"},
                    {render + "--depth d.jpg",
                     "d.jpg: this format would store the depth as uint8, not uint16: use .png, .tif or .exr"},
                    {render + "--ids /proc/ids.tif", "/proc/ids.tif: cannot create a file in /proc: "}},
                   1);
    EXPECT_FALSE(fs::exists(dir / "c.png"));
    expectNoTemporaryFiles(dir);
}

// A write past the file-size limit once died of SIGXFSZ, with no message and
// its temporary file left behind.
TEST_F(Cli, AFileSizeLimitIsAnErrorAndLeavesNoFile)
{
    const CliRun r = run("render sphere:1000 --size 512x512 -o big.tif", "ulimit -f 16 && ");
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("big.tif: write failed"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "big.tif"));
    expectNoTemporaryFiles(dir);
}

// --rect is picked in bands of 65536 pixels (a whole 16384 x 16384 rectangle
// of hits would need 21 GB): 320 x 240 is two bands, whose counts add up to
// those of the rectangle's halves, split elsewhere.
TEST_F(Cli, PickRectCountsAcrossBands)
{
    const auto counts = [&](const std::string& rect) {
        const CliRun r = run("pick torus:200 --size 320x240 --threads 2 --rect " + rect);
        EXPECT_EQ(r.exitCode, 0) << r.err;
        return nlohmann::json::parse(r.out)["rect"];
    };
    const nlohmann::json whole = counts("0,0,320,240"), top = counts("0,0,320,101"), bottom = counts("0,101,320,240");
    EXPECT_EQ(whole["pixels"], 320 * 240);
    EXPECT_GT(whole["pixelsHit"].get<int>(), 0);
    EXPECT_EQ(whole["pixelsHit"].get<int>(), top["pixelsHit"].get<int>() + bottom["pixelsHit"].get<int>());
    ASSERT_EQ(whole["objects"].size(), 1u);
    EXPECT_EQ(whole["objects"][0]["pixels"], whole["pixelsHit"]);
}

TEST_F(Cli, PickCoordinatesBeyondAnyImageNameWhatWasTyped)
{
    const CliRun r = run("pick sphere:10 --size 16x16 --at 1e300,0");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("--at: '1e300,0' is outside every image"), std::string::npos) << r.err;
}

// ---- loading: meshes without triangles, budgets, paths (issue 17) -----------

namespace {

// One triangle (with normals) as mesh 0 on node 0 and, with `withStrip`, a
// mesh 1 on node 1 whose only primitive is a triangle strip of two vertices
// without normals: the shape of the file that crashed `render`.
std::string gltfTriangle(bool withStrip)
{
    // Positions (0,0,0), (1,0,0), (0,1,0) then normals (0,0,1) three times.
    const std::string data = "data:application/octet-stream;base64,"
                             "AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"
                             "AAAAAAAAAAAAAIA/AAAAAAAAAAAAAIA/AAAAAAAAAAAAAIA/";
    return std::string(R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": )") + (withStrip ? "[0, 1]" : "[0]") +
           R"(}], "nodes": [{"mesh": 0}, {"mesh": 1}],
 "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}}]},
            {"primitives": [{"attributes": {"POSITION": 2}, "mode": 5}]}],
 "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
               {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC3"},
               {"bufferView": 0, "componentType": 5126, "count": 2, "type": "VEC3"}],
 "bufferViews": [{"buffer": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 36}],
 "buffers": [{"byteLength": 72, "uri": ")" + data + R"("}]})";
}

std::vector<std::uint32_t> readPixels(const fs::path& p, int channels)
{
    auto in = OIIO::ImageInput::open(p.string());
    if (!in) return {};
    std::vector<std::uint32_t> px(std::size_t(in->spec().width) * std::size_t(in->spec().height) * std::size_t(channels));
    if (!in->read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT32, px.data())) return {};
    return px;
}

} // namespace

// Issue 17, item 1: `render` of a glTF with a strip of two vertices and no
// normals segfaulted. It renders (fast path and reference) and picks as the
// same file without the strip.
TEST_F(Cli, AMeshWithoutTrianglesRendersAndPicksAsWithoutIt)
{
    fs::create_directories(dir / "with");
    fs::create_directories(dir / "without");
    std::ofstream(dir / "with" / "m.gltf") << gltfTriangle(true);
    std::ofstream(dir / "without" / "m.gltf") << gltfTriangle(false);
    for (const std::string variant : {"with", "without"})
        for (const std::string flags : {"", " --reference"}) {
            const std::string name = variant + (flags.empty() ? "_fast" : "_ref");
            const CliRun r = run("render " + variant + "/m.gltf --size 64x48 -o " + name + ".png --ids " + name + ".tif" + flags);
            ASSERT_EQ(r.exitCode, 0) << variant << flags << ": " << r.err;
        }
    const std::vector<std::uint32_t> ids = readPixels(dir / "without_fast.tif", 2);
    ASSERT_FALSE(ids.empty());
    EXPECT_GT(std::count(ids.begin(), ids.end(), 1u), 100) << "the triangle is in the picture";
    for (const char* name : {"with_fast", "with_ref", "without_ref"}) {
        EXPECT_EQ(readPixels(dir / (std::string(name) + ".tif"), 2), ids) << name;
        EXPECT_EQ(readPixels(dir / (std::string(name) + ".png"), 3), readPixels(dir / "without_fast.png", 3)) << name;
    }

    const std::string pick = " --size 64x48 --at 20,30 --at 1,1 --rect 0,0,64,48";
    const CliRun with = run("pick with/m.gltf" + pick), without = run("pick without/m.gltf" + pick);
    ASSERT_EQ(with.exitCode, 0) << with.err;
    ASSERT_EQ(without.exitCode, 0) << without.err;
    nlohmann::json a = nlohmann::json::parse(with.out), b = nlohmann::json::parse(without.out);
    a.erase("scene");
    b.erase("scene");
    EXPECT_EQ(a, b);
    EXPECT_FALSE(a["picks"][0]["hit"].is_null()) << with.out;
}

// Issue 17, item 4: budgets are asked before the geometry is made, so a
// scene far beyond them is refused under a 1 GB address-space limit with the
// budget's message (not "out of memory").
TEST_F(Cli, BudgetsRefuseBeforeAllocating)
{
    std::string spheres;
    for (int i = 0; i < 8; ++i) spheres += std::string(i ? ", " : "") + R"({"source": "sphere:20000000"})";
    std::ofstream(dir / "eight.json") << R"({"meshes": [)" + spheres + "]}";
    const CliRun eight = run("render eight.json --size 64x48 -o eight.png", "ulimit -v 1000000 && ");
    EXPECT_EQ(eight.exitCode, 1);
    EXPECT_NE(eight.err.find("eight.json: meshes[4].source: sphere:20000000: 20007728 triangles would bring the scene "
                             "to 100038640, beyond its budget of 100000000 triangles (LoadLimits::maxTriangles, "
                             "--max-triangles)"),
              std::string::npos)
        << eight.err;
    EXPECT_FALSE(fs::exists(dir / "eight.png"));
    // Issue 17, item 3: 3000 nodes sharing a 40000-triangle mesh, 175 KB;
    // copying each instance would take 1.5 GB.
    std::ofstream(dir / "instances.gltf") << phongrast::testing::instancedGltf(3000, 40002);
    const CliRun instances = run("render instances.gltf --size 64x48 -o i.png", "ulimit -v 1000000 && ");
    EXPECT_EQ(instances.exitCode, 1);
    EXPECT_NE(instances.err.find("instances.gltf: 3000 mesh instances (nodes with a mesh): 120000000 triangles would "
                                 "bring the scene to 120000000, beyond its budget of 100000000 triangles"),
              std::string::npos)
        << instances.err;

    // The command line's budgets.
    expectFailures({{"render sphere:5000 --max-triangles 1000 -o s.png", "sphere:5000: 5040 triangles would bring the scene "
                                                                         "to 5040, beyond its budget of 1000 triangles"},
                    {"pick sphere:5000 --max-triangles=1000 --at 1,1", "beyond its budget of 1000 triangles"},
                    {"render torus:100 --max-memory 1K -o t.png", "beyond its budget of 1024 bytes (LoadLimits::maxBytes, "
                                                                  "--max-memory)"},
                    {"pick torus:100 --max-memory 2k --at 1,1", "beyond its budget of 2048 bytes"}},
                   1);
    EXPECT_EQ(run("render sphere:5000 --max-triangles 5040 --max-memory 1MiB --size 32x24 -o s.png").exitCode, 0);
    EXPECT_EQ(run("pick sphere:5000 --max-memory 4G --size 32x24 --at 1,1").exitCode, 0);
    expectFailures({{"render sphere:10 --max-memory 4X", "--max-memory: '4X' is not a number of bytes"},
                    {"render sphere:10 --max-memory G", "--max-memory: 'G' is not a number of bytes"},
                    {"render sphere:10 --max-memory 0", "from 1 to"},
                    {"render sphere:10 --max-memory 99999999999T", "from 1 to"},
                    {"render sphere:10 --max-triangles -5", "--max-triangles: '-5' is not a whole number"},
                    {"render sphere:10 --max-triangles 0", "--max-triangles: '0' is not a whole number"},
                    {"pick sphere:10 --at 1,1 --allow-any-path=yes", "--allow-any-path takes no value"},
                    {"demo --max-triangles 5", "unknown option '--max-triangles'"}},
                   2);
}

// Files a scene may read: a source outside the scene's directory needs
// --allow-any-path, for render and pick alike.
TEST_F(Cli, AFileOutsideTheSceneNeedsAllowAnyPath)
{
    fs::create_directories(dir / "scene");
    std::ofstream(dir / "tri.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    std::ofstream(dir / "scene" / "s.json") << R"({"meshes": [{"source": "../tri.obj"}]})";
    expectFailures({{"render scene/s.json -o s.png", "scene/s.json: meshes[0].source: \"../tri.obj\" climbs out of the "
                                                     "directory of scene/s.json (refused; LoadOptions::allowAnyPath or "
                                                     "--allow-any-path allows it)"},
                    {"pick scene/s.json --at 1,1", "climbs out"}},
                   1);
    EXPECT_EQ(run("render scene/s.json --size 32x24 -o s.png --allow-any-path").exitCode, 0);
    EXPECT_EQ(run("pick scene/s.json --size 32x24 --at 1,1 --allow-any-path").exitCode, 0);
}

// The command line end to end: the no-argument demo, render with its
// outputs, and clear errors with non-zero exits for bad input.
#include <OpenImageIO/imageio.h>
#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace fs = std::filesystem;

namespace {

struct CliRun {
    int exitCode;
    std::string out, err;
};

std::string slurp(const fs::path& p)
{
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

class Cli : public ::testing::Test {
protected:
    void SetUp() override
    {
        // Suite, test and process: tests of the same name in other suites, or
        // another run of the suite at the same time, get directories of their own.
        const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
        dir = fs::temp_directory_path() / ("phongrast-cli-" + std::string(test->test_suite_name()) + "." +
                                           test->name() + "-" + std::to_string(::getpid()));
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    void TearDown() override { fs::remove_all(dir); }

    // Runs the CLI in the test's directory with no stdin, after `shellPrefix`
    // (say, a ulimit) in the same shell.
    CliRun run(const std::string& args, const std::string& shellPrefix = "")
    {
        const std::string cmd = "cd '" + dir.string() + "' && " + shellPrefix + "'" PHONGRAST_CLI_PATH "' " + args +
                                " > stdout.txt 2> stderr.txt < /dev/null";
        const int status = std::system(cmd.c_str());
        return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(dir / "stdout.txt"), slurp(dir / "stderr.txt")};
    }

    // Each of `cases` (arguments, a part of the message) fails with
    // exitCode and says so on stderr, with nothing on stdout.
    void expectFailures(std::initializer_list<std::pair<std::string, std::string>> cases, int exitCode)
    {
        for (const auto& [args, message] : cases) {
            const CliRun r = run(args);
            EXPECT_EQ(r.exitCode, exitCode) << args;
            EXPECT_NE(r.err.find(message), std::string::npos) << args << ": " << r.err;
            EXPECT_TRUE(r.out.empty()) << args << ": " << r.out;
        }
    }

    fs::path dir;
};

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
    EXPECT_NE(r.out.find("phongrast-demo.png"), std::string::npos) << r.out;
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
    EXPECT_NE(r.out.find("frames: 3  median"), std::string::npos) << r.out;
    const std::string json = r.out.substr(r.out.find('{'));
    const nlohmann::json j = nlohmann::json::parse(json);
    EXPECT_EQ(j["triangles"]["in"], 8);
    EXPECT_EQ(j["threads"], 2);
    EXPECT_GT(j["pixels"]["shaded"].get<int>(), 0);
    const CliRun text = run("render quads:4 --size 64x64 --stats -o q.png");
    EXPECT_NE(text.out.find("triangles in   8"), std::string::npos) << text.out;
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
                             "render sphere:10 --tile 12x12", "render sphere:10 --isa neon", "frobnicate",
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

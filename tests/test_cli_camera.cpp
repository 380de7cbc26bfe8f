// The command line's camera (--eye, --target, --up, --fov, --near, --far,
// --orbit), its turntables (--turntable, numbered file names, the progress
// bar) and the cleanliness of stdout (issue 18): every camera option gives
// the image of the scene file that names the same camera, pixel for pixel; a
// turntable's frame k is the single image of its camera; bad values are
// usage errors that write nothing.
#include "cli_fixture.h"

#include <OpenImageIO/imageio.h>
#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

using phongrast::testing::Cli;
using phongrast::testing::CliRun;

namespace {

constexpr int kW = 160, kH = 120;
const std::string kSize = " --size 160x120 ";

// A big sphere at the origin with a small one on each axis, 2 units out:
// objects 1..6 on +X, -X, +Y, -Y, +Z, -Z. The bounding box is symmetric, so
// the quick-look camera (and --orbit) turns about the origin.
std::string satellites(const std::string& camera = "")
{
    std::string meshes = R"({"source": "sphere:500", "transform": {"scale": 0.5}})";
    const char* axes[] = {"2, 0, 0", "-2, 0, 0", "0, 2, 0", "0, -2, 0", "0, 0, 2", "0, 0, -2"};
    for (const char* at : axes)
        meshes += std::string(R"(, {"source": "sphere:300", "transform": {"translate": [)") + at +
                  R"(], "scale": 0.3}})";
    return "{" + (camera.empty() ? "" : R"("camera": )" + camera + ", ") + R"("meshes": [)" + meshes + "]}";
}

enum Object { kCentre = 0, kPlusX, kMinusX, kPlusY, kMinusY, kPlusZ, kMinusZ };

// Decoded pixels, as 8-bit channels (colour) or 32-bit (ids); empty when the
// file cannot be read.
template <class T>
std::vector<T> pixels(const fs::path& p, int channels)
{
    auto in = OIIO::ImageInput::open(p.string());
    if (!in) return {};
    std::vector<T> px(std::size_t(in->spec().width) * std::size_t(in->spec().height) * std::size_t(channels));
    const OIIO::TypeDesc type = sizeof(T) == 1 ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::UINT32;
    if (!in->read_image(0, 0, 0, channels, type, px.data())) return {};
    return px;
}

std::vector<unsigned char> colour(const fs::path& p) { return pixels<unsigned char>(p, 3); }

// How much of the image is not black background: a comparison of two black
// images would prove nothing.
std::size_t litBytes(const std::vector<unsigned char>& px)
{
    return std::size_t(std::count_if(px.begin(), px.end(), [](unsigned char c) { return c != 0; }));
}

// Where an object shows in an ids image (.tif, object id + 1 in channel 1):
// the mean column and row of its pixels, and their number.
struct Seen {
    double x = 0, y = 0;
    int pixels = 0;
};

Seen whereIs(const fs::path& ids, int object)
{
    const std::vector<std::uint32_t> px = pixels<std::uint32_t>(ids, 2);
    Seen s;
    for (int y = 0; y < kH && !px.empty(); ++y)
        for (int x = 0; x < kW; ++x)
            if (px[2 * (std::size_t(y) * kW + x) + 1] == std::uint32_t(object + 1)) {
                s.x += x;
                s.y += y;
                ++s.pixels;
            }
    if (s.pixels) s.x /= s.pixels, s.y /= s.pixels;
    return s;
}

std::vector<std::string> filesIn(const fs::path& dir)
{
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

class CliCamera : public Cli {
protected:
    void SetUp() override
    {
        Cli::SetUp();
        write("s.json", satellites());
    }
    void write(const std::string& name, const std::string& text) { std::ofstream(dir / name) << text; }
    // Renders and expects success; the colour image's pixels.
    std::vector<unsigned char> render(const std::string& args, const std::string& output)
    {
        const CliRun r = run("render " + args + kSize + "-o " + output);
        EXPECT_EQ(r.exitCode, 0) << args << ": " << r.err;
        return colour(dir / output);
    }
};

} // namespace

// Each camera option against a scene file naming that camera: the same
// pixels, also where near and far are fitted (both sides fit them to the
// bounding sphere by the same rule) and where options change a scene's own
// camera.
TEST_F(CliCamera, OptionsGiveTheImagesOfSceneFileCameras)
{
    write("a.json", satellites(R"({"eye": [1, 2, 7], "target": [0, 0.5, 0], "fovy": 30})"));
    write("b.json", satellites(R"({"eye": [1, 2, 7], "target": [0, 0.5, 0], "fovy": 50, "up": [1, 1, 0]})"));
    write("c.json", satellites(R"({"eye": [-3, 1, 5], "target": [0.5, 0, 0], "near": 2, "far": 12})"));

    const auto quickLook = render("s.json", "q.png");
    const auto a = render("a.json", "a.png");
    EXPECT_GT(litBytes(a), 1000u);
    EXPECT_NE(a, quickLook);
    EXPECT_EQ(render("s.json --eye 1,2,7 --target 0,0.5,0 --fov 30", "a_opt.png"), a);
    EXPECT_EQ(render("s.json --fov=30 --target=0,0.5,0 --eye=1,2,7", "a_order.png"), a) << "any order, --x=v too";

    const auto b = render("b.json", "b.png");
    EXPECT_NE(b, a);
    EXPECT_EQ(render("a.json --fov 50 --up 1,1,0", "b_opt.png"), b) << "options over the scene's camera";

    const auto c = render("c.json", "c.png");
    EXPECT_GT(litBytes(c), 1000u);
    EXPECT_EQ(render("s.json --eye -3,1,5 --target 0.5,0,0 --near 2 --far 12", "c_opt.png"), c);
    EXPECT_EQ(render("a.json --eye -3,1,5 --target 0.5,0,0 --near 2 --far 12 --fov 45", "c_over.png"), c);
}

// --orbit 0,0 is the quick-look camera, and the angles turn the way --help
// says: azimuth from +Z towards +X, elevation up towards +Y.
TEST_F(CliCamera, OrbitTurnsTheQuickLookCameraAsDocumented)
{
    const auto quickLook = render("s.json", "q.png");
    EXPECT_GT(litBytes(quickLook), 1000u);
    EXPECT_EQ(render("s.json --orbit 0,0", "o.png"), quickLook);
    EXPECT_EQ(render("s.json --orbit 360,0", "o360.png"), quickLook) << "a whole turn, exactly";

    const auto ids = [&](const std::string& orbit, const std::string& name) {
        const CliRun r = run("render s.json" + kSize + "--orbit " + orbit + " -o " + name + ".png --ids " + name + ".tif");
        EXPECT_EQ(r.exitCode, 0) << r.err;
        return dir / (name + ".tif");
    };
    // From +Z the +Z sphere hides the centre, +X is right, -X left.
    const fs::path front = ids("0,0", "front");
    EXPECT_NEAR(whereIs(front, kPlusZ).x, kW / 2.0, 2.0);
    EXPECT_GT(whereIs(front, kPlusX).x, kW / 2.0 + 20);
    EXPECT_LT(whereIs(front, kMinusX).x, kW / 2.0 - 20);
    // Azimuth 90: the eye on +X, looking at the +X sphere.
    const fs::path side = ids("90,0", "side");
    EXPECT_NEAR(whereIs(side, kPlusX).x, kW / 2.0, 2.0);
    EXPECT_NEAR(whereIs(side, kPlusX).y, kH / 2.0, 2.0);
    // Azimuth 30, the eye between +Z and +X: the +Z sphere has moved left
    // (it would be right of centre had the eye gone towards -X).
    const fs::path turned = ids("30,0", "turned");
    EXPECT_LT(whereIs(turned, kPlusZ).x, kW / 2.0 - 10);
    EXPECT_GT(whereIs(turned, kPlusX).x, kW / 2.0 + 10);
    // Elevation 60, looking down from above: +Y stays up (top of the image),
    // the +Z sphere, nearer the eye's foot, shows below the centre.
    const fs::path above = ids("0,60", "above");
    EXPECT_LT(whereIs(above, kPlusY).y, kH / 2.0 - 10);
    EXPECT_GT(whereIs(above, kPlusZ).y, kH / 2.0 + 10);
    const fs::path below = ids("0,-60", "below");
    EXPECT_LT(whereIs(below, kPlusZ).y, kH / 2.0 - 10);
    EXPECT_GT(whereIs(below, kPlusY).pixels, 0) << "still in the picture";
    // --fov narrows the orbit's view: the centre sphere fills more of it.
    const CliRun zoom = run("render s.json" + kSize + "--orbit 0,0 --fov 20 -o z.png --ids z.tif");
    ASSERT_EQ(zoom.exitCode, 0) << zoom.err;
    EXPECT_GT(whereIs(dir / "z.tif", kPlusZ).pixels, 3 * whereIs(front, kPlusZ).pixels);
}

// Frame k of an N-frame turntable is the single image of the camera turned
// k/N of the way: the quick-look camera's by --orbit, a scene camera's by
// --eye (about its up axis, here +Z, through its target).
TEST_F(CliCamera, TurntableFramesAreTheirCamerasSingleImages)
{
    fs::create_directories(dir / "t");
    ASSERT_EQ(run("render s.json" + kSize + "--turntable 4 -o t/%d.png").exitCode, 0);
    EXPECT_EQ(filesIn(dir / "t"), (std::vector<std::string>{"0.png", "1.png", "2.png", "3.png"}));
    EXPECT_EQ(colour(dir / "t/0.png"), render("s.json", "plain.png")) << "frame 0 is the camera unturned";
    EXPECT_EQ(colour(dir / "t/1.png"), render("s.json --orbit 90,0", "o90.png"));
    EXPECT_EQ(colour(dir / "t/2.png"), render("s.json --orbit 180,0", "o180.png"));
    EXPECT_NE(colour(dir / "t/1.png"), colour(dir / "t/0.png"));

    fs::create_directories(dir / "e");
    ASSERT_EQ(run("render s.json" + kSize + "--orbit 30,20 --turntable 8 -o e/%d.png").exitCode, 0);
    EXPECT_EQ(colour(dir / "e/2.png"), render("s.json --orbit 120,20", "o120.png")) << "the turn adds to the azimuth";

    // Lopsided (a big sphere on +Y only), so that a turn the wrong way round
    // gives another image, not a mirror image of the same one.
    write("z.json", R"({"camera": {"eye": [6, 0, 2], "target": [0, 0, 0], "up": [0, 0, 1], "near": 1, "far": 20},
        "meshes": [{"source": "sphere:500", "transform": {"scale": 0.5}},
                   {"source": "sphere:500", "transform": {"translate": [0, 2, 0], "scale": 0.8}},
                   {"source": "sphere:300", "transform": {"translate": [2, 0, 0], "scale": 0.3}}]})");
    fs::create_directories(dir / "z");
    ASSERT_EQ(run("render z.json" + kSize + "--turntable 4 -o z/%d.png").exitCode, 0);
    const auto quarter = render("z.json --eye 0,6,2 --near 1 --far 20", "z90.png");
    EXPECT_GT(litBytes(quarter), 1000u);
    EXPECT_EQ(colour(dir / "z/1.png"), quarter) << "a quarter turn about +Z takes (6, 0, 2) to (0, 6, 2)";
    const auto threeQuarters = render("z.json --eye 0,-6,2 --near 1 --far 20", "z270.png");
    EXPECT_NE(threeQuarters, quarter);
    EXPECT_EQ(colour(dir / "z/3.png"), threeQuarters);
}

TEST_F(CliCamera, SequencesAreNamedPrintfStyle)
{
    fs::create_directories(dir / "frames");
    ASSERT_EQ(run("render sphere:50 --size 8x8 --turntable 3 -o frames/%04d.png --depth frames/d%d.exr").exitCode, 0);
    EXPECT_EQ(filesIn(dir / "frames"), (std::vector<std::string>{"0000.png", "0001.png", "0002.png", "d0.exr", "d1.exr",
                                                                  "d2.exr"}));
    fs::create_directories(dir / "lit");
    ASSERT_EQ(run("render sphere:50 --size 8x8 --turntable 2 -o 'lit/100%%_%d.png'").exitCode, 0);
    EXPECT_EQ(filesIn(dir / "lit"), (std::vector<std::string>{"100%_0.png", "100%_1.png"}));
    // One image with a frame number is frame 0; %% alone is a literal %.
    fs::create_directories(dir / "one");
    ASSERT_EQ(run("render sphere:50 --size 8x8 -o one/s_%03d.png").exitCode, 0);
    ASSERT_EQ(run("render sphere:50 --size 8x8 -o one/50%%.png").exitCode, 0);
    EXPECT_EQ(filesIn(dir / "one"), (std::vector<std::string>{"50%.png", "s_000.png"}));

    fs::create_directories(dir / "bad");
    expectFailures(
        {{"render sphere:50 --size 8x8 --turntable 3 -o bad/x.png",
          "-o 'bad/x.png' has no frame number, and --turntable 3 writes 3 images: give it one, such as -o frames/%04d.png"},
         {"render sphere:50 --size 8x8 --turntable 3", "-o 'render.png' has no frame number"},
         {"render sphere:50 --size 8x8 --turntable 2 -o bad/%d.png --depth bad/d.exr", "--depth 'bad/d.exr' has no frame number"},
         {"render sphere:50 --size 8x8 -o bad/%s.png", "-o: 'bad/%s.png': '%s' is not a frame number"},
         {"render sphere:50 --size 8x8 -o bad/%4d.png", "'%4' is not a frame number"},
         {"render sphere:50 --size 8x8 -o bad/50%.png", "a literal % is %%"},
         {"render sphere:50 --size 8x8 -o bad/x%", "'%' is not a frame number"},
         {"render sphere:50 --size 8x8 -o bad/%d_%d.png", "more than one frame number"},
         {"render sphere:50 --size 8x8 --turntable 11 -o bad/a%d.exr --depth bad/a%02d.exr",
          "-o 'bad/a%d.exr' and --depth 'bad/a%02d.exr' name the same file in frame 10"},
         {"render sphere:50 --size 8x8 --turntable 2 --frames 3 -o bad/%d.png", "--frames times one image and --turntable"}},
        2);
    EXPECT_TRUE(filesIn(dir / "bad").empty());
}

// With --stats=json, stdout is one JSON document and nothing else: every
// message for people (what was written, timings, progress) is on stderr.
TEST_F(CliCamera, StdoutHoldsOnlyWhatWasAskedFor)
{
    const auto json = [&](const std::string& args) {
        const CliRun r = run(args);
        EXPECT_EQ(r.exitCode, 0) << args << ": " << r.err;
        nlohmann::json j;
        EXPECT_NO_THROW(j = nlohmann::json::parse(r.out)) << args << ": stdout is '" << r.out << "'";
        return std::make_pair(j, r.err);
    };
    const auto [one, oneErr] = json("render sphere:50 --size 16x16 --stats=json -o a.png");
    EXPECT_EQ(one["triangles"]["in"], 48); // sphere:50: R = 4 rings, 4R(R - 1) triangles
    EXPECT_NE(oneErr.find("wrote a.png (16x16, "), std::string::npos) << oneErr;
    const auto [timed, timedErr] = json("render sphere:50 --size 16x16 --stats=json --frames 3 -o a.png");
    EXPECT_TRUE(timed.is_object());
    EXPECT_NE(timedErr.find("frames: 3  median"), std::string::npos) << timedErr;
    const auto [turn, turnErr] = json("render sphere:50 --size 16x16 --stats=json --turntable 3 -o t%d.png");
    ASSERT_TRUE(turn.is_array());
    EXPECT_EQ(turn.size(), 3u);
    EXPECT_EQ(turn[2]["triangles"]["in"], 48);
    EXPECT_NE(turnErr.find("wrote 3 frames t0.png .. t2.png"), std::string::npos) << turnErr;
    EXPECT_TRUE(json("demo --size 32x16 --stats=json -o d.png").first.is_object());
    EXPECT_TRUE(json("render sphere:50 --size 16x16 --reference --stats=json -o r.png").first.is_object());
    EXPECT_TRUE(json("pick sphere:50 --size 16x16 --at 8,8").first.is_object());
    // Without --stats, nothing at all on stdout.
    const CliRun quiet = run("render sphere:50 --size 16x16 --turntable 2 -o q%d.png");
    EXPECT_EQ(quiet.exitCode, 0) << quiet.err;
    EXPECT_EQ(quiet.out, "");
}

// The bar is for people watching a terminal: into a file stderr gets the
// summary alone; under a pseudo-terminal (script(1)) the bar is drawn.
TEST_F(CliCamera, ProgressBarOnlyOnATerminal)
{
    const CliRun piped = run("render sphere:50 --size 16x16 --turntable 5 -o p%d.png");
    ASSERT_EQ(piped.exitCode, 0) << piped.err;
    EXPECT_EQ(piped.err.find('\r'), std::string::npos) << piped.err;
    EXPECT_EQ(piped.err.find(" left"), std::string::npos) << piped.err;

    if (std::system("script --version > /dev/null 2>&1") != 0) GTEST_SKIP() << "no script(1) to make a terminal";
    const std::string cmd = "cd '" + dir.string() + "' && script -qec \"'" PHONGRAST_CLI_PATH
                            "' render sphere:50 --size 16x16 --turntable 5 -o tty%d.png\" /dev/null > tty.txt 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    const std::string tty = phongrast::testing::slurp(dir / "tty.txt");
    EXPECT_NE(tty.find("] 5/5 frames"), std::string::npos) << tty;
    EXPECT_NE(tty.find(" fps "), std::string::npos) << tty;
    EXPECT_NE(tty.find(" left"), std::string::npos) << tty;
    EXPECT_NE(tty.find("wrote 5 frames"), std::string::npos) << tty;
}

// Bad camera values are usage errors (exit 2) that say what is wrong, and no
// image is written.
TEST_F(CliCamera, BadValuesAreClearErrorsAndWriteNothing)
{
    fs::create_directories(dir / "out");
    const std::string r = "render s.json --size 16x16 -o out/x.png ";
    write("ortho.json", satellites(R"({"eye": [0, 0, 5], "target": [0, 0, 0], "projection": "orthographic", "height": 6})"));
    write("matrices.json",
          satellites(R"({"eyeFromWorld": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,-6,1], "clipFromEye": [1,0,0,0, 0,1,0,0, 0,0,-0.1,0, 0,0,0,1]})"));
    expectFailures(
        {{r + "--fov 0", "--fov: '0' must be between 0 and 180 degrees (exclusive)"},
         {r + "--fov 180", "--fov: '180' must be between 0 and 180 degrees"},
         {r + "--fov -5", "must be between 0 and 180"},
         {r + "--eye nan,0,0", "--eye: 'nan,0,0' needs 3 finite numbers separated by commas"},
         {r + "--eye inf,0,0", "needs 3 finite numbers"},
         {r + "--eye 1,2", "--eye: '1,2' needs 3 numbers separated by commas"},
         {r + "--target 1,2,3,4", "--target: '1,2,3,4' needs 3 numbers"},
         {r + "--up 1,,0", "--up: '1,,0' needs 3 finite numbers"},
         {r + "--eye 1e39,0,0", "--eye: '1e39,0,0' is beyond what a float holds"},
         {r + "--eye 1,1,1 --target 1,1,1", "the camera's eye and target are the same point (1, 1, 1)"},
         {r + "--eye 0,5,0 --target 0,0,0", "the camera's up (0, 1, 0) is parallel to the view direction, from eye (0, 5, 0) "
                                            "to target (0, 0, 0): give --up"},
         {r + "--eye 0,0,5 --up 0,0,-2", "--up (0, 0, -2) is zero or parallel to the view direction"},
         {r + "--up 0,0,0", "--up (0, 0, 0) is zero or parallel"},
         {r + "--near 0", "--near: '0' must be a positive distance"},
         {r + "--near -1", "--near: '-1' must be a positive distance"},
         {r + "--far 0", "--far: '0' must be a positive distance"},
         {r + "--near 5 --far 5", "--far 5 must be greater than --near 5"},
         {r + "--far 1 --near 2", "--far 1 must be greater than --near 2"},
         {r + "--far 0.5", "the camera's far plane (0.5) is not beyond its near plane"},
         {r + "--orbit 0,90", "--orbit: the elevation in '0,90' must be between -90 and 90 degrees (exclusive)"},
         {r + "--orbit 0,-90", "must be between -90 and 90"},
         {r + "--orbit 10", "--orbit: '10' needs 2 numbers"},
         {r + "--orbit 10,nan", "needs 2 finite numbers"},
         {r + "--orbit 0,0 --eye 1,1,1", "--orbit places the eye, target and up itself"},
         {r + "--up 1,0,0 --orbit 0,0", "cannot be combined with --eye, --target or --up"},
         {r + "--turntable 0", "--turntable: '0' is not a whole number from 1 to 10000"},
         {r + "--turntable -2", "--turntable: '-2' is not a whole number"},
         {r + "--turntable 2x", "--turntable: '2x' is not a whole number"},
         {r + "--eye", "--eye needs a value"},
         {"render ortho.json --size 16x16 -o out/x.png --fov 30", "--fov is a perspective camera's, and the scene's "
                                                                   "camera is orthographic"},
         {"render matrices.json --size 16x16 -o out/x.png --eye 1,1,1", "the scene's camera is given as matrices"},
         {"render matrices.json --size 16x16 -o out/%d.png --turntable 3", "only --orbit (which replaces it) applies"},
         {"pick s.json --size 16x16 --at 8,8 --fov 0", "--fov: '0' must be between 0 and 180"}},
        2);
    EXPECT_TRUE(filesIn(dir / "out").empty());
    // What the options may do to those cameras.
    EXPECT_EQ(run("render ortho.json --size 16x16 -o out/o.png --eye 0,1,5 --near 1 --far 9").exitCode, 0);
    EXPECT_EQ(run("render matrices.json --size 16x16 --orbit 20,10 --turntable 2 -o out/m%d.png").exitCode, 0);
}

// pick takes the camera options too, so that it sees what render drew with
// them: from --orbit 90,0 the centre pixel shows the +X sphere.
TEST_F(CliCamera, PickSeesThroughTheSameCamera)
{
    const auto centre = [&](const std::string& camera) {
        const CliRun r = run("pick s.json" + kSize + "--at 80,60 " + camera);
        EXPECT_EQ(r.exitCode, 0) << r.err;
        return nlohmann::json::parse(r.out)["picks"][0]["hit"]["object"];
    };
    EXPECT_EQ(centre(""), kPlusZ);
    EXPECT_EQ(centre("--orbit 90,0"), kPlusX);
    EXPECT_EQ(centre("--eye 0,-6,0 --up 0,0,1"), kMinusY);
    const CliRun r = run("render s.json" + kSize + "--orbit 90,0 -o p.png --ids p.tif");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::vector<std::uint32_t> ids = pixels<std::uint32_t>(dir / "p.tif", 2);
    ASSERT_FALSE(ids.empty());
    EXPECT_EQ(ids[2 * (60 * kW + 80) + 1], std::uint32_t(kPlusX + 1));
}

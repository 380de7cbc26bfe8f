// `phongrast view` end to end: scripted runs in a real window (under Xvfb
// when xvfb-run is installed, and through SDL's dummy video driver, which
// needs no display at all) orbit, switch every mode and save frames; each
// saved frame must equal, decoded pixel for pixel, the library's render of
// the camera and options in the `phongrast render` command the viewer printed
// for it. Without a display the viewer says so and fails; bad arguments and
// scripts fail before a window opens.
#include "phongrast/camera_fit.h"
#include "phongrast/load_scene.h"
#include "phongrast/prepared_scene.h"
#include "phongrast/renderer.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <unistd.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace phongrast;

namespace {

struct ViewerRun {
    int exitCode; // -1: killed by a signal
    std::string out, err;
};

std::string slurp(const fs::path& p)
{
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

bool haveCommand(const std::string& name) { return std::system(("command -v " + name + " > /dev/null 2>&1").c_str()) == 0; }

// One frame the viewer saved, and the command it printed for it.
struct Saved {
    std::string path;
    std::vector<std::string> words; // of the printed command
    std::string note;

    std::string flag(const std::string& name) const
    {
        for (std::size_t i = 0; i + 1 < words.size(); ++i)
            if (words[i] == name) return words[i + 1];
        return "";
    }
    bool has(const std::string& name) const
    {
        for (const std::string& w : words)
            if (w == name) return true;
        return false;
    }
};

std::vector<Saved> savedFrames(const std::string& err)
{
    std::vector<Saved> out;
    std::istringstream lines(err);
    std::string line;
    const std::string saved = "phongrast view: saved ", tail = "; the same image from the command line:";
    while (std::getline(lines, line)) {
        if (line.rfind(saved, 0) == 0 && line.size() > saved.size() + tail.size()) {
            Saved s;
            s.path = line.substr(saved.size(), line.size() - saved.size() - tail.size());
            std::string command;
            std::getline(lines, command);
            std::istringstream words(command);
            for (std::string w; words >> w;) s.words.push_back(w);
            out.push_back(s);
        } else if (line.rfind("  (note: ", 0) == 0 && !out.empty()) {
            out.back().note = line;
        }
    }
    return out;
}

glm::vec3 vec3Of(const std::string& text)
{
    std::istringstream in(text);
    std::string a, b, c;
    std::getline(in, a, ',');
    std::getline(in, b, ',');
    std::getline(in, c);
    // As the command line parses numbers: strtod, then float.
    return {float(std::strtod(a.c_str(), nullptr)), float(std::strtod(b.c_str(), nullptr)),
            float(std::strtod(c.c_str(), nullptr))};
}

float floatOf(const std::string& text) { return float(std::strtod(text.c_str(), nullptr)); }

// The library's image of the printed command, drawn from a plain Scene (not
// the viewer's PreparedScene), as RGBA8 bytes.
std::vector<std::uint8_t> libraryRender(const Saved& s)
{
    EXPECT_GE(s.words.size(), 3u);
    const std::string scene = s.words.at(2);
    const std::string size = s.flag("--size");
    const int width = std::stoi(size.substr(0, size.find('x'))), height = std::stoi(size.substr(size.find('x') + 1));
    Scene sc = loadScene(scene, width, height);
    if (s.has("--eye")) {
        // The camera options over the scene's camera (or the quick-look one,
        // which is perspective like the default Camera).
        Camera c = sc.camera.value_or(Camera{});
        c.eye = vec3Of(s.flag("--eye"));
        c.target = vec3Of(s.flag("--target"));
        c.up = vec3Of(s.flag("--up"));
        if (s.has("--fov")) c.fovyDegrees = floatOf(s.flag("--fov"));
        c.near = floatOf(s.flag("--near"));
        c.far = floatOf(s.flag("--far"));
        sc.camera = c;
    }
    RenderOptions o;
    o.width = width;
    o.height = height;
    const std::string shading = s.flag("--shading");
    if (shading == "flat") o.shading = Shading::Flat;
    if (shading == "gouraud") o.shading = Shading::Gouraud;
    if (shading == "phong") o.shading = Shading::Phong;
    const std::string cull = s.flag("--cull");
    if (cull == "back") o.cull = Cull::Back;
    if (cull == "front") o.cull = Cull::Front;
    std::vector<std::uint8_t> pixels(std::size_t(width) * std::size_t(height) * 4);
    const RenderTarget target = colorTarget(pixels.data(), width, height, PixelFormat::Rgba8);
    if (s.has("--reference")) {
        renderReference(sc, o, target);
    } else {
        o.isa = parseIsa(s.flag("--isa")).value_or(Isa::Auto);
        o.threads = std::stoi(s.flag("--threads"));
        Renderer(o).render(sc, target);
    }
    return pixels;
}

struct Decoded {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba; // alpha 255 where the file has none
};

Decoded decode(const fs::path& p)
{
    Decoded d;
    auto in = OIIO::ImageInput::open(p.string());
    if (!in) return d;
    const OIIO::ImageSpec& spec = in->spec();
    std::vector<std::uint8_t> raw(std::size_t(spec.width) * std::size_t(spec.height) * std::size_t(spec.nchannels));
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, raw.data())) return d;
    d.width = spec.width;
    d.height = spec.height;
    d.rgba.assign(std::size_t(spec.width) * std::size_t(spec.height) * 4, 255);
    for (std::size_t i = 0; i < std::size_t(spec.width) * std::size_t(spec.height); ++i)
        for (int c = 0; c < std::min(spec.nchannels, 4); ++c) d.rgba[4 * i + std::size_t(c)] = raw[i * std::size_t(spec.nchannels) + std::size_t(c)];
    return d;
}

// The first differing pixel, or "" when the images are the same.
std::string firstDifference(const std::vector<std::uint8_t>& want, const Decoded& got, int width)
{
    if (got.rgba.size() != want.size()) return "sizes differ";
    for (std::size_t i = 0; i < want.size(); ++i)
        if (want[i] != got.rgba[i])
            return "pixel (" + std::to_string(i / 4 % std::size_t(width)) + ", " + std::to_string(i / 4 / std::size_t(width)) +
                   ") channel " + std::to_string(i % 4) + ": library " + std::to_string(want[i]) + ", saved " +
                   std::to_string(got.rgba[i]);
    return "";
}

class Viewer : public ::testing::Test {
protected:
    void SetUp() override
    {
        const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
        std::string name = std::string(test->test_suite_name()) + "." + test->name();
        for (char& c : name)
            if (c == '/') c = '_';
        dir = fs::temp_directory_path() / ("phongrast-viewer-" + name + "-" + std::to_string(::getpid()));
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    void TearDown() override { fs::remove_all(dir); }

    // The CLI in the test's directory, after `prefix` (environment, xvfb-run),
    // stopped after two minutes whatever happens.
    ViewerRun run(const std::string& prefix, const std::string& args)
    {
        const std::string cmd = "cd '" + dir.string() + "' && " + prefix + " timeout -k 5 120 '" PHONGRAST_CLI_PATH "' " +
                                args + " > stdout.txt 2> stderr.txt < /dev/null";
        const int status = std::system(cmd.c_str());
        return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(dir / "stdout.txt"), slurp(dir / "stderr.txt")};
    }

    void writeScript(const std::string& text) { std::ofstream(dir / "script.txt") << text; }

    // Every saved frame equals the library's render of its printed command.
    void expectFramesMatchTheLibrary(const std::vector<Saved>& frames)
    {
        for (const Saved& s : frames) {
            const Decoded got = decode(dir / s.path);
            ASSERT_GT(got.width, 0) << s.path << " was not written";
            const std::vector<std::uint8_t> want = libraryRender(s);
            EXPECT_EQ(firstDifference(want, got, got.width), "") << s.path;
            EXPECT_EQ(s.note, "") << s.path;
        }
    }

    fs::path dir;
};

// Orbit, every switch, zoom, pan, reset, resize and keys, with a frame
// saved after each.
const char* const kTour = R"(save f0.png
orbit 60 0
save f1.png
key f
save f2.png
orbit 0 40
key g
save f3.png
key p
zoom 2
pan 10 -5
save f4.png
key c
key i
key t
save f5.png
key x
key o
save f6.png
key x
key r
save f7.png
resize 200 100
save f8.png
key Right
key shift+Up
key =
save f9.png
quit
)";

void checkTour(const std::vector<Saved>& frames)
{
    ASSERT_EQ(frames.size(), 10u);
    for (int i = 0; i < 10; ++i) EXPECT_EQ(frames[std::size_t(i)].path, "f" + std::to_string(i) + ".png");
    // Unmoved, and reset: the scene's starting camera (here the quick-look
    // one), which needs no camera options.
    EXPECT_FALSE(frames[0].has("--eye"));
    EXPECT_FALSE(frames[7].has("--eye"));
    const glm::vec4 sphere = PreparedScene(loadScene("sphere:3000", 160, 120)).boundingSphere();
    // Dragging right takes the eye left; dragging down raises it.
    EXPECT_LT(vec3Of(frames[1].flag("--eye")).x, sphere.x);
    EXPECT_GT(vec3Of(frames[3].flag("--eye")).y, sphere.y);
    EXPECT_EQ(frames[1].flag("--shading"), "");
    EXPECT_EQ(frames[2].flag("--shading"), "flat");
    EXPECT_EQ(frames[3].flag("--shading"), "gouraud");
    EXPECT_EQ(frames[4].flag("--shading"), "phong");
    EXPECT_EQ(frames[5].flag("--cull"), "back");
    // I and T moved on to another instruction set and thread count, where
    // the machine has another.
    if (machineIsa() != Isa::Scalar) {
        EXPECT_NE(frames[5].flag("--isa"), frames[4].flag("--isa"));
    }
    if (availableCpus() > 1) {
        EXPECT_NE(frames[5].flag("--threads"), frames[4].flag("--threads"));
    }
    EXPECT_TRUE(frames[6].has("--reference"));
    EXPECT_EQ(frames[6].flag("--shading"), "");
    EXPECT_FALSE(frames[7].has("--reference"));
    EXPECT_EQ(frames[8].flag("--size"), "200x100");
    EXPECT_NE(frames[9].flag("--eye"), frames[8].flag("--eye"));
}

} // namespace

#if PHONGRAST_CLI_HAS_VIEWER

TEST_F(Viewer, ScriptedTourUnderXvfbSavesWhatTheLibraryRenders)
{
    if (!haveCommand("xvfb-run") || !haveCommand("xauth"))
        GTEST_SKIP() << "xvfb-run and xauth are not installed (Debian: xvfb, xauth; scripts/setup_deps.sh installs them)";
    writeScript(kTour);
    const ViewerRun r = run("env -u WAYLAND_DISPLAY -u SDL_VIDEODRIVER xvfb-run -a -s '-screen 0 640x480x24'",
                      "view sphere:3000 --size 160x120 --script script.txt");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::vector<Saved> frames = savedFrames(r.err);
    checkTour(frames);
    expectFramesMatchTheLibrary(frames);
    // The switches changed the image: flat, Gouraud and Phong differ.
    EXPECT_NE(decode(dir / "f1.png").rgba, decode(dir / "f2.png").rgba);
    EXPECT_NE(decode(dir / "f2.png").rgba, decode(dir / "f3.png").rgba);
}

TEST_F(Viewer, ScriptedTourThroughSdlsDummyDriverSavesWhatTheLibraryRenders)
{
    writeScript(kTour);
    const ViewerRun r = run("env -u DISPLAY -u WAYLAND_DISPLAY SDL_VIDEODRIVER=dummy",
                      "view sphere:3000 --size 160x120 --script script.txt");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::vector<Saved> frames = savedFrames(r.err);
    checkTour(frames);
    expectFramesMatchTheLibrary(frames);
}

TEST_F(Viewer, ASceneCameraStartsUnmovedAndSizeDependentScenesFollowTheWindow)
{
    // A scene file's own camera: the first frame needs no camera options.
    writeScript("save a.png\norbit -40 25\nsave b.png\n");
    ViewerRun r = run("env -u DISPLAY -u WAYLAND_DISPLAY SDL_VIDEODRIVER=dummy",
                "view '" PHONGRAST_SOURCE_DIR "/examples/three_objects.json' --size 200x120 --script script.txt");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::vector<Saved> frames = savedFrames(r.err);
    ASSERT_EQ(frames.size(), 2u);
    EXPECT_FALSE(frames[0].has("--eye"));
    EXPECT_TRUE(frames[1].has("--eye"));
    expectFramesMatchTheLibrary(frames);

    // quads:K is made for the image's aspect: after a resize, the frame is
    // the one made at the new size.
    writeScript("save a.png\nresize 240 80\nsave b.png\nkey f\norbit 20 0\nsave c.png\n");
    r = run("env -u DISPLAY -u WAYLAND_DISPLAY SDL_VIDEODRIVER=dummy", "view quads:6 --size 120x120 --script script.txt");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    frames = savedFrames(r.err);
    ASSERT_EQ(frames.size(), 3u);
    EXPECT_EQ(frames[1].flag("--size"), "240x80");
    expectFramesMatchTheLibrary(frames);
}

TEST_F(Viewer, ThePrintedCommandWritesTheSameFile)
{
    writeScript("orbit 35 -20\nkey g\nzoom 1\nsave v.png\n");
    const ViewerRun r = run("env -u DISPLAY -u WAYLAND_DISPLAY SDL_VIDEODRIVER=dummy",
                      "view sphere:2000 --size 128x96 --script script.txt");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::vector<Saved> frames = savedFrames(r.err);
    ASSERT_EQ(frames.size(), 1u);
    std::vector<std::string> words = frames[0].words;
    words.back() = "r.png";
    std::string args;
    for (std::size_t i = 1; i < words.size(); ++i) args += " " + words[i];
    const ViewerRun rendered = run("", args);
    if (rendered.exitCode == 2 && rendered.err.find("unknown option '--eye'") != std::string::npos)
        GTEST_SKIP() << "this command line has no camera options yet (they come with branch view18, issue 18)";
    ASSERT_EQ(rendered.exitCode, 0) << rendered.err;
    const Decoded a = decode(dir / "v.png"), b = decode(dir / "r.png");
    ASSERT_GT(a.width, 0);
    EXPECT_EQ(a.width, b.width);
    EXPECT_EQ(a.height, b.height);
    EXPECT_TRUE(a.rgba == b.rgba) << "the viewer's frame differs from `phongrast render` with its printed options";
}

TEST_F(Viewer, BadArgumentsScriptsScenesAndSavesFailCleanly)
{
    const std::string dummy = "env -u DISPLAY -u WAYLAND_DISPLAY SDL_VIDEODRIVER=dummy";
    ViewerRun r = run(dummy, "view");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("view needs a SCENE"), std::string::npos) << r.err;
    r = run(dummy, "view sphere:100 --spin");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("unknown option '--spin'"), std::string::npos) << r.err;
    r = run(dummy, "view sphere:100 --shading glossy");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("--shading: 'glossy'"), std::string::npos) << r.err;
    r = run(dummy, "view sphere:100 --script missing.txt");
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("missing.txt: cannot open the script"), std::string::npos) << r.err;
    writeScript("orbit 1 2\norbit sideways\n");
    r = run(dummy, "view sphere:100 --script script.txt");
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("script.txt:2: 'orbit' takes the form"), std::string::npos) << r.err;
    writeScript("quit\n");
    r = run(dummy, "view nosuch.obj --script script.txt");
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("nosuch.obj"), std::string::npos) << r.err;
    // A scripted save that cannot be written ends the run with its reason.
    writeScript("save no/such/dir/x.png\n");
    r = run(dummy, "view sphere:100 --size 32x32 --script script.txt");
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("no/such/dir/x.png"), std::string::npos) << r.err;
}

TEST_F(Viewer, WithoutADisplayItSaysSoAndFails)
{
    ViewerRun r = run("env -u DISPLAY -u WAYLAND_DISPLAY -u SDL_VIDEODRIVER", "view sphere:100");
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_NE(r.err.find("no display: neither DISPLAY nor WAYLAND_DISPLAY is set"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("xvfb-run -a"), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "");
    // A video driver SDL cannot start is SDL's reason, in a clean failure.
    r = run("env -u DISPLAY -u WAYLAND_DISPLAY SDL_VIDEODRIVER=nosuch", "view sphere:100");
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_NE(r.err.find("cannot start SDL's video: SDL: nosuch not available"), std::string::npos) << r.err;
}

#else

TEST_F(Viewer, ABuildWithoutSdlSaysItHasNoViewer)
{
    const ViewerRun r = run("", "view sphere:100");
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_NE(r.err.find("this build has no viewer"), std::string::npos) << r.err;
}

#endif

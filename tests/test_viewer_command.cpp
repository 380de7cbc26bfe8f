// The viewer's printed `phongrast render` command, its switches and its
// title (src/viewer/render_command.h, view_settings.h, frame_title.h),
// without a window.
#include "viewer/frame_title.h"
#include "viewer/render_command.h"
#include "viewer/view_settings.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <random>

using namespace phongrast;
using namespace phongrast::viewer;

TEST(ViewerCommand, FloatsReadBackBitForBitWithFewDigits)
{
    EXPECT_EQ(floatText(0.1f), "0.1");
    EXPECT_EQ(floatText(45.0f), "45");
    EXPECT_EQ(floatText(-2.5f), "-2.5");
    EXPECT_EQ(floatText(0.0f), "0");
    std::mt19937 rng(7);
    std::uniform_int_distribution<std::uint32_t> bits;
    for (int i = 0; i < 20000; ++i) {
        std::uint32_t b = bits(rng);
        float v;
        std::memcpy(&v, &b, 4);
        if (!std::isfinite(v)) continue;
        const std::string text = floatText(v);
        // As the command line reads it: strtod, then float.
        const float back = float(std::strtod(text.c_str(), nullptr));
        ASSERT_EQ(std::memcmp(&back, &v, 4), 0) << text;
        ASSERT_LE(text.size(), 15u) << text; // nine digits, sign, point, exponent
    }
}

TEST(ViewerCommand, ShellQuotingLeavesPlainWordsAlone)
{
    EXPECT_EQ(shellQuote("sphere:1000"), "sphere:1000");
    EXPECT_EQ(shellQuote("dir/a-b_c.png"), "dir/a-b_c.png");
    EXPECT_EQ(shellQuote("-0.5,1,2"), "-0.5,1,2");
    EXPECT_EQ(shellQuote("my scene.json"), "'my scene.json'");
    EXPECT_EQ(shellQuote("it's"), "'it'\\''s'");
    EXPECT_EQ(shellQuote("$HOME"), "'$HOME'");
    EXPECT_EQ(shellQuote(""), "''");
}

TEST(ViewerCommand, TheLineSpellsOutCameraSizeAndSwitches)
{
    RenderCommand c;
    c.scene = "my model.ply";
    c.loadArguments = {"--max-triangles", "5000"};
    Camera cam;
    cam.eye = {1.5f, -2.0f, 3.0f};
    cam.target = {0.0f, 0.25f, 0.0f};
    cam.up = {0.0f, 1.0f, 0.0f};
    cam.fovyDegrees = 40.0f;
    cam.near = 0.5f;
    cam.far = 9.0f;
    c.camera = cam;
    c.settings.shading = Shading::Gouraud;
    c.settings.cull = Cull::Back;
    c.settings.isa = Isa::Avx2;
    c.settings.threads = 3;
    c.width = 640;
    c.height = 480;
    c.output = "out.png";
    EXPECT_EQ(renderCommandLine(c), "phongrast render 'my model.ply' --max-triangles 5000 --eye 1.5,-2,3 --target "
                                    "0,0.25,0 --up 0,1,0 --fov 40 --near 0.5 --far 9 --size 640x480 --shading gouraud "
                                    "--cull back --isa avx2 --threads 3 -o out.png");
    // The reference renderer has no instruction set or threads to name; an
    // orthographic camera no field of view; the scene's own camera no options.
    c.settings.reference = true;
    c.settings.shading.reset();
    c.settings.cull = Cull::None;
    c.camera->projection = Projection::Orthographic;
    EXPECT_EQ(renderCommandLine(c), "phongrast render 'my model.ply' --max-triangles 5000 --eye 1.5,-2,3 --target "
                                    "0,0.25,0 --up 0,1,0 --near 0.5 --far 9 --size 640x480 --reference -o out.png");
    c.camera.reset();
    c.loadArguments.clear();
    EXPECT_EQ(renderCommandLine(c), "phongrast render 'my model.ply' --size 640x480 --reference -o out.png");
}

TEST(ViewerSettings, SwitchesCycleWithinWhatTheMachineHas)
{
    EXPECT_EQ(nextCull(Cull::None), Cull::Back);
    EXPECT_EQ(nextCull(Cull::Back), Cull::Front);
    EXPECT_EQ(nextCull(Cull::Front), Cull::None);
    EXPECT_EQ(nextIsa(Isa::Scalar, Isa::Avx2), Isa::Sse4);
    EXPECT_EQ(nextIsa(Isa::Sse4, Isa::Avx2), Isa::Avx2);
    EXPECT_EQ(nextIsa(Isa::Avx2, Isa::Avx2), Isa::Scalar);
    EXPECT_EQ(nextIsa(Isa::Avx512, Isa::Avx512), Isa::Scalar);
    EXPECT_EQ(nextIsa(Isa::Scalar, Isa::Scalar), Isa::Scalar);
    // Every instruction set a cycle visits is one this machine runs.
    Isa isa = Isa::Scalar;
    for (int i = 0; i < 8; ++i) {
        isa = nextIsa(isa, machineIsa());
        EXPECT_LE(isa, machineIsa());
    }
    EXPECT_EQ(nextThreadCount(1, 4), 2);
    EXPECT_EQ(nextThreadCount(4, 4), 1);
    EXPECT_EQ(nextThreadCount(9, 4), 1);
    EXPECT_EQ(nextThreadCount(1, 1), 1);

    ViewSettings s;
    s.shading = Shading::Flat;
    s.cull = Cull::Front;
    s.isa = Isa::Sse4;
    s.threads = 2;
    const RenderOptions o = renderOptions(s, 320, 200);
    EXPECT_EQ(o.width, 320);
    EXPECT_EQ(o.height, 200);
    EXPECT_EQ(o.shading, Shading::Flat);
    EXPECT_EQ(o.cull, Cull::Front);
    EXPECT_EQ(o.isa, Isa::Sse4);
    EXPECT_EQ(o.threads, 2);
}

TEST(ViewerTitle, NamesTimeRateInstructionSetThreadsAndTriangles)
{
    FrameReport r;
    r.scene = "/usr/share/models/Wuson.ply";
    r.width = 640;
    r.height = 480;
    r.settings.shading = Shading::Phong;
    r.settings.cull = Cull::Back;
    r.threads = 2;
    r.isa = "avx2";
    r.triangles = 11184;
    r.renderMs = 3.14;
    r.frameMs = 4.0;
    EXPECT_EQ(frameTitle(r),
              "phongrast view: Wuson.ply  640x480  phong  cull back  3.1 ms (250 fps)  avx2  2 threads  11184 triangles");
    r.settings.reference = true;
    r.settings.shading.reset();
    r.settings.cull = Cull::None;
    r.threads = 1;
    r.isa = "scalar";
    r.scene = "sphere:100";
    EXPECT_EQ(frameTitle(r),
              "phongrast view: sphere:100  640x480  own  3.1 ms (250 fps)  reference scalar  1 thread  11184 triangles");
}

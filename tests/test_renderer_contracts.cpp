// What an embedding program may rely on (phongrast/renderer.h): Renderers in
// several threads at once, one Renderer across scenes and sizes, moved
// Renderers, errors that leave it usable, and no process-wide oneTBB setting
// changed unless asked for.
#include "framebuffer_compare.h"
#include "reference_test_util.h"

#include "phongrast/error.h"
#include "phongrast/procedural.h"
#include "phongrast/renderer.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <thread>
#include <vector>

using namespace phongrast;
using phongrast::testing::identicalImage;

namespace {

Framebuffer renderOnce(const Scene& scene, const RenderOptions& o)
{
    Renderer r(o);
    Framebuffer fb;
    r.render(scene, fb);
    return fb;
}

std::size_t tbbParallelism() { return tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism); }

} // namespace

TEST(RendererContracts, RenderersInSeveralThreadsAtOnce)
{
    const Scene sphere = *makeProceduralScene("sphere:20000", 200, 120);
    const Scene quads = *makeProceduralScene("quads:8", 200, 120);
    const RenderOptions o = phongrast::test::smallOptions(200, 120);
    const Framebuffer expectedSphere = renderOnce(sphere, o), expectedQuads = renderOnce(quads, o);
    const PreparedScene shared(sphere); // one scene drawn by several renderers at once
    std::vector<Framebuffer> got(4);
    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t)
        threads.emplace_back([&, t] {
            RenderOptions mine = o;
            mine.threads = 1 + t % 2;
            Renderer r(mine);
            for (int frame = 0; frame < 3; ++frame) {
                if (t < 2) r.render(shared, got[std::size_t(t)]);
                else r.render(quads, got[std::size_t(t)]);
            }
        });
    for (std::thread& t : threads) t.join();
    EXPECT_TRUE(identicalImage(expectedSphere, got[0]));
    EXPECT_TRUE(identicalImage(expectedSphere, got[1]));
    EXPECT_TRUE(identicalImage(expectedQuads, got[2]));
    EXPECT_TRUE(identicalImage(expectedQuads, got[3]));
}

TEST(RendererContracts, OneRendererAcrossScenesAndSizes)
{
    Renderer r(phongrast::test::smallOptions(64, 48));
    for (auto [name, w, h] : {std::tuple{"sphere:5000", 64, 48}, {"quads:4", 333, 17}, {"torus:2000", 8, 300},
                              {"sphere:5000", 1, 1}, {"quads:4", 64, 48}}) {
        const Scene scene = *makeProceduralScene(name, w, h);
        RenderOptions o = r.options();
        o.width = w;
        o.height = h;
        o.shading = w % 2 ? Shading::Gouraud : Shading::Phong;
        r.setOptions(o);
        Framebuffer fb;
        r.render(scene, fb);
        EXPECT_TRUE(identicalImage(renderOnce(scene, o), fb)) << name << " at " << w << "x" << h;
    }
}

TEST(RendererContracts, ErrorsLeaveTheRendererUsable)
{
    const RenderOptions o = phongrast::test::smallOptions(40, 30);
    Renderer r(o);
    Scene bad = *makeProceduralScene("sphere:500", 40, 30);
    bad.meshes[0].positions[3].x = NAN;
    Framebuffer fb;
    EXPECT_THROW(r.render(bad, fb), Error);
    RenderOptions badOptions = o;
    badOptions.width = 0;
    EXPECT_THROW(r.setOptions(badOptions), Error);
    EXPECT_EQ(r.options().width, 40) << "refused options change nothing";
    EXPECT_THROW(Renderer{badOptions}, Error);
    const Scene good = *makeProceduralScene("sphere:500", 40, 30);
    r.render(good, fb);
    EXPECT_TRUE(identicalImage(renderOnce(good, o), fb));
}

TEST(RendererContracts, MovedRenderersRender)
{
    const Scene scene = *makeProceduralScene("sphere:3000", 50, 40);
    const RenderOptions o = phongrast::test::smallOptions(50, 40);
    Renderer first(o);
    Framebuffer fb;
    first.render(scene, fb); // buffers allocated before the move
    Renderer second(std::move(first));
    Framebuffer moved;
    second.render(scene, moved);
    EXPECT_TRUE(identicalImage(fb, moved));
    Renderer third(phongrast::test::smallOptions(8, 8));
    third = std::move(second);
    EXPECT_EQ(third.options().width, 50);
    third.render(scene, moved);
    EXPECT_TRUE(identicalImage(fb, moved));
    std::vector<Renderer> many;
    for (int i = 0; i < 3; ++i) many.emplace_back(o); // vector growth moves them
    many[0].render(scene, moved);
    EXPECT_TRUE(identicalImage(fb, moved));
}

TEST(RendererContracts, NoProcessWideOneTbbSettingUnlessAskedFor)
{
    const std::size_t before = tbbParallelism();
    const Scene scene = *makeProceduralScene("sphere:3000", 50, 40);
    RenderOptions o = phongrast::test::smallOptions(50, 40);
    o.threads = int(before) + 5;
    Framebuffer fb;
    {
        Renderer r(o);
        r.render(scene, fb);
        EXPECT_EQ(tbbParallelism(), before) << "threads beyond the CPUs without the opt-in";
        EXPECT_EQ(r.threads(), o.threads);
    }
    o.raiseThreadLimit = true;
    {
        Renderer r(o);
        EXPECT_EQ(tbbParallelism(), std::size_t(o.threads)) << "raised while the Renderer lives";
        r.render(scene, fb);
    }
    EXPECT_EQ(tbbParallelism(), before) << "restored when it is gone";
}

// Golden images of the standard scenes (BENCH_SCENES.md: the quick-look
// sphere in each shading, overdrawn quads, a torus), small frames checked in
// under tests/data/golden/ (golden_image.h). They catch what the
// equivalence tests cannot: a change that moves the reference and the fast
// path alike (frame set-up, clipping, set-up, the lighting equation).
//
// Threshold: every triangle and object id identical, every 8-bit colour
// channel within 1 of the golden frame's, for the reference and for the
// Renderer (the project's promise between the two is 1 unit too; the golden
// frames were drawn by the reference).
//
// Regenerating: only with PHONGRAST_REGENERATE_GOLDEN=1 in the environment,
//     PHONGRAST_REGENERATE_GOLDEN=1 build/phongrast_tests --gtest_filter='*GoldenImages.*'
// which redraws them with the reference into the source tree and skips the
// comparison (reported as skipped, never as a pass). Look at the images
// before committing them. A missing golden file is a failure, never
// created silently.
#include "golden_image.h"

#include "phongrast/procedural.h"
#include "phongrast/renderer.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <ostream>
#include <string>

using namespace phongrast;
using phongrast::testing::GoldenImage;

namespace {

constexpr int kWidth = 96, kHeight = 72;
constexpr int kColorUnits = 1;

struct GoldenScene {
    const char* name;   // file stem under tests/data/golden/
    const char* source; // a procedural scene of BENCH_SCENES.md, quick-look camera and lights
    Shading shading;
};

const GoldenScene kScenes[] = {
    {"sphere_flat", "sphere:2000", Shading::Flat},
    {"sphere_gouraud", "sphere:2000", Shading::Gouraud},
    {"sphere_phong", "sphere:2000", Shading::Phong},
    {"quads_phong", "quads:4", Shading::Phong},
    {"torus_phong", "torus:2000", Shading::Phong},
};

bool regenerating()
{
    const char* flag = std::getenv("PHONGRAST_REGENERATE_GOLDEN");
    return flag && std::string(flag) == "1";
}

std::string goldenPath(const std::string& file) { return std::string(PHONGRAST_SOURCE_DIR) + "/tests/data/golden/" + file; }

void PrintTo(const GoldenScene& g, std::ostream* os) { *os << g.name; }

class GoldenImages : public ::testing::TestWithParam<GoldenScene> {};

} // namespace

TEST_P(GoldenImages, ReferenceAndRendererMatchTheCheckedInFrame)
{
    const GoldenScene& g = GetParam();
    const Scene scene = *makeProceduralScene(g.source, kWidth, kHeight);
    RenderOptions o;
    o.width = kWidth, o.height = kHeight;
    o.shading = g.shading;
    o.tileWidth = o.tileHeight = 32; // 3 x 3 tiles, the last row and column cut
    Framebuffer reference;
    renderReference(scene, o, reference);

    const std::string colorPath = goldenPath(std::string(g.name) + ".png");
    const std::string idPath = goldenPath(std::string(g.name) + "_ids.tif");
    if (regenerating()) {
        const std::string error = phongrast::testing::writeGolden(phongrast::testing::goldenFrom(reference), colorPath, idPath);
        ASSERT_TRUE(error.empty()) << error;
        GTEST_SKIP() << "regenerated " << colorPath << " and " << idPath
                     << " from the reference (PHONGRAST_REGENERATE_GOLDEN=1): look at them before committing";
    }
    std::string error;
    const std::optional<GoldenImage> golden = phongrast::testing::readGolden(colorPath, idPath, error);
    ASSERT_TRUE(golden) << error << ". To create the golden frame: PHONGRAST_REGENERATE_GOLDEN=1 phongrast_tests "
                        << "--gtest_filter='*GoldenImages.*', then look at it before committing it";

    EXPECT_TRUE(phongrast::testing::matchesGolden(*golden, reference, kColorUnits)) << "reference renderer, " << g.source;
    Renderer renderer(o);
    Framebuffer fast;
    renderer.render(scene, fast);
    EXPECT_TRUE(phongrast::testing::matchesGolden(*golden, fast, kColorUnits)) << "Renderer (" << isaName(renderer.isa()) << "), "
                                                                    << g.source;
}

INSTANTIATE_TEST_SUITE_P(StandardScenes, GoldenImages, ::testing::ValuesIn(kScenes),
                         [](const ::testing::TestParamInfo<GoldenScene>& info) { return std::string(info.param.name); });

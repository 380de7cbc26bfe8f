// Every kernel width against the scalar reference (renderReference), through
// the single-tile driver (frame/single_tile_driver.h) on both paths —
// forward (rasterizeAndShade) and visibility + deferred (rasterizeVisibility,
// then shadeTile) — and through the tiled Renderer.
//
// Stated bounds: covered pixels and triangle/object ids identical; depth
// identical (bound 0: every kernel computes depthAt()'s float operations);
// colour within 1 unit of 8 bits per channel (io/image_io.h toByte). An
// instruction set this machine lacks is reported as skipped.
#include "framebuffer_compare.h"
#include "random_soup.h"

#include "geometry/vertex_stage.h"
#include "phongrast/renderer.h"
#include "frame/frame_context.h"
#include "frame/single_tile_driver.h"
#include "phongrast/load_scene.h"
#include "phongrast/procedural.h"
#include "scene/quick_look.h"
#include "shade/phong_lighting.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <random>
#include <string>
#include <utility>
#include <vector>

using namespace phongrast;
using phongrast::testing::randomSoup;
using phongrast::testing::sameImage;

namespace {

constexpr Shading kShadings[] = {Shading::Flat, Shading::Gouraud, Shading::Phong};
const char* shadingName(Shading s) { return s == Shading::Flat ? "flat" : s == Shading::Gouraud ? "gouraud" : "phong"; }

class KernelEquivalence : public ::testing::TestWithParam<Isa> {
protected:
    void SetUp() override
    {
        if (!isaSupported(GetParam()))
            GTEST_SKIP() << isaName(GetParam()) << " is not supported by this CPU/OS (CPUID/XGETBV): not tested here";
    }
    const KernelTable& kernels() const { return kernelTable(GetParam()); }

    // Each mesh in its own shading on both kernel paths against the
    // reference, then compareAllShadings; square tiles of side tile (0 = one).
    void compareOwnAndAllShadings(const Scene& scene, RenderOptions o, const std::string& what, int tile)
    {
        o.shading.reset();
        Framebuffer ref, fast;
        renderReference(scene, o, ref);
        for (KernelPath path : {KernelPath::Forward, KernelPath::Deferred}) {
            renderSingleTile(scene, o, kernels(), path, fast, tile, tile);
            EXPECT_TRUE(sameImage(ref, fast, 1)) << what << (path == KernelPath::Forward ? ", forward" : ", deferred");
        }
        compareAllShadings(scene, o, what, tile, tile);
    }

    // Reference vs the tiled Renderer at this ISA, every shading.
    void compareTiledRenderer(const Scene& scene, RenderOptions o, const std::string& what)
    {
        o.isa = GetParam();
        for (Shading s : kShadings) {
            o.shading = s;
            Framebuffer ref, fast;
            renderReference(scene, o, ref);
            Renderer renderer(o);
            ASSERT_EQ(renderer.isa(), GetParam());
            FrameStats stats;
            renderer.render(scene, fast, &stats);
            EXPECT_EQ(stats.isa, isaName(GetParam()));
            EXPECT_TRUE(sameImage(ref, fast, 1)) << what << ", " << shadingName(s);
        }
    }

    // Reference vs both kernel paths in three visit orders, every shading;
    // tileW/H 0 = one tile.
    void compareAllShadings(const Scene& scene, RenderOptions options, const std::string& what, int tileW = 0,
                            int tileH = 0)
    {
        for (Shading s : kShadings) {
            options.shading = s;
            Framebuffer ref, fast;
            FrameStats stats;
            renderReference(scene, options, ref, &stats);
            for (const SlotOrder order : {SlotOrder::Ascending, SlotOrder::Descending, SlotOrder::Any})
            for (KernelPath path : {KernelPath::Forward, KernelPath::Deferred}) {
                const TileCounters c = renderSingleTile(scene, options, kernels(), path, fast, tileW, tileH, order);
                const std::string pathName = std::string(path == KernelPath::Forward ? "forward" : "deferred") +
                                             (order == SlotOrder::Descending ? ", reversed"
                                              : order == SlotOrder::Any      ? ", shuffled"
                                                                             : "");
                EXPECT_TRUE(sameImage(ref, fast, 1)) << what << ", " << shadingName(s) << ", " << pathName;
                // A triangle hidden by the tile's depth bound is never walked
                // (fewer pixels covered, or as many when its box only met the
                // tile without covering a pixel of it).
                if (c.hiddenByTileDepth == 0) {
                    EXPECT_EQ(c.pixelsCovered, stats.pixelsCovered) << what << ", " << shadingName(s) << ", " << pathName;
                } else {
                    EXPECT_LE(c.pixelsCovered, stats.pixelsCovered) << what << ", " << shadingName(s) << ", " << pathName;
                }
                // Forward, pixels are lit as triangles win them: in order as
                // the reference does; in another order, at least the final winners.
                if (path == KernelPath::Forward && order == SlotOrder::Ascending) {
                    EXPECT_EQ(c.pixelsShaded, stats.pixelsShaded) << what << ", " << shadingName(s);
                } else if (path == KernelPath::Forward) {
                    EXPECT_GE(c.pixelsShaded, std::uint64_t(std::count_if(ref.objectId.begin(), ref.objectId.end(),
                                                                           [](std::uint32_t id) { return id != 0; })))
                        << what << ", " << shadingName(s) << ", " << pathName;
                }
            }
        }
    }
};

RenderOptions smallImage(int w, int h)
{
    RenderOptions o;
    o.width = w;
    o.height = h;
    o.threads = 1;
    return o;
}

// Size classes in NDC units: sub-pixel, a few pixels, tens of pixels, large,
// and larger than the screen (clipped against the guard band and near plane).
TEST_P(KernelEquivalence, RandomSoupsBySizeClass)
{
    const RenderOptions o = smallImage(160, 120);
    const struct { float size; int count; } classes[] = {{0.004f, 1500}, {0.03f, 600}, {0.15f, 200}, {0.6f, 40}, {3.0f, 12}};
    unsigned seed = 100;
    for (const auto& c : classes) {
        const Scene soup = randomSoup(seed++, c.count, c.size, o.width, o.height);
        compareAllShadings(soup, o, "soup size " + std::to_string(c.size));
    }
}

TEST_P(KernelEquivalence, RandomSoupOnSmallTilesWithOddImageSize)
{
    // Tile origins away from 0 and tiles narrower than a block or a vector.
    const RenderOptions o = smallImage(101, 67);
    const Scene soup = randomSoup(7, 150, 0.2f, o.width, o.height);
    compareAllShadings(soup, o, "soup on 24x20 tiles", 24, 20);
    compareAllShadings(soup, o, "soup on 5x3 tiles", 5, 3);
}

// The row walk's columns over tall spans (12 to 40 rows, several vectors
// wide, under the direct walk's 64 pixels) whose edges test the fill rule
// hardest: horizontal and vertical ones, and vertices on pixel centres, so
// that edges run through centres. Right triangles in all four corners of
// their box, in either winding, tall slivers and random ones on centres.
TEST_P(KernelEquivalence, TallSpansWithAxisAlignedAndCentredEdges)
{
    const RenderOptions o = smallImage(160, 120);
    Scene scene = randomSoup(1, 1, 0.1f, o.width, o.height); // its camera, lights and material
    Mesh& m = scene.meshes[0];
    m.positions.clear(), m.normals.clear(), m.triangles.clear();
    const float tanHalf = std::tan(glm::radians(scene.camera->fovyDegrees) * 0.5f);
    const float aspect = float(o.width) / float(o.height);
    // A vertex at pixel coordinates (px, py), at eye depth w.
    const auto vertex = [&](float px, float py, float w) {
        const float x = 2.0f * px / float(o.width) - 1.0f, y = 1.0f - 2.0f * py / float(o.height);
        m.positions.push_back({x * w * tanHalf * aspect, y * w * tanHalf, -w});
        m.normals.push_back(glm::normalize(glm::vec3(x, y, 2.0f)));
    };
    const auto triangle = [&](glm::vec2 a, glm::vec2 b, glm::vec2 c, float w) {
        const unsigned first = unsigned(m.positions.size());
        vertex(a.x, a.y, w), vertex(b.x, b.y, w * 1.1f), vertex(c.x, c.y, w * 0.9f);
        m.triangles.push_back({first, first + 1, first + 2});
    };
    std::mt19937 rng(11);
    std::uniform_int_distribution<int> px(0, o.width - 1), py(0, o.height - 1), side(12, 40);
    const auto centre = [](int x, int y) { return glm::vec2(float(x) + 0.5f, float(y) + 0.5f); };
    for (int k = 0; k < 24; ++k) {
        const int x = px(rng) % (o.width - 48), y = py(rng) % (o.height - 48), w = side(rng), h = side(rng);
        const glm::vec2 corner[4] = {centre(x, y), centre(x + w, y), centre(x + w, y + h), centre(x, y + h)};
        // Legs along the box's sides at corner k % 4, either winding.
        const int c = k % 4;
        if (k % 8 < 4) triangle(corner[c], corner[(c + 1) % 4], corner[(c + 3) % 4], 1.0f + 0.05f * float(k));
        else triangle(corner[c], corner[(c + 3) % 4], corner[(c + 1) % 4], 1.0f + 0.05f * float(k));
        // A sliver two pixels wide and h tall, leaning by w / 3.
        triangle(centre(x, y), centre(x + 2 + w / 3, y + h), centre(x + w / 3, y + h), 1.5f);
        // Any three centres of the box.
        triangle(centre(x + px(rng) % w, y), centre(x + w, y + py(rng) % h), centre(x + px(rng) % w, y + h), 2.0f);
    }
    compareAllShadings(scene, o, "tall spans on pixel centres");
    compareAllShadings(scene, o, "tall spans on pixel centres, 64 x 64 tiles", 64, 64);
    // The tiled Renderer sets its triangles up in lanes (geometry/triangle_setup_simd.h).
    compareTiledRenderer(scene, o, "tall spans on pixel centres, tiled");
}

TEST_P(KernelEquivalence, ProceduralScenesOfTheBenchmarkSet)
{
    for (const char* name : {"sphere:10000", "sphere:300", "torus:2000", "quads:16", "quads:1"}) {
        const RenderOptions o = smallImage(192, 108);
        const Scene scene = *makeProceduralScene(name, o.width, o.height);
        compareAllShadings(scene, o, name);
    }
}

TEST_P(KernelEquivalence, LinearInterpolationAndCulling)
{
    RenderOptions o = smallImage(128, 96);
    o.interpolation = Interpolation::Linear;
    o.cull = Cull::Back;
    compareAllShadings(*makeProceduralScene("torus:800", o.width, o.height), o, "torus linear, back culled");
}

// Four point lights (one right at the surface, so fatt clamps to 1; one with
// a strong quadratic falloff), two directionals, coloured material, high n.
TEST_P(KernelEquivalence, SeveralLightsAndHighExponent)
{
    const RenderOptions o = smallImage(160, 120);
    Scene scene = *makeProceduralScene("sphere:3000", o.width, o.height);
    Material& m = scene.meshes[0].material;
    m.ke = {0.05f, 0.0f, 0.02f};
    m.ka = {0.2f, 0.3f, 0.1f};
    m.kd = {0.6f, 0.4f, 0.8f};
    m.ks = {0.9f, 0.8f, 0.7f};
    for (float n : {1.0f, 7.5f, 32.0f, 200.0f, 800.0f, 1024.0f, 1025.0f}) {
        m.n = n;
        Lighting l;
        l.ambient = {0.1f, 0.2f, 0.3f};
        l.points.push_back({{0.0f, 0.0f, 1.0f}, {0.8f, 0.8f, 0.6f}, 0.2f, 0.0f, 0.0f, Space::World});   // fatt clamps
        l.points.push_back({{2.0f, 2.0f, 2.0f}, {1.0f, 0.5f, 0.2f}, 1.0f, 0.3f, 0.1f, Space::World});
        l.points.push_back({{-3.0f, 0.5f, 1.0f}, {0.2f, 0.4f, 1.0f}, 0.0f, 0.0f, 0.5f, Space::World}); // quadratic
        l.points.push_back({{0.5f, -2.0f, 3.0f}, {0.3f, 0.3f, 0.3f}, 1.0f, 0.0f, 0.0f, Space::Eye});
        l.directionals.push_back({{-1.0f, 1.0f, 1.0f}, {0.25f, 0.3f, 0.45f}, Space::Eye});
        l.directionals.push_back({{0.3f, -0.2f, 1.0f}, {0.4f, 0.2f, 0.1f}, Space::World});
        scene.lighting = l;
        compareAllShadings(scene, o, "six lights, n = " + std::to_string(n));
    }
}

// More lights of each kind than the kernels hold broadcast per material
// (LightingLanes keeps four; the rest are broadcast per vector), point and
// directional, with exponents on each of fastPow's paths (a power of two,
// another integer, a fraction).
TEST_P(KernelEquivalence, MoreLightsThanTheKernelsHoldBroadcast)
{
    const RenderOptions o = smallImage(128, 96);
    Scene scene = *makeProceduralScene("torus:1500", o.width, o.height);
    Lighting l;
    l.ambient = {0.05f, 0.05f, 0.1f};
    for (int j = 0; j < 7; ++j) {
        const float a = 0.9f * float(j);
        l.points.push_back({{2.0f * std::cos(a), 1.5f - 0.4f * float(j), 2.0f * std::sin(a) + 1.0f},
                            {0.15f + 0.05f * float(j), 0.2f, 0.3f - 0.03f * float(j)}, 1.0f, 0.05f * float(j), 0.02f,
                            j % 2 ? Space::Eye : Space::World});
    }
    for (int j = 0; j < 6; ++j)
        l.directionals.push_back({{std::sin(1.3f * float(j)), 0.5f - 0.2f * float(j), 1.0f},
                                  {0.05f * float(j + 1), 0.1f, 0.08f}, j % 2 ? Space::World : Space::Eye});
    scene.lighting = l;
    for (float n : {16.0f, 23.0f, 9.5f}) {
        scene.meshes[0].material.n = n;
        compareAllShadings(scene, o, "7 point and 6 directional lights, n = " + std::to_string(n));
    }
}

// Several meshes, each with its own material and shading, overlapping in
// every tile in layers (deferred) and in thin slivers (forward): the
// kernels' per-material lighting constants must follow each pixel's mesh,
// also within one vector (runs of one triangle, vectors of several).
TEST_P(KernelEquivalence, SeveralMaterialsAndShadingsShareTiles)
{
    RenderOptions o = smallImage(150, 90);
    Scene scene = randomSoup(31, 90, 0.35f, o.width, o.height);
    const Mesh soup = scene.meshes[0];
    scene.meshes.clear();
    const Shading shadings[] = {Shading::Phong, Shading::Gouraud, Shading::Phong, Shading::Flat};
    for (int k = 0; k < 4; ++k) {
        Mesh m;
        m.name = "part " + std::to_string(k);
        m.shading = shadings[k];
        m.material.ke = {0.01f * float(k), 0.0f, 0.02f};
        m.material.ka = {0.1f, 0.05f * float(k + 1), 0.1f};
        m.material.kd = {0.2f + 0.2f * float(k), 0.6f, 0.8f - 0.15f * float(k)};
        m.material.ks = {0.9f - 0.2f * float(k), 0.4f, 0.3f + 0.1f * float(k)};
        m.material.n = k == 2 ? 7.5f : float(8 << k); // 8, 16, 7.5, 64
        for (std::size_t t = std::size_t(k); t < soup.triangles.size(); t += 4) {
            const unsigned b = unsigned(m.positions.size());
            for (int v = 0; v < 3; ++v) {
                m.positions.push_back(soup.positions[soup.triangles[t][v]]);
                m.normals.push_back(soup.normals[soup.triangles[t][v]]);
            }
            m.triangles.push_back({b, b + 1, b + 2});
        }
        scene.meshes.push_back(m);
    }
    for (int tile : {0, 16, 24}) compareOwnAndAllShadings(scene, o, "four meshes, tiles " + std::to_string(tile), tile);
}

// Equal window depths: layers of quads facing the camera at one eye depth
// (the depth plane is then constant, the same float for every triangle), in
// several materials, offset so that they overlap in part, plus a farther
// and a nearer layer. Under "less" in submission order the first drawn of
// the equal ones keeps a pixel; the reversed order must keep the same one.
TEST_P(KernelEquivalence, EqualDepthsGoToTheFirstSubmittedInEitherOrder)
{
    const int w = 96, h = 72;
    const float t = std::tan(glm::radians(45.0f) * 0.5f), aspect = float(w) / float(h);
    const auto at = [&](float px, float py, float z) {
        const float ndcX = px / float(w) * 2.0f - 1.0f, ndcY = 1.0f - py / float(h) * 2.0f;
        return glm::vec3(ndcX * t * aspect * z, ndcY * t * z, -z);
    };
    Scene scene;
    int k = 0;
    for (const float z : {2.0f, 1.5f, 1.5f, 1.5f, 1.0f, 1.5f}) {
        Mesh quad;
        const float x0 = 4.0f + 9.3f * float(k), y0 = 3.0f + 5.1f * float(k), side = z < 1.2f ? 17.0f : 44.0f;
        quad.positions = {at(x0, y0, z), at(x0 + side, y0, z), at(x0 + side, y0 + side, z), at(x0, y0 + side, z)};
        quad.normals.assign(4, glm::normalize(glm::vec3(0.1f * float(k), 0.2f, 1.0f)));
        quad.triangles = {{0, 3, 2}, {0, 2, 1}};
        quad.material.kd = glm::vec3(0.2f + 0.15f * float(k), 0.7f - 0.1f * float(k), 0.4f);
        scene.meshes.push_back(quad);
        ++k;
    }
    scene.camera = Camera{{0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 45.0f, 0.5f, 4.0f};
    compareAllShadings(scene, smallImage(w, h), "equal depths");
    compareAllShadings(scene, smallImage(w, h), "equal depths, 16x16 tiles", 16, 16);
}

// The two depths where "less or equal" and "less" part ways beyond ties
// between triangles: 1, the cleared depth, which a triangle never wins (a
// quad on the far plane, clamped to 1, stays background), and 0, where a
// tile covered by a later layer has the bound 0 and an earlier layer at 0
// still wins every pixel (two quads on the near plane, clamped to 0).
TEST_P(KernelEquivalence, DepthsClampedToTheNearAndFarPlanes)
{
    const int w = 64, h = 48;
    const float near = 0.5f, far = 4.0f;
    const float t = std::tan(glm::radians(45.0f) * 0.5f), aspect = float(w) / float(h);
    const auto quadAt = [&](float z, float grow) {
        Mesh quad;
        const float x = t * aspect * z * grow, y = t * z * grow;
        quad.positions = {{-x, -y, -z}, {x, -y, -z}, {x, y, -z}, {-x, y, -z}};
        quad.normals.assign(4, glm::vec3(0.0f, 0.0f, 1.0f));
        quad.triangles = {{0, 1, 2}, {0, 2, 3}};
        return quad;
    };
    for (const float z : {near, far}) {
        Scene scene;
        scene.meshes.push_back(quadAt(z, 0.8f)); // first: it keeps the pixels the two share
        scene.meshes.back().material.kd = glm::vec3(0.9f, 0.1f, 0.1f);
        scene.meshes.push_back(quadAt(z, 1.2f)); // over the whole image
        scene.meshes.back().material.kd = glm::vec3(0.1f, 0.9f, 0.1f);
        scene.camera = Camera{{0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 45.0f, near, far};
        RenderOptions o = smallImage(w, h);
        Framebuffer ref;
        o.shading = Shading::Flat;
        renderReference(scene, o, ref);
        const auto drawn = std::count_if(ref.objectId.begin(), ref.objectId.end(), [](std::uint32_t id) { return id != 0; });
        const std::string what = z == near ? "near plane" : "far plane";
        if (z == near) { // the quads are drawn at depth 0 and the first keeps its pixels
            ASSERT_EQ(drawn, w * h) << what;
            EXPECT_EQ(std::count(ref.depth.begin(), ref.depth.end(), 0.0f), w * h) << what;
            EXPECT_GT(std::count(ref.objectId.begin(), ref.objectId.end(), 1u), w * h / 4) << what;
            EXPECT_GT(std::count(ref.objectId.begin(), ref.objectId.end(), 2u), w * h / 4) << what;
        } else { // on the far plane nothing wins the cleared depth 1
            EXPECT_EQ(drawn, 0) << what;
        }
        compareAllShadings(scene, smallImage(w, h), what, 16, 16);
    }
}

TEST_P(KernelEquivalence, RealMeshFile)
{
    const std::string path = "/usr/share/assimp/models/PLY/Wuson.ply";
    if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not installed (Debian package assimp-testmodels)";
    Scene scene;
    scene.meshes = loadMeshFile(path);
    ASSERT_FALSE(scene.meshes.empty());
    compareAllShadings(scene, smallImage(200, 150), "Wuson.ply");
}

TEST_P(KernelEquivalence, ThroughTheTiledRenderer)
{
    for (const char* name : {"quads:16", "sphere:10000"}) {
        const RenderOptions o = smallImage(200, 120);
        compareTiledRenderer(*makeProceduralScene(name, o.width, o.height), o, name);
    }
}

// The vertex stage: clip and eye positions and normals bit-identical to
// transformVertex (clip coordinates decide coverage and depth), Gouraud
// colours within 1e-5 of the scalar lighting.
TEST_P(KernelEquivalence, VertexStageMatchesTheScalarOne)
{
    const RenderOptions o = smallImage(64, 64);
    Scene scene = *makeProceduralScene("torus:500", o.width, o.height);
    scene.meshes[0].model = glm::mat4(0.9f, 0.1f, -0.2f, 0.0f, -0.1f, 1.1f, 0.3f, 0.0f, 0.2f, -0.3f, 0.8f, 0.0f, 0.1f,
                                      -0.2f, 0.3f, 1.0f);
    // Vertices no triangle uses, whose projections go wild: huge, at the
    // eye (w about 0), behind it, overflowing to inf. The projection must
    // still match projectVertex bit for bit (snapping clamps NaN too; a NaN
    // depth only has to stay NaN). The camera stays fitted to the torus.
    scene.quickLookSphere = boundingSphere(scene);
    const std::size_t torusVertices = scene.meshes[0].positions.size();
    for (const glm::vec3 p : {glm::vec3(1e30f, 0.0f, 0.0f), glm::vec3(0.0f, 0.0f, 2.6131259f), glm::vec3(0.3f, -0.2f, 5.0f),
                              glm::vec3(-1e20f, 3e19f, 1.0f), glm::vec3(3.4e38f, 3.4e38f, 0.0f)}) {
        scene.meshes[0].positions.push_back(p);
        scene.meshes[0].normals.push_back({0.0f, 1.0f, 0.0f});
    }
    for (Shading s : kShadings) {
        RenderOptions so = o;
        so.shading = s;
        FrameContext frame;
        makeFrameContext(scene, so, frame);
        const MeshFrame& mesh = frame.meshes[0];
        std::vector<ClipVertex> expected, actual(mesh.mesh->positions.size());
        std::vector<ScreenVertex> screen(actual.size());
        std::vector<std::uint8_t> outcodes(actual.size()), expectedOutcodes(actual.size());
        runVertexStage(mesh, frame.lights, expected);
        computeOutcodes(frame, expected.data(), expected.size(), expectedOutcodes.data());
        // Odd ranges: tails shorter than W.
        const std::size_t n = actual.size(), cuts[] = {0, 3, 20, 21, n - 5, n};
        for (int c = 0; c + 1 < 6; ++c)
            kernels().transformVertices(frame, mesh, cuts[c], cuts[c + 1], actual.data(), screen.data(), outcodes.data());
        for (std::size_t i = 0; i < n; ++i) {
            ASSERT_EQ(int(expectedOutcodes[i]), int(outcodes[i])) << "outcode of vertex " << i;
            const ScreenVertex want = projectVertex(expected[i].clip, frame.viewport);
            ASSERT_EQ(want.x, screen[i].x) << "screen x of vertex " << i;
            ASSERT_EQ(want.y, screen[i].y) << "screen y of vertex " << i;
            const auto same = [](float a, float b) { return std::isnan(a) ? std::isnan(b) : std::memcmp(&a, &b, sizeof a) == 0; };
            ASSERT_TRUE(same(want.z, screen[i].z)) << "screen z of vertex " << i << ": " << want.z << " vs " << screen[i].z;
            ASSERT_TRUE(same(want.invW, screen[i].invW)) << "1/w of vertex " << i;
            ASSERT_EQ(0, std::memcmp(&expected[i].clip, &actual[i].clip, sizeof(glm::vec4))) << "clip of vertex " << i;
            ASSERT_EQ(0, std::memcmp(&expected[i].eyePos, &actual[i].eyePos, sizeof(glm::vec3))) << "eye of " << i;
            ASSERT_EQ(0, std::memcmp(&expected[i].eyeNormal, &actual[i].eyeNormal, sizeof(glm::vec3))) << "normal of " << i;
            if (i < torusVertices) { // the wild ones are lit at overflowing distances
                for (int k = 0; k < 3; ++k) ASSERT_NEAR(expected[i].color[k], actual[i].color[k], 1e-5f) << "colour of " << i;
            }
        }
    }
}

// The vertex stage writes the records of [begin, end) and nothing else:
// a full group stores whole vectors of records (overlapping ones, the last
// in shorter pieces, for ClipVertex) and a tail group copies only its vertices, so the
// records either side of the range, another thread's in the renderer, are
// left as they were. Ranges start and end at and between multiples of W,
// with and without vertex colours.
TEST_P(KernelEquivalence, VertexStageWritesOnlyItsRange)
{
    const RenderOptions o = smallImage(64, 64);
    Scene plain = *makeProceduralScene("torus:500", o.width, o.height), colored = plain;
    phongrast::testing::addRandomColors(colored, 4);
    const std::uint8_t kFill = 0xa5;
    for (const Scene* scene : {&plain, &colored}) {
        FrameContext frame;
        makeFrameContext(*scene, o, frame);
        const MeshFrame& mesh = frame.meshes[0];
        const std::size_t n = mesh.mesh->positions.size();
        ASSERT_GE(n, 64u);
        std::vector<ClipVertex> all(n);
        std::vector<ScreenVertex> allScreen(n);
        std::vector<std::uint8_t> allCodes(n);
        kernels().transformVertices(frame, mesh, 0, n, all.data(), allScreen.data(), allCodes.data());
        for (const auto& [begin, end] : {std::pair<std::size_t, std::size_t>{0, 16}, {16, 48}, {0, 1}, {5, 6}, {3, 20},
                                        {17, 47}, {32, 33}, {48, 63}, {n - 17, n}, {n - 1, n}, {0, n}}) {
            std::vector<ClipVertex> out(n);
            std::vector<ScreenVertex> screen(n);
            std::vector<std::uint8_t> codes(n);
            std::memset(out.data(), kFill, n * sizeof(ClipVertex));
            std::memset(screen.data(), kFill, n * sizeof(ScreenVertex));
            std::memset(codes.data(), kFill, n);
            kernels().transformVertices(frame, mesh, begin, end, out.data(), screen.data(), codes.data());
            for (std::size_t i = 0; i < n; ++i) {
                const bool inside = i >= begin && i < end;
                const auto bytesAre = [&](const void* p, std::size_t size, const void* want) {
                    if (want) return std::memcmp(p, want, size) == 0;
                    const auto* b = static_cast<const std::uint8_t*>(p);
                    return std::all_of(b, b + size, [&](std::uint8_t x) { return x == kFill; });
                };
                ASSERT_TRUE(bytesAre(&out[i], sizeof(ClipVertex), inside ? &all[i] : nullptr))
                    << "ClipVertex " << i << " after [" << begin << ", " << end << ")";
                ASSERT_TRUE(bytesAre(&screen[i], sizeof(ScreenVertex), inside ? &allScreen[i] : nullptr))
                    << "ScreenVertex " << i << " after [" << begin << ", " << end << ")";
                ASSERT_TRUE(bytesAre(&codes[i], 1, inside ? &allCodes[i] : nullptr))
                    << "outcode " << i << " after [" << begin << ", " << end << ")";
            }
        }
    }
}

// Vertex colours (Mesh::colors, kd = ka per vertex): Flat lit with their
// average in set-up's lanes, Gouraud in the vertex stage's, Phong
// interpolated per pixel from the records' vertices, on both paths and in
// every visit order, through clipping (the largest classes) too.
TEST_P(KernelEquivalence, VertexColorsOnRandomSoups)
{
    const RenderOptions o = smallImage(160, 120);
    const struct { float size; int count; } classes[] = {{0.004f, 1200}, {0.03f, 500}, {0.15f, 150}, {0.6f, 30}, {3.0f, 12}};
    unsigned seed = 500;
    for (const auto& c : classes) {
        Scene soup = randomSoup(seed, c.count, c.size, o.width, o.height);
        phongrast::testing::addRandomColors(soup, seed++);
        compareAllShadings(soup, o, "coloured soup size " + std::to_string(c.size));
    }
}

// Coloured and plain meshes in one tile, in every shading: the lighting
// constants prepared for per-pixel colours must not leak into a plain
// mesh's vectors nor the other way round (runs and blended vectors alike);
// five lights, one more than the kernels hold broadcast.
TEST_P(KernelEquivalence, VertexColorsAndPlainMeshesShareTiles)
{
    RenderOptions o = smallImage(150, 90);
    Scene scene = randomSoup(77, 120, 0.35f, o.width, o.height);
    const Mesh soup = scene.meshes[0];
    scene.meshes.clear();
    for (int k = 0; k < 6; ++k) {
        Mesh m;
        m.name = "part " + std::to_string(k);
        m.shading = kShadings[k % 3];
        m.material = soup.material;
        m.material.n = float(4 << (k % 3));
        for (std::size_t t = std::size_t(k); t < soup.triangles.size(); t += 6) {
            const unsigned b = unsigned(m.positions.size());
            for (int v = 0; v < 3; ++v) {
                m.positions.push_back(soup.positions[soup.triangles[t][v]]);
                m.normals.push_back(soup.normals[soup.triangles[t][v]]);
                if (k < 3) m.colors.push_back({0.1f + 0.3f * float(v), 0.9f - 0.2f * float(k), 0.25f * float(v + k)});
            }
            m.triangles.push_back({b, b + 1, b + 2});
        }
        scene.meshes.push_back(m);
    }
    Lighting& l = *scene.lighting;
    l.points.push_back({{0.5f, -1.0f, 0.0f}, {0.4f, 0.5f, 0.2f}, 1.0f, 0.0f, 0.1f, Space::World});
    l.directionals.push_back({glm::normalize(glm::vec3(1, 0.2f, 1)), {0.2f, 0.1f, 0.3f}, Space::World});
    l.points.push_back({{-0.3f, 0.8f, 0.2f}, {0.2f, 0.3f, 0.4f}, 1.0f, 0.3f, 0.0f, Space::World});
    l.points.push_back({{0.0f, 0.0f, 1.0f}, {0.3f, 0.3f, 0.3f}, 1.0f, 0.0f, 0.0f, Space::World});
    for (int tile : {0, 16})
        compareOwnAndAllShadings(scene, o, "coloured and plain meshes, tiles " + std::to_string(tile), tile);
}

TEST_P(KernelEquivalence, VertexColorsThroughTheTiledRenderer)
{
    RenderOptions o = smallImage(200, 120);
    o.isa = GetParam();
    Scene scene = *makeProceduralScene("sphere:10000", o.width, o.height);
    phongrast::testing::addRandomColors(scene, 9);
    for (Shading s : kShadings)
        for (int threads : {1, 3}) {
            o.shading = s;
            o.threads = threads;
            o.raiseThreadLimit = true;
            Framebuffer ref, fast;
            renderReference(scene, o, ref);
            Renderer renderer(o);
            ASSERT_EQ(renderer.isa(), GetParam());
            renderer.render(scene, fast);
            EXPECT_TRUE(sameImage(ref, fast, 1)) << "coloured sphere, " << shadingName(s) << ", " << threads << " threads";
        }
}

// The vertex stage with colours: Gouraud lit with kd = ka = the vertex's
// colour (within 1e-5 of the scalar lighting), Flat and Phong handed the
// colour itself, bit for bit.
TEST_P(KernelEquivalence, VertexStageCarriesVertexColors)
{
    const RenderOptions o = smallImage(64, 64);
    Scene scene = *makeProceduralScene("torus:500", o.width, o.height);
    phongrast::testing::addRandomColors(scene, 4);
    for (Shading s : kShadings) {
        RenderOptions so = o;
        so.shading = s;
        FrameContext frame;
        makeFrameContext(scene, so, frame);
        const MeshFrame& mesh = frame.meshes[0];
        ASSERT_EQ(mesh.mesh->colors.size(), mesh.mesh->positions.size());
        std::vector<ClipVertex> expected, actual(mesh.mesh->positions.size());
        std::vector<ScreenVertex> screen(actual.size());
        std::vector<std::uint8_t> outcodes(actual.size());
        runVertexStage(mesh, frame.lights, expected);
        const std::size_t n = actual.size();
        kernels().transformVertices(frame, mesh, 0, 5, actual.data(), screen.data(), outcodes.data());
        kernels().transformVertices(frame, mesh, 5, n, actual.data(), screen.data(), outcodes.data());
        for (std::size_t i = 0; i < n; ++i) {
            if (s == Shading::Gouraud) {
                const glm::vec3 lit = shadePoint(withVertexColor(mesh.mesh->material, mesh.mesh->colors[i]), frame.lights,
                                                 expected[i].eyePos, expected[i].eyeNormal);
                for (int k = 0; k < 3; ++k) {
                    ASSERT_EQ(lit[k], expected[i].color[k]) << "reference colour of " << i;
                    ASSERT_NEAR(expected[i].color[k], actual[i].color[k], 1e-5f) << "colour of " << i;
                }
            } else {
                ASSERT_EQ(0, std::memcmp(&mesh.mesh->colors[i], &expected[i].color, sizeof(glm::vec3))) << i;
                ASSERT_EQ(0, std::memcmp(&expected[i].color, &actual[i].color, sizeof(glm::vec3))) << i;
            }
        }
    }
}

INSTANTIATE_TEST_SUITE_P(AllIsas, KernelEquivalence, ::testing::Values(Isa::Scalar, Isa::Sse4, Isa::Avx2, Isa::Avx512),
                         [](const ::testing::TestParamInfo<Isa>& i) { return std::string(isaName(i.param)); });

} // namespace

// The tiled, threaded Renderer against the reference, and against itself at
// other thread counts and tile sizes.
#include "framebuffer_compare.h"
#include "random_soup.h"
#include "reference_test_util.h"

#include "phongrast/renderer.h"
#include "phongrast/target.h"
#include "raster/kernel_table.h"
#include "phongrast/procedural.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <sched.h>

#include <algorithm>
#include <cmath>

#include <string>
#include <vector>

using namespace phongrast;
using phongrast::testing::identicalImage;
using phongrast::testing::randomSoup;
using phongrast::testing::sameAsRgba8;
using phongrast::testing::sameImage;

namespace {

const Shading kShadings[] = {Shading::Flat, Shading::Gouraud, Shading::Phong};

Framebuffer renderFast(const Scene& scene, RenderOptions o)
{
    Renderer r(o);
    Framebuffer fb;
    r.render(scene, fb);
    return fb;
}

Framebuffer renderRef(const Scene& scene, const RenderOptions& o) { return phongrast::test::render(scene, o); }

// Appends the quad a, b, c, d as two triangles, (a, b, c) and (a, c, d), or
// wound the other way round when `reversed` (a back face where a, b, c, d run
// counter-clockwise on screen).
void addQuad(Mesh& m, glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d, bool reversed = false)
{
    const auto i = std::uint32_t(m.positions.size());
    m.positions.insert(m.positions.end(), {a, b, c, d});
    if (reversed) m.triangles.insert(m.triangles.end(), {{i, i + 2, i + 1}, {i, i + 3, i + 2}});
    else m.triangles.insert(m.triangles.end(), {{i, i + 1, i + 2}, {i, i + 2, i + 3}});
}

// More threads than this machine's CPUs run as real threads (the opt-in
// raises oneTBB's process-wide limit while the Renderer lives), so that the
// work is really split and interleaved that many ways.
RenderOptions options(int w, int h, Shading s, int threads)
{
    RenderOptions o = phongrast::test::smallOptions(w, h, s);
    o.threads = threads;
    o.raiseThreadLimit = true;
    return o;
}

// The eye-space point at eye depth z that a camera at the origin looking
// down -z with a 45-degree vertical field of view projects to pixel
// coordinates (px, py) of a w x h image (y down).
glm::vec3 atPixel(int w, int h, float px, float py, float z)
{
    const float t = std::tan(glm::radians(45.0f) * 0.5f), aspect = float(w) / float(h);
    const float ndcX = px / float(w) * 2.0f - 1.0f, ndcY = 1.0f - py / float(h) * 2.0f;
    return glm::vec3(ndcX * t * aspect * z, ndcY * t * z, -z);
}

} // namespace

TEST(TiledRenderer, MatchesTheReferenceOnProceduralScenes)
{
    for (const char* name : {"sphere:3000", "torus:3000", "quads:8"})
        for (Shading s : kShadings) {
            const RenderOptions o = options(256, 160, s, 2);
            const Scene scene = *makeProceduralScene(name, o.width, o.height);
            EXPECT_TRUE(sameImage(renderRef(scene, o), renderFast(scene, o), 1)) << name << " shading " << int(s);
        }
}

TEST(TiledRenderer, MatchesTheReferenceOnRandomSoups)
{
    for (float size : {0.004f, 0.05f, 0.4f, 2.5f})
        for (Shading s : kShadings) {
            const RenderOptions o = options(240, 176, s, 2);
            const Scene scene = randomSoup(unsigned(size * 1000), size > 1 ? 12 : 300, size, o.width, o.height);
            EXPECT_TRUE(sameImage(renderRef(scene, o), renderFast(scene, o), 1)) << "size " << size << " shading " << int(s);
        }
}

TEST(TiledRenderer, ImageDoesNotDependOnThreadCount)
{
    for (Shading s : kShadings) {
        const Scene sphere = *makeProceduralScene("sphere:20000", 320, 200);
        const Scene soup = randomSoup(7, 400, 0.2f, 320, 200);
        for (const Scene* scene : {&sphere, &soup}) {
            const Framebuffer one = renderFast(*scene, options(320, 200, s, 1));
            for (int threads : {2, 3, 4, 7, 16})
                EXPECT_TRUE(identicalImage(one, renderFast(*scene, options(320, 200, s, threads))))
                    << threads << " threads, shading " << int(s);
        }
    }
}

// Meshes with vertex colours (kd = ka per vertex): the reference's image at
// every thread count, and the same bytes at each.
TEST(TiledRenderer, VertexColorsMatchTheReferenceAtEveryThreadCount)
{
    Scene sphere = *makeProceduralScene("sphere:20000", 320, 200);
    Scene soup = randomSoup(8, 400, 0.2f, 320, 200);
    phongrast::testing::addRandomColors(sphere, 1);
    phongrast::testing::addRandomColors(soup, 2);
    for (Shading s : kShadings)
        for (const Scene* scene : {&sphere, &soup}) {
            const Framebuffer one = renderFast(*scene, options(320, 200, s, 1));
            EXPECT_TRUE(sameImage(renderRef(*scene, options(320, 200, s, 1)), one, 1)) << "shading " << int(s);
            for (int threads : {2, 4, 7})
                EXPECT_TRUE(identicalImage(one, renderFast(*scene, options(320, 200, s, threads))))
                    << threads << " threads, shading " << int(s);
        }
}

TEST(TiledRenderer, ImageDoesNotDependOnTileSize)
{
    const Scene scene = randomSoup(11, 300, 0.3f, 200, 120);
    RenderOptions o = options(200, 120, Shading::Phong, 2);
    const Framebuffer reference = renderRef(scene, o);
    for (auto [tw, th] : {std::pair{8, 8}, {16, 64}, {64, 64}, {128, 32}, {1024, 1024}}) {
        o.tileWidth = tw;
        o.tileHeight = th;
        EXPECT_TRUE(sameImage(reference, renderFast(scene, o), 1)) << tw << "x" << th;
    }
}

TEST(TiledRenderer, OddImageSizes)
{
    for (auto [w, h] : {std::pair{1, 1}, {4097, 3}, {3, 700}, {65, 65}, {63, 129}}) {
        const RenderOptions o = options(w, h, Shading::Phong, 3);
        const Scene scene = *makeProceduralScene("sphere:500", w, h);
        EXPECT_TRUE(sameImage(renderRef(scene, o), renderFast(scene, o), 1)) << w << "x" << h;
    }
    // The widest image: boxes reach x = 16383, the limit of the records'
    // 16-bit boxes.
    const RenderOptions o = options(kMaxImageSide, 4, Shading::Gouraud, 3);
    const double w = kMaxImageSide;
    const Scene quads = phongrast::test::screenScene(
        {phongrast::test::screenMesh({{0, 0}, {w, 0}, {w, 4}, {0, 4}, {w - 3.3, 0.2}}, {{0, 1, 2}, {0, 2, 3}, {4, 1, 2}},
                                     kMaxImageSide, 4)});
    const Framebuffer ref = renderRef(quads, o), fast = renderFast(quads, o);
    EXPECT_NE(ref.triangleId[ref.index(kMaxImageSide - 1, 2)], 0u) << "the quads reach the last column";
    EXPECT_TRUE(sameImage(ref, fast, 1));
}

TEST(TiledRenderer, TrianglesOnTileBoundariesAndSpanningManyTiles)
{
    // A quad whose edges fall exactly on tile boundaries (64-pixel tiles),
    // plus large triangles crossing every tile.
    const int w = 256, h = 192;
    Scene scene;
    Mesh quad;
    // Orthographic-like placement: camera at z = 1 looking at z = 0 with fovy
    // chosen so that NDC maps exactly; easier: build in eye space with w = 1.
    const float t = std::tan(glm::radians(45.0f) * 0.5f), aspect = float(w) / float(h);
    auto at = [&](float px, float py) {
        const float ndcX = px / float(w) * 2.0f - 1.0f, ndcY = 1.0f - py / float(h) * 2.0f;
        return glm::vec3(ndcX * t * aspect, ndcY * t, -1.0f);
    };
    quad.positions = {at(64, 64), at(192, 64), at(192, 128), at(64, 128), at(0, 0), at(256, 10), at(10, 192)};
    quad.normals.assign(quad.positions.size(), glm::vec3(0, 0, 1));
    quad.triangles = {{0, 3, 2}, {0, 2, 1}, {4, 6, 5}};
    scene.meshes.push_back(quad);
    scene.camera = Camera{{0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 45.0f, 0.5f, 4.0f};
    for (Shading s : kShadings) {
        const RenderOptions o = options(w, h, s, 2);
        EXPECT_TRUE(sameImage(renderRef(scene, o), renderFast(scene, o), 1)) << int(s);
    }
}

// Each batch bins over the tiles its own triangles touch (TriangleBatch's
// box), not the grid, and a small mesh's batch is lent little room past its
// triangles: many small meshes, each a few tiles wide at most and many across
// tile edges, some overlapping others and some clipped by the near plane,
// draw the reference's image at every tile size.
TEST(TiledRenderer, ManySmallMeshesBinOverTheirOwnTiles)
{
    const int w = 200, h = 136;
    Scene scene;
    const float t = std::tan(glm::radians(45.0f) * 0.5f), aspect = float(w) / float(h);
    auto at = [&](float px, float py, float z) {
        const float ndcX = px / float(w) * 2.0f - 1.0f, ndcY = 1.0f - py / float(h) * 2.0f;
        return glm::vec3(ndcX * t * aspect * -z, ndcY * t * -z, z);
    };
    std::uint32_t seed = 7;
    const auto next = [&](float lo, float hi) {
        seed = seed * 1664525u + 1013904223u;
        return lo + (hi - lo) * float(seed >> 8) / float(1u << 24);
    };
    for (int i = 0; i < 300; ++i) {
        Mesh m;
        const float x = next(-10, float(w) + 10), y = next(-10, float(h) + 10), z = next(-3.5f, -1.0f);
        const float size = i % 10 == 0 ? next(20, 70) : next(1, 12);
        m.positions = {at(x, y, z), at(x + size, y + next(-3, 3), z + 0.1f), at(x + next(-3, 3), y + size, z - 0.1f)};
        m.triangles = {{0, 1, 2}, {0, 2, 1}}; // both faces: one is a back face
        if (i % 25 == 0) {
            // Across the near plane (0.5): the clipper may cut each triangle
            // into up to 7 records, more room than the 11 records a batch of
            // two triangles is lent, so its batch spills.
            m.positions[1] = glm::vec3(m.positions[0].x + 0.3f, m.positions[0].y, -0.2f);
            m.positions[2] = glm::vec3(m.positions[0].x, m.positions[0].y + 0.3f, -0.3f);
        }
        m.material.kd = glm::vec3(next(0, 1), next(0, 1), next(0, 1));
        scene.meshes.push_back(m);
    }
    scene.camera = Camera{{0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 45.0f, 0.5f, 4.0f};
    {
        Renderer r(options(w, h, Shading::Phong, 1));
        Framebuffer fb;
        FrameStats stats;
        r.render(scene, fb, &stats);
        EXPECT_GE(stats.trianglesClipped, 20u); // the near plane cuts the 12 meshes' 24 triangles
    }
    for (Shading s : kShadings)
        for (int tile : {8, 16, 64}) {
            RenderOptions o = options(w, h, s, 3);
            o.tileWidth = tile, o.tileHeight = tile == 16 ? 24 : tile;
            const Framebuffer fast = renderFast(scene, o);
            EXPECT_TRUE(sameImage(renderRef(scene, o), fast, 1)) << int(s) << ", tile " << tile;
            // The frame is not empty: over half the meshes show (178 of 300).
            std::vector<std::uint32_t> ids(fast.objectId.begin(), fast.objectId.end());
            std::sort(ids.begin(), ids.end());
            EXPECT_GT(std::unique(ids.begin(), ids.end()) - ids.begin(), 150) << int(s) << ", tile " << tile;
        }
}

// A tile walks only the batches with triangles in it (TileBatchIndex), in
// submission order: a big mesh of several batches lies under small meshes
// submitted before and after it, in its very plane, so that every pixel they
// share is a depth tie that the first submitted must win; each small mesh is
// two triangles far apart, whose batch's box spans tiles where it has no
// triangle.
TEST(TiledRenderer, TilesWalkTheBatchesTheyHoldInSubmissionOrder)
{
    const int w = 160, h = 96;
    const float z = -2.0f, t = std::tan(glm::radians(45.0f) * 0.5f), aspect = float(w) / float(h);
    auto at = [&](float px, float py) {
        const float ndcX = px / float(w) * 2.0f - 1.0f, ndcY = 1.0f - py / float(h) * 2.0f;
        return glm::vec3(ndcX * t * aspect * -z, ndcY * t * -z, z);
    };
    const auto tri = [&](Mesh& m, float x, float y, float size) {
        const auto b = std::uint32_t(m.positions.size());
        m.positions.insert(m.positions.end(), {at(x, y), at(x, y + size), at(x + size, y)}); // counter-clockwise
        m.triangles.push_back({b, b + 1, b + 2});
    };
    const auto small = [&](int i) {
        Mesh m;
        m.name = "small " + std::to_string(i);
        const float x = float((i * 37) % (w - 12)), y = float((i * 23) % (h - 12));
        tri(m, x, y, 10.0f);
        tri(m, float(w - 12) - x, float(h - 12) - y, 10.0f); // the far corner of the image
        m.material.kd = glm::vec3(0.1f * float(i % 10), 0.9f, 0.3f);
        return m;
    };
    Mesh big; // 2 x 40 x 60 = 4800 triangles: three batches
    big.name = "big";
    for (int j = 0; j < 40; ++j)
        for (int i = 0; i < 60; ++i) {
            const float x = float(i) * float(w) / 60.0f, y = float(j) * float(h) / 40.0f;
            const float dx = float(w) / 60.0f, dy = float(h) / 40.0f;
            const auto b = std::uint32_t(big.positions.size());
            big.positions.insert(big.positions.end(), {at(x, y), at(x, y + dy), at(x + dx, y + dy), at(x + dx, y)});
            big.triangles.push_back({b, b + 1, b + 2});
            big.triangles.push_back({b, b + 2, b + 3});
        }
    big.material.kd = glm::vec3(0.8f, 0.2f, 0.2f);
    Scene scene;
    for (int i = 0; i < 40; ++i) scene.meshes.push_back(small(i));
    scene.meshes.push_back(big);
    for (int i = 40; i < 80; ++i) scene.meshes.push_back(small(i));
    scene.camera = Camera{{0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 45.0f, 0.5f, 4.0f};
    for (Shading s : kShadings)
        for (int tile : {16, 64})
            for (int threads : {1, 3}) {
                RenderOptions o = options(w, h, s, threads);
                o.tileWidth = o.tileHeight = tile;
                const Framebuffer fast = renderFast(scene, o);
                const std::string what = std::to_string(int(s)) + ", tile " + std::to_string(tile) + ", " +
                                         std::to_string(threads) + " threads";
                EXPECT_TRUE(sameImage(renderRef(scene, o), fast, 1)) << what;
                // Both kinds of tie are there: small meshes' pixels won from
                // the big mesh (those before it) and lost to it (those after).
                std::vector<bool> shown(scene.meshes.size() + 1, false);
                for (std::uint32_t id : fast.objectId) shown[id] = true;
                EXPECT_TRUE(shown[1] && shown[41]) << what;      // the first small mesh; the big one
                EXPECT_FALSE(std::any_of(shown.begin() + 42, shown.end(), [](bool b) { return b; })) << what;
            }
}

TEST(TiledRenderer, EmptyAndFullyCulledScenes)
{
    const RenderOptions o = options(96, 64, Shading::Phong, 2);
    Scene empty;
    empty.background = {0.1f, 0.2f, 0.3f};
    const Framebuffer fb = renderFast(empty, o);
    EXPECT_TRUE(identicalImage(renderRef(empty, o), fb));
    EXPECT_FLOAT_EQ(fb.color[0], 0.1f);
    EXPECT_EQ(fb.triangleId[0], 0u);

    Scene culled = *makeProceduralScene("sphere:800", 96, 64);
    RenderOptions front = o;
    front.cull = Cull::Front;
    RenderOptions back = o;
    back.cull = Cull::Back;
    // Back-face culling of a closed sphere keeps the visible half exactly;
    // front-face culling shows its inside, as the reference draws it.
    EXPECT_TRUE(sameImage(renderRef(culled, o), renderFast(culled, back), 1));
    const Framebuffer inside = renderFast(culled, front);
    EXPECT_TRUE(sameImage(renderRef(culled, front), inside, 1));
    EXPECT_FALSE(sameImage(renderRef(culled, o), inside, 1));
    // Moving the sphere behind the camera culls everything.
    culled.camera = Camera{{0, 0, 3}, {0, 0, 4}, {0, 1, 0}, 45.0f, 0.1f, 10.0f};
    FrameStats stats;
    Renderer r(o);
    Framebuffer out;
    r.render(culled, out, &stats);
    EXPECT_EQ(stats.trianglesCulled, stats.trianglesIn);
    for (std::uint32_t id : out.triangleId) ASSERT_EQ(id, 0u);
}

// Finite but enormous coordinates under the quick-look lights: a vertex at
// 1e30 sets the light 1e30 away, where its distance overflows float. Both
// renderers must agree (the reference once lit such scenes NaN, black).
TEST(TiledRenderer, EnormousSceneUnderQuickLookLightsMatchesTheReference)
{
    Mesh m;
    m.positions = {{-1, -1, 0}, {1, -1, 0}, {0, 1, 0}, {1e30f, 1e30f, 0}, {0.5f, -1, 0}};
    m.normals.assign(m.positions.size(), glm::normalize(glm::vec3(0.3f, 0.2f, 1.0f)));
    m.triangles = {{0, 1, 2}, {4, 3, 2}};
    Scene scene;
    scene.meshes.push_back(m);
    scene.camera = Camera{{0, 0, 3}, {0, 0, 0}, {0, 1, 0}, 45.0f, 0.1f, 10.0f}; // no lights: quick-look's
    for (Shading s : kShadings) {
        const RenderOptions o = options(120, 90, s, 2);
        const Framebuffer fast = renderFast(scene, o), ref = renderRef(scene, o);
        for (const float c : ref.color) ASSERT_TRUE(std::isfinite(c)) << "reference, shading " << int(s);
        for (const float c : fast.color) ASSERT_TRUE(std::isfinite(c)) << "renderer, shading " << int(s);
        EXPECT_TRUE(sameImage(ref, fast, 1)) << "shading " << int(s);
        EXPECT_GT(*std::max_element(ref.color.begin(), ref.color.end()), 0.1f) << "lit, not black";
    }
}

// A batch is lent storage for about one record per triangle; clipping that
// splits every triangle in two must move its records elsewhere mid-set-up
// and lose none. Each sliver here has one vertex behind the near plane.
TEST(TiledRenderer, ClippingThatOutgrowsABatchsStorageLosesNoTriangle)
{
    Mesh m;
    constexpr int kSlivers = 5000; // more than two batches
    for (int i = 0; i < kSlivers; ++i) {
        const float x = -1.0f + 2.0f * float(i) / kSlivers;
        const std::uint32_t v = std::uint32_t(m.positions.size());
        m.positions.push_back({x, -1.0f, 1.5f});
        m.positions.push_back({x + 1.5f / kSlivers, -1.0f, 1.5f});
        m.positions.push_back({x, 1.0f, 3.5f}); // behind the eye at z = 3
        m.triangles.push_back({v, v + 1, v + 2});
    }
    m.normals.assign(m.positions.size(), glm::vec3(0.0f, 0.0f, 1.0f));
    Scene scene;
    scene.meshes.push_back(m);
    scene.camera = Camera{{0, 0, 3}, {0, 0, 0}, {0, 1, 0}, 60.0f, 0.1f, 10.0f};
    for (Shading s : kShadings) {
        const Framebuffer ref = renderRef(scene, options(160, 120, s, 1));
        for (int threads : {1, 3}) {
            Renderer r(options(160, 120, s, threads));
            Framebuffer fast;
            FrameStats stats;
            for (int frame = 0; frame < 2; ++frame) { // the second frame reuses the storage
                r.render(scene, fast, &stats);
                EXPECT_TRUE(sameImage(ref, fast, 1)) << "shading " << int(s) << ", threads " << threads << ", frame " << frame;
            }
            EXPECT_EQ(stats.trianglesClipped, std::uint64_t(kSlivers));
            EXPECT_GE(stats.trianglesRasterized, std::uint64_t(2 * kSlivers - 10)) << "each sliver became a quad";
        }
    }
}

// A mesh without normals gets averaged ones, derived once and kept across
// frames: edits of its geometry or crease angle must still show, and so must
// changes of what is copied each frame (here the material).
TEST(TiledRenderer, DerivedNormalsFollowEditsOfTheMesh)
{
    Scene scene = *makeProceduralScene("torus:400", 160, 120);
    scene.meshes[0].normals.clear();
    const RenderOptions o = options(160, 120, Shading::Phong, 2);
    Renderer renderer(o);
    const auto draw = [&] {
        Framebuffer fb;
        renderer.render(scene, fb);
        return fb;
    };
    const Framebuffer first = draw();
    EXPECT_TRUE(identicalImage(first, draw()));
    EXPECT_TRUE(sameImage(renderRef(scene, o), first, 1));

    for (glm::vec3& p : scene.meshes[0].positions) p.y += 0.3f * p.x * p.x; // bend it, in place
    const Framebuffer bent = draw();
    EXPECT_FALSE(identicalImage(first, bent));
    EXPECT_TRUE(identicalImage(renderFast(scene, o), bent)); // as a fresh renderer draws it

    scene.meshes[0].creaseDegrees = 5.0f;
    EXPECT_TRUE(identicalImage(renderFast(scene, o), draw()));
    scene.meshes[0].material.kd = {0.2f, 0.8f, 0.3f};
    EXPECT_TRUE(identicalImage(renderFast(scene, o), draw()));
}

// quads:16 front to back: once the nearest quad has won a whole tile, the
// farther ones are skipped there by the tile's depth bound, and the image is
// still the reference's. Back to front (as BENCH_SCENES.md draws it) the
// tiles' bins are drawn last to first, so the same holds.
TEST(TiledRenderer, TileDepthBoundSkipsHiddenTrianglesOnly)
{
    Scene backToFront = *makeProceduralScene("quads:16", 256, 192);
    Scene frontToBack = backToFront;
    std::vector<glm::uvec3>& triangles = frontToBack.meshes[0].triangles;
    for (std::size_t q = 0; q < triangles.size() / 2; q += 2) { // reverse quad order, keep each quad's pair
        std::swap(triangles[q], triangles[triangles.size() - 2 - q]);
        std::swap(triangles[q + 1], triangles[triangles.size() - 1 - q]);
    }
    for (Shading s : kShadings) {
        for (const Scene* scene : {&backToFront, &frontToBack}) {
            // 32x32 tiles: about 16 of the 8x6 lie inside one triangle of the
            // nearest quad (off its diagonal, away from the image border).
            RenderOptions o = options(256, 192, s, 2);
            o.tileWidth = o.tileHeight = 32;
            Renderer renderer(o);
            Framebuffer fb;
            FrameStats stats;
            renderer.render(*scene, fb, &stats);
            EXPECT_TRUE(sameImage(renderRef(*scene, o), fb, 1)) << "shading " << int(s);
            o.threads = 1;
            EXPECT_TRUE(identicalImage(fb, renderFast(*scene, o)));
            // Each such tile skips a triangle of each of the 15 farther
            // quads: drawn front to back as submitted, or back to front, its
            // bin then drawn last to first (kernel_table.h).
            EXPECT_GE(stats.hiddenByTileDepth, 10u * 15u) << "shading " << int(s);
        }
    }
}

// A dense mesh: no one triangle covers a tile, so the bound comes from the
// tile's planes once every pixel has a triangle (checked every few hundred
// triangles). The sphere's far side, drawn after the near side has filled a
// tile, is then skipped; the image must not change. A copy of the sphere a
// hair nearer (window depth about 1e-6 less), drawn after it, must still win:
// a bound even slightly below the stored depths would skip it.
TEST(TiledRenderer, TileDepthBoundOfADenseMeshSkipsItsFarSide)
{
    Scene scene = *makeProceduralScene("sphere:100000", 256, 192);
    scene.meshes.push_back(scene.meshes[0]);
    scene.meshes[1].model = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.0f, 2.5e-6f)); // towards the eye
    for (Shading s : kShadings) {
        RenderOptions o = options(256, 192, s, 3);
        o.tileWidth = o.tileHeight = 32; // about 20 of the 8x6 tiles lie inside the sphere's outline
        Renderer renderer(o);
        Framebuffer fb;
        FrameStats stats;
        renderer.render(scene, fb, &stats);
        EXPECT_TRUE(sameImage(renderRef(scene, o), fb, 1)) << "shading " << int(s);
        o.threads = 1;
        EXPECT_TRUE(identicalImage(fb, renderFast(scene, o))) << "shading " << int(s);
        EXPECT_GT(stats.hiddenByTileDepth, stats.trianglesBinned / 20) << "shading " << int(s) << ": "
            << stats.hiddenByTileDepth << " of " << stats.trianglesBinned;
        std::size_t nearer = 0;
        for (const std::uint32_t object : fb.objectId) nearer += object == 2;
        EXPECT_GT(nearer, fb.objectId.size() / 4) << "the nearer copy wins most of the sphere's pixels";
    }
}

// The bound's margin: after a full-screen layer at eye depth 2, one drawn a
// hair nearer (window depth about 6e-5 less) must still win every pixel, and
// one a hair farther may be skipped but never shown.
TEST(TiledRenderer, TileDepthBoundKeepsAHairNearerLayer)
{
    Mesh m;
    for (const float z : {-2.0f, -1.9999f, -2.0001f}) addQuad(m, {-5, -5, z}, {5, -5, z}, {5, 5, z}, {-5, 5, z});
    m.normals.assign(m.positions.size(), glm::vec3(0.0f, 0.0f, 1.0f));
    Scene scene;
    scene.meshes.push_back(m);
    scene.camera = Camera{{0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 60.0f, 1.0f, 3.0f};
    RenderOptions o = options(128, 96, Shading::Phong, 2);
    o.tileWidth = o.tileHeight = 32;
    Renderer renderer(o);
    Framebuffer fb;
    FrameStats stats;
    renderer.render(scene, fb, &stats);
    EXPECT_TRUE(sameImage(renderRef(scene, o), fb, 1));
    for (const std::uint32_t id : fb.triangleId) ASSERT_TRUE(id == 3 || id == 4) << "the nearer layer (triangles 2, 3) wins";
    EXPECT_GT(stats.hiddenByTileDepth, 0u); // the farther layer, behind the bound in the tiles one triangle won
}

class TiledRendererIsa : public ::testing::TestWithParam<Isa> {};

TEST_P(TiledRendererIsa, MatchesTheReference)
{
    const Isa isa = GetParam();
    if (!isaSupported(isa)) GTEST_SKIP() << isaName(isa) << " is not supported by this CPU";
    for (Shading s : kShadings) {
        RenderOptions o = options(200, 150, s, 2);
        o.isa = isa;
        const Scene soup = randomSoup(3, 200, 0.15f, o.width, o.height);
        const Scene torus = *makeProceduralScene("torus:2000", o.width, o.height);
        Renderer r(o);
        EXPECT_EQ(r.isa(), isa);
        for (const Scene* scene : {&soup, &torus}) {
            Framebuffer fb;
            r.render(*scene, fb);
            EXPECT_TRUE(sameImage(renderRef(*scene, o), fb, 1)) << isaName(isa) << " shading " << int(s);
        }
    }
}

// Every kernel works relative to its triangle's box, never to the tile: the
// image is the same bytes at any tile size, so the size the Renderer chooses
// per frame (RenderOptions 0x0) changes no pixel. A sphere of triangles of
// some 25 pixels, for which the choice moves from 64x64 (the first frame,
// with nothing measured) to 128x128, and a soup of triangles from a pixel to
// hundreds, its back faces grouped (BackFaceGroup, whose box is two tiles).
TEST_P(TiledRendererIsa, ImageIsTheSameBytesAtEveryTileSize)
{
    const Isa isa = GetParam();
    if (!isaSupported(isa)) GTEST_SKIP() << isaName(isa) << " is not supported by this CPU";
    const int w = 480, h = 320;
    Scene sphere = *makeProceduralScene("sphere:5000", w, h);
    phongrast::testing::addRandomColors(sphere, 3);
    const Scene soup = randomSoup(12, 600, 0.25f, w, h);
    for (Shading s : kShadings)
        for (const Scene* scene : {static_cast<const Scene*>(&sphere), &soup}) {
            const std::string what = std::string(isaName(isa)) + ", shading " + std::to_string(int(s)) +
                                     (scene == &sphere ? ", sphere" : ", soup");
            RenderOptions o = options(w, h, s, 1);
            o.isa = isa;
            o.tileWidth = o.tileHeight = 64;
            const Framebuffer at64 = renderFast(*scene, o);
            EXPECT_TRUE(sameImage(renderRef(*scene, o), at64, 1)) << what;
            for (auto [tw, th] : {std::pair{8, 8}, {16, 40}, {128, 128}, {128, 32}, {512, 512}}) {
                o.tileWidth = tw, o.tileHeight = th;
                EXPECT_TRUE(identicalImage(at64, renderFast(*scene, o))) << what << ", tiles " << tw << "x" << th;
            }
            o.tileWidth = o.tileHeight = 0;
            Renderer renderer(o);
            for (int frame = 0; frame < 2; ++frame) {
                Framebuffer fb;
                FrameStats stats;
                renderer.render(*scene, fb, &stats);
                EXPECT_TRUE(identicalImage(at64, fb)) << what << ", chosen tiles, frame " << frame;
                if (scene == &sphere) {
                    EXPECT_EQ(stats.tileWidth, frame == 0 ? 64 : 128) << what << ", frame " << frame;
                }
                EXPECT_EQ(stats.tileHeight, stats.tileWidth) << what;
            }
        }
}

// The choice weighs the pixels of the tiles a frame touched within the
// image: a small image drawn in one huge tile is too few tiles for 128x128
// (it would count as 64 large tiles by the tile's own area).
TEST(TiledRenderer, ChosenTileSizeWeighsOnlyTheImagesPixels)
{
    const Scene scene = *makeProceduralScene("sphere:2000", 200, 120);
    RenderOptions o = options(200, 120, Shading::Gouraud, 1);
    o.tileWidth = o.tileHeight = 1024;
    Renderer renderer(o);
    Framebuffer fb;
    FrameStats stats;
    renderer.render(scene, fb, &stats);
    EXPECT_EQ(stats.tileWidth, 1024);
    o.tileWidth = o.tileHeight = 0;
    renderer.setOptions(o); // the same size: the frame before still counts
    renderer.render(scene, fb, &stats);
    EXPECT_EQ(stats.tileWidth, 64) << "1.5 large tiles of pixels, fewer than 4 for the one worker";
}

// Pixels per triangle scale with the image's area: a new image size starts
// again from 64x64, whatever the frames before at the old size chose.
TEST(TiledRenderer, ChosenTileSizeStartsAgainAtANewImageSize)
{
    const Scene scene = *makeProceduralScene("sphere:5000", 480, 320);
    RenderOptions o = options(480, 320, Shading::Gouraud, 1);
    Renderer renderer(o);
    Framebuffer fb;
    FrameStats stats;
    for (int frame = 0; frame < 2; ++frame) renderer.render(scene, fb, &stats);
    EXPECT_EQ(stats.tileWidth, 128);
    o.width = 488;
    renderer.setOptions(o);
    renderer.render(scene, fb, &stats);
    EXPECT_EQ(stats.tileWidth, 64) << "the first frame at 488x320";
    renderer.render(scene, fb, &stats);
    EXPECT_EQ(stats.tileWidth, 128) << "the second";
}

// Tiny triangles (spans up to 4 x 4 pixels: the kernels' window path) at
// every offset around tile corners and the image's right and bottom edges,
// where the window is pulled back inside the tile, and in tiles narrower or
// shorter than the window (the image is 131 x 67: its last tiles are 3
// pixels wide or tall). Two layers at the same eye depth (equal window
// depths: the first drawn keeps the pixel) and a nearer third, in front of
// two far layers.
TEST_P(TiledRendererIsa, TinyTrianglesAroundTileEdgesMatchTheReference)
{
    const Isa isa = GetParam();
    if (!isaSupported(isa)) GTEST_SKIP() << isaName(isa) << " is not supported by this CPU";
    const int w = 131, h = 67;
    const auto at = [&](float px, float py, float z) { return atPixel(w, h, px, py, z); };
    Mesh tiny;
    const auto add = [&](glm::vec3 a, glm::vec3 b, glm::vec3 c) {
        const auto first = std::uint32_t(tiny.positions.size());
        tiny.positions.insert(tiny.positions.end(), {a, b, c});
        tiny.triangles.push_back({first, first + 1, first + 2});
    };
    // Two far full-screen layers first: enough lit area for Phong's tiles to
    // take the deferred path, so that the visibility pass's window is drawn
    // (Flat and Gouraud tiles stay forward, and draw the forward window).
    for (const float z : {3.0f, 2.5f}) {
        add(at(-1, -1, z), at(float(w) + 1, -1, z), at(-1, float(h) + 1, z));
        add(at(float(w) + 1, -1, z), at(float(w) + 1, float(h) + 1, z), at(-1, float(h) + 1, z));
    }
    std::vector<int> xs, ys;
    for (int x = 0; x < 3; ++x) xs.push_back(x);
    for (int x = 58; x < 70; ++x) xs.push_back(x);
    for (int x = 124; x < 131; ++x) xs.push_back(x);
    for (int y = 0; y < 2; ++y) ys.push_back(y);
    for (int y = 58; y < 67; ++y) ys.push_back(y);
    for (const float z : {1.0f, 1.0f, 0.9f})
        for (int y : ys)
            for (int x : xs) {
                const float fx = float(x) + 0.2f * float((x * 7 + y) % 5), fy = float(y) + 0.15f * float((x + 3 * y) % 6);
                const float size = 1.0f + float((x + y) % 4) * 0.9f; // 1 to 3.7 pixels
                if (z < 1.0f && (x + y) % 3 != 0) continue;             // the nearer layer is sparse
                add(at(fx, fy, z), at(fx + size, fy + 0.4f, z), at(fx + 0.3f, fy + size, z));
            }
    tiny.normals.assign(tiny.positions.size(), glm::vec3(0.3f, 0.2f, 0.93f));
    Scene scene;
    scene.meshes.push_back(tiny);
    scene.camera = Camera{{0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 45.0f, 0.5f, 4.0f};
    for (Shading s : kShadings) {
        for (int threads : {1, 3}) {
            RenderOptions o = options(w, h, s, threads);
            o.isa = isa;
            EXPECT_TRUE(sameImage(renderRef(scene, o), renderFast(scene, o), 1))
                << isaName(isa) << " shading " << int(s) << ", " << threads << " threads";
        }
    }
}

// Tiles draw their front faces first and their back faces after, with the
// depth test that compares slots on a tie (SlotOrder::Any): a back face
// submitted earlier must still keep a pixel it ties with a front face.
// Overlapping quads of both windings, at equal eye depths: first all at one
// depth (the front faces drawn in submission order), then nearer every two
// pairs (later in front: the front faces drawn last to first, where two
// front faces at one depth must also keep the earlier's pixels).
TEST_P(TiledRendererIsa, BackFacesKeepTheirTiesWithLaterFrontFaces)
{
    const Isa isa = GetParam();
    if (!isaSupported(isa)) GTEST_SKIP() << isaName(isa) << " is not supported by this CPU";
    const int w = 120, h = 80;
    const auto at = [&](float px, float py, float z) { return atPixel(w, h, px, py, z); };
    for (const bool nearing : {false, true}) {
        Mesh m;
        for (int k = 0; k < 8; ++k) {
            const float z = nearing ? 2.0f - 0.25f * float(k / 4) : 1.5f;
            const float x0 = 3.0f + 11.0f * float(k), y0 = 2.0f + 6.0f * float(k % 4), side = 40.0f;
            // at() is y-down: these corners run clockwise on screen, so the
            // even quads, wound as given, are back faces (first of each pair).
            addQuad(m, at(x0, y0, z), at(x0 + side, y0, z), at(x0 + side, y0 + side, z), at(x0, y0 + side, z),
                    k % 2 != 0);
        }
        m.normals.assign(m.positions.size(), glm::vec3(0.2f, 0.1f, 0.97f));
        Scene scene;
        scene.meshes.push_back(m);
        scene.camera = Camera{{0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 45.0f, 0.5f, 4.0f};
        for (Shading s : kShadings)
            for (int tile : {16, 64}) {
                RenderOptions o = options(w, h, s, 2);
                o.isa = isa;
                o.tileWidth = o.tileHeight = tile;
                const Framebuffer ref = renderRef(scene, o);
                ASSERT_GT(std::count(ref.triangleId.begin(), ref.triangleId.end(), 1u), 0) << "a back face is drawn";
                EXPECT_TRUE(sameImage(ref, renderFast(scene, o), 1))
                    << isaName(isa) << (nearing ? ", nearing" : ", one depth") << ", shading " << int(s) << ", tiles "
                    << tile;
            }
    }
}

// The same on the near plane, where depths clamp to 0 and the tile's bound
// becomes 0 once the later front quad covers it: the earlier back face ties
// there and must not be skipped by the bound (a skip needs a nearest depth
// beyond the bound, not at it, when the order is not the submitted one).
TEST_P(TiledRendererIsa, BackFacesTieOnTheNearPlane)
{
    const Isa isa = GetParam();
    if (!isaSupported(isa)) GTEST_SKIP() << isaName(isa) << " is not supported by this CPU";
    const int w = 64, h = 48;
    const float near = 0.5f, t = std::tan(glm::radians(45.0f) * 0.5f), aspect = float(w) / float(h);
    const auto quad = [&](float grow, bool backFace) {
        Mesh m;
        const float x = t * aspect * near * grow, y = t * near * grow;
        addQuad(m, {-x, -y, -near}, {x, -y, -near}, {x, y, -near}, {-x, y, -near}, backFace);
        m.normals.assign(4, glm::vec3(0.0f, 0.0f, 1.0f));
        return m;
    };
    // The same back face as a grid of quads 2.3 pixels a side, so that
    // set-up makes groups of them (BackFaceGroup): a group's bound is then 0
    // too, and must not be skipped at the front face's bound of 0 either.
    const auto grid = [&] {
        Mesh m;
        const auto at = [&](float px, float py) { return atPixel(w, h, px, py, near); };
        for (int j = 0; j < 12; ++j)
            for (int i = 0; i < 17; ++i) {
                const float x = 10.3f + 2.3f * float(i), y = 9.7f + 2.3f * float(j);
                // at() is y-down: these corners run clockwise on screen, a back face as given.
                addQuad(m, at(x, y), at(x + 2.3f, y), at(x + 2.3f, y + 2.3f), at(x, y + 2.3f));
            }
        m.normals.assign(m.positions.size(), glm::vec3(0.0f, 0.0f, 1.0f));
        return m;
    };
    for (const bool grouped : {false, true}) {
        Scene scene;
        scene.meshes.push_back(grouped ? grid() : quad(0.7f, true)); // back faces, first: they keep the pixels the two share
        scene.meshes.push_back(quad(1.2f, false));                  // a front face over the whole image
        scene.camera = Camera{{0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 45.0f, near, 4.0f};
        for (Shading s : kShadings) {
            RenderOptions o = options(w, h, s, 2);
            o.isa = isa;
            o.tileWidth = o.tileHeight = grouped ? 32 : 16; // 32: room for a group's 16 triangles at AVX-512
            const Framebuffer ref = renderRef(scene, o);
            ASSERT_EQ(std::count(ref.depth.begin(), ref.depth.end(), 0.0f), w * h);
            ASSERT_GT(std::count(ref.objectId.begin(), ref.objectId.end(), 1u), w * h / 4) << "the back faces keep their ties";
            EXPECT_TRUE(sameImage(ref, renderFast(scene, o), 1))
                << isaName(isa) << (grouped ? ", a grid" : ", one quad") << ", shading " << int(s);
        }
    }
}

// Where no tile is covered whole (a dense sphere's silhouette leaves empty
// pixels in every tile it touches), the tiles get no depth bound; their 8 x 8
// blocks inside the outline do, once the front faces are drawn, and the far
// side's triangles behind them are skipped. A copy a hair nearer (window
// depth about 1.3e-6 less) and inside out, so that its near side is back
// faces, drawn after the block bounds are taken, must still win: a block
// bound even slightly below the stored depths would skip it.
TEST_P(TiledRendererIsa, BlockBoundsSkipTheFarSideInsideASilhouette)
{
    const Isa isa = GetParam();
    if (!isaSupported(isa)) GTEST_SKIP() << isaName(isa) << " is not supported by this CPU";
    Scene scene = *makeProceduralScene("sphere:40000", 256, 192);
    // Seen from 9 radii: about 50 pixels across in the middle of the image, so
    // that each 64 x 64 tile it touches holds part of its outline.
    scene.camera = Camera{{0, 0, 9}, {0, 0, 0}, {0, 1, 0}, 45.0f, 1.0f, 20.0f};
    scene.meshes.push_back(scene.meshes[0]);
    scene.meshes[1].model = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.0f, 1e-4f)) * scene.meshes[0].model;
    for (glm::uvec3& t : scene.meshes[1].triangles) std::swap(t.y, t.z);
    // A back face behind the sphere, across its outline: visible where it
    // sticks out, hidden inside. A block bound that left out a block's empty
    // pixels would skip it in the blocks the outline crosses.
    Mesh behind;
    addQuad(behind, {0.9f, -0.3f, -2.0f}, {1.5f, -0.3f, -2.0f}, {1.5f, 0.3f, -2.0f}, {0.9f, 0.3f, -2.0f}, true);
    behind.normals.assign(4, glm::vec3(0.0f, 0.0f, 1.0f));
    scene.meshes.push_back(behind);
    for (Shading s : kShadings) {
        RenderOptions o = options(256, 192, s, 2);
        o.isa = isa;
        const Framebuffer ref = renderRef(scene, o);
        std::size_t covered = 0;
        for (const std::uint32_t object : ref.objectId) covered += object == 1 || object == 2;
        ASSERT_GT(covered, 1500u) << "the sphere is drawn";
        ASSERT_GT(std::count(ref.objectId.begin(), ref.objectId.end(), 3u), 20) << "the back face is seen";
        for (int ty = 0; ty < 3; ++ty)
            for (int tx = 0; tx < 4; ++tx) {
                bool empty = false;
                for (int y = 64 * ty; y < 64 * ty + 64; ++y)
                    for (int x = 64 * tx; x < 64 * tx + 64; ++x)
                        empty = empty || ref.objectId[std::size_t(y) * 256 + std::size_t(x)] == 0;
                ASSERT_TRUE(empty) << "tile " << tx << ", " << ty << " is covered whole";
            }
        Renderer renderer(o);
        Framebuffer fb;
        FrameStats stats;
        renderer.render(scene, fb, &stats);
        EXPECT_TRUE(sameImage(ref, fb, 1)) << isaName(isa) << ", shading " << int(s);
        o.threads = 1;
        EXPECT_TRUE(identicalImage(fb, renderFast(scene, o))) << isaName(isa) << ", shading " << int(s);
        // The first copy's far side is about a quarter of the pairs, most of
        // them inside the outline (a group of back faces, BackFaceGroup,
        // counts once in both counts).
        EXPECT_GT(stats.hiddenByTileDepth, stats.trianglesBinned / 16)
            << isaName(isa) << ", shading " << int(s) << ": " << stats.hiddenByTileDepth << " of " << stats.trianglesBinned;
        std::size_t nearer = 0;
        for (const std::uint32_t object : fb.objectId) nearer += object == 2;
        EXPECT_GT(nearer, covered * 3 / 4) << "the nearer copy wins most of the sphere's pixels";
    }
}

// Back faces that set-up leaves to the tiles in groups (BackFaceGroup, one
// per step of the kernels' lanes): a dense grid of back-facing quads first,
// then the same grid front-facing (the same vertices, so the same depths:
// every pixel a tie, which the earlier back face must win), then the grid
// again facing away and a little farther (hidden: skipped by the depth
// bounds), and a back-facing grid beside the others that nothing hides. At
// tiles of 16 (groups reaching up to three a side), 24 (not a power of two: binning
// reads the groups' boxes) and 64, at one and three threads. The lone grid
// has vertex colours.
TEST_P(TiledRendererIsa, GroupedBackFacesKeepTheirTiesAndShowWhereNothingHidesThem)
{
    const Isa isa = GetParam();
    if (!isaSupported(isa)) GTEST_SKIP() << isaName(isa) << " is not supported by this CPU";
    const int w = 160, h = 96;
    const auto at = [&](float px, float py, float z) { return atPixel(w, h, px, py, z); };
    // A grid of quads 2.3 pixels a side from pixel (x0, y0), columns x rows,
    // back faces unless `front` (at() is y-down: these corners run clockwise
    // on screen, so a quad wound as given faces away).
    const auto grid = [&](float x0, float y0, int columns, int rows, float z, bool front) {
        Mesh m;
        for (int j = 0; j < rows; ++j)
            for (int i = 0; i < columns; ++i) {
                const float x = x0 + 2.3f * float(i), y = y0 + 2.3f * float(j);
                addQuad(m, at(x, y, z), at(x + 2.3f, y, z), at(x + 2.3f, y + 2.3f, z), at(x, y + 2.3f, z), front);
            }
        m.normals.assign(m.positions.size(), glm::vec3(0.2f, 0.1f, 0.97f));
        return m;
    };
    Scene scene;
    scene.meshes.push_back(grid(5.1f, 4.3f, 40, 30, 1.5f, false));
    scene.meshes.push_back(grid(5.1f, 4.3f, 40, 30, 1.5f, true));
    scene.meshes.push_back(grid(5.1f, 4.3f, 40, 30, 1.6f, false));
    scene.meshes.push_back(grid(101.7f, 30.2f, 24, 24, 1.2f, false));
    // Vertex colours on the lone grid: flat shading lights its groups' triangles with them.
    for (const glm::vec3& p : scene.meshes[3].positions)
        scene.meshes[3].colors.push_back({0.5f + 0.5f * std::sin(9.0f * p.x), 0.6f, 0.5f + 0.5f * std::cos(7.0f * p.y)});
    scene.camera = Camera{{0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 45.0f, 0.5f, 4.0f};
    for (Shading s : kShadings)
        for (int tile : {16, 24, 64}) {
            RenderOptions o = options(w, h, s, 3);
            o.isa = isa;
            o.tileWidth = o.tileHeight = tile;
            const Framebuffer ref = renderRef(scene, o);
            ASSERT_GT(std::count(ref.objectId.begin(), ref.objectId.end(), 1u), 5000) << "the ties' back faces win";
            ASSERT_EQ(std::count(ref.objectId.begin(), ref.objectId.end(), 2u), 0) << "the front faces lose every tie";
            ASSERT_EQ(std::count(ref.objectId.begin(), ref.objectId.end(), 3u), 0) << "the farther grid is hidden";
            ASSERT_GT(std::count(ref.objectId.begin(), ref.objectId.end(), 4u), 2000) << "the lone grid is seen";
            Renderer renderer(o);
            Framebuffer fb;
            FrameStats stats;
            renderer.render(scene, fb, &stats);
            EXPECT_TRUE(sameImage(ref, fb, 1)) << isaName(isa) << ", shading " << int(s) << ", tiles " << tile;
            // Into 8-bit pixels too, where flat tiles store them in the
            // forward pass (TileBuffers::pixels8), the groups' triangles
            // among them.
            std::vector<std::uint32_t> pixels(std::size_t(w) * std::size_t(h));
            renderer.render(scene, colorTarget(pixels.data(), w, h));
            EXPECT_TRUE(sameAsRgba8(fb, pixels)) << isaName(isa) << ", shading " << int(s) << ", tiles " << tile;
            o.threads = 1;
            EXPECT_TRUE(identicalImage(fb, renderFast(scene, o)))
                << isaName(isa) << ", shading " << int(s) << ", tiles " << tile;
            // The farther grid is skipped, whether as groups or one by one.
            EXPECT_GT(stats.hiddenByTileDepth, 0u) << isaName(isa) << ", shading " << int(s) << ", tiles " << tile;
        }
}

INSTANTIATE_TEST_SUITE_P(AllIsas, TiledRendererIsa, ::testing::Values(Isa::Scalar, Isa::Sse4, Isa::Avx2, Isa::Avx512),
                         [](const ::testing::TestParamInfo<Isa>& info) { return std::string(isaName(info.param)); });

TEST(TiledRenderer, DefaultThreadCountFollowsTheAffinityMask)
{
    cpu_set_t saved;
    ASSERT_EQ(sched_getaffinity(0, sizeof saved, &saved), 0);
    const int all = availableCpus();
    EXPECT_GE(all, 1);
    EXPECT_LE(all, CPU_COUNT(&saved));
    // Pin this thread to one CPU: the default becomes one worker.
    int first = 0;
    while (!CPU_ISSET(first, &saved)) ++first;
    cpu_set_t one;
    CPU_ZERO(&one);
    CPU_SET(first, &one);
    ASSERT_EQ(sched_setaffinity(0, sizeof one, &one), 0);
    EXPECT_EQ(availableCpus(), 1);
    EXPECT_EQ(Renderer(RenderOptions{}).threads(), 1);
    ASSERT_EQ(sched_setaffinity(0, sizeof saved, &saved), 0);
    EXPECT_EQ(Renderer(RenderOptions{}).threads(), all);
}

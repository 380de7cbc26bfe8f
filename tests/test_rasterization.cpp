// Rasterization rules of the reference renderer (geometry/triangle_setup.h):
// pixel centres, the top-left rule, tilings that cover every pixel exactly
// once, sub-pixel and degenerate triangles, triangles behind the eye, culling
// and huge coordinates.
//
// Coverage is counted per triangle: test::coverageCounts renders every
// triangle alone and sums the masks, so a pixel covered twice shows as 2 even
// where the depth test would have hidden the second cover.
#include "geometry/triangle_setup.h"
#include "phongrast/error.h"
#include "random_soup.h"
#include "frame/single_tile_driver.h"
#include "reference_test_util.h"

#include "phongrast/renderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace phongrast;
using test::coverageCounts;

namespace {

constexpr double kPi = 3.14159265358979323846;

// The coordinate a pixel position snaps to (nearest 1/256 pixel).
double snapped(double pixels) { return std::nearbyint(pixels * 256.0) / 256.0; }

struct Grid {
    std::vector<glm::dvec2> points;
    std::vector<glm::uvec3> triangles;
};

// nx x ny cells from `origin`, two triangles per cell, the diagonal and the
// winding alternating from cell to cell. Interior vertices move by up to
// `jitter` (a fraction of the cell, < 1/4 keeps every cell convex); with
// integerJitter they move by whole pixels, so vertices placed at pixel
// centres stay there and edges of many slopes run through pixel centres.
Grid makeGrid(glm::dvec2 origin, glm::dvec2 cell, int nx, int ny, double jitter, bool integerJitter, unsigned seed)
{
    Grid g;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int j = 0; j <= ny; ++j)
        for (int i = 0; i <= nx; ++i) {
            glm::dvec2 p = origin + glm::dvec2(i * cell.x, j * cell.y);
            if (i > 0 && j > 0 && i < nx && j < ny && jitter > 0) {
                glm::dvec2 d(u(rng) * jitter * cell.x, u(rng) * jitter * cell.y);
                if (integerJitter) d = glm::round(d);
                p += d;
            }
            g.points.push_back(p);
        }
    const auto v = [nx](int i, int j) { return unsigned(j * (nx + 1) + i); };
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            const unsigned a = v(i, j), b = v(i + 1, j), c = v(i + 1, j + 1), d = v(i, j + 1);
            const bool flipDiagonal = (i + j) % 2 == 1, flipWinding = (i + 2 * j) % 3 == 0;
            glm::uvec3 t0 = flipDiagonal ? glm::uvec3(a, b, d) : glm::uvec3(a, b, c);
            glm::uvec3 t1 = flipDiagonal ? glm::uvec3(b, c, d) : glm::uvec3(a, c, d);
            if (flipWinding) std::swap(t0.y, t0.z), std::swap(t1.x, t1.y);
            g.triangles.push_back(t0);
            g.triangles.push_back(t1);
        }
    return g;
}

// 1 for pixels whose centre lies in the axis-aligned rectangle [x0, x1) x
// [y0, y1) of snapped coordinates: the top-left rule applied to its outline
// (left and top edges in, right and bottom edges out).
std::vector<int> rectangleCoverage(glm::dvec2 lo, glm::dvec2 hi, int w, int h)
{
    std::vector<int> want(std::size_t(w) * std::size_t(h), 0);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const double cx = x + 0.5, cy = y + 0.5;
            want[std::size_t(y) * std::size_t(w) + std::size_t(x)] =
                cx >= snapped(lo.x) && cx < snapped(hi.x) && cy >= snapped(lo.y) && cy < snapped(hi.y);
        }
    return want;
}

std::vector<int> countsOf(const std::vector<glm::dvec2>& points, const std::vector<glm::uvec3>& triangles, int w, int h,
                          Cull cull = Cull::None)
{
    return coverageCounts(test::screenScene({test::screenMesh(points, triangles, w, h)}),
                          test::smallOptions(w, h, std::nullopt, cull));
}

// Signed distance (pixels) of p from the directed line a -> b; > 0 on the left in y-down.
double sideOf(glm::dvec2 a, glm::dvec2 b, glm::dvec2 p)
{
    const glm::dvec2 d = b - a;
    return (d.x * (p.y - a.y) - d.y * (p.x - a.x)) / glm::length(d);
}

} // namespace

// --- Tilings: every pixel exactly once -------------------------------------

struct GridCase {
    const char* name;
    glm::dvec2 origin, cell;
    int nx, ny;
    double jitter;
    bool integerJitter;
};

void PrintTo(const GridCase& c, std::ostream* os) { *os << c.name; }

class GridTiling : public ::testing::TestWithParam<GridCase> {};

TEST_P(GridTiling, CoversEveryPixelOfTheRectangleExactlyOnce)
{
    const GridCase& c = GetParam();
    constexpr int w = 64, h = 56;
    const Grid g = makeGrid(c.origin, c.cell, c.nx, c.ny, c.jitter, c.integerJitter, 7u);
    const std::vector<int> got = countsOf(g.points, g.triangles, w, h);
    const glm::dvec2 hi = c.origin + glm::dvec2(c.nx * c.cell.x, c.ny * c.cell.y);
    const std::vector<int> want = rectangleCoverage(c.origin, hi, w, h);
    EXPECT_EQ(got, want) << test::differences(got, want, w) << "\n" << test::countMap(got, w, h);
}

INSTANTIATE_TEST_SUITE_P(
    Rasterization, GridTiling,
    ::testing::Values(
        // Vertices on pixel centres: every edge runs through pixel centres.
        GridCase{"centres", {4.5, 3.5}, {7.0, 6.0}, 7, 8, 0.0, false},
        // Vertices on pixel corners.
        GridCase{"corners", {4.0, 3.0}, {8.0, 6.0}, 7, 8, 0.0, false},
        // Vertices on pixel centres, interior ones moved by whole pixels: edges
        // of many slopes through many centres.
        GridCase{"centres-jittered", {2.5, 1.5}, {8.0, 8.0}, 7, 6, 0.24, true},
        // Sub-pixel offsets on the 1/256 grid.
        GridCase{"subpixel", {3.0 + 37.0 / 256, 2.0 + 200.0 / 256}, {7.25, 6.75}, 8, 7, 0.0, false},
        // Arbitrary offsets (snapped by the renderer) and random jitter.
        GridCase{"arbitrary-jittered", {3.3, 5.7}, {6.61, 7.13}, 8, 6, 0.2, false}),
    [](const ::testing::TestParamInfo<GridCase>& info) {
        std::string s = info.param.name;
        for (char& ch : s)
            if (ch == '-') ch = '_';
        return s;
    });

// A fan of `spokes` triangles around centre c with rim points at `radius`,
// the first spoke at angle a0 (radians).
static void makeFan(glm::dvec2 c, double radius, int spokes, double a0, std::vector<glm::dvec2>& points,
                    std::vector<glm::uvec3>& triangles)
{
    points = {c};
    triangles.clear();
    for (int k = 0; k < spokes; ++k) {
        const double a = a0 + 2.0 * kPi * k / spokes;
        points.push_back(c + radius * glm::dvec2(std::cos(a), std::sin(a)));
        triangles.push_back({0u, unsigned(1 + k), unsigned(1 + (k + 1) % spokes)});
    }
}

// A fan around a centre point, rotated in steps from 0 to 90 degrees (as the
// conformance suites do). With the rim far outside the image the fan covers
// the whole image: each pixel exactly once.
TEST(Rasterization, RotatedFanCoversTheImageExactlyOnce)
{
    constexpr int w = 40, h = 36, spokes = 12;
    const glm::dvec2 centres[] = {{20.5, 18.5}, {20.0 + 37.0 / 256, 17.3}};
    for (const glm::dvec2 c : centres)
        for (int step = 0; step <= 16; ++step) {
            std::vector<glm::dvec2> points;
            std::vector<glm::uvec3> triangles;
            makeFan(c, 300.0, spokes, 90.0 * step / 16.0 * kPi / 180.0, points, triangles);
            const std::vector<int> got = countsOf(points, triangles, w, h);
            const std::vector<int> want(got.size(), 1);
            ASSERT_EQ(got, want) << "centre " << c.x << "," << c.y << " rotated " << 90.0 * step / 16.0
                                 << " degrees: " << test::differences(got, want, w) << "\n"
                                 << test::countMap(got, w, h);
        }
}

// The same fan small enough to lie inside the image: no pixel twice, every
// centre inside the polygon covered, none outside.
TEST(Rasterization, RotatedSmallFanHasNoHoleAndNoOverlap)
{
    constexpr int w = 40, h = 40, spokes = 9;
    const glm::dvec2 c(19.5 + 11.0 / 256, 20.5);
    for (int step = 0; step <= 16; ++step) {
        std::vector<glm::dvec2> points;
        std::vector<glm::uvec3> triangles;
        makeFan(c, 15.3, spokes, 90.0 * step / 16.0 * kPi / 180.0, points, triangles);
        const std::vector<int> got = countsOf(points, triangles, w, h);
        int checked = 0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const int n = got[std::size_t(y) * w + std::size_t(x)];
                ASSERT_LE(n, 1) << "pixel " << x << "," << y << " at step " << step;
                // Distance from the rim polygon (snapped), > 0 inside (the rim runs
                // clockwise on screen, y down).
                double inside = 1e9;
                for (int k = 0; k < spokes; ++k) {
                    const glm::dvec2 a(snapped(points[1 + k].x), snapped(points[1 + k].y));
                    const glm::dvec2 b(snapped(points[1 + (k + 1) % spokes].x), snapped(points[1 + (k + 1) % spokes].y));
                    inside = std::min(inside, sideOf(a, b, {x + 0.5, y + 0.5}));
                }
                if (std::abs(inside) < 1e-3) continue; // on the outline: the rule decides
                ++checked;
                ASSERT_EQ(n, inside > 0 ? 1 : 0) << "pixel " << x << "," << y << " at step " << step;
            }
        EXPECT_GT(checked, w * h - 10);
    }
}

// --- The top-left rule ------------------------------------------------------

TEST(Rasterization, TopEdgeIncludesItsCentresBottomEdgeDoesNot)
{
    constexpr int w = 40, h = 40;
    for (const bool clockwise : {false, true}) {
        SCOPED_TRACE(clockwise ? "clockwise" : "counter-clockwise");
        const auto tri = [clockwise](unsigned a, unsigned b, unsigned c) {
            return clockwise ? glm::uvec3(a, c, b) : glm::uvec3(a, b, c);
        };
        // Flat top at y = 10.5 through the centres of row 10.
        const std::vector<int> top = countsOf({{10.0, 10.5}, {30.0, 10.5}, {20.0, 30.0}}, {tri(0, 1, 2)}, w, h);
        for (int x = 0; x < w; ++x) EXPECT_EQ(top[10 * w + x], x >= 10 && x <= 29 ? 1 : 0) << "row 10, x " << x;
        for (int x = 0; x < w; ++x) EXPECT_EQ(top[9 * w + x], 0) << "row 9, x " << x;
        // Flat bottom at y = 30.5 through the centres of row 30.
        const std::vector<int> bottom = countsOf({{20.0, 10.0}, {30.0, 30.5}, {10.0, 30.5}}, {tri(0, 1, 2)}, w, h);
        for (int x = 0; x < w; ++x) EXPECT_EQ(bottom[30 * w + x], 0) << "row 30, x " << x;
        int row29 = 0;
        for (int x = 0; x < w; ++x) row29 += bottom[29 * w + x];
        EXPECT_GE(row29, 18);
    }
}

TEST(Rasterization, LeftEdgeIncludesItsCentresRightEdgeDoesNot)
{
    constexpr int w = 40, h = 40;
    // Vertical left edge at x = 10.5 (column 10 centres), apex to the right.
    const std::vector<int> left = countsOf({{10.5, 5.0}, {10.5, 35.0}, {30.0, 20.0}}, {{0u, 1u, 2u}}, w, h);
    for (int y = 0; y < h; ++y) EXPECT_EQ(left[y * w + 10], y >= 5 && y <= 34 ? 1 : 0) << "column 10, y " << y;
    for (int y = 0; y < h; ++y) EXPECT_EQ(left[y * w + 9], 0) << "column 9, y " << y;
    // Vertical right edge at x = 30.5 (column 30 centres), apex to the left.
    const std::vector<int> right = countsOf({{30.5, 5.0}, {10.0, 20.0}, {30.5, 35.0}}, {{0u, 1u, 2u}}, w, h);
    for (int y = 0; y < h; ++y) EXPECT_EQ(right[y * w + 30], 0) << "column 30, y " << y;
    EXPECT_EQ(right[20 * w + 29], 1);
}

TEST(Rasterization, CentreOnASharedEdgeBelongsToExactlyOneTriangle)
{
    constexpr int w = 32, h = 32;
    // A quad split along its diagonal through pixel centres (5.5, 5.5) ...
    // (25.5, 25.5), and along the other diagonal; both windings.
    const std::vector<glm::dvec2> quad = {{5.5, 5.5}, {25.5, 5.5}, {25.5, 25.5}, {5.5, 25.5}};
    const std::vector<std::vector<glm::uvec3>> splits = {
        {{0, 1, 2}, {0, 2, 3}}, {{0, 2, 1}, {0, 3, 2}}, {{0, 1, 3}, {1, 2, 3}}, {{1, 0, 3}, {1, 3, 2}}};
    const std::vector<int> want = rectangleCoverage({5.5, 5.5}, {25.5, 25.5}, w, h);
    for (const auto& split : splits) {
        const std::vector<int> got = countsOf(quad, split, w, h);
        EXPECT_EQ(got, want) << test::differences(got, want, w);
        // The two triangles alone: the diagonal's centres go to exactly one.
        const std::vector<int> first = countsOf(quad, {split[0]}, w, h), second = countsOf(quad, {split[1]}, w, h);
        for (int i = 6; i < 25; ++i) {
            const int x = split[0] == glm::uvec3(0, 1, 2) || split[0] == glm::uvec3(0, 2, 1) ? i : 30 - i;
            const std::size_t p = std::size_t(i) * w + std::size_t(x);
            if (want[p] == 0) continue;
            EXPECT_EQ(first[p] + second[p], 1) << "diagonal pixel " << x << "," << i;
        }
    }
}

// --- Sub-pixel, degenerate, behind the eye ---------------------------------

TEST(Rasterization, SubPixelTrianglesTileWithoutHolesOrOverlaps)
{
    constexpr int w = 16, h = 16;
    // 0.37 x 0.41 pixel cells, jittered: many triangles per pixel, most of
    // them covering no centre at all.
    const Grid g = makeGrid({3.1, 4.2}, {0.37, 0.41}, 24, 20, 0.2, false, 11u);
    const Scene scene = test::screenScene({test::screenMesh(g.points, g.triangles, w, h)});
    FrameStats stats;
    const Framebuffer fb = test::render(scene, test::smallOptions(w, h), &stats);
    const std::vector<int> got = test::coverageMask(fb);
    const glm::dvec2 hi = glm::dvec2(3.1, 4.2) + glm::dvec2(24 * 0.37, 20 * 0.41);
    const std::vector<int> want = rectangleCoverage({3.1, 4.2}, hi, w, h);
    EXPECT_EQ(got, want) << test::differences(got, want, w) << "\n" << test::countMap(got, w, h);
    // Each covered pixel passed the edge test of exactly one triangle.
    std::uint64_t covered = 0;
    for (int c : got) covered += std::uint64_t(c);
    EXPECT_EQ(stats.pixelsCovered, covered);
    EXPECT_GT(stats.trianglesCulled, stats.trianglesIn / 2); // most cover no centre
}

TEST(Rasterization, TinyTriangleCoversTheCentreItContainsOrNothing)
{
    constexpr int w = 16, h = 16;
    // Around the centre (7.5, 9.5) of pixel (7, 9).
    std::vector<int> got = countsOf({{7.4, 9.4}, {7.7, 9.45}, {7.5, 9.7}}, {{0u, 1u, 2u}}, w, h);
    std::vector<int> want(got.size(), 0);
    want[9 * w + 7] = 1;
    EXPECT_EQ(got, want) << test::differences(got, want, w);
    // Beside it: no centre inside, nothing drawn.
    got = countsOf({{7.6, 9.6}, {7.9, 9.65}, {7.7, 9.9}}, {{0u, 1u, 2u}}, w, h);
    EXPECT_EQ(got, std::vector<int>(got.size(), 0));
}

TEST(Rasterization, DegenerateTrianglesDrawNothing)
{
    constexpr int w = 32, h = 32;
    const std::vector<glm::dvec2> points = {
        {2.5, 2.5}, {10.5, 2.5}, {20.5, 2.5}, // collinear along the centres of row 2
        {3.0, 5.0}, {13.0, 15.0}, {23.0, 25.0}, // collinear diagonal
        {8.0, 20.0}, {8.0, 20.0},             // two vertices at one position
        {12.0, 12.0}, {12.0 + 0.1 / 256, 12.0}, {12.0, 12.0 + 0.1 / 256}, // snaps to one point
    };
    const std::vector<glm::uvec3> triangles = {
        {0, 1, 2}, {2, 1, 0}, {3, 4, 5}, {6, 7, 4}, {4, 4, 5}, {1, 1, 1}, {8, 9, 10}};
    const Scene scene = test::screenScene({test::screenMesh(points, triangles, w, h)});
    for (const Shading shading : {Shading::Flat, Shading::Gouraud, Shading::Phong}) {
        FrameStats stats;
        const Framebuffer fb = test::render(scene, test::smallOptions(w, h, shading), &stats);
        EXPECT_EQ(test::coverageMask(fb), std::vector<int>(std::size_t(w) * h, 0));
        EXPECT_EQ(stats.pixelsCovered, 0u);
        EXPECT_EQ(stats.trianglesIn, triangles.size());
        EXPECT_EQ(stats.trianglesCulled, triangles.size());
        EXPECT_EQ(stats.trianglesRasterized, 0u);
    }
}

TEST(Rasterization, NothingBehindTheEyeIsDrawn)
{
    constexpr int w = 32, h = 32;
    // Entirely behind the eye (z > 0): naive projection would put it upside
    // down on the screen.
    Mesh behind = test::screenMesh({}, {}, w, h);
    behind.positions = {{-1.0f, -1.0f, 2.0f}, {1.0f, -1.0f, 2.0f}, {0.0f, 1.0f, 2.0f}};
    behind.normals.assign(3, glm::vec3(0.0f, 0.0f, 1.0f));
    behind.triangles = {{0, 1, 2}};
    FrameStats stats;
    Framebuffer fb = test::render(test::screenScene({behind}), test::smallOptions(w, h), &stats);
    EXPECT_EQ(test::coverageMask(fb), std::vector<int>(std::size_t(w) * h, 0));
    EXPECT_EQ(stats.trianglesCulled, 1u);

    // In the eye plane (w = 0 at every vertex) and through the eye point: a
    // plane seen edge-on, nothing to draw and no division by zero.
    for (const float z : {0.0f, 1e-30f, -1e-30f}) {
        Mesh edgeOn = behind;
        edgeOn.positions = {{-1.0f, -1.0f, z}, {1.0f, -1.0f, z}, {0.0f, 1.0f, z}};
        fb = test::render(test::screenScene({edgeOn}), test::smallOptions(w, h, Shading::Phong));
        EXPECT_EQ(test::coverageMask(fb), std::vector<int>(std::size_t(w) * h, 0)) << "z = " << z;
    }
    Mesh throughEye = behind;
    throughEye.positions = {{0.0f, 0.0f, 0.0f}, {1.0f, -1.0f, -2.0f}, {-1.0f, -1.0f, -2.0f}};
    fb = test::render(test::screenScene({throughEye}), test::smallOptions(w, h, Shading::Phong));
    EXPECT_EQ(test::coverageMask(fb), std::vector<int>(std::size_t(w) * h, 0));
    for (const float c : fb.color) ASSERT_FALSE(std::isnan(c));
}

TEST(Rasterization, BackAndFrontFaceCulling)
{
    constexpr int w = 32, h = 32;
    // Counter-clockwise seen from the camera (y up in the scene, so clockwise
    // in y-down pixels): front-facing.
    const std::vector<glm::dvec2> points = {{4.0, 28.0}, {28.0, 28.0}, {16.0, 4.0}};
    const std::vector<glm::uvec3> front = {{0, 1, 2}}, back = {{0, 2, 1}};
    const auto area = [](const std::vector<int>& c) {
        int n = 0;
        for (int v : c) n += v;
        return n;
    };
    const int full = area(countsOf(points, front, w, h));
    EXPECT_GT(full, 200);
    EXPECT_EQ(area(countsOf(points, back, w, h)), full); // default: no culling
    EXPECT_EQ(area(countsOf(points, front, w, h, Cull::Back)), full);
    EXPECT_EQ(area(countsOf(points, back, w, h, Cull::Back)), 0);
    EXPECT_EQ(area(countsOf(points, front, w, h, Cull::Front)), 0);
    EXPECT_EQ(area(countsOf(points, back, w, h, Cull::Front)), full);
}

// --- Huge coordinates -------------------------------------------------------

// A triangle far larger than the guard band that contains the whole view:
// clipped down to the band, it must still cover every pixel, with no NaN
// anywhere (lighting included).
TEST(Rasterization, HugeCoordinatesStillCoverTheView)
{
    constexpr int w = 48, h = 32;
    for (const float s : {1e6f, 1e12f, 1e20f, 1e30f, 1e38f}) {
        SCOPED_TRACE("scale " + std::to_string(s));
        Mesh m = test::screenMesh({}, {}, w, h);
        m.positions = {{-s, -s, -2.0f}, {s, -s, -2.0f}, {0.0f, s, -2.0f}};
        m.normals.assign(3, glm::vec3(0.0f, 0.0f, 1.0f));
        m.triangles = {{0, 1, 2}};
        m.material = Material{};
        Scene scene = test::screenScene({m});
        scene.lighting = Lighting{};
        scene.lighting->ambient = glm::vec3(0.2f);
        scene.lighting->points.push_back({{0.0f, 1.0f, 0.0f}, glm::vec3(1.0f), 1.0f, 0.1f, 0.01f, Space::Eye});
        scene.lighting->directionals.push_back({{0.0f, 0.0f, 1.0f}, glm::vec3(0.5f), Space::Eye});
        for (const Shading shading : {Shading::Flat, Shading::Gouraud, Shading::Phong}) {
            const Framebuffer fb = test::render(scene, test::smallOptions(w, h, shading));
            for (const float c : fb.color) ASSERT_TRUE(std::isfinite(c)) << "shading " << int(shading);
            for (const float d : fb.depth) ASSERT_TRUE(d >= 0.0f && d <= 1.0f);
            const std::vector<int> got = test::coverageMask(fb);
            EXPECT_EQ(got, std::vector<int>(got.size(), 1)) << test::countMap(got, w, h);
            // The plane z = -2 faces the camera: every pixel at one depth.
            const float d0 = fb.depth[0];
            for (const float d : fb.depth) ASSERT_NEAR(d, d0, 1e-6f);
            EXPECT_NEAR(d0, test::windowDepth(2.0, 0.5, 10.0), 1e-6);
        }
    }
}

TEST(Rasterization, NonFiniteCoordinatesAreAnError)
{
    for (const float bad : {INFINITY, -INFINITY, NAN}) {
        Mesh m = test::screenMesh({{1, 1}, {10, 1}, {1, 10}}, {{0, 1, 2}}, 16, 16);
        m.positions[1].y = bad;
        EXPECT_THROW(test::render(test::screenScene({m}), test::smallOptions(16, 16)), Error);
    }
}

// The set-up record keeps two edges' steps and derives the third's
// (triangle_setup.h): every edge must still be the definition,
// E_i(p) = stepX_i (p.x - x_a) + stepY_i (p.y - y_a) with (stepX_i, stepY_i)
// = (-(y_b - y_a), x_b - x_a) for the edge from vertex a = i + 1 to b = i + 2
// of the interior-positive order, at the box origin's pixel centre.
TEST(Rasterization, SetUpEdgesFollowTheirDefinition)
{
    std::mt19937 rng(7);
    std::uniform_int_distribution<std::int32_t> coordinate(-40 * 256, 300 * 256);
    const Viewport viewport{256, 256, Cull::None, Interpolation::Perspective};
    ClipVertex vertex[3] = {};
    const ClipVertex* pointers[3] = {&vertex[0], &vertex[1], &vertex[2]};
    int checked = 0;
    for (int n = 0; n < 2000; ++n) {
        ScreenVertex screen[3];
        for (ScreenVertex& s : screen) s = {coordinate(rng), coordinate(rng), 0.5f, 1.0f};
        RasterTriangle t;
        if (!setupTriangle(pointers, screen, viewport, true, t)) continue;
        ++checked;
        const auto corner = [&](int i) { return screen[t.vertex[i] - vertex]; };
        const std::int64_t originX = std::int64_t(t.minX) * 256 + 128, originY = std::int64_t(t.minY) * 256 + 128;
        std::int64_t area2 = 0;
        for (int i = 0; i < 3; ++i) {
            const ScreenVertex a = corner((i + 1) % 3), b = corner((i + 2) % 3);
            EXPECT_EQ(stepX(t, i), -(b.y - a.y)) << "triangle " << n << ", edge " << i;
            EXPECT_EQ(stepY(t, i), b.x - a.x) << "triangle " << n << ", edge " << i;
            const std::int64_t e = std::int64_t(-(b.y - a.y)) * (originX - a.x) + std::int64_t(b.x - a.x) * (originY - a.y);
            EXPECT_EQ(edgeAt(t, i, 0, 0) - t.bias[i], e) << "triangle " << n << ", edge " << i;
            area2 += e;
        }
        EXPECT_EQ(doubleArea(t), area2) << "triangle " << n;
        EXPECT_GT(area2, 0) << "triangle " << n << ": the interior is positive";
    }
    EXPECT_GT(checked, 500);
}

// nearestDepth and depthLowerBound bound from below the depth every path
// computes (depthAt) at every pixel centre of the box they cover: the tiles
// skip a triangle on them without reading it. Random soups of every size
// class, so planes of every slope and sign, at and beyond the near and far
// planes (clamped), on sub-boxes too.
TEST(DepthLowerBound, BelowEveryDepthOfItsBox)
{
    const RenderOptions o = test::smallOptions(160, 120, Shading::Phong);
    const KernelTable& scalar = kernelTable(Isa::Scalar);
    int checked = 0;
    for (const float size : {0.004f, 0.05f, 0.4f, 3.0f}) {
        const Scene soup = phongrast::testing::randomSoup(unsigned(size * 1000) + 5, 300, size, o.width, o.height);
        SingleTileFrame f;
        prepareSingleTile(soup, o, scalar, f);
        for (const RasterTriangle& t : f.triangles) {
            const float nearest = nearestDepth(t);
            // An inner sub-box: its bound may be higher, and must still hold.
            const int w = t.maxX - t.minX, h = t.maxY - t.minY;
            const int sx0 = w / 3, sy0 = h / 4, sx1 = w - w / 5, sy1 = h - h / 3;
            const float inner = depthLowerBound(t, sx0, sy0, sx1, sy1);
            EXPECT_LE(nearest, inner);
            for (int y = t.minY; y <= t.maxY; ++y)
                for (int x = t.minX; x <= t.maxX; ++x) {
                    const float z = depthAt(t, x, y);
                    ASSERT_LE(nearest, z) << "triangle " << t.triangleId << " at (" << x << ", " << y << ")";
                    const int dx = x - t.minX, dy = y - t.minY;
                    if (dx >= sx0 && dx <= sx1 && dy >= sy0 && dy <= sy1) {
                        ASSERT_LE(inner, z) << "triangle " << t.triangleId << " at (" << x << ", " << y << ")";
                    }
                    ++checked;
                }
        }
    }
    EXPECT_GT(checked, 100000);
}

// Set-up tests the centres of a box of at most 2 x 2 pixels itself: a
// triangle covering none of them is culled there (counted, never rasterized),
// one covering a single centre is drawn there and nowhere else, by the
// reference and the tiled renderer alike.
TEST(Rasterization, TinyTrianglesBetweenCentresAreCulledAtSetUp)
{
    const int w = 16, h = 12;
    // A triangle whose box holds the centres (5.5, 4.5) and (5.5, 5.5), both
    // outside it (below its edge y = x - 0.6, and beyond x + y = 10.6): the
    // box test alone would keep it. And one around the centre (9.5, 6.5).
    const std::vector<glm::dvec2> points = {{5.0, 4.4}, {5.6, 5.0}, {5.0, 5.6}, {9.2, 6.2}, {9.9, 6.3}, {9.4, 6.9}};
    const Scene scene = test::screenScene({test::screenMesh(points, {{0, 2, 1}, {3, 5, 4}}, w, h)});
    for (int path = 0; path < 2; ++path) {
        FrameStats stats;
        Framebuffer fb;
        const RenderOptions o = test::smallOptions(w, h);
        if (path == 0) renderReference(scene, o, fb, &stats);
        else Renderer(o).render(scene, fb, &stats);
        EXPECT_EQ(stats.trianglesIn, 2u) << path;
        EXPECT_EQ(stats.trianglesCulled, 1u) << path;
        EXPECT_EQ(stats.trianglesRasterized, 1u) << path;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                EXPECT_EQ(fb.triangleId[fb.index(x, y)], (x == 9 && y == 6) ? 2u : 0u) << x << "," << y << " path " << path;
    }
}

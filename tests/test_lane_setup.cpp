// The kernels' setupTriangles (W triangles per step, geometry/triangle_setup_simd.h)
// against assembleTriangle one triangle at a time: the same raster triangles,
// field by field and bit for bit, the same counts, for every ISA, on soups
// that mix tiny, large, clipped, degenerate and off-screen triangles, every
// cull mode, both interpolations and the shadings that need planes or not.
#include "random_soup.h"
#include "reference_test_util.h"

#include "frame/frame_context.h"
#include "geometry/primitive_assembly.h"
#include "raster/kernel_table.h"
#include "phongrast/procedural.h"

#include <gtest/gtest.h>

#include <sys/mman.h>

#include <cstdint>
#include <cstring>
#include <deque>
#include <string>
#include <vector>

using namespace phongrast;

namespace {

struct SetUpTriangles {
    std::vector<RasterTriangle> triangles;
    AssemblyCounters counters;
    std::deque<ClipVertex> clipped;
};

bool sameBits(const void* a, const void* b, std::size_t n) { return std::memcmp(a, b, n) == 0; }

// Where a vertex pointer leads: an index into the mesh's vertices, or the
// clipped vertex itself (each path has its own clipper storage).
::testing::AssertionResult sameVertex(const ClipVertex* a, const ClipVertex* b, const std::vector<ClipVertex>& mesh)
{
    const auto inMesh = [&](const ClipVertex* v) { return v >= mesh.data() && v < mesh.data() + mesh.size(); };
    if (inMesh(a) != inMesh(b)) return ::testing::AssertionFailure() << "one vertex is a mesh vertex, the other is not";
    if (inMesh(a)) {
        if (a == b) return ::testing::AssertionSuccess();
        return ::testing::AssertionFailure() << "mesh vertex " << (a - mesh.data()) << " vs " << (b - mesh.data());
    }
    if (sameBits(a, b, sizeof(ClipVertex))) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "clipped vertices differ";
}

void expectSameTriangle(const RasterTriangle& a, const RasterTriangle& b, bool interpolates,
                        const std::vector<ClipVertex>& mesh, const std::string& what)
{
    EXPECT_TRUE(sameBits(a.edgeAtOrigin, b.edgeAtOrigin, sizeof a.edgeAtOrigin)) << what << ": edge values";
    EXPECT_TRUE(sameBits(a.stepX01, b.stepX01, sizeof a.stepX01)) << what << ": stepX";
    EXPECT_TRUE(sameBits(a.stepY01, b.stepY01, sizeof a.stepY01)) << what << ": stepY";
    EXPECT_TRUE(sameBits(a.bias, b.bias, sizeof a.bias)) << what << ": bias";
    EXPECT_EQ(a.minX, b.minX) << what;
    EXPECT_EQ(a.minY, b.minY) << what;
    EXPECT_EQ(a.maxX, b.maxX) << what;
    EXPECT_EQ(a.maxY, b.maxY) << what;
    EXPECT_TRUE(sameBits(&a.depth, &b.depth, sizeof a.depth)) << what << ": depth plane";
    if (interpolates) {
        EXPECT_TRUE(sameBits(&a.bary0, &b.bary0, sizeof a.bary0)) << what << ": barycentric plane 0";
        EXPECT_TRUE(sameBits(&a.bary1, &b.bary1, sizeof a.bary1)) << what << ": barycentric plane 1";
        EXPECT_TRUE(sameBits(&a.bary2, &b.bary2, sizeof a.bary2)) << what << ": barycentric plane 2";
    } else {
        // Lit by the SIMD lighting in the lanes: close, not bit-identical.
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(a.flatColor[c], b.flatColor[c], 1e-5f) << what << ": flat colour";
    }
    EXPECT_EQ(a.triangleId, b.triangleId) << what;
    EXPECT_EQ(a.frontFacing, b.frontFacing) << what;
    for (int i = 0; i < 3; ++i) EXPECT_TRUE(sameVertex(a.vertex[i], b.vertex[i], mesh)) << what << ": vertex " << i;
}

class LaneSetup : public ::testing::TestWithParam<Isa> {
protected:
    void SetUp() override
    {
        if (!isaSupported(GetParam()))
            GTEST_SKIP() << isaName(GetParam()) << " is not supported by this CPU/OS (CPUID/XGETBV): not tested here";
    }

    // Summaries seen of either kind: in one tile (binned without the record) or not.
    std::size_t inOneTile = 0, acrossTiles = 0;

    void compare(const Scene& scene, const RenderOptions& o, const std::string& what)
    {
        const KernelTable& kernels = kernelTable(GetParam());
        FrameContext frame;
        makeFrameContext(scene, o, frame);
        for (const MeshFrame& mesh : frame.meshes) {
            std::vector<ClipVertex> vertices(mesh.mesh->positions.size());
            std::vector<ScreenVertex> screen(vertices.size());
            std::vector<std::uint8_t> outcodes(vertices.size() + kOutcodePadding);
            kernels.transformVertices(frame, mesh, 0, vertices.size(), vertices.data(), screen.data(), outcodes.data());
            const std::uint32_t count = std::uint32_t(mesh.mesh->triangles.size());

            SetUpTriangles scalar;
            RasterTriangle made[kMaxRasterTrianglesPerTriangle];
            for (std::uint32_t t = 0; t < count; ++t) {
                const int n = assembleTriangle(frame, mesh, vertices.data(), screen.data(), outcodes.data(), t, scalar.clipped, made,
                                               scalar.counters);
                scalar.triangles.insert(scalar.triangles.end(), made, made + n);
            }

            // Lanes, in uneven runs and with little room, so that runs end in
            // partial groups and the kernel stops early for room.
            SetUpTriangles lanes;
            // Tiles of 8 x 16 pixels: many triangles in one, many across several.
            const SetupJob job{&frame, &mesh, vertices.data(), screen.data(), outcodes.data(), &lanes.clipped,
                               &lanes.counters, 3, 4};
            const std::size_t room = std::size_t(kernels.lanes) * kMaxRasterTrianglesPerTriangle;
            std::vector<RasterTriangle> buffer(room + 5);
            std::vector<TriangleSummary> summary(buffer.size());
            std::uint32_t cuts[] = {0, 1, 17, 40, count / 2, count};
            for (int r = 1; r < 6; ++r) cuts[r] = std::min(std::max(cuts[r], cuts[r - 1]), count); // ascending
            for (int r = 0; r + 1 < 6; ++r) {
                const std::uint32_t first = cuts[r], end = cuts[r + 1];
                for (std::uint32_t t = first; t < end;) {
                    const SetupProgress p = kernels.setupTriangles(job, t, end, buffer.data(), summary.data(), buffer.size());
                    ASSERT_GT(p.next, t) << what << ": no progress";
                    for (std::uint32_t k = 0; k < p.written; ++k) {
                        const TriangleSummary expected = summarize(buffer[k], job), got = summary[k];
                        const std::string record = what + ", record " + std::to_string(lanes.triangles.size() + k);
                        ASSERT_EQ(std::memcmp(&got.nearest, &expected.nearest, sizeof expected.nearest), 0) << record;
                        ASSERT_EQ(got.triangleId, expected.triangleId) << record;
                        ASSERT_EQ(got.column, expected.column) << record;
                        ASSERT_EQ(got.row, expected.row) << record;
                        ASSERT_EQ(got.area, expected.area) << record;
                        ASSERT_EQ(got.frontFacing, expected.frontFacing) << record;
                        (got.column != TriangleSummary::kSeveralTiles ? inOneTile : acrossTiles) += 1;
                    }
                    lanes.triangles.insert(lanes.triangles.end(), buffer.begin(), buffer.begin() + p.written);
                    t = p.next;
                }
            }

            EXPECT_EQ(scalar.counters.culled, lanes.counters.culled) << what;
            EXPECT_EQ(scalar.counters.clipped, lanes.counters.clipped) << what;
            EXPECT_EQ(scalar.counters.rasterized, lanes.counters.rasterized) << what;
            ASSERT_EQ(scalar.triangles.size(), lanes.triangles.size()) << what;
            const bool interpolates = mesh.shading != Shading::Flat;
            for (std::size_t i = 0; i < scalar.triangles.size(); ++i)
                expectSameTriangle(scalar.triangles[i], lanes.triangles[i], interpolates, vertices,
                                   what + ", raster triangle " + std::to_string(i));
        }
    }
};

// Sizes in NDC from sub-pixel to beyond the screen (clipped), at 160x120 and
// 1920x1080, where the lane path's 64-pixel spread limit sits in the middle.
TEST_P(LaneSetup, RandomSoupsMatchTheScalarSetUp)
{
    const float sizes[] = {0.002f, 0.02f, 0.08f, 0.3f, 1.5f};
    for (const auto& [w, h] : {std::pair{160, 120}, std::pair{1920, 1080}})
        for (int k = 0; k < 5; ++k)
            for (Shading s : {Shading::Flat, Shading::Phong}) {
                const Scene scene = phongrast::testing::randomSoup(400 + unsigned(k), 203, sizes[k], w, h);
                compare(scene, test::smallOptions(w, h, s),
                        std::to_string(w) + "x" + std::to_string(h) + " size " + std::to_string(sizes[k]) +
                            (s == Shading::Flat ? " flat" : " phong"));
            }
    // Both kinds of summary were compared with the scalar one.
    EXPECT_GT(inOneTile, 300u);
    EXPECT_GT(acrossTiles, 1000u);
}

TEST_P(LaneSetup, CullModesAndLinearInterpolation)
{
    const Scene scene = phongrast::testing::randomSoup(7, 301, 0.05f, 320, 240);
    for (Cull c : {Cull::None, Cull::Back, Cull::Front})
        for (Interpolation i : {Interpolation::Perspective, Interpolation::Linear}) {
            RenderOptions o = test::smallOptions(320, 240, Shading::Gouraud, c);
            o.interpolation = i;
            compare(scene, o, "cull " + std::to_string(int(c)) + ", interpolation " + std::to_string(int(i)));
        }
}

TEST_P(LaneSetup, ProceduralMeshes)
{
    for (const char* name : {"sphere:3000", "torus:2000", "quads:5"}) {
        const Scene scene = *makeProceduralScene(name, 640, 360);
        compare(scene, test::smallOptions(640, 360, Shading::Phong), name);
    }
}

// Degenerate (repeated and collinear vertices), edges exactly on pixel
// centres and tile-sized neighbours, off-screen, and a straddler of the
// near plane in one mesh.
TEST_P(LaneSetup, DegenerateAndOffScreenTriangles)
{
    Scene scene = phongrast::testing::randomSoup(11, 40, 0.03f, 200, 150);
    Mesh& m = scene.meshes[0];
    const auto add = [&](glm::vec3 a, glm::vec3 b, glm::vec3 c) {
        const unsigned base = unsigned(m.positions.size());
        for (const glm::vec3& p : {a, b, c}) {
            m.positions.push_back(p);
            m.normals.push_back({0.0f, 0.0f, 1.0f});
        }
        m.triangles.push_back({base, base + 1, base + 2});
    };
    add({0.1f, 0.1f, -1.0f}, {0.1f, 0.1f, -1.0f}, {0.3f, 0.2f, -1.0f});    // two equal vertices
    add({0.0f, 0.0f, -1.0f}, {0.1f, 0.1f, -1.0f}, {0.2f, 0.2f, -1.0f});    // collinear
    add({5.0f, 5.0f, -1.0f}, {5.1f, 5.0f, -1.0f}, {5.0f, 5.1f, -1.0f});    // off screen (outside, culled)
    add({-0.3f, 0.0f, -1.0f}, {0.3f, 0.0f, -1.0f}, {0.0f, 0.3f, 0.5f});    // crosses the near plane
    add({0.0f, 0.0f, -1.0f}, {0.0004f, 0.0f, -1.0f}, {0.0f, 0.0004f, -1.0f}); // between pixel centres
    add({-0.58f, -0.2f, -1.0f}, {-0.5f, -0.2f, -1.0f}, {-0.58f, -0.1f, -1.0f}); // at the left image edge
    compare(scene, test::smallOptions(200, 150, Shading::Phong), "degenerate and off-screen");
}

// Set-up asks for room by what a group can make: one record for a triangle
// too big for the lanes but not clipped, up to 7 for one the clipper may
// cut. Given the room the Renderer lends a batch of n triangles (2n + 7 for
// a small one), big on-screen triangles are all set up in one call; a
// triangle across the near plane makes set-up stop before its group.
TEST_P(LaneSetup, RoomAskedForIsWhatTheGroupCanMake)
{
    const KernelTable& kernels = kernelTable(GetParam());
    for (const bool acrossNearPlane : {false, true}) {
        Scene scene;
        Mesh m;
        // Two triangles hundreds of pixels across (beyond the lanes' spread).
        m.positions = {{-0.5f, -0.4f, -1.0f}, {0.5f, -0.4f, -1.0f}, {0.0f, 0.4f, acrossNearPlane ? 0.5f : -1.0f},
                       {-0.5f, 0.4f, -1.2f}, {0.5f, 0.4f, -1.2f}, {0.0f, -0.4f, -1.2f}};
        m.normals.assign(m.positions.size(), glm::vec3(0.0f, 0.0f, 1.0f));
        m.triangles = {{0, 1, 2}, {3, 5, 4}};
        scene.meshes.push_back(m);
        scene.camera = Camera{{0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 60.0f, 0.5f, 10.0f};
        FrameContext frame;
        makeFrameContext(scene, test::smallOptions(400, 300, Shading::Phong), frame);
        const MeshFrame& mesh = frame.meshes[0];
        std::vector<ClipVertex> vertices(6);
        std::vector<ScreenVertex> screen(6);
        std::vector<std::uint8_t> outcodes(6 + kOutcodePadding);
        kernels.transformVertices(frame, mesh, 0, 6, vertices.data(), screen.data(), outcodes.data());
        SetUpTriangles out;
        const SetupJob job{&frame, &mesh, vertices.data(), screen.data(), outcodes.data(), &out.clipped, &out.counters,
                           4, 4};
        const std::size_t room = 2 * 2 + kMaxRasterTrianglesPerTriangle; // recordCapacity(2, lanes)
        std::vector<RasterTriangle> records(room);
        std::vector<TriangleSummary> summary(room);
        const SetupProgress p = kernels.setupTriangles(job, 0, 2, records.data(), summary.data(), room);
        if (!acrossNearPlane) {
            EXPECT_EQ(p.next, 2u) << isaName(GetParam());
            EXPECT_EQ(p.written, 2u) << isaName(GetParam());
        } else if (kernels.lanes > 1) {
            // One group, which might make 7 + 1 records: it fits the 11 lent,
            // not a room of 7.
            EXPECT_EQ(p.next, 2u) << isaName(GetParam());
            const SetupProgress q = kernels.setupTriangles(job, 0, 2, records.data(), summary.data(), 7);
            EXPECT_EQ(q.next, 0u) << isaName(GetParam()) << ": the group might not fit in 7 records";
            EXPECT_EQ(q.written, 0u) << isaName(GetParam());
        }
    }
}

// The lanes compute each record's vertex pointers as 64-bit sums of two
// 32-bit words with a carry: vertices laid across a 4 GiB boundary of the
// address space make the low word wrap inside the mesh.
TEST_P(LaneSetup, VertexPointersAcrossAFourGibibyteBoundary)
{
    const KernelTable& kernels = kernelTable(GetParam());
    const Scene scene = *makeProceduralScene("sphere:4000", 320, 240);
    FrameContext frame;
    makeFrameContext(scene, test::smallOptions(320, 240, Shading::Phong), frame);
    const MeshFrame& mesh = frame.meshes[0];
    const std::size_t count = mesh.mesh->positions.size();
    const std::size_t bytes = (count * sizeof(ClipVertex) + 2 * 65536) & ~std::size_t(65535);
    // A free region around some 4 GiB multiple; the vertex array starts
    // before the boundary, a third of it lies beyond.
    void* region = MAP_FAILED;
    for (std::uintptr_t boundary = std::uintptr_t(0x3000) << 32; region == MAP_FAILED && boundary < (std::uintptr_t(0x7000) << 32);
         boundary += std::uintptr_t(0x100) << 32) {
        void* want = reinterpret_cast<void*>(boundary - bytes / 2);
        region = mmap(want, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_FIXED_NOREPLACE, -1, 0);
        if (region != MAP_FAILED && region != want) munmap(region, bytes), region = MAP_FAILED; // old kernel: a hint only
    }
    if (region == MAP_FAILED) GTEST_SKIP() << "no free region around a 4 GiB boundary could be mapped here";
    struct Unmap { // also when an assertion below returns early
        void* region;
        std::size_t bytes;
        ~Unmap() { munmap(region, bytes); }
    } unmap{region, bytes};
    const std::uintptr_t boundary = (reinterpret_cast<std::uintptr_t>(region) + bytes / 2);
    auto* vertices = reinterpret_cast<ClipVertex*>(boundary - (2 * count / 3) * sizeof(ClipVertex));
    std::vector<ScreenVertex> screen(count);
    std::vector<std::uint8_t> outcodes(count + kOutcodePadding);
    kernels.transformVertices(frame, mesh, 0, count, vertices, screen.data(), outcodes.data());

    SetUpTriangles lanes;
    const SetupJob job{&frame, &mesh, vertices, screen.data(), outcodes.data(), &lanes.clipped, &lanes.counters, 4, 4};
    const std::uint32_t triangles = std::uint32_t(mesh.mesh->triangles.size());
    std::vector<RasterTriangle> records(triangles * kMaxRasterTrianglesPerTriangle);
    std::vector<TriangleSummary> summary(records.size());
    const SetupProgress p = kernels.setupTriangles(job, 0, triangles, records.data(), summary.data(), records.size());
    ASSERT_EQ(p.next, triangles);
    std::size_t beyond = 0;
    for (std::uint32_t k = 0; k < p.written; ++k) {
        const RasterTriangle& r = records[k];
        const glm::uvec3 corners = mesh.mesh->triangles[r.triangleId];
        const ClipVertex* v1 = vertices + (r.frontFacing ? corners.z : corners.y);
        const ClipVertex* v2 = vertices + (r.frontFacing ? corners.y : corners.z);
        ASSERT_EQ(r.vertex[0], vertices + corners.x) << "record " << k;
        ASSERT_EQ(r.vertex[1], v1) << "record " << k;
        ASSERT_EQ(r.vertex[2], v2) << "record " << k;
        for (const ClipVertex* v : r.vertex) beyond += reinterpret_cast<std::uintptr_t>(v) >= boundary;
    }
    EXPECT_GT(p.written, 1000u);
    EXPECT_GT(beyond, 300u) << "vertices on both sides of the boundary";
}

INSTANTIATE_TEST_SUITE_P(AllIsas, LaneSetup, ::testing::Values(Isa::Scalar, Isa::Sse4, Isa::Avx2, Isa::Avx512),
                         [](const ::testing::TestParamInfo<Isa>& i) { return std::string(isaName(i.param)); });

} // namespace

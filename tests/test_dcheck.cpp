// The hot paths' checks (debug/dcheck.h): a failing check aborts with its
// file, line, expression and operands; the library's own checks fire on a
// bad index in the vertex stage and in set-up's gathers, in the scalar code
// and in every instruction set's kernels; off, a check evaluates nothing.
//
// The death tests need a build with the checks on (-DPHONGRAST_SANITIZE=ON,
// as scripts/test.sh's sanitizer run builds it, -DPHONGRAST_DCHECK=ON, or a
// Debug build) and are skipped, saying so, in a release build.
#include "debug/dcheck.h"

#include "frame/frame_context.h"
#include "geometry/vertex_stage.h"
#include "raster/kernel_table.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <deque>
#include <vector>

using namespace phongrast;

namespace {

constexpr const char* kOffReason =
    "the hot-path checks are compiled out of this build (they are on with -DPHONGRAST_SANITIZE=ON, "
    "-DPHONGRAST_DCHECK=ON or CMAKE_BUILD_TYPE=Debug)";

const Isa kIsas[] = {Isa::Scalar, Isa::Sse4, Isa::Avx2, Isa::Avx512};

// One triangle of three vertices, seen by a camera on +Z.
Scene oneTriangle()
{
    Mesh m;
    m.name = "triangle";
    m.positions = {{-0.5f, -0.5f, 0.0f}, {0.5f, -0.5f, 0.0f}, {0.0f, 0.5f, 0.0f}};
    m.normals.assign(3, glm::vec3(0.0f, 0.0f, 1.0f));
    m.triangles = {{0, 1, 2}};
    Scene s;
    s.meshes = {m};
    s.camera = Camera{};
    s.lighting = Lighting{};
    return s;
}

RenderOptions small()
{
    RenderOptions o;
    o.width = 32, o.height = 32;
    return o;
}

} // namespace

// The comparisons hold across signedness as std::cmp_less's do: a size
// checks against an int index without a cast, and -1 is not a huge unsigned.
TEST(Dcheck, ComparisonsAreExactAcrossSignedness)
{
    EXPECT_TRUE(dcheck::less(-1, std::size_t(3)));
    EXPECT_FALSE(dcheck::less(std::size_t(3), -1));
    EXPECT_TRUE(dcheck::less(2u, 3));
    EXPECT_FALSE(dcheck::less(std::uint32_t(0xffffffffu), 0));
    EXPECT_TRUE(dcheck::equal(3u, 3));
    EXPECT_FALSE(dcheck::equal(-1, 0xffffffffu));
    EXPECT_FALSE(dcheck::equal(0xffffffffu, -1));
    EXPECT_TRUE(dcheck::less(0.5f, 1));
}

// On, each operand is evaluated exactly once; off, not at all (the
// condition sits in an unevaluated sizeof).
TEST(Dcheck, OperandsAreEvaluatedOnceWhenOnAndNeverWhenOff)
{
    int n = 0;
    PHONGRAST_DCHECK(++n > 0);
    PHONGRAST_DCHECK_LT(++n, 10);
    PHONGRAST_DCHECK_EQ(++n, 3);
    EXPECT_EQ(n, dcheck::kOn ? 3 : 0);
}

TEST(Dcheck, AFailingCheckAbortsWithFileLineExpressionAndValues)
{
    if (!dcheck::kOn) GTEST_SKIP() << kOffReason;
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    const int index = 7;
    const std::size_t size = 3;
    EXPECT_DEATH(PHONGRAST_DCHECK_LT(index, size), "test_dcheck\\.cpp:[0-9]+: DCHECK failed: index < size \\(7 vs 3\\)");
    EXPECT_DEATH(PHONGRAST_DCHECK(index == 3), "test_dcheck\\.cpp:[0-9]+: DCHECK failed: index == 3");
    EXPECT_DEATH(PHONGRAST_DCHECK_GE(-0.25, 0.0), "DCHECK failed: -0\\.25 >= 0\\.0 \\(-0\\.25 vs 0\\)");
}

// The scalar vertex stage reads positions and normals by index.
TEST(Dcheck, TheVertexStageRefusesAnIndexBeyondTheMesh)
{
    if (!dcheck::compiledIn()) GTEST_SKIP() << kOffReason;
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    const Scene scene = oneTriangle();
    FrameContext frame;
    makeFrameContext(scene, small(), frame);
    EXPECT_DEATH(transformVertex(frame.meshes[0], 5),
                 "vertex_stage\\.cpp:[0-9]+: DCHECK failed: i < m\\.mesh->positions\\.size\\(\\) \\(5 vs 3\\)");
}

// Every instruction set's vertex stage checks its range against the mesh
// before its lanes read it.
TEST(Dcheck, EveryKernelVertexStageRefusesARangeBeyondTheMesh)
{
    if (!dcheck::compiledIn()) GTEST_SKIP() << kOffReason;
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    const Scene scene = oneTriangle();
    FrameContext frame;
    makeFrameContext(scene, small(), frame);
    std::vector<ClipVertex> vertices(16);
    std::vector<ScreenVertex> screen(16);
    std::vector<std::uint8_t> outcodes(16 + kOutcodePadding);
    int tested = 0;
    for (const Isa isa : kIsas) {
        if (!isaSupported(isa)) continue;
        SCOPED_TRACE(isaName(isa));
        const KernelTable& kernels = kernelTable(isa);
        EXPECT_DEATH(kernels.transformVertices(frame, frame.meshes[0], 0, 10, vertices.data(), screen.data(),
                                               outcodes.data()),
                     "DCHECK failed: end <= mesh\\.mesh->positions\\.size\\(\\) \\(10 vs 3\\)");
        ++tested;
    }
    EXPECT_GE(tested, 2); // scalar and at least SSE4.1 on any x86-64 this builds for
}

// Set-up gathers each triangle's vertices by index (unchecked by
// AddressSanitizer in the SIMD lanes); an index past the vertices is caught
// before the gathers, in every instruction set (the scalar one through
// assembleTriangle).
TEST(Dcheck, EveryKernelSetUpRefusesAVertexIndexBeyondTheMesh)
{
    if (!dcheck::compiledIn()) GTEST_SKIP() << kOffReason;
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    Scene scene = oneTriangle();
    FrameContext frame;
    makeFrameContext(scene, small(), frame);
    // After validation: the frame's mesh is the scene's, now with a bad index.
    scene.meshes[0].triangles = {{0, 1, 2}, {0, 9, 2}};
    const MeshFrame& mesh = frame.meshes[0];
    ASSERT_EQ(mesh.mesh, &scene.meshes[0]);
    int tested = 0;
    for (const Isa isa : kIsas) {
        if (!isaSupported(isa)) continue;
        SCOPED_TRACE(isaName(isa));
        const KernelTable& kernels = kernelTable(isa);
        std::vector<ClipVertex> vertices(3);
        std::vector<ScreenVertex> screen(3);
        std::vector<std::uint8_t> outcodes(3 + kOutcodePadding);
        kernels.transformVertices(frame, mesh, 0, 3, vertices.data(), screen.data(), outcodes.data());
        std::deque<ClipVertex> clipped;
        AssemblyCounters counters;
        const SetupJob job{&frame, &mesh, vertices.data(), screen.data(), outcodes.data(), &clipped, &counters, 4, 4};
        const std::size_t capacity = std::size_t(kernels.lanes) * kMaxRasterTrianglesPerTriangle + 2;
        std::vector<RasterTriangle> out(capacity);
        std::vector<TriangleSummary> summary(capacity);
        EXPECT_DEATH(kernels.setupTriangles(job, 0, 2, out.data(), summary.data(), capacity),
                     "DCHECK failed: [^\n]*< mesh\\.mesh->positions\\.size\\(\\) \\(9 vs 3\\)");
        ++tested;
    }
    EXPECT_GE(tested, 2);
}

// Triangles that reach far beyond the view volume, with vertices up to 1e29
// from the eye, still light the same in the fast path and the reference
// (issue 17: they differed by up to 18/255 when the lit point was
// interpolated from the vertices' eye positions, whose float precision is
// lost to cancellation; both now find it from the pixel's own position and
// depth, shade/eye_from_pixel.h).
#include "framebuffer_compare.h"
#include "reference_test_util.h"

#include "phongrast/renderer.h"
#include "raster/kernel_table.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace phongrast;

namespace {

// Triangles through random points inside the view volume, in random planes,
// their corners `reach` away from that point (which is their centroid).
Scene reachingTriangles(float reach, unsigned seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f), depth(1.5f, 8.0f);
    Mesh m;
    m.name = "reaching";
    for (int t = 0; t < 12; ++t) {
        const float z = depth(rng);
        const glm::vec3 centre(unit(rng) * 0.5f * z, unit(rng) * 0.4f * z, -z);
        const glm::vec3 a = glm::normalize(glm::vec3(unit(rng), unit(rng), unit(rng)));
        const glm::vec3 b = glm::normalize(glm::cross(a, glm::vec3(unit(rng), unit(rng), unit(rng))));
        const auto i = std::uint32_t(m.positions.size());
        for (int k = 0; k < 3; ++k) {
            const float angle = 2.0944f * float(k); // 120 degrees apart: the centroid is the centre
            m.positions.push_back(centre + reach * (std::cos(angle) * a + std::sin(angle) * b));
            m.normals.push_back(glm::normalize(glm::vec3(unit(rng), unit(rng), 1.5f)));
        }
        m.triangles.push_back({i, i + 1, i + 2});
    }
    m.material.ks = glm::vec3(0.8f);
    m.material.n = 20.0f;
    Scene s;
    s.meshes.push_back(m);
    Camera c;
    c.eye = glm::vec3(0.0f);
    c.target = {0.0f, 0.0f, -1.0f};
    c.fovyDegrees = 60.0f;
    c.near = 0.5f;
    c.far = 20.0f;
    s.camera = c;
    Lighting l;
    l.ambient = glm::vec3(0.1f);
    l.points.push_back({{1.0f, 1.0f, -1.0f}, glm::vec3(1.0f), 1.0f, 0.05f, 0.01f, Space::Eye});
    l.directionals.push_back({{-1.0f, 1.0f, 1.0f}, {0.3f, 0.3f, 0.4f}, Space::Eye});
    s.lighting = l;
    return s;
}

} // namespace

TEST(ExtremeCoordinates, FastPathAndReferenceAgreeOnTrianglesReachingFarOut)
{
    for (Isa isa : {Isa::Scalar, Isa::Sse4, Isa::Avx2, Isa::Avx512}) {
        if (!isaSupported(isa)) continue; // the ISAs this CPU runs; the scalar one always
        for (float reach : {1e3f, 1e9f, 1e18f, 1e22f, 1e26f, 1e29f})
            for (Interpolation interpolation : {Interpolation::Perspective, Interpolation::Linear}) {
                const Scene scene = reachingTriangles(reach, 3);
                RenderOptions o = phongrast::test::smallOptions(96, 64, Shading::Phong);
                o.interpolation = interpolation;
                o.isa = isa;
                const Framebuffer reference = phongrast::test::render(scene, o);
                Renderer renderer(o);
                Framebuffer fast;
                renderer.render(scene, fast);
                std::size_t covered = 0;
                for (std::uint32_t id : reference.triangleId) covered += id != 0;
                EXPECT_GT(covered, 500u) << "reach " << reach;
                EXPECT_TRUE(phongrast::testing::sameImage(reference, fast, 1))
                    << isaName(isa) << ", reach " << reach
                    << (interpolation == Interpolation::Linear ? ", linear" : ", perspective");
            }
    }
}

// The lit point is the surface's: a triangle far larger than the view, in the
// plane z = -4 facing the eye, is lit at the pixel's point of that plane, as
// a small one there is.
TEST(ExtremeCoordinates, TheLitPointIsThePixelsPointOfTheSurface)
{
    const auto plane = [](float reach) {
        Scene s = reachingTriangles(1.0f, 1);
        Mesh& m = s.meshes[0];
        m.positions = {{-reach, -reach, -4.0f}, {reach, -reach, -4.0f}, {0.0f, reach, -4.0f}};
        m.normals.assign(3, glm::vec3(0.0f, 0.0f, 1.0f));
        m.triangles = {{0, 1, 2}};
        return s;
    };
    RenderOptions o = phongrast::test::smallOptions(64, 48, Shading::Phong);
    const Framebuffer near = phongrast::test::render(plane(10.0f), o);
    for (float reach : {1e8f, 1e20f, 1e28f}) {
        EXPECT_TRUE(phongrast::testing::sameImage(near, phongrast::test::render(plane(reach), o), 1)) << reach;
        Renderer renderer(o);
        Framebuffer fast;
        renderer.render(plane(reach), fast);
        EXPECT_TRUE(phongrast::testing::sameImage(near, fast, 1)) << reach;
    }
}

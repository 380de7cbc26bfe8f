// The procedural meshes of BENCH_SCENES.md: counts, first vertices and
// triangle order exactly as defined there.
#include "phongrast/procedural.h"

#include "phongrast/error.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace phongrast;

TEST(Procedural, SphereCountsMatchTheDefinition)
{
    const Mesh s = makeSphere(10000);
    EXPECT_EQ(s.triangles.size(), 10200u); // R = 51
    EXPECT_EQ(s.positions.size(), 2u + 50u * 102u);
    const Mesh big = makeSphere(1000000);
    EXPECT_EQ(big.triangles.size(), 1002000u); // R = 501
}

TEST(Procedural, SphereVertexAndTriangleOrder)
{
    const Mesh s = makeSphere(10000); // R = 51, S = 102
    EXPECT_EQ(s.positions[0], glm::vec3(0, 1, 0));
    EXPECT_EQ(s.positions.back(), glm::vec3(0, -1, 0));
    const double theta = M_PI / 51.0, phi = 2.0 * M_PI * 3.0 / 102.0;
    const glm::vec3 v = s.positions[1 + 3];
    EXPECT_FLOAT_EQ(v.x, float(std::sin(theta) * std::cos(phi)));
    EXPECT_FLOAT_EQ(v.y, float(std::cos(theta)));
    EXPECT_FLOAT_EQ(v.z, float(std::sin(theta) * std::sin(phi)));
    EXPECT_EQ(s.triangles[0], glm::uvec3(0, 2, 1));
    EXPECT_EQ(s.triangles[101], glm::uvec3(0, 1, 102)); // wraps around: v(1, 102) = v(1, 0)
    EXPECT_EQ(s.triangles[102], glm::uvec3(1, 2, 104)); // first band: v(1,0), v(1,1), v(2,1)
    EXPECT_EQ(s.triangles[103], glm::uvec3(1, 104, 103));
    const unsigned south = unsigned(s.positions.size() - 1);
    EXPECT_EQ(s.triangles.back(), glm::uvec3(1 + 49 * 102 + 101, 1 + 49 * 102, south));
    for (std::size_t i = 0; i < s.positions.size(); ++i) ASSERT_EQ(s.normals[i], s.positions[i]);
}

TEST(Procedural, SphereTrianglesFaceOutwards)
{
    const Mesh s = makeSphere(2000);
    for (const glm::uvec3& t : s.triangles) {
        const glm::vec3 a = s.positions[t.x], b = s.positions[t.y], c = s.positions[t.z];
        ASSERT_GT(glm::dot(glm::cross(b - a, c - a), a + b + c), 0.0f);
    }
}

TEST(Procedural, TorusCountsAndOrientation)
{
    const Mesh t = makeTorus(10000); // V = 50, U = 100
    EXPECT_EQ(t.triangles.size(), 4u * 50u * 50u);
    EXPECT_EQ(t.positions.size(), 100u * 50u);
    // Vertex 0: phi = theta = 0: n = (1, 0, 0), p = (1.4, 0, 0), unchanged by the X rotation.
    EXPECT_FLOAT_EQ(t.positions[0].x, 1.4f);
    EXPECT_NEAR(t.positions[0].y, 0.0f, 1e-7);
    // Vertex 1 (j = 1): theta = 2 pi / 50, rotated 60 degrees about +X.
    const double th = 2.0 * M_PI / 50.0;
    const double py = 0.4 * std::sin(th), pz = 0.0;
    EXPECT_FLOAT_EQ(t.positions[1].y, float(py * std::cos(M_PI / 3) - pz * std::sin(M_PI / 3)));
    EXPECT_FLOAT_EQ(t.positions[1].z, float(py * std::sin(M_PI / 3) + pz * std::cos(M_PI / 3)));
    for (const glm::uvec3& tri : t.triangles) {
        const glm::vec3 a = t.positions[tri.x], b = t.positions[tri.y], c = t.positions[tri.z];
        const glm::vec3 sum = t.normals[tri.x] + t.normals[tri.y] + t.normals[tri.z];
        ASSERT_GE(glm::dot(glm::cross(b - a, c - a), sum), 0.0f);
    }
    EXPECT_EQ(makeTorus(1).triangles.size(), 36u); // V = max(3, 0)
}

TEST(Procedural, QuadsFillTheFrameBackToFront)
{
    const Mesh q = makeQuads(16, 1920, 1080);
    ASSERT_EQ(q.triangles.size(), 32u);
    EXPECT_FLOAT_EQ(q.positions[0].z, -0.5f);
    EXPECT_FLOAT_EQ(q.positions[4 * 15].z, 0.5f);
    const double d = 1.0 / std::sin(M_PI / 8), h0 = 0.98 * (d + 0.5) * std::tan(M_PI / 8);
    EXPECT_FLOAT_EQ(q.positions[2].y, float(h0));
    EXPECT_FLOAT_EQ(q.positions[2].x, float(h0 * 1920.0 / 1080.0));
    EXPECT_EQ(q.triangles[2], glm::uvec3(4, 5, 6));
    EXPECT_EQ(q.triangles[3], glm::uvec3(4, 6, 7));
    const Mesh one = makeQuads(1, 100, 100);
    EXPECT_FLOAT_EQ(one.positions[0].z, 0.0f); // f = 0.5
}

TEST(Procedural, NamesParseAndBadCountsAreErrors)
{
    EXPECT_FALSE(makeProceduralScene("mesh.obj", 64, 64).has_value());
    EXPECT_FALSE(makeProceduralScene("cube:3", 64, 64).has_value());
    EXPECT_EQ(makeProceduralScene("sphere:100", 64, 64)->meshes.size(), 1u);
    EXPECT_THROW(makeProceduralScene("sphere:", 64, 64), Error);
    EXPECT_THROW(makeProceduralScene("sphere:12x", 64, 64), Error);
    EXPECT_THROW(makeProceduralScene("torus:-4", 64, 64), Error);
    EXPECT_THROW(makeProceduralScene("quads:0", 64, 64), Error);
    EXPECT_THROW(makeProceduralScene("sphere:99999999999999999999", 64, 64), Error);
    ASSERT_TRUE(makeProceduralScene("quads:4", 64, 64)->quickLookSphere.has_value());
}

// Vertex normals for meshes without any (scene/vertex_normals.h): angle-
// weighted averages of the face normals around a vertex, split at creases.
#include "phongrast/procedural.h"
#include "error_matchers.h"
#include "geometry/face_normal.h"
#include "phongrast/pick.h"
#include "phongrast/renderer.h"
#include "phongrast/vertex_normals.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <random>
#include <set>
#include <tuple>

using namespace phongrast;

namespace {

constexpr double kPi = 3.14159265358979323846;

double angleDegrees(const glm::vec3& a, const glm::vec3& b)
{
    const double c = glm::dot(glm::dvec3(glm::normalize(a)), glm::dvec3(glm::normalize(b)));
    return std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / kPi;
}

// The unit cube [-1, 1]^3 as 8 shared corners and 12 outward triangles.
Mesh cube()
{
    Mesh m;
    m.name = "cube";
    for (int i = 0; i < 8; ++i) m.positions.push_back({i & 1 ? 1.0f : -1.0f, i & 2 ? 1.0f : -1.0f, i & 4 ? 1.0f : -1.0f});
    const unsigned quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& q : quads) {
        m.triangles.push_back({q[0], q[1], q[2]});
        m.triangles.push_back({q[0], q[2], q[3]});
    }
    return m;
}

glm::vec3 faceNormal(const Mesh& m, const glm::uvec3& t)
{
    return glm::normalize(glm::cross(m.positions[t.y] - m.positions[t.x], m.positions[t.z] - m.positions[t.x]));
}

} // namespace

TEST(Normals, CubeTrianglesFaceOutwards)
{
    const Mesh m = cube();
    for (const glm::uvec3& t : m.triangles) {
        const glm::vec3 centroid = (m.positions[t.x] + m.positions[t.y] + m.positions[t.z]) / 3.0f;
        ASSERT_GT(glm::dot(faceNormal(m, t), centroid), 0.0f);
    }
}

// sphere:N's own normals are exact (normal = position), so dropping them and
// averaging shows the averaging error directly. Angle-weighted averaging on a
// UV sphere with R = 51 rings is within 0.1 degree of the true normal
// everywhere, poles included (measured: 0.040 degree at worst, 0.013 mean).
TEST(Normals, AveragedNormalsOfAFineSphereAreCloseToTheTrueOnes)
{
    Mesh m = makeSphere(10000);
    const std::size_t vertices = m.positions.size(), triangles = m.triangles.size();
    m.normals.clear();
    computeVertexNormals(m, 45.0f); // neighbouring faces differ by about 3.5 degrees: all smooth
    EXPECT_EQ(m.positions.size(), vertices); // nothing split
    ASSERT_EQ(m.triangles.size(), triangles);
    ASSERT_EQ(m.normals.size(), m.positions.size());
    double worst = 0.0, sum = 0.0;
    for (std::size_t i = 0; i < m.positions.size(); ++i) {
        EXPECT_NEAR(glm::length(m.normals[i]), 1.0f, 1e-6f);
        const double a = angleDegrees(m.normals[i], m.positions[i]);
        worst = std::max(worst, a);
        sum += a;
    }
    EXPECT_LT(worst, 0.1) << "worst normal error in degrees";
    EXPECT_LT(sum / double(m.positions.size()), 0.02) << "mean normal error in degrees";
}

TEST(Normals, TriangleOrderAndPositionsAreKept)
{
    const Mesh original = makeSphere(500);
    Mesh m = original;
    m.normals.clear();
    computeVertexNormals(m, 0.0f); // face normals: every corner its own vertex where faces differ
    ASSERT_EQ(m.triangles.size(), original.triangles.size());
    for (std::size_t t = 0; t < m.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k)
            ASSERT_EQ(m.positions[m.triangles[t][k]], original.positions[original.triangles[t][k]]) << "triangle " << t;
}

TEST(Normals, CubeWithCrease30KeepsItsFaceNormals)
{
    Mesh m = cube();
    computeVertexNormals(m, 30.0f);
    EXPECT_EQ(m.positions.size(), 24u); // 6 faces x 4 corners
    ASSERT_EQ(m.normals.size(), 24u);
    for (const glm::uvec3& t : m.triangles)
        for (int k = 0; k < 3; ++k) EXPECT_EQ(m.normals[t[k]], faceNormal(m, t)) << "vertex " << t[k];
}

TEST(Normals, CubeWithCrease0GivesFaceNormals)
{
    Mesh m = cube();
    computeVertexNormals(m, 0.0f);
    // The two triangles of a face are exactly coplanar and share their corners.
    EXPECT_EQ(m.positions.size(), 24u);
    for (const glm::uvec3& t : m.triangles)
        for (int k = 0; k < 3; ++k) EXPECT_EQ(m.normals[t[k]], faceNormal(m, t));
}

TEST(Normals, CubeWithCrease180AveragesAlongTheDiagonals)
{
    Mesh m = cube();
    computeVertexNormals(m, 180.0f);
    EXPECT_EQ(m.positions.size(), 8u);
    // Every corner meets three faces at 90 degrees each (one or two triangles
    // of a face, their angles summing to 90), so the average is the diagonal.
    for (std::size_t i = 0; i < m.positions.size(); ++i) {
        const glm::vec3 diagonal = glm::normalize(m.positions[i]);
        EXPECT_NEAR(m.normals[i].x, diagonal.x, 1e-6f) << "vertex " << i;
        EXPECT_NEAR(m.normals[i].y, diagonal.y, 1e-6f) << "vertex " << i;
        EXPECT_NEAR(m.normals[i].z, diagonal.z, 1e-6f) << "vertex " << i;
    }
}

// A cube given as 24 separate corners (as files often store it): welded by
// position before averaging, so the crease angle still decides.
TEST(Normals, RepeatedPositionsAreWelded)
{
    const Mesh shared = cube();
    Mesh m;
    for (const glm::uvec3& t : shared.triangles) {
        const unsigned base = unsigned(m.positions.size());
        for (int k = 0; k < 3; ++k) m.positions.push_back(shared.positions[t[k]]);
        m.triangles.push_back({base, base + 1, base + 2});
    }
    Mesh smooth = m;
    computeVertexNormals(smooth, 180.0f);
    EXPECT_EQ(smooth.positions.size(), 8u);
    for (std::size_t i = 0; i < smooth.positions.size(); ++i)
        EXPECT_LT(angleDegrees(smooth.normals[i], smooth.positions[i]), 1e-4);
    computeVertexNormals(m, 30.0f);
    EXPECT_EQ(m.positions.size(), 24u);
}

// Crease angles between the faces' dihedral angles decide per edge: a
// "roof" of two quads meeting at 40 degrees stays sharp with crease 30 and
// turns smooth with crease 50.
TEST(Normals, CreaseAngleDecidesPerEdge)
{
    Mesh m;
    const double half = 20.0 * kPi / 180.0; // each side tilted 20 degrees: 40 between the normals
    const float s = float(std::sin(half)), c = float(std::cos(half));
    // Ridge along X at the origin; slopes going down to +Z and -Z.
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, -s, c}, {1, -s, c}, {0, -s, -c}, {1, -s, -c}};
    m.triangles = {{0, 2, 3}, {0, 3, 1}, {0, 1, 5}, {0, 5, 4}};
    Mesh sharp = m, smooth = m;
    computeVertexNormals(sharp, 30.0f);
    computeVertexNormals(smooth, 50.0f);
    EXPECT_EQ(sharp.positions.size(), 8u);  // the two ridge vertices split
    EXPECT_EQ(smooth.positions.size(), 6u);
    std::set<std::tuple<float, float, float>> ridge;
    for (std::size_t i = 0; i < smooth.positions.size(); ++i)
        if (smooth.positions[i].y == 0.0f) {
            EXPECT_NEAR(smooth.normals[i].y, 1.0f, 1e-6f); // straight up, between the slopes
            EXPECT_NEAR(smooth.normals[i].z, 0.0f, 1e-6f);
        }
    for (std::size_t i = 0; i < sharp.positions.size(); ++i)
        if (sharp.positions[i].y == 0.0f) {
            EXPECT_NEAR(std::abs(sharp.normals[i].z), s, 1e-6f); // one slope's own normal
            ridge.insert({sharp.normals[i].x, sharp.normals[i].y, sharp.normals[i].z});
        }
    EXPECT_EQ(ridge.size(), 2u);
}

// Output vertices are numbered in the order the triangles first use them,
// and no two of them have equal positions and normals (corners that agree
// share one), at any crease.
TEST(Normals, OutputVerticesAreDistinctAndNumberedByFirstUse)
{
    for (float crease : {0.0f, 30.0f, 180.0f}) {
        Mesh m = makeTorus(2000);
        m.normals.clear();
        computeVertexNormals(m, crease);
        unsigned next = 0;
        for (const glm::uvec3& t : m.triangles)
            for (int k = 0; k < 3; ++k) {
                ASSERT_LE(t[k], next) << "crease " << crease;
                if (t[k] == next) ++next;
            }
        EXPECT_EQ(next, m.positions.size());
        std::set<std::tuple<float, float, float, float, float, float>> vertices;
        for (std::size_t i = 0; i < m.positions.size(); ++i) {
            const glm::vec3 p = m.positions[i], n = m.normals[i];
            EXPECT_TRUE(vertices.insert({p.x, p.y, p.z, n.x, n.y, n.z}).second) << "vertex " << i << ", crease " << crease;
        }
    }
}

// A fan of coplanar triangles around one vertex (a big polygon, triangulated):
// its centre has as many faces as the fan, all with one normal, averaged
// once rather than once per face (which took hours for a million).
TEST(Normals, ACoplanarFanOfManyFacesGetsItsPlaneNormal)
{
    constexpr int kFaces = 100000;
    Mesh m;
    m.positions.push_back({0.0f, 0.0f, 0.0f});
    for (int i = 0; i <= kFaces; ++i) {
        const double a = 2.0 * kPi * i / (kFaces + 1);
        m.positions.push_back({float(std::cos(a)), float(std::sin(a)), 0.0f});
    }
    for (unsigned i = 0; i < unsigned(kFaces); ++i) m.triangles.push_back({0u, i + 1, i + 2});
    computeVertexNormals(m, 30.0f);
    EXPECT_EQ(m.positions.size(), std::size_t(kFaces + 2));
    for (const glm::vec3& n : m.normals) ASSERT_EQ(n, glm::vec3(0.0f, 0.0f, 1.0f));
}

// Degenerate faces (no area, a zero normal) at one vertex each keep the
// fallback normal, without looking at one another.
TEST(Normals, ManyDegenerateFacesAtOneVertexGetTheFallbackNormal)
{
    Mesh m;
    m.positions.push_back({1.0f, 2.0f, 3.0f});
    m.triangles.assign(20000, glm::uvec3(0u));
    computeVertexNormals(m, 30.0f);
    ASSERT_EQ(m.positions.size(), 1u);
    EXPECT_EQ(m.normals[0], glm::vec3(0.0f, 0.0f, 1.0f));
    for (const glm::uvec3& t : m.triangles) ASSERT_EQ(t, glm::uvec3(0u));
}

namespace {

// A cone of `sides` triangles around its apex, vertex 0, and no normals.
Mesh cone(int sides)
{
    Mesh m;
    m.name = "cone";
    m.positions.push_back({0.0f, 0.0f, 1.0f});
    for (int i = 0; i <= sides; ++i) {
        const double a = 2.0 * kPi * i / sides;
        m.positions.push_back({float(std::cos(a)), float(std::sin(a)), 0.0f});
    }
    for (unsigned i = 0; i < unsigned(sides); ++i) m.triangles.push_back({0u, i + 1, i + 2});
    return m;
}

} // namespace

// A cone's apex with tens of thousands of different face normals would take
// their number squared steps to average under a crease narrower than the
// cone: refused with an error naming the vertex instead of a long hang. Under
// a crease wider than the cone every face takes every other, one sum.
TEST(Normals, AVertexWithTooManyDifferentFaceNormalsIsAnError)
{
    constexpr int kSides = 60000;
    Mesh m = cone(kSides);
    const std::string message = phongrast::testing::errorOf([&] { computeVertexNormals(m, 30.0f); });
    EXPECT_EQ(message.rfind("averaged normals: too much work (", 0), 0u) << message;
    EXPECT_TRUE(phongrast::testing::mentions(message, {"the most at vertex 0, whose 60000 face corners need ",
                                                       " separate sums", "give the mesh its own normals"}));
    EXPECT_EQ(m.positions.size(), std::size_t(kSides + 2)); // the mesh is left as it was
    EXPECT_TRUE(m.normals.empty());

    computeVertexNormals(m, 180.0f); // the faces lean 45 degrees: any two within 90
    EXPECT_LT(angleDegrees(m.normals[0], glm::vec3(0.0f, 0.0f, 1.0f)), 1e-3);
}

// The bound is on the whole mesh: many cones, each cheap, add up.
TEST(Normals, TheWorkBoundCountsEveryBigVertex)
{
    Mesh m;
    for (int k = 0; k < 1001; ++k) {
        Mesh one = cone(1000);
        const unsigned base = unsigned(m.positions.size());
        for (glm::vec3 p : one.positions) m.positions.push_back(p + glm::vec3(0.0f, 0.0f, 3.0f * float(k)));
        for (glm::uvec3 t : one.triangles) m.triangles.push_back(t + glm::uvec3(base));
    }
    const std::string message = phongrast::testing::errorOf([&] { computeVertexNormals(m, 30.0f); });
    EXPECT_TRUE(phongrast::testing::mentions(message, {"too much work (1001000000 steps", "whose 1000 face corners"}));
}

// A fan in a tilted plane: its face normals differ in their last bits, yet
// they are within any crease of one another, so the centre is averaged once.
TEST(Normals, ATiltedFanOfManyFacesIsAveragedOnce)
{
    constexpr int kFaces = 100000;
    const glm::vec3 u = glm::normalize(glm::vec3(1.0f, 0.0f, 0.3f)), v = glm::normalize(glm::vec3(0.2f, 1.0f, -0.4f));
    Mesh m;
    m.positions.push_back(glm::vec3(0.0f));
    for (int i = 0; i <= kFaces; ++i) {
        const double a = 2.0 * kPi * i / (kFaces + 1);
        m.positions.push_back(float(std::cos(a)) * u + float(std::sin(a)) * v);
    }
    for (unsigned i = 0; i < unsigned(kFaces); ++i) m.triangles.push_back({0u, i + 1, i + 2});
    const glm::vec3 plane = glm::normalize(glm::cross(u, v));
    computeVertexNormals(m, 45.0f);
    EXPECT_EQ(m.positions.size(), std::size_t(kFaces + 2)); // one vertex at the centre
    EXPECT_LT(angleDegrees(m.normals[0], plane), 1e-3);
    // A sliver's own float normal is off by up to ~0.05 degrees (its edges
    // nearly cancel in the cross product); the rim averages two of them.
    for (const glm::vec3& n : m.normals) ASSERT_LT(angleDegrees(n, plane), 0.2);
}

// The renderer and the picker, which average the normals of a mesh that has
// none, name the mesh in that error.
TEST(Normals, TheRendererAndThePickerNameTheMeshWhoseNormalsCannotBeAveraged)
{
    Scene scene;
    scene.meshes = {cube(), cone(60000)};
    RenderOptions options;
    options.width = 64;
    options.height = 48;
    options.threads = 2;
    Renderer renderer(options);
    Framebuffer out;
    const std::string prefix = "mesh 1 'cone': averaged normals: too much work (";
    const std::string rendering = phongrast::testing::errorOf([&] { renderer.render(scene, out); });
    EXPECT_EQ(rendering.rfind(prefix, 0), 0u) << rendering;
    const std::string picking = phongrast::testing::errorOf([&] { Picker picker(scene, PickOptions{64, 48, 2}); });
    EXPECT_EQ(picking.rfind(prefix, 0), 0u) << picking;
}

namespace {

// The definition, as plainly as it can be written (the first implementation,
// quadratic in a vertex's faces): corner (f, k) sums over the faces g at its
// welded vertex w, with g == f or dot(n_f, n_g) >= cos(crease), g's angle at
// each of its corners at w times n_g; equal normals at equal positions share
// an output vertex, numbered by first use.
Mesh definitionNormals(const Mesh& in, float creaseDegrees)
{
    const auto cornerAngle = [](const glm::vec3& p, const glm::vec3& a, const glm::vec3& b) {
        const glm::vec3 u = a - p, v = b - p;
        if (!(glm::length(u) > 0.0f && glm::length(v) > 0.0f)) return 0.0f;
        return std::atan2(glm::length(glm::cross(u, v)), glm::dot(u, v));
    };
    std::vector<unsigned> weld(in.positions.size());
    std::map<std::tuple<float, float, float>, unsigned> first;
    for (std::size_t i = 0; i < in.positions.size(); ++i)
        weld[i] = first.emplace(std::make_tuple(in.positions[i].x, in.positions[i].y, in.positions[i].z), unsigned(i)).first->second;
    const std::size_t faces = in.triangles.size();
    std::vector<glm::vec3> faceNormal(faces), angle(faces);
    std::vector<std::vector<std::size_t>> facesOf(in.positions.size());
    for (std::size_t f = 0; f < faces; ++f) {
        const glm::uvec3 t = in.triangles[f];
        const glm::vec3 a = in.positions[t.x], b = in.positions[t.y], c = in.positions[t.z];
        faceNormal[f] = unitFaceNormal(a, b, c, glm::vec3(0.0f));
        angle[f] = {cornerAngle(a, b, c), cornerAngle(b, c, a), cornerAngle(c, a, b)};
        for (int k = 0; k < 3; ++k) facesOf[weld[t[k]]].push_back(f);
    }
    const float cosCrease = std::cos(glm::radians(std::clamp(creaseDegrees, 0.0f, 180.0f)));
    Mesh out;
    out.triangles.resize(faces);
    std::vector<std::vector<unsigned>> made(in.positions.size()); // per welded vertex: its output vertices
    for (std::size_t f = 0; f < faces; ++f)
        for (int k = 0; k < 3; ++k) {
            const unsigned original = in.triangles[f][k], w = weld[original];
            glm::vec3 sum(0.0f);
            for (std::size_t g : facesOf[w]) {
                if (g != f && glm::dot(faceNormal[f], faceNormal[g]) < cosCrease) continue;
                for (int kg = 0; kg < 3; ++kg)
                    if (weld[in.triangles[g][kg]] == w) sum += angle[g][kg] * faceNormal[g];
            }
            const float len = glm::length(sum);
            glm::vec3 n = len > 0.0f ? sum / len : faceNormal[f];
            if (!(glm::length(n) > 0.0f)) n = {0.0f, 0.0f, 1.0f};
            unsigned index = ~0u; // the first output vertex of w with this normal and position
            for (unsigned v : made[w])
                if (index == ~0u && out.normals[v] == n && out.positions[v] == in.positions[original]) index = v;
            if (index == ~0u) {
                index = unsigned(out.positions.size());
                out.positions.push_back(in.positions[original]);
                out.normals.push_back(n);
                made[w].push_back(index);
            }
            out.triangles[f][k] = index;
        }
    return out;
}

bool sameBits(const std::vector<glm::vec3>& a, const std::vector<glm::vec3>& b)
{
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(glm::vec3)) == 0;
}

} // namespace

// The grouped computation gives the definition's output bit for bit: random
// lattice soups (shared positions, repeated indices, degenerate faces, signed
// zeros, huge coordinates whose normals overflow), a cone, a tilted fan and a
// sphere, at creases from 0 to 180.
TEST(Normals, TheFastComputationIsTheDefinitionBitForBit)
{
    std::vector<Mesh> meshes;
    std::mt19937 rng(12345);
    for (float scale : {0.25f, 1e19f}) {
        std::uniform_int_distribution<int> coordinate(-2, 2);
        Mesh soup;
        for (int i = 0; i < 300; ++i)
            soup.positions.push_back({float(coordinate(rng)) * scale, i % 5 ? float(coordinate(rng)) * scale : -0.0f,
                                      float(coordinate(rng)) * scale * 0.5f});
        for (int i = 0; i < 2000; ++i) soup.triangles.push_back({unsigned(rng() % 300), unsigned(rng() % 300), unsigned(rng() % 300)});
        meshes.push_back(soup);
    }
    meshes.push_back(cone(300));
    meshes.push_back(makeSphere(2000));
    meshes.back().normals.clear();
    for (const Mesh& mesh : meshes)
        for (float crease : {0.0f, 0.01f, 30.0f, 89.9f, 90.0f, 120.0f, 180.0f}) {
            const Mesh expected = definitionNormals(mesh, crease);
            Mesh fast = mesh;
            computeVertexNormals(fast, crease);
            ASSERT_EQ(fast.triangles, expected.triangles) << "crease " << crease;
            EXPECT_TRUE(sameBits(fast.positions, expected.positions)) << "crease " << crease;
            EXPECT_TRUE(sameBits(fast.normals, expected.normals)) << "crease " << crease;
        }
}

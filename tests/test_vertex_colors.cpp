// Per-vertex colours (Mesh::colors): each vertex's colour is its kd and ka,
// in place of the material's (README, "Per-vertex colours"). Analytic values
// for each shading, the loaders' colours in every format, validation, and
// colours kept apart where averaged normals weld vertices. (Every ISA's
// kernels against the reference: test_kernels_equivalence.cpp, and the
// tiled renderer's thread counts: test_tiled_renderer.cpp.)
#include "error_matchers.h"
#include "framebuffer_compare.h"
#include "gltf_writer.h"
#include "reference_test_util.h"

#include "phongrast/load_scene.h"
#include "phongrast/prepared_scene.h"
#include "phongrast/renderer.h"
#include "raster/kernel_table.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <cstring>
#include <string>
#include <vector>

using namespace phongrast;
using phongrast::testing::errorOf;
using phongrast::testing::mentions;

namespace {

constexpr int kW = 64, kH = 64;

// A triangle facing the camera at eye depth 2 (screen-parallel: perspective-
// correct interpolation is then linear in the pixel), corners at pixels
// a (8, 8), b (8, 56), c (56, 8), in that order counter-clockwise seen from
// the camera (normal +Z); colours c0, c1, c2; lit by a head-on directional
// light of intensity 1 and ambient 0.2: N.L = 1 everywhere, no specular
// (ks = 0), ke = (0.05, 0, 0). So I = ke + c (0.2 + 1) for the colour c at
// the point: the flat colour is ke + 1.2 (c0 + c1 + c2) / 3 and the
// interpolated one ke + 1.2 (la c0 + lb c1 + lc c2) at barycentrics la, lb, lc.
const glm::vec3 kColor[3] = {{0.6f, 0.1f, 0.2f}, {0.3f, 0.4f, 0.0f}, {0.0f, 0.1f, 0.4f}};
const glm::vec3 kKe{0.05f, 0.0f, 0.0f};

Scene coloredTriangle(Shading shading)
{
    Mesh m = test::screenMesh({{8, 8}, {8, 56}, {56, 8}}, {{0, 1, 2}}, kW, kH);
    m.colors.assign(kColor, kColor + 3);
    m.material.ke = kKe;
    m.material.ka = glm::vec3(0.9f); // replaced by the colours: must not show
    m.material.kd = glm::vec3(0.9f);
    m.material.ks = glm::vec3(0.0f);
    m.shading = shading;
    Scene s = test::screenScene({m});
    s.lighting->ambient = glm::vec3(0.2f);
    s.lighting->directionals.push_back({{0.0f, 0.0f, 1.0f}, glm::vec3(1.0f), Space::Eye});
    return s;
}

glm::vec3 pixel(const Framebuffer& fb, int x, int y)
{
    const std::size_t p = fb.index(x, y);
    return {fb.color[3 * p], fb.color[3 * p + 1], fb.color[3 * p + 2]};
}

// The reference and the tiled renderer at every ISA this machine has.
std::vector<std::pair<std::string, Framebuffer>> everyRenderer(const Scene& scene, const RenderOptions& o)
{
    std::vector<std::pair<std::string, Framebuffer>> out;
    out.emplace_back("reference", test::render(scene, o));
    for (Isa isa : {Isa::Scalar, Isa::Sse4, Isa::Avx2, Isa::Avx512}) {
        if (!isaSupported(isa)) continue; // the kernel tests report the ISAs skipped
        RenderOptions io = o;
        io.isa = isa;
        Framebuffer fb;
        Renderer(io).render(scene, fb);
        out.emplace_back(isaName(isa), std::move(fb));
    }
    return out;
}

TEST(VertexColorsAnalytic, FlatTriangleIsLitWithTheAverageColour)
{
    const glm::vec3 expected = kKe + 1.2f * (kColor[0] + kColor[1] + kColor[2]) / 3.0f; // (0.41, 0.24, 0.24)
    for (const auto& [name, fb] : everyRenderer(coloredTriangle(Shading::Flat), test::smallOptions(kW, kH))) {
        for (const glm::ivec2 p : {glm::ivec2(10, 10), glm::ivec2(30, 20), glm::ivec2(12, 40)}) {
            ASSERT_NE(fb.triangleId[fb.index(p.x, p.y)], 0u) << name;
            const glm::vec3 c = pixel(fb, p.x, p.y);
            for (int k = 0; k < 3; ++k) EXPECT_NEAR(c[k], expected[k], 1e-5f) << name << " at " << p.x << "," << p.y;
        }
    }
}

TEST(VertexColorsAnalytic, GouraudAndPhongInterpolateTheColour)
{
    for (Shading s : {Shading::Gouraud, Shading::Phong}) {
        for (const auto& [name, fb] : everyRenderer(coloredTriangle(s), test::smallOptions(kW, kH))) {
            for (const glm::ivec2 p : {glm::ivec2(20, 14), glm::ivec2(9, 50), glm::ivec2(40, 12), glm::ivec2(30, 30)}) {
                // Barycentrics of the pixel centre: lb grows down from a to b, lc right from a to c.
                const float lb = (float(p.y) + 0.5f - 8.0f) / 48.0f, lc = (float(p.x) + 0.5f - 8.0f) / 48.0f;
                const glm::vec3 color = (1.0f - lb - lc) * kColor[0] + lb * kColor[1] + lc * kColor[2];
                const glm::vec3 expected = kKe + 1.2f * color;
                ASSERT_NE(fb.triangleId[fb.index(p.x, p.y)], 0u) << name;
                const glm::vec3 c = pixel(fb, p.x, p.y);
                for (int k = 0; k < 3; ++k)
                    EXPECT_NEAR(c[k], expected[k], 1e-4f)
                        << name << (s == Shading::Phong ? " phong" : " gouraud") << " at " << p.x << "," << p.y;
            }
        }
    }
}

// The specular term keeps the material's ks and n; emissive its ke.
TEST(VertexColorsAnalytic, SpecularAndEmissiveStayTheMaterials)
{
    Scene s = coloredTriangle(Shading::Phong);
    Mesh& m = s.meshes[0];
    m.colors.assign(3, glm::vec3(0.0f)); // no diffuse, no ambient
    m.material.ks = {0.3f, 0.2f, 0.1f};
    m.material.n = 1.0f;
    // Head lamp straight down the view ray of the triangle's pixel (30, 20):
    // R.V = N.L there is the cosine between +Z and the ray.
    for (const auto& [name, fb] : everyRenderer(s, test::smallOptions(kW, kH))) {
        const glm::dvec3 ray = glm::normalize(test::pixelRay(30, 20, kW, kH));
        // V = -ray normalised, L = (0, 0, 1), N = (0, 0, 1): R = L, R.V = -ray.z.
        const float rDotV = float(-ray.z);
        const glm::vec3 expected = kKe + m.material.ks * rDotV;
        const glm::vec3 c = pixel(fb, 30, 20);
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(c[k], expected[k], 1e-4f) << name;
    }
}

// Without colours nothing changes: the same mesh, its colours removed, is
// lit with the material's kd and ka.
TEST(VertexColorsAnalytic, MeshWithoutColoursUsesTheMaterial)
{
    Scene s = coloredTriangle(Shading::Flat);
    s.meshes[0].colors.clear();
    s.meshes[0].material.ka = glm::vec3(0.3f);
    s.meshes[0].material.kd = glm::vec3(0.5f);
    const glm::vec3 expected = kKe + 0.3f * 0.2f + 0.5f * 1.0f; // ka Ia + kd N.L
    for (const auto& [name, fb] : everyRenderer(s, test::smallOptions(kW, kH))) {
        const glm::vec3 c = pixel(fb, 20, 20);
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(c[k], expected[k], 1e-5f) << name;
    }
}

// ---- validation ---------------------------------------------------------

TEST(VertexColorsValidation, CountAndValuesAreChecked)
{
    Scene s = coloredTriangle(Shading::Phong);
    const RenderOptions o = test::smallOptions(kW, kH);
    s.meshes[0].colors.pop_back();
    EXPECT_TRUE(mentions(errorOf([&] { test::render(s, o); }), {"screen", "2 colours for 3 positions"}));
    EXPECT_TRUE(mentions(errorOf([&] { PreparedScene{s}; }), {"2 colours for 3 positions"}));
    s.meshes[0].colors.push_back({0.5f, std::nanf(""), 0.0f});
    EXPECT_TRUE(mentions(errorOf([&] { test::render(s, o); }), {"colour 2 is not finite"}));
    s.meshes[0].colors[2] = {0.5f, std::numeric_limits<float>::infinity(), 0.0f};
    Framebuffer fb;
    EXPECT_TRUE(mentions(errorOf([&] { Renderer(o).render(s, fb); }), {"colour 2 is not finite"}));
    s.meshes[0].colors[2] = {0.5f, -0.25f, 0.0f};
    EXPECT_TRUE(mentions(errorOf([&] { PreparedScene{s}; }), {"colour 2 is not finite and >= 0"}));
    s.meshes[0].colors[2] = {-0.0f, 0.0f, 2.0f}; // -0 is >= 0; above 1 is a bright coefficient, allowed
    EXPECT_NO_THROW(test::render(s, o));
}

// ---- averaged normals ------------------------------------------------------

// Averaged normals weld vertices at one position; vertices of different
// colours must stay apart (a cube's faces of different colours meet at its
// corners), with each triangle corner keeping its colour.
TEST(VertexColors, AveragedNormalsKeepEachCornersColour)
{
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 0}, {0, 1, 0}, {0, 0, -1}};
    m.triangles = {{0, 1, 2}, {3, 4, 5}, {6, 7, 8}};
    m.colors = {{1, 0, 0}, {1, 0, 0}, {1, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
    m.creaseDegrees = 180.0f; // smooth everything: only the colours split
    PreparedScene scene;
    const MeshId id = scene.addMesh(m);
    const Mesh& drawn = scene.drawnMesh(id);
    ASSERT_EQ(drawn.colors.size(), drawn.positions.size());
    ASSERT_EQ(drawn.triangles.size(), m.triangles.size());
    for (std::size_t t = 0; t < m.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k) {
            EXPECT_EQ(drawn.colors[drawn.triangles[t][k]], m.colors[m.triangles[t][k]]) << t << " " << k;
            EXPECT_EQ(drawn.positions[drawn.triangles[t][k]], m.positions[m.triangles[t][k]]) << t << " " << k;
        }
    // Same-coloured corners at one position still share a vertex: 1 and 3
    // (red, (1, 0, 0)), and 2 and 5 are red and green, so apart.
    EXPECT_EQ(drawn.triangles[0][1], drawn.triangles[1][0]);
    EXPECT_NE(drawn.triangles[0][2], drawn.triangles[1][2]);

    // The plain Scene's per-frame derivation keeps them too, and renders as the prepared scene.
    Scene plain;
    plain.meshes = {m};
    plain.camera = test::screenCamera();
    plain.camera->eye = {0.5f, 0.5f, 3.0f};
    plain.camera->target = {0.4f, 0.4f, 0.0f};
    const RenderOptions o = test::smallOptions(48, 48);
    Framebuffer viaPrepared;
    renderReference(PreparedScene(plain), o, viaPrepared);
    EXPECT_TRUE(phongrast::testing::identicalImage(test::render(plain, o), viaPrepared));
}

// ---- loaders ---------------------------------------------------------------

void expectColors(const Mesh& m, const std::vector<glm::vec3>& expected, const std::string& what)
{
    ASSERT_EQ(m.colors.size(), expected.size()) << what;
    for (std::size_t i = 0; i < expected.size(); ++i)
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(m.colors[i][k], expected[i][k], 1e-6f) << what << " vertex " << i;
}

TEST(VertexColorsLoaders, PlyUcharColours)
{
    const std::string ply = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                            "property float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
                            "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
                            "0 0 0 255 0 51\n1 0 0 0 255 102\n0 1 0 128 64 0\n3 0 1 2\n";
    const std::vector<Mesh> meshes = loadMeshFromMemory(ply, "uchar.ply");
    ASSERT_EQ(meshes.size(), 1u);
    expectColors(meshes[0], {{1, 0, 0.2f}, {0, 1, 0.4f}, {128 / 255.0f, 64 / 255.0f, 0}}, "uchar.ply");
}

TEST(VertexColorsLoaders, PlyFloatColoursInBinary)
{
    std::string ply = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                      "property float z\nproperty float red\nproperty float green\nproperty float blue\n"
                      "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
    const std::vector<float> vertices = {0, 0, 0, 0.25f, 0.5f, 0.75f, 1, 0, 0, 1, 0, 0, 0, 1, 0, 0.125f, 2.0f, 0};
    phongrast::testing::appendBytes(ply, vertices);
    ply += char(3);
    phongrast::testing::appendBytes(ply, std::vector<std::int32_t>{0, 1, 2});
    const std::vector<Mesh> meshes = loadMeshFromMemory(ply, "float.ply");
    ASSERT_EQ(meshes.size(), 1u);
    expectColors(meshes[0], {{0.25f, 0.5f, 0.75f}, {1, 0, 0}, {0.125f, 2.0f, 0}}, "float.ply");
}

TEST(VertexColorsLoaders, PlyWithoutColoursHasNone)
{
    const std::string ply = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                            "property float z\nproperty uchar alpha\nelement face 1\n"
                            "property list uchar int vertex_indices\nend_header\n0 0 0 1\n1 0 0 1\n0 1 0 1\n3 0 1 2\n";
    EXPECT_TRUE(loadMeshFromMemory(ply, "plain.ply").at(0).colors.empty());
}

TEST(VertexColorsLoaders, PlyColourErrorsNameTheLine)
{
    const std::string head = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                             "property float z\n";
    const std::string tail = "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
    EXPECT_TRUE(mentions(errorOf([&] {
                             loadMeshFromMemory(head + "property float red\nproperty float green\nproperty float blue\n" +
                                                    tail + "0 0 0 1 1 1\n1 0 0 1 -1 1\n0 1 0 1 1 1\n3 0 1 2\n",
                                                "negative.ply");
                         }),
                         {"negative.ply:", "colour is negative"}));
    // Signed integers are normalised too (by 127 for char): a negative one is refused.
    EXPECT_TRUE(mentions(errorOf([&] {
                             loadMeshFromMemory(head + "property char red\nproperty char green\nproperty char blue\n" +
                                                    tail + "0 0 0 1 1 1\n1 0 0 1 1 1\n0 1 0 1 -1 1\n3 0 1 2\n",
                                                "char.ply");
                         }),
                         {"char.ply:", "colour is negative"}));
}

// One or two of red green blue make no colour: skipped like any other
// property (files that had them loaded before colours were read still do).
TEST(VertexColorsLoaders, PlyPartialColoursAreSkipped)
{
    const std::string ply = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                            "property float z\nproperty uchar red\nproperty uchar green\nelement face 1\n"
                            "property list uchar int vertex_indices\nend_header\n0 0 0 1 1\n1 0 0 1 1\n0 1 0 1 1\n3 0 1 2\n";
    EXPECT_TRUE(loadMeshFromMemory(ply, "partial.ply").at(0).colors.empty());
    const std::vector<Mesh> ushort = loadMeshFromMemory(
        "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
        "property ushort red\nproperty ushort green\nproperty ushort blue\nelement face 1\n"
        "property list uchar int vertex_indices\nend_header\n0 0 0 65535 0 0\n1 0 0 0 65535 0\n0 1 0 0 0 0\n3 0 1 2\n",
        "ushort.ply");
    expectColors(ushort.at(0), {{1, 0, 0}, {0, 1, 0}, {0, 0, 0}}, "ushort.ply");
}

TEST(VertexColorsLoaders, ObjVertexColours)
{
    const std::vector<Mesh> meshes =
        loadMeshFromMemory("v 0 0 0 1 0 0.5\nv 1 0 0 0 1 0\nv 0 1 0 0.25 0.25 1\nv 1 1 0 0 0 0\nf 1 2 3\nf 2 4 3\n",
                           "colours.obj");
    ASSERT_EQ(meshes.size(), 1u);
    expectColors(meshes[0], {{1, 0, 0.5f}, {0, 1, 0}, {0.25f, 0.25f, 1}, {0, 0, 0}}, "colours.obj");
    // "v x y z w" is not a colour; a file where some vertices lack one has none.
    EXPECT_TRUE(loadMeshFromMemory("v 0 0 0 1\nv 1 0 0 1\nv 0 1 0 1\nf 1 2 3\n", "w.obj").at(0).colors.empty());
    EXPECT_TRUE(
        loadMeshFromMemory("v 0 0 0 1 0 0\nv 1 0 0\nv 0 1 0 1 1 1\nf 1 2 3\n", "some.obj").at(0).colors.empty());
    EXPECT_TRUE(mentions(errorOf([] { loadMeshFromMemory("v 0 0 0 1 -1 0\nv 1 0 0\nf 1 2 1\n", "neg.obj"); }),
                         {"neg.obj:1", "vertex colour is negative"}));
}

// A position split by its normals (two faces, two normals) keeps its colour
// in each of its vertices.
TEST(VertexColorsLoaders, ObjColoursFollowVerticesSplitByNormal)
{
    const std::vector<Mesh> meshes = loadMeshFromMemory("v 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 0 1 0 0 0 1\nv 1 1 0 1 1 0\n"
                                                        "vn 0 0 1\nvn 0 1 1\nf 1//1 2//1 3//1\nf 2//2 4//2 3//2\n",
                                                        "split.obj");
    const Mesh& m = meshes.at(0);
    ASSERT_EQ(m.positions.size(), 6u); // 2 and 3 split
    const glm::vec3 byPosition[] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}};
    const glm::vec3 corners[] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
    ASSERT_EQ(m.colors.size(), m.positions.size());
    for (std::size_t i = 0; i < m.positions.size(); ++i)
        for (int p = 0; p < 4; ++p) {
            if (m.positions[i] == corners[p]) {
                EXPECT_EQ(m.colors[i], byPosition[p]) << "vertex " << i;
            }
        }
}

// Colours follow the vertices into each group's mesh (mesh_split.h) and
// into the vertices a repaired normal splits off (normal_repair.h).
TEST(VertexColorsLoaders, ObjColoursFollowGroupsAndRepairedNormals)
{
    const std::string positions = "v 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 0 1 0 0 0 1\nv 1 1 0 1 1 0\n";
    const glm::vec3 colourAt[] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}};
    const glm::vec3 corner[] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
    const auto expectCornerColours = [&](const Mesh& m) {
        ASSERT_EQ(m.colors.size(), m.positions.size()) << m.name;
        for (std::size_t i = 0; i < m.positions.size(); ++i)
            for (int p = 0; p < 4; ++p)
                if (m.positions[i] == corner[p]) {
                    EXPECT_EQ(m.colors[i], colourAt[p]) << m.name << " vertex " << i;
                }
    };
    const std::vector<Mesh> groups =
        loadMeshFromMemory(positions + "g first\nf 1 2 3\ng second\nf 2 4 3\n", "groups.obj");
    ASSERT_EQ(groups.size(), 2u);
    for (const Mesh& m : groups) expectCornerColours(m);
    EXPECT_EQ(groups[1].positions.size(), 3u); // only the vertices it uses

    // Vertex 2's normal is zero: its corners get averaged normals, and a
    // corner whose normal differs gets a copy of the vertex, colour and all.
    const std::vector<Mesh> repaired = loadMeshFromMemory(
        positions + "v 1 0 1 0.5 0.5 0.5\nvn 0 0 1\nvn 0 0 0\nf 1//1 2//2 3//1\nf 2//2 5//1 4//1\n", "zero.obj");
    ASSERT_EQ(repaired.size(), 1u);
    const Mesh& m = repaired[0];
    ASSERT_EQ(m.colors.size(), m.positions.size());
    for (std::size_t i = 0; i < m.positions.size(); ++i) {
        if (m.positions[i] == glm::vec3(1, 0, 0)) {
            EXPECT_EQ(m.colors[i], glm::vec3(0, 1, 0)) << "vertex " << i;
        }
        if (m.positions[i] == glm::vec3(1, 0, 1)) {
            EXPECT_EQ(m.colors[i], glm::vec3(0.5f)) << "vertex " << i;
        }
    }
}

// One triangle with COLOR_0 as floats (VEC3) or normalised unsigned bytes
// (VEC4, alpha ignored), with or without a material whose base colour
// factor multiplies it (a dielectric: glTF's default metallic, 1, would make
// kd, and so the colours, zero).
std::string coloredGltf(bool bytes, bool material)
{
    std::string buffer;
    phongrast::testing::appendBytes(buffer, std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    if (bytes) phongrast::testing::appendBytes(buffer, std::vector<std::uint8_t>{255, 0, 51, 7, 0, 255, 102, 9, 128, 64, 0, 0});
    else phongrast::testing::appendBytes(buffer, std::vector<glm::vec3>{{1, 0, 0.2f}, {0, 1, 0.4f}, {0.5f, 0.25f, 0}});
    const std::string colorAccessor = bytes ? R"({"bufferView": 1, "componentType": 5121, "normalized": true, "count": 3, "type": "VEC4"})"
                                            : R"({"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC3"})";
    std::string json = R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
 "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "COLOR_0": 1})";
    if (material) json += R"(, "material": 0)";
    json += "}]}],";
    if (material) json += R"( "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [0.5, 1, 0.25, 1], "metallicFactor": 0}}],)";
    json += R"( "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}, )" + colorAccessor +
            R"(], "bufferViews": [{"buffer": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": )" +
            std::to_string(buffer.size() - 36) + R"(}], "buffers": [{"byteLength": )" + std::to_string(buffer.size()) +
            R"(, "uri": ")" + phongrast::testing::dataUri(buffer) + R"("}]})";
    return json;
}

TEST(VertexColorsLoaders, GltfColor0)
{
    expectColors(loadMeshFromMemory(coloredGltf(false, false), "float.gltf").at(0),
                 {{1, 0, 0.2f}, {0, 1, 0.4f}, {0.5f, 0.25f, 0}}, "float.gltf");
    expectColors(loadMeshFromMemory(coloredGltf(true, false), "ubyte.gltf").at(0),
                 {{1, 0, 0.2f}, {0, 1, 0.4f}, {128 / 255.0f, 64 / 255.0f, 0}}, "ubyte.gltf");
    // The base colour is baseColorFactor times COLOR_0 (glTF 3.9.2).
    expectColors(loadMeshFromMemory(coloredGltf(false, true), "factor.gltf").at(0),
                 {{0.5f, 0, 0.05f}, {0, 1, 0.1f}, {0.25f, 0.25f, 0}}, "factor.gltf");
}

// Loaded colours render: the OBJ file's vertex colours tint the image (and
// the fast renderer agrees with the reference).
// COLOR_0 on a metal (glTF's default metallicFactor is 1): the colours tint
// only the diffuse part, which a metal lacks, and the loader says so.
TEST(VertexColorsLoaders, GltfColoursOnAMetalAreAWarning)
{
    std::string metal = coloredGltf(false, true);
    const std::string dielectric = R"("metallicFactor": 0)";
    const std::size_t at = metal.find(dielectric);
    ASSERT_NE(at, std::string::npos);
    metal.replace(at, dielectric.size(), R"("metallicFactor": 0.5)");
    std::vector<LoadWarning> warnings;
    LoadOptions options;
    options.warnings = &warnings;
    loadMeshFromMemory(metal, "metal.gltf", nullptr, options);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_EQ(warnings[0].feature, "vertex colours on a metallic material");
    warnings.clear();
    loadMeshFromMemory(coloredGltf(false, true), "dielectric.gltf", nullptr, options);
    EXPECT_TRUE(warnings.empty());
}

TEST(VertexColorsLoaders, LoadedColoursReachTheImage)
{
    Scene s;
    s.meshes = loadMeshFromMemory("v -1 -1 0 1 0 0\nv 1 -1 0 1 0 0\nv 0 1 0 1 0 0\nf 1 2 3\n", "red.obj");
    const RenderOptions o = test::smallOptions(32, 32);
    const Framebuffer ref = test::render(s, o);
    Framebuffer fast;
    Renderer(o).render(s, fast);
    EXPECT_TRUE(phongrast::testing::sameImage(ref, fast, 1));
    ASSERT_NE(ref.triangleId[ref.index(16, 16)], 0u);
    const glm::vec3 c = pixel(ref, 16, 16);
    EXPECT_GT(c.r, c.g + 0.1f); // green and blue get the specular term only
    EXPECT_GT(c.r, c.b + 0.1f);
}

} // namespace

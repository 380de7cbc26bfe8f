// Real-asset features of the loaders (issue 19): OBJ materials and groups,
// concave and degenerate polygons, repaired normals, glTF cameras, material
// mapping and required extensions, and the warnings channel (API, CLI, C
// API). Small files of our own: tests/data/assets/ and glTF written here.
// Colours are checked against the Phong equation with known lighting;
// coverage against the polygon's own area.
#include "cli_fixture.h"
#include "error_matchers.h"
#include "gltf_writer.h"
#include "reference_test_util.h"

#include "phongrast/error.h"
#include "phongrast/load_scene.h"
#include "phongrast/phongrast_c.h"
#include "phongrast/render.h"
#include "scene/gltf_material.h"
#include "scene/polygon_triangulation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

using namespace phongrast;
using phongrast::testing::errorOf;
using phongrast::testing::mentions;

namespace {

std::string assetPath(const std::string& name)
{
    return std::string(PHONGRAST_SOURCE_DIR) + "/tests/data/assets/" + name;
}

std::string writeTemp(const std::string& name, const std::string& bytes)
{
    const std::string path = ::testing::TempDir() + "phongrast_assets_" + name;
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
}

// The loader's warnings of one load.
struct Loaded {
    std::vector<Mesh> meshes;
    std::vector<LoadWarning> warnings;
};

Loaded loadWithWarnings(const std::string& path)
{
    Loaded l;
    l.meshes = loadMeshFile(path, LoadOptions{.warnings = &l.warnings});
    return l;
}

const LoadWarning* findWarning(const std::vector<LoadWarning>& ws, const std::string& feature)
{
    for (const LoadWarning& w : ws)
        if (w.feature == feature) return &w;
    return nullptr;
}

// Twice the signed area of a 2D triangle of the xy plane.
double area2(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c)
{
    return double(b.x - a.x) * double(c.y - a.y) - double(b.y - a.y) * double(c.x - a.x);
}

// An orthographic camera at z = 5 looking down -Z, orthoHeight world units
// high; one directional light towards +Z of intensity 1; ambient ia.
Scene lit(std::vector<Mesh> meshes, float orthoHeight, float ia)
{
    Scene s;
    s.meshes = std::move(meshes);
    Camera c;
    c.eye = {0, 0, 5};
    c.target = {0, 0, 0};
    c.projection = Projection::Orthographic;
    c.orthoHeight = orthoHeight;
    c.near = 0.1f;
    c.far = 20.0f;
    s.camera = c;
    Lighting l;
    l.ambient = glm::vec3(ia);
    l.directionals.push_back(DirectionalLight{{0, 0, 1}, glm::vec3(1.0f), Space::World});
    s.lighting = l;
    return s;
}

glm::vec3 pixel(const Framebuffer& fb, int x, int y)
{
    const std::size_t i = fb.index(x, y) * 3;
    return {fb.color[i], fb.color[i + 1], fb.color[i + 2]};
}

int covered(const Framebuffer& fb)
{
    int n = 0;
    for (std::uint32_t id : fb.triangleId) n += id != 0;
    return n;
}

} // namespace

// ---- polygons ---------------------------------------------------------------

// Ear clipping: n - 2 triangles, each turning as the face does, whose areas
// add up to the polygon's (no overlap, no gap), for concave faces in any
// plane orientation; convex faces keep the fan.
TEST(PolygonTriangulation, ConcaveFacesAreCutIntoTheirOwnArea)
{
    const std::vector<glm::vec3> u = {{-2, -2, 0}, {2, -2, 0}, {2, 2, 0}, {1, 2, 0},
                                      {1, -1, 0}, {-1, -1, 0}, {-1, 2, 0}, {-2, 2, 0}};
    for (bool clockwise : {false, true}) {
        std::vector<glm::vec3> face = u;
        if (clockwise) std::reverse(face.begin(), face.end());
        std::vector<std::array<std::uint32_t, 3>> tris;
        EXPECT_EQ(triangulatePolygon(face, tris), PolygonProblem::None);
        ASSERT_EQ(tris.size(), face.size() - 2);
        double total = 0;
        for (const auto& t : tris) {
            const double a = area2(face[t[0]], face[t[1]], face[t[2]]) / 2;
            EXPECT_GT(clockwise ? -a : a, 0.0) << "a triangle turns against the face";
            total += std::abs(a);
        }
        EXPECT_DOUBLE_EQ(total, 10.0); // 4 x 4 less the 2 x 3 notch
    }
    // The same U in the plane x = 3, seen from +X: the dominant-axis projection.
    std::vector<glm::vec3> side;
    for (const glm::vec3& p : u) side.push_back({3.0f, p.x, p.y});
    std::vector<std::array<std::uint32_t, 3>> tris;
    EXPECT_EQ(triangulatePolygon(side, tris), PolygonProblem::None);
    for (const auto& t : tris) {
        const glm::vec3 n = glm::cross(side[t[1]] - side[t[0]], side[t[2]] - side[t[0]]);
        EXPECT_GT(n.x, 0.0f);
    }
    // Convex: the fan around corner 0, as before.
    const std::vector<glm::vec3> square = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    tris.clear();
    EXPECT_EQ(triangulatePolygon(square, tris), PolygonProblem::None);
    ASSERT_EQ(tris.size(), 2u);
    EXPECT_EQ(tris[0], (std::array<std::uint32_t, 3>{0, 1, 2}));
    EXPECT_EQ(tris[1], (std::array<std::uint32_t, 3>{0, 2, 3}));
}

// A ring cut open along a doubled edge (what LightWave writes: assimp's
// concave_polygon.obj is one): the bridge edges coincide, which is not a
// self-intersection, and the hole stays empty.
TEST(PolygonTriangulation, ARingWithABridgeKeepsItsHole)
{
    std::vector<glm::vec3> ring;
    const int k = 16;
    for (int i = 0; i <= k; ++i) { // outer, counter-clockwise, back to its start
        const double a = 2 * std::numbers::pi * i / k;
        ring.push_back({float(2 * std::cos(a)), float(2 * std::sin(a)), 0});
    }
    for (int i = k; i >= 0; --i) { // inner, clockwise
        const double a = 2 * std::numbers::pi * i / k;
        ring.push_back({float(std::cos(a)), float(std::sin(a)), 0});
    }
    // The closing edge (inner start to outer start) runs back along the bridge.
    std::vector<std::array<std::uint32_t, 3>> tris;
    EXPECT_EQ(triangulatePolygon(ring, tris), PolygonProblem::None);
    double total = 0;
    for (const auto& t : tris) total += std::abs(area2(ring[t[0]], ring[t[1]], ring[t[2]])) / 2;
    const double polygonArea = 0.5 * k * (4 - 1) * std::sin(2 * std::numbers::pi / k); // two regular 16-gons
    EXPECT_NEAR(total, polygonArea, 1e-4);
}

TEST(PolygonTriangulation, DegenerateFacesFallBackToTheFanAndSayWhy)
{
    std::vector<std::array<std::uint32_t, 3>> tris;
    const std::vector<glm::vec3> line = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}};
    EXPECT_EQ(triangulatePolygon(line, tris), PolygonProblem::ZeroArea);
    EXPECT_EQ(tris.size(), 2u);
    tris.clear();
    const std::vector<glm::vec3> bowtie = {{0, 0, 0}, {2, 2, 0}, {2, 0, 0}, {0, 1, 0}};
    EXPECT_EQ(triangulatePolygon(bowtie, tris), PolygonProblem::SelfIntersecting);
    ASSERT_EQ(tris.size(), 2u);
    EXPECT_EQ(tris[0], (std::array<std::uint32_t, 3>{0, 1, 2}));
}

// The U of concave_u.obj drawn: its notch is background, its arms and base
// drawn, and the pixels covered are its area (10 of the view's 25).
TEST(LoadObj, ConcaveFaceRendersWithItsNotchEmpty)
{
    const Loaded l = loadWithWarnings(assetPath("concave_u.obj"));
    EXPECT_TRUE(l.warnings.empty());
    ASSERT_EQ(l.meshes.size(), 1u);
    EXPECT_EQ(l.meshes[0].triangles.size(), 6u);
    const int w = 40;
    const Framebuffer fb = test::render(lit(l.meshes, 5.0f, 0.2f), test::smallOptions(w, w));
    // World (x, y) -> pixel: 8 pixels per unit, y down.
    const auto at = [&](float x, float y) { return fb.triangleId[fb.index(int((x + 2.5f) * 8), int((2.5f - y) * 8))]; };
    EXPECT_EQ(at(0, 1), 0u) << "the notch is filled";
    EXPECT_EQ(at(0, 0), 0u);
    EXPECT_NE(at(0, -1.5f), 0u);
    EXPECT_NE(at(-1.5f, 1.5f), 0u);
    EXPECT_NE(at(1.5f, 1.5f), 0u);
    EXPECT_EQ(covered(fb), 10 * 64); // edges on pixel boundaries: exact
}

TEST(LoadObj, DegenerateAndSelfIntersectingFacesAreWarnedAbout)
{
    const std::string path = assetPath("bad_polygons.obj");
    const Loaded l = loadWithWarnings(path);
    ASSERT_EQ(l.meshes.size(), 1u);
    EXPECT_EQ(l.meshes[0].triangles.size(), 5u); // 1 + 2 + 2: the fan fallback
    ASSERT_EQ(l.warnings.size(), 2u);
    EXPECT_EQ(describe(l.warnings[0]),
              path + ":15: polygon without area: its corners lie on one line or its halves cancel; triangulated as a fan");
    EXPECT_EQ(describe(l.warnings[1]),
              path + ":16: self-intersecting polygon: its edges cross; triangulated as a fan around its first corner");
    EXPECT_TRUE(mentions(errorOf([&] { loadMeshFile(path, LoadOptions{.strict = true}); }),
                         {path + ":15: polygon without area: ", "(strict loading: warnings are errors)"}));
}

// ---- OBJ materials and groups -----------------------------------------------

TEST(LoadObj, MaterialsAndGroupsBecomeNamedMeshes)
{
    const std::string path = assetPath("two_materials.obj");
    const Loaded l = loadWithWarnings(path);
    ASSERT_EQ(l.meshes.size(), 2u);
    const Mesh& left = l.meshes[0];
    EXPECT_EQ(left.name, "two_materials.obj: panels/left [matte red]");
    EXPECT_EQ(left.positions.size(), 4u); // only its own vertices
    EXPECT_EQ(left.triangles.size(), 2u);
    EXPECT_EQ(left.material.ka, glm::vec3(0.1f));
    EXPECT_EQ(left.material.kd, glm::vec3(0.2f, 0.4f, 0.6f));
    EXPECT_EQ(left.material.ks, glm::vec3(0.0f)); // illum 1
    EXPECT_EQ(left.material.ke, glm::vec3(0.05f, 0, 0));
    const Mesh& right = l.meshes[1];
    EXPECT_EQ(right.name, "two_materials.obj: panels/right [shiny]");
    EXPECT_EQ(right.material.kd, glm::vec3(0.5f, 0.5f, 0.25f));
    EXPECT_EQ(right.material.ka, 0.1f * glm::vec3(0.5f, 0.5f, 0.25f)); // no Ka
    EXPECT_EQ(right.material.ks, glm::vec3(0.3f, 0.2f, 0.1f));
    EXPECT_EQ(right.material.n, 50.0f);
    const std::string mtl = assetPath("two_materials.mtl");
    ASSERT_EQ(l.warnings.size(), 2u);
    EXPECT_EQ(describe(l.warnings[0]), mtl + ":15: transparency (d): not supported, drawn opaque");
    EXPECT_EQ(describe(l.warnings[1]), mtl + ":16: map_Kd texture: texture maps are not supported, ignored");

    // loadObj: one mesh, the quick-look material (two materials cannot be one).
    const Mesh whole = loadObj(path);
    EXPECT_EQ(whole.name, "two_materials.obj");
    EXPECT_EQ(whole.triangles.size(), 4u);
    EXPECT_EQ(whole.material.kd, glm::vec3(0.7f));
}

// The materials drawn: with Ia = 0.2 and a light of 1 along the normal, the
// left quad is ke + Ia ka + kd (no highlight, illum 1); the right one, moved
// to the centre of an odd-sized image where V = R = +Z, adds ks (R.V)^n = ks.
TEST(LoadObj, MaterialColoursAreThePhongEquationsOfTheMtl)
{
    const Loaded l = loadWithWarnings(assetPath("two_materials.obj"));
    ASSERT_EQ(l.meshes.size(), 2u);
    const int w = 33;
    const Framebuffer both = test::render(lit(l.meshes, 5.0f, 0.2f), test::smallOptions(w, w, Shading::Phong));
    const glm::vec3 left = pixel(both, 8, 16);
    const glm::vec3 wantLeft = glm::vec3(0.05f, 0, 0) + 0.2f * glm::vec3(0.1f) + glm::vec3(0.2f, 0.4f, 0.6f);
    EXPECT_LT(glm::length(left - wantLeft), 1e-5f) << left.x << " " << left.y << " " << left.z;

    Mesh shiny = l.meshes[1];
    shiny.model = glm::mat4(1.0f);
    shiny.model[3] = glm::vec4(-1.25f, 0, 0, 1);
    const glm::vec3 right = pixel(test::render(lit({shiny}, 5.0f, 0.2f), test::smallOptions(w, w, Shading::Phong)), 16, 16);
    const glm::vec3 wantRight = 0.2f * 0.1f * glm::vec3(0.5f, 0.5f, 0.25f) + glm::vec3(0.5f, 0.5f, 0.25f) + glm::vec3(0.3f, 0.2f, 0.1f);
    EXPECT_LT(glm::length(right - wantRight), 1e-5f) << right.x << " " << right.y << " " << right.z;
}

// Normals of a file without them are averaged over the whole file before it
// is cut by material: no seam where the material changes.
TEST(LoadObj, GroupsOfAFileWithoutNormalsShareTheirAveragedNormals)
{
    const std::string path = writeTemp("fold.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv -1 0 0.2\ng a\nf 1 2 3\ng b\nf 1 3 4\n");
    const std::vector<Mesh> meshes = loadMeshFile(path);
    ASSERT_EQ(meshes.size(), 2u);
    const auto normalAt = [](const Mesh& m, const glm::vec3& p) {
        for (std::size_t i = 0; i < m.positions.size(); ++i)
            if (m.positions[i] == p) return m.normals.at(i);
        return glm::vec3(0.0f);
    };
    const glm::vec3 a = normalAt(meshes[0], {0, 0, 0}), b = normalAt(meshes[1], {0, 0, 0});
    EXPECT_LT(glm::length(a - b), 1e-6f);
    EXPECT_GT(a.x, 0.0f); // tilted by the second face, not face 1's +Z
}

TEST(LoadObj, MissingOrUndefinedMaterialsAreWarningsNotErrors)
{
    const std::string path = writeTemp("missing_mtl.obj", "mtllib nowhere.mtl\nusemtl red\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    const Loaded l = loadWithWarnings(path);
    ASSERT_EQ(l.meshes.size(), 1u);
    EXPECT_EQ(l.meshes[0].material.kd, glm::vec3(0.7f));
    ASSERT_EQ(l.warnings.size(), 2u);
    EXPECT_EQ(l.warnings[0].feature, "missing mtllib file");
    EXPECT_EQ(l.warnings[0].where, "1");
    EXPECT_EQ(l.warnings[1].feature, "undefined material");
    EXPECT_TRUE(mentions(errorOf([&] { loadMeshFile(path, LoadOptions{.strict = true}); }), {path + ":1: missing mtllib file"}));

    // A library's name may hold spaces; bad coefficients are errors with the .mtl's line.
    writeTemp("with space.mtl", "newmtl red\nKd 1 0 0\n");
    const std::string spaced = writeTemp("spaced.obj", "mtllib phongrast_assets_with space.mtl\nusemtl red\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    EXPECT_EQ(loadMeshFile(spaced)[0].material.kd, glm::vec3(1, 0, 0));
    const std::string badMtl = writeTemp("bad.mtl", "newmtl red\nKd 1 -1 0\n");
    const std::string bad = writeTemp("bad_mtl.obj", "mtllib phongrast_assets_bad.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    EXPECT_TRUE(mentions(errorOf([&] { loadMeshFile(bad); }), {badMtl + ":2: Kd value -1 is outside 0"}));
}

TEST(LoadObj, Utf16IsRefusedByNameAndAUtf8MarkIsSkipped)
{
    const std::string triangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    EXPECT_EQ(loadObj(writeTemp("bom.obj", "\xEF\xBB\xBF" + triangle)).triangles.size(), 1u);
    const std::string utf16 = writeTemp("utf16.obj", std::string("\xFE\xFF\0v", 4));
    EXPECT_EQ(errorOf([&] { loadObj(utf16); }), utf16 + ":1: UTF-16 text is not supported (OBJ files are read as ASCII or UTF-8)");
}

// ---- repaired normals ---------------------------------------------------------

// The zero normal of the fold's edge vertex becomes, at each corner, the
// normal that corner would have had without normals: at a 90-degree fold
// (sharper than the 45-degree crease) each face's own.
TEST(RepairedNormals, ObjZeroNormalTakesTheAveragedNormalOfEachCorner)
{
    const std::string path = assetPath("zero_normal.obj");
    const Loaded l = loadWithWarnings(path);
    ASSERT_EQ(l.meshes.size(), 1u);
    const Mesh& m = l.meshes[0];
    ASSERT_EQ(m.triangles.size(), 2u);
    ASSERT_EQ(m.normals.size(), m.positions.size());
    const glm::vec3 faceNormal[2] = {{0, 0, 1}, {1, 0, 0}};
    for (int t = 0; t < 2; ++t)
        for (int k = 0; k < 3; ++k) {
            const glm::vec3 n = m.normals[m.triangles[t][k]];
            EXPECT_LT(glm::length(n - faceNormal[t]), 1e-6f) << "triangle " << t << " corner " << k;
        }
    ASSERT_EQ(l.warnings.size(), 1u);
    EXPECT_EQ(describe(l.warnings[0]), path + ":9: zero-length normal: replaced by the averaged normal of its corners");
    EXPECT_TRUE(mentions(errorOf([&] { loadMeshFile(path, LoadOptions{.strict = true}); }), {path + ":9: zero-length normal"}));
}

TEST(RepairedNormals, PlyAndGltfZeroNormalsAreRepairedToo)
{
    const Loaded ply = loadWithWarnings(assetPath("zero_normal.ply"));
    ASSERT_EQ(ply.meshes.size(), 1u);
    for (const glm::vec3& n : ply.meshes[0].normals) EXPECT_LT(glm::length(n - glm::vec3(0, 0, 1)), 1e-6f);
    ASSERT_EQ(ply.warnings.size(), 1u);
    EXPECT_EQ(ply.warnings[0].where, "vertex 2");

    std::string buffer;
    phongrast::testing::appendBytes(buffer, std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    phongrast::testing::appendBytes(buffer, std::vector<glm::vec3>{{0, 0, 1}, {0, 0, 0}, {0, 0, 1}});
    const std::string gltf = R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
 "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}}]}],
 "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
               {"bufferView": 0, "byteOffset": 36, "componentType": 5126, "count": 3, "type": "VEC3"}],
 "bufferViews": [{"buffer": 0, "byteLength": 72}],
 "buffers": [{"byteLength": 72, "uri": ")" + phongrast::testing::dataUri(buffer) + R"("}]})";
    const Loaded g = loadWithWarnings(writeTemp("zero_normal.gltf", gltf));
    ASSERT_EQ(g.meshes.size(), 1u);
    for (const glm::vec3& n : g.meshes[0].normals) EXPECT_LT(glm::length(n - glm::vec3(0, 0, 1)), 1e-6f);
    ASSERT_EQ(g.warnings.size(), 1u);
    EXPECT_EQ(g.warnings[0].where, "mesh 0 primitive 0 NORMAL: element 1");
}

// ---- glTF ----------------------------------------------------------------------

namespace {

// A 2 x 2 quad facing +Z at the origin (mesh 0), with the given nodes after
// node 0 (which draws it), cameras, materials and top-level members.
std::string quadGltf(const std::string& moreNodes, const std::string& cameras, const std::string& material = "",
                     const std::string& top = "")
{
    std::string buffer;
    phongrast::testing::appendBytes(buffer, std::vector<glm::vec3>{{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}});
    phongrast::testing::appendBytes(buffer, std::vector<std::uint8_t>{0, 1, 2, 0, 2, 3});
    std::string nodes = R"([{"mesh": 0})" + moreNodes + "]";
    std::string roots = "[0";
    int count = 1;
    // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) about "," + string.
    for (std::size_t at = moreNodes.find('{'); at != std::string::npos; at = moreNodes.find('{', at + 1))
        roots.append(",").append(std::to_string(count++));
    roots += "]";
    std::string text = R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": )" + roots + R"(}], "nodes": )" + nodes;
    text += R"(, "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1)";
    text += material.empty() ? "}]}]" : R"(, "material": 0}]}], "materials": [)" + material + "]";
    if (!cameras.empty()) text += R"(, "cameras": )" + cameras;
    text += R"(, "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3"},
               {"bufferView": 1, "componentType": 5121, "count": 6, "type": "SCALAR"}],
 "bufferViews": [{"buffer": 0, "byteLength": 48}, {"buffer": 0, "byteOffset": 48, "byteLength": 6}],
 "buffers": [{"byteLength": 54, "uri": ")" + phongrast::testing::dataUri(buffer) + R"("}])" + top + "}";
    return text;
}

const std::string kCameraNodes =
    R"(, {"camera": 0, "translation": [0, 0, 5]}, {"camera": 1, "translation": [0, 0, -5], "rotation": [0, 1, 0, 0]})";
const std::string kCameras = R"([{"type": "perspective", "perspective": {"yfov": 0.8, "znear": 0.1}},
  {"type": "orthographic", "orthographic": {"xmag": 2, "ymag": 2, "znear": 0.5, "zfar": 50}}])";

} // namespace

TEST(LoadGltf, TheFirstCameraIsTheScenesAndAnotherCanBePicked)
{
    const std::string path = writeTemp("cameras.gltf", quadGltf(kCameraNodes, kCameras));
    const Scene first = loadScene(path, 32, 32);
    ASSERT_TRUE(first.camera.has_value());
    const Camera& p = *first.camera;
    EXPECT_EQ(p.projection, Projection::Perspective);
    EXPECT_EQ(p.eye, glm::vec3(0, 0, 5));
    EXPECT_EQ(p.target, glm::vec3(0, 0, 4));
    EXPECT_EQ(p.up, glm::vec3(0, 1, 0));
    EXPECT_FLOAT_EQ(p.fovyDegrees, float(0.8 * 180 / std::numbers::pi));
    EXPECT_FLOAT_EQ(p.near, 0.1f);
    EXPECT_FLOAT_EQ(p.far, (5.0f + std::sqrt(2.0f)) * 1.01f); // infinite: just past the bounding sphere

    const Scene second = loadScene(path, 32, 32, LoadOptions{.gltfCamera = 1});
    ASSERT_TRUE(second.camera.has_value());
    const Camera& o = *second.camera;
    EXPECT_EQ(o.projection, Projection::Orthographic);
    EXPECT_LT(glm::length(o.eye - glm::vec3(0, 0, -5)), 1e-6f);
    EXPECT_LT(glm::length(o.target - glm::vec3(0, 0, -4)), 1e-6f); // turned half a turn about +Y
    EXPECT_FLOAT_EQ(o.orthoHeight, 4.0f);
    EXPECT_FLOAT_EQ(o.near, 0.5f);
    EXPECT_FLOAT_EQ(o.far, 50.0f);

    EXPECT_FALSE(loadScene(path, 32, 32, LoadOptions{.gltfCamera = LoadOptions::kQuickLookCamera}).camera);
    EXPECT_TRUE(mentions(errorOf([&] { loadScene(path, 32, 32, LoadOptions{.gltfCamera = 2}); }),
                         {path + ": camera 2 asked for", "the scene has 2 camera nodes"}));
    // Not a scene: loadMeshFile has no camera to give.
    EXPECT_EQ(loadMeshFile(path).size(), 1u);
}

// What the cameras see: the orthographic one a 2 x 2 quad in a view 4 high
// (a quarter of the image, exactly), the perspective one the quad's pixel
// centres inside 5 tan(0.4) of the axis.
TEST(LoadGltf, CamerasFrameTheSceneAsTheyDescribeIt)
{
    const std::string path = writeTemp("cameras_render.gltf", quadGltf(kCameraNodes, kCameras));
    const int w = 32;
    const Framebuffer ortho = test::render(loadScene(path, w, w, LoadOptions{.gltfCamera = 1}), test::smallOptions(w, w));
    EXPECT_EQ(covered(ortho), w * w / 4);
    const Framebuffer persp = test::render(loadScene(path, w, w), test::smallOptions(w, w));
    const double half = 5 * std::tan(0.4);
    int inside = 0;
    for (int i = 0; i < w; ++i) inside += std::abs(((i + 0.5) / (w / 2.0) - 1) * half) < 1;
    EXPECT_EQ(covered(persp), inside * inside);
}

TEST(GltfMaterial, RoughnessAndMetallicMapToExponentAndSpecular)
{
    EXPECT_FLOAT_EQ(exponentOfRoughness(1.0f), 1.0f);
    EXPECT_FLOAT_EQ(exponentOfRoughness(0.5f), 7.5f);
    EXPECT_FLOAT_EQ(exponentOfRoughness(0.3f), float((2 / (0.0081) - 2) / 4));
    EXPECT_FLOAT_EQ(exponentOfRoughness(0.0f), 4096.0f);
    // A rough metal: no Lambert part, its base colour as F0 (1.5 F0, clamped).
    const Material metal = phongOf(GltfMetallicRoughness{{0.8f, 0.6f, 0.2f}, 1.0f, 1.0f, {0, 0, 0}, 1.0f});
    EXPECT_EQ(metal.kd, glm::vec3(0.0f));
    EXPECT_LT(glm::length(metal.ks - glm::vec3(1.0f, 0.9f, 0.3f)), 1e-6f);
    EXPECT_EQ(metal.ka, 0.1f * glm::vec3(0.8f, 0.6f, 0.2f));
    // A dielectric of roughness 0.5: kd = base, ks = 0.04 (7.5 + 2) / 2.
    const Material plastic = phongOf(GltfMetallicRoughness{{0.5f, 0.5f, 0.5f}, 0.0f, 0.5f, {1, 0, 0}, 3.0f});
    EXPECT_EQ(plastic.kd, glm::vec3(0.5f));
    EXPECT_FLOAT_EQ(plastic.ks.x, 0.19f);
    EXPECT_EQ(plastic.ke, glm::vec3(3, 0, 0));
}

TEST(LoadGltf, MaterialExtensionsAndTexturesAreReadOrWarnedAbout)
{
    const std::string material = R"({"pbrMetallicRoughness": {"baseColorFactor": [0.5, 0.5, 0.5, 1], "metallicFactor": 0,
      "roughnessFactor": 0.5, "baseColorTexture": {"index": 0}}, "emissiveFactor": [0.25, 0, 0],
      "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 4}, "KHR_materials_clearcoat": {}}})";
    const std::string path = writeTemp("material.gltf",
                                       quadGltf("", "", material,
                                                R"(, "textures": [{}], "extensionsUsed": ["KHR_materials_emissive_strength",
                                                   "KHR_materials_clearcoat"])"));
    const Loaded l = loadWithWarnings(path);
    ASSERT_EQ(l.meshes.size(), 1u);
    EXPECT_EQ(l.meshes[0].material.ke, glm::vec3(1, 0, 0));
    EXPECT_FLOAT_EQ(l.meshes[0].material.n, 7.5f);
    const LoadWarning* texture = findWarning(l.warnings, "texture");
    ASSERT_NE(texture, nullptr);
    EXPECT_EQ(texture->where, "materials[0].pbrMetallicRoughness.baseColorTexture");
    EXPECT_NE(findWarning(l.warnings, "KHR_materials_clearcoat"), nullptr);

    const std::string sg = R"({"extensions": {"KHR_materials_pbrSpecularGlossiness": {"diffuseFactor": [0.2, 0.4, 0.6, 1],
      "specularFactor": [0.1, 0.1, 0.1], "glossinessFactor": 0.5}}})";
    const Loaded s = loadWithWarnings(writeTemp("specgloss.gltf", quadGltf("", "", sg)));
    EXPECT_EQ(s.meshes[0].material.kd, glm::vec3(0.2f, 0.4f, 0.6f));
    EXPECT_FLOAT_EQ(s.meshes[0].material.n, 7.5f);
    EXPECT_FLOAT_EQ(s.meshes[0].material.ks.x, 0.475f);
}

// A required extension we cannot read is named, before tinygltf's accessor
// errors (a Draco primitive's accessors have no bufferView).
TEST(LoadGltf, UnsupportedRequiredExtensionsAreRefusedByName)
{
    const std::string draco = R"({"asset": {"version": "2.0"}, "extensionsUsed": ["KHR_draco_mesh_compression"],
 "extensionsRequired": ["KHR_draco_mesh_compression"], "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
 "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "extensions": {"KHR_draco_mesh_compression":
   {"bufferView": 0, "attributes": {"POSITION": 0}}}}]}],
 "accessors": [{"componentType": 5126, "count": 3, "type": "VEC3"}], "bufferViews": [{"buffer": 0, "byteLength": 4}],
 "buffers": [{"byteLength": 4, "uri": "data:application/octet-stream;base64,AAAAAA=="}]})";
    const std::string path = writeTemp("draco.gltf", draco);
    EXPECT_EQ(errorOf([&] { loadGltf(path); }), path + ": requires KHR_draco_mesh_compression, which is not supported");
    const std::string other = writeTemp("other.gltf", quadGltf("", "", "", R"(, "extensionsRequired": ["EXT_unknown_thing"])"));
    EXPECT_EQ(errorOf([&] { loadGltf(other); }), other + ": requires EXT_unknown_thing, which is not supported");
    // One we read may be required.
    const std::string fine = writeTemp("fine.gltf", quadGltf("", "", "", R"(, "extensionsRequired": ["KHR_materials_emissive_strength"])"));
    EXPECT_EQ(loadGltf(fine).size(), 1u);
}

// ---- the channel: CLI and C API -------------------------------------------------

using AssetCli = phongrast::testing::Cli;

TEST_F(AssetCli, WarningsGoToStderrOnceAndStrictMakesThemErrors)
{
    const std::string obj = assetPath("two_materials.obj");
    const phongrast::testing::CliRun ok = run("render '" + obj + "' --size 16x16 -o a.png");
    EXPECT_EQ(ok.exitCode, 0) << ok.err;
    EXPECT_NE(ok.err.find("phongrast: warning: " + assetPath("two_materials.mtl") + ":16: map_Kd texture"), std::string::npos)
        << ok.err;
    const phongrast::testing::CliRun strict = run("render '" + obj + "' --size 16x16 -o b.png --strict");
    EXPECT_NE(strict.exitCode, 0);
    EXPECT_NE(strict.err.find("transparency (d): not supported, drawn opaque (strict loading"), std::string::npos) << strict.err;
    EXPECT_FALSE(fs::exists(dir / "b.png"));

    const std::string gltf = writeTemp("cli_cameras.gltf", quadGltf(kCameraNodes, kCameras));
    EXPECT_EQ(run("render '" + gltf + "' --size 16x16 -o c.png --gltf-camera 1").exitCode, 0);
    EXPECT_EQ(run("render '" + gltf + "' --size 16x16 -o c.png --gltf-camera quick-look").exitCode, 0);
    const phongrast::testing::CliRun missing = run("render '" + gltf + "' --size 16x16 -o d.png --gltf-camera 5");
    EXPECT_NE(missing.exitCode, 0);
    EXPECT_NE(missing.err.find("camera 5 asked for"), std::string::npos) << missing.err;
}

// An OBJ named without its directory (the command run beside it) reads its
// .mtl files, several on one line, and a missing one is a warning: the path
// rule compared a relative "a.mtl" with the absolute directory and refused
// them all as leading outside it.
TEST_F(AssetCli, MaterialLibrariesBesideAnObjNamedWithoutItsDirectory)
{
    const std::string face = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    std::ofstream(dir / "red.mtl") << "newmtl red\nKd 1 0 0\n";
    std::ofstream(dir / "green.mtl") << "newmtl green\nKd 0 1 0\n";
    std::ofstream(dir / "two.obj") << "mtllib red.mtl green.mtl\nmtllib red.mtl\nusemtl green\n" + face;
    std::ofstream(dir / "missing.obj") << "mtllib nowhere.mtl\n" + face;
    const phongrast::testing::CliRun two = run("render two.obj --size 16x16 -o two.png --strict");
    EXPECT_EQ(two.exitCode, 0) << two.err;
    const phongrast::testing::CliRun missing = run("render missing.obj --size 16x16 -o missing.png");
    EXPECT_EQ(missing.exitCode, 0) << missing.err;
    EXPECT_NE(missing.err.find("missing mtllib file"), std::string::npos) << missing.err;
    EXPECT_EQ(missing.err.find("leads out"), std::string::npos) << missing.err;
}

TEST(AssetCApi, LoadWarningsAreReadableAndStrictFails)
{
    const std::string path = assetPath("zero_normal.obj");
    phongrast_scene* scene = nullptr;
    ASSERT_EQ(phongrast_scene_load(path.c_str(), 16, 16, &scene), PHONGRAST_OK);
    std::size_t count = 0;
    ASSERT_EQ(phongrast_scene_load_warning_count(scene, &count), PHONGRAST_OK);
    ASSERT_EQ(count, 1u);
    const char* text = nullptr;
    ASSERT_EQ(phongrast_scene_load_warning(scene, 0, &text), PHONGRAST_OK);
    EXPECT_EQ(std::string(text), path + ":9: zero-length normal: replaced by the averaged normal of its corners");
    EXPECT_EQ(phongrast_scene_load_warning(scene, 1, &text), PHONGRAST_ERROR_INVALID_ARGUMENT);
    phongrast_scene_destroy(scene);
    scene = nullptr;
    EXPECT_EQ(phongrast_scene_load_with_flags(path.c_str(), 16, 16, PHONGRAST_LOAD_STRICT, &scene),
              PHONGRAST_ERROR_INVALID_INPUT);
    EXPECT_EQ(scene, nullptr);
    EXPECT_EQ(phongrast_scene_load_with_flags(path.c_str(), 16, 16, 8u, &scene), PHONGRAST_ERROR_INVALID_ARGUMENT);
}

// Mesh loaders (OBJ, PLY, glTF) and loadScene's dispatch: valid files load
// with the counts and values written in them; each malformed file throws
// phongrast::Error naming the file and the line (text) or byte offset
// (binary) of the problem. Small files live in tests/data; variations of
// them are written to the test's temporary directory.
#include "error_matchers.h"

#include "phongrast/error.h"
#include "phongrast/load_scene.h"
#include "scene/quick_look.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <sys/stat.h> // mkfifo

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <string>
#include <vector>

using namespace phongrast;
using phongrast::testing::errorOf;
using phongrast::testing::mentions;

namespace {

std::string dataPath(const std::string& name) { return std::string(PHONGRAST_SOURCE_DIR) + "/tests/data/" + name; }

std::string writeTemp(const std::string& name, const std::string& bytes)
{
    const std::string path = ::testing::TempDir() + "phongrast_loaders_" + name;
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
}

std::string readBytes(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void expectMaterial(const Material& m, const Material& expected)
{
    EXPECT_EQ(m.ke, expected.ke);
    EXPECT_EQ(m.ka, expected.ka);
    EXPECT_EQ(m.kd, expected.kd);
    EXPECT_EQ(m.ks, expected.ks);
    EXPECT_EQ(m.n, expected.n);
}

} // namespace

// ---- OBJ -------------------------------------------------------------------

TEST(LoadObj, PolygonsAreFanTriangulatedAndRelativeIndicesResolve)
{
    const Mesh m = loadObj(dataPath("quad_and_triangle.obj"));
    EXPECT_EQ(m.name, "quad_and_triangle.obj");
    ASSERT_EQ(m.positions.size(), 7u);
    EXPECT_EQ(m.positions[2], glm::vec3(1, 1, 0));
    EXPECT_TRUE(m.normals.empty());
    ASSERT_EQ(m.triangles.size(), 3u);
    EXPECT_EQ(m.triangles[0], glm::uvec3(0, 1, 2)); // fan around the first corner, file winding
    EXPECT_EQ(m.triangles[1], glm::uvec3(0, 2, 3));
    EXPECT_EQ(m.triangles[2], glm::uvec3(4, 5, 6)); // -3 -2 -1 after 7 vertices
    expectMaterial(m.material, quickLookMaterial());
    EXPECT_EQ(m.model, glm::mat4(1.0f));
}

TEST(LoadObj, CornersWithDifferentNormalsSplitTheirPosition)
{
    const Mesh m = loadObj(dataPath("split_normals.obj"));
    // Positions 0 and 2 are used with normals 1 and 2: each gets a second vertex.
    ASSERT_EQ(m.positions.size(), 6u);
    ASSERT_EQ(m.normals.size(), 6u);
    ASSERT_EQ(m.triangles.size(), 2u);
    EXPECT_EQ(m.triangles[0], glm::uvec3(0, 1, 2));
    EXPECT_EQ(m.triangles[1], glm::uvec3(4, 5, 3));
    EXPECT_EQ(m.normals[0], glm::vec3(0, 0, 1)); // (0, 0, 2) renormalised
    EXPECT_EQ(m.normals[3], glm::normalize(glm::vec3(0, -1, 1))); // file vertex 4, only used with normal 2
    for (std::size_t i = 0; i < m.triangles.size(); ++i)
        for (int k = 0; k < 3; ++k) {
            const unsigned v = m.triangles[i][k];
            const glm::vec3 expected = i == 0 ? glm::vec3(0, 0, 1) : glm::normalize(glm::vec3(0, -1, 1));
            EXPECT_NEAR(glm::length(m.normals[v] - expected), 0.0f, 1e-6f) << "triangle " << i << " corner " << k;
        }
    // The split vertices repeat the file's positions.
    EXPECT_EQ(m.positions[m.triangles[1][0]], glm::vec3(0, 0, 0));
    EXPECT_EQ(m.positions[m.triangles[1][1]], glm::vec3(1, 1, 0));
}

TEST(LoadObj, FacesWithAndWithoutNormalsGiveAMeshWithoutNormals)
{
    const Mesh m = loadObj(dataPath("mixed_normals.obj"));
    EXPECT_TRUE(m.normals.empty());
    EXPECT_EQ(m.positions.size(), 4u);
    ASSERT_EQ(m.triangles.size(), 2u);
    EXPECT_EQ(m.triangles[1], glm::uvec3(0, 2, 3));
}

TEST(LoadObj, AllCornerFormsAreAccepted)
{
    const std::string path = writeTemp("corners.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\n"
                                                      "f 1/1/1 2//1 -1/-1/-1\r\nf 1 2/1 3\n");
    const Mesh m = loadObj(path);
    EXPECT_EQ(m.triangles.size(), 2u);
    EXPECT_TRUE(m.normals.empty()); // the second face has none
}

TEST(LoadObj, ErrorsNameFileAndLine)
{
    const std::string bad = dataPath("bad_index.obj");
    EXPECT_TRUE(mentions(errorOf([&] { loadObj(bad); }), {bad + ":5:", "vertex index 4 is out of range"}));

    struct Case {
        const char* name;
        const char* text;
        const char* where;
        const char* what;
    };
    const Case cases[] = {
        {"nan.obj", "v 0 0 0\nv nan 0 0\n", ":2:", "not finite"},
        {"inf.obj", "v 0 0 1e39\n", ":1:", "not finite"},
        {"garbage.obj", "v 0 0 0\nv 1 0 x\n", ":2:", "bad vertex position 'x'"},
        {"short.obj", "v 0 0\n", ":1:", "needs 3 numbers"},
        {"zero_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", ":4:", "index 0 is out of range"},
        {"negative.obj", "v 0 0 0\nv 1 0 0\nf -3 1 2\n", ":3:", "index -3 is out of range"},
        {"normal_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//2 3//1\n", ":5:", "normal index 2"},
        {"two_corners.obj", "v 0 0 0\nv 1 0 0\nf 1 2\n", ":3:", "at least 3 vertices"},
        {"bad_corner.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1/1 2 3\n", ":5:", "bad face corner"},
        {"unknown.obj", "v 0 0 0\nvx 1 2 3\n", ":2:", "unknown statement 'vx'"},
        {"no_faces.obj", "v 0 0 0\nv 1 0 0\n", ": ", "no faces"},
    };
    for (const Case& c : cases) {
        const std::string path = writeTemp(c.name, c.text);
        EXPECT_TRUE(mentions(errorOf([&] { loadObj(path); }), {path + c.where, c.what})) << c.name;
    }
}

TEST(LoadObj, MissingFileIsAnError)
{
    const std::string path = dataPath("does_not_exist.obj");
    EXPECT_TRUE(mentions(errorOf([&] { loadObj(path); }), {path + ": cannot open"}));
}

// ---- PLY -------------------------------------------------------------------

namespace {

// The tetrahedron of tetra_*.ply: 4 vertices, faces (0 1 2), (0 1 3) and the
// quad (0 2 3 1) fanned into (0 2 3), (0 3 1).
void expectTetrahedron(const Mesh& m, bool withNormals)
{
    ASSERT_EQ(m.positions.size(), 4u);
    EXPECT_EQ(m.positions[1], glm::vec3(1, 0, 0));
    EXPECT_EQ(m.positions[3], glm::vec3(0, 0, 1));
    ASSERT_EQ(m.triangles.size(), 4u);
    EXPECT_EQ(m.triangles[0], glm::uvec3(0, 1, 2));
    EXPECT_EQ(m.triangles[1], glm::uvec3(0, 1, 3));
    EXPECT_EQ(m.triangles[2], glm::uvec3(0, 2, 3));
    EXPECT_EQ(m.triangles[3], glm::uvec3(0, 3, 1));
    if (withNormals) {
        ASSERT_EQ(m.normals.size(), 4u);
        for (const glm::vec3& n : m.normals) EXPECT_EQ(n, glm::vec3(0, 0, 1)); // (0, 0, 3) renormalised
    } else {
        EXPECT_TRUE(m.normals.empty());
    }
    expectMaterial(m.material, quickLookMaterial());
}

} // namespace

TEST(LoadPly, AsciiWithExtraPropertiesAndElements)
{
    const Mesh m = loadPly(dataPath("tetra_ascii.ply"));
    EXPECT_EQ(m.name, "tetra_ascii.ply");
    expectTetrahedron(m, true);
}

TEST(LoadPly, BinaryLittleAndBigEndianWithMixedTypes)
{
    expectTetrahedron(loadPly(dataPath("tetra_le.ply")), true);
    expectTetrahedron(loadPly(dataPath("tetra_be.ply")), true);
}

TEST(LoadPly, UpperCaseExtensionDispatches)
{
    const std::string path = writeTemp("UPPER.PLY", readBytes(dataPath("tetra_le.ply")));
    const std::vector<Mesh> meshes = loadMeshFile(path);
    ASSERT_EQ(meshes.size(), 1u);
    expectTetrahedron(meshes[0], true);
}

TEST(LoadPly, AsciiErrorsNameFileAndLine)
{
    const std::string truncated = dataPath("truncated_ascii.ply");
    EXPECT_TRUE(mentions(errorOf([&] { loadPly(truncated); }),
                         {truncated + ":", "unexpected end of file", "vertex 2"}));

    const std::string header = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                               "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
    struct Case {
        const char* name;
        std::string text;
        const char* where;
        const char* what;
    };
    const Case cases[] = {
        {"index.ply", header + "0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", ":13:", "vertex index 3 is out of range"},
        {"nan.ply", header + "0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n", ":11:", "position is not finite"},
        {"short_line.ply", header + "0 0 0\n1 0\n0 1 0\n3 0 1 2\n", ":11:", "property z is missing"},
        {"long_line.ply", header + "0 0 0\n1 0 0 7\n0 1 0\n3 0 1 2\n", ":11:", "more values than the header"},
        {"short_list.ply", header + "0 0 0\n1 0 0\n0 1 0\n4 0 1 2\n", ":13:", "fewer than its 4 entries"},
        {"extra.ply", header + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 2\n", ":14:", "data after the last element"},
        {"count_type.ply", header + "0 0 0\n1 0 0\n0 1 0\n300 0 1 2\n", ":13:", "does not fit"},
        {"magic.ply", "plx\n", ":1:", "not a PLY file"},
        {"no_end.ply", "ply\nformat ascii 1.0\nelement vertex 0\n", ":", "no end_header"},
        {"format.ply", "ply\nformat ebcdic 1.0\nend_header\n", ":2:", "unknown format 'ebcdic'"},
        {"type.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float128 x\nend_header\n", ":4:",
         "unknown type 'float128'"},
        {"no_x.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float y\nproperty float z\nend_header\n0 0\n",
         ":3:", "no property x"},
        {"typo.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproprety float x\nend_header\n", ":4:",
         "unknown header keyword 'proprety'"},
        {"huge.ply", "ply\nformat ascii 1.0\nelement vertex 4000000000\nproperty float x\nend_header\n", ":3:",
         "more than the limit"},
        {"too_many.ply", header.substr(0, header.find("element vertex 3")) + "element vertex 90000000" +
                             header.substr(header.find("element vertex 3") + 16) + "0 0 0\n",
         ":11:", "expected 90000000 vertex elements (declared on line 3)"},
        {"no_face.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                        "property float z\nend_header\n0 0 0\n",
         ": ", "no faces"},
    };
    for (const Case& c : cases) {
        const std::string path = writeTemp(c.name, c.text);
        EXPECT_TRUE(mentions(errorOf([&] { loadPly(path); }), {path + c.where, c.what})) << c.name;
    }
}

TEST(LoadPly, BinaryErrorsNameTheByteOffset)
{
    // tetra_le.ply: 360 header bytes, 4 vertices of 37 bytes (3 doubles, a
    // uchar, 3 floats), the "extra" element (8 bytes), faces of 13, 13 and 17
    // bytes from byte 516; truncated_le.ply lacks the last 3 bytes, inside the
    // last face's index list (entries from byte 543).
    const std::string truncated = dataPath("truncated_le.ply");
    EXPECT_TRUE(mentions(errorOf([&] { loadPly(truncated); }),
                         {truncated + ": byte 543: face 2: unexpected end of file"}));

    const std::string good = readBytes(dataPath("tetra_le.ply"));
    const std::size_t data = 360, faces = data + 4 * 37 + 8;
    std::string bad = good;
    bad[faces + 1 + 4] = 9; // face 0, second index: 9 of 4 vertices
    const std::string index = writeTemp("index_le.ply", bad);
    EXPECT_TRUE(mentions(errorOf([&] { loadPly(index); }),
                         {index + ": byte " + std::to_string(faces) + ": face 0: vertex index 9 is out of range"}));

    bad = good;
    const float nan = std::nanf("");
    std::memcpy(&bad[data + 37 + 25], &nan, 4); // vertex 1's nx
    const std::string nanPath = writeTemp("nan_le.ply", bad);
    std::vector<LoadWarning> warnings; // a bad normal is repaired (test_assets.cpp), not refused
    EXPECT_EQ(loadPly(nanPath, LoadOptions{.warnings = &warnings}).triangles.size(), 4u);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_EQ(describe(warnings[0]),
              nanPath + ": vertex 1: zero-length or non-finite normal: replaced by the averaged normal of its corners");

    const std::string trailing = writeTemp("trailing_le.ply", good + "xy");
    EXPECT_TRUE(mentions(errorOf([&] { loadPly(trailing); }),
                         {trailing + ": byte " + std::to_string(good.size()) + ": 2 bytes after the last element"}));

    // A count far beyond what the file holds: nothing is allocated for it, and
    // reading stops where the data ends (after the 3 faces, at byte 559 + 7,
    // the header having grown by 7 characters).
    std::string absurd = good;
    absurd.replace(absurd.find("element face 3"), 14, "element face 99999999");
    const std::string absurdPath = writeTemp("absurd_le.ply", absurd);
    EXPECT_TRUE(mentions(errorOf([&] { loadPly(absurdPath); }),
                         {absurdPath + ": byte 566: face 3: unexpected end of file",
                          "99999999 face elements declared on line 15"}));

    // A list count of 2^32 - 1 entries in a 4-byte-count list.
    std::string list = good;
    list.replace(list.find("list uchar int"), 14, "list uint int ");
    const std::size_t firstFace = list.find("end_header\n") + 11 + 4 * 37 + 8;
    list.replace(firstFace, 1, std::string("\xff\xff\xff\xff", 4));
    const std::string listPath = writeTemp("list_le.ply", list);
    EXPECT_TRUE(mentions(errorOf([&] { loadPly(listPath); }),
                         {listPath + ": byte " + std::to_string(firstFace + 4) + ": face 0: unexpected end of file"}));
}

TEST(LoadPly, WusonLoadsWithTheCountsOfItsHeader)
{
    const std::string path = "/usr/share/assimp/models/PLY/Wuson.ply";
    if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent (Debian package assimp-testmodels)";
    const Mesh m = loadPly(path);
    // Header: element vertex 11184 (x y z nx ny nz s t), element face 3732 of triangles.
    EXPECT_EQ(m.positions.size(), 11184u);
    EXPECT_EQ(m.normals.size(), 11184u);
    EXPECT_EQ(m.triangles.size(), 3732u);
    for (const glm::vec3& n : m.normals) ASSERT_NEAR(glm::length(n), 1.0f, 1e-5f);
}

TEST(LoadPly, AssimpSampleFiles)
{
    const std::string dir = "/usr/share/assimp/models/PLY/";
    if (!std::filesystem::exists(dir + "cube.ply")) GTEST_SKIP() << dir << " is absent (Debian package assimp-testmodels)";
    const Mesh cube = loadPly(dir + "cube.ply"); // float32 / uint8 / int32 names, 6 quads
    EXPECT_EQ(cube.positions.size(), 8u);
    EXPECT_EQ(cube.triangles.size(), 12u);
    const Mesh binary = loadPly(dir + "cube_binary.ply");
    EXPECT_EQ(binary.positions.size(), 8u);
    EXPECT_EQ(binary.triangles.size(), 12u);
    // A list property in the vertex element with no list data on the lines.
    EXPECT_TRUE(mentions(errorOf([&] { loadPly(dir + "issue623.ply"); }), {dir + "issue623.ply"}));
    EXPECT_TRUE(mentions(errorOf([&] { loadPly(dir + "pond.0.ply"); }), {"no faces"})); // a point cloud
}

// ---- glTF ------------------------------------------------------------------

TEST(LoadGltf, NodeHierarchyMaterialsAndAccessors)
{
    const std::vector<Mesh> meshes = loadGltf(dataPath("hierarchy.gltf"));
    ASSERT_EQ(meshes.size(), 3u);

    const Mesh& a = meshes[0]; // node "child" under "parent": T(1, 2, 3) S(2)
    EXPECT_EQ(a.name, "hierarchy.gltf: indexed");
    ASSERT_EQ(a.positions.size(), 3u);
    EXPECT_EQ(a.positions[1], glm::vec3(1, 0, 0));
    ASSERT_EQ(a.normals.size(), 3u);
    for (const glm::vec3& n : a.normals) EXPECT_EQ(n, glm::vec3(0, 0, 1));
    ASSERT_EQ(a.triangles.size(), 1u);
    EXPECT_EQ(a.triangles[0], glm::uvec3(0, 1, 2));
    const glm::mat4 parent = glm::translate(glm::mat4(1.0f), glm::vec3(1, 2, 3));
    const glm::mat4 child = parent * glm::scale(glm::mat4(1.0f), glm::vec3(2.0f));
    EXPECT_EQ(a.model, child);
    // metallicFactor 0, roughnessFactor 0.5: gltf_material.h's mapping.
    EXPECT_EQ(a.material.kd, glm::vec3(0.5f, 0.25f, 1.0f));
    EXPECT_EQ(a.material.ka, 0.1f * glm::vec3(0.5f, 0.25f, 1.0f));
    EXPECT_FLOAT_EQ(a.material.n, 7.5f);
    EXPECT_FLOAT_EQ(a.material.ks.x, 0.04f * (7.5f + 2.0f) / 2.0f);
    EXPECT_EQ(a.material.ke, glm::vec3(0.1f, 0.0f, 0.0f));

    const Mesh& b = meshes[1]; // "grandchild": matrix translation (0, 0, 5) below "child"
    EXPECT_EQ(b.name, "hierarchy.gltf: plain");
    EXPECT_TRUE(b.normals.empty());
    ASSERT_EQ(b.triangles.size(), 1u); // not indexed
    EXPECT_EQ(b.triangles[0], glm::uvec3(0, 1, 2));
    EXPECT_EQ(b.model * glm::vec4(0, 0, 0, 1), glm::vec4(1, 2, 13, 1));
    expectMaterial(b.material, quickLookMaterial());

    const Mesh& c = meshes[2]; // "rotated": 90 degrees about +Z
    const glm::vec4 x = c.model * glm::vec4(1, 0, 0, 0);
    EXPECT_NEAR(x.x, 0.0f, 1e-6f);
    EXPECT_NEAR(x.y, 1.0f, 1e-6f);
}

TEST(LoadGltf, MalformedAccessorsAreErrors)
{
    const std::string good = readBytes(dataPath("hierarchy.gltf"));
    struct Case {
        const char* name;
        const char* from;
        const char* to;
        const char* what;
    };
    const Case cases[] = {
        {"count.gltf", R"("componentType": 5123, "count": 3,)", R"("componentType": 5123, "count": 4,)",
         "need 8 bytes, buffer view 1 has 6"},
        {"type.gltf", R"("componentType": 5123, "count": 3,)", R"("componentType": 5122, "count": 3,)",
         "indices must be unsigned"},
        {"vec2.gltf", R"("count": 3, "type": "VEC3", "min": [0, 0, 0])", R"("count": 3, "type": "VEC2", "min": [0, 0])",
         "wrong accessor type"},
        {"view.gltf", R"("byteOffset": 80, "byteLength": 36)", R"("byteOffset": 100, "byteLength": 36)",
         "lies outside its buffer of 116 bytes"},
        {"cycle.gltf", R"("mesh": 1},)", R"("mesh": 1, "children": [0]},)", "cyclic"},
        {"mesh.gltf", R"("scale": [2, 2, 2], "mesh": 0)", R"("scale": [2, 2, 2], "mesh": 7)", "mesh 7"},
        {"syntax.gltf", R"("scene": 0,)", R"("scene": 0,,)", "cannot load glTF"},
    };
    for (const Case& c : cases) {
        std::string text = good;
        const std::size_t at = text.find(c.from);
        ASSERT_NE(at, std::string::npos) << c.name;
        text.replace(at, std::string(c.from).size(), c.to);
        const std::string path = writeTemp(c.name, text);
        EXPECT_TRUE(mentions(errorOf([&] { loadGltf(path); }), {path + ": ", c.what})) << c.name;
    }
    // Indices read from the positions' bytes: float 1.0 at byte 12 is the
    // ushorts 0 and 0x3f80 = 16256, far beyond 3 vertices.
    std::string text = good;
    const std::string from = R"({"bufferView": 1, "byteOffset": 0, "componentType": 5123)";
    ASSERT_NE(text.find(from), std::string::npos);
    text.replace(text.find(from), from.size(), R"({"bufferView": 0, "byteOffset": 12, "componentType": 5123)");
    const std::string range = writeTemp("range.gltf", text);
    EXPECT_TRUE(mentions(errorOf([&] { loadGltf(range); }),
                         {range + ": mesh 0 primitive 0 indices: index 16256 at position 1 is out of range (3 vertices)"}));
    const std::string missing = dataPath("nothing_here.gltf");
    EXPECT_TRUE(mentions(errorOf([&] { loadGltf(missing); }), {missing + ": cannot open"}));
}

TEST(LoadGltf, AssimpSampleFiles)
{
    const std::string dir = "/usr/share/assimp/models/glTF2/";
    if (!std::filesystem::exists(dir + "IndexOutOfRange/IndexOutOfRange.gltf"))
        GTEST_SKIP() << dir << " is absent (Debian package assimp-testmodels)";
    EXPECT_TRUE(mentions(errorOf([&] { loadGltf(dir + "IndexOutOfRange/IndexOutOfRange.gltf"); }),
                         {"IndexOutOfRange.gltf: ", "is out of range (24 vertices)"}));
    EXPECT_TRUE(mentions(errorOf([&] { loadGltf(dir + "RecursiveNodes/RecursiveNodes.gltf"); }), {"cyclic"}));
    EXPECT_TRUE(mentions(errorOf([&] { loadGltf(dir + "BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb"); }),
                         {"BoxWithInfinites.glb: ", "not finite"}));
    const std::vector<Mesh> box = loadGltf(dir + "BoxTextured-glTF-Binary/BoxTextured.glb");
    ASSERT_EQ(box.size(), 1u);
    EXPECT_EQ(box[0].positions.size(), 24u);
    EXPECT_EQ(box[0].triangles.size(), 12u);
}

// ---- loadScene dispatch -----------------------------------------------------

TEST(LoadScene, ProceduralNamesAndMeshFiles)
{
    const Scene sphere = loadScene("sphere:100", 64, 48);
    ASSERT_EQ(sphere.meshes.size(), 1u);
    EXPECT_EQ(sphere.meshes[0].name, "sphere:100");

    const Scene obj = loadScene(dataPath("quad_and_triangle.obj"), 64, 48);
    ASSERT_EQ(obj.meshes.size(), 1u);
    EXPECT_FALSE(obj.camera.has_value()); // the quick-look camera and lighting apply
    EXPECT_FALSE(obj.lighting.has_value());

    const std::string upper = writeTemp("UPPER.OBJ", readBytes(dataPath("quad_and_triangle.obj")));
    EXPECT_EQ(loadScene(upper, 64, 48).meshes[0].triangles.size(), 3u);
    EXPECT_EQ(loadScene(dataPath("hierarchy.gltf"), 64, 48).meshes.size(), 3u);

    EXPECT_TRUE(mentions(errorOf([] { loadScene("model.stl", 64, 48); }), {"'model.stl'", "neither"}));
    EXPECT_TRUE(mentions(errorOf([] { loadMeshFile("model.stl"); }), {"model.stl: unknown mesh file type '.stl'"}));
    EXPECT_TRUE(mentions(errorOf([] { loadScene("missing.ply", 64, 48); }), {"missing.ply: cannot open"}));
}

// ---- robustness -------------------------------------------------------------

// A prefix of a valid file either loads or throws Error (never crashes,
// hangs or throws something else); a short prefix must not load.
TEST(LoadRobustness, EveryTruncationIsAnErrorOrALoad)
{
    for (const char* name : {"tetra_le.ply", "tetra_be.ply", "tetra_ascii.ply", "split_normals.obj", "hierarchy.gltf"}) {
        const std::string bytes = readBytes(dataPath(name));
        const std::string ext = std::filesystem::path(name).extension().string();
        // About 60 cuts per file (each load writes a file; the test stays fast).
        const std::size_t step = std::max<std::size_t>(1, bytes.size() / 60);
        for (std::size_t n = 0; n < bytes.size(); n += step) {
            const std::string path = writeTemp(std::string("prefix") + ext, bytes.substr(0, n));
            try {
                loadMeshFile(path);
                // An OBJ cut between statements is a smaller valid OBJ; any
                // other file may only lose trailing whitespace.
                const bool onlySpaceCut = bytes.find_first_not_of(" \n", n) == std::string::npos;
                EXPECT_TRUE(ext == ".obj" || onlySpaceCut) << name << " cut to " << n << " bytes loaded";
            } catch (const Error& e) {
                EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
            } catch (const std::exception& e) {
                ADD_FAILURE() << name << " cut to " << n << " bytes: " << e.what();
            }
        }
    }
}

// Bytes of the binary data changed at random (fixed seed) give a mesh whose
// indices are in range and values finite, or an Error.
TEST(LoadRobustness, CorruptBinaryPlyIsAnErrorOrAValidMesh)
{
    const std::string good = readBytes(dataPath("tetra_le.ply"));
    const std::size_t data = good.find("end_header\n") + 11;
    std::uint32_t state = 12345;
    const auto random = [&state] { return state = state * 1664525u + 1013904223u; };
    for (int trial = 0; trial < 150; ++trial) {
        std::string bad = good;
        for (int k = 0; k < 3; ++k) bad[data + random() % (bad.size() - data)] = char(random() >> 24);
        const std::string path = writeTemp("corrupt.ply", bad);
        try {
            const Mesh m = loadPly(path);
            for (const glm::uvec3& t : m.triangles)
                for (int c = 0; c < 3; ++c) ASSERT_LT(t[c], m.positions.size());
            for (const glm::vec3& p : m.positions) ASSERT_TRUE(std::isfinite(p.x + p.y + p.z));
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find(path + ": byte "), std::string::npos) << e.what();
        }
    }
}

// A FIFO would block the loader forever and a device never ends (or claims
// no size): only regular files are read, for every format.
TEST(LoadRobustness, NonRegularFilesAreErrorsNotHangs)
{
    const std::string link = ::testing::TempDir() + "phongrast_loaders_null.obj";
    std::filesystem::remove(link);
    std::filesystem::create_symlink("/dev/null", link);
    EXPECT_TRUE(mentions(errorOf([&] { loadObj(link); }), {link + ": is not a regular file"}));

    const std::string fifo = ::testing::TempDir() + "phongrast_loaders_fifo.ply";
    std::filesystem::remove(fifo);
    ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0) << std::strerror(errno);
    EXPECT_TRUE(mentions(errorOf([&] { loadPly(fifo); }), {fifo + ": is not a regular file"}));
    std::filesystem::remove(fifo);
}

namespace {

// A .gltf with one triangle (embedded buffer) as mesh 0, the given nodes
// and scene roots, and `extra` members at the end.
std::string gltfWithNodes(const std::string& nodes, const std::string& extra = "", const std::string& roots = "[0]")
{
    return R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": )" + roots + R"(}], "nodes": )" + nodes +
           R"(, "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
 "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}],
 "bufferViews": [{"buffer": 0, "byteLength": 36}],
 "buffers": [{"byteLength": 36, "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}])" +
           extra + "}";
}

} // namespace

// Node hierarchies: the walk uses no recursion (a 30k-node chain loads; the
// recursive walk overflowed the stack from 20k), and
// a node with two parents is an error (a chain where each node lists the
// next twice would otherwise take 2^40 steps).
TEST(LoadGltf, DeepAndSharedNodeHierarchies)
{
    std::string chain = "[";
    const int depth = 30000;
    for (int i = 0; i + 1 < depth; ++i) chain += R"({"children": [)" + std::to_string(i + 1) + "]},";
    chain += R"({"mesh": 0}])";
    const std::vector<Mesh> deep = loadGltf(writeTemp("chain.gltf", gltfWithNodes(chain)));
    ASSERT_EQ(deep.size(), 1u);
    EXPECT_EQ(deep[0].triangles.size(), 1u);

    std::string doubled = "[";
    for (int i = 0; i < 39; ++i) doubled += "{\"children\": [" + std::to_string(i + 1) + ", " + std::to_string(i + 1) + "]},";
    doubled += R"({"mesh": 0}])";
    const std::string path = writeTemp("doubled.gltf", gltfWithNodes(doubled));
    EXPECT_TRUE(mentions(errorOf([&] { loadGltf(path); }),
                         {path + ": node 1 is reached a second time as a child of node 0", "two parents"}));

    const std::string twice = writeTemp("root_twice.gltf", gltfWithNodes(R"([{"mesh": 0}])", "", "[0, 0]"));
    EXPECT_TRUE(mentions(errorOf([&] { loadGltf(twice); }), {twice + ": node 0 is reached a second time as a scene root"}));
}

// tinygltf converts extras and extensions by recursion: deep JSON nesting
// is refused, with its byte offset, before tinygltf sees it (.gltf and .glb).
TEST(LoadGltf, DeeplyNestedJsonIsAnError)
{
    const std::string nested = std::string(100000, '[') + std::string(100000, ']');
    const std::string text = gltfWithNodes(R"([{"mesh": 0}])", R"(, "extras": )" + nested);
    const std::size_t offset = text.find('[', text.find("\"extras\"")) + 63; // the 65th level (root object is 1)
    const std::string path = writeTemp("nested.gltf", text);
    EXPECT_TRUE(mentions(errorOf([&] { loadGltf(path); }),
                         {path + ": byte " + std::to_string(offset) + ": JSON nested deeper than 64 levels"}));

    std::string json = text;
    json.append((4 - json.size() % 4) % 4, ' ');
    const auto u32 = [](std::uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); };
    const std::string glb = "glTF" + u32(2) + u32(std::uint32_t(20 + json.size())) + u32(std::uint32_t(json.size())) +
                            "JSON" + json;
    const std::string glbPath = writeTemp("nested.glb", glb);
    EXPECT_TRUE(mentions(errorOf([&] { loadGltf(glbPath); }),
                         {glbPath + ": byte " + std::to_string(20 + offset) + ": JSON nested deeper"}));
}

// Buffers are read like every other file: a directory is named as such
// (tinygltf's reader took a directory stream's size and ran out of memory),
// and a node transform beyond float range is an error at the node.
TEST(LoadGltf, BufferUrisAndMatricesAreChecked)
{
    std::string text = gltfWithNodes(R"([{"mesh": 0}])");
    const std::string dir = "phongrast_loaders_buffer_dir"; // next to the .gltf
    std::filesystem::create_directories(::testing::TempDir() + dir);
    const std::size_t uri = text.find("data:");
    text.replace(uri, text.find('"', uri) - uri, dir);
    const std::string path = writeTemp("dir_buffer.gltf", text);
    EXPECT_TRUE(mentions(errorOf([&] { loadGltf(path); }), {path + ": cannot load glTF: ", dir + ": is a directory"}));

    const std::string huge =
        writeTemp("huge_matrix.gltf", gltfWithNodes(R"([{"mesh": 0, "matrix": [1e300, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]}])"));
    EXPECT_TRUE(mentions(errorOf([&] { loadGltf(huge); }), {huge + ": node 0: matrix is not finite"}));
    // So are the translation, rotation and scale (checked in double: the
    // conversion of an out-of-range double to float is undefined).
    for (const char* node : {R"({"mesh": 0, "translation": [0, 1e39, 0]})", R"({"mesh": 0, "rotation": [0, 0, -1e300, 1]})",
                             R"({"mesh": 0, "scale": [1, 1, 4e38]})"}) {
        const std::string file = writeTemp("huge_trs.gltf", gltfWithNodes(std::string("[") + node + "]"));
        EXPECT_TRUE(mentions(errorOf([&] { loadGltf(file); }), {file + ": node 0: ", "is not finite in single precision"}))
            << node;
    }
}

// Normals are normalised in double: a float's square overflows for
// components beyond 1.8e19 and vanishes below 1e-19, and such normals were
// refused as "zero" (OBJ, PLY) or became zero (glTF).
TEST(LoadRobustness, HugeAndTinyNormalsKeepTheirDirection)
{
    const float h = std::sqrt(0.5f);
    const Mesh obj = loadObj(writeTemp("extreme_normals.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 3e38 3e38 0\nvn 1e-30 0 0\n"
                                                              "f 1//1 2//2 3//1\n"));
    ASSERT_EQ(obj.normals.size(), 3u);
    EXPECT_NEAR(obj.normals[0].x, h, 1e-6f);
    EXPECT_NEAR(obj.normals[0].y, h, 1e-6f);
    EXPECT_EQ(obj.normals[1], glm::vec3(1, 0, 0));

    const Mesh ply = loadPly(writeTemp("extreme_normals.ply",
                                       "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                       "property float z\nproperty float nx\nproperty float ny\nproperty float nz\n"
                                       "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
                                       "0 0 0 3e38 3e38 0\n1 0 0 1e-30 0 0\n0 1 0 0 0 1\n3 0 1 2\n"));
    ASSERT_EQ(ply.normals.size(), 3u);
    EXPECT_NEAR(ply.normals[0].x, h, 1e-6f);
    EXPECT_EQ(ply.normals[1], glm::vec3(1, 0, 0));

    const float values[18] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 3e38f, 3e38f, 0, 1e-30f, 0, 0, 0, 0, 1};
    writeTemp("extreme_normals.bin", std::string(reinterpret_cast<const char*>(values), sizeof values));
    const std::string text = R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
 "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}}]}],
 "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
               {"bufferView": 0, "byteOffset": 36, "componentType": 5126, "count": 3, "type": "VEC3"}],
 "bufferViews": [{"buffer": 0, "byteLength": 72}],
 "buffers": [{"byteLength": 72, "uri": "phongrast_loaders_extreme_normals.bin"}]})";
    const std::vector<Mesh> gltf = loadGltf(writeTemp("extreme_normals.gltf", text));
    ASSERT_EQ(gltf.size(), 1u);
    ASSERT_EQ(gltf[0].normals.size(), 3u);
    EXPECT_NEAR(gltf[0].normals[0].x, h, 1e-6f);
    EXPECT_EQ(gltf[0].normals[1], glm::vec3(1, 0, 0));
}

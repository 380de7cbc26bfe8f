// Meshes without triangles (issue 17, item 1): a 1.6 KB glTF whose mesh had
// positions but no triangles and no normals (a triangle strip of two
// vertices) crashed `render`, as the vertex stage read a normal per position
// from an empty array. Now:
// - the loaders never return such a mesh (a glTF primitive that makes no
//   triangles is skipped like points and lines; a file that makes none is an
//   error, as in OBJ and PLY), and
// - a Scene built in code with one draws as the scene without it, on the
//   fast path, the reference, a PreparedScene and the picker (object ids of
//   the meshes after it stay their indices).
// The command line's render and pick of such a file are in test_cli.cpp.
#include "error_matchers.h"
#include "framebuffer_compare.h"
#include "gltf_writer.h"

#include "phongrast/error.h"
#include "phongrast/load_scene.h"
#include "phongrast/pick.h"
#include "phongrast/prepared_scene.h"
#include "phongrast/procedural.h"
#include "phongrast/render.h"
#include "phongrast/renderer.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

using namespace phongrast;
using phongrast::testing::errorOf;
using phongrast::testing::mentions;
using phongrast::testing::sameImage;

namespace {

// A glTF whose mesh 0 is one triangle with normals, and whose other
// primitives make no triangles: a strip of two vertices (the issue's file),
// an empty triangle list, a fan of two and points. `withTriangle` false
// leaves only those.
std::string gltfWithEmptyPrimitives(bool withTriangle)
{
    std::string buffer;
    phongrast::testing::appendBytes(buffer, std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}); // positions
    phongrast::testing::appendBytes(buffer, std::vector<glm::vec3>{{0, 0, 1}, {0, 0, 1}, {0, 0, 1}}); // normals
    phongrast::testing::appendBytes(buffer, std::vector<std::uint16_t>{0, 1});                        // 2 indices
    const std::string triangle = R"({"attributes": {"POSITION": 0, "NORMAL": 1}})";
    const std::string empties = R"({"attributes": {"POSITION": 2}, "mode": 5},
        {"attributes": {"POSITION": 0}, "indices": 3, "mode": 4},
        {"attributes": {"POSITION": 0}, "indices": 4, "mode": 6},
        {"attributes": {"POSITION": 0}, "mode": 0})";
    return R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0, 1]}],
 "nodes": [{"mesh": 0}, {"mesh": 1, "translation": [0, 0, 1]}],
 "meshes": [{"primitives": [)" +
           (withTriangle ? triangle : empties) + R"(]}, {"primitives": [)" + empties + R"(]}],
 "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
               {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC3"},
               {"bufferView": 0, "componentType": 5126, "count": 2, "type": "VEC3"},
               {"bufferView": 2, "componentType": 5123, "count": 0, "type": "SCALAR"},
               {"bufferView": 2, "componentType": 5123, "count": 2, "type": "SCALAR"}],
 "bufferViews": [{"buffer": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 36},
                 {"buffer": 0, "byteOffset": 72, "byteLength": 4}],
 "buffers": [{"byteLength": 76, "uri": ")" +
           phongrast::testing::dataUri(buffer) + R"("}]})";
}

Mesh withoutTriangles()
{
    Mesh m;
    m.name = "strip of two";
    m.positions = {{0.0f, 0.0f, 0.0f}, {0.5f, 0.25f, 0.0f}}; // inside the sphere's box: the quick-look fit stays
    return m;
}

RenderOptions small(Isa isa = Isa::Auto)
{
    RenderOptions o;
    o.width = 96;
    o.height = 72;
    o.isa = isa;
    return o;
}

// b's image is a's with every object id from `from` on one higher.
::testing::AssertionResult sameWithIdsShifted(Framebuffer a, const Framebuffer& b, std::uint32_t from)
{
    for (std::uint32_t& id : a.objectId)
        if (id >= from + 1) ++id;
    return phongrast::testing::identicalImage(a, b);
}

} // namespace

TEST(EmptyMeshes, GltfPrimitivesWithoutTrianglesAreSkipped)
{
    const std::vector<Mesh> meshes = loadMeshFromMemory(gltfWithEmptyPrimitives(true), "empties.gltf");
    ASSERT_EQ(meshes.size(), 1u);
    EXPECT_EQ(meshes[0].triangles.size(), 1u);
    EXPECT_EQ(meshes[0].normals.size(), 3u);
    // Nothing but primitives without triangles: an error, as an OBJ or PLY
    // without faces is.
    EXPECT_TRUE(mentions(errorOf([] { loadMeshFromMemory(gltfWithEmptyPrimitives(false), "only_empties.gltf"); }),
                         {"only_empties.gltf: no triangle primitives in the scene"}));
    EXPECT_TRUE(mentions(errorOf([] { loadMeshFromMemory("v 0 0 0\nv 1 0 0\nl 1 2\n", "lines.obj"); }),
                         {"lines.obj: no faces"}));
    EXPECT_TRUE(mentions(errorOf([] {
                             loadMeshFromMemory("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty "
                                                "float y\nproperty float z\nend_header\n0 0 0\n",
                                                "points.ply");
                         }),
                         {"points.ply: no faces"}));
    const std::string noFaces = "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                                "property float z\nelement face 0\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n";
    EXPECT_TRUE(mentions(errorOf([&] { loadMeshFromMemory(noFaces, "zero_faces.ply"); }), {"zero_faces.ply: no faces"}));
}

TEST(EmptyMeshes, DrawAsTheSceneWithoutThem)
{
    const Scene plain = *makeProceduralScene("sphere:300", 96, 72);
    Scene last = plain, first = plain;
    last.meshes.push_back(withoutTriangles());
    first.meshes.insert(first.meshes.begin(), withoutTriangles());

    Framebuffer expected;
    renderReference(plain, small(), expected);
    std::size_t covered = 0;
    for (std::uint32_t id : expected.triangleId) covered += id != 0;
    ASSERT_GT(covered, 1000u); // the sphere is in the picture

    for (const Scene* scene : {&last, &first}) {
        const std::uint32_t shiftFrom = scene == &first ? 0 : 1;
        Framebuffer ref;
        renderReference(*scene, small(), ref);
        EXPECT_TRUE(sameWithIdsShifted(expected, ref, shiftFrom)) << "reference, empty mesh " << (shiftFrom ? "last" : "first");
        for (Isa isa : {Isa::Scalar, Isa::Sse4, Isa::Avx2, Isa::Avx512}) {
            Renderer renderer(small(isa));
            Framebuffer fastPlain, fast;
            renderer.render(plain, fastPlain);
            renderer.render(*scene, fast);
            EXPECT_TRUE(sameWithIdsShifted(fastPlain, fast, shiftFrom)) << isaName(renderer.isa());
            EXPECT_TRUE(sameImage(ref, fast, 1)) << isaName(renderer.isa());
            // A PreparedScene takes it as well (no normals to average).
            Framebuffer fromPrepared;
            renderer.render(PreparedScene(*scene), fromPrepared);
            EXPECT_TRUE(sameWithIdsShifted(fastPlain, fromPrepared, shiftFrom)) << isaName(renderer.isa());
        }

        // The picker sees the sphere, under its own object id.
        PickOptions po;
        po.width = 96;
        po.height = 72;
        const Picker picker(*scene, po);
        const std::optional<PickHit> hit = picker.pick(48, 36);
        ASSERT_TRUE(hit);
        EXPECT_EQ(hit->objectId, scene == &first ? 1u : 0u);
        EXPECT_EQ(hit->triangleId, expected.triangleId[expected.index(48, 36)] - 1);
        EXPECT_FALSE(picker.pick(1, 1));
    }
}

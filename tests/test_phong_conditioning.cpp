// Issue 17, item 2, as fuzz_soup found it (tests/fuzz/fuzz_soup.cpp): the
// fast path and the reference disagreed on Phong colour (3/255 here) for one
// triangle whose far vertex lies ~1.4e4 eye-space units away while the lit
// pixels are ~2 units from the eye, after a near-plane clip. The kernels
// interpolated the eye position as b0 a0 + b1 a1 + b2 a2, the reference as
// a0 + b1 (a1 - a0) + b2 (a2 - a0), both in float: cancellation left the
// light's direction a little different, and a specular exponent of 234 made
// that visible (the issue reported it at 1e22 and beyond; it happens at
// ordinary magnitudes: a ground quad under the camera is such a triangle).
// Both now find the lit point from the pixel and its eye depth
// (src/shade/eye_from_pixel.h); tests/test_extreme_coordinates.cpp has more.
#include "framebuffer_compare.h"

#include "phongrast/render.h"
#include "phongrast/renderer.h"

#include <gtest/gtest.h>

using namespace phongrast;

namespace {

// The options fuzz_soup chose for both cases: a 46x47 image in one tile,
// Phong everywhere, back faces culled.
RenderOptions soupOptions()
{
    RenderOptions o;
    o.width = 46;
    o.height = 47;
    o.tileWidth = 88;
    o.tileHeight = 64;
    o.shading = Shading::Phong;
    o.cull = Cull::Back;
    return o;
}

} // namespace

TEST(PhongConditioning, FarVerticesOfAClippedTriangleKeepColourWithinOneUnit)
{
    RenderOptions o = soupOptions();
    o.isa = Isa::Scalar;
    o.threads = 1;

    Scene s;
    Camera c;
    c.eye = {1.34557152f, 4.1185627f, 1.57171011f};
    c.target = {-0.85778594f, -0.589288175f, -1.0f};
    c.up = {-0.350270867f, -0.539909959f, 0.80669868f};
    c.fovyDegrees = 99.39505f;
    c.near = 1.45733893f;
    c.far = 58.4165764f;
    s.camera = c;
    Lighting l;
    l.ambient = {0.0154726487f, 0.0558556505f, 0.208865494f};
    l.directionals.push_back({{-0.710200667f, -0.491355777f, -0.904325962f}, {0.736667395f, 1.37367821f, 0.511261165f},
                              Space::Eye});
    s.lighting = l;
    s.background = {0.066285193f, 0.459311813f, 0.931029201f};
    Mesh m;
    m.positions = {{17.2075996f, -9658.80859f, 0.31776917f},
                   {-0.00100000005f, -0.506736875f, -7070.57275f},
                   {-0.000735835813f, -0.000395803771f, 0.287922502f}};
    m.triangles = {{0, 1, 2}};
    m.material.ke = {0.0655466542f, 0.0858045369f, 0.0831067413f};
    m.material.ka = {0.393453866f, 0.759609342f, 0.910719454f};
    m.material.kd = {0.708583176f, 0.965835035f, 0.175326169f};
    m.material.ks = {0.469779521f, 0.788571f, 0.802563488f};
    m.material.n = 233.811493f;
    m.creaseDegrees = 77.1828842f;
    m.model = glm::mat4(glm::vec4(2.52537537f, 1.73701954f, -0.950407684f, 0.0f),
                        glm::vec4(0.0259298123f, 1.42054594f, 2.66517019f, 0.0f),
                        glm::vec4(1.56649613f, -1.76969707f, 0.928014696f, 0.0f),
                        glm::vec4(1.94293118f, 1.78161287f, 1.25310135f, 1.0f));
    s.meshes.push_back(m);

    Framebuffer ref, fast;
    renderReference(s, o, ref);
    Renderer(o).render(s, fast);
    std::size_t covered = 0;
    for (std::uint32_t id : ref.triangleId) covered += id != 0;
    ASSERT_GT(covered, 100u);
    EXPECT_TRUE(phongrast::testing::sameImage(ref, fast, 1));
}

// The same harness, later (tests/fuzz/fuzz_soup.cpp): a triangle 1e5 units
// across whose vertex normals nearly oppose, cut by the near plane. The clip
// vertices' normals come out ~1e-5 long, and at the lit pixels the
// interpolated normal is ~1e-5 long too: b0 ~ 7e-6 there. The kernels took
// b0 = 1 - b1 - b2 in float, which leaves b0 a relative error of ~1%, and
// with a specular exponent of 71 the colour moved by 3/255. Each b_i now has
// its own plane (b_i = plane_i / sum of the three, pipeline/frame_data.h), and
// the reference sums lambda_i n_i in double.
TEST(PhongConditioning, NearlyOpposedVertexNormalsAcrossANearClipKeepColourWithinOneUnit)
{
    RenderOptions o = soupOptions();
    o.threads = 2;

    Scene s;
    Camera c;
    c.eye = {1.34557152f, 4.1185627f, 1.57171011f};
    c.target = {-0.85778594f, -0.956481278f, 0.861509085f};
    c.up = {0.648676276f, -0.977508187f, -0.106889427f};
    c.fovyDegrees = 91.0160141f;
    c.near = 1.41661894f;
    c.far = 47.4338799f;
    s.camera = c;
    Lighting l;
    l.ambient = {0.165629059f, 0.489394993f, 0.0484855436f};
    l.directionals.push_back({{0.793331861f, 0.581567049f, 0.269611716f}, {1.27230489f, 0.627901077f, 0.70702678f},
                              Space::World});
    s.lighting = l;
    s.background = {0.86533916f, 0.19380483f, 0.790783525f};
    Mesh m;
    m.positions = {{10000.0f, 10000.0f, 10000.0f}, {-3123.97949f, 5996.33789f, -2299.99243f},
                   {-10000.0f, -10000.0f, -10000.0f}};
    m.normals = {{0.577350259f, 0.577350259f, 0.577350259f}, {-0.697341323f, 0.234581023f, 0.677264214f},
                 {-0.577350259f, -0.577350259f, -0.577350259f}};
    m.triangles = {{0, 1, 2}};
    m.material.ke = {0.0347051211f, 0.0630777404f, 0.200000003f};
    m.material.ka = {1.0f, 1.0f, 1.0f};
    m.material.kd = {1.0f, 1.0f, 1.0f};
    m.material.ks = {0.355458915f, 0.0973983333f, 0.500953674f};
    m.material.n = 70.9087067f;
    m.model = glm::mat4(glm::vec4(3.33862042f, 8.01529694f, 1.53417945f, 0.0f),
                        glm::vec4(-4.9326911f, 1.02626538f, 5.37261724f, 0.0f),
                        glm::vec4(0.727751791f, -0.447378814f, 0.753618479f, 0.0f),
                        glm::vec4(1.75561142f, 0.991561651f, -1.74291599f, 1.0f));
    s.meshes.push_back(m);

    Framebuffer ref;
    renderReference(s, o, ref);
    std::size_t covered = 0;
    for (std::uint32_t id : ref.triangleId) covered += id != 0;
    ASSERT_GT(covered, 200u);
    for (const Isa isa : {Isa::Scalar, Isa::Sse4, Isa::Avx2, Isa::Avx512}) {
        o.isa = isa;
        Renderer renderer(o);
        Framebuffer fast;
        renderer.render(s, fast);
        EXPECT_TRUE(phongrast::testing::sameImage(ref, fast, 1)) << isaName(renderer.isa());
    }
}

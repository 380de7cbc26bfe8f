// Random triangle soups, drawn by the fast path and by the reference, which
// must agree as render.h promises: triangle and object ids and depth exactly,
// colour within 1/255 per channel (the bytes of toByte, as the tests compare:
// tests/framebuffer_compare.h). The input's bytes choose everything:
//
//   image size (1..96 x 1..72), tile size (8..128 a side), the shading
//   override (none, flat, gouraud, phong), culling, interpolation, the
//   instruction set (scalar .. avx512, capped to the CPU's by the Renderer),
//   1 or 2 threads; the camera (perspective or orthographic, eye, target,
//   up, field of view, near and far); ambient, point and directional lights
//   in world or eye space; one or two meshes with their own material,
//   shading, crease angle, model matrix and, or not, normals and vertex
//   colours, whose triangles index a small pool of vertices (so that meshes share vertices,
//   and degenerate and repeated triangles occur), of a size chosen per mesh
//   (1e-2 .. 1e4) with outlier vertices.
//
// Phong colour is compared everywhere: both paths light a pixel at the
// eye-space point found from the pixel and its interpolated eye depth
// (src/shade/eye_from_pixel.h), which keeps its precision however far the
// triangle's vertices lie (issue 17 item 2; tests/test_phong_conditioning.cpp
// holds the case this harness found when the two interpolated the vertices'
// eye positions, and a second one it found next, when the kernels took
// b0 = 1 - b1 - b2 for a normal interpolated from nearly opposite ones).
//
// One exception, and it is the model's, not the renderer's: the illumination
// equation steps where N.L = 0 for some light (the specular term is gated by
// [N.L > 0] and need not vanish there; src/reference/reference_probe.h). A
// colour difference at a pixel whose shading points lie within kStepMargin
// of that step (|N.L| < kStepMargin, as the reference computes it) is
// counted, not a finding: there one rounding decides the gate. Ids and depth
// are still compared at those pixels, and every other pixel's colour.
// tests/test_phong_conditioning.cpp holds such a pixel.
// Coordinates are kept within about 1e5 world units.
#include "fuzz_common.h"

#include "phongrast/target.h"
#include "reference/reference_probe.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>

namespace {

using namespace phongrast;

constexpr float kMaxCoordinate = 1e4f; // before the model matrix (which scales by at most 10)
// |N.L| below which a pixel's colour is at the specular step. The paths'
// N.L differ by a few float roundings of the interpolated normal (~1e-6);
// this leaves room for the normalisations' rounding on long, thin triangles.
constexpr float kStepMargin = 1e-4f;

struct Counts {
    std::uint64_t compared = 0, atTheStep = 0;
    ~Counts()
    {
        std::fprintf(stderr, "fuzz_soup: %llu pixels compared, %llu of them differing at the specular step\n",
                     (unsigned long long)compared, (unsigned long long)atTheStep);
    }
} counts;

// The input as a stream of choices; past its end every choice is 0.
class Choices {
public:
    Choices(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
    std::uint8_t byte() { return at_ < size_ ? data_[at_++] : 0; }
    std::uint16_t u16() { return std::uint16_t(byte() | byte() << 8); }
    int below(int n) { return int(byte() % n); }
    float unit() { return float(u16()) / 65535.0f; }           // [0, 1]
    float in(float lo, float hi) { return lo + (hi - lo) * unit(); }
    // Signed, of about the mesh's scale, one in eight with a random other
    // scale as well (an outlier vertex), at most kMaxCoordinate.
    float coordinate(float meshScale)
    {
        static const float outliers[] = {1e-3f, 0.1f, 10.0f, 100.0f, 1e3f, kMaxCoordinate};
        const float v = in(-1.0f, 1.0f) * meshScale * (below(8) == 0 ? outliers[below(6)] : 1.0f);
        return v < -kMaxCoordinate ? -kMaxCoordinate : v > kMaxCoordinate ? kMaxCoordinate : v;
    }
    glm::vec3 vec3(float lo, float hi) { return {in(lo, hi), in(lo, hi), in(lo, hi)}; }
    bool done() const { return at_ >= size_; }

private:
    const std::uint8_t* data_;
    std::size_t size_, at_ = 0;
};

Mesh randomMesh(Choices& c, int index)
{
    Mesh m;
    m.name = "soup " + std::to_string(index);
    const int vertices = 3 + c.below(30);
    const bool normals = c.below(3) != 0;
    static const float scales[] = {1e-2f, 0.1f, 1.0f, 1.0f, 3.0f, 10.0f, 100.0f, kMaxCoordinate};
    const float scale = scales[c.below(8)];
    for (int i = 0; i < vertices; ++i) {
        m.positions.push_back({c.coordinate(scale), c.coordinate(scale), c.coordinate(scale)});
        if (normals) {
            glm::vec3 n = c.vec3(-1.0f, 1.0f);
            if (glm::length(n) < 1e-3f) n = {0, 0, 1};
            m.normals.push_back(glm::normalize(n));
        }
    }
    const int triangles = 1 + c.below(48);
    for (int t = 0; t < triangles && !(t > 0 && c.done()); ++t)
        m.triangles.push_back({unsigned(c.below(vertices)), unsigned(c.below(vertices)), unsigned(c.below(vertices))});
    m.material.ke = c.vec3(0.0f, 0.2f);
    m.material.ka = c.vec3(0.0f, 1.0f);
    m.material.kd = c.vec3(0.0f, 1.0f);
    m.material.ks = c.vec3(0.0f, 1.0f);
    m.material.n = 1.0f + c.unit() * c.unit() * 500.0f;
    m.shading = Shading(c.below(3));
    m.creaseDegrees = c.in(0.0f, 180.0f);
    glm::mat4 model(1.0f);
    model = glm::translate(model, c.vec3(-2.0f, 2.0f));
    model = glm::rotate(model, c.in(0.0f, 6.3f), glm::normalize(c.vec3(0.1f, 1.0f)));
    model = glm::scale(model, glm::vec3(c.in(0.1f, 10.0f), c.in(0.1f, 10.0f), c.in(0.1f, 10.0f)) *
                                  (c.below(8) == 0 ? -1.0f : 1.0f)); // sometimes mirrored
    m.model = model;
    // Vertex colours (kd = ka per vertex) for a third of the meshes; chosen
    // last, so that the bytes before them mean what they always meant.
    if (c.below(3) == 0)
        for (std::size_t i = 0; i < m.positions.size(); ++i) m.colors.push_back(c.vec3(0.0f, 1.0f));
    return m;
}

Scene randomScene(Choices& c)
{
    Scene s;
    Camera cam;
    cam.projection = c.below(4) == 0 ? Projection::Orthographic : Projection::Perspective;
    cam.eye = c.vec3(-6.0f, 6.0f);
    cam.target = c.vec3(-1.0f, 1.0f);
    cam.up = c.below(4) == 0 ? c.vec3(-1.0f, 1.0f) : glm::vec3(0, 1, 0);
    cam.fovyDegrees = c.in(5.0f, 170.0f);
    cam.near = c.in(0.01f, 2.0f);
    cam.far = cam.near + c.in(0.1f, 100.0f);
    cam.orthoHeight = c.in(0.1f, 20.0f);
    if (c.below(8) == 0) cam.near = -cam.near; // orthographic volumes may start behind the eye
    s.camera = cam;
    Lighting l;
    l.ambient = c.vec3(0.0f, 0.5f);
    for (int i = c.below(3); i > 0; --i)
        l.points.push_back({c.vec3(-10.0f, 10.0f), c.vec3(0.0f, 2.0f), c.in(0.0f, 2.0f), c.in(0.0f, 1.0f), c.in(0.0f, 0.5f),
                            c.below(2) ? Space::Eye : Space::World});
    for (int i = c.below(3); i > 0; --i)
        l.directionals.push_back({c.vec3(-1.0f, 1.0f), c.vec3(0.0f, 1.5f), c.below(2) ? Space::Eye : Space::World});
    s.lighting = l;
    s.background = c.vec3(0.0f, 1.0f);
    const int meshes = 1 + c.below(2);
    for (int i = 0; i < meshes; ++i) s.meshes.push_back(randomMesh(c, i));
    return s;
}

// The scene and options in full, printed with a finding: the input's bytes
// alone do not say what they chose.
void describe(const Scene& s, const RenderOptions& o)
{
    const auto v = [](const glm::vec3& x) {
        char t[96];
        std::snprintf(t, sizeof t, "(%.9g, %.9g, %.9g)", x.x, x.y, x.z);
        return std::string(t);
    };
    std::fprintf(stderr, "options: %dx%d tiles %dx%d shading %d cull %d interpolation %d isa %s threads %d\n", o.width,
                 o.height, o.tileWidth, o.tileHeight, o.shading ? int(*o.shading) : -1, int(o.cull), int(o.interpolation),
                 isaName(o.isa), o.threads);
    const Camera& c = *s.camera;
    std::fprintf(stderr, "camera: %s eye %s target %s up %s fovy %.9g near %.9g far %.9g orthoHeight %.9g\n",
                 c.projection == Projection::Perspective ? "perspective" : "orthographic", v(c.eye).c_str(),
                 v(c.target).c_str(), v(c.up).c_str(), c.fovyDegrees, c.near, c.far, c.orthoHeight);
    const Lighting& l = *s.lighting;
    std::fprintf(stderr, "ambient %s background %s\n", v(l.ambient).c_str(), v(s.background).c_str());
    for (const PointLight& p : l.points)
        std::fprintf(stderr, "point %s %s c %.9g %.9g %.9g %s\n", v(p.position).c_str(), v(p.intensity).c_str(), p.c1, p.c2,
                     p.c3, p.space == Space::Eye ? "eye" : "world");
    for (const DirectionalLight& d : l.directionals)
        std::fprintf(stderr, "directional %s %s %s\n", v(d.towardsLight).c_str(), v(d.intensity).c_str(),
                     d.space == Space::Eye ? "eye" : "world");
    for (const Mesh& m : s.meshes) {
        std::fprintf(stderr, "%s: shading %d crease %.9g n %.9g ke %s ka %s kd %s ks %s\n", m.name.c_str(), int(m.shading),
                     m.creaseDegrees, m.material.n, v(m.material.ke).c_str(), v(m.material.ka).c_str(),
                     v(m.material.kd).c_str(), v(m.material.ks).c_str());
        for (int i = 0; i < 4; ++i) std::fprintf(stderr, "  model column %d %s %.9g\n", i, v(glm::vec3(m.model[i])).c_str(), m.model[i][3]);
        for (std::size_t i = 0; i < m.positions.size(); ++i)
            std::fprintf(stderr, "  v%zu %s%s%s\n", i, v(m.positions[i]).c_str(),
                         m.normals.empty() ? "" : (" n " + v(m.normals[i])).c_str(),
                         m.colors.empty() ? "" : (" rgb " + v(m.colors[i])).c_str());
        for (std::size_t i = 0; i < m.triangles.size(); ++i)
            std::fprintf(stderr, "  t%zu %u %u %u\n", i, m.triangles[i].x, m.triangles[i].y, m.triangles[i].z);
    }
}

void compare(const Scene& scene, const Framebuffer& ref, const Framebuffer& fast, const RenderOptions& o, const char* isa)
{
    const auto where = [&](int x, int y) {
        char text[160];
        std::snprintf(text, sizeof text, "pixel (%d, %d) of %dx%d, tiles %dx%d, %s, %d thread(s): ", x, y, o.width,
                      o.height, o.tileWidth, o.tileHeight, isa, o.threads);
        describe(scene, o);
        return std::string(text);
    };
    for (int y = 0; y < ref.height; ++y)
        for (int x = 0; x < ref.width; ++x) {
            const std::size_t p = ref.index(x, y);
            if (ref.triangleId[p] != fast.triangleId[p] || ref.objectId[p] != fast.objectId[p])
                fuzz::finding(where(x, y) + "ids " + std::to_string(ref.triangleId[p]) + "/" +
                              std::to_string(ref.objectId[p]) + " (reference) vs " + std::to_string(fast.triangleId[p]) +
                              "/" + std::to_string(fast.objectId[p]));
            if (ref.depth[p] != fast.depth[p])
                fuzz::finding(where(x, y) + "depth " + std::to_string(ref.depth[p]) + " (reference) vs " +
                              std::to_string(fast.depth[p]));
            ++counts.compared;
            for (int k = 0; k < 3; ++k) {
                const int a = toByte(ref.color[3 * p + k]), b = toByte(fast.color[3 * p + k]);
                if (a - b <= 1 && b - a <= 1) continue;
                const ReferencePixel at = probeReferencePixel(scene, o, x, y);
                if (at.covered && at.smallestLightCosine < kStepMargin) {
                    ++counts.atTheStep;
                    break;
                }
                char shadingPoints[256] = "";
                for (int i = 0; i < at.points; ++i) {
                    const std::size_t used = std::strlen(shadingPoints);
                    std::snprintf(shadingPoints + used, sizeof shadingPoints - used, " P (%.6g, %.6g, %.6g) N (%.6g, %.6g, %.6g)",
                                  at.eyePosition[i].x, at.eyePosition[i].y, at.eyePosition[i].z, at.eyeNormal[i].x,
                                  at.eyeNormal[i].y, at.eyeNormal[i].z);
                }
                fuzz::finding(where(x, y) + "channel " + std::to_string(k) + " " + std::to_string(a) +
                              " (reference) vs " + std::to_string(b) + "; shading " + std::to_string(int(at.shading)) +
                              ", smallest |N.L| " + std::to_string(at.smallestLightCosine) + ", eye space:" + shadingPoints);
            }
        }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    Choices c(data, size);
    RenderOptions o;
    o.width = 1 + c.below(96);
    o.height = 1 + c.below(72);
    o.tileWidth = 8 * (1 + c.below(16));
    o.tileHeight = 8 * (1 + c.below(16));
    const int shading = c.below(4);
    if (shading > 0) o.shading = Shading(shading - 1);
    o.cull = Cull(c.below(3));
    o.interpolation = Interpolation(c.below(2));
    o.isa = Isa(c.below(4)); // Scalar .. Avx512; the Renderer caps it to the CPU's
    o.threads = 1 + c.below(2);
    const Scene scene = randomScene(c);
    try {
        validateScene(scene, o);
    } catch (const Error&) {
        return 0; // refused, as it may be
    }
    // One Renderer per thread count, kept across inputs (its arena).
    static std::unique_ptr<Renderer> renderers[2];
    std::unique_ptr<Renderer>& renderer = renderers[o.threads - 1];
    if (!renderer) renderer = std::make_unique<Renderer>(o);
    renderer->setOptions(o);
    Framebuffer ref, fast;
    renderReference(scene, o, ref);
    renderer->render(scene, fast);
    compare(scene, ref, fast, o, isaName(renderer->isa()));
    return 0;
}

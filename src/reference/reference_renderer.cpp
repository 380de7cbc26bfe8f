// The scalar reference renderer: the definition of what phongrast draws.
//
// One mesh, one triangle, one pixel at a time, on one thread: scan the
// triangle's bounding box, test the three fixed-point edge functions, test
// depth ("less"), shade and write. Barycentrics come straight from the edge
// functions (lambda_i = E_i / sum E) and are made perspective-correct with the
// vertices' 1/w, so this file can be checked by reading.
#include "frame/frame_context.h"
#include "geometry/face_normal.h"
#include "geometry/fixed_point.h"
#include "geometry/primitive_assembly.h"
#include "geometry/vertex_stage.h"
#include "reference/reference_probe.h"
#include "shade/phong_lighting.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace phongrast {
namespace {

// Perspective-correct barycentrics from the unbiased edge values (the bias
// only decides ownership of edge pixels): lambda_i = E_i / w_i, normalised.
struct Barycentrics {
    double lambda[3], sum; // unnormalised, and their sum
    float b1, b2;          // lambda_1 / sum, lambda_2 / sum
};

Barycentrics barycentrics(const RasterTriangle& t, const FrameContext& frame, const std::int64_t e[3])
{
    const bool perspective = frame.viewport.interpolation == Interpolation::Perspective;
    Barycentrics b;
    b.sum = 0.0;
    for (int i = 0; i < 3; ++i) {
        const float invW = perspective ? 1.0f / t.vertex[i]->clip.w : 1.0f;
        b.lambda[i] = double(e[i] - t.bias[i]) / double(doubleArea(t)) * invW;
        b.sum += b.lambda[i];
    }
    b.b1 = float(b.lambda[1] / b.sum);
    b.b2 = float(b.lambda[2] / b.sum);
    return b;
}

// a0 + b1 (a1 - a0) + b2 (a2 - a0): equal vertex values come out exactly, so
// a constant colour (emissive alone) stays one colour per object.
glm::vec3 mix(const Barycentrics& b, const glm::vec3& a0, const glm::vec3& a1, const glm::vec3& a2)
{
    return a0 + b.b1 * (a1 - a0) + b.b2 * (a2 - a0);
}

struct LitPoint {
    glm::vec3 P, N; // eye space; N unit
};

// Phong's lit point: on the pixel's view ray, at its interpolated eye depth w
// (shade/eye_from_pixel.h), with the interpolated, renormalised normal. The
// normal is sum_i lambda_i n_i / sum in double: vertex normals may nearly
// cancel (a near-plane clip between opposite normals leaves a vertex normal
// of length 1e-5), where a float form such as n0 + b1 (n1 - n0) + ... would
// lose the direction's leading digits.
LitPoint phongLitPoint(const RasterTriangle& t, const FrameContext& frame, const Barycentrics& b, int x, int y,
                       float depth)
{
    const ClipVertex &v0 = *t.vertex[0], &v1 = *t.vertex[1], &v2 = *t.vertex[2];
    const double w = (b.lambda[0] * v0.clip.w + b.lambda[1] * v1.clip.w + b.lambda[2] * v2.clip.w) / b.sum;
    const glm::vec3 P = frame.lights.eyeFromPixel.at(float(x) + 0.5f, float(y) + 0.5f, float(w), depth);
    const glm::vec3 n = glm::vec3((b.lambda[0] * glm::dvec3(v0.eyeNormal) + b.lambda[1] * glm::dvec3(v1.eyeNormal) +
                                   b.lambda[2] * glm::dvec3(v2.eyeNormal)) /
                                  b.sum);
    const float len = glm::length(n);
    return {P, len > 0.0f ? n / len : geometricNormal(t)};
}

glm::vec3 shadePixel(const RasterTriangle& t, const MeshFrame& mesh, const FrameContext& frame,
                     const std::int64_t e[3], int x, int y, float depth)
{
    if (mesh.shading == Shading::Flat) return t.flatColor;
    const Barycentrics b = barycentrics(t, frame, e);
    if (mesh.shading == Shading::Gouraud) return mix(b, t.vertex[0]->color, t.vertex[1]->color, t.vertex[2]->color);
    const LitPoint lit = phongLitPoint(t, frame, b, x, y, depth);
    if (mesh.mesh->colors.empty()) return shadePoint(mesh.mesh->material, frame.lights, lit.P, lit.N);
    // kd = ka = the vertex colours interpolated (perspective-correct, like the normal).
    const glm::vec3 color = mix(b, t.vertex[0]->color, t.vertex[1]->color, t.vertex[2]->color);
    return shadePoint(withVertexColor(mesh.mesh->material, color), frame.lights, lit.P, lit.N);
}

// Where probeReferencePixel() wants its pixel described.
struct PixelWatch {
    int x, y;
    const std::vector<ClipVertex>* meshVertices; // the vertex stage's output for the mesh being drawn
    ReferencePixel* out;
};

float smallestLightCosine(const EyeLights& lights, const glm::vec3& P, const glm::vec3& N)
{
    float smallest = std::numeric_limits<float>::infinity();
    for (const EyePointLight& light : lights.points) {
        const glm::vec3 toLight = light.position - P;
        const float d = glm::length(toLight);
        if (d > 0.0f && !std::isinf(d)) smallest = std::min(smallest, std::abs(glm::dot(N, toLight / d)));
    }
    for (const EyeDirectionalLight& light : lights.directionals)
        smallest = std::min(smallest, std::abs(glm::dot(N, light.towardsLight)));
    return smallest;
}

void describePixel(const RasterTriangle& t, const MeshFrame& mesh, const FrameContext& frame, const std::int64_t e[3],
                   int x, int y, float depth, const PixelWatch& watch)
{
    ReferencePixel& p = *watch.out;
    p = ReferencePixel{};
    p.covered = true;
    p.shading = mesh.shading;
    if (mesh.shading == Shading::Phong) {
        const LitPoint lit = phongLitPoint(t, frame, barycentrics(t, frame, e), x, y, depth);
        p.points = 1;
        p.eyePosition[0] = lit.P;
        p.eyeNormal[0] = lit.N;
    } else {
        // The colour comes from the mesh triangle's own vertices (a clipped
        // vertex's colour is interpolated from theirs) or its centroid.
        const glm::uvec3 tri = mesh.mesh->triangles[t.triangleId];
        const ClipVertex* v[3] = {&(*watch.meshVertices)[tri.x], &(*watch.meshVertices)[tri.y],
                                  &(*watch.meshVertices)[tri.z]};
        if (mesh.shading == Shading::Gouraud) {
            p.points = 3;
            for (int i = 0; i < 3; ++i) {
                p.eyePosition[i] = v[i]->eyePos;
                p.eyeNormal[i] = v[i]->eyeNormal;
            }
        } else {
            p.points = 1;
            p.eyePosition[0] = (v[0]->eyePos + v[1]->eyePos + v[2]->eyePos) / 3.0f;
            p.eyeNormal[0] = unitFaceNormal(v[0]->eyePos, v[1]->eyePos, v[2]->eyePos, glm::vec3(0.0f, 0.0f, 1.0f));
        }
    }
    for (int i = 0; i < p.points; ++i)
        p.smallestLightCosine =
            std::min(p.smallestLightCosine, smallestLightCosine(frame.lights, p.eyePosition[i], p.eyeNormal[i]));
}

void rasterize(const RasterTriangle& t, const MeshFrame& mesh, const FrameContext& frame, Framebuffer& fb,
               FrameStats& stats, const PixelWatch* watch)
{
    for (int y = t.minY; y <= t.maxY; ++y) {
        for (int x = t.minX; x <= t.maxX; ++x) {
            std::int64_t e[3];
            bool inside = true;
            for (int i = 0; i < 3; ++i) {
                e[i] = edgeAt(t, i, x - t.minX, y - t.minY);
                inside = inside && e[i] >= 0;
            }
            if (!inside) continue;
            ++stats.pixelsCovered;
            const float z = depthAt(t, x, y);
            const std::size_t p = fb.index(x, y);
            if (!(z < fb.depth[p])) continue;
            const glm::vec3 c = shadePixel(t, mesh, frame, e, x, y, z);
            ++stats.pixelsShaded;
            fb.depth[p] = z;
            fb.color[3 * p + 0] = c.x;
            fb.color[3 * p + 1] = c.y;
            fb.color[3 * p + 2] = c.z;
            fb.triangleId[p] = t.triangleId + 1;
            fb.objectId[p] = mesh.objectId + 1;
            if (watch && watch->x == x && watch->y == y) describePixel(t, mesh, frame, e, x, y, z, *watch);
        }
    }
}

void draw(const FrameContext& frame, const RenderOptions& options, Framebuffer& fb, FrameStats* statsOut,
          std::chrono::steady_clock::time_point start, PixelWatch* watch = nullptr)
{
    fb.resize(options.width, options.height);
    fb.clear(frame.background);

    FrameStats stats;
    stats.isa = "reference";
    AssemblyCounters counters;
    std::vector<ClipVertex> vertices;
    std::vector<std::uint8_t> outcodes;
    std::vector<ScreenVertex> screen;
    std::deque<ClipVertex> clipped;
    RasterTriangle triangles[kMaxRasterTrianglesPerTriangle];
    for (const MeshFrame& mesh : frame.meshes) {
        if (mesh.mesh->triangles.empty()) continue; // draws nothing (and may lack normals)
        runVertexStage(mesh, frame.lights, vertices);
        if (watch) watch->meshVertices = &vertices;
        outcodes.resize(vertices.size());
        computeOutcodes(frame, vertices.data(), vertices.size(), outcodes.data());
        screen.resize(vertices.size());
        projectVertices(frame, vertices.data(), vertices.size(), screen.data());
        const std::uint32_t count = std::uint32_t(mesh.mesh->triangles.size());
        stats.trianglesIn += count;
        for (std::uint32_t t = 0; t < count; ++t) {
            const int made = assembleTriangle(frame, mesh, vertices.data(), screen.data(), outcodes.data(), t, clipped,
                                              triangles, counters);
            for (int i = 0; i < made; ++i) rasterize(triangles[i], mesh, frame, fb, stats, watch);
            clipped.clear();
        }
    }
    stats.trianglesCulled = counters.culled;
    stats.trianglesClipped = counters.clipped;
    stats.trianglesRasterized = counters.rasterized;
    stats.msTotal = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (statsOut) *statsOut = stats;
}

} // namespace

ReferencePixel probeReferencePixel(const Scene& scene, const RenderOptions& options, int x, int y)
{
    FrameContext frame;
    makeFrameContext(scene, options, frame);
    ReferencePixel pixel;
    PixelWatch watch{x, y, nullptr, &pixel};
    Framebuffer fb;
    draw(frame, options, fb, nullptr, std::chrono::steady_clock::now(), &watch);
    return pixel;
}

void renderReference(const Scene& scene, const RenderOptions& options, Framebuffer& fb, FrameStats* stats)
{
    const auto start = std::chrono::steady_clock::now();
    FrameContext frame;
    makeFrameContext(scene, options, frame);
    draw(frame, options, fb, stats, start);
}

void renderReference(const PreparedScene& scene, const RenderOptions& options, Framebuffer& fb, FrameStats* stats)
{
    const auto start = std::chrono::steady_clock::now();
    FrameContext frame;
    makeFrameContext(scene, options, frame);
    draw(frame, options, fb, stats, start);
}

namespace {

// Drawn into a Framebuffer of its own, then converted: the reference has
// one way of drawing, and the conversion is the fast path's (copyToTarget).
template <class AnyScene>
void referenceIntoTarget(const AnyScene& scene, const RenderOptions& options, const RenderTarget& target,
                         FrameStats* stats)
{
    const auto start = std::chrono::steady_clock::now();
    FrameContext frame;
    makeFrameContext(scene, options, frame);
    validateTarget(target, options.width, options.height); // before a byte is written
    Framebuffer fb;
    draw(frame, options, fb, stats, start);
    copyToTarget(fb, target);
}

} // namespace

void renderReference(const Scene& scene, const RenderOptions& options, const RenderTarget& target, FrameStats* stats)
{
    referenceIntoTarget(scene, options, target, stats);
}

void renderReference(const PreparedScene& scene, const RenderOptions& options, const RenderTarget& target,
                     FrameStats* stats)
{
    referenceIntoTarget(scene, options, target, stats);
}

} // namespace phongrast

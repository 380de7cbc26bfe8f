// The scalar reference renderer: the definition of what phongrast draws.
//
// One mesh, one triangle, one pixel at a time, on one thread: scan the
// triangle's bounding box, test the three fixed-point edge functions, test
// depth ("less"), shade and write. Barycentrics come straight from the edge
// functions (lambda_i = E_i / sum E) and are made perspective-correct with the
// vertices' 1/w, so this file can be checked by reading.
#include "frame/frame_context.h"
#include "geometry/fixed_point.h"
#include "geometry/primitive_assembly.h"
#include "geometry/vertex_stage.h"
#include "shade/phong_lighting.h"

#include <chrono>

namespace phongrast {
namespace {

glm::vec3 shadePixel(const RasterTriangle& t, const MeshFrame& mesh, const FrameContext& frame,
                     const std::int64_t e[3], int x, int y, float depth)
{
    if (mesh.shading == Shading::Flat) return t.flatColor;
    // Unbiased edge values: the bias only decides ownership of edge pixels.
    const bool perspective = frame.viewport.interpolation == Interpolation::Perspective;
    double lambda[3], sum = 0.0;
    for (int i = 0; i < 3; ++i) {
        const float invW = perspective ? 1.0f / t.vertex[i]->clip.w : 1.0f;
        lambda[i] = double(e[i] - t.bias[i]) / double(doubleArea(t)) * invW;
        sum += lambda[i];
    }
    const float b1 = float(lambda[1] / sum), b2 = float(lambda[2] / sum);
    // a0 + b1 (a1 - a0) + b2 (a2 - a0): equal vertex values come out exactly,
    // so a constant colour (emissive alone) stays one colour per object.
    const auto mix = [b1, b2](const glm::vec3& a0, const glm::vec3& a1, const glm::vec3& a2) {
        return a0 + b1 * (a1 - a0) + b2 * (a2 - a0);
    };
    const ClipVertex &v0 = *t.vertex[0], &v1 = *t.vertex[1], &v2 = *t.vertex[2];
    if (mesh.shading == Shading::Gouraud) return mix(v0.color, v1.color, v2.color);
    // The lit point: on the pixel's view ray, at its interpolated eye depth
    // w (shade/eye_from_pixel.h).
    const double w = (lambda[0] * v0.clip.w + lambda[1] * v1.clip.w + lambda[2] * v2.clip.w) / sum;
    const glm::vec3 P = frame.lights.eyeFromPixel.at(float(x) + 0.5f, float(y) + 0.5f, float(w), depth);
    const glm::vec3 n = mix(v0.eyeNormal, v1.eyeNormal, v2.eyeNormal);
    const float len = glm::length(n);
    const glm::vec3 N = len > 0.0f ? n / len : geometricNormal(t);
    return shadePoint(mesh.mesh->material, frame.lights, P, N);
}

void rasterize(const RasterTriangle& t, const MeshFrame& mesh, const FrameContext& frame, Framebuffer& fb,
               FrameStats& stats)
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
        }
    }
}

void draw(const FrameContext& frame, const RenderOptions& options, Framebuffer& fb, FrameStats* statsOut,
          std::chrono::steady_clock::time_point start)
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
        outcodes.resize(vertices.size());
        computeOutcodes(frame, vertices.data(), vertices.size(), outcodes.data());
        screen.resize(vertices.size());
        projectVertices(frame, vertices.data(), vertices.size(), screen.data());
        const std::uint32_t count = std::uint32_t(mesh.mesh->triangles.size());
        stats.trianglesIn += count;
        for (std::uint32_t t = 0; t < count; ++t) {
            const int made = assembleTriangle(frame, mesh, vertices.data(), screen.data(), outcodes.data(), t, clipped,
                                              triangles, counters);
            for (int i = 0; i < made; ++i) rasterize(triangles[i], mesh, frame, fb, stats);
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

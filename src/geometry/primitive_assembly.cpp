#include "geometry/primitive_assembly.h"

#include "debug/dcheck.h"
#include "geometry/vertex_stage.h"

namespace phongrast {

void computeOutcodes(const FrameContext& frame, const ClipVertex* vertices, std::size_t count, std::uint8_t* out)
{
    for (std::size_t i = 0; i < count; ++i)
        out[i] = isFinite(vertices[i]) ? std::uint8_t(outcode(vertices[i].clip, frame.planes)) : kNonFinite;
}

void projectVertices(const FrameContext& frame, const ClipVertex* vertices, std::size_t count, ScreenVertex* out)
{
    for (std::size_t i = 0; i < count; ++i) out[i] = projectVertex(vertices[i].clip, frame.viewport);
}

int assembleTriangle(const FrameContext& frame, const MeshFrame& mesh, const ClipVertex* vertices,
                     const ScreenVertex* screen, const std::uint8_t* outcodes, std::uint32_t t,
                     std::deque<ClipVertex>& clipped,
                     RasterTriangle out[kMaxRasterTrianglesPerTriangle], AssemblyCounters& counters)
{
    PHONGRAST_DCHECK_LT(t, mesh.mesh->triangles.size());
    const glm::uvec3 index = mesh.mesh->triangles[t];
    // The vertex stage made one vertex (and outcode and projection) per
    // position; validation refused indices beyond them.
    PHONGRAST_DCHECK_LT(index.x, mesh.mesh->positions.size());
    PHONGRAST_DCHECK_LT(index.y, mesh.mesh->positions.size());
    PHONGRAST_DCHECK_LT(index.z, mesh.mesh->positions.size());
    const ClipVertex* v[3] = {&vertices[index.x], &vertices[index.y], &vertices[index.z]};
    const unsigned c0 = outcodes[index.x], c1 = outcodes[index.y], c2 = outcodes[index.z];
    if ((c0 & c1 & c2) || c0 == kNonFinite || c1 == kNonFinite || c2 == kNonFinite) { // all outside one plane, or inf/NaN
        ++counters.culled;
        return 0;
    }
    const glm::vec3 flat = mesh.shading == Shading::Flat ? flatColor(mesh, frame.lights, *v[0], *v[1], *v[2])
                                                         : glm::vec3(0.0f);
    const ClipVertex* polygon[kMaxClippedVertices] = {v[0], v[1], v[2]};
    ScreenVertex projected[kMaxClippedVertices] = {screen[index.x], screen[index.y], screen[index.z]};
    int count = 3;
    if (c0 | c1 | c2) {
        ++counters.clipped;
        ClipVertex result[kMaxClippedVertices];
        count = clipTriangle(*v[0], *v[1], *v[2], frame.planes, result);
        PHONGRAST_DCHECK_LE(count, kMaxClippedVertices);
        for (int i = 0; i < count; ++i) {
            clipped.push_back(result[i]);
            polygon[i] = &clipped.back();
            projected[i] = projectVertex(result[i].clip, frame.viewport);
        }
    }
    const bool interpolates = mesh.shading != Shading::Flat;
    int made = 0;
    for (int i = 1; i + 1 < count; ++i) {
        RasterTriangle& r = out[made];
        const ClipVertex* corner[3] = {polygon[0], polygon[i], polygon[i + 1]};
        const ScreenVertex cornerScreen[3] = {projected[0], projected[i], projected[i + 1]};
        if (!setupTriangle(corner, cornerScreen, frame.viewport, interpolates, r)) continue;
        r.triangleId = t;
        if (!interpolates) r.flatColor = flat; // in bary2's place
        ++made;
    }
    if (made == 0) ++counters.culled;
    counters.rasterized += std::uint64_t(made);
    return made;
}

} // namespace phongrast

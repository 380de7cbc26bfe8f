// The vertex stage (KernelTable::transformVertices) in SIMD lanes, next to
// its scalar definition, geometry/vertex_stage.h.
#pragma once

#ifndef PHONGRAST_ISA_NAMESPACE
#error "include an ISA header (simd/vfloat*_*.h) before geometry/vertex_stage_simd.h"
#endif

#include "debug/dcheck.h"
#include "geometry/clip_triangle.h"
#include "geometry/triangle_setup.h"
#include "raster/kernel_table.h"
#include "shade/phong_lighting_simd.h"
#include "simd/vmath.h"

#include <cstddef>
#include <cstdint>

namespace phongrast::PHONGRAST_ISA_NAMESPACE {

// The vertex stage moves whole records as float words: positions, normals
// and colours as packed float triples, ClipVertex as 13 floats in field
// order, ScreenVertex as 4 words.
static_assert(sizeof(glm::vec3) == 3 * sizeof(float));
static_assert(sizeof(ClipVertex) == 13 * sizeof(float) && offsetof(ClipVertex, clip) == 0 &&
              offsetof(ClipVertex, eyePos) == 4 * sizeof(float) && offsetof(ClipVertex, eyeNormal) == 7 * sizeof(float) &&
              offsetof(ClipVertex, color) == 10 * sizeof(float));
static_assert(sizeof(ScreenVertex) == 4 * sizeof(float) && offsetof(ScreenVertex, y) == 4 &&
              offsetof(ScreenVertex, z) == 8 && offsetof(ScreenVertex, invW) == 12);

// geometry/vertex_stage.h for W vertices at once. Clip and eye positions and
// normals follow glm's operation order exactly (mat4 * vec4 is
// (m0 x + m1 y) + (m2 z + m3 w), mat3 * vec3 is (m0 x + m1 y) + m2 z, no
// FMA), so they are bit-identical to transformVertex: clip coordinates decide
// coverage and depth. out[i] receives vertex i, for i in [begin, end).
// Colored: the mesh has vertex colours (a separate instantiation, so that a
// mesh without them runs the code it always ran).
template<int W, bool Colored>
void transformVerticesOf(const FrameContext& frame, const MeshFrame& mesh, std::size_t begin, std::size_t end,
                         ClipVertex* out, ScreenVertex* screen, std::uint8_t* outcodes)
{
    using F = vfloat<W>;
    using I = vint<W>;
    const F guardX(frame.planes.guardX), guardY(frame.planes.guardY);
    const EyeLights& lights = frame.lights;
    const F width(float(frame.viewport.width)), height(float(frame.viewport.height));
    const F maxFixed{float(kMaxFixed)};
    const glm::vec3* positions = mesh.mesh->positions.data();
    const glm::vec3* normals = mesh.mesh->normals.data();
    const glm::mat4& E = mesh.eyeFromObject;
    const glm::mat4& C = mesh.clipFromObject;
    const glm::mat3& Nm = mesh.normalToEye;
    const bool gouraud = mesh.shading == Shading::Gouraud;
    // Vertex colours (empty, or one per position): Gouraud lights each vertex
    // with kd = ka = its colour, Flat and Phong keep the colour in color.
    LightingLanes<W> lighting;
    if (gouraud) lighting.prepare(mesh.mesh->material, lights, Colored);
    // The lanes read positions and normals [begin, end) (the tail lanes
    // repeat vertex i): both arrays must hold them.
    PHONGRAST_DCHECK_LE(begin, end);
    PHONGRAST_DCHECK_LE(end, mesh.mesh->positions.size());
    PHONGRAST_DCHECK_LE(end, mesh.mesh->normals.size());
    for (std::size_t i = begin; i < end; i += W) {
        const int n = int(end - i < std::size_t(W) ? end - i : std::size_t(W));
        // Lane k's position, normal (and colour) from vertex i + k: a full
        // group's 3 W packed floats by loadTriples; a tail group's vertices are
        // first copied to a full group on the stack, the lanes past the end
        // repeating vertex i.
        const auto loadVec3s = [&](const glm::vec3* a) {
            const float* from = reinterpret_cast<const float*>(a + i);
            alignas(64) float tail[3 * W];
            if (n < W) {
                __builtin_memcpy(tail, from, std::size_t(n) * sizeof(glm::vec3));
                for (int k = n; k < W; ++k) __builtin_memcpy(tail + 3 * k, from, sizeof(glm::vec3));
                from = tail;
            }
            F v[3];
            loadTriples(from, v);
            return vvec3<W>{v[0], v[1], v[2]};
        };
        const vvec3<W> position = loadVec3s(positions), normal = loadVec3s(normals);
        const F x = position.x, y = position.y, z = position.z;
        const F nx = normal.x, ny = normal.y, nz = normal.z;
        const auto row4 = [&](const glm::mat4& M, int r) {
            return (F(M[0][r]) * x + F(M[1][r]) * y) + (F(M[2][r]) * z + F(M[3][r])); // w = 1
        };
        const F cx = row4(C, 0), cy = row4(C, 1), cz = row4(C, 2), cw = row4(C, 3);
        const vvec3<W> P = {row4(E, 0), row4(E, 1), row4(E, 2)};
        // projectVertex, operation by operation.
        const F invW = F(1.0f) / cw;
        const auto snap = [&](F pixels) {
            F s = pixels * F(float(kSubpixelScale));
            s = select(s >= -maxFixed, s, -maxFixed); // also NaN
            s = select(s > maxFixed, maxFixed, s);
            return toInt(round(s)); // lrint: ties to even
        };
        const I sx = snap((cx * invW * F(0.5f) + F(0.5f)) * width);
        const I sy = snap((F(0.5f) - cy * invW * F(0.5f)) * height);
        const F sz = cz * invW;
        // computeOutcodes: outcode() plane by plane (NaN counts as outside),
        // kNonFinite when a clip or eye coordinate is inf or NaN (x - x != 0).
        const auto outside = [](F distance, int plane) { return select(distance >= F(0.0f), I(0), I(1 << plane)); };
        const I code = outside(cz, 0) | outside(cw - cz, 1) | outside(cx + guardX * cw, 2) |
                       outside(guardX * cw - cx, 3) | outside(cy + guardY * cw, 4) | outside(guardY * cw - cy, 5);
        const auto finite = [](F v) { return (v - v) == F(0.0f); };
        const vbool<W> allFinite = finite(cx) & finite(cy) & finite(cz) & finite(cw) & finite(P.x) & finite(P.y) &
                                   finite(P.z);
        const I codes = select(allFinite, code, I(kNonFinite));
        const vvec3<W> n3 = {(F(Nm[0][0]) * nx + F(Nm[1][0]) * ny) + F(Nm[2][0]) * nz,
                             (F(Nm[0][1]) * nx + F(Nm[1][1]) * ny) + F(Nm[2][1]) * nz,
                             (F(Nm[0][2]) * nx + F(Nm[1][2]) * ny) + F(Nm[2][2]) * nz};
        const F len = sqrt((n3.x * n3.x + n3.y * n3.y) + n3.z * n3.z);
        const vbool<W> hasLength = len > F(0.0f);
        const F safeLen = select(hasLength, len, F(1.0f));
        const vvec3<W> N = select(hasLength, vvec3<W>{n3.x / safeLen, n3.y / safeLen, n3.z / safeLen},
                                  vvec3<W>{F(0.0f), F(0.0f), F(1.0f)});
        vvec3<W> color = {F(0.0f), F(0.0f), F(0.0f)};
        if constexpr (Colored) {
            const vvec3<W> albedo = loadVec3s(mesh.mesh->colors.data()); // one per position (validated)
            color = gouraud ? shadePointsColored(lighting, P, N, albedo) : albedo;
        } else if (gouraud) {
            color = shadePoints(lighting, P, N);
        }
        // The records: a full group's straight into out, screen and outcodes
        // by transposing stores (ScreenVertex's int32 x, y moved as float
        // words), a tail group's first into a full group on the stack, of
        // which the first n vertices are copied.
        const F record[13] = {cx, cy, cz, cw, P.x, P.y, P.z, N.x, N.y, N.z, color.x, color.y, color.z};
        const auto store = [&](float* records, float* screenWords, std::uint8_t* codeBytes) {
            storeRecords13(records, record);
            storeQuads(screenWords, asFloat(sx), asFloat(sy), sz, invW);
            storeBytes(codeBytes, codes);
        };
        if (n == W) {
            store(reinterpret_cast<float*>(out + i), reinterpret_cast<float*>(screen + i), outcodes + i);
        } else {
            alignas(64) float tailOut[13 * W], tailScreen[4 * W];
            alignas(64) std::uint8_t tailCodes[W];
            store(tailOut, tailScreen, tailCodes);
            __builtin_memcpy(out + i, tailOut, std::size_t(n) * sizeof(ClipVertex));
            __builtin_memcpy(screen + i, tailScreen, std::size_t(n) * sizeof(ScreenVertex));
            __builtin_memcpy(outcodes + i, tailCodes, std::size_t(n));
        }
    }
}

template<int W>
void transformVertices(const FrameContext& frame, const MeshFrame& mesh, std::size_t begin, std::size_t end,
                       ClipVertex* out, ScreenVertex* screen, std::uint8_t* outcodes)
{
    if (mesh.mesh->colors.empty()) transformVerticesOf<W, false>(frame, mesh, begin, end, out, screen, outcodes);
    else transformVerticesOf<W, true>(frame, mesh, begin, end, out, screen, outcodes);
}

} // namespace phongrast::PHONGRAST_ISA_NAMESPACE

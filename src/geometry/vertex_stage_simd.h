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
        struct {
            alignas(64) float position[3][W];
            alignas(64) float normal[3][W];
        } in;
        for (int k = 0; k < W; ++k) {
            const std::size_t v = i + std::size_t(k < n ? k : 0); // tail lanes repeat a real vertex
            // Members, not glm's operator[]: a template instantiated here
            // would be compiled with this instruction set's flags.
            in.position[0][k] = positions[v].x, in.position[1][k] = positions[v].y, in.position[2][k] = positions[v].z;
            in.normal[0][k] = normals[v].x, in.normal[1][k] = normals[v].y, in.normal[2][k] = normals[v].z;
        }
        const F x = F::load(in.position[0]), y = F::load(in.position[1]), z = F::load(in.position[2]);
        const F nx = F::load(in.normal[0]), ny = F::load(in.normal[1]), nz = F::load(in.normal[2]);
        const auto row4 = [&](const glm::mat4& M, int r) {
            return (F(M[0][r]) * x + F(M[1][r]) * y) + (F(M[2][r]) * z + F(M[3][r])); // w = 1
        };
        // ClipVertex's fields, W lanes each, written out lane by lane below.
        struct {
            alignas(64) float clip[4][W];
            alignas(64) float eyePos[3][W];
            alignas(64) float eyeNormal[3][W];
            alignas(64) float color[3][W];
        } res;
        const F cx = row4(C, 0), cy = row4(C, 1), cz = row4(C, 2), cw = row4(C, 3);
        cx.store(res.clip[0]), cy.store(res.clip[1]), cz.store(res.clip[2]), cw.store(res.clip[3]);
        const vvec3<W> P = {row4(E, 0), row4(E, 1), row4(E, 2)};
        // projectVertex, operation by operation.
        alignas(64) float screenZ[2][W];
        alignas(64) std::int32_t screenXY[2][W];
        const F invW = F(1.0f) / cw;
        const auto snap = [&](F pixels) {
            F s = pixels * F(float(kSubpixelScale));
            s = select(s >= -maxFixed, s, -maxFixed); // also NaN
            s = select(s > maxFixed, maxFixed, s);
            return toInt(round(s)); // lrint: ties to even
        };
        snap((cx * invW * F(0.5f) + F(0.5f)) * width).store(screenXY[0]);
        snap((F(0.5f) - cy * invW * F(0.5f)) * height).store(screenXY[1]);
        (cz * invW).store(screenZ[0]);
        invW.store(screenZ[1]);
        // computeOutcodes: outcode() plane by plane (NaN counts as outside),
        // kNonFinite when a clip or eye coordinate is inf or NaN (x - x != 0).
        const auto outside = [](F distance, int plane) { return select(distance >= F(0.0f), I(0), I(1 << plane)); };
        const I code = outside(cz, 0) | outside(cw - cz, 1) | outside(cx + guardX * cw, 2) |
                       outside(guardX * cw - cx, 3) | outside(cy + guardY * cw, 4) | outside(guardY * cw - cy, 5);
        const auto finite = [](F v) { return (v - v) == F(0.0f); };
        const vbool<W> allFinite = finite(cx) & finite(cy) & finite(cz) & finite(cw) & finite(P.x) & finite(P.y) &
                                   finite(P.z);
        alignas(64) std::int32_t codes[W];
        select(allFinite, code, I(kNonFinite)).store(codes);
        const vvec3<W> n3 = {(F(Nm[0][0]) * nx + F(Nm[1][0]) * ny) + F(Nm[2][0]) * nz,
                             (F(Nm[0][1]) * nx + F(Nm[1][1]) * ny) + F(Nm[2][1]) * nz,
                             (F(Nm[0][2]) * nx + F(Nm[1][2]) * ny) + F(Nm[2][2]) * nz};
        const F len = sqrt((n3.x * n3.x + n3.y * n3.y) + n3.z * n3.z);
        const vbool<W> hasLength = len > F(0.0f);
        const F safeLen = select(hasLength, len, F(1.0f));
        const vvec3<W> N = select(hasLength, vvec3<W>{n3.x / safeLen, n3.y / safeLen, n3.z / safeLen},
                                  vvec3<W>{F(0.0f), F(0.0f), F(1.0f)});
        P.x.store(res.eyePos[0]), P.y.store(res.eyePos[1]), P.z.store(res.eyePos[2]);
        N.x.store(res.eyeNormal[0]), N.y.store(res.eyeNormal[1]), N.z.store(res.eyeNormal[2]);
        vvec3<W> color = {F(0.0f), F(0.0f), F(0.0f)};
        if constexpr (Colored) {
            const glm::vec3* colors = mesh.mesh->colors.data(); // one per position (validated)
            alignas(64) float rgb[3][W];
            for (int k = 0; k < W; ++k) {
                const std::size_t v = i + std::size_t(k < n ? k : 0);
                rgb[0][k] = colors[v].x, rgb[1][k] = colors[v].y, rgb[2][k] = colors[v].z;
            }
            const vvec3<W> albedo = {F::load(rgb[0]), F::load(rgb[1]), F::load(rgb[2])};
            color = gouraud ? shadePointsColored(lighting, P, N, albedo) : albedo;
        } else if (gouraud) {
            color = shadePoints(lighting, P, N);
        }
        color.x.store(res.color[0]), color.y.store(res.color[1]), color.z.store(res.color[2]);
        for (int k = 0; k < n; ++k) {
            ClipVertex& v = out[i + std::size_t(k)];
            v.clip = {res.clip[0][k], res.clip[1][k], res.clip[2][k], res.clip[3][k]};
            v.eyePos = {res.eyePos[0][k], res.eyePos[1][k], res.eyePos[2][k]};
            v.eyeNormal = {res.eyeNormal[0][k], res.eyeNormal[1][k], res.eyeNormal[2][k]};
            v.color = {res.color[0][k], res.color[1][k], res.color[2][k]};
            screen[i + std::size_t(k)] = {screenXY[0][k], screenXY[1][k], screenZ[0][k], screenZ[1][k]};
            outcodes[i + std::size_t(k)] = std::uint8_t(codes[k]);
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

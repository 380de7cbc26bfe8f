// Set-up of W mesh triangles at once: geometry/triangle_setup.cpp's
// arithmetic, lane by lane, for the common case; every other triangle goes
// through the scalar assembleTriangle. Either way the records are the same
// bytes, flat colours aside (tests/test_lane_setup.cpp compares them).
//
// A lane is set up here when its triangle needs no clipping (all three
// outcodes 0, which also means finite) and its vertices spread less than
// kLaneSetupSpread subpixels on each axis. Then every integer fits int32:
// the doubled area is a difference of two products of spreads (< 2^29), and
// each edge value at the box origin is a sum of two products of a spread and
// an offset below the spread plus a pixel (< 2^30). The planes are computed
// in double exactly as the scalar code does (same operations, same order, no
// FMA), so they round to the same floats.
//
// Flat shading's one colour per triangle is lit in the lanes too (the
// SIMD lighting: within the kernels' colour tolerance of the scalar
// flatColor, not bit-identical), from the same centroid and unit geometric
// normal, computed with the scalar code's operations.
//
// Output stays in submission order: lanes are written out in order, a lane
// that needs the scalar path is handed to assembleTriangle in its place.
#pragma once

#ifndef PHONGRAST_ISA_NAMESPACE
#error "include an ISA header (simd/vfloat*_*.h) before geometry/triangle_setup_simd.h"
#endif

#include "debug/dcheck.h"
#include "geometry/primitive_assembly.h"
#include "raster/kernel_table.h"
#include "shade/phong_lighting_simd.h"

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace phongrast::PHONGRAST_ISA_NAMESPACE {

inline constexpr std::int32_t kLaneSetupSpread = 1 << 14; // subpixels: 64 pixels

// A ClipVertex as floats (the flat colour's gathers read its eye position).
inline constexpr int kClipVertexFloats = int(sizeof(ClipVertex) / sizeof(float));
inline constexpr int kEyePositionFloat = int(offsetof(ClipVertex, eyePos) / sizeof(float));
inline constexpr int kColorFloat = int(offsetof(ClipVertex, color) / sizeof(float));
static_assert(sizeof(ClipVertex) % sizeof(float) == 0 && offsetof(ClipVertex, eyePos) % sizeof(float) == 0 &&
              offsetof(ClipVertex, color) % sizeof(float) == 0);
// The 16-byte loads of the flat colour's gathers stay inside their vertex:
// the eye position and the normal's x; the normal's z and the colour, its last field.
static_assert(kEyePositionFloat + 4 <= kClipVertexFloats && kColorFloat + 3 == kClipVertexFloats);

// One Plane (a, b, c) of W lanes, and the planes a set-up computes for
// each lane's RasterTriangle.
template<int W> struct PlaneLanes {
    float a[W], b[W], c[W];
};
template<int W> struct SetupPlanes {
    PlaneLanes<W> depth;
    PlaneLanes<W> bary[3]; // bary0, bary1, bary2
};

// geometry/face_normal.h's unitFaceNormal(P0, P1, P2, +Z) in each lane, with
// the same operations: glm's cross, (x x + y y) + z z without FMA, sqrt and
// division. orientation (1 or -1 per lane, an exact scaling) flips the
// normal of a lane whose vertices 1 and 2 are swapped.
template<int W> inline vvec3<W> unitFaceNormals(const vvec3<W> P[3], vfloat<W> orientation)
{
    using F = vfloat<W>;
    const vvec3<W> a = P[1] - P[0], b = P[2] - P[0];
    const vvec3<W> n = {(a.y * b.z - b.y * a.z) * orientation, (a.z * b.x - b.z * a.x) * orientation,
                        (a.x * b.y - b.x * a.y) * orientation};
    const F len = sqrt((n.x * n.x + n.y * n.y) + n.z * n.z);
    const vbool<W> hasLength = len > F(0.0f);
    const F safe = select(hasLength, len, F(1.0f));
    return select(hasLength, vvec3<W>{n.x / safe, n.y / safe, n.z / safe}, vvec3<W>{F(0.0f), F(0.0f), F(1.0f)});
}

// A step of W back faces as one BackFaceGroup (frame_data.h) in `record`'s
// place, its summary in `summary`: the union of the drawn lanes' boxes, and
// a bound of their depths taken from the vertices' depths alone (no plane
// is computed). Inside a triangle the exact plane is a convex combination of
// its vertices' depths, so no less than their least, zLo. depthAt evaluates
// float planes rounded from it, (c + a dx) + b dy: a few roundings, each
// within 2^-24 of a term's size, and the terms' sizes are bounded here from
// integers and the depths' magnitude zAbs: |a| <= 256 zAbs (|stepX_0| +
// |stepX_1| + |stepX_2|) / area per pixel (b alike), dx <= the box width,
// and |c| (the plane at the box origin) <= zAbs + |a| (the vertices'
// spread + 2 pixels) + |b| (likewise), the box origin lying within that of
// every vertex. zLo minus 2^-18 of that size (64 roundings' worth) is below
// every depth depthAt gives at a pixel the triangle covers. Returns false,
// writing nothing, when the union exceeds job.groupSide pixels a side.
template<int W>
inline bool writeBackFaceGroup(const SetupJob& job, std::uint32_t first, vbool<W> drawn, const vfloat<W> zs[3],
                               vint<W> area, const vint<W> steps[2][3], vint<W> spreadX, vint<W> spreadY,
                               const vint<W> (&box)[4], RasterTriangle& record, TriangleSummary& summary)
{
    using F = vfloat<W>;
    using I = vint<W>;
    const F zLo = min(min(zs[0], zs[1]), zs[2]);
    const F zAbs = max(max(abs(zs[0]), abs(zs[1])), abs(zs[2]));
    I sum[2];
    for (int axis = 0; axis < 2; ++axis) {
        const I* s = steps[axis];
        sum[axis] = (max(s[0], I(0) - s[0]) + max(s[1], I(0) - s[1])) + max(s[2], I(0) - s[2]);
    }
    // Undrawn lanes may have no area: their quotients are never read.
    const F perStep = zAbs * F(float(kSubpixelScale)) / toFloat(max(area, I(1)));
    const F a = toFloat(sum[0]) * perStep, b = toFloat(sum[1]) * perStep;
    const F toPixels(1.0f / float(kSubpixelScale));
    const F reachX = (toFloat(box[2] - box[0]) + toFloat(spreadX) * toPixels) + F(2.0f);
    const F reachY = (toFloat(box[3] - box[1]) + toFloat(spreadY) * toPixels) + F(2.0f);
    const F size = (zAbs + a * reachX) + b * reachY;
    const F lo = zLo - (size * F(0x1p-18f) + F(0x1p-100f));
    // The drawn lanes' extremes: the others hold values that change none.
    const int x0 = reduceMin(select(drawn, box[0], I(INT32_MAX))), y0 = reduceMin(select(drawn, box[1], I(INT32_MAX)));
    const int x1 = reduceMax(select(drawn, box[2], I(INT32_MIN))), y1 = reduceMax(select(drawn, box[3], I(INT32_MIN)));
    const float nearest = reduceMin(select(drawn, select(lo <= F(0.0f), F(0.0f), select(lo >= F(1.0f), F(1.0f), lo)), F(1.0f)));
    // At most W boxes of one tile each, when in one tile (else unused).
    const auto areaSum = std::uint32_t(reduceAdd(select(drawn, (box[2] - box[0] + I(1)) * (box[3] - box[1] + I(1)), I(0))));
    if (x1 - x0 >= job.groupSide || y1 - y0 >= job.groupSide) return false;

    BackFaceGroup group{};
    group.firstTriangle = first;
    group.lanes = std::uint32_t(W);
    group.minX = std::int16_t(x0), group.minY = std::int16_t(y0);
    group.maxX = std::int16_t(x1), group.maxY = std::int16_t(y1);
    group.nearest = nearest;
    std::memcpy(static_cast<void*>(&record), &group, sizeof group);
    TriangleSummary s{nearest, first, TriangleSummary::kSeveralTiles, 0, 0, 1, 0};
    placeInTile(s, job, x0, y0, x1, y1, areaSum);
    summary = s;
    return true;
}

// Colored: the mesh has vertex colours, which flat shading averages (a
// separate instantiation, so that a mesh without them runs the code it
// always ran).
template<int W, bool Colored>
SetupProgress setupTrianglesOf(const SetupJob& job, std::uint32_t first, std::uint32_t end, RasterTriangle* out,
                               TriangleSummary* summary, std::size_t capacity)
{
    using F = vfloat<W>;
    using I = vint<W>;
    using B = vbool<W>;
    using D = vdouble;
    const FrameContext& frame = *job.frame;
    const MeshFrame& mesh = *job.mesh;
    const Viewport& vp = frame.viewport;
    const glm::uvec3* triangles = mesh.mesh->triangles.data();
    const ClipVertex* vertices = job.vertices;
    const bool interpolates = mesh.shading != Shading::Flat;
    const bool perspective = vp.interpolation == Interpolation::Perspective;
    AssemblyCounters& counters = *job.counters;
    // Flat colours: the mesh's lighting constants, broadcast once per call;
    // with vertex colours (which the vertex stage left in ClipVertex::color),
    // kd = ka = their average over the triangle.
    LightingLanes<W> lighting;
    if (!interpolates) lighting.prepare(mesh.mesh->material, frame.lights, Colored);
    // Flat views for the gathers: a uvec3 is three packed words, a
    // ScreenVertex four (x, y, z, 1/w; gatherQuads moves their bits as floats).
    static_assert(sizeof(glm::uvec3) == 12 && sizeof(ScreenVertex) == 16);
    const auto* indices = reinterpret_cast<const std::uint32_t*>(triangles);
    const auto* screenFloats = reinterpret_cast<const float*>(job.screen);
    static_assert(sizeof(ClipVertex) == 13 * sizeof(float) && offsetof(ClipVertex, eyePos) == 4 * sizeof(float));
    const auto* vertexFloats = reinterpret_cast<const float*>(vertices);
    // Gather offsets are int32: 13 floats per vertex.
    const bool gatherable = mesh.mesh->positions.size() < (std::size_t(1) << 27);
    // The vertex array's address as two 32-bit words, for the records' vertex pointers.
    const std::uint64_t base = reinterpret_cast<std::uintptr_t>(vertices);
    const I baseLow{std::int32_t(std::uint32_t(base))}, baseHigh{std::int32_t(std::uint32_t(base >> 32))};
    const I signBit{std::int32_t(0x80000000u)}; // flips unsigned order into signed
    PHONGRAST_DCHECK_LE(first, end);
    PHONGRAST_DCHECK_LE(end, mesh.mesh->triangles.size());

    std::size_t written = 0;
    // The scalar path for triangle t, its records' summaries after them.
    const auto assemble = [&](std::uint32_t t) {
        const int made = assembleTriangle(frame, mesh, job.vertices, job.screen, job.outcodes, t, *job.clipped,
                                          out + written, counters);
        for (int m = 0; m < made; ++m, ++written) summary[written] = summarize(out[written], job);
    };
    std::uint32_t t = first;
    constexpr std::size_t kMost = kMaxRasterTrianglesPerTriangle; // records of one clipped triangle
    for (; t < end; t += W) {
        const int n = int(end - t < std::uint32_t(W) ? end - t : std::uint32_t(W));
        if (W == 1 || !gatherable) {
            // No lanes to gain from at W = 1 (where plain int32 arithmetic on
            // a triangle the lane path would reject could overflow); vertex
            // indices too large for 32-bit gather offsets.
            int k = 0;
            for (; k < n && capacity - written >= kMost; ++k) assemble(t + std::uint32_t(k));
            if (k < n) {
                t += std::uint32_t(k);
                break;
            }
            continue;
        }
        // The lanes' vertices: a full group's index triangles are W packed
        // triples (loaded, not gathered: the vertex gathers wait on them);
        // idle lanes of the last group repeat its first triangle.
        I index[3], x[3], y[3], code(0);
        if (n == W) {
            loadTriples(indices + 3 * std::size_t(t), index);
        } else {
            const I lane = I::iota();
            const I corner0 = select(lane < I(n), lane, I(0)) * I(3);
            for (int v = 0; v < 3; ++v) index[v] = gather(indices + 3 * std::size_t(t), corner0 + I(v));
        }
        // The gathers below (screen vertices, outcodes, eye positions) are
        // unchecked by AddressSanitizer: every lane's index must name a
        // vertex of the mesh (validation refused the others).
        if constexpr (dcheck::kOn) {
            alignas(64) std::uint32_t lanes[3][W];
            for (int v = 0; v < 3; ++v) index[v].store(lanes[v]);
            for (int v = 0; v < 3; ++v)
                for (int k = 0; k < W; ++k) PHONGRAST_DCHECK_LT(lanes[v][k], mesh.mesh->positions.size());
        }
        F zs[3], ws[3];
        for (int v = 0; v < 3; ++v) {
            F screen[4]; // a ScreenVertex is four words: x, y, z, 1/w
            gatherQuads(screenFloats, index[v], screen);
            x[v] = asInt(screen[0]);
            y[v] = asInt(screen[1]);
            zs[v] = screen[2];
            ws[v] = perspective ? screen[3] : F(1.0f);
            code = code | gatherBytes(job.outcodes, index[v]);
        }
        const I x0 = x[0], y0 = y[0];
        I x1 = x[1], y1 = y[1], x2 = x[2], y2 = y[2];
        const I loX = min(min(x0, x1), x2), hiX = max(max(x0, x1), x2);
        const I loY = min(min(y0, y1), y2), hiY = max(max(y0, y1), y2);
        const B small = (hiX - loX < I(kLaneSetupSpread)) & (hiY - loY < I(kLaneSetupSpread));
        const B simple = small & (code == I(0));

        const I signedArea = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0);
        const B front = signedArea < I(0); // counter-clockwise in NDC
        B drawn = simple & (signedArea != I(0));
        if (vp.cull == Cull::Back) drawn = drawn & front;
        if (vp.cull == Cull::Front) drawn = andnot(front, drawn);
        // Interior-positive order: swap vertices 1 and 2 of front faces.
        const I area = select(front, I(0) - signedArea, signedArea);
        {
            const I sx1 = select(front, x2, x1), sy1 = select(front, y2, y1);
            x2 = select(front, x1, x2), y2 = select(front, y1, y2);
            x1 = sx1, y1 = sy1;
        }
        const I minX = max(I(0), (loX + I(kSubpixelScale - 1 - kHalfPixel)) >> kSubpixelBits);
        const I minY = max(I(0), (loY + I(kSubpixelScale - 1 - kHalfPixel)) >> kSubpixelBits);
        const I maxX = min(I(vp.width - 1), (hiX - I(kHalfPixel)) >> kSubpixelBits);
        const I maxY = min(I(vp.height - 1), (hiY - I(kHalfPixel)) >> kSubpixelBits);
        drawn = drawn & !(minX > maxX) & !(minY > maxY);
        static_assert(W < 32);
        const unsigned lanesOfGroup = (1u << n) - 1u;
        const unsigned simpleBits = bits(simple);
        const unsigned unclippedBits = bits(code == I(0)); // at most one record each, lane path or not
        unsigned drawnBits = bits(drawn);

        // Set-up results per lane; all but area are filled only
        // when some lane is drawn, and read for drawn lanes only.
        alignas(64) std::int32_t stepX[3][W], stepY[3][W], edge[3][W], areaLanes[W];
        alignas(64) SetupPlanes<W> planes;
        alignas(64) float nearestLanes[W];
        alignas(64) std::int32_t tileLanes[2][W]; // see summarize()
        // The drawn lanes' records, a row of 16 words per line: built in
        // lanes and transposed, each row then one copy (RasterTriangle's
        // lines are 16 words each).
        alignas(64) std::uint32_t coverageLine[W][16], lightingLine[W][16];
        area.store(areaLanes);
        if (drawnBits) {
            const I originX = (minX << kSubpixelBits) + I(kHalfPixel), originY = (minY << kSubpixelBits) + I(kHalfPixel);
            const I xs[3] = {x0, x1, x2}, ys[3] = {y0, y1, y2};
            B inside[4] = {B(true), B(true), B(true), B(true)};
            I edgeLanes[3], stepXLanes[3], stepYLanes[3], biasLanes[3];
            for (int i = 0; i < 3; ++i) {
                const int a = (i + 1) % 3, b = (i + 2) % 3;
                const I dx = xs[b] - xs[a], dy = ys[b] - ys[a];
                const I sx = I(0) - dy, sy = dx;
                sx.store(stepX[i]), sy.store(stepY[i]);
                const I e = sx * (originX - xs[a]) + sy * (originY - ys[a]); // unbiased
                e.store(edge[i]);
                const B topLeft = ((dy == I(0)) & (dx > I(0))) | (dy < I(0));
                const I edgeBias = select(topLeft, I(0), I(-1));
                edgeLanes[i] = e, stepXLanes[i] = sx, stepYLanes[i] = sy, biasLanes[i] = edgeBias;
                // coversABoxCentre's edge values at the centres (0, 0), (1, 0),
                // (0, 1), (1, 1) of the box (int32: a lane triangle spans
                // less than kLaneSetupSpread subpixels).
                const I e0 = e + edgeBias, ex = sx << kSubpixelBits, ey = sy << kSubpixelBits;
                for (int c = 0; c < 4; ++c)
                    inside[c] = inside[c] & !(e0 + ((c & 1) ? ex : I(0)) + ((c & 2) ? ey : I(0)) < I(0));
            }
            // A box of at most 2 x 2 pixels whose centres are all outside: culled
            // here, as the scalar set-up culls it.
            {
                const I w = maxX - minX, h = maxY - minY;
                const B tiny = (w < I(2)) & (h < I(2));
                const B covers = inside[0] | (inside[1] & (w > I(0))) | (inside[2] & (h > I(0))) |
                                 (inside[3] & (w > I(0)) & (h > I(0)));
                drawn = drawn & (covers | !tiny);
                drawnBits = bits(drawn);
            }
            if (job.groupSide > 0 && n == W && simpleBits == lanesOfGroup && drawnBits != 0 &&
                (drawnBits & bits(front)) == 0 && capacity > written) {
                const I steps[2][3] = {{stepXLanes[0], stepXLanes[1], stepXLanes[2]},
                                       {stepYLanes[0], stepYLanes[1], stepYLanes[2]}};
                if (writeBackFaceGroup<W>(job, t, drawn, zs, area, steps, hiX - loX, hiY - loY,
                                          {minX, minY, maxX, maxY}, out[written], summary[written])) {
                    ++written;
                    const int drawnCount = __builtin_popcount(drawnBits);
                    counters.rasterized += std::size_t(drawnCount);
                    counters.culled += std::size_t(n - drawnCount);
                    continue;
                }
            }

            // Planes, the scalar code's double arithmetic on D::size lanes at a time.
            alignas(64) float z[3][W], w[3][W];
            zs[0].store(z[0]), ws[0].store(w[0]);
            select(front, zs[2], zs[1]).store(z[1]), select(front, ws[2], ws[1]).store(w[1]);
            select(front, zs[1], zs[2]).store(z[2]), select(front, ws[1], ws[2]).store(w[2]);
            for (int h = 0; h < W; h += D::size) {
                const D inv = D(1.0) / D::load(areaLanes + h);
                D a[3], b[3], c[3];
                for (int i = 0; i < 3; ++i) {
                    a[i] = D::load(stepX[i] + h) * D(double(kSubpixelScale)) * inv;
                    b[i] = D::load(stepY[i] + h) * D(double(kSubpixelScale)) * inv;
                    c[i] = D::load(edge[i] + h) * inv;
                }
                const auto makePlane = [&](const float (*value)[W], PlaneLanes<W>& plane) {
                    const D v0 = D::load(value[0] + h), v1 = D::load(value[1] + h), v2 = D::load(value[2] + h);
                    ((a[0] * v0 + a[1] * v1) + a[2] * v2).storeFloat(plane.a + h);
                    ((b[0] * v0 + b[1] * v1) + b[2] * v2).storeFloat(plane.b + h);
                    ((c[0] * v0 + c[1] * v1) + c[2] * v2).storeFloat(plane.c + h);
                };
                makePlane(z, planes.depth);
                if (interpolates) {
                    for (int i = 0; i < 3; ++i) { // bary_i: plane i scaled by its vertex's 1/w
                        const D wi = D::load(w[i] + h);
                        PlaneLanes<W>& bary = planes.bary[i];
                        (a[i] * wi).storeFloat(bary.a + h);
                        (b[i] * wi).storeFloat(bary.b + h);
                        (c[i] * wi).storeFloat(bary.c + h);
                    }
                }
            }

            {
                // summarize()'s tile and area, as TriangleSummary's third and
                // fourth words (little-endian; the x86-64 ABI puts the first
                // bit-field in the low bits).
                B one(false);
                I column(0), row(0);
                if (job.tileShiftX >= 0 && job.tileShiftY >= 0) {
                    column = minX >> job.tileShiftX, row = minY >> job.tileShiftY;
                    one = (column == (maxX >> job.tileShiftX)) & (row == (maxY >> job.tileShiftY));
                }
                select(one, column | (row << 16), I(TriangleSummary::kSeveralTiles)).store(tileLanes[0]);
                const I area = select(one, (maxX - minX + I(1)) * (maxY - minY + I(1)), I(0));
                (area | (select(front, I(1), I(0)) << 31)).store(tileLanes[1]);
            }
            {
                // nearestDepth(), bit for bit: depthLowerBound's operations on
                // the float planes, without the near corner's terms (they are
                // zeros, which change no sum but a zero's sign, and the clamp
                // maps every zero to +0).
                const F a = F::load(planes.depth.a), b = F::load(planes.depth.b), c = F::load(planes.depth.c);
                const F ax = a * toFloat(maxX - minX), by = b * toFloat(maxY - minY);
                const F size = (abs(c) + abs(ax)) + abs(by);
                const F lo = ((c + min(ax, F(0.0f))) + min(by, F(0.0f))) - (size * F(0x1p-19f) + F(0x1p-100f));
                select(lo <= F(0.0f), F(0.0f), select(lo >= F(1.0f), F(1.0f), lo)).store(nearestLanes);
            }
            vvec3<W> flatColor = {F(0.0f), F(0.0f), F(0.0f)};
            if (!interpolates) {
                // flatColor(): lit at the centroid ((a + b) + c) / 3 with the unit
                // normal of (b - a) x (c - a), submitted vertex order.
                // Each vertex's eye position by one 16-byte load (it and the
                // normal's x) rather than three gathers.
                vvec3<W> P[3];
                for (int v = 0; v < 3; ++v) {
                    F q[4];
                    gatherQuadsStrided(vertexFloats + kEyePositionFloat, index[v], std::size_t(kClipVertexFloats), q);
                    P[v] = {q[0], q[1], q[2]};
                }
                const vvec3<W> N = unitFaceNormals<W>(P, F(1.0f));
                const vvec3<W> sum = (P[0] + P[1]) + P[2];
                const vvec3<W> centroid = {sum.x / F(3.0f), sum.y / F(3.0f), sum.z / F(3.0f)};
                vvec3<W> c;
                if constexpr (Colored) {
                    vvec3<W> C[3];
                    for (int v = 0; v < 3; ++v) { // the 16 bytes ending with the colour (the vertex's last)
                        F q[4];
                        gatherQuadsStrided(vertexFloats + kColorFloat - 1, index[v], std::size_t(kClipVertexFloats), q);
                        C[v] = {q[1], q[2], q[3]};
                    }
                    const vvec3<W> colorSum = (C[0] + C[1]) + C[2];
                    const vvec3<W> color = {colorSum.x / F(3.0f), colorSum.y / F(3.0f), colorSum.z / F(3.0f)};
                    c = shadePointsColored(lighting, centroid, N, color);
                } else {
                    c = shadePoints(lighting, centroid, N);
                }
                flatColor = c;
            }
            {
                // RasterTriangle's words, lane by lane (little-endian: an
                // int64's low word first, int16 pairs and bytes packed low
                // first).
                I word[16];
                for (int i = 0; i < 3; ++i) { // edgeAtOrigin: the biased value, sign-extended
                    word[2 * i] = edgeLanes[i] + biasLanes[i];
                    word[2 * i + 1] = word[2 * i] >> 31;
                }
                word[6] = stepXLanes[0], word[7] = stepXLanes[1], word[8] = stepYLanes[0], word[9] = stepYLanes[1];
                word[10] = minX | (minY << 16), word[11] = maxX | (maxY << 16);
                word[12] = asInt(F::load(planes.depth.a)), word[13] = asInt(F::load(planes.depth.b));
                word[14] = asInt(F::load(planes.depth.c));
                word[15] = I(std::int32_t(t)) + I::iota(); // triangleId
                transposeRows16(word, coverageLine);
                if (interpolates) {
                    for (int i = 0; i < 3; ++i) {
                        word[3 * i] = asInt(F::load(planes.bary[i].a)), word[3 * i + 1] = asInt(F::load(planes.bary[i].b));
                        word[3 * i + 2] = asInt(F::load(planes.bary[i].c));
                    }
                } else {
                    for (int j = 0; j < 6; ++j) word[j] = I(0);
                    word[6] = asInt(flatColor.x), word[7] = asInt(flatColor.y), word[8] = asInt(flatColor.z);
                }
                word[9] = (biasLanes[0] & I(0xff)) | ((biasLanes[1] & I(0xff)) << 8) | ((biasLanes[2] & I(0xff)) << 16) |
                          (select(front, I(1), I(0)) << 24); // bias[3], frontFacing
                // The vertex pointers in interior-positive order, as 64-bit
                // words: vertices + index is the byte offset 13 index words
                // (< 2^31: gatherable) times 4, in a low and a high word, plus
                // the base with the low word's carry.
                const I order[3] = {index[0], select(front, index[2], index[1]), select(front, index[1], index[2])};
                for (int v = 0; v < 3; ++v) {
                    const I words = order[v] * I(kClipVertexFloats);
                    const I offsetLow = words << 2, low = baseLow + offsetLow;
                    const B carry = (low ^ signBit) < (offsetLow ^ signBit);
                    word[10 + 2 * v] = low;
                    word[11 + 2 * v] = baseHigh + srl(words, 30) + select(carry, I(1), I(0));
                }
                transposeRows16(word, lightingLine);
            }
        }

        // The group's records, at most: one per drawn lane and per lane the
        // scalar path takes without clipping (an outcode of 0: a triangle too
        // big for the lanes), kMost per lane the clipper may cut. Without that
        // room, set-up stops before the group.
        {
            const unsigned bigBits = ~simpleBits & unclippedBits;
            const std::size_t need =
                std::size_t(__builtin_popcount(((drawnBits & simpleBits) | bigBits) & lanesOfGroup)) +
                kMost * std::size_t(__builtin_popcount(~unclippedBits & lanesOfGroup));
            if (capacity - written < need) break;
        }
        // Write the drawn lanes out; hand the others to the scalar path, in order.
        const auto writeLane = [&](int k) {
            {
                std::uint32_t words[4];
                std::memcpy(&words[0], &nearestLanes[k], 4);
                words[1] = t + std::uint32_t(k);
                words[2] = std::uint32_t(tileLanes[0][k]), words[3] = std::uint32_t(tileLanes[1][k]);
                std::memcpy(&summary[written], words, sizeof words);
            }
            auto* bytes = reinterpret_cast<unsigned char*>(out + written++);
            std::memcpy(bytes, coverageLine[k], 64);
            std::memcpy(bytes + 64, lightingLine[k], 64);
        };
        if ((simpleBits & lanesOfGroup) == lanesOfGroup) {
            const unsigned drawnOfGroup = drawnBits & lanesOfGroup;
            const int drawnCount = __builtin_popcount(drawnOfGroup);
            counters.rasterized += std::size_t(drawnCount);
            counters.culled += std::size_t(n - drawnCount);
            for (unsigned d = drawnOfGroup; d; d &= d - 1u) writeLane(__builtin_ctz(d));
            continue;
        }
        for (int k = 0; k < n; ++k) {
            const std::uint32_t bit = 1u << k;
            if (!(simpleBits & bit)) {
                assemble(t + std::uint32_t(k));
                continue;
            }
            if (!(drawnBits & bit)) {
                ++counters.culled;
                continue;
            }
            ++counters.rasterized;
            writeLane(k);
        }
    }
    PHONGRAST_DCHECK_LE(written, capacity);
    return {t < end ? t : end, std::uint32_t(written)};
}

template<int W>
SetupProgress setupTriangles(const SetupJob& job, std::uint32_t first, std::uint32_t end, RasterTriangle* out,
                             TriangleSummary* summary, std::size_t capacity)
{
    if (job.mesh->mesh->colors.empty()) return setupTrianglesOf<W, false>(job, first, end, out, summary, capacity);
    return setupTrianglesOf<W, true>(job, first, end, out, summary, capacity);
}

} // namespace phongrast::PHONGRAST_ISA_NAMESPACE

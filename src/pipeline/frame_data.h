// The frame data the pipeline's stages hand on, and nothing else: the one
// contract between them, in the spirit of llvmpipe's lp_scene.h. The frame
// set-up (src/frame) resolves a FrameContext of MeshFrames; the vertex stage
// and the clipper (src/geometry) make ClipVertex and ScreenVertex; set-up
// makes a RasterTriangle record and its TriangleSummary; binning (src/bin)
// files BinEntry lists per tile; the tiles (src/frame, src/raster, src/shade)
// read them. Every stage includes this header, none includes another stage's
// to learn what it is handed.
//
// Spaces: object --model--> world --view--> eye --projection--> clip.
// The projection maps eye z in [-near, -far] to clip depth z/w in [0, 1].
#pragma once

#include "geometry/clip_vertex.h"
#include "phongrast/render.h"
#include "shade/eye_lights.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace phongrast {

// ---- Projection and clipping -------------------------------------------------

// A vertex after projection, computed once per vertex by the vertex stage
// (and by set-up for the clipper's new vertices): snapped subpixel position,
// NDC depth z/w and 1/w.
struct ScreenVertex {
    std::int32_t x, y;
    float z, invW;
};

struct Viewport {
    int width, height;
    Cull cull;
    Interpolation interpolation;
};

// The guard band the clipper keeps coordinates inside (geometry/clip_triangle.h).
struct ClipPlanes {
    float guardX; // gx: |x| <= gx w keeps x inside the guard band
    float guardY;
};

// ---- Set-up records (geometry/triangle_setup.h) ----------------------------

struct Plane {
    float a, b, c;
    float at(float dx, float dy) const { return (c + a * dx) + b * dy; }
};

// Two 64-byte lines, one per pass: the visibility pass reads the first
// (coverage and depth), lighting the second. A million-triangle frame holds
// ~130 MB of these, far beyond cache, so bytes per triangle are time: the
// object id is the mesh's (known per batch, not stored), edge 2's steps are
// derived, the box is 16-bit (image sides are at most kMaxImageSide).
struct alignas(64) RasterTriangle {
    // Edge i: biased value at the centre of pixel (minX, minY).
    std::int64_t edgeAtOrigin[3];
    // Steps per subpixel of edges 0 and 1 (|step| < 2^24, fixed_point.h).
    // The steps of a triangle's three edges sum to zero (they are the
    // negated sides), so edge 2's are minus the sum: see stepX(), stepY().
    std::int32_t stepX01[2], stepY01[2];
    // Inclusive pixel bounding box, clipped to the viewport.
    std::int16_t minX, minY, maxX, maxY;
    Plane depth;              // window depth z/w in [0, 1], clamped on use
    std::uint32_t triangleId; // index within its mesh

    // Perspective-correct barycentrics: plane i is lambda_i / w_i (lambda_i /
    // 1 with Interpolation::Linear), and b_i = plane_i / (plane_0 + plane_1 +
    // plane_2), the sum being 1/w. Inside the triangle the three are >= 0, so
    // the sum never cancels, and each b_i keeps its own precision where it is
    // tiny: 1 - b_1 - b_2 would not, and a normal interpolated from nearly
    // opposite vertex normals (a near-plane clip between them) needs it. Not
    // set for Shading::Flat, which interpolates nothing and keeps its one
    // colour where bary2 would be.
    Plane bary0, bary1;
    union {
        Plane bary2;
        glm::vec3 flatColor; // Shading::Flat: the triangle's one colour
    };
    std::int8_t bias[3]; // 0 for a top or left edge, -1 otherwise
    // Counter-clockwise as submitted; set-up then swapped vertices 1 and 2 so
    // that the interior is positive.
    bool frontFacing;
    // The three vertices (eye position, normal, Gouraud colour), in the
    // interior-positive order. They point into storage that outlives the
    // triangle: the frame's vertex arrays, or the clipper's output
    // (primitive_assembly.h).
    const ClipVertex* vertex[3];
};
static_assert(sizeof(RasterTriangle) == 128, "two cache lines");
static_assert(offsetof(RasterTriangle, bary0) == 64, "lighting starts the second line");

// What binning and the back end need of a set-up triangle without reading
// its record (which is far out of cache on a big mesh): its one tile, box
// area and facing, to bin it; its nearest depth, to skip it behind a tile's
// depth bound; its id, for the write-out.
struct TriangleSummary {
    static constexpr std::uint16_t kSeveralTiles = 0xffff;
    float nearest;            // nearestDepth(record)
    std::uint32_t triangleId; // record.triangleId
    // The tile holding the record's whole box, or column kSeveralTiles: the
    // box spans tiles, or the job's tiles are not powers of two (binning then
    // reads the record's box).
    std::uint16_t column, row;
    std::uint32_t area : 30;  // the box's pixels, when in one tile (at most kMaxTileSide^2)
    // The record is a BackFaceGroup: nearest is its bound, triangleId its
    // first triangle's, area the sum of its triangles' boxes.
    std::uint32_t group : 1;
    std::uint32_t frontFacing : 1; // record.frontFacing
};
static_assert(sizeof(TriangleSummary) == 16);

// Back faces whose set-up waits for the tiles: a closed mesh's front faces
// hide nearly all of them, and a tile that its front faces have drawn can
// tell from its depth bounds that the group's triangles lie behind
// everything it holds there, unread and never set up. Made by set-up in
// place of the records of `lanes` consecutive mesh triangles (one step of
// its lanes) when all that survived its culls face away and their boxes
// stay within a few tiles; a tile that cannot skip the group sets those
// triangles up itself (the same kernel, so the same records). It fills the
// first line of a record's place in its batch (the second is left as it
// was: nothing reads it); its box lies where a record's does, so that
// binning reads either alike.
struct alignas(64) BackFaceGroup {
    std::uint32_t firstTriangle; // mesh index of the first of the group's triangles
    std::uint32_t lanes;         // the group's triangles, firstTriangle onwards
    std::uint32_t padding[8];    // zero, up to the box
    // The union of the boxes of the triangles that survived set-up's culls.
    std::int16_t minX, minY, maxX, maxY;
    // At most every depth any of them has at a pixel it covers.
    float nearest;
};
static_assert(sizeof(BackFaceGroup) == 64 && sizeof(BackFaceGroup) <= sizeof(RasterTriangle));
static_assert(offsetof(BackFaceGroup, minX) == offsetof(RasterTriangle, minX) &&
              offsetof(BackFaceGroup, maxY) == offsetof(RasterTriangle, maxY));

// ---- Binning (bin/triangle_batch.h) ------------------------------------------

// A triangle in a tile's bin, with what the tile needs of it before (or
// instead of) reading its record: its facing, to draw front faces first; its
// nearest depth, to skip it behind the tile's depth bound; its id, for the
// write-out. Read in order, so the tile's only scattered reads are the
// records of the triangles it draws.
struct BinEntry {
    static constexpr std::uint32_t kBackFacing = 0x80000000u, kGroup = 0x40000000u, kIndex = 0x3fffffffu;
    // Index into TriangleBatch::triangles, | kBackFacing for a back face,
    // | kGroup (with kBackFacing) for a BackFaceGroup (nearest its bound,
    // triangleId its first triangle's).
    std::uint32_t triangle;
    float nearest;          // TriangleSummary's
    std::uint32_t triangleId;
};

// ---- The frame -------------------------------------------------------------

struct MeshFrame {
    const Mesh* mesh;          // with one normal per position
    glm::mat4 eyeFromObject;   // view * model
    glm::mat4 clipFromObject;  // projection * view * model
    glm::mat3 normalToEye;     // inverse transpose of eyeFromObject's 3x3
    Shading shading;           // after the options' override
    std::uint32_t objectId;
};

// A mesh that came without normals, with the averaged normals derived for it
// (scene/vertex_normals.h, which also splits vertices at creases). Kept from
// frame to frame and derived again only when the geometry or the crease angle
// changes: deriving costs far more than checking (geometryHash).
struct DerivedNormals {
    bool valid = false;
    std::uint64_t geometryHash = 0;
    std::size_t positionCount = 0, triangleCount = 0;
    float creaseDegrees = 0.0f;
    Mesh mesh; // derived geometry; name, model, material and shading copied each frame
};

struct FrameContext {
    View view;
    glm::mat4 eyeFromWorld, clipFromEye; // view's
    EyeLights lights;
    std::vector<MeshFrame> meshes;
    Viewport viewport;
    ClipPlanes planes;
    glm::vec3 background;
    std::vector<DerivedNormals> derivedNormals; // by mesh index; used for meshes without normals
};

} // namespace phongrast

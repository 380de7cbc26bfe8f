// phongrast — rendering a Scene into a Framebuffer.
//
// Two renderers draw the same image:
// - renderReference(): the scalar reference, one triangle at a time on one
//   thread. It is the definition every fast path is compared with.
// - Renderer: the fast path (tiles on oneTBB workers, SIMD kernels chosen at
//   run time). Coverage, depth and ids equal the reference exactly; colour is
//   within 1 unit of 8 bits per channel, except where the lighting model
//   itself is discontinuous: at a shading point where N.L is 0 for a light
//   to within rounding, the specular term is on in one and off in the other
//   as that rounding falls (README, Reliability).
//
// Framebuffer layout: row-major, top row first, pixel (x, y) sampled at its
// centre (x + 1/2, y + 1/2).
#pragma once

#include "phongrast/export.h"
#include "phongrast/prepared_scene.h"
#include "phongrast/scene.h"
#include "phongrast/target.h"
#include "phongrast/view.h"

#include <cstdint>
#include <new>
#include <optional>
#include <string>
#include <vector>

namespace phongrast {

// Instruction set used by the kernels. Auto picks the machine's (below); a
// higher request than the machine offers is capped to what it has.
enum class Isa : std::uint8_t { Scalar, Sse4, Avx2, Avx512, Auto };

enum class Cull : std::uint8_t { None, Back, Front };

// Perspective-correct is the default (PHONG_SPEC.md section 4); Linear is the
// slides' screen-space interpolation.
enum class Interpolation : std::uint8_t { Perspective, Linear };

// Largest accepted image side, in pixels. Together with the guard band it
// bounds the fixed-point coordinates (see geometry/fixed_point.h).
inline constexpr int kMaxImageSide = 16384;
// Largest tile side (RenderOptions::tileWidth, tileHeight).
inline constexpr int kMaxTileSide = 1024;
// Most worker threads a Renderer or Picker accepts (RenderOptions::threads).
inline constexpr int kMaxThreads = 4096;

struct RenderOptions {
    int width = 1920;
    int height = 1080;
    std::optional<Shading> shading; // overrides every mesh's own shading
    Cull cull = Cull::None;
    Interpolation interpolation = Interpolation::Perspective;
    Isa isa = Isa::Auto;
    int threads = 0;      // 0: every CPU this process may use
    // oneTBB runs at most as many threads at once as the machine has CPUs, a
    // process-wide limit: more threads than that (to test scheduling, say)
    // need it raised, which this does for as long as the Renderer lives (a
    // tbb::global_control, felt by every arena in the process). Off, a
    // Renderer changes no process-wide setting, and threads beyond the CPUs
    // only split the work finer.
    bool raiseThreadLimit = false;
    // Screen tile of the fast path: multiples of 8 up to kMaxTileSide, or
    // 0x0 (the default) for the Renderer to choose 64x64 or 128x128 each
    // frame from what the frame before drew (FrameStats says which). The
    // image is the same at every tile size; only the time differs. 64x64
    // keeps a tile's five planes (depth, slot, RGB; 80 KB) in L2 and gives a
    // 1080p frame 510 tiles to spread over the workers; 128x128 halves the
    // triangle-tile pairs of triangles of tens of pixels, which cost a fixed
    // few hundred instructions each.
    int tileWidth = 0;
    int tileHeight = 0;
};

// Allocator of the Framebuffer's planes: 64-byte (cache-line) aligned, so
// that the fast path's tiles (64 pixels wide by default, multiples of 8 in
// general) write whole lines of an image 16 pixels wide or any multiple
// (1920, say) with non-temporal stores: a line only partly streamed costs
// the memory a merge. Use it for a RenderTarget's planes too.
template<class T> struct LineAlignedAllocator {
    using value_type = T;
    LineAlignedAllocator() = default;
    template<class U> LineAlignedAllocator(const LineAlignedAllocator<U>&) noexcept {}
    T* allocate(std::size_t n) { return static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t(64))); }
    void deallocate(T* p, std::size_t) noexcept { ::operator delete(p, std::align_val_t(64)); }
    template<class U> bool operator==(const LineAlignedAllocator<U>&) const noexcept { return true; }
};
template<class T> using ImagePlane = std::vector<T, LineAlignedAllocator<T>>;

struct PHONGRAST_API Framebuffer {
    int width = 0;
    int height = 0;
    ImagePlane<float> color;            // linear RGB, 3 floats per pixel, unclamped
    ImagePlane<float> depth;            // window depth in [0, 1]; 1 = far plane and background
    ImagePlane<std::uint32_t> triangleId; // triangle index within its mesh + 1; 0 = background
    ImagePlane<std::uint32_t> objectId;   // mesh index + 1; 0 = background

    // Sizes the planes for w x h pixels (their contents are unspecified
    // afterwards: clear() or render into them).
    void resize(int w, int h);
    void clear(const glm::vec3& background);
    std::size_t index(int x, int y) const { return std::size_t(y) * std::size_t(width) + std::size_t(x); }
    glm::vec3 colorAt(int x, int y) const;
};

// Counters of one frame. Times are wall-clock milliseconds.
struct FrameStats {
    std::uint64_t trianglesIn = 0;      // triangles submitted
    std::uint64_t trianglesCulled = 0;  // facing, degenerate, outside the frustum or covering no pixel centre
    std::uint64_t trianglesClipped = 0; // triangles that needed clipping
    std::uint64_t trianglesRasterized = 0; // after clipping (a clipped triangle can become several)
    std::uint64_t trianglesBinned = 0;  // triangle-tile pairs (fast path; a group of back faces whose
                                        // set-up waits for the tiles counts as one pair)
    std::uint64_t tilesTouched = 0;     // tiles with at least one triangle (fast path)
    std::uint64_t pixelsCovered = 0;    // pixel-triangle pairs that passed the edge tests (fast path: of
                                        // triangles not hidden by a tile's depth bound)
    std::uint64_t hiddenByTileDepth = 0; // triangle-tile pairs skipped whole: behind every pixel of the
                                         // tile, or of the tile's blocks they touch (fast path; a group of
                                         // back faces skipped before its set-up counts as one pair, the
                                         // triangles of one set up in a tile one each, so this may exceed
                                         // trianglesBinned)
    std::uint64_t pixelsShaded = 0;     // pixels on which the lighting equation ran
    double msSetup = 0, msRaster = 0, msTotal = 0;
    std::string isa;                    // kernels used
    int threads = 1;
    int tileWidth = 0, tileHeight = 0;  // tile size used (fast path; 0 from the reference)
};

// Checks the scene and options as a frame would (throws Error naming the mesh
// and element when they are malformed) and returns the camera it would be
// drawn with: the scene's, or the quick-look camera fitted to it.
PHONGRAST_API View validateScene(const Scene& scene, const RenderOptions& options);

// The scalar reference renderer, into an owning Framebuffer (resized to the
// options' size) or into a target (drawn into a Framebuffer, then converted
// by copyToTarget).
PHONGRAST_API void renderReference(const Scene& scene, const RenderOptions& options, Framebuffer& out,
                                   FrameStats* stats = nullptr);
PHONGRAST_API void renderReference(const PreparedScene& scene, const RenderOptions& options, Framebuffer& out,
                                   FrameStats* stats = nullptr);
PHONGRAST_API void renderReference(const Scene& scene, const RenderOptions& options, const RenderTarget& target,
                                   FrameStats* stats = nullptr);
PHONGRAST_API void renderReference(const PreparedScene& scene, const RenderOptions& options,
                                   const RenderTarget& target, FrameStats* stats = nullptr);

// The best instruction set of this machine: what the CPU and OS support,
// capped by the environment variable PHONGRAST_ISA (scalar, sse4, avx2,
// avx512 or auto), which makes every part of phongrast, picking included,
// behave as on an older CPU. A PHONGRAST_ISA of another value is an Error.
PHONGRAST_API Isa machineIsa();

// Name of an instruction set ("scalar", "sse4", "avx2", "avx512", "auto").
PHONGRAST_API const char* isaName(Isa isa);
PHONGRAST_API std::optional<Isa> parseIsa(const std::string& name);

} // namespace phongrast

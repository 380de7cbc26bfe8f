// phongrast — the fast renderer: tiles on oneTBB workers, SIMD kernels chosen
// at run time.
//
// Pipeline per frame: the front end runs the vertex stage, clips and sets up
// triangles in batches and bins them into screen tiles, keeping each tile's
// triangles in submission order; the back end works tiles in parallel (work
// stealing), each in cache-resident tile buffers, resolving visibility first
// and lighting each visible pixel once, then writes the tile out. The image
// does not depend on the thread count; coverage, depth and ids equal
// renderReference() exactly and colours are within 1 unit of 8 bits.
//
// A Renderer keeps its worker arena (a tbb::task_arena of its own) and
// buffers between frames. One Renderer renders one frame at a time: calling
// render() on it from two threads at once is not allowed. Separate Renderers
// are independent and may render at the same time, also the same scene. A
// Renderer changes no process-wide oneTBB setting unless asked to
// (RenderOptions::raiseThreadLimit).
#pragma once

#include "phongrast/export.h"
#include "phongrast/render.h"

#include <memory>

namespace phongrast {

class PHONGRAST_API Renderer {
public:
    explicit Renderer(const RenderOptions& options = {}); // Error for bad options
    ~Renderer();
    Renderer(Renderer&&) noexcept; // the moved-from Renderer may only be destroyed or assigned to
    Renderer& operator=(Renderer&&) noexcept;
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    // Takes effect from the next frame. Changing only the size, shading,
    // culling, interpolation, instruction set or tiles keeps the workers.
    void setOptions(const RenderOptions& options);
    const RenderOptions& options() const;
    // The kernels' instruction set after capping options().isa to the CPU.
    Isa isa() const;
    // Worker threads used: options().threads, or the CPUs this process may use.
    int threads() const;

    // One frame of options().width x options().height pixels. A plain Scene
    // is validated whole on every frame; a PreparedScene was validated when
    // it changed. Into a target, only its planes are written (target.h);
    // into a Framebuffer, all four (resized to the frame).
    //
    // Throws Error for a malformed scene or target (before anything is
    // written), std::bad_alloc when memory runs out; the Renderer stays usable
    // after either, for any scene and size.
    void render(const Scene& scene, const RenderTarget& target, FrameStats* stats = nullptr);
    void render(const PreparedScene& scene, const RenderTarget& target, FrameStats* stats = nullptr);
    void render(const Scene& scene, Framebuffer& out, FrameStats* stats = nullptr);
    void render(const PreparedScene& scene, Framebuffer& out, FrameStats* stats = nullptr);

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// The CPUs this process may use: its affinity mask, further limited by a
// cgroup CPU quota (cpu.max or cfs_quota_us) when one is set.
PHONGRAST_API int availableCpus();

} // namespace phongrast

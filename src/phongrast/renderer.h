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
// A Renderer keeps its worker arena and buffers between frames; it is not
// safe to call render() on one Renderer from two threads at once.
#pragma once

#include "phongrast/render.h"

#include <memory>

namespace phongrast {

class Renderer {
public:
    explicit Renderer(const RenderOptions& options = {});
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    void setOptions(const RenderOptions& options);
    const RenderOptions& options() const;
    // The kernels' instruction set after capping options().isa to the CPU.
    Isa isa() const;
    // Worker threads used: options().threads, or the CPUs this process may use.
    int threads() const;

    void render(const Scene& scene, Framebuffer& out, FrameStats* stats = nullptr);

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// The CPUs this process may use: its affinity mask, further limited by a
// cgroup CPU quota (cpu.max or cfs_quota_us) when one is set.
int availableCpus();

} // namespace phongrast

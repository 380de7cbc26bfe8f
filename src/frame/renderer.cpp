// The fast renderer: front end (vertex stage, set-up and binning in batches)
// and back end (tiles), both on oneTBB workers inside one task arena sized to
// the thread count. See phongrast/renderer.h for the contract.
#include "phongrast/renderer.h"

#include "bin/tile_batch_index.h"
#include "bin/tile_grid.h"
#include "bin/triangle_batch.h"
#include "frame/frame_context.h"
#include "frame/tile_size_choice.h"
#include "frame/tile_worker.h"
#include "frame/validate_scene.h"
#include "memory/huge_pages.h"
#include "raster/kernel_table.h"

#include <tbb/blocked_range.h>
#include <tbb/combinable.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <memory>

namespace phongrast {
namespace {

// Triangles per front-end batch. Fixed, never derived from the thread count,
// so the binned order and hence the image are the same at any thread count.
// 2048 triangles amortise a batch's per-tile bookkeeping and still give a
// million-triangle mesh ~500 tasks to balance.
constexpr std::uint32_t kBatchTriangles = 2048;
// Vertices per vertex-stage task.
constexpr std::size_t kVertexChunk = 4096;

// Tiles that held a triangle, and their pixels (within the image).
struct TouchedTiles {
    std::uint64_t tiles = 0, pixels = 0;
};

double msSince(std::chrono::steady_clock::time_point start)
{
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

} // namespace

struct Renderer::Impl {
    RenderOptions options;
    Isa isa = Isa::Scalar;
    int threads = 1;
    std::unique_ptr<tbb::task_arena> arena;
    // oneTBB caps its worker pool at the machine's concurrency; more threads
    // than CPUs (oversubscription, e.g. to test scheduling) need the cap raised
    // for as long as this renderer lives.
    std::unique_ptr<tbb::global_control> parallelism;
    FrameContext frame;
    FrameVector<RasterTriangle> recordPool;        // every batch's set-up records
    std::vector<FrameVector<ClipVertex>> vertices;   // per mesh
    std::vector<FrameVector<std::uint8_t>> outcodes; // per mesh, per vertex
    std::vector<FrameVector<ScreenVertex>> screen;   // per mesh, per vertex
    std::vector<TriangleBatch> batches;
    TileBatchIndex tileBatches; // of batches, per tile
    // From operator new (LineAlignedAllocator), not libtbbmalloc's pools, which
    // LeakSanitizer does not scan: what the scratch owns (its vectors' storage)
    // would look unreferenced there, and be reported as leaked, while it lives.
    tbb::enumerable_thread_specific<TileScratch, LineAlignedAllocator<TileScratch>> scratch;
    // The last frame's counters, for the tile size the options leave to us.
    TileSizeEvidence lastFrame;

    void configure(const RenderOptions& o)
    {
        validateOptions(o);
        const int wanted = o.threads > 0 ? o.threads : availableCpus();
        const bool sameWorkers = arena && wanted == threads && o.raiseThreadLimit == options.raiseThreadLimit;
        // Pixels per triangle scale with the image's area.
        if (o.width != options.width || o.height != options.height) lastFrame = {};
        options = o;
        isa = resolveIsa(o.isa);
        if (sameWorkers) return;
        threads = wanted;
        arena.reset();
        parallelism.reset();
        if (o.raiseThreadLimit && threads > tbb::this_task_arena::max_concurrency())
            parallelism = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
        arena = std::make_unique<tbb::task_arena>(threads);
    }

    // Resolves the frame (validating what it must) on the workers.
    template <class AnyScene> void prepareFrame(const AnyScene& scene)
    {
        arena->execute([&] { makeFrameContext(scene, options, frame); });
    }
    template <class AnyScene> void render(const AnyScene& scene, const RenderTarget& target, FrameStats* stats)
    {
        const auto start = std::chrono::steady_clock::now();
        prepareFrame(scene);
        validateTarget(target, options.width, options.height); // before a byte is written
        draw(target, start, stats);
    }
    template <class AnyScene> void render(const AnyScene& scene, Framebuffer& fb, FrameStats* stats)
    {
        const auto start = std::chrono::steady_clock::now();
        prepareFrame(scene);
        fb.resize(options.width, options.height); // every pixel is written by its tile
        draw(targetOf(fb), start, stats);
    }
    // The options' tile size, or the one the last frame suggests.
    TileSize tileSize() const
    {
        if (options.tileWidth > 0) return {options.tileWidth, options.tileHeight};
        return chooseTileSize(lastFrame, threads);
    }
    // The frame resolved in `frame`, into a validated target: the pipeline.
    void draw(const RenderTarget& target, std::chrono::steady_clock::time_point start, FrameStats* stats);
    // Its stages, in order. The front end: batches of triangles and their
    // records' storage, the vertex stage, set-up and binning (on the workers).
    std::size_t planBatches(const KernelTable& kernels);
    void transformVertices(const KernelTable& kernels);
    void setUpAndBin(const KernelTable& kernels, const TileGrid& grid, std::size_t batchCount);
    // The back end: every tile, from its bins to its pixels in the target.
    void drawTiles(const TileJob& job, tbb::combinable<TileCounters>& counters,
                   tbb::combinable<TouchedTiles>& touched);
};

Renderer::Renderer(const RenderOptions& options) : impl_(std::make_unique<Impl>()) { impl_->configure(options); }
Renderer::~Renderer() = default;
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;
void Renderer::setOptions(const RenderOptions& options) { impl_->configure(options); }
const RenderOptions& Renderer::options() const { return impl_->options; }
Isa Renderer::isa() const { return impl_->isa; }
int Renderer::threads() const { return impl_->threads; }
void Renderer::render(const Scene& scene, const RenderTarget& target, FrameStats* stats) { impl_->render(scene, target, stats); }
void Renderer::render(const PreparedScene& scene, const RenderTarget& target, FrameStats* stats)
{
    impl_->render(scene, target, stats);
}
void Renderer::render(const Scene& scene, Framebuffer& out, FrameStats* stats) { impl_->render(scene, out, stats); }
void Renderer::render(const PreparedScene& scene, Framebuffer& out, FrameStats* stats) { impl_->render(scene, out, stats); }

void Renderer::Impl::draw(const RenderTarget& target, std::chrono::steady_clock::time_point start, FrameStats* statsOut)
{
    const KernelTable& kernels = kernelTable(isa);
    const TileSize tile = tileSize();
    const TileGrid grid(options.width, options.height, tile.width, tile.height);
    const std::size_t batchCount = planBatches(kernels);
    arena->execute([&] {
        transformVertices(kernels);
        setUpAndBin(kernels, grid, batchCount);
    });
    tileBatches.build(batches.data(), batchCount, grid);
    const auto frontEndDone = std::chrono::steady_clock::now();
    std::vector<ShadeParams> params(frame.meshes.size());
    for (std::size_t i = 0; i < frame.meshes.size(); ++i)
        params[i] = {&frame.meshes[i].mesh->material, &frame.lights, frame.meshes[i].shading,
                     !frame.meshes[i].mesh->colors.empty()};
    const TileOutput output(target, frame.background, options.width, options.height);
    const TileJob job{&frame, &grid, batches.data(), &tileBatches, &params, &kernels, &output};
    tbb::combinable<TileCounters> tileCounters;
    tbb::combinable<TouchedTiles> touchedTiles;
    arena->execute([&] { drawTiles(job, tileCounters, touchedTiles); });

    // The counters are kept for the next frame's tile size, wanted or not.
    FrameStats stats;
    for (std::size_t b = 0; b < batchCount; ++b) {
        const TriangleBatch& batch = batches[b];
        stats.trianglesIn += batch.endTriangle - batch.firstTriangle;
        stats.trianglesCulled += batch.counters.culled;
        stats.trianglesClipped += batch.counters.clipped;
        stats.trianglesRasterized += batch.counters.rasterized;
        stats.trianglesBinned += batch.binEntries.size();
    }
    tileCounters.combine_each([&](const TileCounters& c) {
        stats.pixelsCovered += c.pixelsCovered;
        stats.pixelsShaded += c.pixelsShaded;
        stats.hiddenByTileDepth += c.hiddenByTileDepth;
    });
    TouchedTiles touched;
    touchedTiles.combine_each([&](const TouchedTiles& t) {
        touched.tiles += t.tiles;
        touched.pixels += t.pixels;
    });
    stats.tilesTouched = touched.tiles;
    lastFrame = {stats.trianglesRasterized, stats.pixelsCovered, touched.pixels, tile.width, tile.height};
    if (!statsOut) return;
    stats.isa = kernels.name;
    stats.threads = threads;
    stats.tileWidth = tile.width;
    stats.tileHeight = tile.height;
    stats.msSetup = std::chrono::duration<double, std::milli>(frontEndDone - start).count();
    stats.msRaster = msSince(frontEndDone);
    stats.msTotal = msSince(start);
    *statsOut = stats;
}

std::size_t Renderer::Impl::planBatches(const KernelTable& kernels)
{
    // Batches: consecutive triangles of one mesh, in scene order.
    std::size_t batchCount = 0;
    for (const MeshFrame& m : frame.meshes)
        batchCount += (m.mesh->triangles.size() + kBatchTriangles - 1) / kBatchTriangles;
    if (batches.size() < batchCount) batches.resize(batchCount); // may hold more, from an earlier frame
    // Each batch's records go to its own slice of one pool.
    std::size_t b = 0, records = 0;
    for (const MeshFrame& m : frame.meshes) {
        const std::uint32_t n = std::uint32_t(m.mesh->triangles.size());
        for (std::uint32_t first = 0; first < n; first += kBatchTriangles, ++b) {
            batches[b].mesh = &m;
            batches[b].firstTriangle = first;
            batches[b].endTriangle = std::min(n, first + kBatchTriangles);
            records += recordCapacity(batches[b].endTriangle - first, kernels.lanes);
        }
    }
    resizeOnHugePages(recordPool, records); // grown without copying the old records
    RasterTriangle* slice = recordPool.data();
    for (std::size_t i = 0; i < batchCount; ++i) {
        TriangleBatch& batch = batches[i];
        batch.triangles = slice;
        batch.capacity = recordCapacity(batch.endTriangle - batch.firstTriangle, kernels.lanes);
        slice += batch.capacity;
    }
    return batchCount;
}

void Renderer::Impl::transformVertices(const KernelTable& kernels)
{
    vertices.resize(frame.meshes.size());
    outcodes.resize(frame.meshes.size());
    screen.resize(frame.meshes.size());
    for (std::size_t m = 0; m < frame.meshes.size(); ++m) {
        const MeshFrame& mesh = frame.meshes[m];
        // A mesh without triangles draws nothing (and may lack normals).
        if (mesh.mesh->triangles.empty()) continue;
        const std::size_t n = mesh.mesh->positions.size();
        vertices[m].resize(n);
        outcodes[m].resize(n + kOutcodePadding);
        std::fill_n(outcodes[m].end() - kOutcodePadding, kOutcodePadding, std::uint8_t(0));
        screen[m].resize(n);
    }
    // A task per run of meshes, and within a big mesh per chunk of its
    // vertices: a scene of many small meshes would otherwise pay a parallel
    // loop per mesh for a few vertices' work.
    const auto transform = [&](std::size_t m, std::size_t begin, std::size_t end) {
        kernels.transformVertices(frame, frame.meshes[m], begin, end, vertices[m].data(), screen[m].data(),
                                  outcodes[m].data());
    };
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, frame.meshes.size()), [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t m = r.begin(); m < r.end(); ++m) {
            const Mesh& mesh = *frame.meshes[m].mesh;
            if (mesh.triangles.empty()) continue;
            // The next mesh's arrays are allocations of their own, likely out
            // of cache: their first lines are fetched while this one is drawn.
            if (m + 1 < r.end()) {
                const Mesh& next = *frame.meshes[m + 1].mesh;
                __builtin_prefetch(next.positions.data());
                __builtin_prefetch(next.normals.data());
            }
            const std::size_t n = mesh.positions.size();
            if (n <= kVertexChunk) {
                transform(m, 0, n);
                continue;
            }
            tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, kVertexChunk),
                              [&](const tbb::blocked_range<std::size_t>& v) { transform(m, v.begin(), v.end()); });
        }
    });
}

void Renderer::Impl::setUpAndBin(const KernelTable& kernels, const TileGrid& grid, std::size_t batchCount)
{
    // Back faces wait for the tiles in groups (BackFaceGroup) only where
    // front faces may hide them (no culling), and a group's box is narrower
    // than two tiles: it then reaches at most three tiles a side (nine set it
    // up, should it show). Under one tile, the lanes of a mesh of moderate
    // triangles (sphere:10000's) rarely fit, and their back faces were set
    // up and binned one by one; under four, the groups' nearest depths grew
    // too coarse to be skipped in the tiles they reach (README, Performance).
    const int groupSide = frame.viewport.cull == Cull::None && kernels.lanes > 1
                              ? 2 * std::min(grid.tileWidth, grid.tileHeight)
                              : 0;
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, batchCount, 1), [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t b = r.begin(); b < r.end(); ++b) {
            TriangleBatch& batch = batches[b];
            const std::uint32_t m = batch.mesh->objectId;
            // A small mesh's indices and vertices are a few lines each, in
            // allocations of their own: the next batch's are fetched while
            // this one is set up, so that their misses overlap, and the Mesh
            // of the one after (which says where its arrays are).
            if (b + 2 < r.end()) __builtin_prefetch(batches[b + 2].mesh->mesh);
            if (b + 1 < r.end()) {
                const TriangleBatch& next = batches[b + 1];
                const std::uint32_t nm = next.mesh->objectId;
                __builtin_prefetch(next.mesh->mesh->triangles.data() + next.firstTriangle);
                __builtin_prefetch(screen[nm].data());
                __builtin_prefetch(outcodes[nm].data());
            }
            setupAndBin(frame, kernels, vertices[m].data(), screen[m].data(), outcodes[m].data(), grid, batch,
                        groupSide);
        }
    });
}

void Renderer::Impl::drawTiles(const TileJob& job, tbb::combinable<TileCounters>& counters,
                               tbb::combinable<TouchedTiles>& touched)
{
    tbb::parallel_for(tbb::blocked_range<int>(0, job.grid->count(), 1), [&](const tbb::blocked_range<int>& r) {
        TileScratch& s = scratch.local();
        TileCounters& c = counters.local();
        TouchedTiles& t = touched.local();
        for (int tile = r.begin(); tile < r.end(); ++tile)
            if (drawTile(job, tile, s, c)) {
                ++t.tiles;
                t.pixels += std::uint64_t(job.grid->width(tile)) * std::uint64_t(job.grid->height(tile));
            }
    });
}

} // namespace phongrast

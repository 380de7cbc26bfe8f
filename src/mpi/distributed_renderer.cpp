// One distributed frame: render the share, composite, gather on rank 0.
#include "phongrast/mpi_render.h"

#include "mpi/binary_swap.h"
#include "mpi/partial_frame.h"

#include "phongrast/error.h"
#include "phongrast/renderer.h"

#include <tbb/task_arena.h>

#include <algorithm>
#include <cstdio>

namespace phongrast::mpi {

struct DistributedRenderer::Impl {
    MPI_Comm comm = MPI_COMM_NULL;
    int rank = 0, ranks = 1;
    RenderOptions options;
    std::unique_ptr<Renderer> renderer;
    PartialFrame frame;
    MessageBuffers buffers;
    // The compositing's merges, on as many threads as the Renderer's.
    std::unique_ptr<tbb::task_arena> workers;
};

DistributedRenderer::DistributedRenderer(MPI_Comm comm, const RenderOptions& options) : impl_(std::make_unique<Impl>())
{
    MPI_Comm_dup(comm, &impl_->comm);
    MPI_Comm_rank(impl_->comm, &impl_->rank);
    MPI_Comm_size(impl_->comm, &impl_->ranks);
    impl_->options = options;
    collectively(impl_->comm, [&] {
        impl_->renderer = std::make_unique<Renderer>(options);
        // At most the CPUs this process may use (mpirun binds a rank to its
        // own): more would only draw oneTBB's warning. (A copy of automatic,
        // which the library does not define as an object.)
        const int threads = options.threads > 0 ? std::min(options.threads, tbb::this_task_arena::max_concurrency())
                                                : int(tbb::task_arena::automatic);
        impl_->workers = std::make_unique<tbb::task_arena>(threads);
    });
}

DistributedRenderer::~DistributedRenderer()
{
    if (impl_ && impl_->comm != MPI_COMM_NULL) MPI_Comm_free(&impl_->comm);
}

int DistributedRenderer::rank() const { return impl_->rank; }
int DistributedRenderer::ranks() const { return impl_->ranks; }

namespace {

void checkRootTarget(const RenderTarget& target, const PlaneRequest& wanted, int width, int height)
{
    validateTarget(target, width, height);
    if (wanted.color && !target.color.data) throw Error("mpi: rank 0's target has no colour plane");
    if (wanted.color && target.colorFormat != wanted.colorFormat)
        throw Error(std::string("mpi: rank 0's target holds colour as ") + pixelFormatName(target.colorFormat) +
                    ", not the " + pixelFormatName(wanted.colorFormat) + " asked for");
    if (wanted.depth && !target.depth.data) throw Error("mpi: rank 0's target has no depth plane");
    if (wanted.ids && (!target.triangleIds.data || !target.objectIds.data))
        throw Error("mpi: rank 0's target lacks an id plane");
}

} // namespace

void DistributedRenderer::render(const SceneShare& share, const PlaneRequest& wanted, const RenderTarget& rootTarget,
                                 CompositeStats* stats)
{
    Impl& s = *impl_;
    CompositeStats local;
    const int width = s.options.width, height = s.options.height;
    // Everything that may fail for a reason of this rank's own (its scene,
    // its memory, rank 0's target) fails here, on every rank at once.
    collectively(s.comm, [&] {
        if (s.rank == 0) checkRootTarget(rootTarget, wanted, width, height);
        s.frame.resize(width, height, wanted);
        const double start = MPI_Wtime();
        s.renderer->render(share.scene, s.frame.target(wanted.colorFormat));
        s.frame.remapIds(share.pieces);
        local.msRender = 1e3 * (MPI_Wtime() - start);
    });
    for (std::size_t i = 0; i < s.frame.pixels(); ++i) local.activePixels += s.frame.objectIds[i] != 0;
    // Past this point every rank is in the exchange: one that failed alone
    // (memory for a message) would leave its partners waiting, so it ends
    // the whole run instead.
    try {
        double start = MPI_Wtime();
        compositeBinarySwap(s.comm, s.frame, s.buffers, local, *s.workers);
        local.msComposite = 1e3 * (MPI_Wtime() - start);
        start = MPI_Wtime();
        gatherOnRoot(s.comm, s.frame, wanted, share.scene.background, rootTarget, s.buffers, local);
        local.msGather = 1e3 * (MPI_Wtime() - start);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "phongrast mpi: rank %d: compositing failed: %s; ending every rank\n", s.rank, e.what());
        MPI_Abort(s.comm, 1);
    }
    if (stats) *stats = local;
}

} // namespace phongrast::mpi

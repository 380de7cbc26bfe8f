// phongrast-mpi: `phongrast render` on P MPI ranks (mpirun -np P), the same
// images byte for byte.
//
// Pipeline, every rank: parse the arguments, load this rank's share of the
// triangles (only the share where the source allows it: mpi::loadShare),
// check that all ranks loaded the same scene, render
// and composite (phongrast/mpi_render.h); rank 0 writes the images. Each
// phase ends in an agreement: an error on any rank (a bad argument, a file
// missing on one node, memory) ends every rank with that message (printed by
// rank 0) and exit status 1 (2 for bad arguments), never a hang.
#include "mpi_cli/mpi_job.h"

#include "cli/commands.h"

#include "phongrast/error.h"
#include "phongrast/image_io.h"
#include "phongrast/mpi_render.h"

#include <mpi.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <cstdio>
#include <csignal>
#include <optional>
#include <string>
#include <vector>

namespace phongrast::mpi_cli {
namespace {

// The figures of one frame, reduced over the ranks.
struct FrameFigures {
    double msFrame = 0, msRenderMax = 0, msCompositeMax = 0, msGatherMax = 0;
    std::uint64_t bytesSentMax = 0, bytesSentTotal = 0, activePixels = 0;
    int stepsMax = 0;
};

FrameFigures reduceFigures(MPI_Comm comm, const mpi::CompositeStats& s, double msFrame)
{
    FrameFigures f;
    double local[4] = {msFrame, s.msRender, s.msComposite, s.msGather}, most[4];
    MPI_Allreduce(local, most, 4, MPI_DOUBLE, MPI_MAX, comm);
    f.msFrame = most[0];
    f.msRenderMax = most[1];
    f.msCompositeMax = most[2];
    f.msGatherMax = most[3];
    std::uint64_t bytes = s.bytesSent;
    MPI_Allreduce(&bytes, &f.bytesSentMax, 1, MPI_UINT64_T, MPI_MAX, comm);
    MPI_Allreduce(&bytes, &f.bytesSentTotal, 1, MPI_UINT64_T, MPI_SUM, comm);
    MPI_Allreduce(&s.activePixels, &f.activePixels, 1, MPI_UINT64_T, MPI_SUM, comm);
    MPI_Allreduce(&s.steps, &f.stepsMax, 1, MPI_INT, MPI_MAX, comm);
    return f;
}

// Every rank must split the same scene: the whole scene's triangle count
// and the sphere its quick-look camera is fitted to, equal on all (a file
// that differs between nodes shows in one or the other).
void checkSameScene(MPI_Comm comm, const mpi::SceneShare& share)
{
    std::uint64_t local[3] = {share.sceneTriangles, 0, 0};
    if (share.scene.quickLookSphere) {
        std::memcpy(&local[1], &*share.scene.quickLookSphere, sizeof(glm::vec4));
    }
    std::uint64_t low[3], high[3];
    MPI_Allreduce(local, low, 3, MPI_UINT64_T, MPI_MIN, comm);
    MPI_Allreduce(local, high, 3, MPI_UINT64_T, MPI_MAX, comm);
    if (std::equal(low, low + 3, high)) return;
    throw Error("the ranks loaded different scenes (this one: " + std::to_string(local[0]) +
                " triangles): every rank must see the same SCENE");
}

// This process's peak resident set so far in KiB (Linux's VmHWM), 0 where
// /proc does not tell.
std::uint64_t peakResidentKiB()
{
    std::FILE* f = std::fopen("/proc/self/status", "r");
    if (!f) return 0;
    char line[256];
    unsigned long long kib = 0;
    while (std::fgets(line, sizeof line, f))
        if (std::sscanf(line, "VmHWM: %llu kB", &kib) == 1) break;
    std::fclose(f);
    return kib;
}

// What this rank holds of the scene.
std::array<std::uint64_t, 2> heldOf(const mpi::SceneShare& share)
{
    std::array<std::uint64_t, 2> held{0, 0};
    for (const Mesh& m : share.scene.meshes) {
        held[0] += m.triangles.size();
        held[1] += m.positions.size();
    }
    return held;
}

int run(const std::vector<std::string>& args, MPI_Comm comm, int rank, int ranks)
{
    MpiJob job;
    try {
        mpi::collectively(comm, [&] { job = parseMpiJob(args); });
    } catch (const mpi::RankError& e) {
        if (rank == 0) std::fprintf(stderr, "phongrast-mpi: %s\n(see phongrast-mpi --help)\n", e.what());
        return 2;
    }
    const int width = job.options.width, height = job.options.height;
    mpi::SceneShare share;
    mpi::collectively(comm, [&] {
        if (rank == 0) job.outputs.checkWritable();
    });
    mpi::collectively(comm, [&] { share = mpi::loadShare(job.scene, width, height, job.load, rank, ranks); });
    mpi::collectively(comm, [&] { checkSameScene(comm, share); });
    // The peak after loading, before the renderer's working set: what
    // loading the share cost this rank.
    const std::uint64_t loadPeakKiB = peakResidentKiB();
    std::uint64_t loadPeakMaxKiB = 0;
    MPI_Allreduce(&loadPeakKiB, &loadPeakMaxKiB, 1, MPI_UINT64_T, MPI_MAX, comm);
    const std::array<std::uint64_t, 2> held = heldOf(share);
    std::array<std::uint64_t, 2> heldMost{}, heldLeast{};
    MPI_Allreduce(held.data(), heldMost.data(), 2, MPI_UINT64_T, MPI_MAX, comm);
    MPI_Allreduce(held.data(), heldLeast.data(), 2, MPI_UINT64_T, MPI_MIN, comm);
    mpi::PlaneRequest wanted;
    wanted.colorFormat = colorFormatFor(job.outputs.color.name(0));
    wanted.depth = job.outputs.wantsDepth();
    wanted.ids = job.outputs.wantsIds();
    std::optional<cli::OutputPlanes> planes;
    mpi::collectively(comm, [&] {
        if (rank == 0) planes.emplace(job.outputs, width, height);
    });
    mpi::DistributedRenderer renderer(comm, job.options);
    const RenderTarget none;
    std::vector<FrameFigures> figures;
    for (int i = 0; i < job.frames; ++i) {
        mpi::CompositeStats stats;
        MPI_Barrier(comm);
        const double start = MPI_Wtime();
        renderer.render(share, wanted, planes ? planes->target : none, &stats);
        figures.push_back(reduceFigures(comm, stats, 1e3 * (MPI_Wtime() - start)));
    }
    mpi::collectively(comm, [&] {
        if (rank == 0) cli::writeImages(*planes, job.outputs, 0, width, height);
    });
    const std::uint64_t peakKiB = peakResidentKiB();
    std::uint64_t peakMaxKiB = 0;
    MPI_Allreduce(&peakKiB, &peakMaxKiB, 1, MPI_UINT64_T, MPI_MAX, comm);
    if (rank != 0) return 0;
    // The median frame by whole-frame time.
    std::sort(figures.begin(), figures.end(),
              [](const FrameFigures& a, const FrameFigures& b) { return a.msFrame < b.msFrame; });
    const FrameFigures& f = figures[figures.size() / 2];
    std::fprintf(stderr,
                 "wrote %s (%dx%d, %d rank%s, frame %.3f ms: render %.3f, composite %.3f, gather %.3f ms max; "
                 "%llu bytes sent by the busiest rank)\n",
                 job.outputs.color.name(0).c_str(), width, height, ranks, ranks == 1 ? "" : "s", f.msFrame,
                 f.msRenderMax, f.msCompositeMax, f.msGatherMax, (unsigned long long)f.bytesSentMax);
    if (job.stats)
        std::printf("{\"ranks\": %d, \"width\": %d, \"height\": %d, \"frames\": %d, \"msFrame\": %.4f, "
                    "\"msRenderMax\": %.4f, \"msCompositeMax\": %.4f, \"msGatherMax\": %.4f, "
                    "\"bytesSentMax\": %llu, \"bytesSentTotal\": %llu, \"activePixels\": %llu, \"steps\": %d, "
                    "\"sceneTriangles\": %llu, \"loadedWhole\": %s, \"trianglesHeldMax\": %llu, "
                    "\"trianglesHeldMin\": %llu, \"verticesHeldMax\": %llu, \"loadPeakKiBMax\": %llu, "
                    "\"peakKiBMax\": %llu}\n",
                    ranks, width, height, job.frames, f.msFrame, f.msRenderMax, f.msCompositeMax, f.msGatherMax,
                    (unsigned long long)f.bytesSentMax, (unsigned long long)f.bytesSentTotal,
                    (unsigned long long)f.activePixels, f.stepsMax,
                    (unsigned long long)share.sceneTriangles, share.loadedWhole ? "true" : "false",
                    (unsigned long long)heldMost[0], (unsigned long long)heldLeast[0], (unsigned long long)heldMost[1],
                    (unsigned long long)loadPeakMaxKiB, (unsigned long long)peakMaxKiB);
    return 0;
}

} // namespace
} // namespace phongrast::mpi_cli

int main(int argc, char** argv)
{
    std::signal(SIGXFSZ, SIG_IGN); // as `phongrast`: a write past ulimit -f fails with EFBIG
    // oneTBB's workers never call MPI; only the main thread does.
    int provided = 0;
    MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
    int rank = 0, ranks = 1;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &ranks);
    const std::vector<std::string> args(argv + 1, argv + argc);
    int code = 0;
    if (std::find(args.begin(), args.end(), "--help") != args.end() ||
        std::find(args.begin(), args.end(), "-h") != args.end()) {
        if (rank == 0) std::fputs(phongrast::mpi_cli::kMpiUsage, stdout);
    } else {
        try {
            code = phongrast::mpi_cli::run(args, MPI_COMM_WORLD, rank, ranks);
        } catch (const phongrast::mpi::RankError& e) {
            // Agreed: every rank is here with the same message.
            if (rank == 0) std::fprintf(stderr, "phongrast-mpi: %s\n", e.what());
            code = 1;
        } catch (const std::exception& e) {
            // This rank alone: the others may be waiting for it in a collective.
            std::fprintf(stderr, "phongrast-mpi: rank %d: %s; ending every rank\n", rank, e.what());
            MPI_Abort(MPI_COMM_WORLD, 1);
        }
    }
    MPI_Finalize();
    return code;
}

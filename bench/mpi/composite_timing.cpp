// phongrast_bench_mpi: what a distributed frame costs, per part, under
// `mpirun -np P phongrast_bench_mpi [SCENE] [WxH] [FRAMES] [THREADS]`.
//
// Prints one JSON line (rank 0): the medians over FRAMES frames of the
// slowest rank's render, compositing (fold + binary swap) and gather times,
// the whole frame (barrier to barrier), the bytes the busiest rank sent and
// all ranks together, the exchange steps, and the same scene's frame in one
// process (Renderer on rank 0 with THREADS x P threads, the CPUs the P ranks
// had together). Defaults: sphere:200000, 1920x1080, 5 frames, 1 thread a
// rank. bench/mpi/run_mpi_bench.sh runs it at P = 2, 4, 8, 1080p and 4K.
#include "phongrast/load_scene.h"
#include "phongrast/mpi_render.h"
#include "phongrast/renderer.h"

#include <mpi.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

using namespace phongrast;

namespace {

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

double maxOver(double local)
{
    double most = 0;
    MPI_Allreduce(&local, &most, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
    return most;
}

} // namespace

int main(int argc, char** argv)
{
    MPI_Init(&argc, &argv);
    int rank = 0, ranks = 1;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &ranks);
    const std::string sceneName = argc > 1 ? argv[1] : "sphere:200000";
    int width = 1920, height = 1080;
    if (argc > 2) std::sscanf(argv[2], "%dx%d", &width, &height);
    const int frames = argc > 3 ? std::max(1, std::atoi(argv[3])) : 5;
    const int threads = argc > 4 ? std::max(1, std::atoi(argv[4])) : 1;
    try {
        RenderOptions options;
        options.width = width;
        options.height = height;
        options.threads = threads;
        mpi::SceneShare share;
        std::vector<std::uint64_t> counts;
        {
            PreparedScene whole(loadScene(sceneName, width, height));
            for (std::size_t i = 0; i < whole.meshCount(); ++i)
                counts.push_back(whole.mesh(whole.meshId(i)).triangles.size());
            share = mpi::makeShare(whole, mpi::shareOf(counts, rank, ranks));
            // One process, the same frame, on as many threads as the ranks had.
            double msOne = 0;
            if (rank == 0) {
                RenderOptions one = options;
                one.threads = threads * ranks;
                one.raiseThreadLimit = true;
                Renderer renderer(one);
                ImagePlane<std::uint32_t> pixels(std::size_t(width) * std::size_t(height));
                const RenderTarget target = colorTarget(pixels.data(), width, height);
                std::vector<double> ms;
                for (int f = 0; f <= frames; ++f) {
                    const double start = MPI_Wtime();
                    renderer.render(whole, target);
                    if (f > 0) ms.push_back(1e3 * (MPI_Wtime() - start)); // frame 0 warms up
                }
                msOne = median(ms);
            }
            MPI_Bcast(&msOne, 1, MPI_DOUBLE, 0, MPI_COMM_WORLD);
            options.raiseThreadLimit = false;
            mpi::DistributedRenderer renderer(MPI_COMM_WORLD, options);
            mpi::PlaneRequest wanted; // colour only, 8-bit: what -o x.png asks for
            ImagePlane<std::uint32_t> pixels(rank == 0 ? std::size_t(width) * std::size_t(height) : 0);
            const RenderTarget target = rank == 0 ? colorTarget(pixels.data(), width, height) : RenderTarget{};
            std::vector<double> render, composite, gather, frame;
            mpi::CompositeStats stats;
            for (int f = 0; f <= frames; ++f) {
                MPI_Barrier(MPI_COMM_WORLD);
                const double start = MPI_Wtime();
                renderer.render(share, wanted, target, &stats);
                MPI_Barrier(MPI_COMM_WORLD);
                const double ms = 1e3 * (MPI_Wtime() - start);
                if (f == 0) continue;
                frame.push_back(maxOver(ms));
                render.push_back(maxOver(stats.msRender));
                composite.push_back(maxOver(stats.msComposite));
                gather.push_back(maxOver(stats.msGather));
            }
            std::uint64_t sentMax = 0, sentTotal = 0;
            MPI_Allreduce(&stats.bytesSent, &sentMax, 1, MPI_UINT64_T, MPI_MAX, MPI_COMM_WORLD);
            MPI_Allreduce(&stats.bytesSent, &sentTotal, 1, MPI_UINT64_T, MPI_SUM, MPI_COMM_WORLD);
            std::uint64_t active = 0;
            MPI_Allreduce(&stats.activePixels, &active, 1, MPI_UINT64_T, MPI_SUM, MPI_COMM_WORLD);
            int steps = 0;
            MPI_Allreduce(&stats.steps, &steps, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
            if (rank == 0)
                std::printf("{\"scene\": \"%s\", \"ranks\": %d, \"width\": %d, \"height\": %d, \"threadsPerRank\": %d, "
                            "\"frames\": %d, \"msRenderMax\": %.3f, \"msCompositeMax\": %.3f, \"msGatherMax\": %.3f, "
                            "\"msFrame\": %.3f, \"msOneProcess\": %.3f, \"bytesSentMax\": %llu, "
                            "\"bytesSentTotal\": %llu, \"activePixelsAllRanks\": %llu, \"steps\": %d}\n",
                            sceneName.c_str(), ranks, width, height, threads, frames, median(render),
                            median(composite), median(gather), median(frame), msOne,
                            (unsigned long long)sentMax, (unsigned long long)sentTotal,
                            (unsigned long long)active, steps);
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "phongrast_bench_mpi: rank %d: %s\n", rank, e.what());
        MPI_Abort(MPI_COMM_WORLD, 1);
    }
    MPI_Finalize();
    return 0;
}

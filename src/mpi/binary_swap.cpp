#include "mpi/binary_swap.h"

#include "mpi/word_exchange.h"

namespace phongrast::mpi {
namespace {

constexpr int kFoldTag = 1, kSwapTag = 2, kGatherTag = 3;

} // namespace

int swapRanks(int ranks)
{
    int p = 1;
    while (p * 2 <= ranks) p *= 2;
    return p;
}

PixelRange ownedRange(int rank, int ranks, std::size_t pixels)
{
    const int p = swapRanks(ranks);
    if (rank >= p) return {0, 0};
    PixelRange range{0, pixels};
    for (int half = p / 2; half >= 1; half /= 2) {
        const std::size_t mid = range.begin + range.size() / 2;
        if (rank & half) range.begin = mid;
        else range.end = mid;
    }
    return range;
}

void compositeBinarySwap(MPI_Comm comm, PartialFrame& frame, MessageBuffers& buffers, CompositeStats& stats,
                         tbb::task_arena& workers)
{
    int rank = 0, ranks = 1;
    MPI_Comm_rank(comm, &rank);
    MPI_Comm_size(comm, &ranks);
    const int p = swapRanks(ranks);
    std::vector<std::uint32_t>& out = buffers.out;
    std::vector<std::uint32_t>& in = buffers.in;
    PixelRange range{0, frame.pixels()};
    // Fold the ranks beyond the power of two into the first ones.
    if (rank >= p) {
        encodeForCompositing(frame, range, out);
        sendWords(comm, rank - p, kFoldTag, out);
        stats.bytesSent += 4 * out.size();
        ++stats.steps;
        return;
    }
    if (rank < ranks - p) {
        receiveWords(comm, rank + p, kFoldTag, in);
        mergeComposited(frame, range, in, workers);
        stats.bytesReceived += 4 * in.size();
        ++stats.steps;
    }
    for (int half = p / 2; half >= 1; half /= 2) {
        const int partner = rank ^ half;
        const std::size_t mid = range.begin + range.size() / 2;
        const PixelRange low{range.begin, mid}, high{mid, range.end};
        const bool keepLow = (rank & half) == 0;
        const PixelRange keep = keepLow ? low : high, give = keepLow ? high : low;
        encodeForCompositing(frame, give, out);
        exchangeWords(comm, partner, kSwapTag, out, in);
        mergeComposited(frame, keep, in, workers);
        stats.bytesSent += 4 * out.size();
        stats.bytesReceived += 4 * in.size();
        ++stats.steps;
        range = keep;
    }
}

void gatherOnRoot(MPI_Comm comm, const PartialFrame& frame, const PlaneRequest& wanted, const glm::vec3& background,
                  const RenderTarget& target, MessageBuffers& buffers, CompositeStats& stats)
{
    int rank = 0, ranks = 1;
    MPI_Comm_rank(comm, &rank);
    MPI_Comm_size(comm, &ranks);
    const int p = swapRanks(ranks);
    if (rank >= p) return;
    std::vector<std::uint32_t>& message = buffers.out;
    if (rank != 0) {
        encodeFinal(frame, ownedRange(rank, ranks, frame.pixels()), wanted, message);
        sendWords(comm, 0, kGatherTag, message);
        stats.bytesSent += 4 * message.size();
        ++stats.steps;
        return;
    }
    copyFinal(frame, ownedRange(0, ranks, frame.pixels()), wanted, target);
    for (int from = 1; from < p; ++from) {
        receiveWords(comm, from, kGatherTag, message);
        writeFinal(message, ownedRange(from, ranks, frame.pixels()), wanted, background, frame.width, target);
        stats.bytesReceived += 4 * message.size();
    }
}

} // namespace phongrast::mpi

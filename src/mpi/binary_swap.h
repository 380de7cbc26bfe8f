// The compositing schedule. With P ranks and p = the largest power of two
// <= P: ranks p .. P-1 first fold their whole frame into ranks 0 .. P-p-1
// (one step); then ranks 0 .. p-1 swap halves log2 p times: at each step a
// pair (r, r xor h) splits the range both hold, each keeps one half and
// receives the other's pixels of it, so after the last step rank r owns
// pixel range r of p equal ranges, composited over all P frames. The key is
// a total order, so the order of merging does not matter. Last, ranks 1 ..
// p-1 send their range to rank 0.
//
// Bytes a rank sends (N pixels, b bytes a record, all pixels active):
// N b (1/2 + 1/4 + ... + 1/p) = N b (1 - 1/p) in the swap, plus N/p final
// bytes to rank 0; inactive pixels cost nothing but their runs.
#pragma once

#include "mpi/partial_frame.h"
#include "mpi/pixel_runs.h"

#include <mpi.h>

namespace phongrast::mpi {

// The messages of a frame, kept from frame to frame: fresh buffers of tens of
// megabytes are new pages every frame, which the kernel may stall on (huge
// page compaction: 500 ms a 4K frame on this machine's VM, for 60 MB).
struct MessageBuffers {
    std::vector<std::uint32_t> out, in;
};

// The largest power of two <= ranks.
int swapRanks(int ranks);
// The pixels rank r owns after the swap (empty for r >= swapRanks(ranks)).
PixelRange ownedRange(int rank, int ranks, std::size_t pixels);

// Fold and swap: on return, frame's pixels ownedRange(rank) are the whole
// composite. Adds to stats' bytes and steps.
// Received pixels are merged on workers' threads (MPI is called from the
// calling thread only).
void compositeBinarySwap(MPI_Comm comm, PartialFrame& frame, MessageBuffers& buffers, CompositeStats& stats,
                         tbb::task_arena& workers);
// Ranks 1 .. p-1 send their range to rank 0, which writes every range into
// target (the background where no rank covered a pixel).
void gatherOnRoot(MPI_Comm comm, const PartialFrame& frame, const PlaneRequest& wanted, const glm::vec3& background,
                  const RenderTarget& target, MessageBuffers& buffers, CompositeStats& stats);

} // namespace phongrast::mpi

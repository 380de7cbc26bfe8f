// A range of a frame's pixels as a message: only the pixels some triangle
// won travel, so pixels no rank covers cost nothing.
//
// Layout, all 32-bit words: the number of runs R; R pairs (start, length)
// of runs of active pixels (object id != 0), start counted from the range's
// first pixel; then each active pixel's record, in run order. A compositing
// record is (depth bits, object id, triangle id, colour words); a final
// record holds only the planes asked for (colour words, depth bits, triangle
// id, object id).
#pragma once

#include "mpi/partial_frame.h"

#include <tbb/task_arena.h>

#include <cstdint>
#include <vector>

namespace phongrast::mpi {

struct PixelRange {
    std::size_t begin = 0, end = 0; // pixel indices, row-major
    std::size_t size() const { return end - begin; }
};

// Pixels [range) of frame for compositing: key and colour. Returns the
// number of active pixels.
std::size_t encodeForCompositing(const PartialFrame& frame, PixelRange range, std::vector<std::uint32_t>& out);
// Merges a compositing message of pixels [range) into frame: each received
// pixel replaces the frame's where its key is smaller. The message is
// checked first (runs in order, inside the range, records enough), then its
// records are merged on workers' threads in blocks of pixels: each pixel is
// written by one of them, so the frame is the same as merged in order.
void mergeComposited(PartialFrame& frame, PixelRange range, const std::vector<std::uint32_t>& message,
                     tbb::task_arena& workers);

// Pixels [range) of the composited frame for the final image: the planes
// wanted only.
void encodeFinal(const PartialFrame& frame, PixelRange range, const PlaneRequest& wanted,
                 std::vector<std::uint32_t>& out);
// Writes pixels [range) into rank 0's target: the background everywhere,
// then the message's active pixels.
void writeFinal(const std::vector<std::uint32_t>& message, PixelRange range, const PlaneRequest& wanted,
                const glm::vec3& background, int width, const RenderTarget& target);
// Pixels [range) of rank 0's own composited frame into its target, as is.
void copyFinal(const PartialFrame& frame, PixelRange range, const PlaneRequest& wanted, const RenderTarget& target);

} // namespace phongrast::mpi

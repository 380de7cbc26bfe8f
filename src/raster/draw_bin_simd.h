// Walking a tile's bin of triangles in SIMD kernels: the visit order, the
// triangles hidden behind the tile's depth bound skipped unread, prefetching
// ahead, the bound tightened as the bin is drawn.
#pragma once

#ifndef PHONGRAST_ISA_NAMESPACE
#error "include an ISA header (simd/vfloat*_*.h) before raster/draw_bin_simd.h"
#endif

#include "raster/depth_simd.h"
#include "raster/kernel_table.h"

#include <cstddef>
#include <cstdint>
#include <type_traits>

namespace phongrast::PHONGRAST_ISA_NAMESPACE {

// The bins' triangles were set up long ago (a big mesh's are far out of
// cache): their lines are fetched this many triangles ahead, so that the
// misses overlap instead of queueing.
inline constexpr std::size_t kPrefetchAhead = 8;

// A bin at a time, not a triangle: the per-triangle call's prologue and its
// reloads of the tile's constants are then paid once per tile. Calls
// draw(i) for each i = bin.visit[n] in turn but those that bin.nearest
// shows to be hidden behind the tile's depth bound (counted, never read),
// prefetching a few triangles ahead, and bounds the tile's depth every
// kBoundEvery triangles and, when bin.drawnAfter, after the last (so a
// second call, say the back faces after the front ones, starts with a tight
// bound; a scan stops at the first empty pixel). A tile that then still has
// no bound, having empty pixels, gets its blocks bounded instead, for that
// second call's triangles to be skipped by (hiddenByTileDepth).
//
// What is prefetched: both lines of each record 2 kPrefetchAhead triangles
// ahead, and kPrefetchAhead ahead, through the by then cached second line,
// the vertices its lighting reads (not Flat's). The visibility pass itself
// reads only the first line, but the deferred lighting after it waited on the
// second line and the vertices of nearly every record it lit (on a dense
// mesh: a third of its time); the forward pass reads all of them at once.
template<int W, SlotOrder O, class Draw>
[[gnu::always_inline]] inline void drawBin(const TileBin& bin, TileBuffers& tile, TileCounters& counters,
                                           Draw&& draw)
{
    constexpr std::size_t recordAhead = 2 * kPrefetchAhead;
    // The helpers are always inlined: a prefetch has no effect GCC's
    // interprocedural analysis sees, so an outlined helper counts as const
    // and its calls are deleted (gcc 12 dropped every prefetch of the SIMD
    // kernels once the translation unit outgrew its inlining budget).
    const auto likelyDrawn = [&](std::uint32_t i) __attribute__((always_inline)) {
        return !behindBound<O>(bin.nearest[i], tile.maxDepth); // else likely skipped: not worth the bandwidth
    };
    const auto prefetchRecord = [&](std::size_t n) __attribute__((always_inline)) {
        const std::uint32_t i = bin.visit[n];
        if (!likelyDrawn(i)) return;
        const char* t = reinterpret_cast<const char*>(bin.triangles[i]);
        __builtin_prefetch(t);
        __builtin_prefetch(t + 64);
    };
    const auto prefetchVertices = [&](std::size_t n) __attribute__((always_inline)) {
        const std::uint32_t i = bin.visit[n];
        if (!likelyDrawn(i) || bin.params[i]->shading == Shading::Flat) return;
        for (const ClipVertex* v : bin.triangles[i]->vertex) {
            // eyePos through color: 36 bytes, in at most two lines.
            const char* first = reinterpret_cast<const char*>(&v->eyePos);
            __builtin_prefetch(first);
            __builtin_prefetch(first + (sizeof(ClipVertex) - offsetof(ClipVertex, eyePos) - 1));
        }
    };
    const std::size_t count = bin.count;
    for (std::size_t n = 0; n < count && n < recordAhead; ++n) prefetchRecord(n);
    for (std::size_t n = 0; n < count; ++n) {
        if (n + recordAhead < count) prefetchRecord(n + recordAhead);
        if (n + kPrefetchAhead < count) prefetchVertices(n + kPrefetchAhead);
        const std::uint32_t i = bin.visit[n];
        if (likelyDrawn(i)) draw(i);
        else ++counters.hiddenByTileDepth;
        if ((n + 1) % kBoundEvery == 0 && n + 1 < count) boundTileDepth<W>(tile);
    }
    if (bin.drawnAfter) {
        boundTileDepth<W>(tile);
        if (!(tile.maxDepth < 1.0f) && tile.blockDepth && !tile.blocksBounded) boundTileBlocks<W>(tile);
    }
}

// Calls body(std::integral_constant<SlotOrder, o>{}): one switch from the
// run-time order to the kernels compiled for each.
template<class Body> inline void withSlotOrder(SlotOrder o, Body&& body)
{
    switch (o) {
    case SlotOrder::Ascending: return body(std::integral_constant<SlotOrder, SlotOrder::Ascending>{});
    case SlotOrder::Descending: return body(std::integral_constant<SlotOrder, SlotOrder::Descending>{});
    case SlotOrder::Any: break;
    }
    body(std::integral_constant<SlotOrder, SlotOrder::Any>{});
}

} // namespace phongrast::PHONGRAST_ISA_NAMESPACE

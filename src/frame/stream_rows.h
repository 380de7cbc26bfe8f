// The tiles' write-out copies. A frame too big for the last-level cache goes
// out with non-temporal stores: it is written once per frame and never read
// back by the renderer, so its lines need not be fetched before they are
// overwritten (an ordinary store reads each line first) nor evict the tiles'
// working set. A frame that fits in that cache (an RGBA8 1080p frame is
// 8 MB) goes out with ordinary stores: the previous frame's lines are still
// cached, so the reads cost little, the writes stay in cache, and whoever
// reads the frame next (a texture upload) finds it there (the README's
// Output/ figures). SSE2, part of every x86-64. Call
// streamFence() when a tile is written out, before another thread may read
// the image.
#pragma once

#include <emmintrin.h>

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace phongrast {

// Bytes of frame (every plane written) from which the write-out streams:
// half the last-level cache, which the tiles' own data shares.
std::size_t streamingThreshold();

inline void copyFloats(float* dst, const float* src, std::size_t n, bool stream)
{
    std::size_t i = 0;
    if (stream) {
        for (; i < n && (reinterpret_cast<std::uintptr_t>(dst + i) & 15) != 0; ++i) dst[i] = src[i];
        for (; i + 4 <= n; i += 4) _mm_stream_ps(dst + i, _mm_loadu_ps(src + i));
    }
    std::memcpy(dst + i, src + i, (n - i) * sizeof(float));
}

inline void copyWords(std::uint32_t* dst, const std::uint32_t* src, std::size_t n, bool stream)
{
    std::size_t i = 0;
    if (stream) {
        for (; i < n && (reinterpret_cast<std::uintptr_t>(dst + i) & 15) != 0; ++i) dst[i] = src[i];
        for (; i + 4 <= n; i += 4)
            _mm_stream_si128(reinterpret_cast<__m128i*>(dst + i), _mm_loadu_si128(reinterpret_cast<const __m128i*>(src + i)));
    }
    std::memcpy(dst + i, src + i, (n - i) * sizeof(std::uint32_t));
}

inline void streamFence() { _mm_sfence(); }

} // namespace phongrast

// Non-temporal copies for the tiles' write-out: the framebuffer is written
// once per frame and never read back by the renderer, so its lines need not
// be fetched before they are overwritten (an ordinary store reads each line
// first) nor kept in cache. SSE2, part of every x86-64. Call streamFence()
// when a tile is written out, before another thread may read the image.
#pragma once

#include <emmintrin.h>

#include <cstddef>
#include <cstdint>

namespace phongrast {

inline void streamFloats(float* dst, const float* src, std::size_t n)
{
    std::size_t i = 0;
    for (; i < n && (reinterpret_cast<std::uintptr_t>(dst + i) & 15) != 0; ++i) dst[i] = src[i];
    for (; i + 4 <= n; i += 4) _mm_stream_ps(dst + i, _mm_loadu_ps(src + i));
    for (; i < n; ++i) dst[i] = src[i];
}

inline void streamWords(std::uint32_t* dst, const std::uint32_t* src, std::size_t n)
{
    std::size_t i = 0;
    for (; i < n && (reinterpret_cast<std::uintptr_t>(dst + i) & 15) != 0; ++i) dst[i] = src[i];
    for (; i + 4 <= n; i += 4)
        _mm_stream_si128(reinterpret_cast<__m128i*>(dst + i), _mm_loadu_si128(reinterpret_cast<const __m128i*>(src + i)));
    for (; i < n; ++i) dst[i] = src[i];
}

inline void streamFence() { _mm_sfence(); }

} // namespace phongrast

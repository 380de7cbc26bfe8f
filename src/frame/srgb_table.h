// The table behind toSrgbByte (phongrast/target.h): exact sRGB encoding to 8
// bits with two lookups and one compare, for the tiles' write-out and
// copyToTarget alike, so both give the same bytes.
//
// step[b] (b = 0 .. 254) is the least float c with
// 255 srgb(c) >= b + 1/2, evaluated in double: the byte of c is the number of
// steps at or below it. Floats in [0, 1] fall into buckets of 2^16
// consecutive bit patterns (bits >> 16, 16257 of them); below[k] counts the
// steps at or below bucket k's first float. A bucket spans at most 2^-7 of its
// values' size, less than the distance between two steps anywhere in [0, 1],
// so it holds at most one step (checked when the table is built): the byte is
// below[k], plus one if c is at or past the next step.
#pragma once

#include <cstdint>
#include <cstring>

namespace phongrast {

struct SrgbTable {
    static constexpr std::uint32_t kBuckets = (0x3f800000u >> 16) + 1; // through 1.0f
    float step[256];           // step[255] = +inf: never reached
    std::uint8_t below[kBuckets];
};

const SrgbTable& srgbTable();

// toSrgbByte with the table at hand (no call per pixel).
inline std::uint8_t srgbByte(const SrgbTable& t, float c)
{
    const float v = c > 0.0f ? (c < 1.0f ? c : 1.0f) : 0.0f; // NaN -> 0
    std::uint32_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    const std::uint8_t b = t.below[bits >> 16];
    return std::uint8_t(b + (v >= t.step[b] ? 1 : 0));
}

} // namespace phongrast

#include "frame/srgb_table.h"

#include "phongrast/target.h"

#include <cmath>
#include <cstdlib>
#include <limits>

namespace phongrast {
namespace {

// IEC 61966-2-1's encoding, in double.
double srgb(double c) { return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055; }

bool atOrPastStep(float c, int b) { return 255.0 * srgb(double(c)) >= double(b) + 0.5; }

SrgbTable buildTable()
{
    SrgbTable t;
    for (int b = 0; b < 255; ++b) {
        // The inverse gives a float within an ulp or two; walk to the exact least one.
        const double y = (double(b) + 0.5) / 255.0;
        const double inverse = y <= 0.04045 ? y / 12.92 : std::pow((y + 0.055) / 1.055, 2.4);
        float c = float(inverse);
        while (!atOrPastStep(c, b)) c = std::nextafter(c, 2.0f);
        while (c > 0.0f && atOrPastStep(std::nextafter(c, -1.0f), b)) c = std::nextafter(c, -1.0f);
        t.step[b] = c;
    }
    t.step[255] = std::numeric_limits<float>::infinity();
    int b = 0;
    for (std::uint32_t k = 0; k < SrgbTable::kBuckets; ++k) {
        const std::uint32_t first = k << 16, last = k + 1 < SrgbTable::kBuckets ? first + 0xffffu : 0x3f800000u;
        float lo, hi;
        std::memcpy(&lo, &first, sizeof lo);
        std::memcpy(&hi, &last, sizeof hi);
        while (b < 255 && t.step[b] <= lo) ++b;
        t.below[k] = std::uint8_t(b);
        // The bucket's floats past its first reach at most one more step.
        if (b < 254 && t.step[b + 1] <= hi) std::abort();
    }
    return t;
}

} // namespace

const SrgbTable& srgbTable()
{
    static const SrgbTable table = buildTable();
    return table;
}

std::uint8_t toSrgbByte(float c) { return srgbByte(srgbTable(), c); }

} // namespace phongrast

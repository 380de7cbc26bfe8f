#include "frame/stream_rows.h"

#include <unistd.h>

namespace phongrast {

std::size_t streamingThreshold()
{
    // glibc reads the cache sizes from CPUID; 0 or -1 where it cannot.
    static const std::size_t threshold = [] {
        const long l3 = sysconf(_SC_LEVEL3_CACHE_SIZE);
        const long l2 = sysconf(_SC_LEVEL2_CACHE_SIZE);
        const long last = l3 > 0 ? l3 : l2 > 0 ? l2 : 8L << 20;
        return std::size_t(last) / 2;
    }();
    return threshold;
}

} // namespace phongrast

// How many CPUs this process may really use. oneTBB 2021.8 (Debian 12) reads
// the affinity mask but not a cgroup CPU quota, so a container limited to 2
// CPUs on a 64-core host would otherwise start 64 workers.
#include "phongrast/renderer.h"

#include <sched.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>

namespace phongrast {
namespace {

// CPUs granted by a cgroup quota, or 0 when there is none.
int cgroupQuotaCpus()
{
    // cgroup v2: "max 100000" or "200000 100000" (quota, period in microseconds).
    std::ifstream v2("/sys/fs/cgroup/cpu.max");
    std::string quota;
    double period = 0;
    if (v2 >> quota >> period) {
        if (quota == "max" || period <= 0) return 0;
        return std::max(1, int(std::ceil(std::stod(quota) / period)));
    }
    // cgroup v1: quota -1 means none.
    std::ifstream q1("/sys/fs/cgroup/cpu/cpu.cfs_quota_us"), p1("/sys/fs/cgroup/cpu/cpu.cfs_period_us");
    double q = -1, p = 0;
    if (q1 >> q && p1 >> p && q > 0 && p > 0) return std::max(1, int(std::ceil(q / p)));
    return 0;
}

} // namespace

int availableCpus()
{
    int cpus = 1;
    cpu_set_t set;
    CPU_ZERO(&set);
    if (sched_getaffinity(0, sizeof set, &set) == 0) cpus = std::max(1, CPU_COUNT(&set));
    try {
        const int quota = cgroupQuotaCpus();
        if (quota > 0) cpus = std::min(cpus, quota);
    } catch (const std::exception&) {
        // An unreadable or odd cgroup file: keep the affinity count.
    }
    return cpus;
}

} // namespace phongrast

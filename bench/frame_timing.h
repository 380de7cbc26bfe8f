// Timing frames on a shared, drifting machine: several ways of drawing a
// frame, run in turn, each in runs of a few frames, and compared by their
// median frame times, so that all of them see the same phases of the machine
// and a ratio means something even when absolute times drift.
#pragma once

#include "bench/alternate_runs.h"

#include <benchmark/benchmark.h>

#include <functional>
#include <vector>

namespace phongrast::bench {

// Each way is warmed up once (buffers, arenas, derived data), then every
// benchmark iteration runs kRunFrames frames of each in turn. The manual time
// is the first way's, per frame. Returns the median frame time of each, in
// seconds.
inline std::vector<double> alternateFrames(benchmark::State& state, const std::vector<std::function<void()>>& ways)
{
    for (const auto& way : ways) way();
    std::vector<std::vector<double>> times(ways.size());
    for (auto _ : state) {
        for (std::size_t w = 0; w < ways.size(); ++w) {
            double run = 0.0;
            for (int f = 0; f < kRunFrames; ++f) {
                times[w].push_back(secondsOf(ways[w]));
                run += times[w].back();
            }
            if (w == 0) state.SetIterationTime(run / kRunFrames); // so the reported time is per frame
        }
    }
    std::vector<double> medians;
    for (const std::vector<double>& t : times) medians.push_back(medianOf(t));
    return medians;
}

} // namespace phongrast::bench

// Timing frames on a shared, drifting machine: several ways of drawing a
// frame, run in turn, each in runs of a few frames, and compared by their
// median frame times, so that all of them see the same phases of the machine
// and a ratio means something even when absolute times drift.
#pragma once

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <functional>
#include <vector>

namespace phongrast::bench {

// Frames per run of one way before the next takes over: the first frame
// after a switch finds the other way's data in the caches and, at N threads,
// workers that went to sleep during one-thread frames (alternating single
// frames made two-thread frames 1.5 ms slower on quads:16).
inline constexpr int kRunFrames = 4;

// Each way is warmed up once (buffers, arenas, derived data), then every
// benchmark iteration runs kRunFrames frames of each in turn. The manual time
// is the first way's, per frame. Returns the median frame time of each, in
// seconds (medians, not means: a frame that lost a vCPU to the host for a
// while says nothing about the code).
inline std::vector<double> alternateFrames(benchmark::State& state, const std::vector<std::function<void()>>& ways)
{
    for (const auto& way : ways) way();
    std::vector<std::vector<double>> times(ways.size());
    const auto seconds = [](const std::function<void()>& way) {
        const auto start = std::chrono::steady_clock::now();
        way();
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    for (auto _ : state) {
        for (std::size_t w = 0; w < ways.size(); ++w) {
            double run = 0.0;
            for (int f = 0; f < kRunFrames; ++f) {
                times[w].push_back(seconds(ways[w]));
                run += times[w].back();
            }
            if (w == 0) state.SetIterationTime(run / kRunFrames); // so the reported time is per frame
        }
    }
    std::vector<double> medians;
    for (std::vector<double>& t : times) {
        if (t.empty()) {
            medians.push_back(0.0);
            continue;
        }
        std::nth_element(t.begin(), t.begin() + std::ptrdiff_t(t.size() / 2), t.end());
        medians.push_back(t[t.size() / 2]);
    }
    return medians;
}

} // namespace phongrast::bench

// Timing two or more ways of drawing on a shared, drifting machine: the ways
// take turns in runs of a few frames, so that all of them see the same
// phases of the machine, and are compared by their median frame times.
#pragma once

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <functional>
#include <vector>

namespace phongrast::bench {

// Frames per run of one way before the next takes over: the first frame
// after a switch finds the other way's data in the caches and, at N threads,
// workers that went to sleep during one-thread frames (alternating single
// frames made two-thread frames 1.5 ms slower on quads:16).
inline constexpr int kRunFrames = 4;

// One frame of `way`, in seconds.
inline double secondsOf(const std::function<void()>& way)
{
    const auto start = std::chrono::steady_clock::now();
    way();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The median (the upper one of an even count; 0 for none): a frame that lost
// a vCPU to the host for a while says nothing about the code.
inline double medianOf(std::vector<double> t)
{
    if (t.empty()) return 0.0;
    std::nth_element(t.begin(), t.begin() + std::ptrdiff_t(t.size() / 2), t.end());
    return t[t.size() / 2];
}

// `frames` timed frames of each way, in alternating runs of kRunFrames
// (the last run shorter), after `warmup` untimed frames of each. Each run
// starts with one more untimed frame: it finds the caches as the other way
// left them and its workers asleep (0.2-0.4 ms more on a 1.1 ms phongrast
// frame of sphere:10000 after llvmpipe's, 1 ms more on llvmpipe's 9.5 ms),
// which steady frames of either would not. Returns each way's median frame
// time in seconds.
inline std::vector<double> alternateRuns(const std::vector<std::function<void()>>& ways, int frames, int warmup)
{
    for (const auto& way : ways)
        for (int i = 0; i < warmup; ++i) way();
    std::vector<std::vector<double>> times(ways.size());
    for (int done = 0; done < frames; done += kRunFrames)
        for (std::size_t w = 0; w < ways.size(); ++w) {
            ways[w]();
            for (int f = done; f < std::min(frames, done + kRunFrames); ++f) times[w].push_back(secondsOf(ways[w]));
        }
    std::vector<double> medians;
    for (const std::vector<double>& t : times) medians.push_back(medianOf(t));
    return medians;
}

} // namespace phongrast::bench

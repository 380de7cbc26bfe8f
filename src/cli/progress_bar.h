// A progress bar on stderr for long runs of frames: done / total, frames a
// second and time left, redrawn in place at most ten times a second. Drawn
// only when stderr is a terminal; into a file or a pipe it writes nothing, so
// logs and scripts see only the messages.
#pragma once

#include <chrono>
#include <cstdio>

namespace phongrast::cli {

class ProgressBar {
public:
    explicit ProgressBar(int total);
    // Ends a drawn bar's line, so that what is printed next (an error) starts
    // on a line of its own.
    ~ProgressBar();
    ProgressBar(const ProgressBar&) = delete;
    ProgressBar& operator=(const ProgressBar&) = delete;

    void frameDone(); // one more frame finished
    void finish();    // ends the bar's line; it is not drawn again
    bool shown() const { return shown_; }

private:
    void draw();

    using Clock = std::chrono::steady_clock;
    int total_, done_ = 0;
    bool shown_, drawn_ = false;
    Clock::time_point start_, lastDraw_;
};

} // namespace phongrast::cli

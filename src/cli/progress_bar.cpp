#include "cli/progress_bar.h"

#include <unistd.h>

#include <cstdint>
#include <string>

namespace phongrast::cli {
namespace {

constexpr int kBarWidth = 30;
constexpr auto kRedrawInterval = std::chrono::milliseconds(100);

} // namespace

ProgressBar::ProgressBar(int total)
    : total_(total), shown_(total > 1 && ::isatty(STDERR_FILENO) == 1), start_(Clock::now()), lastDraw_(start_)
{
}

ProgressBar::~ProgressBar() { finish(); }

void ProgressBar::finish()
{
    if (drawn_) std::fputc('\n', stderr);
    drawn_ = false;
    shown_ = false;
}

void ProgressBar::frameDone()
{
    ++done_;
    if (!shown_) return;
    const Clock::time_point now = Clock::now();
    if (done_ < total_ && drawn_ && now - lastDraw_ < kRedrawInterval) return;
    lastDraw_ = now;
    draw();
}

void ProgressBar::draw()
{
    const double seconds = std::chrono::duration<double>(Clock::now() - start_).count();
    const double fps = seconds > 0.0 ? done_ / seconds : 0.0;
    const int filled = int(std::int64_t(kBarWidth) * done_ / total_);
    const std::string bar = std::string(std::size_t(filled), '#') + std::string(std::size_t(kBarWidth - filled), '.');
    const long left = fps > 0.0 ? long((total_ - done_) / fps + 0.5) : 0;
    // \r returns to the line's start, ESC [K clears what a longer line left.
    std::fprintf(stderr, "\r[%s] %d/%d frames  %.1f fps  %ld:%02ld left\x1b[K", bar.c_str(), done_, total_, fps,
                 left / 60, left % 60);
    std::fflush(stderr);
    drawn_ = true;
}

} // namespace phongrast::cli

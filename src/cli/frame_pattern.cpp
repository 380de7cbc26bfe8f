#include "cli/frame_pattern.h"

#include "cli/commands.h"

#include <algorithm>
#include <cstdio>

namespace phongrast::cli {

FramePattern FramePattern::parse(const std::string& option, const std::string& text)
{
    FramePattern p;
    p.text_ = text;
    const auto bad = [&](const std::string& what) {
        return UsageError(option + ": '" + text + "': " + what +
                          " (a frame number is %d or %0Nd, such as %04d; a literal % is %%)");
    };
    std::string* out = &p.before_;
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] != '%') {
            *out += text[i];
            continue;
        }
        if (i + 1 < text.size() && text[i + 1] == '%') {
            *out += '%';
            ++i;
            continue;
        }
        // %d or %0Nd, N one digit from 1 to 9.
        std::size_t end = i + 1;
        int digits = 0;
        if (end + 1 < text.size() && text[end] == '0' && text[end + 1] >= '1' && text[end + 1] <= '9') {
            digits = text[end + 1] - '0';
            end += 2;
        }
        if (end >= text.size() || text[end] != 'd')
            throw bad("'" + text.substr(i, 2) + "' is not a frame number");
        if (p.numbered_) throw bad("more than one frame number");
        p.numbered_ = true;
        p.digits_ = digits;
        out = &p.after_;
        i = end;
    }
    return p;
}

std::string FramePattern::name(int frame) const
{
    if (!numbered_) return before_;
    char number[32];
    std::snprintf(number, sizeof number, "%0*d", digits_, frame);
    return before_ + number + after_;
}

} // namespace phongrast::cli

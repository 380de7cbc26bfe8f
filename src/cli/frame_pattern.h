// Output file names with a frame number, printf-style: "frames/%04d.png".
//
// In a name, %d is the frame number in decimal, %0Nd the same padded with
// zeros to N digits (N from 1 to 9), %% a literal %. Any other % is an error
// (say, the space-padded %4d, or a lone % meant literally), as is a second
// placeholder. Every name is read this way, also a single image's: "-o
// f_%d.png" writes f_0.png, frame 0.
#pragma once

#include <string>

namespace phongrast::cli {

class FramePattern {
public:
    FramePattern() = default;
    // option names the option in errors (UsageError).
    static FramePattern parse(const std::string& option, const std::string& text);

    const std::string& text() const { return text_; } // as given
    bool numbered() const { return numbered_; }
    std::string name(int frame) const; // the file name of frame (>= 0)

private:
    std::string text_, before_, after_;
    bool numbered_ = false;
    int digits_ = 0; // 0: as many as the number has
};

} // namespace phongrast::cli

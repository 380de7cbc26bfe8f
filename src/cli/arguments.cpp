#include "cli/arguments.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace phongrast::cli {

std::string ArgumentCursor::next()
{
    inline_.clear();
    inlineSet_ = false;
    std::string arg = args_[i_++];
    const auto eq = arg.find('=');
    if (arg.rfind("--", 0) == 0 && eq != std::string::npos) {
        inline_ = arg.substr(eq + 1);
        inlineSet_ = true;
        arg.resize(eq);
    }
    return arg;
}

std::string ArgumentCursor::value(const std::string& option)
{
    if (inlineSet_) {
        inlineSet_ = false;
        return inline_;
    }
    if (i_ >= args_.size()) throw UsageError(option + " needs a value");
    return args_[i_++];
}

int parseInt(const std::string& option, const std::string& text, int lo, int hi)
{
    errno = 0;
    char* end = nullptr;
    const long v = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || *end != '\0' || errno == ERANGE || v < lo || v > hi)
        throw UsageError(option + ": '" + text + "' is not a whole number from " + std::to_string(lo) +
                         " to " + std::to_string(hi));
    return int(v);
}

std::pair<int, int> parseSize(const std::string& option, const std::string& text, int lo, int hi)
{
    const auto x = text.find('x');
    if (x == std::string::npos || x == 0 || x + 1 == text.size())
        throw UsageError(option + ": '" + text + "' is not WIDTHxHEIGHT (e.g. 1920x1080)");
    // Each side's error quotes the whole value: "'3xy' is not..." alone would not say which side.
    const auto side = [&](const std::string& part, const char* name) {
        try {
            return parseInt(option, part, lo, hi);
        } catch (const UsageError&) {
            throw UsageError(option + ": the " + name + " in '" + text + "' is not a whole number from " +
                             std::to_string(lo) + " to " + std::to_string(hi));
        }
    };
    return {side(text.substr(0, x), "width"), side(text.substr(x + 1), "height")};
}

std::vector<double> parseNumbers(const std::string& option, const std::string& text, std::size_t count)
{
    std::vector<double> out;
    std::size_t start = 0;
    while (start <= text.size()) {
        const auto comma = text.find(',', start);
        const std::string part = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        char* end = nullptr;
        const double v = std::strtod(part.c_str(), &end);
        if (part.empty() || *end != '\0' || !std::isfinite(v))
            throw UsageError(option + ": '" + text + "' needs " + std::to_string(count) + " finite numbers separated by commas");
        out.push_back(v);
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    if (out.size() != count)
        throw UsageError(option + ": '" + text + "' needs " + std::to_string(count) + " numbers separated by commas");
    return out;
}

} // namespace phongrast::cli

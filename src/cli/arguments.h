// Small parsers for command-line values; each throws UsageError naming the
// option and the offending text.
#pragma once

#include "cli/commands.h"

#include <string>
#include <utility>
#include <vector>

namespace phongrast::cli {

// Walks argv-style arguments: "--name value" and "--name=value" alike.
class ArgumentCursor {
public:
    explicit ArgumentCursor(const std::vector<std::string>& args) : args_(args) {}
    bool done() const { return i_ >= args_.size(); }
    // The next argument; for "--name=value" only "--name" (value kept for value()).
    std::string next();
    // The value of the option just returned by next().
    std::string value(const std::string& option);
    bool hasInlineValue() const { return !inline_.empty() || inlineSet_; }

private:
    const std::vector<std::string>& args_;
    std::size_t i_ = 0;
    std::string inline_;
    bool inlineSet_ = false;
};

int parseInt(const std::string& option, const std::string& text, int lo, int hi);
// "1920x1080" -> {1920, 1080}
std::pair<int, int> parseSize(const std::string& option, const std::string& text, int lo, int hi);
// "12.5,40" -> {12.5, 40}; count numbers separated by commas.
std::vector<double> parseNumbers(const std::string& option, const std::string& text, std::size_t count);

} // namespace phongrast::cli

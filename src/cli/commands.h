// The command-line subcommands. Each returns the process exit code; errors
// are thrown (phongrast::Error for bad input, UsageError for bad arguments)
// and reported by main.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace phongrast::cli {

struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

extern const char* const kUsage;

int runDemo(const std::vector<std::string>& args);
int runRender(const std::vector<std::string>& args);
int runPick(const std::vector<std::string>& args);

} // namespace phongrast::cli

#include "cli/commands.h"
namespace phongrast::cli {
int runPick(const std::vector<std::string>&) { throw UsageError("pick: not built yet"); }
}

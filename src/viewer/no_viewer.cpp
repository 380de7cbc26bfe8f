// `phongrast view` in a build without SDL2: it says so, whatever the
// arguments, and fails.
#include "viewer/viewer.h"

#include "phongrast/error.h"

namespace phongrast::viewer {

int runView(const std::vector<std::string>&)
{
    throw Error("this build has no viewer: SDL2 was not found when it was configured (install libsdl2-dev, "
                "then configure and build again)");
}

} // namespace phongrast::viewer

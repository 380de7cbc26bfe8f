#include "phongrast/version.h"

namespace phongrast {

const char* version() noexcept { return PHONGRAST_VERSION_STRING; }

} // namespace phongrast

extern "C" const char* phongrast_version(void) { return PHONGRAST_VERSION_STRING; }

// FrameStats as text for people and as JSON for scripts.
#pragma once

#include "phongrast/render.h"

#include <string>

namespace phongrast::cli {

std::string formatStatsText(const FrameStats& stats);
std::string formatStatsJson(const FrameStats& stats);

} // namespace phongrast::cli

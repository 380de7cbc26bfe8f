// FrameStats as text for people and as JSON for scripts.
#pragma once

#include "phongrast/render.h"

#include <string>
#include <vector>

namespace phongrast::cli {

std::string formatStatsText(const FrameStats& stats);
std::string formatStatsJson(const FrameStats& stats);
// Several frames' counters as a JSON array, in order.
std::string formatStatsJsonArray(const std::vector<FrameStats>& stats);

} // namespace phongrast::cli

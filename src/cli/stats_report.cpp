#include "cli/stats_report.h"

#include <nlohmann/json.hpp>

#include <cstdio>

namespace phongrast::cli {

std::string formatStatsText(const FrameStats& s)
{
    char buf[1024];
    std::snprintf(buf, sizeof buf,
                  "kernels        %s, %d thread%s\n"
                  "triangles in   %llu\n"
                  "  culled       %llu\n"
                  "  clipped      %llu\n"
                  "  rasterized   %llu\n"
                  "  binned       %llu triangle-tile pairs\n"
                  "tiles touched  %llu (%dx%d pixels)\n"
                  "  hidden       %llu triangle-tile pairs behind the depth bounds of tiles or blocks\n"
                  "pixels covered %llu\n"
                  "pixels shaded  %llu\n"
                  "time           setup %.3f ms, raster+shade %.3f ms, total %.3f ms\n",
                  s.isa.c_str(), s.threads, s.threads == 1 ? "" : "s", (unsigned long long)s.trianglesIn,
                  (unsigned long long)s.trianglesCulled, (unsigned long long)s.trianglesClipped,
                  (unsigned long long)s.trianglesRasterized, (unsigned long long)s.trianglesBinned,
                  (unsigned long long)s.tilesTouched, s.tileWidth, s.tileHeight, (unsigned long long)s.hiddenByTileDepth,
                  (unsigned long long)s.pixelsCovered,
                  (unsigned long long)s.pixelsShaded, s.msSetup, s.msRaster, s.msTotal);
    return buf;
}

namespace {

nlohmann::json statsJson(const FrameStats& s)
{
    return {
        {"kernels", s.isa},
        {"threads", s.threads},
        {"triangles", {{"in", s.trianglesIn}, {"culled", s.trianglesCulled}, {"clipped", s.trianglesClipped},
                       {"rasterized", s.trianglesRasterized}, {"binned", s.trianglesBinned}}},
        {"tile", {{"width", s.tileWidth}, {"height", s.tileHeight}}},
        {"tilesTouched", s.tilesTouched},
        {"hiddenByTileDepth", s.hiddenByTileDepth},
        {"pixels", {{"covered", s.pixelsCovered}, {"shaded", s.pixelsShaded}}},
        {"ms", {{"setup", s.msSetup}, {"rasterShade", s.msRaster}, {"total", s.msTotal}}},
    };
}

} // namespace

std::string formatStatsJson(const FrameStats& s) { return statsJson(s).dump(); }

std::string formatStatsJsonArray(const std::vector<FrameStats>& stats)
{
    nlohmann::json j = nlohmann::json::array();
    for (const FrameStats& s : stats) j.push_back(statsJson(s));
    return j.dump();
}

} // namespace phongrast::cli

// The window title: what the last frame cost and what drew it.
//
//   phongrast view: Wuson.ply  640x480  phong  cull back  3.1 ms (250 fps)  avx2  2 threads  11184 triangles
//
// The time is the renderer's alone (the clock around render()); fps is one
// frame over the whole frame, the render, the texture upload and the present
// together: the rate the viewer sustains while something keeps changing.
#pragma once

#include "viewer/view_settings.h"

#include <cstdint>
#include <string>

namespace phongrast::viewer {

struct FrameReport {
    std::string scene;
    int width = 0, height = 0;
    ViewSettings settings;
    int threads = 1;              // as the renderer ran (the reference: 1)
    std::string isa;              // as the renderer ran ("scalar" for the reference)
    std::uint64_t triangles = 0;  // submitted
    double renderMs = 0.0, frameMs = 0.0;
};

std::string frameTitle(const FrameReport& report);

} // namespace phongrast::viewer

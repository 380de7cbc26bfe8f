// `phongrast-mpi SCENE [options]`: what one distributed render is asked to do.
// The options are `phongrast render`'s that make sense here, with the same
// spelling and checks (cli/arguments.h); camera overrides and turntables are
// not offered.
#pragma once

#include "cli/render_outputs.h"

#include "phongrast/load_scene.h"
#include "phongrast/render.h"

#include <string>
#include <vector>

namespace phongrast::mpi_cli {

struct MpiJob {
    std::string scene;
    RenderOptions options;
    cli::RenderOutputs outputs;
    LoadOptions load;
    int frames = 1;     // --frames: renders of the image, timed
    bool stats = false; // --stats: the compositing figures as JSON on stdout
};

// Throws cli::UsageError naming the option.
MpiJob parseMpiJob(const std::vector<std::string>& args);

extern const char* const kMpiUsage;

} // namespace phongrast::mpi_cli

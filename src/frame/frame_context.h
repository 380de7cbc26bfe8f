// The frame set-up: a scene and options resolved into the FrameContext
// (pipeline/frame_data.h) every stage reads: the camera (View) and lights
// (quick-look defaults filled in), the matrices connecting the spaces, and
// the meshes with their normals.
#pragma once

#include "phongrast/prepared_scene.h"
#include "phongrast/render.h"
#include "pipeline/frame_data.h"

namespace phongrast {

// Validates scene and options (throws Error naming what and where) and
// resolves the frame.
void makeFrameContext(const Scene& scene, const RenderOptions& options, FrameContext& out);
// The same for a prepared scene, which holds only valid meshes: options and
// camera are checked, nothing per vertex.
void makeFrameContext(const PreparedScene& scene, const RenderOptions& options, FrameContext& out);

} // namespace phongrast

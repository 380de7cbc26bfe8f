// Everything one frame needs that does not depend on the renderer: the
// resolved camera and lights (quick-look defaults filled in), the matrices
// connecting the spaces, and the meshes with their normals.
//
// Spaces: object --model--> world --view--> eye --projection--> clip.
// The projection maps eye z in [-near, -far] to clip depth z/w in [0, 1].
#pragma once

#include "geometry/clip_triangle.h"
#include "geometry/triangle_setup.h"
#include "phongrast/render.h"
#include "shade/eye_lights.h"

#include <deque>
#include <vector>

namespace phongrast {

struct MeshFrame {
    const Mesh* mesh;          // with one normal per position
    glm::mat4 eyeFromObject;   // view * model
    glm::mat4 clipFromObject;  // projection * view * model
    glm::mat3 normalToEye;     // inverse transpose of eyeFromObject's 3x3
    Shading shading;           // after the options' override
    std::uint32_t objectId;
};

struct FrameContext {
    Camera camera;
    glm::mat4 eyeFromWorld, clipFromEye;
    EyeLights lights;
    std::vector<MeshFrame> meshes;
    Viewport viewport;
    ClipPlanes planes;
    glm::vec3 background;
    std::deque<Mesh> meshesWithNormals; // copies made for meshes that had no normals
};

// Validates scene and options (throws Error naming what and where) and
// resolves the frame.
void makeFrameContext(const Scene& scene, const RenderOptions& options, FrameContext& out);

} // namespace phongrast

// Everything one frame needs that does not depend on the renderer: the
// resolved camera (View) and lights (quick-look defaults filled in), the
// matrices connecting the spaces, and the meshes with their normals.
//
// Spaces: object --model--> world --view--> eye --projection--> clip.
// The projection maps eye z in [-near, -far] to clip depth z/w in [0, 1].
#pragma once

#include "geometry/clip_triangle.h"
#include "geometry/triangle_setup.h"
#include "phongrast/render.h"
#include "shade/eye_lights.h"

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

// A mesh that came without normals, with the averaged normals derived for it
// (scene/vertex_normals.h, which also splits vertices at creases). Kept from
// frame to frame and derived again only when the geometry or the crease angle
// changes: deriving costs far more than checking (geometryHash).
struct DerivedNormals {
    bool valid = false;
    std::uint64_t geometryHash = 0;
    std::size_t positionCount = 0, triangleCount = 0;
    float creaseDegrees = 0.0f;
    Mesh mesh; // derived geometry; name, model, material and shading copied each frame
};

struct FrameContext {
    View view;
    glm::mat4 eyeFromWorld, clipFromEye; // view's
    EyeLights lights;
    std::vector<MeshFrame> meshes;
    Viewport viewport;
    ClipPlanes planes;
    glm::vec3 background;
    std::vector<DerivedNormals> derivedNormals; // by mesh index; used for meshes without normals
};

// Validates scene and options (throws Error naming what and where) and
// resolves the frame.
void makeFrameContext(const Scene& scene, const RenderOptions& options, FrameContext& out);
// The same for a prepared scene, which holds only valid meshes: options and
// camera are checked, nothing per vertex.
void makeFrameContext(const PreparedScene& scene, const RenderOptions& options, FrameContext& out);

} // namespace phongrast

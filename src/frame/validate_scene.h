// The checks of a scene and render options before anything is drawn, piece
// by piece, so that a frame of a plain Scene runs them all (validateScene)
// and a PreparedScene runs each when its part changes. Each throws Error
// naming the mesh and element, never lets a NaN or an index out of range
// through to the kernels, Embree or an image.
#pragma once

#include "phongrast/render.h"
#include "scene/mesh_label.h"

#include <optional>
#include <string>

namespace phongrast {

// Image size, tiles, threads.
void validateOptions(const RenderOptions& options);
// Positions finite; normals (if any) one per position, finite and non-zero;
// every index below the vertex count. Runs on the caller's oneTBB workers.
void validateMeshGeometry(const Mesh& mesh, const std::string& where);
// Model matrix finite, invertible and affine; crease angle; material.
void validateMeshSettings(const Mesh& mesh, const std::string& where);
void validateModel(const glm::mat4& model, const std::string& where);
void validateCrease(float creaseDegrees, const std::string& where);
void validateMaterial(const Material& material, const std::string& where);
void validateLighting(const Lighting& lighting);
void validateBackground(const glm::vec3& background);

// The checks of a camera that do not depend on the image (its aspect).
void validateCameraShape(const Camera& camera, const std::string& what, const std::string& hint = "");
// The camera as a View of a width x height image: validateCameraShape, then
// the matrices built and checked (finite, invertible). what names it in
// errors ("camera"), hint is appended to them.
View cameraView(const Camera& camera, int width, int height, const std::string& what, const std::string& hint = "");

// The view of a scene with the given camera or, without one, the quick-look
// camera fitted to sphere (checked: finite, positive radius; quickLook names
// where it came from in errors).
View sceneView(const std::optional<Camera>& camera, const glm::vec4& sphere, bool sphereGiven, int width, int height);
// Whether a scene needs its bounding sphere (for the quick-look camera or lights).
inline bool needsSphere(const std::optional<Camera>& camera, const std::optional<Lighting>& lighting)
{
    return !camera || !lighting;
}

// validateScene, also giving the bounding sphere it fitted (set when the
// scene lacks a camera or lights), so that a frame need not compute it again.
View validateScene(const Scene& scene, const RenderOptions& options, std::optional<glm::vec4>& fittedSphere);

} // namespace phongrast

// A glTF camera node as a Camera (scene.h): the camera sits at the node's
// world origin looking down its -Z with +Y up (glTF 3.10), so eye, target =
// eye - Z and up = +Y are taken through the node's world matrix (its scale
// only lengthens them). Perspective keeps yfov and znear; an infinite
// projection (no zfar) gets a far plane just beyond the scene's bounding
// sphere. Orthographic: orthoHeight = 2 ymag (ymag is half the height).
// aspectRatio and xmag are not used: the image's aspect applies, as the
// renderer makes every projection from it.
#pragma once

#include "phongrast/scene.h"

#include <optional>
#include <string>

namespace phongrast {

struct GltfCamera {
    bool orthographic = false;
    double yfov = 0, ymag = 0; // radians; half height
    double znear = 0;
    std::optional<double> zfar; // none: infinite (perspective only)
};

// Throws Error "where: what" for a camera the renderer could not use
// (yfov outside (0, pi), znear <= 0 for a perspective, zfar <= znear, ymag
// zero, a transform that loses the view direction).
Camera cameraOf(const GltfCamera& camera, const glm::mat4& world, const glm::vec4& sceneSphere, const std::string& where);

} // namespace phongrast

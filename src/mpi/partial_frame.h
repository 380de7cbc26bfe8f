// One rank's frame: every pixel's compositing key (window depth, object id,
// triangle id) and, when asked for, its colour in the final format, as
// 32-bit words. Ids are the whole scene's once remapped (Id + 1, 0 =
// background, as in a RenderTarget); the background's key is (1, 0, 0).
#pragma once

#include "phongrast/mpi_render.h"

#include <cstdint>
#include <span>

namespace phongrast::mpi {

struct PartialFrame {
    int width = 0, height = 0;
    std::size_t colorWords = 0; // words of colour a pixel: 0 (not asked for), 1 (8-bit) or 3 (float)
    ImagePlane<std::uint32_t> color;
    ImagePlane<float> depth;
    ImagePlane<std::uint32_t> objectIds, triangleIds;

    // Sized for width x height (contents unspecified until rendered into).
    void resize(int w, int h, const PlaneRequest& wanted);
    std::size_t pixels() const { return std::size_t(width) * std::size_t(height); }
    // All planes, for the Renderer.
    RenderTarget target(PixelFormat colorFormat);
    // The share's ids (piece index + 1, triangle within the piece + 1) to the
    // whole scene's (mesh + 1, triangle within the mesh + 1).
    void remapIds(std::span<const MeshPiece> pieces);
};

// The words of the background colour in `format`, as the Renderer writes
// them for a pixel no triangle covers (target.h's conversions).
std::uint32_t backgroundWords(const glm::vec3& background, PixelFormat format, std::uint32_t out[3]);

} // namespace phongrast::mpi

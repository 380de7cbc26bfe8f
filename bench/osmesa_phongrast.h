// phongrast's side of the llvmpipe comparison: the same scene, shading and
// image size through phongrast, either the fast tiled Renderer (at the same
// thread count as llvmpipe, drawing a PreparedScene, as llvmpipe draws
// vertex buffers uploaded once) or the scalar reference (one thread), into
// an RGBA8 plane, as llvmpipe draws into its RGBA8 colour buffer.
#pragma once

#include "phongrast/render.h"
#include "phongrast/renderer.h"

#include <memory>
#include <optional>
#include <string>

namespace phongrast::bench {

enum class PhongrastPath { Renderer, Reference };

class PhongrastSide {
public:
    PhongrastSide(PhongrastPath path, int width, int height, int threads);

    // prepared holds the same content as scene (the reference draws scene).
    void render(const Scene& scene, const PreparedScene& prepared, Shading shading, const RenderTarget& out);
    PhongrastPath path() const { return path_; }
    // "renderer (avx2, 2 threads)" or "reference (scalar, 1 thread)".
    std::string description() const;

private:
    PhongrastPath path_;
    RenderOptions options_;
    std::unique_ptr<Renderer> renderer_;
    std::optional<Shading> configured_; // shading the Renderer's options were last set for
};

} // namespace phongrast::bench

// What the viewer's keys switch besides the camera: shading, culling, the
// instruction set, the thread count and the reference renderer, and the
// RenderOptions they make (the same options `phongrast render` would use).
#pragma once

#include "phongrast/render.h"

#include <optional>

namespace phongrast::viewer {

struct ViewSettings {
    std::optional<Shading> shading; // none: each mesh's own
    Cull cull = Cull::None;
    Isa isa = Isa::Scalar;  // explicit, at most the machine's (so the title names what runs)
    int threads = 1;        // 1 .. the CPUs available
    bool reference = false; // the scalar reference renderer (one thread, no SIMD)
};

Cull nextCull(Cull cull);
// Scalar, Sse4, Avx2, Avx512 in turn, up to machine, then Scalar again.
Isa nextIsa(Isa isa, Isa machine);
// 1, 2, ..., most, then 1 again.
int nextThreadCount(int threads, int most);

RenderOptions renderOptions(const ViewSettings& settings, int width, int height);

const char* shadingName(std::optional<Shading> shading); // "flat", "gouraud", "phong", "own"
const char* cullName(Cull cull);                         // "none", "back", "front"

} // namespace phongrast::viewer

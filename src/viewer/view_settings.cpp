#include "viewer/view_settings.h"

namespace phongrast::viewer {

Cull nextCull(Cull cull)
{
    switch (cull) {
    case Cull::None: return Cull::Back;
    case Cull::Back: return Cull::Front;
    case Cull::Front: break;
    }
    return Cull::None;
}

Isa nextIsa(Isa isa, Isa machine)
{
    if (isa >= machine || isa >= Isa::Avx512) return Isa::Scalar;
    return Isa(int(isa) + 1);
}

int nextThreadCount(int threads, int most) { return threads >= most || threads < 1 ? 1 : threads + 1; }

RenderOptions renderOptions(const ViewSettings& settings, int width, int height)
{
    RenderOptions o;
    o.width = width;
    o.height = height;
    o.shading = settings.shading;
    o.cull = settings.cull;
    o.isa = settings.isa;
    o.threads = settings.threads;
    return o;
}

const char* shadingName(std::optional<Shading> shading)
{
    if (!shading) return "own";
    switch (*shading) {
    case Shading::Flat: return "flat";
    case Shading::Gouraud: return "gouraud";
    case Shading::Phong: break;
    }
    return "phong";
}

const char* cullName(Cull cull)
{
    switch (cull) {
    case Cull::None: return "none";
    case Cull::Back: return "back";
    case Cull::Front: break;
    }
    return "front";
}

} // namespace phongrast::viewer

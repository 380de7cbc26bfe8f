#include "phongrast/render.h"

#include "memory/huge_pages.h"

#include <algorithm>

namespace phongrast {

void Framebuffer::resize(int w, int h)
{
    width = w;
    height = h;
    // A 1920x1080 frame's planes are ~50 MB: on huge pages where the kernel
    // gives them, its first frame takes ~25 page faults instead of ~12 000.
    const std::size_t n = std::size_t(w) * std::size_t(h);
    resizeOnHugePages(color, 3 * n);
    resizeOnHugePages(depth, n);
    resizeOnHugePages(triangleId, n);
    resizeOnHugePages(objectId, n);
}

void Framebuffer::clear(const glm::vec3& background)
{
    for (std::size_t i = 0; i < depth.size(); ++i) {
        color[3 * i + 0] = background.x;
        color[3 * i + 1] = background.y;
        color[3 * i + 2] = background.z;
    }
    std::fill(depth.begin(), depth.end(), 1.0f);
    std::fill(triangleId.begin(), triangleId.end(), 0u);
    std::fill(objectId.begin(), objectId.end(), 0u);
}

glm::vec3 Framebuffer::colorAt(int x, int y) const
{
    const std::size_t p = index(x, y);
    return {color[3 * p], color[3 * p + 1], color[3 * p + 2]};
}

const char* isaName(Isa isa)
{
    switch (isa) {
    case Isa::Scalar: return "scalar";
    case Isa::Sse4: return "sse4";
    case Isa::Avx2: return "avx2";
    case Isa::Avx512: return "avx512";
    case Isa::Auto: return "auto";
    }
    return "?";
}

std::optional<Isa> parseIsa(const std::string& name)
{
    for (Isa isa : {Isa::Scalar, Isa::Sse4, Isa::Avx2, Isa::Avx512, Isa::Auto})
        if (name == isaName(isa)) return isa;
    return std::nullopt;
}

} // namespace phongrast

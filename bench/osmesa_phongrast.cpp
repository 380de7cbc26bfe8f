#include "bench/osmesa_phongrast.h"

namespace phongrast::bench {

PhongrastSide::PhongrastSide(PhongrastPath path, int width, int height, int threads) : path_(path)
{
    options_.width = width;
    options_.height = height;
    options_.threads = threads;
    options_.cull = Cull::None;
    if (path == PhongrastPath::Renderer) renderer_ = std::make_unique<Renderer>(options_);
}

void PhongrastSide::render(const Scene& scene, const PreparedScene& prepared, Shading shading, const RenderTarget& out)
{
    options_.shading = shading;
    if (path_ == PhongrastPath::Reference) {
        renderReference(scene, options_, out);
        return;
    }
    if (configured_ != shading) renderer_->setOptions(options_); // once per shading, in the warm-up frames
    configured_ = shading;
    renderer_->render(prepared, out);
}

std::string PhongrastSide::description() const
{
    if (path_ == PhongrastPath::Reference) return "reference (scalar, 1 thread)";
    const int t = renderer_->threads();
    return std::string("renderer (") + isaName(renderer_->isa()) + ", " + std::to_string(t) +
           (t == 1 ? " thread)" : " threads)");
}

} // namespace phongrast::bench

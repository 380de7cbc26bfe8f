// The C API's renderer: options, targets and frame statistics converted to
// and from their C++ forms around a phongrast::Renderer.
#include "capi/capi_internal.h"

#include "phongrast/error.h"
#include "phongrast/renderer.h"
#include "phongrast/target.h"

#include <string>

using namespace phongrast;
using namespace phongrast::capi;

static_assert(int(Cull::None) == PHONGRAST_CULL_NONE && int(Cull::Back) == PHONGRAST_CULL_BACK &&
              int(Cull::Front) == PHONGRAST_CULL_FRONT);
static_assert(int(Interpolation::Perspective) == PHONGRAST_INTERPOLATION_PERSPECTIVE &&
              int(Interpolation::Linear) == PHONGRAST_INTERPOLATION_LINEAR);
static_assert(int(Isa::Scalar) == PHONGRAST_ISA_SCALAR && int(Isa::Sse4) == PHONGRAST_ISA_SSE4 &&
              int(Isa::Avx2) == PHONGRAST_ISA_AVX2 && int(Isa::Avx512) == PHONGRAST_ISA_AVX512 &&
              int(Isa::Auto) == PHONGRAST_ISA_AUTO);
static_assert(int(PixelFormat::Rgba8) == PHONGRAST_PIXEL_FORMAT_RGBA8 &&
              int(PixelFormat::Bgra8) == PHONGRAST_PIXEL_FORMAT_BGRA8 &&
              int(PixelFormat::Rgba8Srgb) == PHONGRAST_PIXEL_FORMAT_RGBA8_SRGB &&
              int(PixelFormat::Bgra8Srgb) == PHONGRAST_PIXEL_FORMAT_BGRA8_SRGB &&
              int(PixelFormat::RgbFloat) == PHONGRAST_PIXEL_FORMAT_RGB_FLOAT);

struct phongrast_renderer {
    Renderer renderer;
};

namespace {

RenderOptions toOptions(const phongrast_render_options& o)
{
    RenderOptions options;
    options.width = o.width;
    options.height = o.height;
    if (o.override_shading)
        options.shading = checkedEnum<Shading>(o.shading, PHONGRAST_SHADING_PHONG, "options->shading",
                                               "phongrast_shading");
    options.cull = checkedEnum<Cull>(o.cull, PHONGRAST_CULL_FRONT, "options->cull", "phongrast_cull");
    options.interpolation = checkedEnum<Interpolation>(o.interpolation, PHONGRAST_INTERPOLATION_LINEAR,
                                                       "options->interpolation", "phongrast_interpolation");
    options.isa = checkedEnum<Isa>(o.isa, PHONGRAST_ISA_AUTO, "options->isa", "phongrast_isa");
    options.threads = o.threads;
    options.raiseThreadLimit = o.raise_thread_limit != 0;
    options.tileWidth = o.tile_width;
    options.tileHeight = o.tile_height;
    return options;
}

PlaneView toPlane(const phongrast_plane& p) { return {p.data, p.row_bytes, p.size_bytes}; }

RenderTarget toTarget(const phongrast_target& t)
{
    RenderTarget target;
    target.color = toPlane(t.color);
    target.colorFormat = checkedEnum<PixelFormat>(t.color_format, PHONGRAST_PIXEL_FORMAT_RGB_FLOAT,
                                                  "target->color_format", "phongrast_pixel_format");
    target.depth = toPlane(t.depth);
    target.triangleIds = toPlane(t.triangle_ids);
    target.objectIds = toPlane(t.object_ids);
    return target;
}

void store(phongrast_frame_stats& out, const FrameStats& s, Isa fallbackIsa)
{
    out.triangles_in = s.trianglesIn;
    out.triangles_culled = s.trianglesCulled;
    out.triangles_clipped = s.trianglesClipped;
    out.triangles_rasterized = s.trianglesRasterized;
    out.triangles_binned = s.trianglesBinned;
    out.tiles_touched = s.tilesTouched;
    out.pixels_covered = s.pixelsCovered;
    out.hidden_by_tile_depth = s.hiddenByTileDepth;
    out.pixels_shaded = s.pixelsShaded;
    out.ms_setup = s.msSetup;
    out.ms_raster = s.msRaster;
    out.ms_total = s.msTotal;
    out.isa = static_cast<phongrast_isa>(parseIsa(s.isa).value_or(fallbackIsa));
    out.threads = s.threads;
    out.tile_width = s.tileWidth;
    out.tile_height = s.tileHeight;
}

} // namespace

extern "C" {

const char* phongrast_isa_name(phongrast_isa isa) noexcept
{
    if (isa < PHONGRAST_ISA_SCALAR || isa > PHONGRAST_ISA_AUTO) return nullptr;
    return isaName(static_cast<Isa>(isa));
}

void phongrast_render_options_init(phongrast_render_options* options) noexcept
{
    if (!options) return;
    const RenderOptions o;
    options->width = o.width;
    options->height = o.height;
    options->override_shading = 0;
    options->shading = PHONGRAST_SHADING_PHONG;
    options->cull = static_cast<phongrast_cull>(o.cull);
    options->interpolation = static_cast<phongrast_interpolation>(o.interpolation);
    options->isa = static_cast<phongrast_isa>(o.isa);
    options->threads = o.threads;
    options->raise_thread_limit = o.raiseThreadLimit ? 1 : 0;
    options->tile_width = o.tileWidth;
    options->tile_height = o.tileHeight;
}

void phongrast_target_init(phongrast_target* target) noexcept
{
    if (!target) return;
    *target = phongrast_target{};
    target->color_format = PHONGRAST_PIXEL_FORMAT_RGBA8;
}

phongrast_error phongrast_color_target(void* pixels, int width, int height, phongrast_pixel_format format,
                                       phongrast_target* out) noexcept
{
    return guarded(__func__, [&] {
        phongrast_target& o = deref(out, "out");
        notNull(pixels, "pixels");
        const PixelFormat f =
            checkedEnum<PixelFormat>(format, PHONGRAST_PIXEL_FORMAT_RGB_FLOAT, "format", "phongrast_pixel_format");
        if (width < 1 || height < 1)
            throw Error("colour target: size " + std::to_string(width) + "x" + std::to_string(height) + " is empty");
        // A row of int-many pixels of at most 12 bytes fits a size_t; the
        // whole plane of two int sides may not.
        const std::size_t row = std::size_t(width) * bytesPerPixel(f);
        std::size_t size;
        if (__builtin_mul_overflow(row, std::size_t(height), &size))
            throw Error("colour target: " + std::to_string(width) + "x" + std::to_string(height) +
                        " pixels are more bytes than memory can hold");
        phongrast_target_init(&o);
        o.color = {pixels, row, size};
        o.color_format = format;
    });
}

phongrast_error phongrast_renderer_create(const phongrast_render_options* options, phongrast_renderer** out) noexcept
{
    return guarded(__func__, [&] {
        phongrast_renderer*& o = clearedOut(out, "out");
        o = new phongrast_renderer{Renderer(toOptions(deref(options, "options")))};
    });
}

void phongrast_renderer_destroy(phongrast_renderer* renderer) noexcept { delete renderer; }

phongrast_error phongrast_renderer_set_options(phongrast_renderer* renderer,
                                               const phongrast_render_options* options) noexcept
{
    return guarded(__func__, [&] {
        phongrast_renderer& r = deref(renderer, "renderer");
        r.renderer.setOptions(toOptions(deref(options, "options")));
    });
}

phongrast_error phongrast_renderer_isa(const phongrast_renderer* renderer, phongrast_isa* out) noexcept
{
    return guarded(__func__, [&] {
        deref(out, "out") = static_cast<phongrast_isa>(deref(renderer, "renderer").renderer.isa());
    });
}

phongrast_error phongrast_renderer_threads(const phongrast_renderer* renderer, int* out) noexcept
{
    return guarded(__func__, [&] { deref(out, "out") = deref(renderer, "renderer").renderer.threads(); });
}

phongrast_error phongrast_renderer_render(phongrast_renderer* renderer, const phongrast_scene* scene,
                                          const phongrast_target* target, phongrast_frame_stats* stats) noexcept
{
    return guarded(__func__, [&] {
        phongrast_renderer& r = deref(renderer, "renderer");
        const phongrast_scene& s = deref(scene, "scene");
        const RenderTarget t = toTarget(deref(target, "target"));
        if (!stats) {
            r.renderer.render(s.prepared, t);
            return;
        }
        FrameStats frame;
        r.renderer.render(s.prepared, t, &frame);
        store(*stats, frame, r.renderer.isa());
    });
}

} // extern "C"

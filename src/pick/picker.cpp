// Picker: the public face of src/pick. It resolves the camera as the renderer
// does, keeps the Embree scene in step with the phongrast Scene and spreads
// batches of picks over oneTBB workers in packets of the CPU's width.
#include "phongrast/pick.h"

#include "phongrast/error.h"
#include "phongrast/render.h"
#include "pick/pick_trace.h"

#include <tbb/blocked_range.h>
#include <tbb/blocked_range2d.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <cmath>
#include <map>
#include <optional>
#include <sstream>

namespace phongrast {
namespace {

RenderOptions renderOptionsFor(const PickOptions& o)
{
    RenderOptions r;
    r.width = o.width;
    r.height = o.height;
    r.threads = o.threads;
    return r;
}

std::string describePoint(float x, float y)
{
    std::ostringstream s;
    s << "(" << x << ", " << y << ")";
    return s.str();
}

// Pick coordinates must name a point of the image (see pick.h); false for NaN.
bool insideImage(float x, float y, int width, int height)
{
    return x >= -0.5f && x < float(width) - 0.5f && y >= -0.5f && y < float(height) - 0.5f;
}

void checkPoint(float x, float y, int width, int height, const char* prefix)
{
    if (!std::isfinite(x) || !std::isfinite(y))
        throw Error(std::string(prefix) + "coordinate " + describePoint(x, y) + " is not a finite number");
    if (!insideImage(x, y, width, height))
    {
        std::ostringstream s;
        s << prefix << describePoint(x, y) << " is outside the " << width << "x" << height << " image (x in [-0.5, "
          << width - 0.5 << "), y in [-0.5, " << height - 0.5 << "))";
        throw Error(s.str());
    }
}

// Packet footprint on screen for rectangles: square-ish blocks keep the rays
// of a packet close together, so they traverse the same BVH nodes.
void packetShape(int width, int& w, int& h)
{
    switch (width) {
    case 16: w = 4; h = 4; return;
    case 8: w = 4; h = 2; return;
    case 4: w = 2; h = 2; return;
    default: w = 1; h = 1;
    }
}

} // namespace

struct Picker::Impl {
    PickOptions options;
    EmbreeDevice device;
    mutable tbb::task_arena arena; // execute() is not const; the arena itself is thread-safe
    PickScene scene;
    PickCamera camera;
    int packetWidth = 1;
    std::size_t lastRebuilt = 0;

    explicit Impl(const PickOptions& o)
        : options(o), arena(o.threads > 0 ? o.threads : tbb::task_arena::automatic), scene(device)
    {
        packetWidth = device.nativePacketWidth();
    }

    void mirror(std::span<const PickSource> sources, const View& view);

    PickView view() const
    {
        if (!scene.usable()) throw Error("picker: the last update failed inside Embree; update it again");
        return {scene, camera};
    }
};

Picker::Picker(const Scene& scene, const PickOptions& options)
{
    validateScene(scene, renderOptionsFor(options)); // before threads or Embree see bad options
    impl_ = std::make_unique<Impl>(options);
    update(scene);
}

Picker::Picker(const PreparedScene& scene, const PickOptions& options)
{
    scene.view(options.width, options.height); // checks the size and camera before threads or Embree start
    impl_ = std::make_unique<Impl>(options);
    update(scene);
}

Picker::~Picker() = default;
Picker::Picker(Picker&&) noexcept = default;
Picker& Picker::operator=(Picker&&) noexcept = default;

void Picker::Impl::mirror(std::span<const PickSource> sources, const View& view)
{
    std::size_t rebuilt = 0;
    // Inside the arena, Embree's oneTBB builders use the picker's threads.
    arena.execute([&] { rebuilt = scene.update(sources, view.eyeFromWorld); });
    camera = PickCamera(view);
    lastRebuilt = rebuilt;
}

void Picker::update(const Scene& scene)
{
    // Validation first: Embree must never see an index out of range or a NaN.
    const View view = validateScene(scene, renderOptionsFor(impl_->options));
    std::vector<PickSource> sources;
    sources.reserve(scene.meshes.size());
    for (const Mesh& mesh : scene.meshes) sources.push_back({&mesh, std::nullopt});
    impl_->mirror(sources, view);
}

void Picker::update(const PreparedScene& scene)
{
    const View view = scene.view(impl_->options.width, impl_->options.height);
    std::vector<PickSource> sources;
    sources.reserve(scene.meshCount());
    for (std::size_t i = 0; i < scene.meshCount(); ++i) {
        const MeshId id = scene.meshId(i);
        sources.push_back({&scene.drawnMesh(id), std::pair{id, scene.geometryRevision(id)}});
    }
    impl_->mirror(sources, view);
}

std::optional<PickHit> Picker::pick(float x, float y) const
{
    checkPoint(x, y, impl_->options.width, impl_->options.height, "pick ");
    return traceOne(impl_->view(), {x, y});
}

std::vector<std::optional<PickHit>> Picker::pickMany(std::span<const glm::vec2> points) const
{
    std::vector<std::optional<PickHit>> out(points.size());
    pickMany(points, out);
    return out;
}

void Picker::pickMany(std::span<const glm::vec2> points, std::span<std::optional<PickHit>> out) const
{
    const Impl& m = *impl_;
    if (out.size() != points.size())
        throw Error("pickMany: " + std::to_string(out.size()) + " result slots for " + std::to_string(points.size()) +
                    " points");
    for (std::size_t i = 0; i < points.size(); ++i)
        if (!insideImage(points[i].x, points[i].y, m.options.width, m.options.height)) {
            // Only now build the message: a string per point would cost more than its ray.
            const std::string prefix = "pick " + std::to_string(i) + " of " + std::to_string(points.size()) + ": ";
            checkPoint(points[i].x, points[i].y, m.options.width, m.options.height, prefix.c_str());
        }
    const PickView view = m.view();
    const std::size_t w = std::size_t(m.packetWidth);
    const std::size_t packets = (points.size() + w - 1) / w;
    m.arena.execute([&] {
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, packets, 16), [&](const tbb::blocked_range<std::size_t>& r) {
            for (std::size_t p = r.begin(); p != r.end(); ++p) {
                const std::size_t first = p * w;
                const int count = int(std::min(w, points.size() - first));
                tracePacket(view, int(w), points.data() + first, count, false, out.data() + first);
            }
        });
    });
}

RectPick Picker::pickRect(int x0, int y0, int x1, int y1) const
{
    const Impl& m = *impl_;
    const int W = m.options.width, H = m.options.height;
    if (!(x0 >= 0 && y0 >= 0 && x1 <= W && y1 <= H && x0 < x1 && y0 < y1))
        throw Error("pick rectangle [" + std::to_string(x0) + ", " + std::to_string(x1) + ") x [" +
                    std::to_string(y0) + ", " + std::to_string(y1) + ") is empty or not inside the " +
                    std::to_string(W) + "x" + std::to_string(H) + " image");
    const PickView view = m.view();
    RectPick result;
    result.x0 = x0;
    result.y0 = y0;
    result.x1 = x1;
    result.y1 = y1;
    const int rw = x1 - x0, rh = y1 - y0;
    result.hits.resize(std::size_t(rw) * std::size_t(rh));
    int pw, ph;
    packetShape(m.packetWidth, pw, ph);
    const int tilesX = (rw + pw - 1) / pw, tilesY = (rh + ph - 1) / ph;
    m.arena.execute([&] {
        tbb::parallel_for(tbb::blocked_range2d<int>(0, tilesY, 4, 0, tilesX, 16), [&](const tbb::blocked_range2d<int>& r) {
            glm::vec2 points[16];
            std::size_t index[16];
            std::optional<PickHit> hits[16];
            for (int ty = r.rows().begin(); ty != r.rows().end(); ++ty)
                for (int tx = r.cols().begin(); tx != r.cols().end(); ++tx) {
                    int count = 0;
                    for (int dy = 0; dy < ph; ++dy)
                        for (int dx = 0; dx < pw; ++dx) {
                            const int px = tx * pw + dx, py = ty * ph + dy; // relative to (x0, y0)
                            if (px >= rw || py >= rh) continue;
                            points[count] = glm::vec2(float(x0 + px), float(y0 + py));
                            index[count] = std::size_t(py) * std::size_t(rw) + std::size_t(px);
                            ++count;
                        }
                    tracePacket(view, m.packetWidth, points, count, true, hits);
                    for (int i = 0; i < count; ++i) result.hits[index[i]] = hits[i];
                }
        });
    });
    std::map<std::uint32_t, std::uint64_t> objects;
    for (const std::optional<PickHit>& h : result.hits)
        if (h) ++objects[h->objectId];
    for (const auto& [id, pixels] : objects) {
        result.objects.push_back(id);
        result.objectPixels.push_back(pixels);
    }
    return result;
}

int Picker::width() const { return impl_->options.width; }
int Picker::height() const { return impl_->options.height; }
int Picker::packetWidth() const { return impl_->packetWidth; }

void Picker::setPacketWidth(int width)
{
    if (!impl_->device.supportsPacketWidth(width))
        throw Error("picker: packet width " + std::to_string(width) +
                    " is not supported here (1, or 4, 8 or 16 where Embree has ray packets; its native width is " +
                    std::to_string(impl_->device.nativePacketWidth()) + ")");
    impl_->packetWidth = width;
}

std::size_t Picker::lastRebuildCount() const { return impl_->lastRebuilt; }

std::optional<PickHit> pickPixel(const Scene& scene, const PickOptions& options, float x, float y)
{
    return Picker(scene, options).pick(x, y);
}

} // namespace phongrast

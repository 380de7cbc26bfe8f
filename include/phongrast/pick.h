// phongrast — what is under a pixel: picking with Embree 3.
//
// Embree is used only to answer "which triangle does this pixel show", never
// to draw. The camera is the renderer's own (makeFrameContext: the scene's
// camera, or the quick-look camera when it has none), so a pick and a
// rendered id buffer agree.
//
// Conventions:
// - Pick coordinates are image pixels of a width x height image, y counted
//   from the top row, in the same units as the id buffer's (x, y): a pick at
//   (x, y) shoots through the image point (x + 1/2, y + 1/2), so an integer
//   (px, py) samples pixel (px, py) at its centre, exactly where the
//   rasterizer samples it. Fractional coordinates are accepted and move the
//   ray continuously: (2.25, 3) samples a quarter pixel right of pixel (2, 3)'s
//   centre. Valid coordinates lie in [-1/2, width - 1/2) x [-1/2, height - 1/2),
//   i.e. inside the image; others (and NaN) are an Error.
// - Only surfaces between the near and far planes are hit, as the
//   rasterizer clips at those planes. Both faces of a triangle are hit (the
//   renderer's default is no culling).
// - Ids: objectId is the mesh index in the scene, triangleId the triangle's
//   index within its mesh (the id buffers store both + 1; 0 = background).
// - A rectangle is half-open in pixels: [x0, x1) x [y0, y1), non-empty and
//   inside the image.
// - An empty scene (or one whose meshes have no triangles) is valid: every
//   pick returns nothing.
//
// Thread safety: pick, pickMany and pickRect may run concurrently with each
// other; update must not run concurrently with anything.
#pragma once

#include "phongrast/export.h"
#include "phongrast/prepared_scene.h"
#include "phongrast/scene.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

namespace phongrast {

struct PickOptions {
    int width = 1920;  // image the pick coordinates refer to (the camera's aspect)
    int height = 1080;
    int threads = 0;   // for pickMany and pickRect; 0: every CPU this process may use
};

struct PickHit {
    std::uint32_t objectId = 0;   // mesh index in the scene
    std::uint32_t triangleId = 0; // triangle index within the mesh
    // Weights of the triangle's corners 0, 1, 2 (in the order of its index
    // triple); they sum to 1 and interpolate object-space attributes.
    glm::vec3 barycentric{0.0f};
    glm::vec3 worldPosition{0.0f};
    glm::vec3 eyePosition{0.0f};  // eye space: the camera at the origin looking down -Z
    // Interpolated vertex normal (the mesh's own, or the averaged ones the
    // renderer computes when it has none), unit length, in world and eye space.
    glm::vec3 worldNormal{0.0f};
    glm::vec3 eyeNormal{0.0f};
    float distance = 0.0f;        // |eyePosition|: from the eye to the hit (world units for a look-at camera)
    float depth = 0.0f;           // eye-space depth -eyePosition.z (in [near, far] for a perspective camera)
};

struct RectPick {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;       // [x0, x1) x [y0, y1)
    std::vector<std::optional<PickHit>> hits; // row-major, (x1 - x0) * (y1 - y0)
    std::vector<std::uint32_t> objects;       // ids of the meshes seen in the rectangle, ascending
    std::vector<std::uint64_t> objectPixels;  // pixels showing each of those objects, same order
};

// An Embree scene mirroring a phongrast Scene. Each mesh is one Embree
// triangle geometry in its own object-space BVH, placed in the world by an
// instance carrying the mesh's model matrix (see src/pick/pick_scene.h for
// why). The Picker copies what it needs, so the Scene may change or go away
// after construction and update.
class PHONGRAST_API Picker {
public:
    Picker(const Scene& scene, const PickOptions& options);
    // A prepared scene's meshes keep their BVHs across updates for as long as
    // their geometry revision stays (PreparedScene::geometryRevision).
    Picker(const PreparedScene& scene, const PickOptions& options);
    ~Picker();
    Picker(Picker&&) noexcept;
    Picker& operator=(Picker&&) noexcept;
    Picker(const Picker&) = delete;
    Picker& operator=(const Picker&) = delete;

    // Follows changes of the scene: the camera is resolved again, a mesh whose
    // positions, normals, triangles or crease angle changed gets a new BVH, a
    // mesh whose model matrix alone changed only moves its instance, and
    // meshes may be added or removed. Unchanged meshes cost one comparison of
    // their arrays. Throws Error for a malformed scene (the Picker then keeps
    // its previous state).
    void update(const Scene& scene);
    void update(const PreparedScene& scene);

    // What the pixel at (x, y) shows, or nothing.
    std::optional<PickHit> pick(float x, float y) const;
    // Many picks, in ray packets across threads; results in the order given.
    std::vector<std::optional<PickHit>> pickMany(std::span<const glm::vec2> points) const;
    // The same into out (out.size() == points.size()), for callers that reuse
    // one buffer: a fresh vector of a million results costs its page faults.
    void pickMany(std::span<const glm::vec2> points, std::span<std::optional<PickHit>> out) const;
    // Every pixel centre of [x0, x1) x [y0, y1), and the objects seen there.
    RectPick pickRect(int x0, int y0, int x1, int y1) const;

    int width() const;
    int height() const;
    // Rays per Embree packet call: 16, 8 or 4 (the widest this CPU runs
    // natively), or 1 when no packet size is supported.
    int packetWidth() const;
    // Forces a packet width (1, 4, 8 or 16) for tests and benchmarks; a width
    // Embree does not support here is an Error.
    void setPacketWidth(int width);

    // How many mesh BVHs the last construction or update built (for tests).
    std::size_t lastRebuildCount() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// Convenience: one Picker for a single batch of picks.
PHONGRAST_API std::optional<PickHit> pickPixel(const Scene& scene, const PickOptions& options, float x, float y);

} // namespace phongrast

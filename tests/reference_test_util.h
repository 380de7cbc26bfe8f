// Shared helpers of the reference renderer's tests. Header-only with inline
// functions: every tests/*.cpp is compiled into the one phongrast_tests binary.
//
// Screen scenes: screenCamera() sits at the world origin looking down -Z with
// +Y up, so world space is eye space (the view matrix is the identity) and a
// test can place a vertex at chosen pixel coordinates with pixelToEye(). Pixel
// coordinates are continuous, y down from the top edge of the image: the
// centre of pixel (x, y) is (x + 1/2, y + 1/2). Vertices placed at multiples
// of 1/256 pixel land exactly on the fixed-point grid after snapping (the
// float error of the projection is far below half a subpixel).
#pragma once

#include "phongrast/render.h"
#include "phongrast/scene.h"

#include <glm/glm.hpp>

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace phongrast::test {

inline constexpr float kScreenFovy = 90.0f;

inline Camera screenCamera(float near = 0.5f, float far = 10.0f)
{
    Camera c;
    c.eye = glm::vec3(0.0f);
    c.target = glm::vec3(0.0f, 0.0f, -1.0f);
    c.up = glm::vec3(0.0f, 1.0f, 0.0f);
    c.fovyDegrees = kScreenFovy;
    c.near = near;
    c.far = far;
    return c;
}

// tan(fovy / 2) computed as glm::perspective computes it.
inline double screenTanHalfFovy() { return double(std::tan(glm::radians(kScreenFovy) / 2.0f)); }

// The eye-space point at distance `depth` in front of screenCamera that
// projects to continuous pixel coordinates `pixel` of a w x h image.
inline glm::vec3 pixelToEye(glm::dvec2 pixel, double depth, int w, int h)
{
    const double t = screenTanHalfFovy(), aspect = double(w) / double(h);
    const double xNdc = 2.0 * pixel.x / double(w) - 1.0, yNdc = 1.0 - 2.0 * pixel.y / double(h);
    return {float(xNdc * aspect * t * depth), float(yNdc * t * depth), float(-depth)};
}

// Direction (not normalised, z = -1) of the screenCamera ray through the
// centre of pixel (x, y).
inline glm::dvec3 pixelRay(int x, int y, int w, int h)
{
    const double t = screenTanHalfFovy(), aspect = double(w) / double(h);
    const double xNdc = 2.0 * (x + 0.5) / double(w) - 1.0, yNdc = 1.0 - 2.0 * (y + 0.5) / double(h);
    return {xNdc * aspect * t, yNdc * t, -1.0};
}

// Window depth of an eye-space point at distance d = -z_eye, for the [0, 1]
// depth projection: 0 at near, 1 at far.
inline double windowDepth(double d, double near, double far) { return far * (d - near) / ((far - near) * d); }

inline Material emissiveMaterial(const glm::vec3& ke)
{
    Material m;
    m.ke = ke;
    m.ka = m.kd = m.ks = glm::vec3(0.0f);
    m.n = 1.0f;
    return m;
}

// A mesh whose vertices sit at pixel coordinates at eye depth `depth`, facing
// the camera (normals +Z), emissive white: covered pixels are colour 1.
inline Mesh screenMesh(const std::vector<glm::dvec2>& pixels, const std::vector<glm::uvec3>& triangles, int w,
                       int h, double depth = 2.0)
{
    Mesh m;
    m.name = "screen";
    for (const glm::dvec2& p : pixels) m.positions.push_back(pixelToEye(p, depth, w, h));
    m.normals.assign(m.positions.size(), glm::vec3(0.0f, 0.0f, 1.0f));
    m.triangles = triangles;
    m.material = emissiveMaterial(glm::vec3(1.0f));
    m.shading = Shading::Flat;
    return m;
}

// A scene seen by screenCamera with no lights at all (Ia = 0).
inline Scene screenScene(std::vector<Mesh> meshes, float near = 0.5f, float far = 10.0f)
{
    Scene s;
    s.meshes = std::move(meshes);
    s.camera = screenCamera(near, far);
    s.lighting = Lighting{};
    return s;
}

inline RenderOptions smallOptions(int w, int h, std::optional<Shading> shading = std::nullopt, Cull cull = Cull::None)
{
    RenderOptions o;
    o.width = w;
    o.height = h;
    o.shading = shading;
    o.cull = cull;
    return o;
}

inline Framebuffer render(const Scene& scene, const RenderOptions& options, FrameStats* stats = nullptr)
{
    Framebuffer fb;
    renderReference(scene, options, fb, stats);
    return fb;
}

// 1 where a triangle was drawn, 0 on background.
inline std::vector<int> coverageMask(const Framebuffer& fb)
{
    std::vector<int> mask(fb.triangleId.size());
    for (std::size_t i = 0; i < mask.size(); ++i) mask[i] = fb.triangleId[i] != 0 ? 1 : 0;
    return mask;
}

// How many triangles of the scene's first mesh cover each pixel: every
// triangle is rendered alone and the coverage masks are summed, so the depth
// test cannot hide a double cover.
inline std::vector<int> coverageCounts(const Scene& scene, const RenderOptions& options)
{
    std::vector<int> counts(std::size_t(options.width) * std::size_t(options.height), 0);
    Scene one = scene;
    for (const glm::uvec3& t : scene.meshes.at(0).triangles) {
        one.meshes[0].triangles = {t};
        const Framebuffer fb = render(one, options);
        for (std::size_t i = 0; i < counts.size(); ++i) counts[i] += fb.triangleId[i] != 0 ? 1 : 0;
    }
    return counts;
}

// A picture of a per-pixel count for failure messages ('.' = 0, digits, '#' > 9).
inline std::string countMap(const std::vector<int>& counts, int w, int h)
{
    std::string s;
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            const int c = counts[std::size_t(y) * std::size_t(w) + std::size_t(x)];
            s += c == 0 ? '.' : (c > 9 ? '#' : char('0' + c));
        }
        s += '\n';
    }
    return s;
}

// Pixels where got and expected differ, listed as "(x,y) got g want e".
inline std::string differences(const std::vector<int>& got, const std::vector<int>& expected, int w,
                               std::size_t limit = 12)
{
    std::string s;
    std::size_t n = 0;
    for (std::size_t i = 0; i < got.size(); ++i)
        if (got[i] != expected[i]) {
            if (n++ < limit)
                s += "(" + std::to_string(i % std::size_t(w)) + "," + std::to_string(i / std::size_t(w)) +
                     ") got " + std::to_string(got[i]) + " want " + std::to_string(expected[i]) + "; ";
        }
    if (n > limit) s += "... " + std::to_string(n) + " in all";
    return s;
}

} // namespace phongrast::test

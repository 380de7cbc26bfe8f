// What the embedding interface saves, measured in turn within one run
// (frame_timing.h), 1920x1080, best ISA:
//
// Output/<case>/threads:N — the same frame three ways:
//   framebuffer   a plain Scene into a Framebuffer (float RGB, depth, two id
//                 planes, 24 bytes a pixel: the interface before render targets)
//   rgba8         the same plain Scene into an RGBA8 plane alone
//   prepared      a PreparedScene into an RGBA8 plane alone (no per-frame pass
//                 over the vertices)
// with the ratios framebuffer / rgba8 and framebuffer / prepared. "tiny" is
// one triangle of a few pixels: the fixed cost of a frame.
//
// Retained/sphere:1000000/threads:N — frames whose camera moves every frame
// (an orbit), drawn from a PreparedScene and from a plain Scene, against a
// PreparedScene whose camera stays: moving_over_fixed near 1 shows that a
// camera change costs no pass over the geometry.
//
//   build/phongrast_bench --benchmark_filter='Output/|Retained/' --benchmark_min_time=2
#include "bench/frame_timing.h"
#include "phongrast/load_scene.h"
#include "phongrast/prepared_scene.h"
#include "phongrast/renderer.h"
#include "scene/quick_look.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

using namespace phongrast;

namespace {

constexpr int kWidth = 1920, kHeight = 1080;
const char* const kWuson = "/usr/share/assimp/models/PLY/Wuson.ply";

// One triangle a few pixels across in the middle of the image, with its own
// camera and lights (so the frame has nothing to fit to).
Scene tinyTriangle()
{
    Scene s;
    Mesh m;
    m.name = "tiny";
    m.positions = {{0.0f, 0.0f, -2.0f}, {0.004f, 0.0f, -2.0f}, {0.0f, 0.004f, -2.0f}};
    m.normals.assign(3, glm::vec3(0.0f, 0.0f, 1.0f));
    m.triangles = {{0, 1, 2}};
    s.meshes.push_back(m);
    Camera c;
    c.eye = {0.0f, 0.0f, 0.0f};
    c.target = {0.0f, 0.0f, -1.0f};
    s.camera = c;
    Lighting l;
    l.ambient = glm::vec3(0.2f);
    l.points.push_back({{1.0f, 1.0f, 0.0f}, glm::vec3(1.0f), 1.0f, 0.0f, 0.0f, Space::Eye});
    s.lighting = l;
    return s;
}

RenderOptions options(int threads)
{
    RenderOptions o;
    o.width = kWidth;
    o.height = kHeight;
    o.shading = Shading::Phong;
    o.threads = threads;
    return o;
}

void output(benchmark::State& state, const std::string& sceneName, int threads)
{
    const Scene scene = sceneName == "tiny" ? tinyTriangle() : loadScene(sceneName, kWidth, kHeight);
    const PreparedScene prepared(scene);
    Renderer renderer(options(threads));
    Framebuffer fb;
    ImagePlane<std::uint32_t> pixels(std::size_t(kWidth) * kHeight); // 64-byte aligned, as a texture would be
    const RenderTarget rgba8 = colorTarget(pixels.data(), kWidth, kHeight);
    const std::vector<double> m = bench::alternateFrames(state, {[&] { renderer.render(scene, fb); },
                                                                 [&] { renderer.render(scene, rgba8); },
                                                                 [&] { renderer.render(prepared, rgba8); }});
    state.counters["framebuffer_ms"] = 1e3 * m[0];
    state.counters["rgba8_ms"] = 1e3 * m[1];
    state.counters["prepared_ms"] = 1e3 * m[2];
    state.counters["fb_over_rgba8"] = m[0] / m[1];
    state.counters["fb_over_prepared"] = m[0] / m[2];
    state.counters["threads"] = double(renderer.threads());
    state.SetLabel(isaName(renderer.isa()));
}

// camera turned by `degrees` about the vertical through its target.
Camera orbit(const Camera& camera, float degrees)
{
    Camera c = camera;
    const glm::vec3 offset = camera.eye - camera.target;
    const float a = glm::radians(degrees);
    c.eye = camera.target + glm::vec3(offset.x * std::cos(a) + offset.z * std::sin(a), offset.y,
                                      offset.z * std::cos(a) - offset.x * std::sin(a));
    return c;
}

void retained(benchmark::State& state, const std::string& sceneName, int threads)
{
    Scene scene = loadScene(sceneName, kWidth, kHeight);
    // The quick-look camera made explicit, aimed at the bounding sphere's
    // centre, which the orbit turns about.
    const glm::vec4 sphere = boundingSphere(scene);
    Camera camera = quickLookCamera(sphere);
    camera.target = glm::vec3(sphere);
    scene.camera = camera;
    PreparedScene fixed(scene), moving(scene);
    Renderer renderer(options(threads));
    ImagePlane<std::uint32_t> pixels(std::size_t(kWidth) * kHeight); // 64-byte aligned, as a texture would be
    const RenderTarget rgba8 = colorTarget(pixels.data(), kWidth, kHeight);
    float degrees = 0.0f;
    const std::vector<double> m = bench::alternateFrames(state, {[&] { renderer.render(fixed, rgba8); },
                                                                 [&] {
                                                                     degrees += 1.0f;
                                                                     moving.setCamera(orbit(camera, degrees));
                                                                     renderer.render(moving, rgba8);
                                                                 },
                                                                 [&] {
                                                                     degrees += 1.0f;
                                                                     scene.camera = orbit(camera, degrees);
                                                                     renderer.render(scene, rgba8);
                                                                 }});
    state.counters["fixed_ms"] = 1e3 * m[0];
    state.counters["moving_ms"] = 1e3 * m[1];
    state.counters["plain_moving_ms"] = 1e3 * m[2];
    state.counters["moving_over_fixed"] = m[1] / m[0];
    state.counters["plain_over_prepared"] = m[2] / m[1];
    state.counters["threads"] = double(renderer.threads());
    state.SetLabel(isaName(renderer.isa()));
}

int registerOutput()
{
    std::vector<std::string> cases = {"tiny", "sphere:1000000", "sphere:10000", "quads:16"};
    if (std::filesystem::exists(kWuson)) cases.push_back(kWuson);
    for (const std::string& c : cases)
        for (int t : {1, 2}) {
            const std::string label = c == kWuson ? "Wuson.ply" : c;
            const std::string name = "Output/" + label + "/threads:" + std::to_string(t);
            benchmark::RegisterBenchmark(name.c_str(), output, c, t)->Unit(benchmark::kMillisecond)->UseManualTime();
        }
    for (int t : {1, 2}) {
        const std::string name = "Retained/sphere:1000000/threads:" + std::to_string(t);
        benchmark::RegisterBenchmark(name.c_str(), retained, std::string("sphere:1000000"), t)
            ->Unit(benchmark::kMillisecond)
            ->UseManualTime();
    }
    return 0;
}

const int registered = registerOutput();

} // namespace

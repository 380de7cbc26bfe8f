// Whole frames of BENCH_SCENES.md's benchmark set through the tiled Renderer:
// scene x shading x thread count (1, 2 and nproc), 1920x1080, best ISA (or
// PHONGRAST_BENCH_ISA=scalar|sse4|avx2|avx512). Counters: triangles/s and
// shaded pixels/s; compare thread counts within one run (the machine is shared
// and noisy, so ratios mean more than absolute times).
//
//   build/phongrast_bench --benchmark_filter=Frame/ --benchmark_min_time=0.5
//
// FirstFrame/ times a new Renderer's first frame instead.
#include "phongrast/renderer.h"
#include "scene/load_scene.h"
#include "scene/procedural.h"

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <string>

using namespace phongrast;

namespace {

constexpr int kWidth = 1920, kHeight = 1080;
const char* const kWuson = "/usr/share/assimp/models/PLY/Wuson.ply";

const Scene& benchScene(const std::string& name)
{
    static std::map<std::string, std::unique_ptr<Scene>> cache;
    auto& slot = cache[name];
    if (!slot) slot = std::make_unique<Scene>(loadScene(name, kWidth, kHeight));
    return *slot;
}

Isa benchIsa()
{
    const char* env = std::getenv("PHONGRAST_BENCH_ISA");
    if (env) {
        if (auto isa = parseIsa(env)) return *isa;
    }
    return Isa::Auto;
}

// tile: square tile side, 0 = the default.
void frame(benchmark::State& state, const std::string& sceneName, Shading shading, int threads, int tile)
{
    const Scene& scene = benchScene(sceneName);
    RenderOptions o;
    o.width = kWidth;
    o.height = kHeight;
    o.shading = shading;
    o.threads = threads;
    o.isa = benchIsa();
    if (tile > 0) o.tileWidth = o.tileHeight = tile;
    Renderer renderer(o);
    Framebuffer fb;
    FrameStats stats;
    renderer.render(scene, fb, &stats); // warm-up: buffers, normals, arena
    for (auto _ : state) {
        renderer.render(scene, fb, &stats);
        benchmark::DoNotOptimize(fb.color.data());
    }
    state.counters["triangles/s"] = benchmark::Counter(double(stats.trianglesIn), benchmark::Counter::kIsIterationInvariantRate);
    state.counters["pixels/s"] = benchmark::Counter(double(stats.pixelsShaded), benchmark::Counter::kIsIterationInvariantRate);
    state.counters["threads"] = double(renderer.threads());
    // Where the time goes (last frame): front end (vertex stage, set-up,
    // binning) and back end (tiles), and the work done.
    state.counters["setup_ms"] = stats.msSetup;
    state.counters["raster_ms"] = stats.msRaster;
    state.counters["binned"] = double(stats.trianglesBinned);
    state.SetLabel(stats.isa);
}

// A new Renderer's first frame (what a one-shot render pays): its storage is
// allocated and first touched, the arena started, normals derived.
void firstFrame(benchmark::State& state, const std::string& sceneName, int threads)
{
    const Scene& scene = benchScene(sceneName);
    RenderOptions o;
    o.width = kWidth;
    o.height = kHeight;
    o.shading = Shading::Phong;
    o.threads = threads;
    o.isa = benchIsa();
    for (auto _ : state) {
        Renderer renderer(o);
        Framebuffer fb;
        renderer.render(scene, fb);
        benchmark::DoNotOptimize(fb.color.data());
    }
}

const char* shadingName(Shading s) { return s == Shading::Flat ? "flat" : s == Shading::Gouraud ? "gouraud" : "phong"; }

int registerFrames()
{
    std::vector<std::string> scenes = {"sphere:1000000", "sphere:10000", "quads:16"};
    if (std::filesystem::exists(kWuson)) scenes.push_back(kWuson);
    const int cpus = availableCpus();
    std::vector<int> threadCounts = {1, 2};
    if (cpus > 2) threadCounts.push_back(cpus);
    for (const std::string& scene : scenes)
        for (Shading s : {Shading::Flat, Shading::Gouraud, Shading::Phong})
            for (int t : threadCounts) {
                const std::string label = scene == kWuson ? "Wuson.ply" : scene;
                const std::string name = "Frame/" + label + "/" + shadingName(s) + "/threads:" + std::to_string(t);
                benchmark::RegisterBenchmark(name.c_str(), frame, scene, s, t, 0)->Unit(benchmark::kMillisecond)->UseRealTime();
            }
    // Tile size: FrameTile/<scene>/phong/tile:N at 1 and 2 threads.
    for (const std::string scene : {"sphere:1000000", "quads:16"})
        for (int tile : {32, 64, 128})
            for (int t : {1, 2}) {
                const std::string name = "FrameTile/" + scene + "/phong/tile:" + std::to_string(tile) + "/threads:" + std::to_string(t);
                benchmark::RegisterBenchmark(name.c_str(), frame, scene, Shading::Phong, t, tile)
                    ->Unit(benchmark::kMillisecond)
                    ->UseRealTime();
            }
    for (const std::string scene : {"sphere:1000000", "quads:16"})
        for (int t : {1, 2}) {
            const std::string name = "FirstFrame/" + scene + "/phong/threads:" + std::to_string(t);
            benchmark::RegisterBenchmark(name.c_str(), firstFrame, scene, t)->Unit(benchmark::kMillisecond)->UseRealTime();
        }
    return 0;
}

const int registered = registerFrames();

} // namespace

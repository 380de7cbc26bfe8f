// The per-ISA kernels on BENCH_SCENES.md's benchmark set, one thread,
// 1920x1080: ISA x shading x scene, forward path (rasterizeAndShade) and
// deferred path (rasterizeVisibility then shadeTile), through the
// single-tile driver (frame/single_tile_driver.h) on 128x128 tiles with the
// triangles binned by their boxes. Timed per iteration: clearing the tiles,
// the kernels and writing the tiles out; the vertex stage and triangle set-up
// run once before timing (they are benchmarked apart: KernelVertices/). The
// scalar reference (renderReference, a whole frame) gives the ratios:
// Reference/<scene>/<shading>.
//
//   build/phongrast_bench --benchmark_filter='Kernel|Reference' --benchmark_min_time=0.05
#include "frame/frame_context.h"
#include "frame/single_tile_driver.h"
#include "phongrast/load_scene.h"

#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>
#include <memory>
#include <string>

using namespace phongrast;

namespace {

constexpr int kWidth = 1920, kHeight = 1080, kTile = 128;
const char* const kWuson = "/usr/share/assimp/models/PLY/Wuson.ply";

const Scene& kernelScene(const std::string& name)
{
    static std::map<std::string, std::unique_ptr<Scene>> cache;
    auto& slot = cache[name];
    if (!slot) slot = std::make_unique<Scene>(loadScene(name, kWidth, kHeight));
    return *slot;
}

RenderOptions benchOptions(Shading shading)
{
    RenderOptions o;
    o.width = kWidth;
    o.height = kHeight;
    o.shading = shading;
    o.threads = 1;
    return o;
}

const char* shadingName(Shading s) { return s == Shading::Flat ? "flat" : s == Shading::Gouraud ? "gouraud" : "phong"; }

void kernels(benchmark::State& state, const std::string& sceneName, Shading shading, Isa isa, KernelPath path)
{
    if (!isaSupported(isa)) {
        state.SkipWithError((std::string(isaName(isa)) + " not supported by this CPU").c_str());
        return;
    }
    const KernelTable& table = kernelTable(isa);
    SingleTileFrame frame;
    prepareSingleTile(kernelScene(sceneName), benchOptions(shading), table, frame, kTile, kTile);
    Framebuffer fb;
    TileCounters c = drawSingleTile(frame, table, path, fb); // warm-up
    for (auto _ : state) {
        c = drawSingleTile(frame, table, path, fb);
        benchmark::DoNotOptimize(fb.color.data());
    }
    state.counters["triangles/s"] = benchmark::Counter(double(frame.triangles.size()), benchmark::Counter::kIsIterationInvariantRate);
    state.counters["pixels/s"] = benchmark::Counter(double(c.pixelsShaded), benchmark::Counter::kIsIterationInvariantRate);
    state.SetLabel(table.name);
}

void vertices(benchmark::State& state, const std::string& sceneName, Shading shading, Isa isa)
{
    if (!isaSupported(isa)) {
        state.SkipWithError((std::string(isaName(isa)) + " not supported by this CPU").c_str());
        return;
    }
    const KernelTable& table = kernelTable(isa);
    FrameContext frame;
    makeFrameContext(kernelScene(sceneName), benchOptions(shading), frame);
    const MeshFrame& mesh = frame.meshes[0];
    std::vector<ClipVertex> out(mesh.mesh->positions.size());
    std::vector<ScreenVertex> screen(out.size());
    std::vector<std::uint8_t> outcodes(out.size());
    for (auto _ : state) {
        table.transformVertices(frame, mesh, 0, out.size(), out.data(), screen.data(), outcodes.data());
        benchmark::DoNotOptimize(out.data());
    }
    state.counters["vertices/s"] = benchmark::Counter(double(out.size()), benchmark::Counter::kIsIterationInvariantRate);
    state.SetLabel(table.name);
}

void reference(benchmark::State& state, const std::string& sceneName, Shading shading)
{
    const Scene& scene = kernelScene(sceneName);
    Framebuffer fb;
    FrameStats stats;
    for (auto _ : state) {
        renderReference(scene, benchOptions(shading), fb, &stats);
        benchmark::DoNotOptimize(fb.color.data());
    }
    state.counters["triangles/s"] = benchmark::Counter(double(stats.trianglesRasterized), benchmark::Counter::kIsIterationInvariantRate);
    state.counters["pixels/s"] = benchmark::Counter(double(stats.pixelsShaded), benchmark::Counter::kIsIterationInvariantRate);
    state.SetLabel("reference");
}

int registerKernels()
{
    std::vector<std::string> scenes = {"sphere:1000000", "sphere:10000", "quads:16"};
    if (std::filesystem::exists(kWuson)) scenes.push_back(kWuson);
    for (const std::string& scene : scenes) {
        const std::string label = scene == kWuson ? "Wuson.ply" : scene;
        for (Shading s : {Shading::Flat, Shading::Gouraud, Shading::Phong}) {
            benchmark::RegisterBenchmark(("Reference/" + label + "/" + shadingName(s)).c_str(), reference, scene, s)
                ->Unit(benchmark::kMillisecond)
                ->UseRealTime();
            for (Isa isa : {Isa::Scalar, Isa::Sse4, Isa::Avx2, Isa::Avx512})
                for (KernelPath path : {KernelPath::Forward, KernelPath::Deferred}) {
                    const std::string name = "Kernel/" + label + "/" + shadingName(s) + "/" + isaName(isa) + "/" +
                                             (path == KernelPath::Forward ? "forward" : "deferred");
                    benchmark::RegisterBenchmark(name.c_str(), kernels, scene, s, isa, path)
                        ->Unit(benchmark::kMillisecond)
                        ->UseRealTime();
                }
        }
    }
    for (Shading s : {Shading::Phong, Shading::Gouraud})
        for (Isa isa : {Isa::Scalar, Isa::Sse4, Isa::Avx2, Isa::Avx512})
            benchmark::RegisterBenchmark(
                ("KernelVertices/sphere:1000000/" + std::string(shadingName(s)) + "/" + isaName(isa)).c_str(), vertices,
                std::string("sphere:1000000"), s, isa)
                ->Unit(benchmark::kMillisecond)
                ->UseRealTime();
    return 0;
}

const int registered = registerKernels();

} // namespace

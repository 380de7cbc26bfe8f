// Whole frames of BENCH_SCENES.md's benchmark set through the tiled Renderer:
// scene x shading x thread count (1, 2 and nproc), 1920x1080, best ISA (or
// PHONGRAST_BENCH_ISA=scalar|sse4|avx2|avx512). Counters: triangles/s and
// shaded pixels/s; compare thread counts within one run (the machine is shared
// and noisy, so ratios mean more than absolute times).
//
// Frame/ is what an embedding program draws on every frame: a PreparedScene
// into an RGBA8 plane of its own memory (display-ready pixels, nothing else).
// FrameFloat/ is the frame of the earlier interface: a plain Scene (validated
// whole every frame) into a Framebuffer (float colour, depth, two id planes).
// bench_output.cpp compares the two directly.
//
//   build/phongrast_bench --benchmark_filter=Frame/ --benchmark_min_time=0.5
//
// Scaling/ gives the scaling ratio itself: it alternates runs of four frames
// at N threads and at one thread, so that both see the same phases of a
// drifting machine, and reports the N-thread frame's time and `speedup`, the
// median one-thread frame's time over the median N-thread frame's. A
// two-thread frame needs both vCPUs of a shared VM free, a one-thread frame
// one, so the ratio still varies between runs there: repeat it. The manual
// time counts only the N-thread frames, so a run takes ~(1 + N) times the
// min_time it is given, 4 frames per count at least.
//
//   build/phongrast_bench --benchmark_filter=Scaling/ --benchmark_min_time=2 --benchmark_repetitions=3
//
// PhongCost/ alternates Phong and Gouraud frames the same way and reports
// their ratio and difference (Machine/, bench_machine.cpp, gives the FMA
// peak to hold the difference against).
//
//   build/phongrast_bench --benchmark_filter='PhongCost/|Machine/' --benchmark_min_time=2
//
// FirstFrame/ times a new Renderer's first frame instead. FrameColours/ is
// Frame/ of sphere:1000000 with a colour per vertex (kd = ka per vertex).
// Meshes/ is Frame/ of a scene of many small meshes (bench/many_meshes.h).
#include "bench/frame_timing.h"
#include "bench/many_meshes.h"
#include "phongrast/load_scene.h"
#include "phongrast/procedural.h"
#include "phongrast/renderer.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

using namespace phongrast;

namespace {

constexpr int kWidth = 1920, kHeight = 1080;
const char* const kWuson = "/usr/share/assimp/models/PLY/Wuson.ply";

// A scene's part of a benchmark name: the Wuson mesh by its file name, not its path.
std::string sceneLabel(const std::string& scene) { return scene == kWuson ? "Wuson.ply" : scene; }

// A scene name with the suffix "+colours" is that scene with a colour per
// vertex (Mesh::colors: kd = ka per vertex), a smooth pattern over position.
constexpr const char* kColoursSuffix = "+colours";

const Scene& benchScene(const std::string& name)
{
    static std::map<std::string, std::unique_ptr<Scene>> cache;
    auto& slot = cache[name];
    if (slot) return *slot;
    const std::string suffix = kColoursSuffix;
    const bool colours = name.size() > suffix.size() && name.ends_with(suffix);
    const std::string octahedra = "octahedra:";
    if (name.starts_with(octahedra)) {
        slot = std::make_unique<Scene>(bench::manyOctahedra(std::stoi(name.substr(octahedra.size()))));
        return *slot;
    }
    slot = std::make_unique<Scene>(loadScene(colours ? name.substr(0, name.size() - suffix.size()) : name, kWidth, kHeight));
    if (colours)
        for (Mesh& m : slot->meshes) {
            m.colors.resize(m.positions.size());
            for (std::size_t i = 0; i < m.colors.size(); ++i) {
                const glm::vec3 p = m.positions[i];
                m.colors[i] = glm::vec3(0.5f) + 0.4f * glm::sin(glm::vec3(3.0f * p.x, 4.0f * p.y + 1.0f, 5.0f * p.z + 2.0f));
            }
        }
    return *slot;
}

const PreparedScene& preparedScene(const std::string& name)
{
    static std::map<std::string, std::unique_ptr<PreparedScene>> cache;
    auto& slot = cache[name];
    if (!slot) slot = std::make_unique<PreparedScene>(benchScene(name));
    return *slot;
}

// An RGBA8 plane of the benchmark's size, the embedder's own memory (64-byte
// aligned, as a texture's or a window's pixels would be).
struct Rgba8Frame {
    ImagePlane<std::uint32_t> pixels = ImagePlane<std::uint32_t>(std::size_t(kWidth) * kHeight);
    RenderTarget target = colorTarget(pixels.data(), kWidth, kHeight);
};

Isa benchIsa()
{
    const char* env = std::getenv("PHONGRAST_BENCH_ISA");
    if (env) {
        if (auto isa = parseIsa(env)) return *isa;
    }
    return Isa::Auto;
}

RenderOptions benchOptions(Shading shading, int threads)
{
    RenderOptions o;
    o.width = kWidth;
    o.height = kHeight;
    o.shading = shading;
    o.threads = threads;
    o.isa = benchIsa();
    return o;
}

// The counters and label every frame benchmark reports: rates per reported
// (per-frame) time, the thread count, the ISA.
void reportFrame(benchmark::State& state, const FrameStats& stats, int threads)
{
    state.counters["triangles/s"] = benchmark::Counter(double(stats.trianglesIn), benchmark::Counter::kIsIterationInvariantRate);
    state.counters["pixels/s"] = benchmark::Counter(double(stats.pixelsShaded), benchmark::Counter::kIsIterationInvariantRate);
    state.counters["threads"] = double(threads);
    state.SetLabel(stats.isa);
}

// tile: square tile side, 0 = the default. display: Frame/ (a PreparedScene
// into RGBA8), else FrameFloat/ (a plain Scene into a Framebuffer).
void frame(benchmark::State& state, const std::string& sceneName, Shading shading, int threads, int tile, bool display)
{
    RenderOptions o = benchOptions(shading, threads);
    if (tile > 0) o.tileWidth = o.tileHeight = tile;
    Renderer renderer(o);
    Rgba8Frame rgba;
    Framebuffer fb;
    FrameStats stats;
    const auto draw = [&] {
        if (display) renderer.render(preparedScene(sceneName), rgba.target, &stats);
        else renderer.render(benchScene(sceneName), fb, &stats);
    };
    draw(); // warm-up: buffers, normals, arena
    for (auto _ : state) {
        draw();
        benchmark::ClobberMemory();
    }
    reportFrame(state, stats, renderer.threads());
    // Where the time goes (last frame): front end (vertex stage, set-up,
    // binning) and back end (tiles), and the work done.
    state.counters["setup_ms"] = stats.msSetup;
    state.counters["raster_ms"] = stats.msRaster;
    state.counters["binned"] = double(stats.trianglesBinned);
}

// The median frame times of two Renderers drawing one scene in alternating
// runs of frames (frame_timing.h; manual time: the first's, per frame;
// `stats` from the first's frames).
struct Medians {
    double first, second; // seconds
};
Medians alternate(benchmark::State& state, const PreparedScene& scene, Renderer& first, Renderer& second,
                  FrameStats& stats)
{
    Rgba8Frame rgba;
    FrameStats ignored;
    const std::vector<double> m = bench::alternateFrames(
        state, {[&] { first.render(scene, rgba.target, &stats); }, [&] { second.render(scene, rgba.target, &ignored); }});
    return {m[0], m[1]};
}

// Frames at `threads` and at one thread in turn.
void scaling(benchmark::State& state, const std::string& sceneName, Shading shading, int threads)
{
    const PreparedScene& scene = preparedScene(sceneName);
    Renderer many(benchOptions(shading, threads)), one(benchOptions(shading, 1));
    FrameStats stats;
    const Medians m = alternate(state, scene, many, one, stats);
    reportFrame(state, stats, many.threads());
    state.counters["speedup"] = m.first > 0.0 ? m.second / m.first : 0.0;
    state.counters["ms_1thread"] = 1e3 * m.second; // the median one-thread frame
}

// Phong and Gouraud frames in turn: what the per-pixel lighting adds to a
// frame (`phong_over_gouraud`, `extra_ms`), the same on quads:1 and quads:16
// when overdraw costs no lighting.
void phongCost(benchmark::State& state, const std::string& sceneName, int threads)
{
    const PreparedScene& scene = preparedScene(sceneName);
    Renderer phong(benchOptions(Shading::Phong, threads)), gouraud(benchOptions(Shading::Gouraud, threads));
    FrameStats stats;
    const Medians m = alternate(state, scene, phong, gouraud, stats);
    reportFrame(state, stats, phong.threads());
    state.counters["phong_over_gouraud"] = m.second > 0.0 ? m.first / m.second : 0.0;
    state.counters["extra_ms"] = 1e3 * (m.first - m.second);
    state.counters["ms_gouraud"] = 1e3 * m.second;
}

// A new Renderer's first frame (what a one-shot render pays): its storage is
// allocated and first touched, the arena started, normals derived.
void firstFrame(benchmark::State& state, const std::string& sceneName, int threads)
{
    const Scene& scene = benchScene(sceneName);
    const RenderOptions o = benchOptions(Shading::Phong, threads);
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
    for (const bool display : {true, false})
        for (const std::string& scene : scenes)
            for (Shading s : {Shading::Flat, Shading::Gouraud, Shading::Phong})
                for (int t : threadCounts) {
                    const std::string label = sceneLabel(scene);
                    const std::string name = std::string(display ? "Frame/" : "FrameFloat/") + label + "/" +
                                             shadingName(s) + "/threads:" + std::to_string(t);
                    benchmark::RegisterBenchmark(name.c_str(), frame, scene, s, t, 0, display)
                        ->Unit(benchmark::kMillisecond)
                        ->UseRealTime();
                }
    // What vertex colours cost: FrameColours/<scene>/<shading>/threads:N, the
    // Frame/ benchmark of the same scene with a colour per vertex.
    for (Shading s : {Shading::Flat, Shading::Gouraud, Shading::Phong})
        for (int t : threadCounts) {
            const std::string name = std::string("FrameColours/sphere:1000000/") + shadingName(s) + "/threads:" +
                                     std::to_string(t);
            benchmark::RegisterBenchmark(name.c_str(), frame, std::string("sphere:1000000") + kColoursSuffix, s, t, 0,
                                         true)
                ->Unit(benchmark::kMillisecond)
                ->UseRealTime();
        }
    // Many small meshes: Meshes/octahedra:N/<shading>/threads:T, Frame/'s
    // frame of N meshes of 8 triangles (bench/many_meshes.h).
    for (const std::string scene : {"octahedra:10000", "octahedra:100000"})
        for (Shading s : {Shading::Flat, Shading::Phong})
            for (int t : threadCounts) {
                const std::string name = "Meshes/" + scene + "/" + shadingName(s) + "/threads:" + std::to_string(t);
                benchmark::RegisterBenchmark(name.c_str(), frame, scene, s, t, 0, true)
                    ->Unit(benchmark::kMillisecond)
                    ->UseRealTime();
            }
    // The scaling ratio: Scaling/<scene>/<shading>/threads:N, N = 2 and
    // nproc, after N = 1, the control (two one-thread Renderers in turn: its
    // speedup, ideally 1, shows the method's own noise).
    for (const std::string& scene : scenes)
        for (Shading s : {Shading::Flat, Shading::Gouraud, Shading::Phong})
            for (int t : threadCounts) {
                const std::string label = sceneLabel(scene);
                const std::string name = "Scaling/" + label + "/" + shadingName(s) + "/threads:" + std::to_string(t);
                benchmark::RegisterBenchmark(name.c_str(), scaling, scene, s, t)->Unit(benchmark::kMillisecond)->UseManualTime();
            }
    // PhongCost/<scene>/threads:N: Phong against Gouraud, one layer and 16.
    for (const std::string scene : {"quads:1", "quads:16"})
        for (int t : {1, 2}) {
            const std::string name = "PhongCost/" + scene + "/threads:" + std::to_string(t);
            benchmark::RegisterBenchmark(name.c_str(), phongCost, scene, t)->Unit(benchmark::kMillisecond)->UseManualTime();
        }
    // Tile size: FrameTile/<scene>/<shading>/tile:N, Frame/ with square tiles
    // of side N (auto: the Renderer's choice, as in Frame/), at 1 and 2 threads.
    for (const std::string& scene : scenes)
        for (Shading s : {Shading::Flat, Shading::Gouraud, Shading::Phong})
            for (int tile : {0, 32, 64, 128})
                for (int t : {1, 2}) {
                    const std::string label = sceneLabel(scene);
                    const std::string side = tile ? std::to_string(tile) : std::string("auto");
                    const std::string name = "FrameTile/" + label + "/" + shadingName(s) + "/tile:" + side +
                                             "/threads:" + std::to_string(t);
                    benchmark::RegisterBenchmark(name.c_str(), frame, scene, s, t, tile, true)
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

// Picking throughput: picks per second (items_per_second), one at a time, in
// Embree ray packets of 1/4/8/16 across oneTBB threads, and every pixel of a
// rectangle; plus what an update costs when only a transform moved.
//
// Scenes: sphere:10000 and sphere:1000000 with the quick-look camera at
// 1920x1080 (BENCH_SCENES.md). The Picker (and so the BVH) is built once per
// scene and thread count, outside the timed loops. Pick points are fixed
// pseudo-random pixels inside the sphere's screen square (most hit, the
// corners miss), the same for every run.
#include "phongrast/error.h"
#include "phongrast/pick.h"
#include "phongrast/procedural.h"

#include <benchmark/benchmark.h>
#include <glm/gtc/matrix_transform.hpp>

#include <map>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace phongrast {
namespace {

constexpr int kW = 1920, kH = 1080;
// The unit sphere under the quick-look camera spans the image height; its
// screen square is centred.
constexpr int kSquare = kH;

struct Fixture {
    Scene scene;
    std::unique_ptr<Picker> picker;
};

Fixture& fixture(const std::string& name, int threads)
{
    static std::map<std::pair<std::string, int>, Fixture> cache;
    Fixture& f = cache[{name, threads}];
    if (!f.picker) {
        f.scene = *makeProceduralScene(name, kW, kH);
        PickOptions o;
        o.width = kW;
        o.height = kH;
        o.threads = threads;
        f.picker = std::make_unique<Picker>(f.scene, o);
    }
    return f;
}

// Sets the packet width for one benchmark; false (and the benchmark skipped)
// where Embree has no ray packets. A width above the CPU's native one runs
// split by Embree: slower, and measured as such.
bool usePacketWidth(benchmark::State& state, Picker& picker, int width)
{
    try {
        picker.setPacketWidth(width);
        return true;
    } catch (const Error& e) {
        state.SkipWithError(e.what());
        return false;
    }
}

const std::vector<glm::vec2>& points()
{
    static const std::vector<glm::vec2> p = [] {
        std::mt19937 rng(12345);
        std::uniform_int_distribution<int> x((kW - kSquare) / 2, (kW + kSquare) / 2 - 1), y(0, kH - 1);
        std::vector<glm::vec2> out(1 << 16);
        for (glm::vec2& v : out) v = glm::vec2(float(x(rng)), float(y(rng)));
        return out;
    }();
    return p;
}

void pickSingle(benchmark::State& state, const std::string& name)
{
    Picker& picker = *fixture(name, 1).picker;
    const std::vector<glm::vec2>& p = points();
    std::size_t i = 0, hits = 0;
    for (auto _ : state) {
        const std::optional<PickHit> h = picker.pick(p[i].x, p[i].y);
        hits += h.has_value();
        benchmark::DoNotOptimize(h);
        i = (i + 1) & (p.size() - 1);
    }
    state.SetItemsProcessed(state.iterations());
    state.counters["hitRate"] = double(hits) / double(state.iterations());
}

void pickPackets(benchmark::State& state, const std::string& name, int width, int threads)
{
    Picker& picker = *fixture(name, threads).picker;
    if (!usePacketWidth(state, picker, width)) return;
    const std::vector<glm::vec2>& p = points();
    std::vector<std::optional<PickHit>> out(p.size());
    for (auto _ : state) {
        picker.pickMany(p, out);
        benchmark::DoNotOptimize(out.data());
    }
    state.SetItemsProcessed(state.iterations() * std::int64_t(p.size()));
}

void pickRect(benchmark::State& state, const std::string& name, int width, int threads)
{
    Picker& picker = *fixture(name, threads).picker;
    if (!usePacketWidth(state, picker, width)) return;
    // A 512x512 block around the image centre: all on the sphere.
    const int x0 = kW / 2 - 256, y0 = kH / 2 - 256;
    for (auto _ : state) benchmark::DoNotOptimize(picker.pickRect(x0, y0, x0 + 512, y0 + 512));
    state.SetItemsProcessed(state.iterations() * 512 * 512);
}

// update() after a model matrix change: validation, the array comparison and
// a top-level re-commit; no mesh BVH is rebuilt.
void updateTransform(benchmark::State& state, const std::string& name)
{
    Fixture& f = fixture(name, 0);
    float dx = 0.0f;
    for (auto _ : state) {
        dx = dx == 0.0f ? 0.01f : 0.0f;
        f.scene.meshes[0].model = glm::translate(glm::mat4(1.0f), glm::vec3(dx, 0.0f, 0.0f));
        f.picker->update(f.scene);
    }
    f.scene.meshes[0].model = glm::mat4(1.0f);
    f.picker->update(f.scene);
    state.counters["rebuilt"] = double(f.picker->lastRebuildCount());
}

int registerAll()
{
    for (const std::string name : {"sphere:10000", "sphere:1000000"}) {
        benchmark::RegisterBenchmark(("Pick/single/" + name).c_str(), pickSingle, name);
        for (int threads : {1, 0})
            for (int width : {1, 4, 8, 16}) {
                const std::string t = threads == 0 ? "all" : std::to_string(threads);
                benchmark::RegisterBenchmark(
                    ("Pick/packets/" + name + "/width:" + std::to_string(width) + "/threads:" + t).c_str(),
                    pickPackets, name, width, threads)
                    ->UseRealTime();
                benchmark::RegisterBenchmark(
                    ("Pick/rect512/" + name + "/width:" + std::to_string(width) + "/threads:" + t).c_str(),
                    pickRect, name, width, threads)
                    ->UseRealTime();
            }
        benchmark::RegisterBenchmark(("Pick/updateTransform/" + name).c_str(), updateTransform, name)
            ->Unit(benchmark::kMillisecond);
    }
    return 0;
}

const int registered = registerAll();

} // namespace
} // namespace phongrast

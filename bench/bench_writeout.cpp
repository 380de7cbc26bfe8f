// The tile write-out's packers alone (KernelTable::packColor8 and
// packColorFloat), per ISA: every row of a 64 x 64 tile of float colour
// planes, about one pixel in seven empty (the background's), colours spread
// over [-0.25, 1.25] so that both clamps are taken. The Frame/ benchmarks
// time them inside whole frames, where a few percent drowns in the host's
// noise; here they run on their own, on data in L1/L2 as in a frame.
//
//   build/phongrast_bench --benchmark_filter='WriteOut/' --benchmark_min_time=0.5
#include "raster/kernel_table.h"

#include <benchmark/benchmark.h>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

using namespace phongrast;

namespace {

constexpr int kSide = 64;

enum class Packer { Rgba8, Bgra8, Float };

struct TilePlanes {
    std::vector<float> depth, red, green, blue;
    std::vector<std::uint32_t> slot;
    TileBuffers tile{};

    TilePlanes()
    {
        const int stride = tileRowStride(kSide);
        const std::size_t n = std::size_t(stride) * kSide;
        depth.assign(n, 1.0f);
        red.resize(n), green.resize(n), blue.resize(n), slot.resize(n);
        std::mt19937 rng(5);
        std::uniform_real_distribution<float> colour(-0.25f, 1.25f);
        for (std::size_t i = 0; i < n; ++i) {
            red[i] = colour(rng), green[i] = colour(rng), blue[i] = colour(rng);
            slot[i] = rng() % 7 == 0 ? 0 : 1;
        }
        tile = TileBuffers{0, 0, kSide, kSide, stride, depth.data(), slot.data(), red.data(), green.data(),
                           blue.data()};
    }
};

void writeOut(benchmark::State& state, Isa isa, Packer packer)
{
    if (!isaSupported(isa)) {
        state.SkipWithError((std::string(isaName(isa)) + " not supported by this CPU").c_str());
        return;
    }
    const KernelTable& kernels = kernelTable(isa);
    const TilePlanes planes;
    const float background[3] = {0.1f, 0.2f, 0.3f};
    std::vector<std::uint32_t> pixels(std::size_t(planes.tile.stride));
    std::vector<float> color(3 * std::size_t(planes.tile.stride));
    for (auto _ : state) {
        for (int y = 0; y < kSide; ++y) {
            if (packer == Packer::Float) kernels.packColorFloat(planes.tile, y, background, color.data());
            else kernels.packColor8(planes.tile, y, 0xff302010u, packer == Packer::Bgra8, pixels.data());
            benchmark::ClobberMemory();
        }
    }
    state.counters["pixels/s"] =
        benchmark::Counter(double(kSide) * kSide, benchmark::Counter::kIsIterationInvariantRate);
    state.SetLabel(kernels.name);
}

int registerWriteOut()
{
    const std::pair<Packer, const char*> packers[] = {
        {Packer::Rgba8, "rgba8"}, {Packer::Bgra8, "bgra8"}, {Packer::Float, "float"}};
    for (const auto& [packer, name] : packers)
        for (Isa isa : {Isa::Scalar, Isa::Sse4, Isa::Avx2, Isa::Avx512})
            benchmark::RegisterBenchmark(("WriteOut/" + std::string(name) + "/" + isaName(isa)).c_str(), writeOut,
                                         isa, packer);
    return 0;
}

const int registered = registerWriteOut();

} // namespace

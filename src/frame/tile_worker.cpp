#include "frame/tile_worker.h"

#include "frame/stream_rows.h"

#include <algorithm>

namespace phongrast {
namespace {

// Deferred lighting pays a second walk over the tile's triangles; it wins
// once per-pixel lit triangles cover the tile more than about this many times
// over (sum of their box areas in the tile / tile area), i.e. once overdraw
// would otherwise light hidden pixels.
constexpr float kDeferredOverdraw = 1.5f;
// Box area counts by how much its lighting costs next to the visibility
// pass: Gouraud a quarter, a flat colour an eighth. Measured when chosen
// (callgrind, avx2): Gouraud on quads:16 (16 layers) is cheaper deferred
// (344 M vs 506 M instr/frame), on sphere:10000 (box area about 4x the tile's)
// forward (122 M vs 161 M). Still so after the lighting got cheaper (kernel
// benchmarks, avx512, ms, forward / deferred): Gouraud quads:16 21.0 / 14.0,
// sphere:10000 11.7 / 12.3; Phong sphere:10000 17.7 / 14.5.

float lightingWeight(Shading s) { return s == Shading::Phong ? 1.0f : s == Shading::Gouraud ? 0.25f : 0.125f; }

// Colour planes are not cleared: a pixel's colour is read only where its
// slot says a triangle won it (writeTile puts the background elsewhere).
void clearTile(TileBuffers& b, TileScratch& s)
{
    const std::size_t n = std::size_t(b.stride) * std::size_t(b.height);
    std::fill_n(s.depth.begin(), n, 1.0f);
    std::fill_n(s.slot.begin(), n, 0u);
}

// Each row is assembled in the framebuffer's layout (interleaved RGB, ids)
// in small local buffers, then streamed out (frame/stream_rows.h).
void writeTile(const TileBuffers& b, const TileScratch& s, const TileJob& job)
{
    const glm::vec3& background = job.background;
    Framebuffer& fb = *job.out;
    const ShadeParams* meshParams = job.paramsPerMesh->data();
    const std::size_t width = std::size_t(b.width);
    alignas(16) float color[3 * kMaxTileSide];
    std::uint32_t triangleId[kMaxTileSide], objectId[kMaxTileSide];
    const __m128 backgroundR = _mm_set1_ps(background.x), backgroundG = _mm_set1_ps(background.y),
                 backgroundB = _mm_set1_ps(background.z);
    for (int y = 0; y < b.height; ++y) {
        const std::size_t row = std::size_t(y) * std::size_t(b.stride);
        const std::size_t p0 = fb.index(b.x0, b.y0 + y);
        streamFloats(fb.depth.data() + p0, s.depth.data() + row, width);
        const float *red = s.red.data() + row, *green = s.green.data() + row, *blue = s.blue.data() + row;
        const std::uint32_t* slot = s.slot.data() + row;
        std::size_t x = 0;
        for (; x + 4 <= width; x += 4) { // the planes' stride is a multiple of 16: no overrun
            // Background where no triangle won, then r0 g0 b0 r1 | g1 b1 r2 g2 | b2 r3 g3 b3.
            const __m128 empty = _mm_castsi128_ps(
                _mm_cmpeq_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(slot + x)), _mm_setzero_si128()));
            const auto pick = [&](const float* plane, __m128 bg) {
                return _mm_or_ps(_mm_and_ps(empty, bg), _mm_andnot_ps(empty, _mm_loadu_ps(plane + x)));
            };
            const __m128 r = pick(red, backgroundR), g = pick(green, backgroundG), b = pick(blue, backgroundB);
            const __m128 rgLow = _mm_unpacklo_ps(r, g), rgHigh = _mm_unpackhi_ps(r, g);
            const __m128 brLow = _mm_unpacklo_ps(b, r), brHigh = _mm_unpackhi_ps(b, r);
            const __m128 gbLow = _mm_unpacklo_ps(g, b), gbHigh = _mm_unpackhi_ps(g, b);
            _mm_store_ps(color + 3 * x, _mm_shuffle_ps(rgLow, brLow, _MM_SHUFFLE(3, 0, 1, 0)));
            _mm_store_ps(color + 3 * x + 4, _mm_shuffle_ps(gbLow, rgHigh, _MM_SHUFFLE(1, 0, 3, 2)));
            _mm_store_ps(color + 3 * x + 8, _mm_shuffle_ps(brHigh, gbHigh, _MM_SHUFFLE(3, 2, 3, 0)));
        }
        for (; x < width; ++x) {
            const bool drawn = slot[x] != 0;
            color[3 * x + 0] = drawn ? red[x] : background.x;
            color[3 * x + 1] = drawn ? green[x] : background.y;
            color[3 * x + 2] = drawn ? blue[x] : background.z;
        }
        streamFloats(fb.color.data() + 3 * p0, color, 3 * width);
        // Neighbouring pixels mostly share a triangle: look its ids up once per run.
        std::uint32_t lastSlot = 0, lastTriangle = 0, lastObject = 0;
        for (std::size_t x = 0; x < width; ++x) {
            if (slot[x] != lastSlot) {
                lastSlot = slot[x];
                lastTriangle = lastSlot ? s.triangles[lastSlot - 1]->triangleId + 1 : 0;
                lastObject = lastSlot ? std::uint32_t(s.params[lastSlot - 1] - meshParams) + 1 : 0;
            }
            triangleId[x] = lastTriangle;
            objectId[x] = lastObject;
        }
        streamWords(fb.triangleId.data() + p0, triangleId, width);
        streamWords(fb.objectId.data() + p0, objectId, width);
    }
    streamFence();
}

} // namespace

bool drawTile(const TileJob& job, int tile, TileScratch& s, TileCounters& counters)
{
    const TileGrid& grid = *job.grid;
    TileBuffers b;
    b.x0 = grid.x0(tile);
    b.y0 = grid.y0(tile);
    b.width = grid.width(tile);
    b.height = grid.height(tile);
    b.stride = (grid.tileWidth + 15) / 16 * 16;
    const std::size_t n = std::size_t(b.stride) * std::size_t(grid.tileHeight);
    if (s.depth.size() < n) {
        s.depth.resize(n);
        s.red.resize(n);
        s.green.resize(n);
        s.blue.resize(n);
        s.slot.resize(n);
    }
    b.depth = s.depth.data();
    b.slot = s.slot.data();
    b.red = s.red.data();
    b.green = s.green.data();
    b.blue = s.blue.data();

    // Gather the tile's triangles in submission order and weigh the lighting
    // work (box areas summed exactly per batch, one mesh and so one weight each).
    std::size_t total = 0;
    for (std::size_t bi = 0; bi < job.batchCount; ++bi) total += job.batches[bi].binSize(tile);
    s.triangles.resize(total);
    s.params.resize(total);
    const RasterTriangle** triangleOut = s.triangles.data();
    const ShadeParams** paramsOut = s.params.data();
    double perPixelArea = 0.0;
    for (std::size_t bi = 0; bi < job.batchCount && total > 0; ++bi) {
        const TriangleBatch& batch = job.batches[bi];
        const std::uint32_t count = batch.binSize(tile);
        if (count == 0) continue;
        const ShadeParams* params = &(*job.paramsPerMesh)[batch.mesh->objectId];
        const std::uint32_t* entry = batch.binEntries.data() + batch.binStart[tile];
        const RasterTriangle* triangles = batch.triangles;
        for (std::uint32_t k = 0; k < count; ++k) {
            *triangleOut++ = triangles + entry[k];
            *paramsOut++ = params;
        }
        perPixelArea += double(lightingWeight(params->shading)) * double(batch.binArea[tile]);
    }
    clearTile(b, s);
    const KernelTable& k = *job.kernels;
    const std::size_t count = s.triangles.size();
    if (perPixelArea > kDeferredOverdraw * double(b.width) * double(b.height)) {
        k.rasterizeVisibility(s.triangles.data(), count, 1, b, counters);
        k.shadeTile(s.triangles.data(), s.params.data(), b, counters);
    } else {
        k.rasterizeAndShade(s.triangles.data(), s.params.data(), count, 1, b, counters);
    }
    writeTile(b, s, job);
    return count > 0;
}

} // namespace phongrast

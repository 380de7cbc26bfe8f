#include "frame/single_tile_driver.h"

#include "debug/dcheck.h"
#include "frame/frame_context.h"

#include <algorithm>
#include <random>

namespace phongrast {

void prepareSingleTile(const Scene& scene, const RenderOptions& options, const KernelTable& kernels,
                       SingleTileFrame& f, int tileWidth, int tileHeight)
{
    makeFrameContext(scene, options, f.frame);
    f.vertices.assign(f.frame.meshes.size(), {});
    f.screen.assign(f.frame.meshes.size(), {});
    f.clipped.clear();
    f.triangles.clear();
    f.objectIds.clear();
    f.params.clear();
    f.assembly = {};
    RasterTriangle made[kMaxRasterTrianglesPerTriangle];
    std::vector<std::uint8_t> outcodes;
    for (std::size_t m = 0; m < f.frame.meshes.size(); ++m) {
        const MeshFrame& mesh = f.frame.meshes[m];
        f.vertices[m].resize(mesh.mesh->positions.size());
        f.screen[m].resize(mesh.mesh->positions.size());
        outcodes.resize(f.vertices[m].size()); // the vertex stage's (bit-identical to computeOutcodes)
        kernels.transformVertices(f.frame, mesh, 0, f.vertices[m].size(), f.vertices[m].data(), f.screen[m].data(),
                                  outcodes.data());
        f.params.push_back({&mesh.mesh->material, &f.frame.lights, mesh.shading, !mesh.mesh->colors.empty()});
        const std::uint32_t count = std::uint32_t(mesh.mesh->triangles.size());
        for (std::uint32_t t = 0; t < count; ++t) {
            const int n =
                assembleTriangle(f.frame, mesh, f.vertices[m].data(), f.screen[m].data(), outcodes.data(), t, f.clipped, made,
                                 f.assembly);
            f.triangles.insert(f.triangles.end(), made, made + n);
            f.objectIds.insert(f.objectIds.end(), std::size_t(n), mesh.objectId);
        }
    }
    f.tileWidth = tileWidth > 0 ? std::min(tileWidth, options.width) : options.width;
    f.tileHeight = tileHeight > 0 ? std::min(tileHeight, options.height) : options.height;
    f.stride = tileRowStride(f.tileWidth);
    f.tilesX = (options.width + f.tileWidth - 1) / f.tileWidth;
    f.tilesY = (options.height + f.tileHeight - 1) / f.tileHeight;
    f.bins.assign(std::size_t(f.tilesX) * std::size_t(f.tilesY), {});
    for (std::uint32_t i = 0; i < std::uint32_t(f.triangles.size()); ++i) {
        const RasterTriangle& t = f.triangles[i];
        for (int ty = t.minY / f.tileHeight; ty <= t.maxY / f.tileHeight; ++ty)
            for (int tx = t.minX / f.tileWidth; tx <= t.maxX / f.tileWidth; ++tx)
                f.bins[std::size_t(ty) * std::size_t(f.tilesX) + std::size_t(tx)].push_back(i);
    }
    f.bySlot.resize(f.triangles.size());
    f.paramsBySlot.resize(f.triangles.size());
    f.nearest.resize(f.triangles.size());
    for (std::size_t i = 0; i < f.triangles.size(); ++i) {
        f.bySlot[i] = &f.triangles[i];
        f.paramsBySlot[i] = &f.params[f.objectIds[i]];
        f.nearest[i] = nearestDepth(f.triangles[i]);
    }
    const std::size_t size = std::size_t(f.stride) * std::size_t(f.tileHeight);
    for (std::vector<float>* plane : {&f.depth, &f.red, &f.green, &f.blue}) plane->resize(size);
    f.slot.resize(size);
}

TileCounters drawSingleTile(SingleTileFrame& f, const KernelTable& kernels, KernelPath path, Framebuffer& out,
                            SlotOrder order)
{
    const int width = f.frame.viewport.width, height = f.frame.viewport.height;
    if (out.width != width || out.height != height) out.resize(width, height);
    TileCounters counters;
    std::vector<std::uint32_t> visit;
    const bool vertexColors =
        std::any_of(f.params.begin(), f.params.end(), [](const ShadeParams& p) { return p.vertexColors; });
    std::mt19937 shuffle(12345);
    for (int ty = 0; ty < f.tilesY; ++ty) {
        for (int tx = 0; tx < f.tilesX; ++tx) {
            const int x0 = tx * f.tileWidth, y0 = ty * f.tileHeight;
            const std::vector<std::uint32_t>& bin = f.bins[std::size_t(ty) * std::size_t(f.tilesX) + std::size_t(tx)];
            TileBuffers tile{x0, y0, std::min(f.tileWidth, width - x0), std::min(f.tileHeight, height - y0), f.stride,
                             f.depth.data(), f.slot.data(), f.red.data(), f.green.data(), f.blue.data()};
            std::fill(f.depth.begin(), f.depth.end(), 1.0f);
            std::fill(f.slot.begin(), f.slot.end(), 0u);
            std::fill(f.red.begin(), f.red.end(), f.frame.background.x);
            std::fill(f.green.begin(), f.green.end(), f.frame.background.y);
            std::fill(f.blue.begin(), f.blue.end(), f.frame.background.z);
            visit = bin;
            if (order == SlotOrder::Descending) std::reverse(visit.begin(), visit.end());
            if (order == SlotOrder::Any) std::shuffle(visit.begin(), visit.end(), shuffle);
            const TileBin drawn{f.bySlot.data(), f.paramsBySlot.data(), f.nearest.data(), visit.data(), visit.size(), 1,
                                order, vertexColors};
            if (path == KernelPath::Forward) kernels.rasterizeAndShade(drawn, tile, counters);
            else kernels.rasterizeVisibility(drawn, tile, counters);
            if (path == KernelPath::Deferred)
                kernels.shadeTile(f.bySlot.data(), f.paramsBySlot.data(), tile, counters, vertexColors);
            for (int y = 0; y < tile.height; ++y)
                for (int x = 0; x < tile.width; ++x) {
                    const std::size_t s = std::size_t(y) * std::size_t(f.stride) + std::size_t(x);
                    const std::size_t p = out.index(x0 + x, y0 + y);
                    out.depth[p] = f.depth[s];
                    out.color[3 * p + 0] = f.red[s];
                    out.color[3 * p + 1] = f.green[s];
                    out.color[3 * p + 2] = f.blue[s];
                    const std::uint32_t slot = f.slot[s];
                    PHONGRAST_DCHECK_LE(slot, f.triangles.size());
                    out.triangleId[p] = slot ? f.triangles[slot - 1].triangleId + 1 : 0;
                    out.objectId[p] = slot ? f.objectIds[slot - 1] + 1 : 0;
                }
        }
    }
    return counters;
}

TileCounters renderSingleTile(const Scene& scene, const RenderOptions& options, const KernelTable& kernels,
                              KernelPath path, Framebuffer& out, int tileWidth, int tileHeight, SlotOrder order)
{
    SingleTileFrame frame;
    prepareSingleTile(scene, options, kernels, frame, tileWidth, tileHeight);
    return drawSingleTile(frame, kernels, path, out, order);
}

} // namespace phongrast

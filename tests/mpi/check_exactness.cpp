// Run under `mpirun -np P`: every case is rendered by the distributed
// renderer and, on rank 0, by one process (Renderer on the whole scene), and
// colour, depth, triangle ids and object ids must be byte-identical. The
// cases: sphere:200000, quads:16 (stacked layers: with P > 1 compositing
// decides all the visibility), Wuson.ply (normals averaged over the whole
// mesh), a JSON scene of seven meshes (a creased OBJ, two meshes in the same
// place whose every pixel is a depth tie), every shading, three colour
// formats, image sizes that P does not divide, and a scene of fewer
// triangles than ranks (some ranks draw nothing). Exit 0 when all match on
// every rank, 1 otherwise (rank 0 names the first differing pixel).
#include "phongrast/error.h"
#include "phongrast/load_scene.h"
#include "phongrast/mpi_render.h"
#include "phongrast/renderer.h"

#include <mpi.h>

#include <cstdio>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

using namespace phongrast;

namespace {

struct Case {
    std::string scene;
    int width, height;
    std::optional<Shading> shading;
    PixelFormat format = PixelFormat::Rgba8;
    Cull cull = Cull::None;
    // The meshes' own normals dropped, so that they are averaged: over the
    // whole mesh, or a rank's piece would get other normals at its borders.
    bool dropNormals = false;
    // Each mesh's triangles twice over (t and t + n draw the same pixels at
    // the same depth, and the first must win: the triangle id decides).
    bool duplicateTriangles = false;
};

// All four planes of a width x height frame in memory of their own.
struct Planes {
    std::vector<std::uint32_t> color; // 1 or 3 words a pixel
    std::vector<std::uint32_t> depth, triangleIds, objectIds;
    RenderTarget target;
    Planes(int w, int h, PixelFormat format)
    {
        const std::size_t n = std::size_t(w) * std::size_t(h), cw = bytesPerPixel(format) / 4;
        // Filled with a pattern no renderer writes, so that a pixel left
        // unwritten shows.
        color.assign(n * cw, 0xdeadbeefu);
        depth.assign(n, 0xdeadbeefu);
        triangleIds.assign(n, 0xdeadbeefu);
        objectIds.assign(n, 0xdeadbeefu);
        target.colorFormat = format;
        target.color = {color.data(), 4 * cw * std::size_t(w), 4 * cw * n};
        target.depth = {depth.data(), 4 * std::size_t(w), 4 * n};
        target.triangleIds = {triangleIds.data(), 4 * std::size_t(w), 4 * n};
        target.objectIds = {objectIds.data(), 4 * std::size_t(w), 4 * n};
    }
};

std::string describe(const Case& c)
{
    const char* shading = !c.shading ? "own" : *c.shading == Shading::Flat ? "flat" :
                          *c.shading == Shading::Gouraud ? "gouraud" : "phong";
    return c.scene + " " + std::to_string(c.width) + "x" + std::to_string(c.height) + " " + shading + " " +
           pixelFormatName(c.format) + (c.cull == Cull::Back ? " cull-back" : "") +
           (c.dropNormals ? " averaged-normals" : "") + (c.duplicateTriangles ? " triangles-twice" : "");
}

// "" when equal, else the first differing pixel of the first differing plane.
std::string compare(const Planes& a, const Planes& b, int width)
{
    const auto first = [&](const std::vector<std::uint32_t>& x, const std::vector<std::uint32_t>& y,
                           std::size_t wordsPerPixel, const char* plane) -> std::string {
        for (std::size_t i = 0; i < x.size(); ++i)
            if (x[i] != y[i]) {
                const std::size_t p = i / wordsPerPixel;
                char text[200];
                std::snprintf(text, sizeof text, "%s differs at pixel (%zu, %zu): one process 0x%08x, distributed 0x%08x",
                              plane, p % std::size_t(width), p / std::size_t(width), x[i], y[i]);
                return text;
            }
        return "";
    };
    const std::size_t cw = a.color.size() / a.depth.size();
    for (const std::string& s : {first(a.objectIds, b.objectIds, 1, "object id"),
                                 first(a.triangleIds, b.triangleIds, 1, "triangle id"),
                                 first(a.depth, b.depth, 1, "depth"), first(a.color, b.color, cw, "colour")})
        if (!s.empty()) return s;
    return "";
}

std::vector<std::uint64_t> trianglesPerMesh(const PreparedScene& scene)
{
    std::vector<std::uint64_t> counts;
    for (std::size_t i = 0; i < scene.meshCount(); ++i) counts.push_back(scene.mesh(scene.meshId(i)).triangles.size());
    return counts;
}

// One case: 0 when identical on rank 0 (all ranks learn the verdict).
int runCase(const Case& c, int rank, int ranks)
{
    LoadOptions load;
    load.allowAnyPath = true; // the JSON scene names Wuson.ply by its absolute path
    Scene loaded = loadScene(c.scene, c.width, c.height, load);
    if (c.dropNormals)
        for (Mesh& m : loaded.meshes) m.normals.clear();
    if (c.duplicateTriangles)
        for (Mesh& m : loaded.meshes) {
            const std::size_t n = m.triangles.size();
            for (std::size_t t = 0; t < n; ++t) m.triangles.push_back(m.triangles[t]);
        }
    PreparedScene whole(std::move(loaded));
    const auto counts = trianglesPerMesh(whole);
    const mpi::SceneShare share = mpi::makeShare(whole, mpi::shareOf(counts, rank, ranks));
    RenderOptions options;
    options.width = c.width;
    options.height = c.height;
    options.shading = c.shading;
    options.cull = c.cull;
    options.threads = 1; // P ranks on two cores
    mpi::PlaneRequest wanted;
    wanted.colorFormat = c.format;
    wanted.depth = wanted.ids = true;
    Planes distributed(c.width, c.height, c.format);
    mpi::DistributedRenderer renderer(MPI_COMM_WORLD, options);
    mpi::CompositeStats stats;
    renderer.render(share, wanted, distributed.target, &stats);
    // A rank without triangles must have taken part all the same.
    std::uint64_t mine = 0;
    for (const auto& p : share.pieces) mine += p.count;
    int emptyRanks = 0, empty = mine == 0;
    MPI_Allreduce(&empty, &emptyRanks, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
    int verdict = 0;
    if (rank == 0) {
        Planes single(c.width, c.height, c.format);
        Renderer one(options);
        one.render(whole, single.target);
        const std::string difference = compare(single, distributed, c.width);
        std::uint64_t total = 0;
        for (auto n : counts) total += n;
        if (!difference.empty()) {
            std::printf("FAIL %s, %d ranks: %s\n", describe(c).c_str(), ranks, difference.c_str());
            verdict = 1;
        } else if (total < std::uint64_t(ranks) && emptyRanks == 0) {
            std::printf("FAIL %s, %d ranks: %llu triangles, yet no rank was empty\n", describe(c).c_str(), ranks,
                        (unsigned long long)total);
            verdict = 1;
        } else
            std::printf("ok   %s, %d ranks (%d without triangles; rank 0 sent %llu bytes in %d steps)\n",
                        describe(c).c_str(), ranks, emptyRanks, (unsigned long long)stats.bytesSent, stats.steps);
        std::fflush(stdout);
    }
    MPI_Bcast(&verdict, 1, MPI_INT, 0, MPI_COMM_WORLD);
    return verdict;
}

} // namespace

int main(int argc, char** argv)
{
    MPI_Init(&argc, &argv);
    int rank = 0, ranks = 1;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &ranks);
    const std::string source = argc > 1 ? argv[1] : ".";
    const std::string wuson = "/usr/share/assimp/models/PLY/Wuson.ply";
    const std::string json = source + "/tests/data/mpi_several_meshes.json";
    const std::string few = source + "/tests/data/quad_and_triangle.obj"; // 3 triangles
    std::vector<Case> cases;
    for (Shading s : {Shading::Flat, Shading::Gouraud, Shading::Phong}) {
        cases.push_back({"sphere:200000", 317, 211, s});
        cases.push_back({"quads:16", 320, 240, s});
        cases.push_back({wuson, 317, 211, s});
        cases.push_back({json, 317, 211, s});
        cases.push_back({wuson, 317, 211, s, PixelFormat::Rgba8, Cull::None, true});
        cases.push_back({json, 320, 240, s, PixelFormat::Rgba8, Cull::None, true});
    }
    cases.push_back({json, 320, 240, std::nullopt});
    cases.push_back({json, 331, 199, std::nullopt, PixelFormat::RgbFloat});
    cases.push_back({json, 250, 170, std::nullopt, PixelFormat::Bgra8Srgb});
    cases.push_back({"quads:4", 97, 61, Shading::Phong, PixelFormat::Rgba8Srgb});
    cases.push_back({wuson, 203, 151, Shading::Phong, PixelFormat::Rgba8, Cull::Back});
    cases.push_back({"sphere:20000", 317, 211, Shading::Phong, PixelFormat::Rgba8, Cull::None, false, true});
    cases.push_back({few, 64, 48, Shading::Phong});
    cases.push_back({few, 7, 5, Shading::Gouraud});
    cases.push_back({"sphere:200000", 1, 1, Shading::Phong});
    int failures = 0;
    try {
        for (const Case& c : cases) failures += runCase(c, rank, ranks);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "rank %d: %s\n", rank, e.what());
        MPI_Abort(MPI_COMM_WORLD, 2);
    }
    if (rank == 0) std::printf("%d of %zu cases differ at %d ranks\n", failures, cases.size(), ranks);
    MPI_Finalize();
    return failures ? 1 : 0;
}

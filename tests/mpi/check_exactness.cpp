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
#include "phongrast/procedural.h"
#include "phongrast/renderer.h"
#include "phongrast/scene_piece.h"

#include <sched.h>
#include <unistd.h>

#include <algorithm>

#include <mpi.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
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
    // The share from mpi::loadShare, each rank loading its own: Piece
    // expects only the share to have been made or read (procedural, PLY
    // with normals), Whole the fallback (a PLY without normals).
    enum class ByRange { No, Piece, Whole } byRange = ByRange::No;
    // Threads a rank renders and merges received pixels on (more than one:
    // the merge of a message runs on several workers).
    int threads = 1;
    // A colour per vertex (each vertex's kd = ka): a share must carry them
    // with its vertices.
    bool colors = false;
};

// A colour for vertex v that differs from its neighbours'.
glm::vec3 patternColor(std::size_t v)
{
    return {float(v % 7) / 6.0f, float(v % 5) / 4.0f, float(v % 3) / 2.0f};
}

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
    std::string text = c.scene + " " + std::to_string(c.width) + "x" + std::to_string(c.height) + " " + shading +
                       " " + pixelFormatName(c.format) + (c.cull == Cull::Back ? " cull-back" : "") +
                       (c.dropNormals ? " averaged-normals" : "") + (c.duplicateTriangles ? " triangles-twice" : "");
    if (c.byRange == Case::ByRange::Piece) text += " loaded-by-range";
    if (c.byRange == Case::ByRange::Whole) text += " loaded-whole";
    if (c.threads != 1) text += " threads:" + std::to_string(c.threads);
    if (c.colors) text += " vertex-colours";
    return text;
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

template <class T> bool sameBytes(const std::vector<T>& a, const std::vector<T>& b)
{
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

// "" when the share a rank loaded by itself is the one makeShare cuts from
// the whole scene (geometry and sphere bit for bit), and holds only its
// range of the triangles; else what differs.
std::string compareShares(const mpi::SceneShare& loaded, const mpi::SceneShare& cut, const Case& c)
{
    const bool piece = c.byRange == Case::ByRange::Piece;
    if (loaded.loadedWhole == piece) return piece ? "the scene was loaded whole" : "the scene was not loaded whole";
    if (loaded.sceneTriangles != cut.sceneTriangles) return "the whole scene's triangle count differs";
    if (loaded.pieces.size() != cut.pieces.size() || loaded.scene.meshes.size() != cut.scene.meshes.size())
        return "the pieces differ";
    for (std::size_t i = 0; i < cut.pieces.size(); ++i) {
        const auto &a = loaded.pieces[i], &b = cut.pieces[i];
        if (a.mesh != b.mesh || a.first != b.first || a.count != b.count) return "piece " + std::to_string(i) + " differs";
        const Mesh &x = loaded.scene.meshes[i], &y = cut.scene.meshes[i];
        if (x.triangles.size() != a.count) return "mesh " + std::to_string(i) + " holds other than its piece's triangles";
        if (!sameBytes(x.positions, y.positions) || !sameBytes(x.normals, y.normals) || !sameBytes(x.triangles, y.triangles))
            return "mesh " + std::to_string(i) + "'s geometry differs from the cut";
    }
    const auto &s = loaded.scene.quickLookSphere, &t = cut.scene.quickLookSphere;
    if (s.has_value() != t.has_value() || (s && std::memcmp(&*s, &*t, sizeof *s) != 0))
        return "the quick-look sphere differs";
    return "";
}

// One case: 0 when identical on rank 0 (all ranks learn the verdict).
int runCase(const Case& c, int rank, int ranks)
{
    LoadOptions load;
    load.allowAnyPath = true; // the JSON scene names Wuson.ply by its absolute path
    Scene loaded = loadScene(c.scene, c.width, c.height, load);
    if (c.dropNormals)
        for (Mesh& m : loaded.meshes) m.normals.clear();
    if (c.colors)
        for (Mesh& m : loaded.meshes) {
            m.colors.resize(m.positions.size());
            for (std::size_t v = 0; v < m.colors.size(); ++v) m.colors[v] = patternColor(v);
        }
    if (c.duplicateTriangles)
        for (Mesh& m : loaded.meshes) {
            const std::size_t n = m.triangles.size();
            for (std::size_t t = 0; t < n; ++t) m.triangles.push_back(m.triangles[t]);
        }
    PreparedScene whole(std::move(loaded));
    const auto counts = trianglesPerMesh(whole);
    mpi::SceneShare share = mpi::makeShare(whole, mpi::shareOf(counts, rank, ranks));
    std::string shareDifference;
    if (c.byRange != Case::ByRange::No) {
        mpi::SceneShare loadedShare = mpi::loadShare(c.scene, c.width, c.height, load, rank, ranks);
        shareDifference = compareShares(loadedShare, share, c);
        share = std::move(loadedShare);
    }
    // Any rank's difference, reported by rank 0.
    int shareBad = !shareDifference.empty(), anyShareBad = 0;
    MPI_Allreduce(&shareBad, &anyShareBad, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
    if (shareBad) std::printf("FAIL %s, rank %d of %d: %s\n", describe(c).c_str(), rank, ranks, shareDifference.c_str());
    RenderOptions options;
    options.width = c.width;
    options.height = c.height;
    options.shading = c.shading;
    options.cull = c.cull;
    // P ranks on two cores: mostly 1; never more than this rank may use
    // (mpirun may bind it to one core), which would only draw oneTBB's warning.
    cpu_set_t cpus;
    const int allowed = sched_getaffinity(0, sizeof cpus, &cpus) == 0 ? CPU_COUNT(&cpus) : 1;
    options.threads = std::min(c.threads, std::max(allowed, 1));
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
        if (anyShareBad) {
            std::printf("FAIL %s, %d ranks: a rank's own share differs (above)\n", describe(c).c_str(), ranks);
            verdict = 1;
        } else if (!difference.empty()) {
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

// sphere:20000 as a PLY file with normals or without (binary little-endian or ASCII),
// each pair of triangles that fans from one quad written as that quad: faces
// of 3 and 4 vertices, which a reader by range must count, not seek.
// With zeroNormal, vertex 7's normal is (0, 0, 0), which the loader repairs
// from the faces around it.
void writePly(const std::string& path, bool binary, bool normals = true, bool zeroNormal = false, bool colors = false)
{
    const Mesh m = makeSphere(20000);
    std::vector<std::vector<std::uint32_t>> faces;
    for (std::size_t t = 0; t < m.triangles.size(); ++t) {
        const glm::uvec3 a = m.triangles[t];
        if (t + 1 < m.triangles.size() && t % 3 != 2) {
            const glm::uvec3 b = m.triangles[t + 1];
            if (b.x == a.x && b.y == a.z) {
                faces.push_back({a.x, a.y, a.z, b.z});
                ++t;
                continue;
            }
        }
        faces.push_back({a.x, a.y, a.z});
    }
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) throw Error(path + ": cannot write");
    std::fprintf(f, "ply\nformat %s 1.0\nelement vertex %zu\nproperty float x\nproperty float y\nproperty float z\n%s%s"
                    "element face %zu\nproperty list uchar int vertex_indices\nend_header\n",
                 binary ? "binary_little_endian" : "ascii", m.positions.size(),
                 normals ? "property float nx\nproperty float ny\nproperty float nz\n" : "",
                 colors ? "property float red\nproperty float green\nproperty float blue\n" : "", faces.size());
    const std::size_t valuesPerVertex = 3 + (normals ? 3 : 0) + (colors ? 3 : 0);
    for (std::size_t v = 0; v < m.positions.size(); ++v) {
        float values[9] = {m.positions[v].x, m.positions[v].y, m.positions[v].z};
        std::size_t at = 3;
        if (normals) {
            values[at++] = zeroNormal && v == 7 ? 0.0f : m.normals[v].x;
            values[at++] = zeroNormal && v == 7 ? 0.0f : m.normals[v].y;
            values[at++] = zeroNormal && v == 7 ? 0.0f : m.normals[v].z;
        }
        if (colors) {
            const glm::vec3 c = patternColor(v);
            values[at++] = c.x, values[at++] = c.y, values[at++] = c.z;
        }
        if (binary) std::fwrite(values, sizeof(float), valuesPerVertex, f);
        else
            for (std::size_t k = 0; k < valuesPerVertex; ++k)
                std::fprintf(f, k + 1 < valuesPerVertex ? "%.9g " : "%.9g\n", values[k]);
    }
    for (const auto& face : faces) {
        if (binary) {
            const std::uint8_t n = std::uint8_t(face.size());
            std::fwrite(&n, 1, 1, f);
            std::fwrite(face.data(), 4, face.size(), f);
        } else {
            std::fprintf(f, "%zu", face.size());
            for (std::uint32_t i : face) std::fprintf(f, " %u", i);
            std::fprintf(f, "\n");
        }
    }
    std::fclose(f);
}

// Bad input read by range: an Error naming the file, never a crash. 0 when
// every check holds.
int checkBadRanges(const std::string& ply)
{
    int failures = 0;
    const auto expectError = [&](const char* what, const std::string& needle, const auto& f) {
        try {
            f();
            std::printf("FAIL %s: no error\n", what);
            ++failures;
        } catch (const Error& e) {
            if (std::string(e.what()).find(needle) == std::string::npos) {
                std::printf("FAIL %s: the error '%s' does not name '%s'\n", what, e.what(), needle.c_str());
                ++failures;
            } else std::printf("ok   %s: %s\n", what, e.what());
        }
    };
    const std::uint64_t total = *pieceableTriangles(ply, 64, 64);
    expectError("a range past a PLY's triangles", ply, [&] { loadScenePiece(ply, 64, 64, {}, total - 1, 2); });
    expectError("a range past a procedural mesh's triangles", "sphere:20000",
                [&] { loadScenePiece("sphere:20000", 64, 64, {}, 1, *proceduralTriangles("sphere:20000")); });
    // Faces cut short: the count pass names the file and the byte.
    std::string bytes;
    {
        std::FILE* f = std::fopen(ply.c_str(), "rb");
        char buffer[65536];
        for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, f)) > 0;) bytes.append(buffer, n);
        std::fclose(f);
    }
    const std::string cut = ply + ".cut.ply";
    {
        std::FILE* f = std::fopen(cut.c_str(), "wb");
        std::fwrite(bytes.data(), 1, bytes.size() - 7, f);
        std::fclose(f);
    }
    expectError("a PLY whose faces run past its end", cut + ": byte", [&] { pieceableTriangles(cut, 64, 64); });
    // A face count that claims more indices than there are: the same.
    bytes[bytes.size() - 13] = char(200);
    {
        std::FILE* f = std::fopen(cut.c_str(), "wb");
        std::fwrite(bytes.data(), 1, bytes.size(), f);
        std::fclose(f);
    }
    expectError("a PLY face whose count is inconsistent", cut + ": byte", [&] { pieceableTriangles(cut, 64, 64); });
    std::remove(cut.c_str());
    return failures;
}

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
    // The PLY files read by range, written by rank 0 where every rank finds them.
    long long id = (long long)getpid();
    MPI_Bcast(&id, 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
    const std::string tmp = std::filesystem::temp_directory_path().string() + "/phongrast-mpi-range-" + std::to_string(id);
    const std::string plyBinary = tmp + ".binary.ply", plyAscii = tmp + ".ascii.ply", plyBare = tmp + ".bare.ply",
                      plyRepaired = tmp + ".repaired.ply", plyColored = tmp + ".colored.ply";
    if (rank == 0) {
        writePly(plyBinary, true);
        writePly(plyAscii, false);
        writePly(plyBare, true, false);
        writePly(plyRepaired, true, true, true);
        writePly(plyColored, true, true, false, true);
    }
    MPI_Barrier(MPI_COMM_WORLD);
    std::vector<Case> cases;
    using R = Case::ByRange;
    for (Shading s : {Shading::Flat, Shading::Phong}) {
        cases.push_back({"sphere:200000", 317, 211, s, PixelFormat::Rgba8, Cull::None, false, false, R::Piece});
        cases.push_back({"torus:50000", 317, 211, s, PixelFormat::Rgba8, Cull::None, false, false, R::Piece});
        cases.push_back({"quads:16", 320, 240, s, PixelFormat::Rgba8, Cull::None, false, false, R::Piece});
        cases.push_back({plyBinary, 317, 211, s, PixelFormat::Rgba8, Cull::None, false, false, R::Piece});
    }
    cases.push_back({plyAscii, 203, 151, Shading::Gouraud, PixelFormat::Rgba8, Cull::None, false, false, R::Piece});
    cases.push_back({"quads:2", 64, 48, Shading::Phong, PixelFormat::Rgba8, Cull::None, false, false, R::Piece}); // 4 triangles
    cases.push_back({wuson, 203, 151, Shading::Gouraud, PixelFormat::Rgba8, Cull::None, false, false, R::Piece}); // ASCII, nx ny nz s t
    // Messages of more pixels than a merge task takes (16384), merged on 3 threads.
    cases.push_back({"quads:16", 640, 480, Shading::Phong, PixelFormat::Rgba8, Cull::None, false, false, R::No, 3});
    cases.push_back({json, 640, 480, std::nullopt, PixelFormat::RgbFloat, Cull::None, false, false, R::No, 3});
    // Vertex colours: read by range with their vertices, and carried by
    // the cut of a scene's meshes (shading and averaged normals alike).
    for (Shading s : {Shading::Flat, Shading::Gouraud, Shading::Phong}) {
        cases.push_back({plyColored, 317, 211, s, PixelFormat::Rgba8, Cull::None, false, false, R::Piece});
        Case colored{json, 317, 211, s};
        colored.colors = true;
        cases.push_back(colored);
        colored = {wuson, 203, 151, s, PixelFormat::Rgba8, Cull::None, true};
        colored.colors = true;
        cases.push_back(colored);
    }
    // Without normals: averaged over every face, so loaded whole and cut.
    cases.push_back({plyBare, 203, 151, Shading::Gouraud, PixelFormat::Rgba8, Cull::None, false, false, R::Whole});
    // A zero normal, repaired from the faces around its vertex: the same.
    cases.push_back({plyRepaired, 203, 151, Shading::Gouraud, PixelFormat::Rgba8, Cull::None, false, false, R::Whole});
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
        if (rank == 0) failures += checkBadRanges(plyBinary);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "rank %d: %s\n", rank, e.what());
        MPI_Abort(MPI_COMM_WORLD, 2);
    }
    MPI_Bcast(&failures, 1, MPI_INT, 0, MPI_COMM_WORLD);
    if (rank == 0) {
        std::printf("%d of %zu cases (and the bad ranges) differ at %d ranks\n", failures, cases.size(), ranks);
        std::remove(plyBinary.c_str());
        std::remove(plyAscii.c_str());
        std::remove(plyBare.c_str());
        std::remove(plyRepaired.c_str());
        std::remove(plyColored.c_str());
    }
    MPI_Finalize();
    return failures ? 1 : 0;
}

// Which triangles a rank draws, and the scene it draws them in.
#include "phongrast/mpi_render.h"

#include "phongrast/error.h"
#include "phongrast/scene_piece.h"

#include <limits>

namespace phongrast::mpi {

std::vector<MeshPiece> shareOf(std::span<const std::uint64_t> trianglesPerMesh, int rank, int ranks)
{
    if (ranks < 1 || rank < 0 || rank >= ranks)
        throw Error("mpi: rank " + std::to_string(rank) + " is not among " + std::to_string(ranks) + " ranks");
    std::uint64_t total = 0;
    for (std::uint64_t n : trianglesPerMesh) total += n;
    // Global triangle numbers [begin, end) of this rank: floor(T r / P),
    // as (T / P) r + floor((T mod P) r / P), which cannot overflow where
    // T r could.
    const std::uint64_t p = std::uint64_t(ranks);
    const auto cut = [&](std::uint64_t r) { return total / p * r + total % p * r / p; };
    const std::uint64_t begin = cut(std::uint64_t(rank)), end = cut(std::uint64_t(rank) + 1);
    std::vector<MeshPiece> pieces;
    std::uint64_t meshStart = 0;
    for (std::size_t m = 0; m < trianglesPerMesh.size() && meshStart < end; ++m) {
        const std::uint64_t meshEnd = meshStart + trianglesPerMesh[m];
        const std::uint64_t first = std::max(begin, meshStart), last = std::min(end, meshEnd);
        if (first < last) pieces.push_back({m, first - meshStart, last - first});
        meshStart = meshEnd;
    }
    return pieces;
}

namespace {

// Triangles [first, first + count) of `drawn` with the vertices they use,
// renumbered in order of first use.
Mesh pieceOf(const Mesh& drawn, const MeshPiece& piece)
{
    Mesh m;
    m.name = drawn.name;
    m.model = drawn.model;
    m.material = drawn.material;
    m.shading = drawn.shading;
    m.creaseDegrees = drawn.creaseDegrees;
    constexpr std::uint32_t kUnused = std::numeric_limits<std::uint32_t>::max();
    std::vector<std::uint32_t> renumbered(drawn.positions.size(), kUnused);
    m.triangles.reserve(std::size_t(piece.count));
    const bool hasNormals = !drawn.normals.empty(), hasColors = !drawn.colors.empty();
    const auto vertex = [&](std::uint32_t v) {
        if (renumbered[v] == kUnused) {
            renumbered[v] = std::uint32_t(m.positions.size());
            m.positions.push_back(drawn.positions[v]);
            if (hasNormals) m.normals.push_back(drawn.normals[v]);
            if (hasColors) m.colors.push_back(drawn.colors[v]);
        }
        return renumbered[v];
    };
    for (std::uint64_t t = piece.first; t < piece.first + piece.count; ++t) {
        const glm::uvec3 tri = drawn.triangles[std::size_t(t)];
        const std::uint32_t a = vertex(tri.x), b = vertex(tri.y), c = vertex(tri.z);
        m.triangles.push_back({a, b, c});
    }
    return m;
}

} // namespace

SceneShare makeShare(const PreparedScene& whole, std::vector<MeshPiece> pieces)
{
    SceneShare share;
    for (const MeshPiece& piece : pieces) {
        if (piece.mesh >= whole.meshCount())
            throw Error("mpi: piece of mesh " + std::to_string(piece.mesh) + " in a scene of " +
                        std::to_string(whole.meshCount()) + " meshes");
        // As drawn: the normals one process averages over the whole mesh,
        // which a piece alone would average differently at its borders.
        const Mesh& drawn = whole.drawnMesh(whole.meshId(piece.mesh));
        if (piece.first > drawn.triangles.size() || piece.count > drawn.triangles.size() - piece.first)
            throw Error("mpi: triangles " + std::to_string(piece.first) + " .. " +
                        std::to_string(piece.first + piece.count) + " (exclusive) are not all among mesh " +
                        std::to_string(piece.mesh) + "'s " + std::to_string(drawn.triangles.size()));
        share.scene.meshes.push_back(pieceOf(drawn, piece));
    }
    share.scene.camera = whole.camera();
    share.scene.lighting = whole.lighting();
    share.scene.background = whole.background();
    // The quick-look camera and lights are fitted to the whole scene's
    // sphere, which a share's own vertices would not give.
    if (!whole.camera() || !whole.lighting()) share.scene.quickLookSphere = whole.boundingSphere();
    share.pieces = std::move(pieces);
    for (std::size_t i = 0; i < whole.meshCount(); ++i) share.sceneTriangles += whole.drawnMesh(whole.meshId(i)).triangles.size();
    return share;
}

SceneShare loadShare(const std::string& scene, int width, int height, const LoadOptions& options, int rank, int ranks)
{
    if (const std::optional<std::uint64_t> triangles = pieceableTriangles(scene, width, height, options)) {
        const std::uint64_t counts[1] = {*triangles};
        SceneShare share;
        share.pieces = shareOf(counts, rank, ranks);
        share.sceneTriangles = *triangles;
        share.loadedWhole = false;
        // A rank without triangles still needs the sphere: an empty piece
        // of the one mesh gives it (and no geometry to draw).
        const MeshPiece piece = share.pieces.empty() ? MeshPiece{0, 0, 0} : share.pieces[0];
        Scene made = loadScenePiece(scene, width, height, options, piece.first, piece.count);
        share.scene.quickLookSphere = made.quickLookSphere;
        if (!share.pieces.empty()) share.scene.meshes.push_back(std::move(made.meshes[0]));
        return share;
    }
    const PreparedScene whole(loadScene(scene, width, height, options));
    std::vector<std::uint64_t> counts;
    for (std::size_t i = 0; i < whole.meshCount(); ++i) counts.push_back(whole.mesh(whole.meshId(i)).triangles.size());
    return makeShare(whole, shareOf(counts, rank, ranks));
}

} // namespace phongrast::mpi

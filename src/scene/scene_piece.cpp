// Pieces of a scene (phongrast/scene_piece.h): procedural ranges and PLY read
// by range.
#include "phongrast/scene_piece.h"

#include "phongrast/error.h"
#include "phongrast/procedural.h"
#include "scene/load_context.h"
#include "scene/quick_look.h"
#include "scene/text_reader.h"

#include <limits>

namespace phongrast {
namespace {

bool isPly(const std::string& scene) { return lowerExtension(scene) == ".ply"; }

// mesh's vertices cut to those its triangles use, renumbered in order of
// first use (positions and normals alike).
void keepUsedVertices(Mesh& mesh)
{
    constexpr std::uint32_t kUnused = std::numeric_limits<std::uint32_t>::max();
    std::vector<std::uint32_t> renumbered(mesh.positions.size(), kUnused);
    std::vector<glm::vec3> positions, normals, colors;
    const bool hasNormals = !mesh.normals.empty(), hasColors = !mesh.colors.empty();
    for (glm::uvec3& t : mesh.triangles)
        for (int k = 0; k < 3; ++k) {
            std::uint32_t& r = renumbered[t[k]];
            if (r == kUnused) {
                r = std::uint32_t(positions.size());
                positions.push_back(mesh.positions[t[k]]);
                if (hasNormals) normals.push_back(mesh.normals[t[k]]);
                if (hasColors) colors.push_back(mesh.colors[t[k]]);
            }
            t[k] = r;
        }
    mesh.positions = std::move(positions);
    mesh.normals = std::move(normals);
    mesh.colors = std::move(colors);
}

} // namespace

std::optional<std::uint64_t> pieceableTriangles(const std::string& scene, int width, int height,
                                                const LoadOptions& options)
{
    (void)width;
    (void)height;
    if (const std::optional<std::uint64_t> triangles = proceduralTriangles(scene)) return triangles;
    if (!isPly(scene)) return std::nullopt;
    LoadContext context(options, nullptr, false);
    const std::string bytes = context.readTop(scene);
    const HeldBytes held(context.budget(), bytes.size());
    return countPlyTriangles(bytes, scene, context);
}

Scene loadScenePiece(const std::string& scene, int width, int height, const LoadOptions& options, std::uint64_t first,
                     std::uint64_t count)
{
    if (proceduralTriangles(scene)) {
        // The budget counts what is held: the piece.
        Scene piece = std::move(*makeProceduralPiece(scene, width, height, first, count));
        LoadBudget(options.limits).require(scene, countOf(piece.meshes[0]));
        return piece;
    }
    if (!isPly(scene)) throw Error("'" + scene + "': only procedural scenes and PLY files are loaded by range");
    LoadContext context(options, nullptr, false);
    Mesh mesh;
    {
        const std::string bytes = context.readTop(scene);
        const HeldBytes held(context.budget(), bytes.size());
        mesh = loadPlyTriangleRange(bytes, scene, context, first, count);
    }
    if (mesh.normals.empty())
        throw Error(scene + ": its vertices have no normals, so it is averaged over every face and cannot be loaded by "
                            "range (load it whole)");
    Scene piece;
    const PlacedPositions whole{mesh.positions, &mesh.model};
    piece.quickLookSphere = boundingSphere(std::span(&whole, 1));
    keepUsedVertices(mesh);
    piece.meshes.push_back(std::move(mesh));
    return piece;
}

} // namespace phongrast

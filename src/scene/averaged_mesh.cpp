#include "scene/averaged_mesh.h"

#include "phongrast/error.h"
#include "phongrast/vertex_normals.h"

namespace phongrast {

std::optional<Mesh> averagedNormals(const Mesh& source, std::vector<glm::vec3> positions, float creaseDegrees,
                                    const std::string& where)
{
    if (!source.normals.empty() || source.triangles.empty()) return std::nullopt;
    Mesh averaged;
    averaged.positions = std::move(positions);
    averaged.triangles = source.triangles;
    averaged.colors = source.colors; // split with the vertices
    try {
        computeVertexNormals(averaged, creaseDegrees);
    } catch (const Error& e) {
        throw Error(where + ": " + e.what());
    }
    copySettings(source, averaged);
    averaged.creaseDegrees = creaseDegrees;
    return averaged;
}

void copySettings(const Mesh& source, Mesh& averaged)
{
    averaged.name = source.name;
    averaged.model = source.model;
    averaged.material = source.material;
    averaged.shading = source.shading;
    averaged.creaseDegrees = source.creaseDegrees;
}

} // namespace phongrast

#include "scene/mesh_split.h"

#include "scene/averaged_mesh.h"

#include <unordered_map>

namespace phongrast {

std::vector<Mesh> splitByPart(const Mesh& whole, const std::vector<std::uint32_t>& partOfTriangle, std::size_t partCount)
{
    std::vector<Mesh> parts(partCount);
    for (Mesh& m : parts) copySettings(whole, m);
    std::unordered_map<std::uint64_t, std::uint32_t> index; // (part, vertex) -> the part's vertex
    index.reserve(whole.positions.size());
    const bool normals = !whole.normals.empty();
    for (std::size_t t = 0; t < whole.triangles.size(); ++t) {
        const std::uint32_t p = partOfTriangle[t];
        Mesh& part = parts[p];
        glm::uvec3 tri;
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t v = whole.triangles[t][k];
            const auto [it, inserted] = index.try_emplace((std::uint64_t(p) << 32) | v, std::uint32_t(part.positions.size()));
            if (inserted) {
                part.positions.push_back(whole.positions[v]);
                if (normals) part.normals.push_back(whole.normals[v]);
            }
            tri[k] = it->second;
        }
        part.triangles.push_back(tri);
    }
    return parts;
}

} // namespace phongrast

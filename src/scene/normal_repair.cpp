#include "scene/normal_repair.h"

#include "phongrast/error.h"
#include "phongrast/vertex_normals.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <unordered_map>
#include <vector>

namespace phongrast {

std::size_t repairMarkedNormals(Mesh& mesh, const std::string& where)
{
    std::vector<bool> bad(mesh.normals.size(), false);
    std::size_t badCount = 0;
    for (std::size_t i = 0; i < mesh.normals.size(); ++i)
        if (isMarkedBadNormal(mesh.normals[i])) {
            bad[i] = true;
            ++badCount;
        }
    if (badCount == 0) return 0;

    // The averaged normals of every corner: computeVertexNormals keeps
    // triangle order and count, so corner (t, k) there is corner (t, k) here.
    Mesh averaged;
    averaged.positions = mesh.positions;
    averaged.triangles = mesh.triangles;
    try {
        computeVertexNormals(averaged, mesh.creaseDegrees);
    } catch (const Error& e) {
        throw Error(where + ": repairing normals: " + e.what());
    }

    // A marked vertex takes its first corner's normal in place; a corner with
    // another normal gets a vertex of its own (one per distinct normal).
    std::vector<bool> assigned(mesh.normals.size(), false);
    std::unordered_map<std::uint64_t, std::uint32_t> split; // (vertex, averaged vertex) -> new vertex
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k) {
            std::uint32_t& v = mesh.triangles[t][k];
            if (!bad[v]) continue;
            const std::uint32_t a = averaged.triangles[t][k];
            glm::vec3 n = averaged.normals[a];
            if (!(std::abs(glm::length(n) - 1.0f) < 1e-3f)) n = glm::vec3(0, 0, 1);
            if (!assigned[v]) {
                assigned[v] = true;
                mesh.normals[v] = n;
                split.emplace((std::uint64_t(v) << 32) | a, v);
                continue;
            }
            if (mesh.normals[v] == n) continue;
            const auto [it, inserted] = split.try_emplace((std::uint64_t(v) << 32) | a, std::uint32_t(mesh.positions.size()));
            if (inserted) {
                mesh.positions.push_back(mesh.positions[v]);
                mesh.normals.push_back(n);
            }
            v = it->second;
        }
    for (std::size_t i = 0; i < bad.size(); ++i)
        if (bad[i] && !assigned[i]) mesh.normals[i] = glm::vec3(0, 0, 1);
    return badCount;
}

} // namespace phongrast

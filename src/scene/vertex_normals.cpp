#include "scene/vertex_normals.h"

#include "geometry/face_normal.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>
#include <vector>

namespace phongrast {
namespace {

float cornerAngle(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b)
{
    const glm::vec3 u = a - p, v = b - p;
    const float lu = glm::length(u), lv = glm::length(v);
    if (!(lu > 0.0f && lv > 0.0f)) return 0.0f;
    return std::acos(std::clamp(glm::dot(u, v) / (lu * lv), -1.0f, 1.0f));
}

} // namespace

void computeVertexNormals(Mesh& mesh, float creaseDegrees)
{
    const std::size_t faceCount = mesh.triangles.size();
    // Weld vertices at identical positions.
    std::vector<unsigned> weld(mesh.positions.size());
    {
        std::map<std::tuple<float, float, float>, unsigned> first;
        for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
            const glm::vec3& p = mesh.positions[i];
            weld[i] = first.emplace(std::make_tuple(p.x, p.y, p.z), unsigned(i)).first->second;
        }
    }
    std::vector<glm::vec3> faceNormal(faceCount);
    std::vector<glm::vec3> angle(faceCount);
    std::vector<std::vector<unsigned>> facesOf(mesh.positions.size());
    for (std::size_t f = 0; f < faceCount; ++f) {
        const glm::uvec3 t = mesh.triangles[f];
        const glm::vec3 a = mesh.positions[t.x], b = mesh.positions[t.y], c = mesh.positions[t.z];
        faceNormal[f] = unitFaceNormal(a, b, c, glm::vec3(0.0f));
        angle[f] = {cornerAngle(a, b, c), cornerAngle(b, c, a), cornerAngle(c, a, b)};
        for (int k = 0; k < 3; ++k) facesOf[weld[t[k]]].push_back(unsigned(f));
    }
    const float cosCrease = std::cos(glm::radians(std::clamp(creaseDegrees, 0.0f, 180.0f)));

    std::vector<glm::vec3> positions, normals;
    // Per welded vertex: the output vertices made for it so far.
    std::vector<std::vector<unsigned>> made(mesh.positions.size());
    std::vector<glm::uvec3> triangles(faceCount);
    for (std::size_t f = 0; f < faceCount; ++f) {
        for (int k = 0; k < 3; ++k) {
            const unsigned original = mesh.triangles[f][k];
            const unsigned w = weld[original];
            glm::vec3 sum(0.0f);
            for (unsigned g : facesOf[w]) {
                if (g != f && glm::dot(faceNormal[f], faceNormal[g]) < cosCrease) continue;
                const glm::uvec3 tg = mesh.triangles[g];
                for (int kg = 0; kg < 3; ++kg)
                    if (weld[tg[kg]] == w) sum += angle[g][kg] * faceNormal[g];
            }
            const float len = glm::length(sum);
            glm::vec3 n = len > 0.0f ? sum / len : faceNormal[f];
            if (!(glm::length(n) > 0.0f)) n = {0.0f, 0.0f, 1.0f}; // a degenerate face alone
            unsigned index = ~0u;
            for (unsigned candidate : made[w])
                if (normals[candidate] == n && positions[candidate] == mesh.positions[original]) {
                    index = candidate;
                    break;
                }
            if (index == ~0u) {
                index = unsigned(positions.size());
                positions.push_back(mesh.positions[original]);
                normals.push_back(n);
                made[w].push_back(index);
            }
            triangles[f][k] = index;
        }
    }
    mesh.positions = std::move(positions);
    mesh.normals = std::move(normals);
    mesh.triangles = std::move(triangles);
}

} // namespace phongrast

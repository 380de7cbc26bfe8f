#include "scene/vertex_normals.h"

#include "geometry/face_normal.h"
#include "phongrast/error.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <string>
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

// A vector's bits with -0 made +0, so that keys are equal exactly when the
// vectors compare equal with float == (the vectors here are not NaN).
using VecKey = std::array<std::uint32_t, 3>;
VecKey keyOf(const glm::vec3& v)
{
    VecKey k;
    for (int i = 0; i < 3; ++i) {
        const float f = v[i] + 0.0f; // -0 + 0 = +0
        std::memcpy(&k[i], &f, sizeof f);
    }
    return k;
}

// The averaging scans every corner around a vertex once per distinct face
// normal there: a fan of coplanar faces (a polygon of a million corners,
// triangulated) costs one scan, but a cone's apex with a million different
// face normals would cost 10^12 steps. Past this many steps in all (2-4 s
// here; a cone of 30 000 sides), the mesh is refused instead.
constexpr std::uint64_t kMaxScanSteps = 1'000'000'000;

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
    // The corners (3 face + k) at each welded vertex, in face order.
    std::vector<std::vector<std::uint32_t>> cornersOf(mesh.positions.size());
    for (std::size_t f = 0; f < faceCount; ++f) {
        const glm::uvec3 t = mesh.triangles[f];
        const glm::vec3 a = mesh.positions[t.x], b = mesh.positions[t.y], c = mesh.positions[t.z];
        faceNormal[f] = unitFaceNormal(a, b, c, glm::vec3(0.0f));
        angle[f] = {cornerAngle(a, b, c), cornerAngle(b, c, a), cornerAngle(c, a, b)};
        for (int k = 0; k < 3; ++k) cornersOf[weld[t[k]]].push_back(std::uint32_t(3 * f + std::size_t(k)));
    }
    const float cosCrease = std::cos(glm::radians(std::clamp(creaseDegrees, 0.0f, 180.0f)));

    // Corner c's normal: the angle-weighted sum of the normals of the faces
    // at its vertex w within the crease of its own face f (f always), each
    // face once per corner it has at w, times its corners at w.
    const auto cornerSum = [&](std::size_t w, std::size_t f) {
        glm::vec3 sum(0.0f);
        for (std::uint32_t corner : cornersOf[w]) {
            const std::size_t g = corner / 3;
            if (g != f && glm::dot(faceNormal[f], faceNormal[g]) < cosCrease) continue;
            const glm::uvec3 tg = mesh.triangles[g];
            for (int kg = 0; kg < 3; ++kg)
                if (weld[tg[kg]] == w) sum += angle[g][kg] * faceNormal[g];
        }
        return sum;
    };
    // That sum depends only on w and f's normal n when n passes its own
    // crease test (all but zero normals, or a crease of ~0): the faces taken
    // are then those within the crease of n, in the same order, for every
    // corner of that normal. Such corners are grouped and summed once.
    const auto sharesSum = [&](const glm::vec3& n) { return !(glm::dot(n, n) < cosCrease); };
    // A degenerate face's zero normal, under a crease below 90 degrees, needs
    // no scan: a finite normal's dot with it, 0, is below the crease's
    // cosine, so the sum is zero, or NaN if some face's normal is NaN (its
    // dot passes). Either way the corner gets the fallback normal below.
    const auto alone = [&](const glm::vec3& n) { return cosCrease > 0.0f && n == glm::vec3(0.0f); };

    // Per welded vertex, its corners' output vertices: corners whose
    // normals and positions compare equal share one ("classes", numbered
    // per vertex from classBase[w]). Each class keeps the normal of its
    // first corner in face order, the one the numbering below meets first.
    std::vector<std::uint32_t> classOf(3 * faceCount);
    std::vector<std::size_t> classBase(mesh.positions.size());
    std::vector<glm::vec3> classNormal;
    std::vector<glm::vec3> normalOf; // per corner of the vertex at hand
    std::vector<std::pair<VecKey, std::uint32_t>> byNormal;
    std::vector<std::tuple<VecKey, VecKey, std::uint32_t>> byVertex;
    std::uint64_t steps = 0;
    for (std::size_t w = 0; w < cornersOf.size(); ++w) {
        classBase[w] = classNormal.size();
        const std::vector<std::uint32_t>& corners = cornersOf[w];
        if (corners.empty()) continue;
        const std::size_t count = corners.size();
        normalOf.assign(count, glm::vec3(0.0f));
        byNormal.clear();
        std::uint64_t scans = 0;
        for (std::uint32_t i = 0; i < count; ++i) {
            const glm::vec3& n = faceNormal[corners[i] / 3];
            if (sharesSum(n)) byNormal.push_back({keyOf(n), i});
            else scans += !alone(n);
        }
        std::sort(byNormal.begin(), byNormal.end());
        for (std::size_t i = 0; i < byNormal.size(); ++i) scans += i == 0 || byNormal[i].first != byNormal[i - 1].first;
        steps += scans * count;
        if (steps > kMaxScanSteps)
            throw Error("averaged normals: vertex " + std::to_string(w) + " has " + std::to_string(count) +
                        " face corners with " + std::to_string(scans) +
                        " different face normals, too many to average (give the mesh its own normals)");
        const auto finish = [&](std::uint32_t i, const glm::vec3& sum) {
            const glm::vec3& own = faceNormal[corners[i] / 3];
            const float len = glm::length(sum);
            glm::vec3 n = len > 0.0f ? sum / len : own;
            if (!(glm::length(n) > 0.0f)) n = {0.0f, 0.0f, 1.0f}; // a degenerate face alone
            normalOf[i] = n;
        };
        for (std::size_t i = 0; i < byNormal.size();) {
            const glm::vec3 sum = cornerSum(w, corners[byNormal[i].second] / 3);
            std::size_t j = i;
            for (; j < byNormal.size() && byNormal[j].first == byNormal[i].first; ++j) finish(byNormal[j].second, sum);
            i = j;
        }
        for (std::uint32_t i = 0; i < count; ++i) {
            const glm::vec3& n = faceNormal[corners[i] / 3];
            if (!sharesSum(n)) finish(i, alone(n) ? glm::vec3(0.0f) : cornerSum(w, corners[i] / 3));
        }

        byVertex.clear();
        for (std::uint32_t i = 0; i < count; ++i) {
            const std::uint32_t c = corners[i];
            byVertex.emplace_back(keyOf(normalOf[i]), keyOf(mesh.positions[mesh.triangles[c / 3][c % 3]]), i);
        }
        std::sort(byVertex.begin(), byVertex.end()); // a class's corners in face order
        for (std::size_t i = 0; i < count; ++i) {
            const auto& [n, p, k] = byVertex[i];
            if (i == 0 || n != std::get<0>(byVertex[i - 1]) || p != std::get<1>(byVertex[i - 1]))
                classNormal.push_back(normalOf[k]);
            classOf[corners[k]] = std::uint32_t(classNormal.size() - 1 - classBase[w]);
        }
    }

    // Output vertices numbered in order of first use, face by face.
    std::vector<std::uint32_t> indexOfClass(classNormal.size(), ~0u);
    std::vector<glm::vec3> positions, normals;
    std::vector<glm::uvec3> triangles(faceCount);
    for (std::size_t f = 0; f < faceCount; ++f) {
        for (int k = 0; k < 3; ++k) {
            const unsigned original = mesh.triangles[f][k];
            const std::size_t cls = classBase[weld[original]] + classOf[3 * f + std::size_t(k)];
            if (indexOfClass[cls] == ~0u) {
                indexOfClass[cls] = std::uint32_t(positions.size());
                positions.push_back(mesh.positions[original]);
                normals.push_back(classNormal[cls]);
            }
            triangles[f][k] = indexOfClass[cls];
        }
    }
    mesh.positions = std::move(positions);
    mesh.normals = std::move(normals);
    mesh.triangles = std::move(triangles);
}

} // namespace phongrast

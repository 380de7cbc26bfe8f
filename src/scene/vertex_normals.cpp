#include "phongrast/vertex_normals.h"

#include "geometry/face_normal.h"
#include "phongrast/error.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <map>
#include <string>
#include <tuple>
#include <vector>

namespace phongrast {
namespace {

// The angle at p between its edges to a and b, 0 for a zero-length edge.
// atan2 of sine and cosine (both scaled by |u| |v|) rather than acos of the
// cosine: acos loses the small angles of slivers (below ~3e-4 radians the
// float cosine is 1), and a fan of them around one vertex would weigh 0.
float cornerAngle(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b)
{
    const glm::vec3 u = a - p, v = b - p;
    if (!(glm::length(u) > 0.0f && glm::length(v) > 0.0f)) return 0.0f;
    return std::atan2(glm::length(glm::cross(u, v)), glm::dot(u, v));
}

// A vector's bits with -0 made +0: for vectors without NaN, keys are equal
// exactly when the vectors compare equal with float ==. (A face normal can be
// NaN, for a triangle whose cross product overflows; such normals group by
// their bits, which is exact too: a NaN normal takes every face, see below.)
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

// The averaging makes one pass over a vertex's corners per sum it needs,
// and a vertex needs one sum per distinct face normal there unless all its
// faces lie within the crease of one another. A cone's apex with a million
// different face normals would take 10^12 steps: past kMaxScanSteps in a
// mesh (2-4 s here, a cone of ~30 000 sides), the mesh is refused instead.
// Vertices of at most kSmallVertex corners are not counted: their cost is
// linear in the mesh, however big.
constexpr std::uint64_t kMaxScanSteps = 1'000'000'000;
constexpr std::size_t kSmallVertex = 64;

// The mesh welded (vertices at identical positions are one), with what the
// averaging reads of each face and each welded vertex's corners.
struct Corners {
    std::vector<unsigned> weld;              // per position: its welded vertex (the first at its position)
    std::vector<glm::vec3> faceNormal;       // per face: unit; 0 without area; 0 or NaN if its cross product overflows
    std::vector<glm::vec3> angle;            // per face: its angle at corners 0, 1, 2
    std::vector<std::vector<std::uint32_t>> at; // per welded vertex: its corners, 3 face + k, in face order
};

Corners collectCorners(const Mesh& mesh)
{
    const std::size_t faceCount = mesh.triangles.size();
    if (faceCount > std::numeric_limits<std::uint32_t>::max() / 3)
        throw Error("averaged normals: " + std::to_string(faceCount) + " triangles are more than 32-bit corner numbers hold");
    Corners c;
    c.weld.resize(mesh.positions.size());
    {
        std::map<std::tuple<float, float, float>, unsigned> first;
        for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
            const glm::vec3& p = mesh.positions[i];
            c.weld[i] = first.emplace(std::make_tuple(p.x, p.y, p.z), unsigned(i)).first->second;
        }
    }
    c.faceNormal.resize(faceCount);
    c.angle.resize(faceCount);
    c.at.resize(mesh.positions.size());
    for (std::size_t f = 0; f < faceCount; ++f) {
        const glm::uvec3 t = mesh.triangles[f];
        const glm::vec3 a = mesh.positions[t.x], b = mesh.positions[t.y], p = mesh.positions[t.z];
        c.faceNormal[f] = unitFaceNormal(a, b, p, glm::vec3(0.0f));
        c.angle[f] = {cornerAngle(a, b, p), cornerAngle(b, p, a), cornerAngle(p, a, b)};
        for (int k = 0; k < 3; ++k) c.at[c.weld[t[k]]].push_back(std::uint32_t(3 * f + std::size_t(k)));
    }
    return c;
}

// How the corners of one welded vertex get their sums.
class VertexSums {
public:
    VertexSums(const Mesh& mesh, const Corners& corners, float creaseDegrees)
        : mesh_(mesh), c_(corners), cosCrease_(std::cos(glm::radians(std::clamp(creaseDegrees, 0.0f, 180.0f))))
    {
    }

    // The definition: corner (f, k) at w sums the angle-weighted normals of
    // the faces at w within the crease of f's own normal (f itself always),
    // each face once per corner it has at w, times its corners at w.
    glm::vec3 scan(std::size_t w, std::size_t f) const
    {
        glm::vec3 sum(0.0f);
        for (std::uint32_t corner : c_.at[w]) {
            const std::size_t g = corner / 3;
            if (g != f && glm::dot(c_.faceNormal[f], c_.faceNormal[g]) < cosCrease_) continue;
            const glm::uvec3 tg = mesh_.triangles[g];
            for (int kg = 0; kg < 3; ++kg)
                if (c_.weld[tg[kg]] == w) sum += c_.angle[g][kg] * c_.faceNormal[g];
        }
        return sum;
    }

    // True when every face at w passes every other one's crease test, as
    // scan() computes it: then every corner sums every face, and one scan
    // serves them all (a smooth vertex; a flat fan in any plane, whose
    // normals differ by rounding; a cone's apex under a crease wider than
    // its opening). Shown without comparing every pair: all normals lie
    // within an angle a of their mean direction, so any two within 2a, and
    // the float dot of two unit-length (to 1e-6) normals 2a apart is at least
    // cos 2a - 1.2e-6 (lengths and rounding), checked with a margin.
    bool everyFaceTakesEveryOther(std::size_t w) const
    {
        const std::vector<std::uint32_t>& corners = c_.at[w];
        glm::dvec3 mean(0.0);
        for (std::uint32_t corner : corners) {
            const glm::dvec3 n(c_.faceNormal[corner / 3]);
            if (!(std::abs(glm::length(n) - 1.0) < 1e-6)) return false; // zero, NaN or inf: no bound
            mean += n;
        }
        const double meanLength = glm::length(mean);
        if (!(meanLength > 0.0)) return false;
        double leastCos = 1.0;
        for (std::uint32_t corner : corners) {
            const glm::dvec3 n(c_.faceNormal[corner / 3]);
            leastCos = std::min(leastCos, glm::dot(mean, n) / (meanLength * glm::length(n)));
        }
        return leastCos >= 0.0 && 2.0 * leastCos * leastCos - 1.0 - 1e-5 >= double(cosCrease_);
    }

    // Corners whose face normal passes its own crease test (all but zero
    // normals, or a crease of ~0) take the faces within the crease of that
    // normal, in the same order: one scan serves every such corner of one
    // normal at w.
    bool sharesSum(const glm::vec3& n) const { return !(glm::dot(n, n) < cosCrease_); }

    // A degenerate face's zero normal, under a crease below 90 degrees, needs
    // no scan: a finite normal's dot with it, 0, is below the crease's
    // cosine, so the sum is zero, or NaN if some face's normal is NaN (its
    // dot passes). Either way the corner gets the fallback normal.
    bool alone(const glm::vec3& n) const { return cosCrease_ > 0.0f && n == glm::vec3(0.0f); }

    // The scans that the corners of w need.
    std::uint64_t scansNeeded(std::size_t w, std::vector<VecKey>& keys) const
    {
        if (everyFaceTakesEveryOther(w)) return 1;
        keys.clear();
        std::uint64_t scans = 0;
        for (std::uint32_t corner : c_.at[w]) {
            const glm::vec3& n = c_.faceNormal[corner / 3];
            if (sharesSum(n)) keys.push_back(keyOf(n));
            else scans += !alone(n);
        }
        std::sort(keys.begin(), keys.end());
        return scans + std::uint64_t(std::unique(keys.begin(), keys.end()) - keys.begin());
    }

private:
    const Mesh& mesh_;
    const Corners& c_;
    float cosCrease_;
};

// Refuses (before any averaging) a mesh whose big vertices would need more
// than kMaxScanSteps, naming the costliest.
void checkWork(const Corners& c, const VertexSums& sums)
{
    std::uint64_t total = 0, worstCost = 0;
    std::size_t worst = 0, worstScans = 0;
    std::vector<VecKey> keys;
    for (std::size_t w = 0; w < c.at.size(); ++w) {
        const std::size_t count = c.at[w].size();
        if (count <= kSmallVertex) continue;
        const std::uint64_t scans = sums.scansNeeded(w, keys);
        const std::uint64_t cost = scans * count;
        total += cost;
        if (cost > worstCost) worstCost = cost, worst = w, worstScans = scans;
    }
    if (total > kMaxScanSteps)
        throw Error("averaged normals: too much work (" + std::to_string(total) + " steps, the limit is " +
                    std::to_string(kMaxScanSteps) + "); the most at vertex " + std::to_string(worst) + ", whose " +
                    std::to_string(c.at[worst].size()) + " face corners need " + std::to_string(worstScans) +
                    " separate sums, their faces' normals differing beyond the crease (give the mesh its own normals)");
}

// The normals of one welded vertex's corners (in Corners::at order), with
// the scratch space reused from vertex to vertex.
class CornerNormals {
public:
    CornerNormals(const Corners& corners, const VertexSums& sums) : c_(corners), sums_(sums) {}

    const std::vector<glm::vec3>& of(std::size_t w)
    {
        const std::vector<std::uint32_t>& corners = c_.at[w];
        normals_.resize(corners.size());
        if (sums_.everyFaceTakesEveryOther(w)) {
            const glm::vec3 sum = sums_.scan(w, corners[0] / 3);
            for (std::uint32_t i = 0; i < corners.size(); ++i) finish(w, i, sum);
            return normals_;
        }
        byNormal_.clear();
        for (std::uint32_t i = 0; i < corners.size(); ++i) {
            const glm::vec3& n = c_.faceNormal[corners[i] / 3];
            if (sums_.sharesSum(n)) byNormal_.push_back({keyOf(n), i});
            else finish(w, i, sums_.alone(n) ? glm::vec3(0.0f) : sums_.scan(w, corners[i] / 3));
        }
        std::sort(byNormal_.begin(), byNormal_.end());
        for (std::size_t i = 0; i < byNormal_.size();) {
            const glm::vec3 sum = sums_.scan(w, corners[byNormal_[i].second] / 3);
            std::size_t j = i;
            for (; j < byNormal_.size() && byNormal_[j].first == byNormal_[i].first; ++j) finish(w, byNormal_[j].second, sum);
            i = j;
        }
        return normals_;
    }

private:
    // The unit sum, or the corner's face normal for a zero (or NaN) sum, or
    // +Z for a degenerate face alone.
    void finish(std::size_t w, std::uint32_t i, const glm::vec3& sum)
    {
        const glm::vec3& own = c_.faceNormal[c_.at[w][i] / 3];
        const float len = glm::length(sum);
        glm::vec3 n = len > 0.0f ? sum / len : own;
        if (!(glm::length(n) > 0.0f)) n = {0.0f, 0.0f, 1.0f};
        normals_[i] = n;
    }

    const Corners& c_;
    const VertexSums& sums_;
    std::vector<glm::vec3> normals_;
    std::vector<std::pair<VecKey, std::uint32_t>> byNormal_;
};

// The output vertices: per welded vertex, corners whose normals,
// positions and colours (when the mesh has them) compare equal share one ("classes", numbered per vertex from
// base[w]), which keeps the normal of its first corner in face order, the
// one the numbering in computeVertexNormals meets first.
struct CornerClasses {
    std::vector<std::uint32_t> of;   // per corner: its class within its vertex
    std::vector<std::size_t> base;   // per welded vertex
    std::vector<glm::vec3> normal;   // per class
};

CornerClasses classifyCorners(const Mesh& mesh, const Corners& c, const VertexSums& sums)
{
    CornerClasses classes;
    classes.of.resize(3 * mesh.triangles.size());
    classes.base.resize(c.at.size());
    CornerNormals normals(c, sums);
    std::vector<std::tuple<VecKey, VecKey, VecKey, std::uint32_t>> byVertex;
    const bool colored = !mesh.colors.empty();
    for (std::size_t w = 0; w < c.at.size(); ++w) {
        classes.base[w] = classes.normal.size();
        const std::vector<std::uint32_t>& corners = c.at[w];
        if (corners.empty()) continue;
        const std::vector<glm::vec3>& normalOf = normals.of(w);
        byVertex.clear();
        for (std::uint32_t i = 0; i < corners.size(); ++i) {
            const std::uint32_t corner = corners[i];
            const unsigned original = mesh.triangles[corner / 3][corner % 3];
            byVertex.emplace_back(keyOf(normalOf[i]), keyOf(mesh.positions[original]),
                                  keyOf(colored ? mesh.colors[original] : glm::vec3(0.0f)), i);
        }
        std::sort(byVertex.begin(), byVertex.end()); // a class's corners in face order
        for (std::size_t i = 0; i < byVertex.size(); ++i) {
            const auto& [n, p, rgb, k] = byVertex[i];
            if (i == 0 || n != std::get<0>(byVertex[i - 1]) || p != std::get<1>(byVertex[i - 1]) ||
                rgb != std::get<2>(byVertex[i - 1]))
                classes.normal.push_back(normalOf[k]);
            classes.of[corners[k]] = std::uint32_t(classes.normal.size() - 1 - classes.base[w]);
        }
    }
    return classes;
}

} // namespace

void computeVertexNormals(Mesh& mesh, float creaseDegrees)
{
    const Corners c = collectCorners(mesh);
    const VertexSums sums(mesh, c, creaseDegrees);
    checkWork(c, sums);
    const CornerClasses classes = classifyCorners(mesh, c, sums);

    // Output vertices numbered in order of first use, face by face.
    const std::size_t faceCount = mesh.triangles.size();
    std::vector<std::uint32_t> indexOfClass(classes.normal.size(), ~0u);
    std::vector<glm::vec3> positions, normals, colors;
    std::vector<glm::uvec3> triangles(faceCount);
    for (std::size_t f = 0; f < faceCount; ++f) {
        for (int k = 0; k < 3; ++k) {
            const unsigned original = mesh.triangles[f][k];
            const std::size_t cls = classes.base[c.weld[original]] + classes.of[3 * f + std::size_t(k)];
            if (indexOfClass[cls] == ~0u) {
                indexOfClass[cls] = std::uint32_t(positions.size());
                positions.push_back(mesh.positions[original]);
                normals.push_back(classes.normal[cls]);
                if (!mesh.colors.empty()) colors.push_back(mesh.colors[original]);
            }
            triangles[f][k] = indexOfClass[cls];
        }
    }
    mesh.positions = std::move(positions);
    mesh.normals = std::move(normals);
    mesh.colors = std::move(colors);
    mesh.triangles = std::move(triangles);
}

} // namespace phongrast

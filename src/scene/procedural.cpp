#include "phongrast/procedural.h"

#include "phongrast/error.h"
#include "scene/load_context.h"
#include "scene/quick_look.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace phongrast {
namespace {

// Generous but bounded: beyond this a typo (sphere:1e12) would exhaust memory.
constexpr long long kMaxProceduralCount = 20'000'000;

constexpr double kPi = 3.14159265358979323846;

glm::vec3 toFloat(double x, double y, double z) { return {float(x), float(y), float(z)}; }

// The rings of sphere:N (r, with 2r segments each) and of torus:N (V, with
// U = 2V segments around the tube's centre line).
long long sphereRings(long long n) { return std::max(2LL, std::llround((1.0 + std::sqrt(1.0 + double(n))) / 2.0)); }
long long torusRings(long long n) { return std::max(3LL, std::llround(std::sqrt(double(n) / 4.0))); }

} // namespace

Mesh makeSphere(long long n)
{
    const long long r = sphereRings(n);
    const long long s = 2 * r;
    Mesh m;
    m.name = "sphere:" + std::to_string(n);
    m.positions.reserve(std::size_t(2 + (r - 1) * s));
    m.positions.push_back({0.0f, 1.0f, 0.0f});
    for (long long j = 1; j <= r - 1; ++j)
        for (long long i = 0; i < s; ++i) {
            const double theta = kPi * double(j) / double(r), phi = 2.0 * kPi * double(i) / double(s);
            m.positions.push_back(toFloat(std::sin(theta) * std::cos(phi), std::cos(theta),
                                          std::sin(theta) * std::sin(phi)));
        }
    m.positions.push_back({0.0f, -1.0f, 0.0f});
    m.normals = m.positions;
    const auto v = [s](long long j, long long i) { return unsigned(1 + (j - 1) * s + (i % s)); };
    const unsigned south = unsigned(m.positions.size() - 1);
    m.triangles.reserve(std::size_t(4 * r * (r - 1)));
    for (long long i = 0; i < s; ++i) m.triangles.push_back({0u, v(1, i + 1), v(1, i)});
    for (long long j = 1; j <= r - 2; ++j)
        for (long long i = 0; i < s; ++i) {
            m.triangles.push_back({v(j, i), v(j, i + 1), v(j + 1, i + 1)});
            m.triangles.push_back({v(j, i), v(j + 1, i + 1), v(j + 1, i)});
        }
    for (long long i = 0; i < s; ++i) m.triangles.push_back({v(r - 1, i), v(r - 1, i + 1), south});
    m.material = quickLookMaterial();
    return m;
}

Mesh makeTorus(long long n)
{
    const long long V = torusRings(n);
    const long long U = 2 * V;
    const double c60 = std::cos(kPi / 3.0), s60 = std::sin(kPi / 3.0);
    Mesh m;
    m.name = "torus:" + std::to_string(n);
    m.positions.reserve(std::size_t(U * V));
    m.normals.reserve(std::size_t(U * V));
    for (long long i = 0; i < U; ++i)
        for (long long j = 0; j < V; ++j) {
            const double phi = 2.0 * kPi * double(i) / double(U), theta = 2.0 * kPi * double(j) / double(V);
            const double nx = std::cos(theta) * std::cos(phi), ny = std::sin(theta),
                         nz = std::cos(theta) * std::sin(phi);
            const double px = std::cos(phi) + 0.4 * nx, py = 0.4 * ny, pz = std::sin(phi) + 0.4 * nz;
            m.positions.push_back(toFloat(px, py * c60 - pz * s60, py * s60 + pz * c60));
            m.normals.push_back(toFloat(nx, ny * c60 - nz * s60, ny * s60 + nz * c60));
        }
    const auto v = [U, V](long long i, long long j) { return unsigned((i % U) * V + (j % V)); };
    m.triangles.reserve(std::size_t(4 * V * V));
    const auto add = [&m](glm::uvec3 t) {
        const glm::vec3 a = m.positions[t.x], b = m.positions[t.y], c = m.positions[t.z];
        const glm::vec3 sum = m.normals[t.x] + m.normals[t.y] + m.normals[t.z];
        if (glm::dot(glm::cross(b - a, c - a), sum) < 0.0f) std::swap(t.y, t.z);
        m.triangles.push_back(t);
    };
    for (long long i = 0; i < U; ++i)
        for (long long j = 0; j < V; ++j) {
            add({v(i, j), v(i + 1, j), v(i + 1, j + 1)});
            add({v(i, j), v(i + 1, j + 1), v(i, j + 1)});
        }
    m.material = quickLookMaterial();
    return m;
}

Mesh makeQuads(long long k, int width, int height)
{
    const double tan225 = std::tan(kPi / 8.0), d = 1.0 / std::sin(kPi / 8.0);
    const double aspect = double(width) / double(height);
    Mesh m;
    m.name = "quads:" + std::to_string(k);
    for (long long i = 0; i < k; ++i) {
        const double f = k == 1 ? 0.5 : double(i) / double(k - 1);
        const double z = f - 0.5;
        const double h = (0.98 - 0.08 * f) * (d - z) * tan225, w = h * aspect;
        m.positions.push_back(toFloat(-w, -h, z));
        m.positions.push_back(toFloat(+w, -h, z));
        m.positions.push_back(toFloat(+w, +h, z));
        m.positions.push_back(toFloat(-w, +h, z));
        const unsigned b = unsigned(4 * i);
        m.triangles.push_back({b, b + 1, b + 2});
        m.triangles.push_back({b, b + 2, b + 3});
    }
    m.normals.assign(m.positions.size(), glm::vec3(0.0f, 0.0f, 1.0f));
    m.material = quickLookMaterial();
    return m;
}

namespace {

enum class Kind { Sphere, Torus, Quads };

// "kind:N" parsed; nullopt when name is not procedural.
std::optional<std::pair<Kind, long long>> parseProcedural(const std::string& name)
{
    const auto colon = name.find(':');
    if (colon == std::string::npos) return std::nullopt;
    const std::string kind = name.substr(0, colon), count = name.substr(colon + 1);
    if (kind != "sphere" && kind != "torus" && kind != "quads") return std::nullopt;
    long long n = 0;
    std::size_t used = 0;
    try {
        n = std::stoll(count, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used == 0 || used != count.size() || n < 1 || n > kMaxProceduralCount)
        throw Error("procedural scene '" + name + "': the count must be a whole number from 1 to " +
                    std::to_string(kMaxProceduralCount));
    return std::pair(kind == "sphere" ? Kind::Sphere : kind == "torus" ? Kind::Torus : Kind::Quads, n);
}

} // namespace

std::optional<GeometryCount> proceduralCount(const std::string& name)
{
    const auto parsed = parseProcedural(name);
    if (!parsed) return std::nullopt;
    const auto [kind, n] = *parsed;
    std::uint64_t vertices = 0, triangles = 0;
    if (kind == Kind::Sphere) {
        const std::uint64_t r = std::uint64_t(sphereRings(n));
        vertices = 2 + (r - 1) * 2 * r;
        triangles = 4 * r * (r - 1);
    } else if (kind == Kind::Torus) {
        const std::uint64_t v = std::uint64_t(torusRings(n));
        vertices = 2 * v * v;
        triangles = 4 * v * v;
    } else {
        vertices = 4 * std::uint64_t(n);
        triangles = 2 * std::uint64_t(n);
    }
    return GeometryCount{vertices, vertices, triangles}; // every procedural mesh has normals
}

std::optional<Scene> makeProceduralScene(const std::string& name, int width, int height)
{
    const auto parsed = parseProcedural(name);
    if (!parsed) return std::nullopt;
    const auto [kind, n] = *parsed;
    Scene scene;
    if (kind == Kind::Sphere) scene.meshes.push_back(makeSphere(n));
    else if (kind == Kind::Torus) scene.meshes.push_back(makeTorus(n));
    else {
        scene.meshes.push_back(makeQuads(n, width, height));
        scene.quickLookSphere = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f); // fitted to the unit sphere
    }
    return scene;
}

// ---- pieces: a range of triangles made alone --------------------------------
//
// Each kind as functions of a vertex or triangle number, with makeSphere's,
// makeTorus's and makeQuads's arithmetic term for term (the tests compare a
// piece with the same range cut from the whole mesh, bit for bit).

namespace {

struct SphereMaker {
    long long r, s;
    explicit SphereMaker(long long n) : r(sphereRings(n)), s(2 * r) {}
    std::uint64_t vertices() const { return std::uint64_t(2 + (r - 1) * s); }
    std::uint64_t triangles() const { return std::uint64_t(4 * r * (r - 1)); }
    glm::vec3 position(std::uint64_t v) const
    {
        if (v == 0) return {0.0f, 1.0f, 0.0f};
        if (v == vertices() - 1) return {0.0f, -1.0f, 0.0f};
        const long long j = 1 + (long long)(v - 1) / s, i = (long long)(v - 1) % s;
        const double theta = kPi * double(j) / double(r), phi = 2.0 * kPi * double(i) / double(s);
        return toFloat(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
    }
    glm::vec3 normal(std::uint64_t v) const { return position(v); } // m.normals = m.positions
    glm::uvec3 triangle(std::uint64_t t) const
    {
        const auto v = [this](long long j, long long i) { return unsigned(1 + (j - 1) * s + (i % s)); };
        const std::uint64_t cap = std::uint64_t(s), band = 2 * std::uint64_t(s) * std::uint64_t(r - 2);
        if (t < cap) return {0u, v(1, (long long)t + 1), v(1, (long long)t)};
        if (t < cap + band) {
            const long long k = (long long)(t - cap), j = 1 + k / (2 * s), i = (k % (2 * s)) / 2;
            if (k % 2 == 0) return {v(j, i), v(j, i + 1), v(j + 1, i + 1)};
            return {v(j, i), v(j + 1, i + 1), v(j + 1, i)};
        }
        const long long i = (long long)(t - cap - band);
        return {v(r - 1, i), v(r - 1, i + 1), unsigned(vertices() - 1)};
    }
};

struct TorusMaker {
    long long V, U;
    explicit TorusMaker(long long n) : V(torusRings(n)), U(2 * V) {}
    std::uint64_t vertices() const { return std::uint64_t(U * V); }
    std::uint64_t triangles() const { return std::uint64_t(2 * U * V); }
    // Position (normal == false) or normal of vertex i V + j.
    glm::vec3 make(std::uint64_t vertex, bool normal) const
    {
        const long long i = (long long)vertex / V, j = (long long)vertex % V;
        const double c60 = std::cos(kPi / 3.0), s60 = std::sin(kPi / 3.0);
        const double phi = 2.0 * kPi * double(i) / double(U), theta = 2.0 * kPi * double(j) / double(V);
        const double nx = std::cos(theta) * std::cos(phi), ny = std::sin(theta), nz = std::cos(theta) * std::sin(phi);
        if (normal) return toFloat(nx, ny * c60 - nz * s60, ny * s60 + nz * c60);
        const double px = std::cos(phi) + 0.4 * nx, py = 0.4 * ny, pz = std::sin(phi) + 0.4 * nz;
        return toFloat(px, py * c60 - pz * s60, py * s60 + pz * c60);
    }
    glm::vec3 position(std::uint64_t v) const { return make(v, false); }
    glm::vec3 normal(std::uint64_t v) const { return make(v, true); }
    glm::uvec3 triangle(std::uint64_t t) const
    {
        const auto v = [this](long long i, long long j) { return unsigned((i % U) * V + (j % V)); };
        const long long cell = (long long)(t / 2), i = cell / V, j = cell % V;
        glm::uvec3 tri = t % 2 == 0 ? glm::uvec3(v(i, j), v(i + 1, j), v(i + 1, j + 1))
                                    : glm::uvec3(v(i, j), v(i + 1, j + 1), v(i, j + 1));
        // makeTorus's add(): wound to face along its normals.
        const glm::vec3 a = position(tri.x), b = position(tri.y), c = position(tri.z);
        const glm::vec3 sum = normal(tri.x) + normal(tri.y) + normal(tri.z);
        if (glm::dot(glm::cross(b - a, c - a), sum) < 0.0f) std::swap(tri.y, tri.z);
        return tri;
    }
};

struct QuadsMaker {
    long long k;
    double aspect;
    QuadsMaker(long long count, int width, int height) : k(count), aspect(double(width) / double(height)) {}
    std::uint64_t vertices() const { return std::uint64_t(4 * k); }
    std::uint64_t triangles() const { return std::uint64_t(2 * k); }
    glm::vec3 position(std::uint64_t v) const
    {
        const double tan225 = std::tan(kPi / 8.0), d = 1.0 / std::sin(kPi / 8.0);
        const long long i = (long long)v / 4;
        const double f = k == 1 ? 0.5 : double(i) / double(k - 1);
        const double z = f - 0.5;
        const double h = (0.98 - 0.08 * f) * (d - z) * tan225, w = h * aspect;
        switch (v % 4) {
        case 0: return toFloat(-w, -h, z);
        case 1: return toFloat(+w, -h, z);
        case 2: return toFloat(+w, +h, z);
        default: return toFloat(-w, +h, z);
        }
    }
    glm::vec3 normal(std::uint64_t) const { return {0.0f, 0.0f, 1.0f}; }
    glm::uvec3 triangle(std::uint64_t t) const
    {
        const unsigned b = unsigned(4 * (t / 2));
        return t % 2 == 0 ? glm::uvec3(b, b + 1, b + 2) : glm::uvec3(b, b + 2, b + 3);
    }
};

// Triangles first .. first + count - 1 of maker's mesh, vertices in order of
// first use (as mpi::makeShare's cut). A range of triangles uses a band of
// vertex numbers (for a torus's last ring, one that wraps to the first), so
// the renumbering is a table over that band, 4 bytes a vertex, and the
// arrays are made at their final size.
template <class Maker> void makePiece(const Maker& maker, std::uint64_t first, std::uint64_t count, Mesh& m)
{
    if (count == 0) return;
    m.triangles.resize(std::size_t(count));
    std::uint32_t lo = std::numeric_limits<std::uint32_t>::max(), hi = 0;
    for (std::uint64_t t = 0; t < count; ++t) {
        const glm::uvec3 tri = maker.triangle(first + t);
        m.triangles[std::size_t(t)] = tri;
        lo = std::min({lo, tri.x, tri.y, tri.z});
        hi = std::max({hi, tri.x, tri.y, tri.z});
    }
    constexpr std::uint32_t kUnused = std::numeric_limits<std::uint32_t>::max();
    std::vector<std::uint32_t> renumbered(std::size_t(hi - lo) + 1, kUnused);
    std::uint32_t used = 0;
    for (glm::uvec3& tri : m.triangles)
        for (int k = 0; k < 3; ++k) {
            std::uint32_t& r = renumbered[tri[k] - lo];
            if (r == kUnused) r = used++;
            tri[k] = r;
        }
    m.positions.resize(used);
    m.normals.resize(used);
    for (std::size_t i = 0; i < renumbered.size(); ++i)
        if (const std::uint32_t r = renumbered[i]; r != kUnused) {
            m.positions[r] = maker.position(lo + i);
            m.normals[r] = maker.normal(lo + i);
        }
}

template <class Maker> glm::vec4 sphereOfMaker(const Maker& maker)
{
    return boundingSphereOfMade(maker.vertices(), [&](std::uint64_t first, std::size_t n, glm::vec3* out) {
        for (std::size_t i = 0; i < n; ++i) out[i] = maker.position(first + i);
    });
}

} // namespace

std::optional<std::uint64_t> proceduralTriangles(const std::string& name)
{
    const std::optional<GeometryCount> count = proceduralCount(name);
    if (!count) return std::nullopt;
    return count->triangles;
}

std::optional<Scene> makeProceduralPiece(const std::string& name, int width, int height, std::uint64_t first,
                                         std::uint64_t count)
{
    const auto parsed = parseProcedural(name);
    if (!parsed) return std::nullopt;
    const auto [kind, n] = *parsed;
    const std::uint64_t total = proceduralCount(name)->triangles;
    if (first > total || count > total - first)
        throw Error("procedural scene '" + name + "': triangles " + std::to_string(first) + " .. " +
                    std::to_string(first + count) + " (exclusive) are not all among its " + std::to_string(total));
    Mesh m;
    m.name = (kind == Kind::Sphere ? "sphere:" : kind == Kind::Torus ? "torus:" : "quads:") + std::to_string(n);
    m.material = quickLookMaterial();
    Scene scene;
    if (kind == Kind::Sphere) {
        const SphereMaker maker(n);
        makePiece(maker, first, count, m);
        scene.quickLookSphere = sphereOfMaker(maker);
    } else if (kind == Kind::Torus) {
        const TorusMaker maker(n);
        makePiece(maker, first, count, m);
        scene.quickLookSphere = sphereOfMaker(maker);
    } else {
        makePiece(QuadsMaker(n, width, height), first, count, m);
        scene.quickLookSphere = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f); // as makeProceduralScene
    }
    scene.meshes.push_back(std::move(m));
    return scene;
}

} // namespace phongrast

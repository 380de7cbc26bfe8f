#include "phongrast/procedural.h"

#include "phongrast/error.h"
#include "scene/load_context.h"
#include "scene/quick_look.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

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

} // namespace phongrast

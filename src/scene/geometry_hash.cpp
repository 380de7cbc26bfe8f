#include "scene/geometry_hash.h"

#include <cstring>

namespace phongrast {
namespace {

constexpr std::uint64_t kMultiplier = 0x9e3779b97f4a7c15ull; // 2^64 / golden ratio, odd

std::uint64_t mix(std::uint64_t h, std::uint64_t word)
{
    h ^= word;
    h *= kMultiplier;
    return h ^ (h >> 29);
}

// Four independent lanes over 32-byte steps (a single multiply chain would
// wait for each product), then the tail and the length.
std::uint64_t hashBytes(const unsigned char* p, std::size_t n, std::uint64_t seed)
{
    std::uint64_t lane[4] = {seed, seed ^ 1, seed ^ 2, seed ^ 3};
    std::size_t i = 0;
    for (; i + 32 <= n; i += 32)
        for (int k = 0; k < 4; ++k) {
            std::uint64_t w;
            std::memcpy(&w, p + i + 8 * k, 8);
            lane[k] = mix(lane[k], w);
        }
    std::uint64_t h = mix(mix(mix(mix(seed, lane[0]), lane[1]), lane[2]), lane[3]);
    for (; i < n; ++i) h = mix(h, p[i]);
    return mix(h, n);
}

} // namespace

std::uint64_t geometryHash(const Mesh& mesh)
{
    const auto* positions = reinterpret_cast<const unsigned char*>(mesh.positions.data());
    const auto* triangles = reinterpret_cast<const unsigned char*>(mesh.triangles.data());
    const std::uint64_t h = hashBytes(positions, mesh.positions.size() * sizeof(glm::vec3), 0x70686f6e67ull);
    const std::uint64_t g = hashBytes(triangles, mesh.triangles.size() * sizeof(glm::uvec3), h);
    if (mesh.colors.empty()) return g; // the hash of a mesh without colours is what it always was
    const auto* colors = reinterpret_cast<const unsigned char*>(mesh.colors.data());
    return hashBytes(colors, mesh.colors.size() * sizeof(glm::vec3), g ^ 0x636f6c6f7572ull);
}

} // namespace phongrast

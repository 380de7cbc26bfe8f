// Random triangle soups for comparing renderers: triangles of a size class
// (in NDC units) at random depths w in [0.1, 4], random normals, both
// windings, seen by a camera at the origin looking down -Z.
#pragma once

#include "phongrast/scene.h"

#include <glm/glm.hpp>

#include <cmath>
#include <random>

namespace phongrast::testing {

inline Scene randomSoup(unsigned seed, int count, float sizeNdc, int width, int height)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f), wDist(0.1f, 4.0f);
    const float fovy = 60.0f, tanHalf = std::tan(glm::radians(fovy) * 0.5f), aspect = float(width) / float(height);
    Scene scene;
    Mesh m;
    m.name = "soup";
    for (int t = 0; t < count; ++t) {
        const glm::vec2 centre(unit(rng) * 1.1f, unit(rng) * 1.1f);
        for (int k = 0; k < 3; ++k) {
            const glm::vec2 ndc = centre + glm::vec2(unit(rng), unit(rng)) * sizeNdc;
            const float w = wDist(rng);
            m.positions.push_back({ndc.x * w * tanHalf * aspect, ndc.y * w * tanHalf, -w});
            glm::vec3 n(unit(rng), unit(rng), unit(rng) + 1.5f); // mostly facing the viewer
            m.normals.push_back(glm::normalize(n));
        }
        m.triangles.push_back({unsigned(3 * t), unsigned(3 * t + 1), unsigned(3 * t + 2)});
    }
    m.material.ke = {0.02f, 0.0f, 0.01f};
    m.material.ka = {0.2f, 0.1f, 0.1f};
    m.material.kd = {0.7f, 0.5f, 0.3f};
    m.material.ks = {0.5f, 0.6f, 0.7f};
    m.material.n = 48.0f;
    scene.meshes.push_back(m);
    Camera c;
    c.eye = {0, 0, 0};
    c.target = {0, 0, -1};
    c.up = {0, 1, 0};
    c.fovyDegrees = fovy;
    c.near = 0.05f;
    c.far = 10.0f;
    scene.camera = c;
    Lighting l;
    l.ambient = glm::vec3(0.15f);
    l.points.push_back({{1.0f, 1.5f, 0.5f}, {1.0f, 0.9f, 0.8f}, 1.0f, 0.1f, 0.05f, Space::World});
    l.points.push_back({{-2.0f, -0.5f, -1.0f}, {0.3f, 0.4f, 0.9f}, 0.5f, 0.0f, 0.2f, Space::World});
    l.directionals.push_back({glm::normalize(glm::vec3(-1, 1, 1)), {0.25f, 0.3f, 0.45f}, Space::World});
    scene.lighting = l;
    return scene;
}

// Gives every mesh of the scene random vertex colours in [0, 1] (its kd = ka
// per vertex), keeping its material's ke, ks and n.
inline void addRandomColors(Scene& scene, unsigned seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> channel(0.0f, 1.0f);
    for (Mesh& m : scene.meshes) {
        m.colors.resize(m.positions.size());
        for (glm::vec3& c : m.colors) c = {channel(rng), channel(rng), channel(rng)};
    }
}

} // namespace phongrast::testing

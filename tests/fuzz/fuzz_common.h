// What the libFuzzer harnesses share (tests/fuzz/README.md): loading through
// the in-memory entry point under a budget small enough for libFuzzer's
// memory limit, the invariants every loaded mesh must meet, and a small
// render of what loaded.
//
// A harness aborts (a finding) on a sanitizer report, a crash, an exception
// other than phongrast::Error, or a broken invariant; an Error is the
// expected answer to most inputs.
#pragma once

#include "phongrast/error.h"
#include "phongrast/load_scene.h"
#include "phongrast/render.h"
#include "phongrast/renderer.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace phongrast::fuzz {

// Budgets for fuzzing: a few MB of scene per input keeps each execution
// fast; the code that enforces the budget is the same for any limits.
inline LoadOptions loadOptions()
{
    LoadOptions o;
    o.limits.maxTriangles = 200'000;
    o.limits.maxVertices = 200'000;
    o.limits.maxBytes = 64u << 20;
    return o;
}

[[noreturn]] inline void finding(const std::string& what)
{
    std::fprintf(stderr, "FINDING: %s\n", what.c_str());
    std::fflush(stderr);
    std::abort();
}

// What load_scene.h promises of every mesh a loader returns.
inline void checkMeshes(const std::vector<Mesh>& meshes)
{
    for (std::size_t i = 0; i < meshes.size(); ++i) {
        const Mesh& m = meshes[i];
        const std::string where = "mesh " + std::to_string(i) + " '" + m.name + "': ";
        if (m.triangles.empty()) finding(where + "no triangles");
        if (!m.normals.empty() && m.normals.size() != m.positions.size())
            finding(where + std::to_string(m.normals.size()) + " normals for " + std::to_string(m.positions.size()) +
                    " positions");
        for (const glm::vec3& p : m.positions)
            if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) finding(where + "a position is not finite");
        for (const glm::vec3& n : m.normals)
            if (!(std::abs(glm::length(n) - 1.0f) < 1e-3f)) finding(where + "a normal is not of unit length");
        for (const glm::uvec3& t : m.triangles)
            for (int k = 0; k < 3; ++k)
                if (t[k] >= m.positions.size()) finding(where + "an index is out of range");
    }
}

// What loaded, drawn at 24x16 by the reference and the fast path (one
// thread), for memory errors on the way (the images are not compared here:
// a file may hold any finite coordinates; fuzz_soup compares). A scene the
// renderer refuses (a singular node matrix, say) is an Error, as it should be.
inline void drawSmall(const Scene& scene)
{
    RenderOptions o;
    o.width = 24;
    o.height = 16;
    o.threads = 1;
    o.tileWidth = o.tileHeight = 8;
    static Renderer renderer(o);
    try {
        Framebuffer fb;
        renderReference(scene, o, fb);
        renderer.render(scene, fb);
    } catch (const Error&) {
    }
}

// A mesh file through loadMeshFromMemory: checked, drawn; an Error is fine.
inline void loadMeshes(const std::string& bytes, const std::string& name, const FileResolver& resolver = nullptr)
{
    std::vector<Mesh> meshes;
    try {
        meshes = loadMeshFromMemory(bytes, name, resolver, loadOptions());
    } catch (const Error&) {
        return;
    }
    checkMeshes(meshes);
    Scene scene;
    scene.meshes = std::move(meshes);
    drawSmall(scene);
}

} // namespace phongrast::fuzz

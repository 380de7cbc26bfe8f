// What a PreparedScene holds (phongrast/prepared_scene.h), for the renderer
// that draws it.
#pragma once

#include "phongrast/prepared_scene.h"

#include <memory>
#include <mutex>
#include <optional>
#include <vector>

namespace phongrast {

struct PreparedMesh {
    MeshId id = 0;
    Mesh source; // as given
    // source with averaged normals, where it has none of its own and has
    // triangles; its name, model, material and shading follow source's.
    std::optional<Mesh> averaged;
    std::uint64_t geometryRevision = 0;

    const Mesh& drawn() const { return averaged ? *averaged : source; }
};

struct PreparedScene::Impl {
    // Owned one by one, so that removing a mesh moves pointers, not meshes.
    std::vector<std::unique_ptr<PreparedMesh>> meshes;
    MeshId nextId = 1;
    std::optional<Camera> camera;
    std::optional<Lighting> lighting;
    glm::vec3 background{0.0f};
    std::optional<glm::vec4> quickLookSphere;

    // The sphere the quick-look camera and lights are fitted to, when the
    // scene needs it (no camera or no lights): quickLookSphere, or the
    // bounding sphere of every vertex, fitted on first use after a change of
    // geometry or placement. Safe to call from concurrent frames.
    glm::vec4 sphere() const;
    void placementChanged() const; // forget the fitted sphere

    std::size_t indexOf(MeshId id) const; // Error when absent
    PreparedMesh& find(MeshId id) { return *meshes[indexOf(id)]; }
    const PreparedMesh& find(MeshId id) const { return *meshes[indexOf(id)]; }

private:
    mutable std::mutex sphereMutex_;
    mutable std::optional<glm::vec4> fittedSphere_;
};

struct PreparedSceneAccess {
    static const PreparedScene::Impl& of(const PreparedScene& scene) { return *scene.impl_; }
};

} // namespace phongrast

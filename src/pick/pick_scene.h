// The Embree scene the picker traces: one instance per mesh, over that mesh's
// own object-space BVH (PickMesh), with the mesh's model matrix as the
// instance transform. Instance geomID = object id = mesh index.
//
// Why instances rather than world-space copies: a change of a model matrix
// then costs one rtcSetGeometryTransform and a re-commit of the top level (a
// BVH over a handful of instances, microseconds), where world-space vertices
// would have to be transformed again and their BVH rebuilt (about a second for
// sphere:1000000 on two cores). The price is one more BVH level per ray and the
// ray's move into object space, a small fraction of a pick.
#pragma once

#include "pick/embree_device.h"
#include "pick/pick_mesh.h"

#include "phongrast/prepared_scene.h"

#include <memory>
#include <optional>
#include <span>
#include <utility>
#include <vector>

namespace phongrast {

// One mesh to mirror. A mesh of a PreparedScene comes with its id and
// geometry revision, which say whether its BVH can be kept; a plain Scene's
// mesh has none, and its arrays are compared with the copy instead.
struct PickSource {
    const Mesh* mesh; // validated; without normals, the picker averages them
    std::optional<std::pair<MeshId, std::uint64_t>> revision;
};

struct PickInstance {
    std::shared_ptr<const PickMesh> mesh; // null: the mesh has no triangles (not attached)
    std::optional<std::pair<MeshId, std::uint64_t>> revision; // its PickSource's
    EmbreeGeometry instance;
    glm::mat4 model{1.0f};
    glm::mat3 normalToWorld{1.0f}; // inverse transpose of model's 3x3
    glm::mat3 normalToEye{1.0f};   // inverse transpose of (eyeFromWorld * model)'s 3x3
};

class PickScene {
public:
    explicit PickScene(EmbreeDevice& device);

    // Mirrors validated meshes (instance i = meshes[i]). Mesh BVHs are built
    // only for meshes that are new or whose geometry changed (returns how
    // many); instances move only when their model matrix changed. On an error
    // while building BVHs the previous state is kept; an Embree failure after
    // that leaves the scene unusable (usable() false) until the next
    // successful update.
    std::size_t update(std::span<const PickSource> meshes, const glm::mat4& eyeFromWorld);

    bool usable() const { return usable_; }
    RTCScene top() const { return top_.get(); }
    std::size_t instanceCount() const { return instances_.size(); }
    const PickInstance& instance(std::uint32_t objectId) const { return instances_[objectId]; }

private:
    EmbreeDevice& device_;
    EmbreeScene top_;
    std::vector<PickInstance> instances_;
    bool usable_ = false;
};

} // namespace phongrast

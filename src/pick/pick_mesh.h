// One mesh as the picker holds it: a private copy of its object-space
// vertices, normals and triangles, and the Embree BVH built over them.
//
// The copy makes the Picker independent of the Scene's lifetime and lets
// update() detect in-place edits exactly (an array comparison, no reliance on
// pointers or version counters the Scene does not have). Where the mesh has no
// normals, the renderer's averaged ones are computed (computeVertexNormals,
// which may split vertices but keeps triangle order, so triangle ids and
// barycentrics are those of the source mesh); the source arrays are then kept
// too, for the comparison.
#pragma once

#include "phongrast/scene.h"
#include "pick/embree_device.h"

#include <vector>

namespace phongrast {

class PickMesh {
public:
    // Copies the mesh (computing normals where it has none) and builds its
    // BVH; throws Error on an Embree failure. The mesh must be validated and
    // have at least one triangle.
    PickMesh(EmbreeDevice& device, const Mesh& mesh);
    PickMesh(const PickMesh&) = delete;
    PickMesh& operator=(const PickMesh&) = delete;

    // True when mesh has exactly the geometry this copy was made from (the
    // model matrix is not part of it).
    bool sameGeometry(const Mesh& mesh) const;

    RTCScene bvh() const { return bvh_.get(); }
    std::size_t vertexCount() const { return vertexCount_; }
    const glm::vec3& position(std::uint32_t v) const { return positions_[v]; }
    const glm::vec3& normal(std::uint32_t v) const { return normals_[v]; }
    const glm::uvec3& triangle(std::uint32_t t) const { return triangles_[t]; }

private:
    std::size_t vertexCount_ = 0;
    std::size_t triangleCount_ = 0;
    // Shared with Embree. Each holds one extra element: Embree may read 16
    // bytes at the last 12-byte item. Never resized after the BVH is built.
    std::vector<glm::vec3> positions_;
    std::vector<glm::uvec3> triangles_;
    std::vector<glm::vec3> normals_;
    // The source arrays, kept only when normals_ were computed.
    bool computedNormals_ = false;
    std::vector<glm::vec3> sourcePositions_;
    std::vector<glm::uvec3> sourceTriangles_;
    float creaseDegrees_ = 0.0f;
    EmbreeScene bvh_;
};

} // namespace phongrast

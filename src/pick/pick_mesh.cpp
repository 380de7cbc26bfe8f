#include "pick/pick_mesh.h"

#include "phongrast/vertex_normals.h"

#include <algorithm>
#include <cstring>

namespace phongrast {
namespace {

template <typename T>
bool sameArray(const std::vector<T>& a, std::size_t count, const std::vector<T>& b)
{
    return b.size() == count && (count == 0 || std::memcmp(a.data(), b.data(), count * sizeof(T)) == 0);
}

} // namespace

PickMesh::PickMesh(EmbreeDevice& device, const Mesh& source)
{
    computedNormals_ = source.normals.empty();
    creaseDegrees_ = source.creaseDegrees;
    if (computedNormals_) {
        Mesh withNormals;
        withNormals.positions = source.positions;
        withNormals.triangles = source.triangles;
        computeVertexNormals(withNormals, source.creaseDegrees);
        sourcePositions_ = source.positions;
        sourceTriangles_ = source.triangles;
        positions_ = std::move(withNormals.positions);
        normals_ = std::move(withNormals.normals);
        triangles_ = std::move(withNormals.triangles);
    } else {
        positions_ = source.positions;
        normals_ = source.normals;
        triangles_ = source.triangles;
    }
    vertexCount_ = positions_.size();
    triangleCount_ = triangles_.size();
    positions_.push_back(glm::vec3(0.0f)); // padding, see the header
    triangles_.push_back(glm::uvec3(0u));

    RTCDevice d = device.get();
    bvh_ = EmbreeScene(rtcNewScene(d));
    device.check("creating a mesh scene");
    // Robust mode makes the triangle test watertight: a ray through a shared
    // edge hits one of the two triangles instead of slipping between them.
    rtcSetSceneFlags(bvh_.get(), RTC_SCENE_FLAG_ROBUST);
    EmbreeGeometry geometry(rtcNewGeometry(d, RTC_GEOMETRY_TYPE_TRIANGLE));
    device.check("creating a triangle geometry");
    rtcSetSharedGeometryBuffer(geometry.get(), RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, positions_.data(), 0,
                               sizeof(glm::vec3), vertexCount_);
    rtcSetSharedGeometryBuffer(geometry.get(), RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, triangles_.data(), 0,
                               sizeof(glm::uvec3), triangleCount_);
    rtcCommitGeometry(geometry.get());
    device.check("committing a triangle geometry");
    rtcAttachGeometryByID(bvh_.get(), geometry.get(), 0);
    device.check("attaching a triangle geometry");
    rtcCommitScene(bvh_.get());
    device.check("building a mesh BVH");
}

bool PickMesh::sameGeometry(const Mesh& mesh) const
{
    if (mesh.normals.empty() != computedNormals_) return false;
    if (computedNormals_)
        return mesh.creaseDegrees == creaseDegrees_ &&
               sameArray(sourcePositions_, sourcePositions_.size(), mesh.positions) &&
               sameArray(sourceTriangles_, sourceTriangles_.size(), mesh.triangles);
    return sameArray(positions_, vertexCount_, mesh.positions) && sameArray(normals_, vertexCount_, mesh.normals) &&
           sameArray(triangles_, triangleCount_, mesh.triangles);
}

} // namespace phongrast

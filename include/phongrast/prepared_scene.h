// phongrast — a retained scene: validated and derived once, edited in place.
//
// Rendering a plain Scene checks every vertex and index of it on every frame
// (the Renderer cannot know what the caller changed). A PreparedScene owns its
// meshes and does that work when they change instead: a mesh is validated,
// and given averaged normals where it has none, when it is added or its
// geometry is edited. A frame then costs no pass over the geometry beyond
// drawing it. What each change costs:
//
//   camera, lights, background          O(1), checked at once
//   a mesh's model matrix, material,    O(1) for that mesh
//     shading
//   a mesh's positions or normals       validating the values given; a mesh
//     (setPositions, setNormals)        without its own normals has them
//                                       averaged again (that mesh only)
//   adding or replacing a mesh          validating it and averaging its normals
//   removing a mesh                     O(meshes)
//
// A scene without a camera is drawn with the quick-look camera, fitted to the
// bounding box of every vertex in world space: there, the first frame after a
// change of geometry or of a model matrix fits it again (one pass over the
// vertices). Give the scene a camera and no frame passes over the vertices.
//
// Meshes are drawn in their order; a mesh's object id (in id buffers and
// picks) is its index in that order. Each mesh also has a MeshId, which stays
// the same while the mesh is in the scene (removing another one changes
// indices, not ids) and is never given to another mesh.
//
// Every change validates its input first and throws Error naming the mesh and
// element, leaving the scene as it was. A rendered or picked PreparedScene
// gives exactly the image of the equivalent plain Scene (toScene()).
//
// Thread safety: const member functions (and rendering or picking the scene,
// which use only them) may run concurrently; a change must not run
// concurrently with anything else on the same scene.
#pragma once

#include "phongrast/export.h"
#include "phongrast/scene.h"
#include "phongrast/view.h"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>

namespace phongrast {

using MeshId = std::uint64_t;

class PHONGRAST_API PreparedScene {
public:
    PreparedScene();
    // Takes the scene's meshes, camera, lights and background, validating all
    // of it (throws Error as render() would).
    explicit PreparedScene(Scene scene);
    ~PreparedScene();
    PreparedScene(PreparedScene&&) noexcept;
    PreparedScene& operator=(PreparedScene&&) noexcept;
    PreparedScene(const PreparedScene&) = delete;
    PreparedScene& operator=(const PreparedScene&) = delete;

    // Meshes, in drawing order.
    std::size_t meshCount() const;
    MeshId meshId(std::size_t index) const;  // Error when index >= meshCount()
    std::size_t meshIndex(MeshId id) const;  // Error for an id not in the scene
    bool contains(MeshId id) const;
    const Mesh& mesh(MeshId id) const;       // as given: without averaged normals
    // The mesh as drawn and picked: with averaged normals where it has none of
    // its own (vertices split at creases; triangle order and count kept).
    const Mesh& drawnMesh(MeshId id) const;

    MeshId addMesh(Mesh mesh); // appended: its index is meshCount() - 1
    void replaceMesh(MeshId id, Mesh mesh);
    void removeMesh(MeshId id); // the indices of the meshes after it drop by one

    void setModel(MeshId id, const glm::mat4& model);
    void setMaterial(MeshId id, const Material& material);
    void setShading(MeshId id, Shading shading);
    void setCrease(MeshId id, float creaseDegrees);
    // Overwrite positions (normals) first .. first + values.size() - 1 of the
    // mesh; they must exist (normals: the mesh must have its own).
    void setPositions(MeshId id, std::size_t first, std::span<const glm::vec3> values);
    void setNormals(MeshId id, std::size_t first, std::span<const glm::vec3> values);

    void setCamera(std::optional<Camera> camera);     // none: the quick-look camera
    void setLighting(std::optional<Lighting> lighting); // none: the quick-look lighting
    void setBackground(const glm::vec3& background);
    // The sphere the quick-look camera and lights are fitted to instead of the
    // vertices' (Scene::quickLookSphere).
    void setQuickLookSphere(std::optional<glm::vec4> sphere);

    const std::optional<Camera>& camera() const;
    const std::optional<Lighting>& lighting() const;
    const glm::vec3& background() const;

    // The sphere the quick-look camera and lights are fitted to (xyz centre,
    // w radius; see camera_fit.h): the quickLookSphere when set, else the
    // bounding sphere of every vertex, fitted in one pass over them on first
    // use after a change of geometry or placement and kept until the next.
    glm::vec4 boundingSphere() const;

    // The camera a width x height frame of this scene is drawn with (Error
    // when it cannot be: see View).
    View view(int width, int height) const;

    // Bumped by every change of the mesh's geometry (positions, normals,
    // triangles, crease angle), for caches of what is derived from it.
    std::uint64_t geometryRevision(MeshId id) const;

    // A plain Scene with the same content (a copy of every mesh).
    Scene toScene() const;

    struct Impl; // defined inside the library (src/scene/prepared_scene_impl.h)

private:
    friend struct PreparedSceneAccess; // the renderer's way in
    std::unique_ptr<Impl> impl_;
};

} // namespace phongrast

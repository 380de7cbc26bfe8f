// PreparedScene: each change validates what it changes and derives again
// only what depends on it (see phongrast/prepared_scene.h for the costs).
#include "scene/prepared_scene_impl.h"

#include "frame/validate_scene.h"
#include "phongrast/error.h"
#include "scene/averaged_mesh.h"
#include "scene/mesh_label.h"
#include "scene/quick_look.h"

#include <algorithm>
#include <cmath>

namespace phongrast {
namespace {

void validateShading(Shading s, const std::string& where)
{
    if (s != Shading::Flat && s != Shading::Gouraud && s != Shading::Phong)
        throw Error(where + ": shading " + std::to_string(int(s)) + " is not flat, Gouraud or Phong");
}

// A prepared mesh from a mesh that is to get index `index`, validated whole.
std::unique_ptr<PreparedMesh> prepare(Mesh mesh, std::size_t index, MeshId id)
{
    const std::string where = meshLabel(mesh, index);
    validateMeshGeometry(mesh, where);
    validateMeshSettings(mesh, where);
    validateShading(mesh.shading, where);
    auto prepared = std::make_unique<PreparedMesh>();
    prepared->averaged = averagedNormals(mesh, mesh.positions, mesh.creaseDegrees, where);
    prepared->source = std::move(mesh);
    prepared->id = id;
    return prepared;
}

// The range first .. first + count - 1 of an array of n, or an Error naming it.
void checkRange(std::size_t first, std::size_t count, std::size_t n, const std::string& what)
{
    if (first > n || count > n - first)
        throw Error(what + " " + std::to_string(first) + " .. " + std::to_string(first + count) + " (exclusive) " +
                    "are not all among the mesh's " + std::to_string(n));
}

// A change of a mesh's settings (not its geometry): checked, then made to
// the mesh and to its averaged form alike.
template <class Check, class Apply>
void changeSettings(PreparedScene::Impl& scene, MeshId id, Check&& check, Apply&& apply)
{
    const std::size_t index = scene.indexOf(id);
    PreparedMesh& m = *scene.meshes[index];
    check(meshLabel(m.source, index));
    apply(m.source);
    if (m.averaged) apply(*m.averaged);
}

// The first mesh whose id is at least `id`. Ids are handed out rising and
// meshes are appended (or replaced in place, or removed), so they stay
// sorted by id: a binary search (a pick or edit per mesh of a 200 000-mesh
// scene was quadratic with a linear one).
std::vector<std::unique_ptr<PreparedMesh>>::const_iterator
firstAtLeast(const std::vector<std::unique_ptr<PreparedMesh>>& meshes, MeshId id)
{
    return std::lower_bound(meshes.begin(), meshes.end(), id,
                            [](const std::unique_ptr<PreparedMesh>& m, MeshId key) { return m->id < key; });
}

} // namespace

std::size_t PreparedScene::Impl::indexOf(MeshId id) const
{
    const auto at = firstAtLeast(meshes, id);
    if (at == meshes.end() || (*at)->id != id) throw Error("prepared scene: no mesh has id " + std::to_string(id));
    return std::size_t(at - meshes.begin());
}

glm::vec4 PreparedScene::Impl::sphere() const
{
    if (quickLookSphere) return *quickLookSphere;
    std::lock_guard<std::mutex> lock(sphereMutex_);
    if (!fittedSphere_) {
        std::vector<PlacedPositions> placed;
        placed.reserve(meshes.size());
        for (const auto& m : meshes) placed.push_back({m->source.positions, &m->source.model});
        fittedSphere_ = phongrast::boundingSphere(placed); // the free function, not the member
    }
    return *fittedSphere_;
}

void PreparedScene::Impl::placementChanged() const
{
    std::lock_guard<std::mutex> lock(sphereMutex_);
    fittedSphere_.reset();
}

PreparedScene::PreparedScene() : impl_(std::make_unique<Impl>()) {}

PreparedScene::PreparedScene(Scene scene) : PreparedScene()
{
    if (scene.camera) validateCameraShape(*scene.camera, "camera");
    if (scene.lighting) validateLighting(*scene.lighting);
    validateBackground(scene.background);
    for (Mesh& mesh : scene.meshes) {
        const std::size_t index = impl_->meshes.size();
        impl_->meshes.push_back(prepare(std::move(mesh), index, impl_->nextId++));
    }
    impl_->camera = std::move(scene.camera);
    impl_->lighting = std::move(scene.lighting);
    impl_->background = scene.background;
    impl_->quickLookSphere = scene.quickLookSphere;
}

PreparedScene::~PreparedScene() = default;
PreparedScene::PreparedScene(PreparedScene&&) noexcept = default;
PreparedScene& PreparedScene::operator=(PreparedScene&&) noexcept = default;

std::size_t PreparedScene::meshCount() const { return impl_->meshes.size(); }

MeshId PreparedScene::meshId(std::size_t index) const
{
    if (index >= impl_->meshes.size())
        throw Error("prepared scene: mesh index " + std::to_string(index) + " is not below the mesh count " +
                    std::to_string(impl_->meshes.size()));
    return impl_->meshes[index]->id;
}

std::size_t PreparedScene::meshIndex(MeshId id) const { return impl_->indexOf(id); }

bool PreparedScene::contains(MeshId id) const
{
    const auto& meshes = impl_->meshes;
    const auto at = firstAtLeast(meshes, id);
    return at != meshes.end() && (*at)->id == id;
}

const Mesh& PreparedScene::mesh(MeshId id) const { return impl_->find(id).source; }
const Mesh& PreparedScene::drawnMesh(MeshId id) const { return impl_->find(id).drawn(); }

MeshId PreparedScene::addMesh(Mesh mesh)
{
    const MeshId id = impl_->nextId;
    auto prepared = prepare(std::move(mesh), impl_->meshes.size(), id);
    impl_->meshes.push_back(std::move(prepared));
    ++impl_->nextId;
    impl_->placementChanged();
    return id;
}

void PreparedScene::replaceMesh(MeshId id, Mesh mesh)
{
    const std::size_t index = impl_->indexOf(id);
    auto prepared = prepare(std::move(mesh), index, id);
    prepared->geometryRevision = impl_->meshes[index]->geometryRevision + 1;
    impl_->meshes[index] = std::move(prepared);
    impl_->placementChanged();
}

void PreparedScene::removeMesh(MeshId id)
{
    const std::size_t index = impl_->indexOf(id);
    impl_->meshes.erase(impl_->meshes.begin() + std::ptrdiff_t(index));
    impl_->placementChanged();
}

void PreparedScene::setModel(MeshId id, const glm::mat4& model)
{
    changeSettings(*impl_, id, [&](const std::string& where) { validateModel(model, where); },
                   [&](Mesh& m) { m.model = model; });
    impl_->placementChanged();
}

void PreparedScene::setMaterial(MeshId id, const Material& material)
{
    changeSettings(*impl_, id, [&](const std::string& where) { validateMaterial(material, where); },
                   [&](Mesh& m) { m.material = material; });
}

void PreparedScene::setShading(MeshId id, Shading shading)
{
    changeSettings(*impl_, id, [&](const std::string& where) { validateShading(shading, where); },
                   [&](Mesh& m) { m.shading = shading; });
}

void PreparedScene::setCrease(MeshId id, float creaseDegrees)
{
    const std::size_t index = impl_->indexOf(id);
    PreparedMesh& m = *impl_->meshes[index];
    const std::string where = meshLabel(m.source, index);
    validateCrease(creaseDegrees, where);
    m.averaged = averagedNormals(m.source, m.source.positions, creaseDegrees, where); // throws before it assigns
    m.source.creaseDegrees = creaseDegrees;
    ++m.geometryRevision;
}

void PreparedScene::setPositions(MeshId id, std::size_t first, std::span<const glm::vec3> values)
{
    const std::size_t index = impl_->indexOf(id);
    PreparedMesh& m = *impl_->meshes[index];
    const std::string where = meshLabel(m.source, index);
    checkRange(first, values.size(), m.source.positions.size(), where + ": positions");
    for (std::size_t i = 0; i < values.size(); ++i)
        if (!(std::isfinite(values[i].x) && std::isfinite(values[i].y) && std::isfinite(values[i].z)))
            throw Error(where + ": position " + std::to_string(first + i) + " is not finite");
    std::optional<Mesh> averaged;
    if (m.averaged) {
        // Averaged again from the edited positions before anything changes,
        // so that a failure leaves the mesh as it was.
        std::vector<glm::vec3> edited = m.source.positions;
        std::copy(values.begin(), values.end(), edited.begin() + std::ptrdiff_t(first));
        averaged = averagedNormals(m.source, std::move(edited), m.source.creaseDegrees, where);
    }
    std::copy(values.begin(), values.end(), m.source.positions.begin() + std::ptrdiff_t(first));
    if (averaged) m.averaged = std::move(averaged);
    ++m.geometryRevision;
    impl_->placementChanged();
}

void PreparedScene::setNormals(MeshId id, std::size_t first, std::span<const glm::vec3> values)
{
    const std::size_t index = impl_->indexOf(id);
    PreparedMesh& m = *impl_->meshes[index];
    const std::string where = meshLabel(m.source, index);
    if (m.source.normals.empty())
        throw Error(where + ": has no normals of its own to set (its averaged ones follow its positions)");
    checkRange(first, values.size(), m.source.normals.size(), where + ": normals");
    for (std::size_t i = 0; i < values.size(); ++i) {
        const glm::vec3& n = values[i];
        if (!(std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z)) || glm::length(n) == 0.0f)
            throw Error(where + ": normal " + std::to_string(first + i) + " is not a finite non-zero vector");
    }
    std::copy(values.begin(), values.end(), m.source.normals.begin() + std::ptrdiff_t(first));
    ++m.geometryRevision;
}

void PreparedScene::setCamera(std::optional<Camera> camera)
{
    if (camera) validateCameraShape(*camera, "camera");
    impl_->camera = std::move(camera);
}

void PreparedScene::setLighting(std::optional<Lighting> lighting)
{
    if (lighting) validateLighting(*lighting);
    impl_->lighting = std::move(lighting);
}

void PreparedScene::setBackground(const glm::vec3& background)
{
    validateBackground(background);
    impl_->background = background;
}

void PreparedScene::setQuickLookSphere(std::optional<glm::vec4> sphere) { impl_->quickLookSphere = sphere; }

const std::optional<Camera>& PreparedScene::camera() const { return impl_->camera; }
const std::optional<Lighting>& PreparedScene::lighting() const { return impl_->lighting; }
const glm::vec3& PreparedScene::background() const { return impl_->background; }

glm::vec4 PreparedScene::boundingSphere() const { return impl_->sphere(); }

View PreparedScene::view(int width, int height) const
{
    RenderOptions size;
    size.width = width;
    size.height = height;
    validateOptions(size);
    const Impl& s = *impl_;
    const glm::vec4 sphere = s.camera ? glm::vec4(0, 0, 0, 1) : s.sphere();
    return sceneView(s.camera, sphere, s.quickLookSphere.has_value(), width, height);
}

std::uint64_t PreparedScene::geometryRevision(MeshId id) const { return impl_->find(id).geometryRevision; }

Scene PreparedScene::toScene() const
{
    Scene scene;
    scene.meshes.reserve(impl_->meshes.size());
    for (const auto& m : impl_->meshes) scene.meshes.push_back(m->source);
    scene.camera = impl_->camera;
    scene.lighting = impl_->lighting;
    scene.background = impl_->background;
    scene.quickLookSphere = impl_->quickLookSphere;
    return scene;
}

} // namespace phongrast

#include "pick/pick_scene.h"

#include "phongrast/error.h"
#include "scene/mesh_label.h"

#include <unordered_map>

namespace phongrast {

PickScene::PickScene(EmbreeDevice& device) : device_(device)
{
    top_ = EmbreeScene(rtcNewScene(device_.get()));
    device_.check("creating the top-level scene");
    // Dynamic: the top level is re-committed whenever a transform changes.
    rtcSetSceneFlags(top_.get(), RTC_SCENE_FLAG_DYNAMIC | RTC_SCENE_FLAG_ROBUST);
    rtcCommitScene(top_.get());
    device_.check("committing the empty top-level scene");
    usable_ = true;
}

std::size_t PickScene::update(std::span<const PickSource> sources, const glm::mat4& eyeFromWorld)
{
    const std::size_t count = sources.size();
    // A prepared mesh keeps its BVH wherever it moved in the order.
    std::unordered_map<MeshId, const PickInstance*> byId;
    for (const PickInstance& inst : instances_)
        if (inst.mesh && inst.revision) byId.emplace(inst.revision->first, &inst);
    const auto reusable = [&](std::size_t i) -> std::shared_ptr<const PickMesh> {
        const PickSource& source = sources[i];
        if (source.revision) {
            const auto old = byId.find(source.revision->first);
            if (old != byId.end() && old->second->revision == source.revision) return old->second->mesh;
            return nullptr;
        }
        if (i < instances_.size() && instances_[i].mesh && !instances_[i].revision &&
            instances_[i].mesh->sameGeometry(*source.mesh))
            return instances_[i].mesh;
        return nullptr;
    };
    // Phase 1, no visible change: reuse or build every mesh's BVH.
    std::vector<std::shared_ptr<const PickMesh>> meshes(count);
    std::size_t rebuilt = 0;
    for (std::size_t i = 0; i < count; ++i) {
        const Mesh& mesh = *sources[i].mesh;
        if (mesh.triangles.empty()) continue;
        if (auto kept = reusable(i)) {
            meshes[i] = std::move(kept);
        } else {
            try {
                meshes[i] = std::make_shared<const PickMesh>(device_, mesh);
            } catch (const Error& e) {
                throw Error(meshLabel(mesh, i) + ": " + e.what()); // averaged normals it could not compute
            }
            ++rebuilt;
        }
    }

    // Phase 2: point the instances at them and move those whose matrix changed.
    usable_ = false;
    RTCDevice d = device_.get();
    for (std::size_t i = count; i < instances_.size(); ++i)
        if (instances_[i].mesh) rtcDetachGeometry(top_.get(), unsigned(i));
    instances_.resize(count);
    for (std::size_t i = 0; i < count; ++i) {
        PickInstance& inst = instances_[i];
        const Mesh& mesh = *sources[i].mesh;
        if (!meshes[i]) {
            if (inst.mesh) rtcDetachGeometry(top_.get(), unsigned(i));
            inst = PickInstance{};
        } else {
            const bool attached = inst.mesh != nullptr;
            const bool newMesh = inst.mesh != meshes[i];
            const bool moved = !attached || inst.model != mesh.model;
            if (!inst.instance.get()) {
                inst.instance = EmbreeGeometry(rtcNewGeometry(d, RTC_GEOMETRY_TYPE_INSTANCE));
                device_.check("creating an instance");
            }
            if (newMesh) rtcSetGeometryInstancedScene(inst.instance.get(), meshes[i]->bvh());
            if (moved)
                rtcSetGeometryTransform(inst.instance.get(), 0, RTC_FORMAT_FLOAT4X4_COLUMN_MAJOR, &mesh.model[0][0]);
            if (newMesh || moved) {
                rtcCommitGeometry(inst.instance.get());
                device_.check("committing an instance");
            }
            if (!attached) {
                rtcAttachGeometryByID(top_.get(), inst.instance.get(), unsigned(i));
                device_.check("attaching an instance");
            }
            inst.mesh = meshes[i];
            inst.revision = sources[i].revision;
            inst.model = mesh.model;
            inst.normalToWorld = glm::transpose(glm::inverse(glm::mat3(mesh.model)));
        }
        // The camera may have moved even where the mesh did not.
        inst.normalToEye = glm::transpose(glm::inverse(glm::mat3(eyeFromWorld * inst.model)));
    }
    rtcCommitScene(top_.get());
    device_.check("building the top-level BVH");
    usable_ = true;
    return rebuilt;
}

} // namespace phongrast

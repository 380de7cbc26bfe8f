// What every loader of one scene shares: the options, the scene-wide budget
// (LoadLimits) and the one way to other files. A scene is loaded from a file
// or from memory; a file that names another one (a glTF buffer or image, a
// JSON scene's mesh source) gets it through readReferenced, which applies the
// path rules of load_scene.h and counts the bytes read against the budget.
//
// Each loader takes the bytes of its file and the name that stands for it
// (the path, or the caller's name for bytes in memory): one code path for
// files and memory, so the fuzzers reach what `phongrast render` runs.
#pragma once

#include "phongrast/load_scene.h"
#include "scene/load_warnings.h"

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace phongrast {

// Geometry as the budget counts it.
struct GeometryCount {
    std::uint64_t vertices = 0, normals = 0, triangles = 0;
    std::uint64_t bytes() const { return 12 * (vertices + normals + triangles); }
    GeometryCount& operator+=(const GeometryCount& o)
    {
        vertices += o.vertices;
        normals += o.normals;
        triangles += o.triangles;
        return *this;
    }
};

inline GeometryCount countOf(const Mesh& m) { return {m.positions.size(), m.normals.size(), m.triangles.size()}; }

// What one mesh costs a frame beyond its geometry: its batch (the struct,
// its clipper's deque, bins over its own tiles), the records' room past a
// small mesh's triangles (one clipped triangle's 7, of 128 bytes, and their
// 16-byte summaries: bin/triangle_batch.h recordCapacity) and the
// allocations' overhead: ~4.4 KB measured for meshes of two small triangles,
// with room to spare for a few clipped ones. A loader that makes many meshes
// of a few triangles each (an OBJ of one group per face, a glTF of many
// instances) is held to the memory budget with this counted for each, as
// bytes held while they load.
inline constexpr std::uint64_t kFrameBytesPerMesh = 6 * 1024;

// The scene-wide budget: the geometry made so far plus the bytes of files
// held while they load, against LoadLimits.
class LoadBudget {
public:
    explicit LoadBudget(const LoadLimits& limits) : limits_(limits) {}

    // Throws Error "SOURCE: the scene's budget of N triangles
    // (LoadLimits::maxTriangles, --max-triangles) ..." when the geometry made
    // so far, the bytes held and `more` together pass a limit. Nothing is
    // counted: call it before making `more`, add() once it is made.
    void require(const std::string& source, const GeometryCount& more, std::uint64_t moreBytesHeld = 0) const
    {
        if (!fits(more, moreBytesHeld)) refuse(source, more, moreBytesHeld);
    }
    bool fits(const GeometryCount& more, std::uint64_t moreBytesHeld = 0) const;
    void add(const GeometryCount& made) { made_ += made; }

    // Bytes of a file held while it loads (require()d first by the caller).
    void hold(std::uint64_t bytes) { held_ += bytes; }
    void release(std::uint64_t bytes) { held_ -= std::min(held_, bytes); }

    const LoadLimits& limits() const { return limits_; }
    const GeometryCount& made() const { return made_; }

private:
    [[noreturn]] void refuse(const std::string& source, const GeometryCount& more, std::uint64_t moreBytesHeld) const;

    LoadLimits limits_;
    GeometryCount made_;
    std::uint64_t held_ = 0;
};

// A file's bytes counted as held for as long as this lives.
class HeldBytes {
public:
    HeldBytes(LoadBudget& budget, std::uint64_t bytes) : budget_(budget), bytes_(bytes) { budget_.hold(bytes_); }
    ~HeldBytes() { budget_.release(bytes_); }
    HeldBytes(const HeldBytes&) = delete;
    HeldBytes& operator=(const HeldBytes&) = delete;

private:
    LoadBudget& budget_;
    std::uint64_t bytes_;
};

// A file another one names, read.
struct ReferencedFile {
    std::string path; // as the file is named from now on (its own references resolve against it)
    std::string bytes;
};

class LoadContext {
public:
    // Files from the file system (resolver empty) or through the resolver.
    LoadContext(const LoadOptions& options, FileResolver resolver, bool inMemory)
        : options_(options), budget_(options.limits), warnings_(options.warnings, options.strict),
          resolver_(std::move(resolver)), inMemory_(inMemory)
    {
    }

    const LoadOptions& options() const { return options_; }
    LoadBudget& budget() { return budget_; }
    // What the loaders of this scene ignored or repaired (load_warnings.h).
    LoadWarnings& warnings() { return warnings_; }

    // The camera a mesh file brings (a glTF camera node, picked by
    // LoadOptions::gltfCamera); the first one offered is kept. A mesh-file
    // scene uses it; a JSON scene has its own.
    void offerCamera(const Camera& camera)
    {
        if (!camera_) camera_ = camera;
    }
    const std::optional<Camera>& camera() const { return camera_; }
    // Whether the scene being loaded takes a mesh file's camera (a mesh-file
    // scene does; loadMeshFile and JSON scenes do not, and their glTF
    // cameras are not even mapped).
    void wantCamera() { cameraWanted_ = true; }
    bool cameraWanted() const { return cameraWanted_; }

    // The file the caller named (any path is allowed for it), counted as
    // held until the caller releases it (see HeldBytes).
    std::string readTop(const std::string& path);

    // The file `referrer` names as `reference`. Throws Error
    // "referrer: what: ..." when the path is refused (see load_scene.h), the
    // file cannot be read or its bytes pass the budget. what says what the
    // reference is ("buffer or image uri", "meshes[2].source").
    ReferencedFile readReferenced(const std::string& referrer, const std::string& reference, const std::string& what);

    // The two steps of readReferenced. resolvePath: the path to read, or
    // Error "referrer: what: "reference" is an absolute path (refused; ...)".
    std::string resolvePath(const std::string& referrer, const std::string& reference, const std::string& what) const;
    // The bytes at a resolved path (from the file system, or the resolver);
    // checkSize sees their count first (before they are read from a file,
    // once the resolver returns them) and may throw. Error "path: ..." when
    // there is no such file (or no resolver).
    std::string readResolved(const std::string& path, const std::function<void(std::uint64_t size)>& checkSize);

private:
    LoadOptions options_;
    LoadBudget budget_;
    LoadWarnings warnings_;
    std::optional<Camera> camera_;
    bool cameraWanted_ = false;
    FileResolver resolver_;
    bool inMemory_;
};

// The loaders, on the bytes of a file and the name that stands for it.
// An OBJ as one mesh per group and material (wholeFile: as one mesh, see loadObj).
std::vector<Mesh> loadObjBytes(std::string_view bytes, const std::string& name, LoadContext& context,
                               bool wholeFile = false);
Mesh loadPlyBytes(std::string_view bytes, const std::string& name, LoadContext& context);
std::vector<Mesh> loadGltfBytes(std::string_view bytes, const std::string& name, LoadContext& context);
Scene loadSceneJsonBytes(std::string_view bytes, const std::string& name, int width, int height, LoadContext& context);
// By the extension of name: .obj, .ply, .gltf or .glb.
std::vector<Mesh> loadMeshBytes(std::string_view bytes, const std::string& name, LoadContext& context);

// Whether name's extension is one of a mesh file (.obj, .ply, .gltf, .glb).
bool isMeshFileName(const std::string& name);

// The counts of a procedural mesh ("sphere:N", ...), exactly as makeSphere,
// makeTorus and makeQuads make them, without making it; nullopt when name is
// not procedural. Throws the Error makeProceduralScene would for a bad count.
std::optional<GeometryCount> proceduralCount(const std::string& name);

// PLY read by range (src/mpi's shares). countPlyTriangles: the triangles the
// file's faces make, every element read and checked as loadPlyBytes does but
// nothing kept; nullopt, after the header alone, when the vertices have no
// normals of their own (averaged ones need every face). loadPlyTriangleRange:
// the mesh with every vertex and only triangles first .. first + count - 1
// (with the file's vertex numbers); Error naming the file when the faces make
// fewer.
std::optional<std::uint64_t> countPlyTriangles(std::string_view bytes, const std::string& name, LoadContext& context);
Mesh loadPlyTriangleRange(std::string_view bytes, const std::string& name, LoadContext& context, std::uint64_t first,
                          std::uint64_t count);

} // namespace phongrast

// Wavefront OBJ: v (with an optional r g b colour), vn, f, o, g, mtllib and
// usemtl statements (our own parser, so every error names file:line). Faces
// keep the file's order and counter-clockwise winding; those of more than three corners are
// triangulated in their plane, correctly when concave (polygon_triangulation.h:
// a face it cannot triangulate is a fan and a warning). Corners "v", "v/vt",
// "v//vn" and "v/vt/vn" with 1-based or negative (relative) indices are
// accepted.
//
// Groups and materials: one mesh per (o/g group, usemtl material) pair, in
// the order of their first face, named "file.obj: group [material]", with
// the material of the .mtl (obj_materials.h). One mesh per material rather
// than a material per face: a Mesh has one Material, and every shading path
// and ISA kernel reads it per mesh; a file's materials are few, so the cost
// is a few more meshes. A file of one group and material stays one mesh
// named after the file, as before.
//
// A normal of zero length or not finite is repaired, not refused: its
// corners get the averaged normal (normal_repair.h) and a warning names its
// first line.
//
// Normals: a Mesh has one normal per position, but OBJ corners may pair one
// position with different normals; such a position is split into one vertex
// per distinct normal. If any face lacks normals, the file's normals are
// dropped and the whole mesh gets averaged normals later (mixing the two would
// leave seams that are neither the file's nor ours).
#include "phongrast/error.h"
#include "phongrast/load_scene.h"
#include "phongrast/vertex_normals.h"
#include "scene/load_context.h"
#include "scene/mesh_split.h"
#include "scene/normal_repair.h"
#include "scene/obj_materials.h"
#include "scene/polygon_triangulation.h"
#include "scene/quick_look.h"
#include "scene/text_reader.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string_view>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace phongrast {
namespace {

// Statements we read past: texture coordinates, smoothing groups (normals
// are averaged with the mesh's crease angle instead), and the free-form /
// display statements of the OBJ spec that have no meaning for a triangle
// rasterizer.
bool isIgnoredStatement(std::string_view k)
{
    static constexpr std::string_view ignored[] = {
        "vt", "vp", "s", "l", "p", "mg", "cstype", "deg", "bmat", "step",
        "curv", "curv2", "surf", "parm", "trim", "hole", "scrv", "sp", "end", "con", "lod", "bevel",
        "c_interp", "d_interp", "usemap", "maplib", "shadow_obj", "trace_obj", "ctech", "stech", "call",
        "csh"};
    for (std::string_view s : ignored)
        if (k == s) return true;
    return false;
}

struct Corner {
    std::uint32_t position;
    std::int32_t normal; // -1: none
};
static_assert(kMaxLoadedVertices < std::size_t(INT32_MAX), "normal indices are stored in 32 bits");

class ObjParser {
public:
    ObjParser(std::string_view text, const std::string& path, LoadContext& context)
        : text_(text), path_(path), context_(context), budget_(context.budget())
    {
    }

    // One mesh per group and material, or (wholeFile) the file as one mesh.
    std::vector<Mesh> parse(bool wholeFile)
    {
        StatementCursor statements(text_);
        std::string_view keyword, line;
        TokenCursor tokens(line);
        while (statements.next(keyword, tokens, line)) {
            line_ = statements.lineNumber();
            if (keyword == "v") readPosition(tokens);
            else if (keyword == "vn") readNormal(tokens);
            else if (keyword == "f") readFace(tokens);
            else if (keyword == "vt") ++texcoordCount_; // counted so that vt indices can be checked
            else if (keyword == "o" || keyword == "g" || keyword == "usemtl" || keyword == "mtllib")
                readGrouping(keyword, line);
            else if (!isIgnoredStatement(keyword)) fail("unknown statement '" + printable(keyword) + "'");
        }
        if (corners_.empty()) throw Error(path_ + ": no faces (points and lines are not drawn)");
        Mesh whole = buildMesh();
        if (repairNormals_) {
            repairMarkedNormals(whole, path_);
            budget_.require(path_ + " (vertices of repaired normals)", countOf(whole));
        }
        return splitIntoParts(std::move(whole), wholeFile);
    }

private:
    [[noreturn]] void fail(const std::string& what) const { throwLineError(path_, line_, what); }

    // The scene's budget with what this file holds so far and the given
    // more (positions, file normals, triangles); an error on the line that
    // would pass it.
    void requireBudget(std::size_t positions, std::size_t normals, std::size_t triangles) const
    {
        const GeometryCount more{positions_.size() + positions, normals_.size() + normals, corners_.size() / 3 + triangles};
        if (!budget_.fits(more)) budget_.require(path_ + ":" + std::to_string(line_), more);
    }

    double number(std::string_view token, const char* what) const
    {
        double v;
        if (!parseDouble(token, v)) fail(std::string("bad ") + what + " '" + printable(token) + "'");
        return v;
    }

    // extraOut, when given, receives up to 4 numbers after the third, extraCount their count.
    glm::vec3 readVec3(TokenCursor& tokens, const char* what, bool allowExtra,
                       std::array<double, 4>* extraOut = nullptr, int* extraCount = nullptr)
    {
        std::array<double, 3> xyz{};
        std::string_view token;
        for (int i = 0; i < 3; ++i) {
            if (!tokens.next(token)) fail(std::string(what) + " needs 3 numbers");
            xyz[i] = number(token, what);
        }
        // "v x y z w" and the common "v x y z r g b" vertex colours.
        int extra = 0;
        while (tokens.next(token)) {
            const double e = number(token, what);
            if (extra < 4 && extraOut) (*extraOut)[std::size_t(extra)] = e;
            ++extra;
        }
        if (extra > 0 && (!allowExtra || extra > 4)) fail(std::string(what) + " has too many numbers");
        if (extraCount) *extraCount = extra;
        const glm::vec3 v{toFloatOrNaN(xyz[0]), toFloatOrNaN(xyz[1]), toFloatOrNaN(xyz[2])};
        if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) fail(std::string(what) + " is not finite");
        return v;
    }

    void readPosition(TokenCursor& tokens)
    {
        if (positions_.size() >= kMaxLoadedVertices)
            fail("more than " + std::to_string(kMaxLoadedVertices) + " vertices");
        requireBudget(1, 0, 0);
        std::array<double, 4> extra{};
        int extraCount = 0;
        positions_.push_back(readVec3(tokens, "vertex position", true, &extra, &extraCount));
        // "v x y z r g b": the vertex's colour (kd = ka); a mesh has colours
        // only when every vertex gives one (as with normals, mixing is dropped).
        if (extraCount == 3) {
            const glm::vec3 c{toFloatOrNaN(extra[0]), toFloatOrNaN(extra[1]), toFloatOrNaN(extra[2])};
            if (!std::isfinite(c.x) || !std::isfinite(c.y) || !std::isfinite(c.z)) fail("vertex colour is not finite");
            if (c.x < 0.0f || c.y < 0.0f || c.z < 0.0f) fail("vertex colour is negative");
            colors_.push_back(c);
        }
    }

    // "vn x y z". A zero or non-finite normal is kept as the (0, 0, 0) mark
    // of normal_repair.h and repaired once the mesh is made.
    void readNormal(TokenCursor& tokens)
    {
        if (normals_.size() >= kMaxLoadedVertices) fail("more than " + std::to_string(kMaxLoadedVertices) + " normals");
        requireBudget(0, 1, 0);
        glm::vec3 v;
        std::string_view token;
        for (int i = 0; i < 3; ++i) {
            if (!tokens.next(token)) fail("normal needs 3 numbers");
            v[i] = toFloatOrNaN(number(token, "normal"));
        }
        if (!tokens.empty()) fail("normal has too many numbers");
        const std::optional<glm::vec3> n = unitInDouble(v);
        if (!n) {
            context_.warnings().addLine(path_, line_, std::isfinite(v.x + v.y + v.z) ? "zero-length normal" : "non-finite normal",
                                        "replaced by the averaged normal of its corners");
            repairNormals_ = true;
        }
        normals_.push_back(n ? *n : glm::vec3(0.0f));
    }

    // o NAME, g NAME..., usemtl NAME, mtllib FILE...: names are the rest of
    // the line (they may hold spaces). "o" starts an object and its groups.
    void readGrouping(std::string_view keyword, std::string_view line)
    {
        const std::string_view rest = trimSpace(line.substr(std::size_t(keyword.data() + keyword.size() - line.data())));
        if (keyword == "mtllib") {
            readMaterialLibraries(rest, path_, line_, context_, materials_, &materialLibrariesRead_);
            return;
        }
        if (keyword == "usemtl") {
            material_ = std::string(rest); // "" is a name too (see obj_materials.cpp)
            materialId_ = intern(materialIds_, *material_);
        } else {
            if (keyword == "o") {
                object_ = std::string(rest);
                group_.clear();
            } else group_ = std::string(rest);
            std::string label = object_.empty() || group_.empty() ? object_ + group_ : object_ + "/" + group_;
            labelId_ = intern(labelIds_, label);
            if (labelId_ == labels_.size()) labels_.push_back(std::move(label)); // a new one
        }
        partKnown_ = false;
    }

    // The id of name in ids (a new one when it is new). Names are interned as
    // their lines are read, so that a part's key is two numbers: a file that
    // switches material often under a long group name costs the names'
    // length once, not once per switch.
    static std::uint32_t intern(std::unordered_map<std::string, std::uint32_t>& ids, const std::string& name)
    {
        return ids.try_emplace(name, std::uint32_t(ids.size())).first->second;
    }

    // The part (group and material) the next face belongs to.
    std::uint32_t currentPart()
    {
        if (partKnown_) return part_;
        const std::uint64_t key = (std::uint64_t(labelId_) << 32) | materialId_;
        const auto [it, inserted] = partIndex_.try_emplace(key, std::uint32_t(parts_.size()));
        if (inserted) parts_.push_back({labels_[labelId_], material_, line_});
        part_ = it->second;
        partKnown_ = true;
        return part_;
    }

    // A 1-based or negative (relative to the count so far) index into count items.
    std::uint32_t resolveIndex(std::string_view token, std::size_t count, const char* what) const
    {
        long long i;
        if (!parseInteger(token, i)) fail(std::string("bad ") + what + " index '" + printable(token) + "'");
        const long long n = (long long)count;
        long long resolved = i > 0 ? i - 1 : n + i;
        if (i == 0 || resolved < 0 || resolved >= n)
            fail(std::string(what) + " index " + std::to_string(i) + " is out of range (" + std::to_string(count) +
                 " defined so far)");
        return std::uint32_t(resolved);
    }

    Corner readCorner(std::string_view token) const
    {
        const std::size_t s1 = token.find('/');
        const std::string_view v = token.substr(0, s1);
        Corner c{resolveIndex(v, positions_.size(), "vertex"), -1};
        if (s1 == std::string_view::npos) return c;
        const std::string_view rest = token.substr(s1 + 1);
        const std::size_t s2 = rest.find('/');
        const std::string_view vt = rest.substr(0, s2);
        if (!vt.empty()) resolveIndex(vt, texcoordCount_, "texture coordinate");
        if (s2 == std::string_view::npos) return c;
        const std::string_view vn = rest.substr(s2 + 1);
        if (vn.find('/') != std::string_view::npos) fail("bad face corner '" + printable(token) + "'");
        if (vn.empty()) {
            if (vt.empty()) fail("bad face corner '" + printable(token) + "'"); // "v//"
            return c;
        }
        c.normal = std::int32_t(resolveIndex(vn, normals_.size(), "normal"));
        return c;
    }

    void readFace(TokenCursor& tokens)
    {
        face_.clear();
        std::string_view token;
        while (tokens.next(token)) face_.push_back(readCorner(token));
        if (face_.size() < 3) fail("face needs at least 3 vertices, has " + std::to_string(face_.size()));
        for (const Corner& c : face_)
            if (c.normal < 0) anyFaceWithoutNormals_ = true;
        const std::size_t triangles = corners_.size() / 3 + face_.size() - 2;
        if (triangles > kMaxLoadedTriangles) fail("more than " + std::to_string(kMaxLoadedTriangles) + " triangles");
        requireBudget(0, 0, face_.size() - 2);
        facePositions_.clear();
        for (const Corner& c : face_) facePositions_.push_back(positions_[c.position]);
        faceTriangles_.clear();
        const PolygonProblem problem = triangulatePolygon(facePositions_, faceTriangles_);
        if (problem != PolygonProblem::None)
            context_.warnings().addLine(path_, line_, polygonProblemFeature(problem), polygonProblemMessage(problem));
        const std::uint32_t part = currentPart();
        for (const auto& t : faceTriangles_) {
            for (std::uint32_t k : t) corners_.push_back(face_[k]);
            partOfTriangle_.push_back(part);
        }
    }

    // The whole mesh cut by part (mesh_split.h), each named and given its
    // material; one part keeps the whole mesh as it is.
    std::vector<Mesh> splitIntoParts(Mesh whole, bool wholeFile)
    {
        std::vector<Material> materials(parts_.size());
        for (std::size_t p = 0; p < parts_.size(); ++p) materials[p] = materialOf(parts_[p]);
        std::vector<Mesh> out;
        if (parts_.size() == 1 || wholeFile) {
            bool oneMaterial = true;
            for (const Part& p : parts_) oneMaterial = oneMaterial && p.material == parts_[0].material;
            whole.material = oneMaterial ? materials[0] : quickLookMaterial();
            out.push_back(std::move(whole));
            return out;
        }
        // Averaged before the cut, over the whole file: averaged per part, a
        // smooth surface would show a seam where its material changes. (So a
        // JSON scene's "crease" does not apply to an OBJ of several parts.)
        if (whole.normals.empty()) {
            try {
                computeVertexNormals(whole, whole.creaseDegrees); // keeps triangle order and count
            } catch (const Error& e) {
                throw Error(path_ + ": " + e.what());
            }
            budget_.require(path_ + " (normals averaged over all groups)", countOf(whole));
        }
        std::vector<Mesh> split = splitByPart(whole, partOfTriangle_, parts_.size());
        GeometryCount total;
        for (const Mesh& m : split) total += countOf(m);
        std::uint64_t meshes = 0;
        for (const Mesh& m : split) meshes += !m.triangles.empty();
        budget_.require(path_ + " (" + std::to_string(meshes) + " meshes, one per group and material)", total,
                        meshes * kFrameBytesPerMesh);
        for (std::size_t p = 0; p < split.size(); ++p) {
            if (split[p].triangles.empty()) continue;
            Mesh& m = split[p];
            m.name = fileNameOf(path_);
            const Part& part = parts_[p];
            const bool named = part.material && !part.material->empty();
            if (!part.label.empty() || named) m.name += ":";
            if (!part.label.empty()) m.name += " " + part.label;
            if (named) m.name += " [" + *part.material + "]";
            m.material = materials[p];
            out.push_back(std::move(m));
        }
        return out;
    }

    struct Part {
        std::string label;
        std::optional<std::string> material; // none: no usemtl
        std::size_t line; // of its first face
    };

    Material materialOf(const Part& part)
    {
        if (!part.material) return quickLookMaterial();
        if (const auto it = materials_.find(*part.material); it != materials_.end()) return it->second;
        std::string message = "'"; // appended: GCC 12 warns falsely (-Wrestrict) about "'" + string
        message += printable(*part.material);
        message += "' is in no mtllib file; drawn with the quick-look material";
        context_.warnings().addLine(path_, part.line, "undefined material", message);
        return quickLookMaterial();
    }

    Mesh buildMesh()
    {
        Mesh mesh;
        mesh.name = fileNameOf(path_);
        mesh.material = quickLookMaterial();
        mesh.triangles.reserve(corners_.size() / 3);
        if (colors_.size() == positions_.size()) mesh.colors = colors_; // else some vertex has none: dropped
        if (anyFaceWithoutNormals_) {
            mesh.positions = std::move(positions_);
            for (std::size_t i = 0; i < corners_.size(); i += 3)
                mesh.triangles.push_back({corners_[i].position, corners_[i + 1].position, corners_[i + 2].position});
            return mesh;
        }
        // Position i keeps index i with the first normal it is used with; each
        // further (position, normal) pair becomes a new vertex at the end.
        // Positions no face uses get +Z (they are never drawn).
        mesh.positions = positions_;
        std::vector<std::int32_t> normalOf(positions_.size(), -1);
        std::unordered_map<std::uint64_t, std::uint32_t> split;
        const auto vertexFor = [&](const Corner& c) -> std::uint32_t {
            std::int32_t& n = normalOf[c.position];
            if (n < 0) n = c.normal;
            if (n == c.normal) return c.position;
            const std::uint64_t key = (std::uint64_t(c.position) << 32) | std::uint64_t(c.normal);
            const auto [it, inserted] = split.try_emplace(key, std::uint32_t(mesh.positions.size()));
            if (inserted) {
                if (mesh.positions.size() >= kMaxLoadedVertices)
                    throw Error(path_ + ": more than " + std::to_string(kMaxLoadedVertices) +
                                " vertices after splitting by normal");
                // The mesh gets as many normals as positions.
                const GeometryCount more{mesh.positions.size() + 1, mesh.positions.size() + 1, corners_.size() / 3};
                if (!budget_.fits(more)) budget_.require(path_ + " (vertices split by normal)", more);
                mesh.positions.push_back(positions_[c.position]);
                if (!mesh.colors.empty()) mesh.colors.push_back(colors_[c.position]);
                splitNormals_.push_back(std::uint32_t(c.normal));
            }
            return it->second;
        };
        for (std::size_t i = 0; i < corners_.size(); i += 3)
            mesh.triangles.push_back({vertexFor(corners_[i]), vertexFor(corners_[i + 1]), vertexFor(corners_[i + 2])});
        budget_.require(path_ + " (a normal for every vertex)",
                        {mesh.positions.size(), mesh.positions.size(), mesh.triangles.size()});
        mesh.normals.reserve(mesh.positions.size());
        for (std::int32_t n : normalOf) mesh.normals.push_back(n < 0 ? glm::vec3(0, 0, 1) : normals_[std::size_t(n)]);
        for (std::uint32_t n : splitNormals_) mesh.normals.push_back(normals_[n]);
        return mesh;
    }

    std::string_view text_;
    const std::string& path_;
    LoadContext& context_;
    LoadBudget& budget_;
    bool repairNormals_ = false; // a used normal may be a mark (normal_repair.h)
    ObjMaterials materials_;
    std::string object_, group_;
    std::optional<std::string> material_; // of the last usemtl
    std::vector<Part> parts_;
    // Parts by (label id, material id): labels_[id] is the label ("object/group").
    std::vector<std::string> labels_{std::string()};
    std::unordered_map<std::string, std::uint32_t> labelIds_{{std::string(), 0u}}, materialIds_;
    static constexpr std::uint32_t kNoMaterial = 0xffffffffu; // before the first usemtl
    std::uint32_t labelId_ = 0, materialId_ = kNoMaterial;
    std::unordered_map<std::uint64_t, std::uint32_t> partIndex_;
    std::unordered_set<std::string> materialLibrariesRead_; // each .mtl is read once
    std::uint32_t part_ = 0;
    bool partKnown_ = false;
    std::vector<std::uint32_t> partOfTriangle_;
    std::vector<glm::vec3> facePositions_;
    std::vector<std::array<std::uint32_t, 3>> faceTriangles_;
    std::size_t line_ = 0;
    std::vector<glm::vec3> positions_, normals_;
    std::vector<glm::vec3> colors_; // of the positions that gave one
    std::size_t texcoordCount_ = 0;
    std::vector<Corner> face_, corners_;
    std::vector<std::uint32_t> splitNormals_;
    bool anyFaceWithoutNormals_ = false;
};

} // namespace

std::vector<Mesh> loadObjBytes(std::string_view bytes, const std::string& name, LoadContext& context, bool wholeFile)
{
    // A UTF-8 byte order mark is no statement; UTF-16 text is not read
    // (said so, rather than as an unknown statement of odd bytes).
    if (bytes.substr(0, 3) == "\xEF\xBB\xBF") bytes.remove_prefix(3);
    if (bytes.substr(0, 2) == "\xFE\xFF" || bytes.substr(0, 2) == "\xFF\xFE")
        throwLineError(name, 1, "UTF-16 text is not supported (OBJ files are read as ASCII or UTF-8)");
    return ObjParser(bytes, name, context).parse(wholeFile);
}

} // namespace phongrast

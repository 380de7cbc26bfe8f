// Wavefront OBJ: v (with an optional r g b colour), vn and f statements (our
// own parser, so every error names file:line). Faces are fan-triangulated in file order, keeping the file's
// counter-clockwise winding. Corners "v", "v/vt", "v//vn" and "v/vt/vn" with
// 1-based or negative (relative) indices are accepted.
//
// Normals: a Mesh has one normal per position, but OBJ corners may pair one
// position with different normals; such a position is split into one vertex
// per distinct normal. If any face lacks normals, the file's normals are
// dropped and the whole mesh gets averaged normals later (mixing the two would
// leave seams that are neither the file's nor ours).
#include "phongrast/error.h"
#include "phongrast/load_scene.h"
#include "scene/load_context.h"
#include "scene/quick_look.h"
#include "scene/text_reader.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace phongrast {
namespace {

// Statements we read past: texture coordinates, grouping, materials, smoothing
// groups, and the free-form / display statements of the OBJ spec that have no
// meaning for a triangle rasterizer.
bool isIgnoredStatement(std::string_view k)
{
    static constexpr std::string_view ignored[] = {
        "vt", "vp", "o", "g", "s", "usemtl", "mtllib", "l", "p", "mg", "cstype", "deg", "bmat", "step",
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
    ObjParser(std::string_view text, const std::string& path, LoadBudget& budget)
        : text_(text), path_(path), budget_(budget)
    {
    }

    Mesh parse()
    {
        LineCursor lines(text_);
        std::string_view line;
        while (lines.next(line)) {
            line_ = lines.lineNumber();
            if (const std::size_t hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
            TokenCursor tokens(line);
            std::string_view keyword;
            if (!tokens.next(keyword)) continue;
            if (keyword == "v") readPosition(tokens);
            else if (keyword == "vn") readNormal(tokens);
            else if (keyword == "f") readFace(tokens);
            else if (keyword == "vt") ++texcoordCount_; // counted so that vt indices can be checked
            else if (!isIgnoredStatement(keyword)) fail("unknown statement '" + printable(keyword) + "'");
        }
        if (corners_.empty()) throw Error(path_ + ": no faces (points and lines are not drawn)");
        return buildMesh();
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

    void readNormal(TokenCursor& tokens)
    {
        if (normals_.size() >= kMaxLoadedVertices) fail("more than " + std::to_string(kMaxLoadedVertices) + " normals");
        requireBudget(0, 1, 0);
        const std::optional<glm::vec3> n = unitInDouble(readVec3(tokens, "normal", false));
        if (!n) fail("normal has zero length");
        normals_.push_back(*n);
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
        for (std::size_t i = 1; i + 1 < face_.size(); ++i) { // fan around the first corner
            corners_.push_back(face_[0]);
            corners_.push_back(face_[i]);
            corners_.push_back(face_[i + 1]);
        }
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
    LoadBudget& budget_;
    std::size_t line_ = 0;
    std::vector<glm::vec3> positions_, normals_;
    std::vector<glm::vec3> colors_; // of the positions that gave one
    std::size_t texcoordCount_ = 0;
    std::vector<Corner> face_, corners_;
    std::vector<std::uint32_t> splitNormals_;
    bool anyFaceWithoutNormals_ = false;
};

} // namespace

Mesh loadObjBytes(std::string_view bytes, const std::string& name, LoadContext& context)
{
    return ObjParser(bytes, name, context.budget()).parse();
}

} // namespace phongrast

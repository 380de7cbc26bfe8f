// JSON scene files (docs/SCENE_FORMAT.md is the definition). Every value is
// checked where it is read and errors name the JSON path:
// "scene.json: meshes[2].material.kd: expected a number or 3 numbers".
// Unknown keys are errors, so a typo never silently falls back to a default.
#include "phongrast/error.h"
#include "scene/camera_up.h"
#include "phongrast/load_scene.h"
#include "phongrast/procedural.h"
#include "scene/load_context.h"
#include "scene/quick_look.h"
#include "scene/text_reader.h"

#include <nlohmann/json.hpp>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace phongrast {
namespace {

using Json = nlohmann::json;

class SceneReader {
public:
    SceneReader(std::string_view text, const std::string& path, int width, int height, LoadContext& context)
        : text_(text), path_(path), width_(width), height_(height), context_(context)
    {
    }

    Scene read()
    {
        const Json root = parse();
        requireObject(root, "scene");
        checkKeys(root, "", {"camera", "lights", "background", "meshes"});
        Scene scene;
        const auto meshes = root.find("meshes");
        if (meshes == root.end()) fail("scene", "missing key \"meshes\"");
        if (!meshes->is_array() || meshes->empty()) fail("meshes", "expected a non-empty array of meshes");
        requireProceduralBudget(*meshes);
        for (std::size_t i = 0; i < meshes->size(); ++i) readMesh((*meshes)[i], "meshes[" + std::to_string(i) + "]", scene);
        if (const auto bg = root.find("background"); bg != root.end()) {
            scene.background = colour(*bg, "background");
        }
        if (const auto lights = root.find("lights"); lights != root.end()) scene.lighting = readLights(*lights, "lights");
        if (const auto camera = root.find("camera"); camera != root.end()) scene.camera = readCamera(*camera, "camera", scene);
        return scene;
    }

private:
    // ---- errors and checked access ----------------------------------------

    [[noreturn]] void fail(const std::string& where, const std::string& what) const
    {
        throw Error(path_ + ": " + where + ": " + what);
    }

    static std::string child(const std::string& parent, const std::string& key)
    {
        return parent.empty() ? key : parent + "." + key;
    }

    // JSON allows a key twice in one object and nlohmann keeps the last; a
    // scene file saying "kd" twice is a mistake either way, so it is an error
    // naming the key's path. The parser's callback sees each object's keys
    // as they are read; the stack holds the path of each open object or
    // array (and an array's next element index).
    struct OpenValue {
        bool object;
        std::string path;
        std::set<std::string> keys; // a set: a hostile file may give an object 100k keys
        std::string lastKey;
        int nextIndex = 0;
    };

    // Where the parser is: the path of the value being read.
    static std::string currentPath(const std::vector<OpenValue>& open)
    {
        if (open.empty()) return "scene";
        const OpenValue& top = open.back();
        return top.object ? child(top.path, top.lastKey) : top.path + "[" + std::to_string(top.nextIndex) + "]";
    }

    Json::parser_callback_t duplicateKeyCheck(std::vector<OpenValue>& open) const
    {
        return [this, &open](int, Json::parse_event_t event, Json& parsed) {
            using E = Json::parse_event_t;
            const auto childPath = [&] {
                if (open.empty()) return std::string();
                OpenValue& top = open.back();
                return top.object ? child(top.path, top.lastKey)
                                  : top.path + "[" + std::to_string(top.nextIndex++) + "]";
            };
            switch (event) {
            case E::object_start:
            case E::array_start: open.push_back({event == E::object_start, childPath(), {}, {}, 0}); break;
            case E::object_end:
            case E::array_end: open.pop_back(); break;
            case E::key: {
                OpenValue& top = open.back();
                const std::string key = parsed.get<std::string>();
                if (!top.keys.insert(key).second)
                    fail(child(top.path, key), "duplicate key (each key may appear once per object)");
                top.lastKey = key;
                break;
            }
            case E::value:
                // An array's number, string...: its objects and arrays were
                // counted at their start (some nlohmann versions also send
                // `value` when one ends).
                if (!open.empty() && !open.back().object && !parsed.is_structured()) ++open.back().nextIndex;
                break;
            }
            return true;
        };
    }

    Json parse() const
    {
        const std::string_view text = text_;
        // Every open level keeps its path, so deep nesting costs its depth
        // squared; a scene file needs 6 levels (meshes[0].transform.rotate.axis).
        if (const std::size_t at = jsonNestingBeyond(text, kMaxDepth); at != std::string::npos)
            throw Error(path_ + ": byte " + std::to_string(at) + ": JSON nested deeper than " +
                        std::to_string(kMaxDepth) + " levels");
        std::vector<OpenValue> open;
        try {
            return Json::parse(text, duplicateKeyCheck(open));
        } catch (const Json::parse_error& e) {
            // nlohmann counts the bytes read, the offending one included; we
            // report its 0-based offset like the other loaders. The message
            // keeps nlohmann's line and column.
            throw Error(path_ + ": byte " + std::to_string(e.byte > 0 ? e.byte - 1 : 0) + ": " + e.what());
        } catch (const Json::exception& e) {
            // Not a syntax error (a number beyond double range): nlohmann
            // gives no position, the open values say which value it was.
            throw Error(path_ + ": " + currentPath(open) + ": " + e.what());
        }
    }

    void requireObject(const Json& j, const std::string& where) const
    {
        if (!j.is_object()) fail(where, std::string("expected an object, got ") + j.type_name());
    }

    void checkKeys(const Json& j, const std::string& where, std::initializer_list<const char*> allowed) const
    {
        for (const auto& item : j.items()) {
            // A named reference, not a structured binding: C++20 lets a lambda
            // capture those, but clang 14 does not implement it yet.
            const std::string& key = item.key();
            if (std::any_of(allowed.begin(), allowed.end(), [&](const char* a) { return key == a; })) continue;
            std::string list;
            for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
            fail(child(where, key), "unknown key (expected one of: " + list + ")");
        }
    }

    float number(const Json& j, const std::string& where) const
    {
        if (!j.is_number()) fail(where, std::string("expected a number, got ") + j.type_name());
        const double v = j.get<double>();
        if (!std::isfinite(v) || std::abs(v) > 3.0e38) fail(where, "number is not finite in single precision");
        return float(v);
    }

    glm::vec3 vec3(const Json& j, const std::string& where) const
    {
        if (!j.is_array() || j.size() != 3) fail(where, "expected 3 numbers");
        return {number(j[0], where + "[0]"), number(j[1], where + "[1]"), number(j[2], where + "[2]")};
    }

    // 3 numbers, not all zero, normalised (in double: unitInDouble).
    glm::vec3 unitDirection(const Json& j, const std::string& where) const
    {
        const std::optional<glm::vec3> d = unitInDouble(vec3(j, where));
        if (!d) fail(where, "must not be zero");
        return *d;
    }

    // A number means grey (all three channels equal).
    glm::vec3 colour(const Json& j, const std::string& where) const
    {
        if (j.is_number()) return glm::vec3(number(j, where));
        if (!j.is_array() || j.size() != 3) fail(where, "expected a number or 3 numbers");
        return vec3(j, where);
    }

    glm::vec3 nonNegativeColour(const Json& j, const std::string& where) const
    {
        const glm::vec3 c = colour(j, where);
        if (glm::any(glm::lessThan(c, glm::vec3(0.0f)))) fail(where, "must not be negative");
        return c;
    }

    std::string string(const Json& j, const std::string& where) const
    {
        if (!j.is_string()) fail(where, std::string("expected a string, got ") + j.type_name());
        return j.get<std::string>();
    }

    Space space(const Json& j, const std::string& where) const
    {
        const std::string s = string(j, where);
        if (s == "world") return Space::World;
        if (s == "eye") return Space::Eye;
        fail(where, "expected \"world\" or \"eye\", got \"" + s + "\"");
    }

    // ---- meshes -------------------------------------------------------------

    void readMesh(const Json& j, const std::string& where, Scene& scene)
    {
        requireObject(j, where);
        checkKeys(j, where, {"source", "name", "transform", "matrix", "material", "shading", "crease"});
        const auto src = j.find("source");
        if (src == j.end()) fail(where, "missing key \"source\"");
        const std::string source = string(*src, child(where, "source"));
        std::vector<Mesh> meshes = loadSource(source, child(where, "source"));

        if (j.contains("transform") && j.contains("matrix")) fail(where, "give either \"transform\" or \"matrix\", not both");
        glm::mat4 model(1.0f);
        if (const auto t = j.find("transform"); t != j.end()) model = transform(*t, child(where, "transform"));
        if (const auto m = j.find("matrix"); m != j.end()) model = matrix(*m, child(where, "matrix"));

        std::optional<std::string> name;
        if (const auto n = j.find("name"); n != j.end()) name = string(*n, child(where, "name"));
        std::optional<Shading> shading;
        if (const auto s = j.find("shading"); s != j.end()) {
            const std::string value = string(*s, child(where, "shading"));
            if (value == "flat") shading = Shading::Flat;
            else if (value == "gouraud") shading = Shading::Gouraud;
            else if (value == "phong") shading = Shading::Phong;
            else fail(child(where, "shading"), "expected \"flat\", \"gouraud\" or \"phong\", got \"" + value + "\"");
        }
        std::optional<float> crease;
        if (const auto c = j.find("crease"); c != j.end()) {
            crease = number(*c, child(where, "crease"));
            if (*crease < 0.0f || *crease > 180.0f) fail(child(where, "crease"), "must be in [0, 180] degrees");
        }
        const Json* material = j.contains("material") ? &j["material"] : nullptr;
        if (material) {
            requireObject(*material, child(where, "material"));
            checkKeys(*material, child(where, "material"), {"ke", "ka", "kd", "ks", "n"});
        }

        for (std::size_t i = 0; i < meshes.size(); ++i) {
            Mesh& mesh = meshes[i];
            mesh.model = model * mesh.model;
            if (name) mesh.name = meshes.size() == 1 ? *name : *name + "#" + std::to_string(i);
            if (shading) mesh.shading = *shading;
            if (crease) mesh.creaseDegrees = *crease;
            if (material) applyMaterial(*material, child(where, "material"), mesh.material);
            scene.meshes.push_back(std::move(mesh));
        }
    }

    // The procedural sources, counted against the scene's budget before any
    // mesh is made: a few bytes of "sphere:20000000" each would otherwise make
    // every sphere before the last one that passes it. (Files are counted
    // as they load; their counts are not known before. A source that is not
    // a string or a bad name is left to readMesh to report.)
    void requireProceduralBudget(const Json& meshes) const
    {
        LoadBudget budget = context_.budget();
        for (std::size_t i = 0; i < meshes.size(); ++i) {
            const Json& mesh = meshes[i];
            if (!mesh.is_object() || !mesh.contains("source") || !mesh["source"].is_string()) continue;
            const std::string source = mesh["source"].get<std::string>();
            std::optional<GeometryCount> count;
            try {
                count = proceduralCount(source);
            } catch (const Error&) {
                continue;
            }
            if (!count) continue;
            budget.require(path_ + ": meshes[" + std::to_string(i) + "].source: " + source, *count);
            budget.add(*count);
        }
    }

    std::vector<Mesh> loadSource(const std::string& source, const std::string& where) const
    {
        std::optional<GeometryCount> count;
        try {
            count = proceduralCount(source);
        } catch (const Error& e) {
            fail(where, e.what());
        }
        if (count) {
            context_.budget().require(path_ + ": " + where + ": " + source, *count);
            std::vector<Mesh> meshes = std::move(makeProceduralScene(source, width_, height_)->meshes);
            for (const Mesh& m : meshes) context_.budget().add(countOf(m));
            return meshes;
        }
        if (!isMeshFileName(source))
            fail(where, "\"" + source + "\" is neither a procedural mesh (sphere:N, torus:N, quads:K) nor a .obj, " +
                            ".ply, .gltf or .glb file");
        // Relative to the scene file's directory, and inside it (load_scene.h).
        const ReferencedFile file = context_.readReferenced(path_, source, where);
        const HeldBytes held(context_.budget(), file.bytes.size());
        try {
            return loadMeshBytes(file.bytes, file.path, context_);
        } catch (const Error& e) {
            fail(where, e.what());
        }
    }

    // 16 numbers, column-major.
    glm::mat4 matrix16(const Json& j, const std::string& where) const
    {
        if (!j.is_array() || j.size() != 16) fail(where, "expected 16 numbers (column-major)");
        glm::mat4 m;
        for (int i = 0; i < 16; ++i) glm::value_ptr(m)[i] = number(j[std::size_t(i)], where + "[" + std::to_string(i) + "]");
        return m;
    }

    glm::mat4 matrix(const Json& j, const std::string& where) const
    {
        const glm::mat4 m = matrix16(j, where);
        if (std::abs(glm::determinant(glm::mat3(m))) < 1e-30f) fail(where, "matrix is singular");
        return m;
    }

    // model = translate * rotate * scale.
    glm::mat4 transform(const Json& j, const std::string& where) const
    {
        requireObject(j, where);
        checkKeys(j, where, {"translate", "rotate", "scale"});
        glm::mat4 m(1.0f);
        if (const auto t = j.find("translate"); t != j.end()) m = glm::translate(m, vec3(*t, child(where, "translate")));
        if (const auto r = j.find("rotate"); r != j.end()) m = m * rotation(*r, child(where, "rotate"));
        if (const auto s = j.find("scale"); s != j.end()) {
            const glm::vec3 scale = colour(*s, child(where, "scale")); // a number scales uniformly
            if (scale.x == 0.0f || scale.y == 0.0f || scale.z == 0.0f) fail(child(where, "scale"), "must not be zero");
            m = glm::scale(m, scale);
        }
        return m;
    }

    // {"axis": [x, y, z], "degrees": a} or {"euler": [x, y, z]} in degrees,
    // applied about X first, then Y, then Z (R = Rz Ry Rx).
    glm::mat4 rotation(const Json& j, const std::string& where) const
    {
        requireObject(j, where);
        checkKeys(j, where, {"axis", "degrees", "euler"});
        if (const auto e = j.find("euler"); e != j.end()) {
            if (j.contains("axis") || j.contains("degrees")) fail(where, "give either \"euler\" or \"axis\" and \"degrees\"");
            const glm::vec3 a = glm::radians(vec3(*e, child(where, "euler")));
            return glm::rotate(glm::mat4(1.0f), a.z, {0, 0, 1}) * glm::rotate(glm::mat4(1.0f), a.y, {0, 1, 0}) *
                   glm::rotate(glm::mat4(1.0f), a.x, {1, 0, 0});
        }
        const auto axis = j.find("axis");
        const auto degrees = j.find("degrees");
        if (axis == j.end() || degrees == j.end()) fail(where, "expected \"axis\" and \"degrees\", or \"euler\"");
        const glm::vec3 a = unitDirection(*axis, child(where, "axis"));
        return glm::rotate(glm::mat4(1.0f), glm::radians(number(*degrees, child(where, "degrees"))), a);
    }

    void applyMaterial(const Json& j, const std::string& where, Material& m) const
    {
        if (const auto v = j.find("ke"); v != j.end()) m.ke = nonNegativeColour(*v, child(where, "ke"));
        if (const auto v = j.find("ka"); v != j.end()) m.ka = nonNegativeColour(*v, child(where, "ka"));
        if (const auto v = j.find("kd"); v != j.end()) m.kd = nonNegativeColour(*v, child(where, "kd"));
        if (const auto v = j.find("ks"); v != j.end()) m.ks = nonNegativeColour(*v, child(where, "ks"));
        if (const auto v = j.find("n"); v != j.end()) {
            m.n = number(*v, child(where, "n"));
            if (m.n < 1.0f || m.n > 1e6f) fail(child(where, "n"), "must be in [1, 1e6]");
        }
    }

    // ---- lights and camera --------------------------------------------------

    Lighting readLights(const Json& j, const std::string& where) const
    {
        requireObject(j, where);
        checkKeys(j, where, {"ambient", "point", "directional"});
        Lighting l;
        if (const auto a = j.find("ambient"); a != j.end()) l.ambient = nonNegativeColour(*a, child(where, "ambient"));
        if (const auto p = j.find("point"); p != j.end()) {
            if (!p->is_array()) fail(child(where, "point"), "expected an array of point lights");
            for (std::size_t i = 0; i < p->size(); ++i) {
                const std::string w = child(where, "point") + "[" + std::to_string(i) + "]";
                const Json& e = (*p)[i];
                requireObject(e, w);
                checkKeys(e, w, {"position", "intensity", "c1", "c2", "c3", "space"});
                PointLight light;
                if (!e.contains("position")) fail(w, "missing key \"position\"");
                light.position = vec3(e["position"], child(w, "position"));
                if (e.contains("intensity")) light.intensity = nonNegativeColour(e["intensity"], child(w, "intensity"));
                float* c[] = {&light.c1, &light.c2, &light.c3};
                const char* names[] = {"c1", "c2", "c3"};
                for (int k = 0; k < 3; ++k)
                    if (e.contains(names[k])) {
                        *c[k] = number(e[names[k]], child(w, names[k]));
                        if (*c[k] < 0.0f) fail(child(w, names[k]), "must not be negative");
                    }
                if (light.c1 + light.c2 + light.c3 <= 0.0f) fail(w, "c1, c2 and c3 are all zero");
                if (e.contains("space")) light.space = space(e["space"], child(w, "space"));
                l.points.push_back(light);
            }
        }
        if (const auto d = j.find("directional"); d != j.end()) {
            if (!d->is_array()) fail(child(where, "directional"), "expected an array of directional lights");
            for (std::size_t i = 0; i < d->size(); ++i) {
                const std::string w = child(where, "directional") + "[" + std::to_string(i) + "]";
                const Json& e = (*d)[i];
                requireObject(e, w);
                checkKeys(e, w, {"direction", "intensity", "space"});
                DirectionalLight light;
                if (!e.contains("direction")) fail(w, "missing key \"direction\"");
                light.towardsLight = unitDirection(e["direction"], child(w, "direction"));
                if (e.contains("intensity")) light.intensity = nonNegativeColour(e["intensity"], child(w, "intensity"));
                if (e.contains("space")) light.space = space(e["space"], child(w, "space"));
                l.directionals.push_back(light);
            }
        }
        return l;
    }

    // near and far, when not given, enclose the scene's bounding sphere. A
    // camera given as "eyeFromWorld" and "clipFromEye" matrices has nothing
    // else.
    Camera readCamera(const Json& j, const std::string& where, const Scene& scene) const
    {
        requireObject(j, where);
        if (j.contains("eyeFromWorld") || j.contains("clipFromEye")) {
            checkKeys(j, where, {"eyeFromWorld", "clipFromEye"});
            if (!j.contains("eyeFromWorld")) fail(where, "missing key \"eyeFromWorld\" (given with \"clipFromEye\")");
            if (!j.contains("clipFromEye")) fail(where, "missing key \"clipFromEye\" (given with \"eyeFromWorld\")");
            Camera c;
            c.matrices = CameraMatrices{matrix16(j["eyeFromWorld"], child(where, "eyeFromWorld")),
                                        matrix16(j["clipFromEye"], child(where, "clipFromEye"))};
            return c;
        }
        checkKeys(j, where, {"eye", "target", "up", "fovy", "near", "far", "projection", "height"});
        Camera c;
        if (const auto p = j.find("projection"); p != j.end()) {
            const std::string kind = string(*p, child(where, "projection"));
            if (kind == "orthographic") c.projection = Projection::Orthographic;
            else if (kind != "perspective")
                fail(child(where, "projection"), "\"" + kind + "\" is neither \"perspective\" nor \"orthographic\"");
        }
        const bool ortho = c.projection == Projection::Orthographic;
        if (j.contains("height")) {
            if (!ortho) fail(child(where, "height"), "is for \"projection\": \"orthographic\" cameras (fovy is perspective's)");
            c.orthoHeight = number(j["height"], child(where, "height"));
            if (!(c.orthoHeight > 0.0f)) fail(child(where, "height"), "must be positive");
        }
        if (ortho && j.contains("fovy")) fail(child(where, "fovy"), "is for perspective cameras (height is orthographic's)");
        if (!j.contains("eye")) fail(where, "missing key \"eye\"");
        if (!j.contains("target")) fail(where, "missing key \"target\"");
        c.eye = vec3(j["eye"], child(where, "eye"));
        c.target = vec3(j["target"], child(where, "target"));
        if (c.eye == c.target) fail(where, "eye and target are the same point");
        if (j.contains("up")) c.up = vec3(j["up"], child(where, "up"));
        const glm::vec3 forward = c.target - c.eye;
        if (upIsDegenerate(forward, c.up)) fail(child(where, "up"), "is zero or parallel to the view direction");
        if (j.contains("fovy")) {
            c.fovyDegrees = number(j["fovy"], child(where, "fovy"));
            if (!(c.fovyDegrees > 0.0f && c.fovyDegrees < 180.0f)) fail(child(where, "fovy"), "must be in (0, 180) degrees");
        }
        fitNearFar(c, boundingSphere(scene));
        if (j.contains("near")) {
            c.near = number(j["near"], child(where, "near"));
            if (!ortho && !(c.near > 0.0f)) fail(child(where, "near"), "must be positive");
        }
        if (j.contains("far")) c.far = number(j["far"], child(where, "far"));
        if (!(c.far > c.near)) fail(where, "far (" + std::to_string(c.far) + ") must be greater than near (" + std::to_string(c.near) + ")");
        return c;
    }

    static constexpr std::size_t kMaxDepth = 32;

    std::string_view text_;
    const std::string& path_;
    int width_, height_;
    LoadContext& context_;
};

} // namespace

Scene loadSceneJsonBytes(std::string_view bytes, const std::string& name, int width, int height, LoadContext& context)
{
    return SceneReader(bytes, name, width, height, context).read();
}

} // namespace phongrast

// Checks a scene and render options before anything is drawn, so that bad
// input is an Error naming the mesh and element, never a crash or NaN image.
#include "frame/validate_scene.h"

#include "phongrast/error.h"
#include "phongrast/render.h"
#include "scene/camera_up.h"
#include "scene/quick_look.h"

#include <glm/gtc/matrix_transform.hpp>

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>
#include <sstream>
#include <string>

namespace phongrast {
namespace {

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// The per-element checks run every frame over every vertex and index, so they
// go block by block: a branch-free pass over the block (GCC vectorises these
// integer OR reductions) that can only pass when no element in it is bad, and
// only where it does not pass, the plain element-by-element test, which finds
// the same first bad element and so gives the same message.
constexpr std::size_t kBlock = 1024;

// Blocks per task of the parallel pass: a big mesh is checked on every frame
// before anything else can start, so its blocks are checked on all of the
// caller's workers (the Renderer calls this in its arena).
constexpr std::size_t kBlocksPerTask = 16;

// The first i < n with bad(i), where blockGood(first, count) is true only if
// none of the count elements from first is bad. The blocks are checked in
// parallel; only when one fails is the first bad element searched for, in
// order, so the message names the same element at any thread count.
template <class BlockGood, class Bad>
std::optional<std::size_t> firstBad(std::size_t n, const BlockGood& blockGood, const Bad& bad)
{
    const std::size_t blocks = (n + kBlock - 1) / kBlock;
    const bool allGood = tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, blocks, kBlocksPerTask), true,
        [&](const tbb::blocked_range<std::size_t>& r, bool good) {
            for (std::size_t b = r.begin(); b < r.end() && good; ++b)
                good = blockGood(b * kBlock, std::min(kBlock, n - b * kBlock));
            return good;
        },
        [](bool a, bool b) { return a && b; });
    if (allGood) return std::nullopt;
    for (std::size_t first = 0; first < n; first += kBlock) {
        const std::size_t count = std::min(kBlock, n - first);
        if (blockGood(first, count)) continue;
        for (std::size_t i = first; i < first + count; ++i)
            if (bad(i)) return i;
    }
    return std::nullopt;
}

// Element w of v[0 .. n) seen as 3n packed 32-bit words (glm's vec3 and uvec3
// are three packed members, as glm::value_ptr assumes): flat loops over words
// vectorise, loops over x, y, z do not.
template <class Vec3>
std::uint32_t word(const Vec3* v, std::size_t w)
{
    std::uint32_t u;
    std::memcpy(&u, reinterpret_cast<const unsigned char*>(v) + 4 * w, sizeof u);
    return u;
}

// Bit 31 is set for inf and NaN: |bits| + 2^23 carries into it exactly when
// the exponent is all ones.
std::uint32_t nonFiniteBit(std::uint32_t bits) { return (bits & 0x7fffffffu) + 0x00800000u; }

// Bit 31 is set for |f| < 2^-63 (|bits| below 0x20000000): a wide margin over
// the |f| <= 2^-75 whose square rounds to 0. A normal with one component
// above it has x^2 + y^2 + z^2 > 0.
std::uint32_t tinyBit(std::uint32_t bits) { return (bits & 0x7fffffffu) - 0x20000000u; }

bool allFinite(const glm::vec3* v, std::size_t n)
{
    std::uint32_t acc = 0;
    for (std::size_t w = 0; w < 3 * n; ++w) acc |= nonFiniteBit(word(v, w));
    return (acc >> 31) == 0;
}

// Finite and non-zero, for sure when no component is tiny; else per vertex,
// with the squared length glm::length takes the root of.
bool allFiniteNonZero(const glm::vec3* v, std::size_t n)
{
    std::uint32_t acc = 0;
    for (std::size_t w = 0; w < 3 * n; ++w) acc |= nonFiniteBit(word(v, w)) | tinyBit(word(v, w));
    if ((acc >> 31) == 0) return true;
    if (!allFinite(v, n)) return false;
    std::uint32_t zero = 0;
    for (std::size_t i = 0; i < n; ++i) zero |= glm::dot(v[i], v[i]) == 0.0f;
    return zero == 0;
}

// Finite and >= 0 for sure when no word has its sign bit set or is inf or
// NaN (-0, which passes the per-element test, fails only the block test).
bool allFiniteNonNegative(const glm::vec3* v, std::size_t n)
{
    std::uint32_t acc = 0;
    for (std::size_t w = 0; w < 3 * n; ++w) acc |= nonFiniteBit(word(v, w)) | word(v, w);
    return (acc >> 31) == 0;
}

// Every index < n for sure when their OR is (no index exceeds their OR); else
// compared one by one.
bool allBelow(const glm::uvec3* t, std::size_t count, std::size_t n)
{
    std::uint32_t any = 0;
    for (std::size_t w = 0; w < 3 * count; ++w) any |= word(t, w);
    if (any < n) return true;
    if (n > 0xffffffffu) return true; // above every uint32
    const std::uint32_t limit = std::uint32_t(n);
    std::uint32_t over = 0;
    for (std::size_t w = 0; w < 3 * count; ++w) over |= word(t, w) >= limit;
    return over == 0;
}

void requireFinite(const glm::vec3& v, const std::string& what, const std::string& hint = "")
{
    if (!finite(v)) throw Error(what + " is not finite" + hint);
}

// Light is never negative: the illumination equation's terms are all >= 0
// (the kernels' error bounds rely on it), as scene files already require.
// What the quick-look camera can be fitted to.
bool usableSphere(const glm::vec4& s) { return finite(glm::vec3(s)) && s.w > 0.0f && s.w <= FLT_MAX; }

void requireLight(const glm::vec3& v, const std::string& what)
{
    requireFinite(v, what);
    if (v.x < 0.0f || v.y < 0.0f || v.z < 0.0f) throw Error(what + " is negative");
}

} // namespace

void validateMaterial(const Material& m, const std::string& where)
{
    const glm::vec3* coefficients[] = {&m.ke, &m.ka, &m.kd, &m.ks};
    const char* names[] = {"ke", "ka", "kd", "ks"};
    for (int i = 0; i < 4; ++i) {
        requireFinite(*coefficients[i], where + ": material " + names[i]);
        if (glm::any(glm::lessThan(*coefficients[i], glm::vec3(0.0f))))
            throw Error(where + ": material " + names[i] + " is negative");
    }
    if (!(m.n >= 1.0f && m.n <= 1e6f)) throw Error(where + ": material exponent n must be in [1, 1e6]");
}

void validateCameraShape(const Camera& c, const std::string& what, const std::string& hint)
{
    if (c.matrices) {
        for (const auto& [m, name] : {std::pair{&c.matrices->eyeFromWorld, "eyeFromWorld"},
                                      std::pair{&c.matrices->clipFromEye, "clipFromEye"}})
            for (int i = 0; i < 4; ++i)
                for (int j = 0; j < 4; ++j)
                    if (!std::isfinite((*m)[i][j])) throw Error(what + " " + name + " matrix is not finite" + hint);
        return;
    }
    requireFinite(c.eye, what + " eye", hint);
    requireFinite(c.target, what + " target", hint);
    requireFinite(c.up, what + " up", hint);
    const glm::vec3 forward = c.target - c.eye;
    if (glm::length(forward) == 0.0f) throw Error(what + " eye and target are the same point" + hint);
    if (!std::isfinite(glm::dot(forward, forward)))
        throw Error(what + " eye and target are too far apart (their squared distance overflows a float)" + hint);
    if (!std::isfinite(glm::dot(c.up, c.up))) throw Error(what + " up is too long (its squared length overflows a float)" + hint);
    if (upIsDegenerate(forward, c.up)) throw Error(what + " up is zero or parallel to the view direction" + hint);
    if (c.projection == Projection::Perspective) {
        if (!(c.fovyDegrees > 0.0f && c.fovyDegrees < 180.0f))
            throw Error(what + " fovy must be in (0, 180) degrees" + hint);
        if (!(c.near > 0.0f && c.far > c.near && std::isfinite(c.far)))
            throw Error(what + " needs 0 < near < far (finite)" + hint);
    } else if (c.projection == Projection::Orthographic) {
        if (!(c.orthoHeight > 0.0f && std::isfinite(c.orthoHeight)))
            throw Error(what + " orthoHeight must be finite and positive" + hint);
        if (!(std::isfinite(c.near) && c.far > c.near && std::isfinite(c.far)))
            throw Error(what + " needs near < far (finite)" + hint);
    } else {
        throw Error(what + " projection " + std::to_string(int(c.projection)) + " is neither perspective nor orthographic" + hint);
    }
}

namespace {

// Builds the matrices exactly as every frame uses them (this View is the one
// the frame, the reference and the picker are given), then checks that they
// are finite and invertible (the picker inverts them), which the range checks
// alone miss for huge or tiny values: an eye at 1e38 whose distance to the
// target overflows, a denormal near plane or field of view.
View buildView(const Camera& c, int width, int height, const std::string& what, const std::string& hint)
{
    View v;
    v.width = width;
    v.height = height;
    const float aspect = float(width) / float(height);
    std::ostringstream params;
    if (c.matrices) {
        v.eyeFromWorld = c.matrices->eyeFromWorld;
        v.clipFromEye = c.matrices->clipFromEye;
    } else {
        v.eyeFromWorld = glm::lookAtRH(c.eye, c.target, c.up);
        if (c.projection == Projection::Perspective) {
            v.clipFromEye = glm::perspectiveRH_ZO(glm::radians(c.fovyDegrees), aspect, c.near, c.far);
            params << " (fovy " << c.fovyDegrees << " degrees, near " << c.near << ", far " << c.far << ")";
        } else {
            const float h = 0.5f * c.orthoHeight, w = h * aspect;
            v.clipFromEye = glm::orthoRH_ZO(-w, w, -h, h, c.near, c.far);
            params << " (orthoHeight " << c.orthoHeight << ", near " << c.near << ", far " << c.far << ")";
        }
    }
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            if (!std::isfinite(v.eyeFromWorld[i][j])) throw Error(what + " view matrix is not finite" + hint);
            if (!std::isfinite(v.clipFromEye[i][j]))
                throw Error(what + " projection" + params.str() + " is not finite" + hint);
        }
    const glm::mat4& p = v.clipFromEye;
    // Two kinds of projection: perspective, w = -z_eye with a depth that
    // depends on z alone (its rays meet at the eye-space origin and its near
    // and far planes face the eye), and affine, w = 1 (orthographic and
    // oblique). The lighting finds a pixel's eye-space point from its depth
    // by one of these two forms (shade/eye_from_pixel.h), the picker its rays.
    v.perspective = p[0][3] == 0.0f && p[1][3] == 0.0f && p[2][3] == -1.0f && p[3][3] == 0.0f && p[0][2] == 0.0f &&
                    p[1][2] == 0.0f;
    const bool affine = p[0][3] == 0.0f && p[1][3] == 0.0f && p[2][3] == 0.0f && p[3][3] == 1.0f;
    if (!v.perspective && !affine)
        throw Error(what + " clipFromEye is neither a perspective projection (clip w = -z, depth from z alone) nor an "
                           "affine one (clip w = 1)" + hint);
    if (c.matrices) {
        // Invertible in float terms: a determinant far from underflow, of a
        // product whose rows are all of ordinary size.
        const double det = glm::determinant(glm::dmat4(p) * glm::dmat4(v.eyeFromWorld));
        if (!(std::abs(det) >= 1e-30 && std::isfinite(det)))
            throw Error(what + " matrices are singular (clipFromEye * eyeFromWorld has determinant " +
                        std::to_string(det) + ")" + hint);
        if (v.perspective) {
            // Depth z/w = (p22 z + p32) / -z is 0 at z = -p32 / p22 and 1 at z = -p32 / (p22 + 1).
            const double nearDepth = double(p[3][2]) / double(p[2][2]);
            const double farDepth = double(p[3][2]) / (double(p[2][2]) + 1.0);
            if (!(nearDepth > 0.0 && farDepth > nearDepth && std::isfinite(farDepth) && farDepth <= FLT_MAX))
                throw Error(what + " clipFromEye is a perspective projection without 0 < near < far in front of the eye" +
                            hint);
            v.near = float(nearDepth);
            v.far = float(farDepth);
        }
        return v;
    }
    if (c.projection == Projection::Perspective) {
        // Its determinant is p00 p11 p32 (p23 = -1); a factor below FLT_MIN (a
        // denormal, which SIMD code flushes to zero) makes it singular.
        if (!(std::abs(p[0][0]) >= FLT_MIN && std::abs(p[1][1]) >= FLT_MIN && std::abs(p[3][2]) >= FLT_MIN))
            throw Error(what + " projection" + params.str() + " is singular (near * far underflows)" + hint);
        v.near = c.near;
        v.far = c.far;
    } else if (!(std::abs(p[0][0]) >= FLT_MIN && std::abs(p[1][1]) >= FLT_MIN && std::abs(p[2][2]) >= FLT_MIN)) {
        throw Error(what + " projection" + params.str() + " is singular" + hint);
    }
    return v;
}

} // namespace

View cameraView(const Camera& camera, int width, int height, const std::string& what, const std::string& hint)
{
    validateCameraShape(camera, what, hint);
    return buildView(camera, width, height, what, hint);
}

void validateLighting(const Lighting& l)
{
    requireLight(l.ambient, "ambient light");
    for (std::size_t i = 0; i < l.points.size(); ++i) {
        const PointLight& p = l.points[i];
        const std::string where = "point light " + std::to_string(i);
        requireFinite(p.position, where + " position");
        requireLight(p.intensity, where + " intensity");
        if (!(p.c1 >= 0.0f && p.c2 >= 0.0f && p.c3 >= 0.0f && std::isfinite(p.c1 + p.c2 + p.c3)))
            throw Error(where + ": attenuation c1, c2, c3 must be finite and >= 0");
    }
    for (std::size_t i = 0; i < l.directionals.size(); ++i) {
        const DirectionalLight& d = l.directionals[i];
        const std::string where = "directional light " + std::to_string(i);
        requireFinite(d.towardsLight, where + " direction");
        requireLight(d.intensity, where + " intensity");
        if (glm::length(d.towardsLight) == 0.0f) throw Error(where + ": direction is zero");
    }
}

void validateBackground(const glm::vec3& background) { requireFinite(background, "background colour"); }

void validateOptions(const RenderOptions& o)
{
    if (o.width < 1 || o.height < 1 || o.width > kMaxImageSide || o.height > kMaxImageSide)
        throw Error("image size " + std::to_string(o.width) + "x" + std::to_string(o.height) +
                    " is outside 1x1 .. " + std::to_string(kMaxImageSide) + "x" + std::to_string(kMaxImageSide));
    const bool chosenPerFrame = o.tileWidth == 0 && o.tileHeight == 0;
    if (!chosenPerFrame && (o.tileWidth < 8 || o.tileHeight < 8 || o.tileWidth > kMaxTileSide ||
                            o.tileHeight > kMaxTileSide || o.tileWidth % 8 != 0 || o.tileHeight % 8 != 0))
        throw Error("tile size " + std::to_string(o.tileWidth) + "x" + std::to_string(o.tileHeight) +
                    " must be 0x0 (chosen per frame) or a multiple of 8 from 8 to 1024 on each side");
    if (o.threads < 0 || o.threads > kMaxThreads)
        throw Error("thread count " + std::to_string(o.threads) + " is outside 0 .. " + std::to_string(kMaxThreads));
}

void validateMeshGeometry(const Mesh& mesh, const std::string& where)
{
    const glm::vec3* positions = mesh.positions.data();
    if (const auto i = firstBad(
            mesh.positions.size(), [&](std::size_t first, std::size_t n) { return allFinite(positions + first, n); },
            [&](std::size_t i) { return !finite(positions[i]); }))
        throw Error(where + ": position " + std::to_string(*i) + " is not finite");
    if (!mesh.normals.empty()) {
        if (mesh.normals.size() != mesh.positions.size())
            throw Error(where + ": " + std::to_string(mesh.normals.size()) + " normals for " +
                        std::to_string(mesh.positions.size()) + " positions");
        const glm::vec3* normals = mesh.normals.data();
        if (const auto i = firstBad(
                mesh.normals.size(),
                [&](std::size_t first, std::size_t n) { return allFiniteNonZero(normals + first, n); },
                [&](std::size_t i) { return !finite(normals[i]) || glm::length(normals[i]) == 0.0f; }))
            throw Error(where + ": normal " + std::to_string(*i) + " is not a finite non-zero vector");
    }
    if (!mesh.colors.empty()) {
        if (mesh.colors.size() != mesh.positions.size())
            throw Error(where + ": " + std::to_string(mesh.colors.size()) + " colours for " +
                        std::to_string(mesh.positions.size()) + " positions");
        const glm::vec3* colors = mesh.colors.data();
        if (const auto i = firstBad(
                mesh.colors.size(),
                [&](std::size_t first, std::size_t n) { return allFiniteNonNegative(colors + first, n); },
                [&](std::size_t i) { return !finite(colors[i]) || glm::any(glm::lessThan(colors[i], glm::vec3(0.0f))); }))
            throw Error(where + ": colour " + std::to_string(*i) + " is not finite and >= 0 (it is a kd and ka)");
    }
    const glm::uvec3* triangles = mesh.triangles.data();
    const std::size_t vertexCount = mesh.positions.size();
    const auto badVertex = [&](std::size_t t) {
        for (int k = 0; k < 3; ++k)
            if (triangles[t][k] >= vertexCount) return k;
        return -1;
    };
    if (const auto t = firstBad(
            mesh.triangles.size(),
            [&](std::size_t first, std::size_t n) { return allBelow(triangles + first, n, vertexCount); },
            [&](std::size_t t) { return badVertex(t) >= 0; }))
        throw Error(where + ": triangle " + std::to_string(*t) + " uses vertex " +
                    std::to_string(triangles[*t][badVertex(*t)]) + " of " + std::to_string(vertexCount));
}

void validateModel(const glm::mat4& model, const std::string& where)
{
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(model[c][r])) throw Error(where + ": model matrix is not finite");
    if (std::abs(glm::determinant(glm::mat3(model))) < 1e-30f)
        throw Error(where + ": model matrix is singular (normals cannot be transformed)");
    // The Picker's Embree instances and the normal transform are affine.
    if (model[0][3] != 0.0f || model[1][3] != 0.0f || model[2][3] != 0.0f || model[3][3] != 1.0f)
        throw Error(where + ": model matrix is not affine (its last row must be 0 0 0 1)");
}

void validateCrease(float creaseDegrees, const std::string& where)
{
    if (!(creaseDegrees >= 0.0f && creaseDegrees <= 180.0f))
        throw Error(where + ": crease angle must be in [0, 180] degrees");
}

void validateMeshSettings(const Mesh& mesh, const std::string& where)
{
    validateModel(mesh.model, where);
    validateCrease(mesh.creaseDegrees, where);
    validateMaterial(mesh.material, where);
}

View sceneView(const std::optional<Camera>& camera, const glm::vec4& sphere, bool sphereGiven, int width, int height)
{
    if (camera) return cameraView(*camera, width, height, "camera");
    // Without a camera the quick-look one is fitted to the bounding sphere: it
    // must pass the same checks, or a scene whose extent overflows (or a bad
    // quickLookSphere) would render a blank image and make Embree assert in
    // the Picker. (The quick-look lights cope with any radius, even an
    // infinite one.)
    std::ostringstream s;
    s << "the scene's " << (sphereGiven ? "quickLookSphere" : "bounding sphere") << " (centre (" << sphere.x << ", "
      << sphere.y << ", " << sphere.z << "), radius " << sphere.w << ")";
    const std::string described = s.str();
    if (!usableSphere(sphere)) {
        if (sphereGiven) throw Error(described + " is not a finite sphere of positive radius");
        throw Error(described + " is not a finite sphere of positive radius, which the quick-look camera needs; give "
                                "the scene a camera");
    }
    return cameraView(quickLookCamera(sphere), width, height, "quick-look camera",
                      " (it is fitted to " + described + "; give the scene a camera)");
}

View validateScene(const Scene& scene, const RenderOptions& o)
{
    std::optional<glm::vec4> fittedSphere;
    return validateScene(scene, o, fittedSphere);
}

View validateScene(const Scene& scene, const RenderOptions& o, std::optional<glm::vec4>& fittedSphere)
{
    fittedSphere.reset();
    validateOptions(o);
    for (std::size_t mi = 0; mi < scene.meshes.size(); ++mi) {
        const Mesh& mesh = scene.meshes[mi];
        const std::string where = meshLabel(mesh, mi);
        validateMeshGeometry(mesh, where);
        validateMeshSettings(mesh, where);
    }
    if (scene.quickLookSphere && needsSphere(scene.camera, scene.lighting) && !usableSphere(*scene.quickLookSphere))
        sceneView(std::nullopt, *scene.quickLookSphere, true, o.width, o.height); // throws, naming it
    if (needsSphere(scene.camera, scene.lighting)) fittedSphere = boundingSphere(scene);
    const View view = sceneView(scene.camera, fittedSphere.value_or(glm::vec4(0, 0, 0, 1)),
                                scene.quickLookSphere.has_value(), o.width, o.height);
    if (scene.lighting) validateLighting(*scene.lighting);
    validateBackground(scene.background);
    return view;
}

} // namespace phongrast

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
void requireLight(const glm::vec3& v, const std::string& what)
{
    requireFinite(v, what);
    if (v.x < 0.0f || v.y < 0.0f || v.z < 0.0f) throw Error(what + " is negative");
}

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

// Frame setup (frame/frame_context.cpp) builds its matrices from the camera
// exactly like this; the checks below make sure they are finite and the
// projection invertible (the Picker inverts it), which the plain range checks
// alone miss for huge or tiny values: an eye at 1e38 whose distance to the
// target overflows, a denormal near plane or field of view.
void validateCamera(const Camera& c, const std::string& what, const RenderOptions& o, const std::string& hint = "")
{
    requireFinite(c.eye, what + " eye", hint);
    requireFinite(c.target, what + " target", hint);
    requireFinite(c.up, what + " up", hint);
    const glm::vec3 forward = c.target - c.eye;
    if (glm::length(forward) == 0.0f) throw Error(what + " eye and target are the same point" + hint);
    if (!std::isfinite(glm::dot(forward, forward)))
        throw Error(what + " eye and target are too far apart (their squared distance overflows a float)" + hint);
    if (!std::isfinite(glm::dot(c.up, c.up))) throw Error(what + " up is too long (its squared length overflows a float)" + hint);
    if (upIsDegenerate(forward, c.up)) throw Error(what + " up is zero or parallel to the view direction" + hint);
    if (!(c.fovyDegrees > 0.0f && c.fovyDegrees < 180.0f)) throw Error(what + " fovy must be in (0, 180) degrees" + hint);
    if (!(c.near > 0.0f && c.far > c.near && std::isfinite(c.far)))
        throw Error(what + " needs 0 < near < far (finite)" + hint);
    const glm::mat4 view = glm::lookAtRH(c.eye, c.target, c.up);
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            if (!std::isfinite(view[i][j])) throw Error(what + " view matrix is not finite" + hint);
    const glm::mat4 p = glm::perspectiveRH_ZO(glm::radians(c.fovyDegrees), float(o.width) / float(o.height), c.near, c.far);
    std::ostringstream params;
    params << " (fovy " << c.fovyDegrees << " degrees, near " << c.near << ", far " << c.far << ")";
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            if (!std::isfinite(p[i][j])) throw Error(what + " projection" + params.str() + " is not finite" + hint);
    // Its determinant is p00 p11 p32 (p23 = -1); a factor below FLT_MIN (a
    // denormal, which SIMD code flushes to zero) makes it singular.
    if (!(std::abs(p[0][0]) >= FLT_MIN && std::abs(p[1][1]) >= FLT_MIN && std::abs(p[3][2]) >= FLT_MIN))
        throw Error(what + " projection" + params.str() + " is singular (near * far underflows)" + hint);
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

} // namespace

std::string meshLabel(const Mesh& mesh, std::size_t index)
{
    std::ostringstream s;
    s << "mesh " << index;
    if (!mesh.name.empty()) s << " '" << mesh.name << "'";
    return s.str();
}

void validateScene(const Scene& scene, const RenderOptions& o)
{
    std::optional<glm::vec4> fittedSphere;
    validateScene(scene, o, fittedSphere);
}

void validateScene(const Scene& scene, const RenderOptions& o, std::optional<glm::vec4>& fittedSphere)
{
    fittedSphere.reset();
    if (o.width < 1 || o.height < 1 || o.width > kMaxImageSide || o.height > kMaxImageSide)
        throw Error("image size " + std::to_string(o.width) + "x" + std::to_string(o.height) +
                    " is outside 1x1 .. " + std::to_string(kMaxImageSide) + "x" + std::to_string(kMaxImageSide));
    if (o.tileWidth < 8 || o.tileHeight < 8 || o.tileWidth > kMaxTileSide || o.tileHeight > kMaxTileSide ||
        o.tileWidth % 8 != 0 || o.tileHeight % 8 != 0)
        throw Error("tile size " + std::to_string(o.tileWidth) + "x" + std::to_string(o.tileHeight) +
                    " must be a multiple of 8 from 8 to 1024 on each side");
    if (o.threads < 0 || o.threads > 4096) throw Error("thread count " + std::to_string(o.threads) + " is outside 0 .. 4096");

    for (std::size_t mi = 0; mi < scene.meshes.size(); ++mi) {
        const Mesh& mesh = scene.meshes[mi];
        const std::string where = meshLabel(mesh, mi);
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
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r)
                if (!std::isfinite(mesh.model[c][r])) throw Error(where + ": model matrix is not finite");
        if (std::abs(glm::determinant(glm::mat3(mesh.model))) < 1e-30f)
            throw Error(where + ": model matrix is singular (normals cannot be transformed)");
        // The Picker's Embree instances and the normal transform are affine.
        if (mesh.model[0][3] != 0.0f || mesh.model[1][3] != 0.0f || mesh.model[2][3] != 0.0f || mesh.model[3][3] != 1.0f)
            throw Error(where + ": model matrix is not affine (its last row must be 0 0 0 1)");
        if (!(mesh.creaseDegrees >= 0.0f && mesh.creaseDegrees <= 180.0f))
            throw Error(where + ": crease angle must be in [0, 180] degrees");
        validateMaterial(mesh.material, where);
    }

    // A scene without a camera gets the quick-look one, fitted to its
    // bounding sphere: it must pass the same checks, or a scene whose extent
    // overflows (or a bad quickLookSphere) would render a blank image and make
    // Embree assert in the Picker. (The quick-look lights cope with any
    // radius, even an infinite one.)
    const auto describe = [&](const glm::vec4& sphere) {
        std::ostringstream s;
        s << "the scene's " << (scene.quickLookSphere ? "quickLookSphere" : "bounding sphere") << " (centre ("
          << sphere.x << ", " << sphere.y << ", " << sphere.z << "), radius " << sphere.w << ")";
        return s.str();
    };
    const auto usable = [](const glm::vec4& sphere) {
        return finite(glm::vec3(sphere)) && sphere.w > 0.0f && sphere.w <= FLT_MAX;
    };
    if (scene.quickLookSphere && (!scene.camera || !scene.lighting) && !usable(*scene.quickLookSphere))
        throw Error(describe(*scene.quickLookSphere) + " is not a finite sphere of positive radius");
    if (scene.camera) {
        validateCamera(*scene.camera, "camera", o);
    } else {
        const glm::vec4 sphere = boundingSphere(scene);
        if (!usable(sphere))
            throw Error(describe(sphere) + " is not a finite sphere of positive radius, which the quick-look camera "
                                           "needs; give the scene a camera");
        validateCamera(quickLookCamera(sphere), "quick-look camera", o,
                       " (it is fitted to " + describe(sphere) + "; give the scene a camera)");
        fittedSphere = sphere;
    }
    if (scene.lighting) validateLighting(*scene.lighting);
    requireFinite(scene.background, "background colour");
}

} // namespace phongrast

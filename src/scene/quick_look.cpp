#include "scene/quick_look.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <emmintrin.h>
#include <optional>
#include <vector>

namespace phongrast {
namespace {

// boundingSphere runs every frame of a scene without a camera or lights, over
// every vertex twice, so it is written for speed without changing a bit of its
// result: each world vertex is glm's mat4 * vec4(p, 1) term for term,
//   (m[0] x + m[1] y) + (m[2] z + m[3] * 1),
// (the build has no FMA contraction), and the box keeps glm::min/max's rule
// lo = w < lo ? w : lo, under which the first of equal values stays. The hot
// loops take four vertices at a time in SSE lanes (GCC does not vectorise
// these float min/max reductions by itself without -ffast-math); lanes reorder
// only equal values, which differ only as -0 and +0, so a block that is flat
// at zero on some axis is redone vertex by vertex in order.

constexpr std::size_t kBlock = 1024; // vertices per block

inline float lower(float a, float b) { return b < a ? b : a; }   // glm::min(a, b)
inline float higher(float a, float b) { return a < b ? b : a; }  // glm::max(a, b), std::max(a, b)

// object -> world for any model matrix, as glm computes it.
struct Affine {
    float m[4][3];
    explicit Affine(const glm::mat4& model)
    {
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 3; ++r) m[c][r] = model[c][r];
    }
    glm::vec3 operator()(const glm::vec3& p) const
    {
        // m[3][r] * 1.0f is m[3][r] exactly.
        return {(m[0][0] * p.x + m[1][0] * p.y) + (m[2][0] * p.z + m[3][0]),
                (m[0][1] * p.x + m[1][1] * p.y) + (m[2][1] * p.z + m[3][1]),
                (m[0][2] * p.x + m[1][2] * p.y) + (m[2][2] * p.z + m[3][2])};
    }
};

// The identity matrix, bit for bit. For finite x, y, z glm's
// (1 x + 0 y) + (0 z + 0 * 1) is x + 0: x itself, except that -0 becomes +0.
// (0 * inf is NaN, so a non-finite vertex is not covered: see sphereOf.)
struct Identity {
    glm::vec3 operator()(const glm::vec3& p) const { return {p.x + 0.0f, p.y + 0.0f, p.z + 0.0f}; }
    static bool is(const glm::mat4& model)
    {
        const glm::mat4 one(1.0f);
        return std::memcmp(&model, &one, sizeof one) == 0; // -0 entries would change zeros' signs
    }
};

struct Box {
    glm::vec3 lo{FLT_MAX}, hi{-FLT_MAX};
    void add(const glm::vec3& w)
    {
        for (int k = 0; k < 3; ++k) {
            lo[k] = lower(lo[k], w[k]);
            hi[k] = higher(hi[k], w[k]);
        }
    }
    void add(const glm::vec3& otherLo, const glm::vec3& otherHi) // whose vertices come after ours
    {
        for (int k = 0; k < 3; ++k) {
            lo[k] = lower(lo[k], otherLo[k]);
            hi[k] = higher(hi[k], otherHi[k]);
        }
    }
    // The signs of zeros in the box reach the sphere only through an axis on
    // which every vertex is 0: then c = 0.5 (lo + hi) is -0 or +0.
    bool flatAtZero() const
    {
        for (int k = 0; k < 3; ++k)
            if (lo[k] == 0.0f && hi[k] == 0.0f) return true;
        return false;
    }
};

template <class Transform>
Box blockBoxInOrder(const Transform& world, const glm::vec3* p, std::size_t n)
{
    Box b;
    for (std::size_t i = 0; i < n; ++i) b.add(world(p[i]));
    return b;
}

// Four vertices, x y z each in one SSE register (SSE2 is baseline x86-64).
struct Four {
    __m128 x, y, z;
};

// p[0..3] as x0 y0 z0 x1 | y1 z1 x2 y2 | z2 x3 y3 z3, transposed.
inline Four loadFour(const glm::vec3* p)
{
    const float* f = &p->x; // glm::vec3 is three packed floats (as glm::value_ptr assumes)
    const __m128 a = _mm_loadu_ps(f), b = _mm_loadu_ps(f + 4), c = _mm_loadu_ps(f + 8);
    const __m128 b2c1 = _mm_shuffle_ps(b, c, _MM_SHUFFLE(1, 1, 2, 2));
    const __m128 a1b0 = _mm_shuffle_ps(a, b, _MM_SHUFFLE(0, 0, 1, 1));
    const __m128 b3c2 = _mm_shuffle_ps(b, c, _MM_SHUFFLE(2, 2, 3, 3));
    const __m128 a2b1 = _mm_shuffle_ps(a, b, _MM_SHUFFLE(1, 1, 2, 2));
    return {_mm_shuffle_ps(a, b2c1, _MM_SHUFFLE(2, 0, 3, 0)), _mm_shuffle_ps(a1b0, b3c2, _MM_SHUFFLE(2, 0, 2, 0)),
            _mm_shuffle_ps(a2b1, c, _MM_SHUFFLE(3, 0, 2, 0))};
}

// The same arithmetic as the scalar transforms, lane by lane.
inline Four transform(const Identity&, const Four& p)
{
    const __m128 zero = _mm_setzero_ps();
    return {_mm_add_ps(p.x, zero), _mm_add_ps(p.y, zero), _mm_add_ps(p.z, zero)};
}

inline __m128 row(const Affine& a, int r, const Four& p)
{
    const __m128 xy = _mm_add_ps(_mm_mul_ps(_mm_set1_ps(a.m[0][r]), p.x), _mm_mul_ps(_mm_set1_ps(a.m[1][r]), p.y));
    const __m128 zw = _mm_add_ps(_mm_mul_ps(_mm_set1_ps(a.m[2][r]), p.z), _mm_set1_ps(a.m[3][r]));
    return _mm_add_ps(xy, zw);
}

inline Four transform(const Affine& a, const Four& p) { return {row(a, 0, p), row(a, 1, p), row(a, 2, p)}; }

inline glm::vec3 lane(const __m128& x, const __m128& y, const __m128& z, int l)
{
    alignas(16) float fx[4], fy[4], fz[4];
    _mm_store_ps(fx, x);
    _mm_store_ps(fy, y);
    _mm_store_ps(fz, z);
    return {fx[l], fy[l], fz[l]};
}

// _mm_min_ps(w, lo) is w < lo ? w : lo and _mm_max_ps(w, hi) is w > hi ? w : hi:
// glm::min(lo, w) and glm::max(hi, w) exactly, NaN included.
template <class Transform>
Box blockBox(const Transform& world, const glm::vec3* p, std::size_t n)
{
    __m128 lo[3], hi[3];
    for (int k = 0; k < 3; ++k) lo[k] = _mm_set1_ps(FLT_MAX), hi[k] = _mm_set1_ps(-FLT_MAX);
    std::size_t i = 0;
    for (; i + 4 <= n; i += 4) {
        const Four w = transform(world, loadFour(p + i));
        lo[0] = _mm_min_ps(w.x, lo[0]), hi[0] = _mm_max_ps(w.x, hi[0]);
        lo[1] = _mm_min_ps(w.y, lo[1]), hi[1] = _mm_max_ps(w.y, hi[1]);
        lo[2] = _mm_min_ps(w.z, lo[2]), hi[2] = _mm_max_ps(w.z, hi[2]);
    }
    Box b;
    for (int l = 0; l < 4; ++l) b.add(lane(lo[0], lo[1], lo[2], l), lane(hi[0], hi[1], hi[2], l));
    for (; i < n; ++i) b.add(world(p[i]));
    return b.flatAtZero() ? blockBoxInOrder(world, p, n) : b;
}

// Largest squared distance from c (glm::dot's order) over the block; finite
// becomes false if one of them is not finite.
template <class Transform>
float blockFarthest(const Transform& world, const glm::vec3* p, std::size_t n, const glm::vec3& c, bool& finite)
{
    const __m128 cx = _mm_set1_ps(c.x), cy = _mm_set1_ps(c.y), cz = _mm_set1_ps(c.z);
    const __m128 biggest = _mm_set1_ps(FLT_MAX);
    __m128 r2 = _mm_setzero_ps(), fine = _mm_castsi128_ps(_mm_set1_epi32(-1));
    std::size_t i = 0;
    for (; i + 4 <= n; i += 4) {
        const Four w = transform(world, loadFour(p + i));
        const __m128 dx = _mm_sub_ps(w.x, cx), dy = _mm_sub_ps(w.y, cy), dz = _mm_sub_ps(w.z, cz);
        const __m128 d2 = _mm_add_ps(_mm_add_ps(_mm_mul_ps(dx, dx), _mm_mul_ps(dy, dy)), _mm_mul_ps(dz, dz));
        r2 = _mm_max_ps(d2, r2); // std::max(r2, d2), which keeps r2 when d2 is NaN
        fine = _mm_and_ps(fine, _mm_cmple_ps(d2, biggest));
    }
    alignas(16) float lanes[4];
    _mm_store_ps(lanes, r2);
    float r = 0.0f;
    for (float l : lanes) r = higher(r, l);
    for (; i < n; ++i) {
        const glm::vec3 d = world(p[i]) - c;
        const float d2 = (d.x * d.x + d.y * d.y) + d.z * d.z;
        r = higher(r, d2);
        finite = finite && d2 <= FLT_MAX;
    }
    finite = finite && _mm_movemask_ps(fine) == 0xf;
    return r;
}

// One block of one mesh's vertices, with the transform to take them with.
struct Block {
    const glm::vec3* p;
    std::size_t n;
    bool identity;
    const Affine* affine;
};

// Blocks per task of the parallel passes: boundingSphere runs on every frame
// before anything can be drawn, so on all of the caller's workers (the
// Renderer calls it in its arena).
constexpr std::size_t kBlocksPerTask = 16;
constexpr std::size_t kParallelBlocks = 4 * kBlocksPerTask; // fewer: on the calling thread

// f(b, blocks[b]) for every block, on the caller's workers; each result is
// stored by block and combined in block order afterwards, so the sphere is
// bit for bit the serial loop's at any thread count.
template <class F> void forEachBlock(const std::vector<Block>& blocks, F&& f)
{
    const auto run = [&](std::size_t begin, std::size_t end) {
        for (std::size_t b = begin; b < end; ++b) {
            const Block& block = blocks[b];
            if (block.identity) f(b, Identity{}, block.p, block.n);
            else f(b, *block.affine, block.p, block.n);
        }
    };
    // A small mesh on this thread: handing it to the workers cost more than
    // it saved (0.1 ms a frame of Wuson.ply's ~2 ms, one thread).
    if (blocks.size() < kParallelBlocks) return run(0, blocks.size());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, blocks.size(), kBlocksPerTask),
                      [&](const tbb::blocked_range<std::size_t>& r) { run(r.begin(), r.end()); });
}

// The sphere, or nothing when the identity shortcut met a vertex that is not
// finite (or so far out that its squared distance overflows): then the
// caller asks again without the shortcut, which is exact for any input.
std::optional<glm::vec4> sphereOf(std::span<const PlacedPositions> meshes, bool identityShortcut)
{
    std::vector<Affine> affines;
    affines.reserve(meshes.size());
    std::vector<Block> blocks;
    for (const PlacedPositions& mesh : meshes) {
        affines.emplace_back(*mesh.model);
        const bool identity = identityShortcut && Identity::is(*mesh.model);
        for (std::size_t i = 0; i < mesh.positions.size(); i += kBlock)
            blocks.push_back({mesh.positions.data() + i, std::min(kBlock, mesh.positions.size() - i), identity,
                              &affines.back()});
    }
    std::vector<Box> boxes(blocks.size());
    forEachBlock(blocks, [&](std::size_t b, const auto& world, const glm::vec3* p, std::size_t n) {
        boxes[b] = blockBox(world, p, n);
    });
    Box box;
    for (const Box& b : boxes) box.add(b.lo, b.hi);
    if (box.lo.x > box.hi.x) return glm::vec4(0.0f, 0.0f, 0.0f, 1.0f); // no vertices: the unit sphere
    const glm::vec3 c = 0.5f * (box.lo + box.hi);
    std::vector<float> farthest(blocks.size());
    std::vector<std::uint8_t> blockFinite(blocks.size()); // not vector<bool>: written from several threads
    forEachBlock(blocks, [&](std::size_t b, const auto& world, const glm::vec3* p, std::size_t n) {
        bool finite = true;
        farthest[b] = blockFarthest(world, p, n, c, finite);
        blockFinite[b] = finite;
    });
    float r2 = 0.0f;
    bool finite = true;
    for (std::size_t b = 0; b < blocks.size(); ++b) {
        r2 = higher(r2, farthest[b]);
        finite = finite && blockFinite[b];
    }
    if (identityShortcut && !finite) return std::nullopt;
    const float r = std::sqrt(r2);
    return glm::vec4(c, r > 0.0f ? r : 1.0f); // a single point still gets a usable camera
}

} // namespace

glm::vec4 boundingSphere(std::span<const PlacedPositions> meshes)
{
    if (const auto sphere = sphereOf(meshes, true)) return *sphere;
    return *sphereOf(meshes, false);
}

namespace {

// sphereOf for positions made block by block (boundingSphereOfMade): the
// same blocks of kBlock, each made into a buffer of the task's own.
template <class Transform>
std::optional<glm::vec4> sphereOfMade(std::uint64_t count, const MakePositions& make, const Transform& world,
                                      bool identityShortcut)
{
    const std::size_t blocks = std::size_t((count + kBlock - 1) / kBlock);
    const auto each = [&](const auto& f) {
        const auto run = [&](std::size_t begin, std::size_t end) {
            std::vector<glm::vec3> p(kBlock);
            for (std::size_t b = begin; b < end; ++b) {
                const std::uint64_t first = std::uint64_t(b) * kBlock;
                const std::size_t n = std::size_t(std::min<std::uint64_t>(kBlock, count - first));
                make(first, n, p.data());
                f(b, p.data(), n);
            }
        };
        if (blocks < kParallelBlocks) return run(0, blocks);
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, blocks, kBlocksPerTask),
                          [&](const tbb::blocked_range<std::size_t>& r) { run(r.begin(), r.end()); });
    };
    std::vector<Box> boxes(blocks);
    each([&](std::size_t b, const glm::vec3* p, std::size_t n) { boxes[b] = blockBox(world, p, n); });
    Box box;
    for (const Box& b : boxes) box.add(b.lo, b.hi);
    if (box.lo.x > box.hi.x) return glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
    const glm::vec3 c = 0.5f * (box.lo + box.hi);
    std::vector<float> farthest(blocks);
    std::vector<std::uint8_t> blockFinite(blocks);
    each([&](std::size_t b, const glm::vec3* p, std::size_t n) {
        bool finite = true;
        farthest[b] = blockFarthest(world, p, n, c, finite);
        blockFinite[b] = finite;
    });
    float r2 = 0.0f;
    bool finite = true;
    for (std::size_t b = 0; b < blocks; ++b) {
        r2 = higher(r2, farthest[b]);
        finite = finite && blockFinite[b];
    }
    if (identityShortcut && !finite) return std::nullopt;
    const float r = std::sqrt(r2);
    return glm::vec4(c, r > 0.0f ? r : 1.0f);
}

} // namespace

glm::vec4 boundingSphereOfMade(std::uint64_t count, const MakePositions& make)
{
    if (const auto sphere = sphereOfMade(count, make, Identity{}, true)) return *sphere;
    const Affine identity{glm::mat4(1.0f)};
    return *sphereOfMade(count, make, identity, false);
}

glm::vec4 boundingSphere(const Scene& scene)
{
    if (scene.quickLookSphere) return *scene.quickLookSphere;
    std::vector<PlacedPositions> meshes;
    meshes.reserve(scene.meshes.size());
    for (const Mesh& mesh : scene.meshes) meshes.push_back({mesh.positions, &mesh.model});
    return boundingSphere(meshes);
}

Lighting quickLookLighting(float r)
{
    Lighting l;
    l.ambient = glm::vec3(0.2f);
    PointLight p;
    p.position = {r, r, 0.0f};
    p.intensity = glm::vec3(1.0f);
    p.c1 = 1.0f;
    p.c2 = 0.1f / r;
    p.c3 = 0.01f / (r * r);
    p.space = Space::Eye;
    l.points.push_back(p);
    DirectionalLight d;
    d.towardsLight = glm::normalize(glm::vec3(-1.0f, 1.0f, 1.0f));
    d.intensity = {0.25f, 0.30f, 0.45f};
    d.space = Space::Eye;
    l.directionals.push_back(d);
    return l;
}

Material quickLookMaterial()
{
    Material m;
    m.ke = glm::vec3(0.0f);
    m.ka = glm::vec3(0.1f);
    m.kd = glm::vec3(0.7f);
    m.ks = glm::vec3(0.5f);
    m.n = 32.0f;
    return m;
}

} // namespace phongrast

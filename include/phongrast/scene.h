// phongrast — what a frame is made of: meshes, materials, lights, camera.
//
// Conventions (see PHONG_SPEC.md and BENCH_SCENES.md):
// - Right-handed world; the camera looks down its own -Z with +Y up.
// - Triangles are counter-clockwise when seen from their front.
// - Triangle ids count from 0 within a mesh in index order; object ids count
//   meshes from 0 in scene order. Id buffers store id + 1 (0 = background).
// - Colours and material coefficients are linear RGB; results are clamped to
//   [0, 1] only when converted to 8 bits.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

// The scene's vectors and matrices are GLM's, which the library was compiled
// with in their default layout: a program that changes it (for instance with
// GLM_FORCE_DEFAULT_ALIGNED_GENTYPES, which pads vec3 to 16 bytes) would hand
// the library arrays it reads differently.
static_assert(sizeof(glm::vec3) == 12 && sizeof(glm::uvec3) == 12 && sizeof(glm::mat4) == 64,
              "phongrast needs GLM's default (packed) vector layout");

namespace phongrast {

// How often the illumination equation runs (PHONG_SPEC.md section 3).
enum class Shading : std::uint8_t {
    Flat,    // once per triangle, geometric normal, at the centroid
    Gouraud, // once per vertex, colours interpolated
    Phong,   // once per pixel, normal and eye position interpolated
};

// Coefficients of PHONG_SPEC.md section 1, per RGB channel.
struct Material {
    glm::vec3 ke{0.0f};  // emissive
    glm::vec3 ka{0.1f};  // ambient reflection
    glm::vec3 kd{0.7f};  // diffuse (Lambert) reflection
    glm::vec3 ks{0.5f};  // specular (Phong) reflection
    float n = 32.0f;     // specular exponent, >= 1
};

// In which space a light's position or direction is given.
enum class Space : std::uint8_t { World, Eye };

// A point light: L depends on the lit point; attenuated by
// fatt = min(1 / (c1 + c2 d + c3 d^2), 1).
struct PointLight {
    glm::vec3 position{0.0f};
    glm::vec3 intensity{1.0f}; // Ip, RGB
    float c1 = 1.0f, c2 = 0.0f, c3 = 0.0f;
    Space space = Space::World;
};

// A light at infinity: L is a constant of the light, fatt = 1.
struct DirectionalLight {
    glm::vec3 towardsLight{0.0f, 0.0f, 1.0f}; // normalised on use
    glm::vec3 intensity{1.0f};
    Space space = Space::World;
};

struct Lighting {
    glm::vec3 ambient{0.0f}; // Ia, RGB
    std::vector<PointLight> points;
    std::vector<DirectionalLight> directionals;
};

enum class Projection : std::uint8_t { Perspective, Orthographic };

// A camera's own matrices, for a program that already has them. eyeFromWorld
// is the view matrix: eye space has the camera at its origin looking down -Z
// with +Y up, and lighting happens there (V points to the origin). clipFromEye
// is the projection to clip space, with window depth z/w from 0 at the near
// plane to 1 at the far plane, as glm::perspectiveRH_ZO and glm::orthoRH_ZO
// make it (an OpenGL-style projection, whose depth runs from -1, would clip
// away the near half of its volume).
struct CameraMatrices {
    glm::mat4 eyeFromWorld{1.0f};
    glm::mat4 clipFromEye{1.0f};
};

// A camera at eye looking at target, with up giving the image's vertical.
// near and far are distances along the view direction. The projection is
// perspective (vertical field of view fovyDegrees) or orthographic (a view
// volume orthoHeight world units high, as wide as the image's aspect makes
// it). When matrices is set, it alone is the camera and the other fields are
// not used.
struct Camera {
    glm::vec3 eye{0.0f, 0.0f, 3.0f};
    glm::vec3 target{0.0f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};
    float fovyDegrees = 45.0f;
    float near = 0.1f;
    float far = 100.0f;
    Projection projection = Projection::Perspective;
    float orthoHeight = 2.0f;
    std::optional<CameraMatrices> matrices;
};

// Indexed triangles with optional per-vertex normals and colours.
struct Mesh {
    std::string name;
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;     // empty, or one unit normal per position
    // Empty, or one linear RGB colour (finite, >= 0) per position: the
    // vertex's diffuse and ambient coefficients, kd = ka = colour, in place of
    // the material's kd and ka (whose ke, ks and n still apply); interpolated
    // across triangles like the normals (see README, "Per-vertex colours").
    std::vector<glm::vec3> colors;
    std::vector<glm::uvec3> triangles;  // counter-clockwise seen from the front
    glm::mat4 model{1.0f};              // object -> world
    Material material;
    Shading shading = Shading::Phong;
    // Where normals are missing they are averaged (see scene/vertex_normals.h);
    // an edge whose faces meet at more than this angle stays sharp.
    float creaseDegrees = 45.0f;
};

struct Scene {
    std::vector<Mesh> meshes;
    std::optional<Camera> camera;    // none: BENCH_SCENES.md quick-look camera
    std::optional<Lighting> lighting; // none: BENCH_SCENES.md quick-look lighting
    glm::vec3 background{0.0f};
    // Bounding sphere override for the quick-look camera (quads:K fits the
    // unit sphere, not its own vertices).
    std::optional<glm::vec4> quickLookSphere;
};

} // namespace phongrast

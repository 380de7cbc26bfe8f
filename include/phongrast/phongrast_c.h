/* phongrast — the C API: scenes, meshes, rendering and picking for C programs
 * and for any language that calls C.
 *
 * C11 and C++ alike. It wraps the C++ API one to one (the C++ headers beside
 * this one say what each operation does; this one says what the C form adds):
 *   phongrast_scene     a phongrast::PreparedScene
 *   phongrast_mesh      one mesh of a scene (internally its MeshId)
 *   phongrast_renderer  a phongrast::Renderer
 *   phongrast_picker    a phongrast::Picker (link phongrast_pick as well:
 *                       -lphongrast_pick, or CMake's phongrast::pick)
 *
 * Errors. Every function returns a phongrast_error, unless its comment says it
 * cannot fail. No C++ exception ever leaves a function of this header (as in
 * Embree's and OSPRay's C APIs): each becomes a code, a message for
 * phongrast_last_error_message() and a call of the error callback. A failed
 * call changes nothing (a scene edit that fails leaves the scene as it was;
 * out-parameters are left alone, except that a failed create sets its handle
 * to NULL). Messages start with the function's name and say what was wrong and
 * where: "phongrast_scene_add_mesh: mesh 0 'wing': position 3 is not finite".
 *
 * Conventions (those of phongrast/scene.h): right-handed world, the camera
 * looks down -Z with +Y up, triangles counter-clockwise seen from the front,
 * linear RGB colours. Matrices are 16 floats in column-major order (element
 * (row r, column c) at [4 c + r]), as glm::value_ptr and OpenGL give them;
 * vectors are 3 consecutive floats. Pixel (x, y) counts y down from the top row.
 *
 * Structs with an _init function: call it first, then set what you need, so
 * that a field added in a later version gets its default. Before version 1.0
 * every minor version may change this ABI (the library's soname carries
 * MAJOR.MINOR).
 *
 * Thread safety: as the C++ classes. Functions that only read a scene
 * (rendering it, creating or updating a picker of it, counts, getting a
 * mesh's handle) may run concurrently; an edit of a scene (adding, removing or
 * changing a mesh, camera, lights, background) must not run concurrently with
 * anything else on that scene. One renderer
 * renders one frame at a time; separate renderers are independent.
 */
#ifndef PHONGRAST_PHONGRAST_C_H
#define PHONGRAST_PHONGRAST_C_H

#include "phongrast/export.h"
#include "phongrast/version.h" /* phongrast_version() */

#include <stddef.h>
#include <stdint.h>

/* In C++ the functions are declared noexcept, which they are. */
#ifdef __cplusplus
#define PHONGRAST_NOEXCEPT noexcept
extern "C" {
#else
#define PHONGRAST_NOEXCEPT
#endif

/* ---- Errors ------------------------------------------------------------- */

typedef enum phongrast_error {
    PHONGRAST_OK = 0,
    /* A NULL handle or pointer where one is needed, an enum value outside its
     * type, a count too large for memory, a handle of a removed mesh or of
     * another scene: a mistake of the calling code. */
    PHONGRAST_ERROR_INVALID_ARGUMENT = 1,
    /* What phongrast::Error reports: a malformed scene, mesh, camera, light,
     * file or render target, an option out of range, a pick outside the
     * image. The message names the element. */
    PHONGRAST_ERROR_INVALID_INPUT = 2,
    PHONGRAST_ERROR_OUT_OF_MEMORY = 3,
    /* Anything else (a bug: please report it with its message). */
    PHONGRAST_ERROR_UNKNOWN = 4
} phongrast_error;

/* "PHONGRAST_OK", "PHONGRAST_ERROR_INVALID_ARGUMENT", ...; for a value that is
 * no phongrast_error, "(not a phongrast_error)". Cannot fail. */
PHONGRAST_API const char* phongrast_error_name(phongrast_error code) PHONGRAST_NOEXCEPT;

/* The message of the calling thread's last failed call, "" before any. A
 * successful call leaves it as it was (as errno), so it can be read after
 * cleaning up. The pointer is valid until this thread's next failed call.
 * Cannot fail. */
PHONGRAST_API const char* phongrast_last_error_message(void) PHONGRAST_NOEXCEPT;

/* Called on the failing thread, before the failing function returns, with the
 * code and the message (valid for the duration of the call). The callback
 * must not throw (in C++) and may call phongrast functions. */
typedef void (*phongrast_error_callback)(void* user, phongrast_error code, const char* message);
/* Process-wide: one callback for every thread and every handle (there is no
 * device object to hang it on), replacing the previous one; NULL removes it.
 * Safe to call from any thread; a failure racing with the change sees either
 * the old or the new callback. Cannot fail. */
PHONGRAST_API void phongrast_set_error_callback(phongrast_error_callback callback, void* user) PHONGRAST_NOEXCEPT;

/* ---- Enums (values as the C++ enums') ------------------------------------ */

typedef enum phongrast_shading {
    PHONGRAST_SHADING_FLAT = 0,    /* once per triangle */
    PHONGRAST_SHADING_GOURAUD = 1, /* once per vertex */
    PHONGRAST_SHADING_PHONG = 2    /* once per pixel */
} phongrast_shading;

typedef enum phongrast_space { PHONGRAST_SPACE_WORLD = 0, PHONGRAST_SPACE_EYE = 1 } phongrast_space;

typedef enum phongrast_projection {
    PHONGRAST_PROJECTION_PERSPECTIVE = 0,
    PHONGRAST_PROJECTION_ORTHOGRAPHIC = 1
} phongrast_projection;

typedef enum phongrast_cull { PHONGRAST_CULL_NONE = 0, PHONGRAST_CULL_BACK = 1, PHONGRAST_CULL_FRONT = 2 } phongrast_cull;

typedef enum phongrast_interpolation {
    PHONGRAST_INTERPOLATION_PERSPECTIVE = 0,
    PHONGRAST_INTERPOLATION_LINEAR = 1
} phongrast_interpolation;

typedef enum phongrast_isa {
    PHONGRAST_ISA_SCALAR = 0,
    PHONGRAST_ISA_SSE4 = 1,
    PHONGRAST_ISA_AVX2 = 2,
    PHONGRAST_ISA_AVX512 = 3,
    PHONGRAST_ISA_AUTO = 4 /* the best this CPU runs; a higher request is capped to it */
} phongrast_isa;

/* "scalar", "sse4", "avx2", "avx512", "auto"; NULL for a value that is no
 * phongrast_isa. Cannot fail. */
PHONGRAST_API const char* phongrast_isa_name(phongrast_isa isa) PHONGRAST_NOEXCEPT;

typedef enum phongrast_pixel_format {
    PHONGRAST_PIXEL_FORMAT_RGBA8 = 0,      /* round(clamp(c, 0, 1) 255) per channel, A = 255 */
    PHONGRAST_PIXEL_FORMAT_BGRA8 = 1,      /* the same bytes in the order B G R A */
    PHONGRAST_PIXEL_FORMAT_RGBA8_SRGB = 2, /* as RGBA8, each channel sRGB-encoded first */
    PHONGRAST_PIXEL_FORMAT_BGRA8_SRGB = 3,
    PHONGRAST_PIXEL_FORMAT_RGB_FLOAT = 4   /* three floats a pixel, linear and unclamped */
} phongrast_pixel_format;

/* ---- Handles ------------------------------------------------------------- */

typedef struct phongrast_scene phongrast_scene;
typedef struct phongrast_mesh phongrast_mesh;
typedef struct phongrast_renderer phongrast_renderer;
typedef struct phongrast_picker phongrast_picker;

/* ---- Scenes --------------------------------------------------------------- */

/* An empty scene: no meshes, the quick-look camera and lights, black
 * background. */
PHONGRAST_API phongrast_error phongrast_scene_create(phongrast_scene** out) PHONGRAST_NOEXCEPT;
/* What `phongrast render SCENE` draws (phongrast::loadScene): "sphere:N",
 * "torus:N", "quads:K", a .json scene file or a mesh file (.obj, .ply, .gltf,
 * .glb). width and height are the image size (quads:K depends on its
 * aspect). */
PHONGRAST_API phongrast_error phongrast_scene_load(const char* scene, int width, int height,
                                                   phongrast_scene** out) PHONGRAST_NOEXCEPT;
/* phongrast_scene_load with flags: PHONGRAST_LOAD_STRICT makes what the
 * loaders would ignore or repair (a texture, a zero-length normal; see
 * phongrast_scene_load_warning) an error, PHONGRAST_LOAD_QUICK_LOOK_CAMERA
 * ignores a glTF file's cameras. Other bits are an invalid argument. */
#define PHONGRAST_LOAD_STRICT 1u
#define PHONGRAST_LOAD_QUICK_LOOK_CAMERA 2u
PHONGRAST_API phongrast_error phongrast_scene_load_with_flags(const char* scene, int width, int height, unsigned flags,
                                                              phongrast_scene** out) PHONGRAST_NOEXCEPT;
/* What loading the scene ignored or repaired (phongrast::LoadWarning), one
 * entry per kind and file, as "file:LINE: feature: what was done (N times)".
 * A scene made by phongrast_scene_create has none. The text lives as long as
 * the scene. */
PHONGRAST_API phongrast_error phongrast_scene_load_warning_count(const phongrast_scene* scene,
                                                                 size_t* out) PHONGRAST_NOEXCEPT;
PHONGRAST_API phongrast_error phongrast_scene_load_warning(const phongrast_scene* scene, size_t index,
                                                           const char** out) PHONGRAST_NOEXCEPT;
/* Frees the scene and every handle of its meshes. NULL is ignored. Renderers
 * and pickers never keep a scene, so they may outlive it. Cannot fail. */
PHONGRAST_API void phongrast_scene_destroy(phongrast_scene* scene) PHONGRAST_NOEXCEPT;

/* Material coefficients per RGB channel (PHONG_SPEC.md section 1). */
typedef struct phongrast_material {
    float ke[3]; /* emissive */
    float ka[3]; /* ambient reflection */
    float kd[3]; /* diffuse */
    float ks[3]; /* specular */
    float n;     /* specular exponent, in [1, 1e6] */
} phongrast_material;

/* phongrast::Material's defaults: ke 0, ka 0.1, kd 0.7, ks 0.5, n 32. NULL is
 * ignored. Cannot fail. */
PHONGRAST_API void phongrast_material_init(phongrast_material* material) PHONGRAST_NOEXCEPT;

/* A mesh to add: indexed triangles, copied by phongrast_scene_add_mesh (the
 * arrays may be freed afterwards). */
typedef struct phongrast_mesh_desc {
    const char* name;        /* NUL-terminated, for messages; NULL: no name */
    const float* positions;  /* 3 * vertex_count floats (x y z per vertex), object space */
    const float* normals;    /* NULL (averaged normals are derived), or 3 * vertex_count floats */
    size_t vertex_count;
    const uint32_t* indices; /* 3 * triangle_count vertex indices, counter-clockwise from the front */
    size_t triangle_count;
    float model[16];         /* object -> world, column-major */
    phongrast_material material;
    phongrast_shading shading;
    float crease_degrees;    /* averaged normals: an edge sharper than this stays sharp, in [0, 180] */
    const float* colors;     /* NULL, or 3 * vertex_count floats (r g b per vertex, linear, finite, >= 0):
                                each vertex's kd and ka, in place of the material's (Mesh::colors) */
} phongrast_mesh_desc;

/* phongrast::Mesh's defaults: no name and no geometry, identity model, the
 * default material, Phong shading, crease 45 degrees. NULL is ignored.
 * Cannot fail. */
PHONGRAST_API void phongrast_mesh_desc_init(phongrast_mesh_desc* desc) PHONGRAST_NOEXCEPT;

/* Validates the mesh whole and appends it (its index is the mesh count
 * before the call). out receives its handle; it may be NULL.
 *
 * A mesh handle belongs to its scene, which frees it when destroyed: there
 * is no function to release one. After phongrast_scene_remove_mesh, every
 * call on the handle fails with PHONGRAST_ERROR_INVALID_ARGUMENT rather
 * than touching freed memory; the scene keeps the few bytes of such a handle
 * until it is destroyed. After the scene is destroyed, its mesh handles must
 * not be used. */
PHONGRAST_API phongrast_error phongrast_scene_add_mesh(phongrast_scene* scene, const phongrast_mesh_desc* desc,
                                                       phongrast_mesh** out) PHONGRAST_NOEXCEPT;
/* Removes a mesh of this scene; the indices of the meshes after it drop by
 * one. */
PHONGRAST_API phongrast_error phongrast_scene_remove_mesh(phongrast_scene* scene,
                                                          phongrast_mesh* mesh) PHONGRAST_NOEXCEPT;
PHONGRAST_API phongrast_error phongrast_scene_mesh_count(const phongrast_scene* scene,
                                                         size_t* out) PHONGRAST_NOEXCEPT;
/* The handle of the mesh at index (drawing order), the same handle each
 * time (the one add_mesh gave, for a mesh added that way). */
PHONGRAST_API phongrast_error phongrast_scene_get_mesh(phongrast_scene* scene, size_t index,
                                                       phongrast_mesh** out) PHONGRAST_NOEXCEPT;

/* The mesh's index in its scene: its object id in id planes (minus 1) and in
 * pick hits. Removing a mesh before it changes it. */
PHONGRAST_API phongrast_error phongrast_mesh_index(const phongrast_mesh* mesh, size_t* out) PHONGRAST_NOEXCEPT;
PHONGRAST_API phongrast_error phongrast_mesh_vertex_count(const phongrast_mesh* mesh, size_t* out) PHONGRAST_NOEXCEPT;
PHONGRAST_API phongrast_error phongrast_mesh_triangle_count(const phongrast_mesh* mesh,
                                                            size_t* out) PHONGRAST_NOEXCEPT;

/* Edits of one mesh, as PreparedScene's (each validates its values first). */
PHONGRAST_API phongrast_error phongrast_mesh_set_model(phongrast_mesh* mesh, const float model[16]) PHONGRAST_NOEXCEPT;
PHONGRAST_API phongrast_error phongrast_mesh_set_material(phongrast_mesh* mesh,
                                                          const phongrast_material* material) PHONGRAST_NOEXCEPT;
PHONGRAST_API phongrast_error phongrast_mesh_set_shading(phongrast_mesh* mesh,
                                                         phongrast_shading shading) PHONGRAST_NOEXCEPT;
PHONGRAST_API phongrast_error phongrast_mesh_set_crease(phongrast_mesh* mesh, float crease_degrees) PHONGRAST_NOEXCEPT;
/* Overwrites positions first .. first + count - 1 with 3 * count floats; they
 * must exist. A mesh without normals of its own has them averaged again. */
PHONGRAST_API phongrast_error phongrast_mesh_set_positions(phongrast_mesh* mesh, size_t first, size_t count,
                                                           const float* xyz) PHONGRAST_NOEXCEPT;
/* The same for normals; the mesh must have been given normals. */
PHONGRAST_API phongrast_error phongrast_mesh_set_normals(phongrast_mesh* mesh, size_t first, size_t count,
                                                         const float* xyz) PHONGRAST_NOEXCEPT;

/* A camera (phongrast::Camera): at eye looking at target, up giving the
 * image's vertical, near_plane and far_plane distances along the view
 * direction (not `near` and `far`, which <windows.h> defines as macros);
 * perspective with a vertical field of view, or orthographic with a view
 * volume ortho_height world units high. When use_matrices is nonzero, the two
 * matrices alone are the camera: eye_from_world the view matrix,
 * clip_from_eye a projection with window depth 0 at near and 1 at far (as
 * glm::perspectiveRH_ZO makes it). */
typedef struct phongrast_camera {
    float eye[3];
    float target[3];
    float up[3];
    float fovy_degrees;
    float near_plane;
    float far_plane;
    phongrast_projection projection;
    float ortho_height;
    int use_matrices;
    float eye_from_world[16];
    float clip_from_eye[16];
} phongrast_camera;

/* phongrast::Camera's defaults: eye (0, 0, 3) looking at the origin, up +Y,
 * perspective 45 degrees, near 0.1, far 100, ortho height 2, identity
 * matrices (unused). NULL is ignored. Cannot fail. */
PHONGRAST_API void phongrast_camera_init(phongrast_camera* camera) PHONGRAST_NOEXCEPT;
/* NULL: the quick-look camera, fitted to the scene's meshes. */
PHONGRAST_API phongrast_error phongrast_scene_set_camera(phongrast_scene* scene,
                                                         const phongrast_camera* camera) PHONGRAST_NOEXCEPT;

/* A point light, attenuated by min(1 / (c1 + c2 d + c3 d^2), 1). */
typedef struct phongrast_point_light {
    float position[3];
    float intensity[3];
    float c1, c2, c3;
    phongrast_space space;
} phongrast_point_light;

/* A light at infinity. */
typedef struct phongrast_directional_light {
    float towards_light[3]; /* normalised on use */
    float intensity[3];
    phongrast_space space;
} phongrast_directional_light;

/* The lights of a scene; the arrays are copied. */
typedef struct phongrast_lighting {
    float ambient[3];
    const phongrast_point_light* points; /* point_count of them; may be NULL when point_count is 0 */
    size_t point_count;
    const phongrast_directional_light* directionals;
    size_t directional_count;
} phongrast_lighting;

/* The C++ defaults: a point light at the origin, intensity 1, c1 = 1, c2 =
 * c3 = 0, world space; a directional light towards +Z, intensity 1, world
 * space; lighting without lights and with ambient 0. NULL is ignored. Cannot
 * fail. */
PHONGRAST_API void phongrast_point_light_init(phongrast_point_light* light) PHONGRAST_NOEXCEPT;
PHONGRAST_API void phongrast_directional_light_init(phongrast_directional_light* light) PHONGRAST_NOEXCEPT;
PHONGRAST_API void phongrast_lighting_init(phongrast_lighting* lighting) PHONGRAST_NOEXCEPT;
/* NULL: the quick-look lighting. */
PHONGRAST_API phongrast_error phongrast_scene_set_lighting(phongrast_scene* scene,
                                                           const phongrast_lighting* lighting) PHONGRAST_NOEXCEPT;
/* Linear RGB, finite (written as it is into float planes, clamped in 8-bit ones). */
PHONGRAST_API phongrast_error phongrast_scene_set_background(phongrast_scene* scene, float r, float g,
                                                             float b) PHONGRAST_NOEXCEPT;
/* The sphere (centre x, y, z and radius) the quick-look camera and lights are
 * fitted to instead of the vertices' bounding sphere (PreparedScene::
 * setQuickLookSphere); NULL: the vertices' again. Checked when a frame needs
 * it: finite, with a positive radius. */
PHONGRAST_API phongrast_error phongrast_scene_set_quick_look_sphere(phongrast_scene* scene,
                                                                  const float sphere[4]) PHONGRAST_NOEXCEPT;

/* The sphere (centre x, y, z and radius) the scene's quick-look camera and
 * lights are fitted to: the one set above, else the bounding sphere of its
 * vertices (PreparedScene::boundingSphere, phongrast/camera_fit.h); the unit
 * sphere at the origin for a scene without vertices. */
PHONGRAST_API phongrast_error phongrast_scene_bounding_sphere(const phongrast_scene* scene,
                                                              float sphere_out[4]) PHONGRAST_NOEXCEPT;
/* BENCH_SCENES.md's quick-look camera for a sphere (phongrast::quickLookCamera):
 * what a scene without a camera of its own is drawn with, so that a program
 * can start from it (orbit, zoom) and draw what the library would. The
 * sphere must be finite with a positive radius (else
 * PHONGRAST_ERROR_INVALID_ARGUMENT, *camera_out left alone), here and below. */
PHONGRAST_API phongrast_error phongrast_quick_look_camera(const float sphere[4],
                                                          phongrast_camera* camera_out) PHONGRAST_NOEXCEPT;
/* Sets camera->near_plane and far_plane to enclose the sphere as seen from
 * camera->eye (phongrast::fitNearFar): far = D + 1.01 r, near = max(D - 1.01 r,
 * 0.01 r), D the distance from the eye to the centre. */
PHONGRAST_API phongrast_error phongrast_camera_fit_near_far(phongrast_camera* camera,
                                                            const float sphere[4]) PHONGRAST_NOEXCEPT;

/* ---- Rendering ------------------------------------------------------------ */

/* phongrast::RenderOptions. */
typedef struct phongrast_render_options {
    int width, height;              /* 1 .. 16384 */
    /* Nonzero: every mesh is drawn with `shading` instead of its own (a
     * std::optional<Shading> in C++). */
    int override_shading;
    phongrast_shading shading;
    phongrast_cull cull;
    phongrast_interpolation interpolation;
    phongrast_isa isa;
    int threads;                    /* 0: every CPU this process may use; at most 4096 */
    /* Nonzero: oneTBB's process-wide thread limit is raised to `threads` for
     * as long as the renderer lives (see RenderOptions::raiseThreadLimit). */
    int raise_thread_limit;
    /* Multiples of 8 from 8 to 1024, or both 0: the renderer chooses 64x64
     * or 128x128 per frame (RenderOptions::tileWidth); the image is the
     * same at any tile size. */
    int tile_width, tile_height;
} phongrast_render_options;

/* The C++ defaults: 1920x1080, each mesh's own shading, no culling,
 * perspective-correct interpolation, ISA auto, all CPUs, tiles chosen per
 * frame (0x0). NULL is ignored. Cannot fail. */
PHONGRAST_API void phongrast_render_options_init(phongrast_render_options* options) PHONGRAST_NOEXCEPT;

/* One plane of the caller's memory (phongrast::PlaneView); data NULL: not
 * wanted. Pixel (x, y) is at data + y row_bytes + x bytes-per-pixel. */
typedef struct phongrast_plane {
    void* data;
    size_t row_bytes;  /* from one row to the next, a multiple of 4 */
    size_t size_bytes; /* at least (height - 1) row_bytes + a row's pixels */
} phongrast_plane;

/* Where a frame goes (phongrast::RenderTarget): only the planes with data are
 * written, every pixel of each. */
typedef struct phongrast_target {
    phongrast_plane color;
    phongrast_pixel_format color_format;
    phongrast_plane depth;        /* float: window depth in [0, 1], 1 = far and background */
    phongrast_plane triangle_ids; /* uint32_t: triangle index within its mesh + 1, 0 = background */
    phongrast_plane object_ids;   /* uint32_t: mesh index + 1, 0 = background */
} phongrast_target;

/* No planes, colour format RGBA8. NULL is ignored. Cannot fail. */
PHONGRAST_API void phongrast_target_init(phongrast_target* target) PHONGRAST_NOEXCEPT;
/* A target of one tightly packed colour plane of width x height pixels at
 * pixels (phongrast::colorTarget). */
PHONGRAST_API phongrast_error phongrast_color_target(void* pixels, int width, int height,
                                                     phongrast_pixel_format format,
                                                     phongrast_target* out) PHONGRAST_NOEXCEPT;

/* Counters of one frame (phongrast::FrameStats); times in milliseconds. */
typedef struct phongrast_frame_stats {
    uint64_t triangles_in;
    uint64_t triangles_culled;
    uint64_t triangles_clipped;
    uint64_t triangles_rasterized;
    uint64_t triangles_binned;
    uint64_t tiles_touched;
    uint64_t pixels_covered;
    uint64_t hidden_by_tile_depth;
    uint64_t pixels_shaded;
    double ms_setup, ms_raster, ms_total;
    phongrast_isa isa; /* the kernels used */
    int threads;
    int tile_width, tile_height; /* the tile size used (0 from the reference) */
} phongrast_frame_stats;

/* Fails (INVALID_INPUT) for options out of range. */
PHONGRAST_API phongrast_error phongrast_renderer_create(const phongrast_render_options* options,
                                                        phongrast_renderer** out) PHONGRAST_NOEXCEPT;
/* NULL is ignored. Cannot fail. */
PHONGRAST_API void phongrast_renderer_destroy(phongrast_renderer* renderer) PHONGRAST_NOEXCEPT;
/* From the next frame on. */
PHONGRAST_API phongrast_error phongrast_renderer_set_options(phongrast_renderer* renderer,
                                                             const phongrast_render_options* options) PHONGRAST_NOEXCEPT;
/* The kernels' instruction set (options' isa capped to the CPU) and the
 * worker threads used. */
PHONGRAST_API phongrast_error phongrast_renderer_isa(const phongrast_renderer* renderer,
                                                     phongrast_isa* out) PHONGRAST_NOEXCEPT;
PHONGRAST_API phongrast_error phongrast_renderer_threads(const phongrast_renderer* renderer,
                                                         int* out) PHONGRAST_NOEXCEPT;
/* One frame of the options' size into target. stats may be NULL. A
 * malformed target or scene fails before anything is written; the renderer
 * stays usable after any failure. */
PHONGRAST_API phongrast_error phongrast_renderer_render(phongrast_renderer* renderer, const phongrast_scene* scene,
                                                        const phongrast_target* target,
                                                        phongrast_frame_stats* stats) PHONGRAST_NOEXCEPT;

/* ---- Picking (library phongrast_pick) ------------------------------------ */

/* What a pixel shows (phongrast::PickHit). */
typedef struct phongrast_pick_hit {
    uint32_t object_id;      /* mesh index in the scene */
    uint32_t triangle_id;    /* triangle index within the mesh */
    float barycentric[3];    /* weights of the triangle's corners 0, 1, 2 */
    float world_position[3];
    float eye_position[3];
    float world_normal[3];   /* interpolated vertex normal, unit length */
    float eye_normal[3];
    float distance;          /* from the eye to the hit */
    float depth;             /* eye-space depth, -eye_position[2] */
} phongrast_pick_hit;

/* A picker of the scene as it is now, for images of width x height pixels
 * (the renderer's camera for that size); threads for pick_many (0: all CPUs).
 * It copies what it needs: after editing the scene, call
 * phongrast_picker_update. */
PHONGRAST_API phongrast_error phongrast_picker_create(const phongrast_scene* scene, int width, int height,
                                                      int threads, phongrast_picker** out) PHONGRAST_NOEXCEPT;
/* NULL is ignored. Cannot fail. */
PHONGRAST_API void phongrast_picker_destroy(phongrast_picker* picker) PHONGRAST_NOEXCEPT;
/* Follows the scene's changes (only meshes whose geometry changed are built
 * again). On failure the picker keeps its previous state. */
PHONGRAST_API phongrast_error phongrast_picker_update(phongrast_picker* picker,
                                                      const phongrast_scene* scene) PHONGRAST_NOEXCEPT;
/* What the image point (x, y) shows: an integer (x, y) is pixel (x, y)'s
 * centre, as the renderer samples it; coordinates must lie in [-0.5, width
 * - 0.5) x [-0.5, height - 0.5). *is_hit becomes 1 and *hit the hit, or
 * *is_hit 0 and *hit is left alone when nothing is there. */
PHONGRAST_API phongrast_error phongrast_picker_pick(const phongrast_picker* picker, float x, float y,
                                                    phongrast_pick_hit* hit, int* is_hit) PHONGRAST_NOEXCEPT;
/* count picks at once, in ray packets over the picker's threads: point i at
 * (xy[2 i], xy[2 i + 1]), its result in hits[i] and is_hit[i] (hits[i] left
 * alone where is_hit[i] is 0). */
PHONGRAST_API phongrast_error phongrast_picker_pick_many(const phongrast_picker* picker, const float* xy,
                                                         size_t count, phongrast_pick_hit* hits,
                                                         int* is_hit) PHONGRAST_NOEXCEPT;

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif

/* phongrast_c.h through a C compiler (C11, -Wpedantic -Werror), and the
 * structs as C lays them out reaching the library: a lit square in front of
 * the camera must cover the centre pixel and not the corners, and a pick at
 * the centre must name it. Exits non-zero, saying why, when anything fails. */
#include <phongrast/phongrast_c.h>

#include <stdint.h>
#include <stdio.h>
#include <string.h>

#define W 32
#define H 24

static int failures = 0;
static int callback_calls = 0;

static void count_error(void* user, phongrast_error code, const char* message)
{
    (void)message;
    if (code == PHONGRAST_ERROR_INVALID_INPUT) ++*(int*)user;
}

static void check(int ok, const char* what)
{
    if (!ok) {
        fprintf(stderr, "c_api_compiles: %s (last error: %s)\n", what, phongrast_last_error_message());
        ++failures;
    }
}

int main(void)
{
    static const float positions[] = {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0};
    static const uint32_t indices[] = {0, 1, 2, 0, 2, 3};
    phongrast_scene* scene = NULL;
    phongrast_mesh* square = NULL;
    phongrast_renderer* renderer = NULL;
    phongrast_picker* picker = NULL;
    phongrast_mesh_desc desc;
    phongrast_camera camera;
    phongrast_point_light light;
    phongrast_lighting lighting;
    phongrast_render_options options;
    phongrast_target target;
    phongrast_pick_hit hit;
    uint32_t pixels[W * H];
    int is_hit = 0;

    check(phongrast_scene_create(&scene) == PHONGRAST_OK, "scene_create");
    phongrast_mesh_desc_init(&desc);
    desc.name = "square";
    desc.positions = positions;
    desc.vertex_count = 4;
    desc.indices = indices;
    desc.triangle_count = 2;
    desc.material.kd[0] = 0.9f; /* red, without a highlight */
    desc.material.kd[1] = desc.material.kd[2] = 0.1f;
    desc.material.ks[0] = desc.material.ks[1] = desc.material.ks[2] = 0.0f;
    check(phongrast_scene_add_mesh(scene, &desc, &square) == PHONGRAST_OK && square, "scene_add_mesh");

    phongrast_camera_init(&camera);
    camera.eye[2] = 4.0f;
    check(phongrast_scene_set_camera(scene, &camera) == PHONGRAST_OK, "scene_set_camera");
    phongrast_point_light_init(&light);
    light.position[2] = 5.0f;
    phongrast_lighting_init(&lighting);
    lighting.points = &light;
    lighting.point_count = 1;
    check(phongrast_scene_set_lighting(scene, &lighting) == PHONGRAST_OK, "scene_set_lighting");
    check(phongrast_scene_set_background(scene, 0.0f, 0.0f, 1.0f) == PHONGRAST_OK, "scene_set_background");

    phongrast_render_options_init(&options);
    options.width = W;
    options.height = H;
    options.threads = 1;
    check(phongrast_renderer_create(&options, &renderer) == PHONGRAST_OK, "renderer_create");
    memset(pixels, 0, sizeof pixels);
    check(phongrast_color_target(pixels, W, H, PHONGRAST_PIXEL_FORMAT_RGBA8, &target) == PHONGRAST_OK,
          "color_target");
    check(phongrast_renderer_render(renderer, scene, &target, NULL) == PHONGRAST_OK, "renderer_render");
    {
        const unsigned char* centre = (const unsigned char*)&pixels[(H / 2) * W + W / 2];
        const unsigned char* corner = (const unsigned char*)&pixels[0];
        check(centre[0] > 100 && centre[2] < 100 && centre[3] == 255, "the centre shows the lit red square");
        check(corner[0] == 0 && corner[1] == 0 && corner[2] == 255, "the corner shows the blue background");
    }

    check(phongrast_picker_create(scene, W, H, 1, &picker) == PHONGRAST_OK, "picker_create");
    check(phongrast_picker_pick(picker, W / 2, H / 2, &hit, &is_hit) == PHONGRAST_OK && is_hit == 1 &&
              hit.object_id == 0 && hit.depth > 3.9f && hit.depth < 4.1f,
          "a pick at the centre hits the square 4 units away");

    /* An error from C: a code and a message naming the parameter. */
    check(phongrast_scene_add_mesh(scene, NULL, NULL) == PHONGRAST_ERROR_INVALID_ARGUMENT &&
              strstr(phongrast_last_error_message(), "desc is NULL") != NULL,
          "a NULL desc is an invalid argument");

    /* The picker's errors (from the pick library) reach the same thread's
     * message and the same callback as the core library's. */
    phongrast_set_error_callback(count_error, &callback_calls);
    check(phongrast_picker_pick(picker, -5.0f, 0.0f, &hit, &is_hit) == PHONGRAST_ERROR_INVALID_INPUT &&
              strncmp(phongrast_last_error_message(), "phongrast_picker_pick: ", 23) == 0 && callback_calls == 1,
          "a pick outside the image is invalid input, reported by message and callback");
    phongrast_set_error_callback(NULL, NULL);

    phongrast_picker_destroy(picker);
    phongrast_renderer_destroy(renderer);
    phongrast_scene_destroy(scene);
    if (failures) return 1;
    printf("c_api_compiles: phongrast %s from C11: render, pick and errors as expected\n", phongrast_version());
    return 0;
}

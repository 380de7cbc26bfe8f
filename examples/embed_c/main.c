/* Embedding phongrast in C, through phongrast/phongrast_c.h alone: a camera
 * circles a unit sphere in eight steps, each frame rendered into an RGBA8
 * buffer of our own and checked: the centre pixel shows the lit sphere, the
 * sphere covers the area its perspective projection predicts, and each frame
 * differs from the one before (the light stays put while the camera moves).
 * Prints one line and exits 0, or says what failed and exits 1. With an
 * argument, writes the last frame there as a binary PPM. */
#include <phongrast/phongrast_c.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define WIDTH 320
#define HEIGHT 240
#define FRAMES 8

/* Every call returns a code; on failure the library's message says what and
 * where ("phongrast_scene_load: ..."). */
#define CHECK(call)                                                                         \
    do {                                                                                    \
        if ((call) != PHONGRAST_OK) {                                                       \
            fprintf(stderr, "embed_c: %s\n", phongrast_last_error_message());               \
            exit(1);                                                                        \
        }                                                                                   \
    } while (0)

static uint32_t pixels[WIDTH * HEIGHT], previous[WIDTH * HEIGHT];

int main(int argc, char** argv)
{
    const double pi = 3.14159265358979, orbit = 3.0, height = 1.0, fovy = 45.0;
    const unsigned char background[4] = {0, 0, 64, 255}; /* RGBA8 of (0, 0, 0.25): round(0.25 * 255) = 64 */
    phongrast_scene* scene;
    phongrast_mesh* sphere;
    phongrast_material material;
    phongrast_point_light light;
    phongrast_directional_light headlight;
    phongrast_lighting lighting;
    phongrast_render_options options;
    phongrast_renderer* renderer;
    phongrast_target target;
    uint32_t background_pixel;
    double expected, radius_px;
    size_t fewest = WIDTH * HEIGHT, most = 0, least_changed = WIDTH * HEIGHT;
    int frame;

    CHECK(phongrast_scene_load("sphere:2000", WIDTH, HEIGHT, &scene));
    CHECK(phongrast_scene_get_mesh(scene, 0, &sphere));
    phongrast_material_init(&material); /* the defaults, then a warmer diffuse colour */
    material.kd[0] = 0.8f, material.kd[1] = 0.6f, material.kd[2] = 0.3f;
    CHECK(phongrast_mesh_set_material(sphere, &material));
    /* A white light fixed in the world and a dim headlight (eye space), so
     * the side facing the camera is never wholly dark. */
    phongrast_point_light_init(&light);
    light.position[0] = 4.0f, light.position[1] = 3.0f, light.position[2] = 2.0f;
    phongrast_directional_light_init(&headlight); /* towards +Z: from the eye */
    headlight.intensity[0] = headlight.intensity[1] = headlight.intensity[2] = 0.3f;
    headlight.space = PHONGRAST_SPACE_EYE;
    phongrast_lighting_init(&lighting);
    lighting.ambient[0] = lighting.ambient[1] = lighting.ambient[2] = 0.2f;
    lighting.points = &light;
    lighting.point_count = 1;
    lighting.directionals = &headlight;
    lighting.directional_count = 1;
    CHECK(phongrast_scene_set_lighting(scene, &lighting));
    CHECK(phongrast_scene_set_background(scene, 0.0f, 0.0f, 0.25f));
    memcpy(&background_pixel, background, 4);

    phongrast_render_options_init(&options);
    options.width = WIDTH;
    options.height = HEIGHT;
    CHECK(phongrast_renderer_create(&options, &renderer));
    CHECK(phongrast_color_target(pixels, WIDTH, HEIGHT, PHONGRAST_PIXEL_FORMAT_RGBA8, &target));

    /* The outline of the sphere seen from distance d: a circle of angular
     * radius asin(1 / d), in pixels its tangent over tan(fovy / 2) times half
     * the image height. */
    radius_px = 0.5 * HEIGHT * tan(asin(1.0 / hypot(orbit, height))) / tan(fovy * pi / 360.0);
    expected = pi * radius_px * radius_px;

    for (frame = 0; frame < FRAMES; ++frame) {
        const double angle = 2.0 * pi * frame / FRAMES;
        const unsigned char* centre = (const unsigned char*)&pixels[(HEIGHT / 2) * WIDTH + WIDTH / 2];
        phongrast_camera camera;
        size_t i, covered = 0, changed = 0;
        phongrast_camera_init(&camera); /* looks at the origin, +Y up */
        camera.eye[0] = (float)(orbit * sin(angle));
        camera.eye[1] = (float)height;
        camera.eye[2] = (float)(orbit * cos(angle));
        camera.fovy_degrees = (float)fovy;
        CHECK(phongrast_scene_set_camera(scene, &camera));
        CHECK(phongrast_renderer_render(renderer, scene, &target, NULL));

        for (i = 0; i < WIDTH * HEIGHT; ++i) {
            covered += pixels[i] != background_pixel;
            changed += frame > 0 && pixels[i] != previous[i];
        }
        /* Ambient alone gives ka 0.1 x 0.2 = 0.02 (5 of 255): lit is far above. */
        if (memcmp(centre, background, 4) == 0 || centre[0] < 40 || covered < 0.97 * expected ||
            covered > 1.01 * expected || (frame > 0 && changed < covered / 20)) {
            fprintf(stderr, "embed_c: frame %d: centre RGB %d %d %d, %zu pixels covered (%.0f expected), "
                            "%zu changed since the last frame\n",
                    frame, centre[0], centre[1], centre[2], covered, expected, changed);
            return 1;
        }
        fewest = covered < fewest ? covered : fewest;
        most = covered > most ? covered : most;
        if (frame > 0 && changed < least_changed) least_changed = changed;
        memcpy(previous, pixels, sizeof pixels);
    }
    if (argc > 1) {
        FILE* f = fopen(argv[1], "wb");
        size_t i;
        int ok = f != NULL && fprintf(f, "P6\n%d %d\n255\n", WIDTH, HEIGHT) > 0;
        for (i = 0; ok && i < WIDTH * HEIGHT; ++i) ok = fwrite(&pixels[i], 1, 3, f) == 3; /* R G B of R G B A */
        if (f && fclose(f) != 0) ok = 0;
        if (!ok) {
            fprintf(stderr, "embed_c: cannot write %s\n", argv[1]);
            return 1;
        }
    }
    printf("embed_c: phongrast %s, %d frames of %dx%d around sphere:2000: centre lit, %zu-%zu pixels covered "
           "(%.0f predicted), at least %zu changed from frame to frame\n",
           phongrast_version(), FRAMES, WIDTH, HEIGHT, fewest, most, expected, least_changed);
    phongrast_renderer_destroy(renderer);
    phongrast_scene_destroy(scene);
    return 0;
}

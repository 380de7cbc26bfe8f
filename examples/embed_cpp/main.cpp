// Embedding phongrast in C++: a camera circles a unit sphere in eight steps,
// each frame rendered into an RGBA8 buffer of our own and checked: the pixel
// at the centre shows the lit sphere, the sphere covers the area its
// perspective projection predicts, and each frame differs from the one before
// (the light stays put in the world while the camera moves). Prints one line
// and exits 0, or says what failed and exits 1. With an argument, writes the
// last frame there as a binary PPM.
#include <phongrast/phongrast.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <vector>

namespace {

constexpr int kWidth = 320, kHeight = 240, kFrames = 8;
constexpr float kOrbitRadius = 3.0f, kOrbitHeight = 1.0f, kFovyDegrees = 45.0f;

bool writePpm(const char* path, const std::vector<std::uint32_t>& rgba)
{
    std::FILE* f = std::fopen(path, "wb");
    if (!f) return false;
    std::fprintf(f, "P6\n%d %d\n255\n", kWidth, kHeight);
    for (std::uint32_t p : rgba) {
        const auto* bytes = reinterpret_cast<const unsigned char*>(&p); // R G B A in memory
        std::fwrite(bytes, 1, 3, f);
    }
    return std::fclose(f) == 0;
}

} // namespace

int main(int argc, char** argv)
{
    try {
        phongrast::PreparedScene scene(phongrast::loadScene("sphere:2000", kWidth, kHeight));
        // A white light fixed in the world and a dim headlight (eye space),
        // so the side facing the camera is never wholly dark.
        phongrast::Lighting lights;
        lights.ambient = glm::vec3(0.2f);
        lights.points.push_back({.position = {4.0f, 3.0f, 2.0f}, .intensity = glm::vec3(1.0f)});
        lights.directionals.push_back(
            {.towardsLight = {0.0f, 0.0f, 1.0f}, .intensity = glm::vec3(0.3f), .space = phongrast::Space::Eye});
        scene.setLighting(lights);
        const glm::vec3 background(0.0f, 0.0f, 0.25f);
        scene.setBackground(background);

        phongrast::Renderer renderer({.width = kWidth, .height = kHeight});
        std::vector<std::uint32_t> pixels(kWidth * kHeight), previous;
        // The background's bytes as the renderer writes them: R G B A.
        const unsigned char bgBytes[4] = {phongrast::toByte(background.r), phongrast::toByte(background.g),
                                          phongrast::toByte(background.b), 255};
        std::uint32_t backgroundPixel;
        std::memcpy(&backgroundPixel, bgBytes, 4);

        // The sphere's outline seen from distance d is a circle of angular
        // radius asin(1 / d): in pixels, its tangent over tan(fovy / 2) times
        // half the image height.
        const float d = std::hypot(kOrbitRadius, kOrbitHeight);
        const float radiusPx = 0.5f * kHeight * std::tan(std::asin(1.0f / d)) /
                               std::tan(glm::radians(kFovyDegrees) / 2.0f);
        const double expected = 3.14159265358979 * radiusPx * radiusPx;

        std::size_t fewest = pixels.size(), most = 0, leastChanged = pixels.size();
        for (int frame = 0; frame < kFrames; ++frame) {
            const float angle = 2.0f * 3.14159265f * float(frame) / kFrames;
            phongrast::Camera camera;
            camera.eye = {kOrbitRadius * std::sin(angle), kOrbitHeight, kOrbitRadius * std::cos(angle)};
            camera.fovyDegrees = kFovyDegrees;
            scene.setCamera(camera);
            renderer.render(scene, phongrast::colorTarget(pixels.data(), kWidth, kHeight));

            std::size_t covered = 0, changed = 0;
            for (std::size_t i = 0; i < pixels.size(); ++i) {
                covered += pixels[i] != backgroundPixel;
                changed += !previous.empty() && pixels[i] != previous[i];
            }
            const std::uint32_t& centrePixel = pixels[(kHeight / 2) * kWidth + kWidth / 2];
            const auto* centre = reinterpret_cast<const unsigned char*>(&centrePixel);
            // Ambient alone gives ka 0.1 x 0.2 = 0.02 (5 of 255): lit is far above.
            const bool lit = centrePixel != backgroundPixel && centre[0] > 40 && centre[1] > 40;
            const double ratio = double(covered) / expected;
            if (!lit || ratio < 0.97 || ratio > 1.01 || (frame > 0 && changed < covered / 20)) {
                std::fprintf(stderr,
                             "embed_cpp: frame %d: centre RGB %d %d %d, %zu pixels covered (%.0f expected), "
                             "%zu changed since the last frame\n",
                             frame, centre[0], centre[1], centre[2], covered, expected, changed);
                return 1;
            }
            fewest = std::min(fewest, covered);
            most = std::max(most, covered);
            if (frame > 0) leastChanged = std::min(leastChanged, changed);
            previous = pixels;
        }
        if (argc > 1 && !writePpm(argv[1], pixels)) {
            std::fprintf(stderr, "embed_cpp: cannot write %s\n", argv[1]);
            return 1;
        }
        std::printf("embed_cpp: phongrast %s, %d frames of %dx%d around sphere:2000 (%d threads, %s): centre lit, "
                    "%zu-%zu pixels covered (%.0f predicted), at least %zu changed from frame to frame\n",
                    phongrast::version(), kFrames, kWidth, kHeight, renderer.threads(),
                    phongrast::isaName(renderer.isa()), fewest, most, expected, leastChanged);
        return 0;
    } catch (const std::exception& e) { // phongrast::Error names what was wrong; or std::bad_alloc
        std::fprintf(stderr, "embed_cpp: %s\n", e.what());
        return 1;
    }
}

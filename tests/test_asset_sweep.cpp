// Every OBJ, PLY, glTF and GLB file of Debian's assimp-testmodels (installed
// under /usr/share/assimp/models by scripts/setup_deps.sh's optional
// packages) either renders, at 64 x 64 with the fast renderer, to an image
// that covers some pixels and has finite colours, or fails with an Error
// naming the file and saying why: a feature we do not read ("not
// supported"), or what is wrong with the file (assimp ships broken files on
// purpose). No file may crash, hang or come out blank. The outcomes, one line
// per file, are printed (the README's table comes from them); the whole
// sweep takes a few seconds.
#include "phongrast/error.h"
#include "phongrast/load_scene.h"
#include "phongrast/render.h"
#include "phongrast/renderer.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

using namespace phongrast;
namespace fs = std::filesystem;

namespace {

const char* const kModels = "/usr/share/assimp/models";

// The words an Error of a file we cannot draw must contain (one of them):
// a feature we do not read, or the kind of damage the loader found.
const char* const kReasons[] = {"not supported", "out of range", "not finite", "no faces", "no triangle",
                                "cyclic", "cannot load glTF", "unexpected end of file", "invalid", "does not exist",
                                "expected", "needs", "bad ", "unknown", "has no valid", "lies outside", "refused",
                                "not a multiple of 3"};

// Flat models in the plane x = 0, which the quick-look camera (looking down
// -Z) sees edge-on, blank: drawn turned a quarter turn about +Y.
const char* const kEdgeOn[] = {"OBJ/concave_polygon.obj", "OBJ/space_in_material_name.obj"};

bool isSweptFile(const fs::path& p)
{
    std::string ext = p.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return ext == ".obj" || ext == ".ply" || ext == ".gltf" || ext == ".glb";
}

} // namespace

TEST(AssetSweep, EveryAssimpTestModelRendersOrSaysWhyNot)
{
    if (!fs::is_directory(kModels))
        GTEST_SKIP() << kModels << " is absent: install the Debian package assimp-testmodels (scripts/setup_deps.sh "
                                   "lists it among the optional packages) to sweep its models";
    std::vector<fs::path> files;
    for (const fs::directory_entry& e : fs::recursive_directory_iterator(kModels))
        if (e.is_regular_file() && isSweptFile(e.path())) files.push_back(e.path());
    std::sort(files.begin(), files.end());
    ASSERT_FALSE(files.empty());

    RenderOptions options;
    options.width = options.height = 64;
    Renderer renderer(options);
    int rendered = 0, warned = 0, refused = 0;
    for (const fs::path& file : files) {
        const std::string path = file.string(), name = fs::relative(file, kModels).string();
        std::vector<LoadWarning> warnings;
        try {
            Scene scene = loadScene(path, 64, 64, LoadOptions{.warnings = &warnings});
            if (std::find(std::begin(kEdgeOn), std::end(kEdgeOn), name) != std::end(kEdgeOn))
                for (Mesh& m : scene.meshes) m.model = glm::rotate(glm::mat4(1.0f), glm::radians(90.0f), glm::vec3(0, 1, 0)) * m.model;
            Framebuffer fb;
            renderer.render(scene, fb);
            int covered = 0;
            bool finite = true;
            for (std::uint32_t id : fb.triangleId) covered += id != 0;
            for (float c : fb.color) finite = finite && std::isfinite(c);
            EXPECT_GT(covered, 0) << name << ": blank image";
            EXPECT_TRUE(finite) << name << ": a colour is not finite";
            ++rendered;
            std::string kinds;
            for (const LoadWarning& w : warnings) kinds += (kinds.empty() ? "" : "; ") + w.feature;
            if (!warnings.empty()) ++warned;
            std::cout << "| " << name << " | renders (" << covered << " px) | " << kinds << " |\n";
        } catch (const Error& e) {
            const std::string what = e.what();
            ++refused;
            EXPECT_NE(what.find(file.filename().string()), std::string::npos) << name << ": the error names no file: " << what;
            const bool explained = std::any_of(std::begin(kReasons), std::end(kReasons),
                                               [&](const char* r) { return what.find(r) != std::string::npos; });
            EXPECT_TRUE(explained) << name << ": " << what;
            std::string shortWhat = what.substr(std::min(what.size(), what.find(file.filename().string())));
            std::cout << "| " << name << " | refused | " << shortWhat << " |\n";
        }
    }
    std::cout << files.size() << " files: " << rendered << " render (" << warned << " with warnings), " << refused
              << " refused\n";
}

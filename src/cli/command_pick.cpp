// `phongrast pick SCENE --at X,Y [--at X,Y ...] [--rect X0,Y0,X1,Y1] [--size WxH] [--threads N]
// [camera options]`: what the pixels of a WxH image of SCENE show, as JSON on
// stdout. The camera options are render's (camera_overrides.h), so that a
// pick sees the image render drew with the same options.
//
// Coordinates are those of phongrast/pick.h: pixels from the top-left, a pick
// at (X, Y) samples image point (X + 1/2, Y + 1/2), i.e. pixel (X, Y)'s centre
// for whole numbers; fractions are allowed. The rectangle is half-open,
// [X0, X1) x [Y0, Y1), and reports the objects it shows with their pixel
// counts.
#include "cli/arguments.h"
#include "cli/camera_overrides.h"
#include "cli/commands.h"
#include "cli/load_report.h"

#include "phongrast/error.h"
#include "phongrast/pick.h"
#include "phongrast/render.h"
#include "phongrast/load_scene.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace phongrast::cli {
namespace {

// Pixels per pickRect call for --rect: 5 MB of hits, and rays enough to keep
// many threads busy.
constexpr int kRectBandPixels = 1 << 16;

struct PickJob {
    std::string scene;
    PickOptions options;
    std::vector<glm::vec2> points;
    std::optional<std::array<int, 4>> rect;
    LoadOptions load;
    CameraOverrides camera; // as render's, so that picks see what render drew
};

std::array<int, 4> parseRect(const std::string& option, const std::string& text)
{
    const std::vector<double> v = parseNumbers(option, text, 4);
    std::array<int, 4> r{};
    for (int i = 0; i < 4; ++i) {
        if (v[i] != std::floor(v[i]) || std::abs(v[i]) > double(kMaxImageSide))
            throw UsageError(option + ": '" + text + "' needs four whole pixel coordinates X0,Y0,X1,Y1");
        r[i] = int(v[i]);
    }
    return r;
}

PickJob parseJob(const std::vector<std::string>& args)
{
    PickJob job;
    ArgumentCursor cursor(args);
    while (!cursor.done()) {
        const std::string arg = cursor.next();
        if (arg == "--at") {
            const std::string text = cursor.value(arg);
            const std::vector<double> xy = parseNumbers(arg, text, 2);
            // Not "(inf, 0) is outside the image" for 1e300: name what was typed.
            if (std::abs(xy[0]) > double(kMaxImageSide) || std::abs(xy[1]) > double(kMaxImageSide))
                throw UsageError(arg + ": '" + text + "' is outside every image (at most " +
                                 std::to_string(kMaxImageSide) + " pixels a side)");
            job.points.emplace_back(float(xy[0]), float(xy[1]));
        } else if (arg == "--rect") {
            if (job.rect) throw UsageError("--rect: only one rectangle per call");
            job.rect = parseRect(arg, cursor.value(arg));
        } else if (arg == "--size") {
            const auto [w, h] = parseSize(arg, cursor.value(arg), 1, kMaxImageSide);
            job.options.width = w;
            job.options.height = h;
        } else if (arg == "--threads") {
            job.options.threads = parseInt(arg, cursor.value(arg), 1, kMaxThreads); // as render: the default is every CPU
        } else if (parseLoadOption(cursor, arg, job.load) || parseCameraOption(cursor, arg, job.camera)) {
            continue;
        } else if (!arg.empty() && arg[0] == '-') {
            throw UsageError("pick: unknown option '" + arg + "'");
        } else if (job.scene.empty()) {
            job.scene = arg;
        } else {
            throw UsageError("pick: more than one scene ('" + job.scene + "' and '" + arg + "')");
        }
    }
    if (job.scene.empty()) throw UsageError("pick: no SCENE given");
    if (job.points.empty() && !job.rect) throw UsageError("pick: nothing to pick (give --at X,Y or --rect X0,Y0,X1,Y1)");
    return job;
}

const std::string& meshName(const PreparedScene& scene, std::uint32_t objectId)
{
    return scene.mesh(scene.meshId(objectId)).name;
}

nlohmann::ordered_json vec(const glm::vec3& v) { return nlohmann::ordered_json::array({v.x, v.y, v.z}); }

nlohmann::ordered_json hitJson(const std::optional<PickHit>& hit, const PreparedScene& scene)
{
    if (!hit) return nullptr;
    nlohmann::ordered_json j;
    j["object"] = hit->objectId;
    const std::string& name = meshName(scene, hit->objectId);
    if (!name.empty()) j["name"] = name;
    j["triangle"] = hit->triangleId;
    j["barycentric"] = vec(hit->barycentric);
    j["world"] = vec(hit->worldPosition);
    j["eye"] = vec(hit->eyePosition);
    j["normal"] = vec(hit->worldNormal);
    j["eyeNormal"] = vec(hit->eyeNormal);
    j["distance"] = hit->distance;
    j["depth"] = hit->depth;
    return j;
}

} // namespace

int runPick(const std::vector<std::string>& args)
{
    const PickJob job = parseJob(args);
    PreparedScene scene(loadSceneReported(job.scene, job.options.width, job.options.height, job.load));
    if (!job.camera.empty()) scene.setCamera(placeCamera(scene, job.camera).at(0.0));
    const Picker picker(scene, job.options);

    nlohmann::ordered_json out;
    out["scene"] = job.scene;
    out["width"] = job.options.width;
    out["height"] = job.options.height;
    out["packetWidth"] = picker.packetWidth();
    if (!job.points.empty()) {
        const std::vector<std::optional<PickHit>> hits = picker.pickMany(job.points);
        nlohmann::ordered_json picks = nlohmann::ordered_json::array();
        for (std::size_t i = 0; i < hits.size(); ++i)
            picks.push_back({{"x", job.points[i].x}, {"y", job.points[i].y}, {"hit", hitJson(hits[i], scene)}});
        out["picks"] = std::move(picks);
    }
    if (job.rect) {
        const auto [x0, y0, x1, y1] = *job.rect;
        // Band by band: a RectPick holds every pixel's hit (~80 bytes each),
        // 21 GB for a 16384 x 16384 rectangle, and only the counts are printed.
        const bool inside = 0 <= x0 && x0 < x1 && x1 <= picker.width() && 0 <= y0 && y0 < y1 && y1 <= picker.height();
        if (!inside) {
            picker.pickRect(x0, y0, x1, y1); // throws the Picker's error naming the whole rectangle
            throw Error("--rect: the rectangle is empty or not inside the image");
        }
        std::map<std::uint32_t, std::uint64_t> counts;
        const int bandRows = std::max(1, kRectBandPixels / (x1 - x0));
        for (int y = y0; y < y1; y += bandRows) {
            const RectPick band = picker.pickRect(x0, y, x1, std::min(y + bandRows, y1));
            for (std::size_t i = 0; i < band.objects.size(); ++i) counts[band.objects[i]] += band.objectPixels[i];
        }
        nlohmann::ordered_json objects = nlohmann::ordered_json::array();
        std::uint64_t hitPixels = 0;
        for (const auto& [object, pixels] : counts) {
            nlohmann::ordered_json o{{"object", object}, {"pixels", pixels}};
            if (!meshName(scene, object).empty()) o["name"] = meshName(scene, object);
            objects.push_back(std::move(o));
            hitPixels += pixels;
        }
        out["rect"] = {{"x0", x0}, {"y0", y0}, {"x1", x1}, {"y1", y1},
                       {"pixels", std::uint64_t(x1 - x0) * std::uint64_t(y1 - y0)},
                       {"pixelsHit", hitPixels}, {"objects", std::move(objects)}};
    }
    const std::string text = out.dump(2);
    std::fwrite(text.data(), 1, text.size(), stdout);
    std::fputc('\n', stdout);
    return 0;
}

} // namespace phongrast::cli

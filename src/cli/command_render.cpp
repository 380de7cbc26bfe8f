// `phongrast render SCENE [options]` and `phongrast demo [options]`.
#include "cli/arguments.h"
#include "cli/camera_overrides.h"
#include "cli/load_report.h"
#include "cli/commands.h"
#include "cli/frame_pattern.h"
#include "cli/progress_bar.h"
#include "cli/render_outputs.h"
#include "cli/stats_report.h"

#include "phongrast/error.h"
#include "phongrast/image_io.h"
#include "phongrast/renderer.h"
#include "phongrast/demo_scene.h"
#include "phongrast/load_scene.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

namespace phongrast::cli {
namespace {

// Most images one --turntable writes: steps of 0.036 degrees, finer than any
// animation needs.
constexpr int kMaxTurntableFrames = 10000;

struct RenderJob {
    std::optional<std::string> scene;
    RenderOptions options;
    std::string output, depthOutput, idOutput; // as typed; outputs holds them parsed
    RenderOutputs outputs;
    int frames = 1;    // --frames: renders of the image, timed (a benchmark)
    int turntable = 0; // --turntable: images of one turn about the up axis (0: one image, unturned)
    CameraOverrides camera;
    std::string stats; // "", "text" or "json"
    bool reference = false;
    LoadOptions load; // render only

    int images() const { return turntable > 0 ? turntable : 1; }
};

Shading parseShading(const std::string& text)
{
    if (text == "flat") return Shading::Flat;
    if (text == "gouraud") return Shading::Gouraud;
    if (text == "phong") return Shading::Phong;
    throw UsageError("--shading: '" + text + "' is not flat, gouraud or phong");
}

// "--reference=no" must not quietly mean --reference.
void requireNoValue(const ArgumentCursor& cursor, const std::string& option)
{
    if (cursor.hasInlineValue()) throw UsageError(option + " takes no value");
}

RenderJob parseJob(const std::vector<std::string>& args, bool wantsScene, const std::string& defaultOutput)
{
    RenderJob job;
    job.output = defaultOutput;
    ArgumentCursor cursor(args);
    while (!cursor.done()) {
        const std::string arg = cursor.next();
        if (arg == "--size") {
            const auto [w, h] = parseSize(arg, cursor.value(arg), 1, kMaxImageSide);
            job.options.width = w;
            job.options.height = h;
        } else if (arg == "--shading") job.options.shading = parseShading(cursor.value(arg));
        else if (arg == "-o" || arg == "--output") job.output = cursor.value(arg);
        else if (arg == "--depth") job.depthOutput = cursor.value(arg);
        else if (arg == "--ids") job.idOutput = cursor.value(arg);
        else if (arg == "--frames") job.frames = parseInt(arg, cursor.value(arg), 1, 100000);
        else if (arg == "--turntable") job.turntable = parseInt(arg, cursor.value(arg), 1, kMaxTurntableFrames);
        else if (parseCameraOption(cursor, arg, job.camera)) continue;
        else if (arg == "--stats") {
            job.stats = cursor.hasInlineValue() ? cursor.value(arg) : "text";
            if (job.stats != "text" && job.stats != "json") throw UsageError("--stats: use --stats=text or --stats=json");
        } else if (arg == "--threads") job.options.threads = parseInt(arg, cursor.value(arg), 1, kMaxThreads);
        else if (arg == "--tile") {
            const auto [w, h] = parseTile(cursor.value(arg));
            job.options.tileWidth = w;
            job.options.tileHeight = h;
        } else if (arg == "--isa") job.options.isa = parseIsaOption(cursor.value(arg));
        else if (arg == "--reference") {
            requireNoValue(cursor, arg);
            job.reference = true;
        } else if (arg == "--cull") job.options.cull = parseCull(cursor.value(arg));
        else if (arg == "--linear") {
            requireNoValue(cursor, arg);
            job.options.interpolation = Interpolation::Linear;
        }
        else if (wantsScene && parseLoadOption(cursor, arg, job.load)) continue;
        else if (!arg.empty() && arg[0] == '-') throw UsageError("unknown option '" + arg + "'");
        else if (wantsScene && !job.scene) job.scene = arg;
        else throw UsageError("unexpected argument '" + arg + "'");
    }
    if (wantsScene && !job.scene) throw UsageError("render needs a SCENE (a .json, .obj, .ply, .gltf file or sphere:N, torus:N, quads:K)");
    if (job.turntable > 0 && job.frames > 1)
        throw UsageError("--frames times one image and --turntable writes a sequence: give one of them");
    job.outputs.color = FramePattern::parse("-o", job.output);
    if (!job.depthOutput.empty()) job.outputs.depth = FramePattern::parse("--depth", job.depthOutput);
    if (!job.idOutput.empty()) job.outputs.ids = FramePattern::parse("--ids", job.idOutput);
    job.outputs.checkNames(job.images(), "--turntable " + std::to_string(job.turntable));
    return job;
}

std::uint64_t triangleCount(const PreparedScene& scene)
{
    std::uint64_t triangles = 0;
    for (std::size_t i = 0; i < scene.meshCount(); ++i) triangles += scene.mesh(scene.meshId(i)).triangles.size();
    return triangles;
}

// "a 16384x16384 frame (its images alone are 1024 MiB) of 12 triangles":
// what an out-of-memory error names, so that the user sees which request was
// too big.
std::string describeFrame(const PreparedScene& scene, const RenderJob& job)
{
    const std::size_t pixels = std::size_t(job.options.width) * std::size_t(job.options.height);
    const std::size_t mib = (pixels * job.outputs.bytesPerPixel() + (1u << 20) - 1) >> 20;
    return "a " + std::to_string(job.options.width) + "x" + std::to_string(job.options.height) +
           " frame (its images alone are " + std::to_string(mib) + " MiB) of " + std::to_string(triangleCount(scene)) +
           " triangles";
}

double median(std::vector<double> values)
{
    std::sort(values.begin(), values.end());
    const std::size_t n = values.size();
    return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

// What was written and how, for people: on stderr, so that stdout holds only
// what was asked for (--stats).
void reportWritten(const RenderJob& job, const FrameStats& last, const std::vector<double>& ms)
{
    const RenderOutputs& out = job.outputs;
    if (job.images() == 1) std::fprintf(stderr, "wrote %s", out.color.name(0).c_str());
    else
        std::fprintf(stderr, "wrote %d frames %s .. %s", job.images(), out.color.name(0).c_str(),
                     out.color.name(job.images() - 1).c_str());
    std::fprintf(stderr, " (%dx%d, %s", job.options.width, job.options.height, last.isa.c_str());
    if (!job.reference) std::fprintf(stderr, ", %d thread%s", last.threads, last.threads == 1 ? "" : "s");
    std::fprintf(stderr, ")\n");
    if (ms.size() > 1) {
        const double mid = median(ms);
        const auto [lo, hi] = std::minmax_element(ms.begin(), ms.end());
        std::fprintf(stderr, "%s: %zu  median %.3f ms  min %.3f ms  max %.3f ms  (%.1f fps at the median)\n",
                     job.turntable ? "turntable frames" : "frames", ms.size(), mid, *lo, *hi, 1000.0 / mid);
    }
}

// --stats on stdout: one frame's counters, or a turntable's, frame by frame
// (text with a heading per frame, JSON as an array).
void reportStats(const RenderJob& job, const std::vector<FrameStats>& stats)
{
    if (job.stats == "json") {
        const std::string json = job.turntable ? formatStatsJsonArray(stats) : formatStatsJson(stats.back());
        std::printf("%s\n", json.c_str());
    } else if (job.stats == "text") {
        for (std::size_t i = 0; i < stats.size(); ++i) {
            if (job.turntable) std::printf("frame %zu: %s\n", i, job.outputs.color.name(int(i)).c_str());
            std::fputs(formatStatsText(stats[i]).c_str(), stdout);
        }
    }
}

// Renders and writes the job's images of a retained scene: a turntable's
// frames change its camera only, which costs no pass over the geometry.
int runJob(PreparedScene& scene, const RenderJob& job)
{
    // The camera options and the output names are checked before anything
    // is rendered, and an output that cannot be written (format, directory)
    // is refused before the first image is written. A write that fails later
    // (a full disk) leaves the images written before it.
    std::optional<CameraPlacement> placement;
    if (!job.camera.empty() || job.turntable > 0) placement = placeCamera(scene, job.camera);
    job.outputs.checkWritable();
    const int width = job.options.width, height = job.options.height, images = job.images();
    std::vector<FrameStats> stats;
    std::vector<double> ms;
    try {
        OutputPlanes planes(job.outputs, width, height);
        Renderer renderer(job.options);
        ProgressBar progress(job.turntable);
        for (int image = 0; image < images; ++image) {
            // Frame k of n is k/n of a turn on from the camera asked for.
            if (placement) scene.setCamera(placement->at(360.0 * image / images));
            FrameStats frame;
            for (int i = 0; i < job.frames; ++i) {
                const auto start = std::chrono::steady_clock::now();
                if (job.reference) renderReference(scene, job.options, planes.target, &frame);
                else renderer.render(scene, planes.target, &frame);
                ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
            }
            try {
                writeImages(planes, job.outputs, image, width, height);
            } catch (const std::bad_alloc&) {
                throw Error("out of memory writing the images of " + describeFrame(scene, job));
            }
            stats.push_back(frame);
            progress.frameDone();
        }
    } catch (const std::bad_alloc&) {
        throw Error("out of memory rendering " + describeFrame(scene, job));
    }
    reportWritten(job, stats.back(), ms);
    reportStats(job, stats);
    return 0;
}

} // namespace

int runRender(const std::vector<std::string>& args)
{
    const RenderJob job = parseJob(args, true, "render.png");
    // Validated (and normals averaged) once, here, for every frame.
    PreparedScene scene(loadSceneReported(*job.scene, job.options.width, job.options.height, job.load));
    return runJob(scene, job);
}

int runDemo(const std::vector<std::string>& args)
{
    const RenderJob job = parseJob(args, false, "phongrast-demo.png");
    PreparedScene scene(makeDemoScene());
    return runJob(scene, job);
}

} // namespace phongrast::cli

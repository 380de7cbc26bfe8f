// `phongrast render SCENE [options]` and `phongrast demo [options]`.
#include "cli/arguments.h"
#include "cli/commands.h"
#include "cli/stats_report.h"

#include "phongrast/error.h"
#include "phongrast/image_io.h"
#include "phongrast/renderer.h"
#include "phongrast/demo_scene.h"
#include "phongrast/load_scene.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace phongrast::cli {
namespace {

struct RenderJob {
    std::optional<std::string> scene;
    RenderOptions options;
    std::string output;
    std::string depthOutput, idOutput;
    int frames = 1;
    std::string stats; // "", "text" or "json"
    bool reference = false;
    LoadOptions load; // render only
};

Shading parseShading(const std::string& text)
{
    if (text == "flat") return Shading::Flat;
    if (text == "gouraud") return Shading::Gouraud;
    if (text == "phong") return Shading::Phong;
    throw UsageError("--shading: '" + text + "' is not flat, gouraud or phong");
}

Cull parseCull(const std::string& text)
{
    if (text == "none") return Cull::None;
    if (text == "back") return Cull::Back;
    if (text == "front") return Cull::Front;
    throw UsageError("--cull: '" + text + "' is not none, back or front");
}

// "--reference=no" must not quietly mean --reference.
void requireNoValue(const ArgumentCursor& cursor, const std::string& option)
{
    if (cursor.hasInlineValue()) throw UsageError(option + " takes no value");
}

// Through symbolic links and "dir/../", as far as the path exists.
bool sameFile(const std::string& a, const std::string& b)
{
    const auto normal = [](const std::string& p) {
        std::error_code ec;
        const std::filesystem::path absolute = std::filesystem::absolute(p, ec).lexically_normal();
        const std::filesystem::path canonical = std::filesystem::weakly_canonical(absolute, ec);
        return ec ? absolute : canonical;
    };
    return normal(a) == normal(b);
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
        else if (arg == "--stats") {
            job.stats = cursor.hasInlineValue() ? cursor.value(arg) : "text";
            if (job.stats != "text" && job.stats != "json") throw UsageError("--stats: use --stats=text or --stats=json");
        } else if (arg == "--threads") job.options.threads = parseInt(arg, cursor.value(arg), 1, kMaxThreads);
        else if (arg == "--tile") {
            const auto [w, h] = parseSize(arg, cursor.value(arg), 8, 1024);
            if (w % 8 || h % 8) throw UsageError("--tile: both sides must be multiples of 8");
            job.options.tileWidth = w;
            job.options.tileHeight = h;
        } else if (arg == "--isa") {
            const std::string text = cursor.value(arg);
            const auto isa = parseIsa(text);
            if (!isa) throw UsageError("--isa: '" + text + "' is not scalar, sse4, avx2, avx512 or auto");
            job.options.isa = *isa;
        } else if (arg == "--reference") {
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
    // Two images to one file: the second would silently replace the first.
    const std::pair<const char*, const std::string*> outputs[] = {
        {"-o", &job.output}, {"--depth", &job.depthOutput}, {"--ids", &job.idOutput}};
    for (std::size_t a = 0; a < 3; ++a)
        for (std::size_t b = a + 1; b < 3; ++b)
            if (!outputs[a].second->empty() && !outputs[b].second->empty() &&
                sameFile(*outputs[a].second, *outputs[b].second))
                throw UsageError(std::string(outputs[a].first) + " '" + *outputs[a].second + "' and " + outputs[b].first +
                                 " '" + *outputs[b].second + "' name the same file");
    return job;
}

// The planes the outputs need, in memory of their own: -o alone renders the
// colour (8 bits, or floats for a float file format) and nothing else.
struct OutputPlanes {
    PixelFormat colorFormat;
    ImagePlane<std::uint32_t> color8;
    ImagePlane<float> colorFloat, depth;
    ImagePlane<std::uint32_t> triangleIds, objectIds;
    RenderTarget target;

    OutputPlanes(const RenderJob& job, int width, int height) : colorFormat(colorFormatFor(job.output))
    {
        const std::size_t w = std::size_t(width), n = w * std::size_t(height);
        target.colorFormat = colorFormat;
        if (colorFormat == PixelFormat::RgbFloat) {
            colorFloat.resize(3 * n);
            target.color = {colorFloat.data(), 3 * w * sizeof(float), 3 * n * sizeof(float)};
        } else {
            color8.resize(n);
            target.color = {color8.data(), w * 4, n * 4};
        }
        if (!job.depthOutput.empty()) {
            depth.resize(n);
            target.depth = {depth.data(), w * sizeof(float), n * sizeof(float)};
        }
        if (!job.idOutput.empty()) {
            triangleIds.resize(n);
            objectIds.resize(n);
            target.triangleIds = {triangleIds.data(), w * 4, n * 4};
            target.objectIds = {objectIds.data(), w * 4, n * 4};
        }
    }
};

// "a 16384x16384 frame (its images alone are 1024 MiB) of 12 triangles":
// what an out-of-memory error names, so that the user sees which request was
// too big.
std::string describeFrame(const Scene& scene, const RenderJob& job)
{
    const std::size_t pixels = std::size_t(job.options.width) * std::size_t(job.options.height);
    std::size_t bytesPerPixel = colorFormatFor(job.output) == PixelFormat::RgbFloat ? 12 : 4;
    if (!job.depthOutput.empty()) bytesPerPixel += 4;
    if (!job.idOutput.empty()) bytesPerPixel += 8;
    const std::size_t mib = (pixels * bytesPerPixel + (1u << 20) - 1) >> 20;
    std::size_t triangles = 0;
    for (const Mesh& mesh : scene.meshes) triangles += mesh.triangles.size();
    return "a " + std::to_string(job.options.width) + "x" + std::to_string(job.options.height) +
           " frame (its images alone are " + std::to_string(mib) + " MiB) of " + std::to_string(triangles) +
           " triangles";
}

int runJob(const Scene& scene, const RenderJob& job)
{
    // Refuse outputs that cannot be written (format, directory) before
    // rendering, not after the colour image is written. A write that fails
    // later (a full disk) still leaves the images written before it.
    checkImageOutput(job.output, ImageKind::Color);
    if (!job.depthOutput.empty()) checkImageOutput(job.depthOutput, ImageKind::Depth);
    if (!job.idOutput.empty()) checkImageOutput(job.idOutput, ImageKind::Ids);
    const int width = job.options.width, height = job.options.height;
    std::optional<OutputPlanes> planes;
    FrameStats stats;
    std::vector<double> ms;
    try {
        planes.emplace(job, width, height);
        Renderer renderer(job.options);
        for (int i = 0; i < job.frames; ++i) {
            const auto start = std::chrono::steady_clock::now();
            if (job.reference) renderReference(scene, job.options, planes->target, &stats);
            else renderer.render(scene, planes->target, &stats);
            ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
        }
    } catch (const std::bad_alloc&) {
        throw Error("out of memory rendering " + describeFrame(scene, job));
    }
    try {
        writeColorImage(planes->target, width, height, job.output);
        if (!job.depthOutput.empty()) writeDepthImage(planes->target, width, height, job.depthOutput);
        if (!job.idOutput.empty()) writeIdImage(planes->target, width, height, job.idOutput);
    } catch (const std::bad_alloc&) {
        // Each image goes through a temporary file (image_io), so the one
        // that failed leaves no partial file; those written before it stay.
        throw Error("out of memory writing the images of " + describeFrame(scene, job));
    }

    std::printf("wrote %s (%dx%d, %s", job.output.c_str(), width, height, stats.isa.c_str());
    if (!job.reference) std::printf(", %d thread%s", stats.threads, stats.threads == 1 ? "" : "s");
    std::printf(")\n");
    if (job.frames > 1) {
        std::vector<double> sorted = ms;
        std::sort(sorted.begin(), sorted.end());
        const std::size_t n = sorted.size();
        const double median = n % 2 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
        std::printf("frames: %d  median %.3f ms  min %.3f ms  max %.3f ms  (%.1f fps at the median)\n", job.frames,
                    median, sorted.front(), sorted.back(), 1000.0 / median);
    }
    if (job.stats == "text") std::fputs(formatStatsText(stats).c_str(), stdout);
    if (job.stats == "json") std::printf("%s\n", formatStatsJson(stats).c_str());
    return 0;
}

} // namespace

int runRender(const std::vector<std::string>& args)
{
    const RenderJob job = parseJob(args, true, "render.png");
    const Scene scene = loadScene(*job.scene, job.options.width, job.options.height, job.load);
    return runJob(scene, job);
}

int runDemo(const std::vector<std::string>& args)
{
    const RenderJob job = parseJob(args, false, "phongrast-demo.png");
    return runJob(makeDemoScene(), job);
}

} // namespace phongrast::cli

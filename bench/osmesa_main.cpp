// phongrast_bench_llvmpipe: the frames of BENCH_SCENES.md's benchmark set
// drawn by Mesa's llvmpipe (through OSMesa) and by phongrast, timed the same
// way, with phongrast's speed-up over llvmpipe per scene and shading.
//
// Timing: every frame is clear + draw + glFinish for llvmpipe (static vertex
// and index buffers uploaded once, programs compiled and JIT-warmed in the
// warm-up frames, into its RGBA8 colour buffer) and one render() call for
// phongrast (a PreparedScene, built once, into an RGBA8 plane), which
// includes resolving the frame. Each result is the median of --frames frames
// after --warmup frames, the two renderers taking turns in runs of a few
// frames (alternate_runs.h), so that both see the same phases of a shared
// machine whose speed drifts by 2x within minutes. See docs/LLVMPIPE.md.
//
// glibc's malloc is tuned by default: llvmpipe allocates its per-frame
// buffers afresh, and above glibc's mmap threshold each comes back from mmap
// as fresh pages that fault in every frame. The process re-executes itself
// with GLIBC_TUNABLES keeping freed memory (see kMallocTunables), so that
// llvmpipe is measured at its best; --untuned-malloc keeps glibc's defaults.
#include "bench/alternate_runs.h"
#include "bench/osmesa_gl.h"
#include "bench/osmesa_gl_frame.h"
#include "bench/osmesa_phongrast.h"
#include "frame/frame_context.h"
#include "phongrast/image_io.h"
#include "phongrast/error.h"
#include "phongrast/load_scene.h"
#include "phongrast/procedural.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sched.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

namespace phongrast::bench {
namespace {

const char* kDefaultMesh = "/usr/share/assimp/models/PLY/Wuson.ply";
const char* kMallocTunables = "glibc.malloc.mmap_threshold=1073741824:glibc.malloc.trim_threshold=4294967295";

struct Options {
    int width = 1920, height = 1080;
    int threads = 0; // 0: nproc
    int frames = 5, warmup = 3;
    std::vector<std::string> scenes{"sphere:1000000", "sphere:10000", "quads:16", kDefaultMesh};
    std::vector<Shading> shadings{Shading::Flat, Shading::Gouraud, Shading::Phong};
    PhongrastPath path = PhongrastPath::Renderer;
    FlatMethod flat = FlatMethod::Vertex;
    std::string dumpDir, jsonPath;
    bool untunedMalloc = false;
};

struct Result {
    std::string scene;
    std::uint64_t triangles;
    Shading shading;
    double llvmpipeMs, phongrastMs;
    double differingFraction; // pixels with a channel more than 2 units apart
    double anyDifference;     // pixels with any channel different at all
};

const char* shadingName(Shading s)
{
    switch (s) {
    case Shading::Flat: return "flat";
    case Shading::Gouraud: return "gouraud";
    case Shading::Phong: return "phong";
    }
    return "?";
}

void usage()
{
    std::cout <<
        "usage: phongrast_bench_llvmpipe [options]\n"
        "  --threads N      llvmpipe (LP_NUM_THREADS) and phongrast threads (default: nproc)\n"
        "  --frames N       timed frames of each renderer per scene and shading, taking turns\n"
        "                   in runs of 4 after an untimed frame; medians reported (default 5)\n"
        "  --warmup N       untimed frames first (default 3)\n"
        "  --size WxH       image size (default 1920x1080)\n"
        "  --scenes LIST    comma-separated: sphere:N, torus:N, quads:K or mesh files\n"
        "                   (default sphere:1000000,sphere:10000,quads:16," << kDefaultMesh << ")\n"
        "  --shadings LIST  comma-separated flat, gouraud, phong (default all three)\n"
        "  --flat-method M  how llvmpipe draws flat: vertex (a provoking vertex per triangle\n"
        "                   lights it, default) or geometry (a geometry shader)\n"
        "  --reference      compare with phongrast's scalar reference instead of its Renderer\n"
        "  --dump DIR       write llvmpipe_*.png and phongrast_*.png of every frame\n"
        "  --json FILE      also write the results as JSON\n"
        "  --untuned-malloc glibc's malloc defaults (default: GLIBC_TUNABLES=" << kMallocTunables << ")\n";
}

int parseInt(const std::string& flag, const std::string& value, int lo, int hi)
{
    std::size_t used = 0;
    long v = 0;
    try {
        v = std::stol(value, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used != value.size() || v < lo || v > hi)
        throw Error(flag + ": expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                    "], got '" + value + "'");
    return int(v);
}

std::vector<std::string> splitList(const std::string& s)
{
    std::vector<std::string> parts;
    std::stringstream in(s);
    for (std::string item; std::getline(in, item, ',');)
        if (!item.empty()) parts.push_back(item);
    return parts;
}

Options parseOptions(int argc, char** argv)
{
    Options o;
    for (int i = 1; i < argc; ++i) {
        const std::string flag = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) throw Error(flag + ": missing value");
            return argv[++i];
        };
        if (flag == "--help" || flag == "-h") {
            usage();
            std::exit(0);
        } else if (flag == "--threads") {
            o.threads = parseInt(flag, value(), 1, 1024);
        } else if (flag == "--frames") {
            o.frames = parseInt(flag, value(), 1, 100000);
        } else if (flag == "--warmup") {
            o.warmup = parseInt(flag, value(), 0, 100000);
        } else if (flag == "--size") {
            const std::string v = value();
            const std::size_t x = v.find('x');
            if (x == std::string::npos) throw Error("--size: expected WxH, got '" + v + "'");
            o.width = parseInt(flag, v.substr(0, x), 1, kMaxImageSide);
            o.height = parseInt(flag, v.substr(x + 1), 1, kMaxImageSide);
        } else if (flag == "--scenes") {
            o.scenes = splitList(value());
        } else if (flag == "--shadings") {
            o.shadings.clear();
            for (const std::string& s : splitList(value())) {
                if (s == "flat") o.shadings.push_back(Shading::Flat);
                else if (s == "gouraud") o.shadings.push_back(Shading::Gouraud);
                else if (s == "phong") o.shadings.push_back(Shading::Phong);
                else throw Error("--shadings: unknown shading '" + s + "' (flat, gouraud, phong)");
            }
        } else if (flag == "--flat-method") {
            const std::string m = value();
            if (m == "vertex") o.flat = FlatMethod::Vertex;
            else if (m == "geometry") o.flat = FlatMethod::Geometry;
            else throw Error("--flat-method: expected vertex or geometry, got '" + m + "'");
        } else if (flag == "--reference") {
            o.path = PhongrastPath::Reference;
        } else if (flag == "--dump") {
            o.dumpDir = value();
        } else if (flag == "--json") {
            o.jsonPath = value();
        } else if (flag == "--untuned-malloc") {
            o.untunedMalloc = true;
        } else {
            throw Error("unknown option '" + flag + "' (see --help)");
        }
    }
    if (o.scenes.empty() || o.shadings.empty()) throw Error("nothing to run: empty --scenes or --shadings");
    return o;
}

// What `nproc` prints: the CPUs in this process's affinity mask.
int nproc()
{
    cpu_set_t set;
    CPU_ZERO(&set);
    if (sched_getaffinity(0, sizeof set, &set) != 0) return 1;
    return std::max(1, CPU_COUNT(&set));
}

// nullopt (with a message) when the scene is a mesh file that is missing here
// or that the loader rejects.
std::optional<Scene> loadBenchScene(const std::string& name, int width, int height)
{
    if (std::optional<Scene> procedural = makeProceduralScene(name, width, height)) return procedural;
    if (!std::filesystem::exists(name)) {
        std::printf("skipping %s: file not found\n", name.c_str());
        return std::nullopt;
    }
    // A mesh the loader rejects costs the run one scene, not the whole table.
    try {
        Scene scene;
        scene.meshes = loadMeshFile(name);
        return scene;
    } catch (const Error& e) {
        std::printf("skipping %s: %s\n", name.c_str(), e.what());
        return std::nullopt;
    }
}

std::string fileStem(const std::string& scene)
{
    std::string s = std::filesystem::path(scene).stem().string();
    std::replace(s.begin(), s.end(), ':', '_');
    return s;
}

// Fraction of pixels where some 8-bit channel differs by more than tolerance
// units, between llvmpipe's RGB rows and phongrast's RGBA8 pixels.
double differingFraction(const std::vector<std::uint8_t>& gl, const std::vector<std::uint8_t>& rgba, int tolerance)
{
    std::size_t differing = 0;
    const std::size_t pixels = rgba.size() / 4;
    for (std::size_t p = 0; p < pixels; ++p) {
        bool differs = false;
        for (int c = 0; c < 3; ++c) differs = differs || std::abs(int(gl[3 * p + c]) - int(rgba[4 * p + c])) > tolerance;
        differing += differs;
    }
    return double(differing) / double(pixels);
}

// llvmpipe's RGB rows as an RGBA8 plane, for writing.
std::vector<std::uint8_t> rgbaFromRgb(const std::vector<std::uint8_t>& rgb)
{
    std::vector<std::uint8_t> rgba(rgb.size() / 3 * 4, 255);
    for (std::size_t p = 0; p < rgb.size() / 3; ++p)
        for (int c = 0; c < 3; ++c) rgba[4 * p + c] = rgb[3 * p + c];
    return rgba;
}

void printTable(const std::vector<Result>& results, const std::string& phongrastName)
{
    std::printf("\n%-16s %10s %-8s %12s %12s %9s %9s %10s\n", "scene", "triangles", "shading", "llvmpipe ms",
                "phongrast ms", "llvm fps", "speed-up", "differ >2");
    for (const Result& r : results)
        std::printf("%-16s %10llu %-8s %12.2f %12.2f %9.1f %8.2fx %9.3f%%\n", r.scene.c_str(),
                    static_cast<unsigned long long>(r.triangles), shadingName(r.shading), r.llvmpipeMs,
                    r.phongrastMs, 1000.0 / r.llvmpipeMs, r.llvmpipeMs / r.phongrastMs,
                    100.0 * r.differingFraction);
    std::printf("speed-up = llvmpipe time / phongrast time; phongrast = %s\n", phongrastName.c_str());
}

int run(const Options& o)
{
    const int threads = o.threads > 0 ? o.threads : nproc();
    OsMesaContext context(o.width, o.height, threads);
    PhongrastSide phongrast(o.path, o.width, o.height, threads);
    std::printf("llvmpipe:  %s, GL %s, GLSL %s, LP_NUM_THREADS=%d (%d llvmpipe threads running)\n",
                context.renderer().c_str(), context.version().c_str(), context.glslVersion().c_str(), threads,
                countLlvmpipeThreads());
    std::printf("phongrast: %s\n", phongrast.description().c_str());
    std::printf("frames: %dx%d RGBA8, median of %d each, llvmpipe and phongrast taking turns in runs of %d (and one "
                "untimed), after %d warm-up; nproc = %d\n",
                o.width, o.height, o.frames, kRunFrames, o.warmup, nproc());
    const char* tunables = std::getenv("GLIBC_TUNABLES");
    std::printf("malloc: %s\n", tunables ? (std::string("GLIBC_TUNABLES=") + tunables).c_str()
                                          : "glibc's defaults (--untuned-malloc)");
    if (o.path == PhongrastPath::Reference)
        std::printf("note: comparing with the scalar reference, not the tiled Renderer\n");
    if (!o.dumpDir.empty()) std::filesystem::create_directories(o.dumpDir);

    std::vector<Result> results;
    for (const std::string& name : o.scenes) {
        const std::optional<Scene> scene = loadBenchScene(name, o.width, o.height);
        if (!scene) continue;
        const PreparedScene prepared(*scene);
        for (Shading shading : o.shadings) {
            RenderOptions options;
            options.width = o.width;
            options.height = o.height;
            options.shading = shading;
            FrameContext frame;
            makeFrameContext(*scene, options, frame);
            std::uint64_t triangles = 0;
            for (const MeshFrame& m : frame.meshes) triangles += m.mesh->triangles.size();

            const GlFrame gl(context, frame, o.flat);
            std::vector<std::uint8_t> rgba(4 * std::size_t(o.width) * std::size_t(o.height));
            const RenderTarget target = colorTarget(rgba.data(), o.width, o.height);
            const std::vector<double> seconds = alternateRuns(
                {[&] {
                     gl.draw();
                     glFinish();
                 },
                 [&] { phongrast.render(*scene, prepared, shading, target); }},
                o.frames, o.warmup);
            checkGl("drawing");
            const std::vector<std::uint8_t> image = context.readColor();
            const double llvmpipeMs = 1000.0 * seconds[0], phongrastMs = 1000.0 * seconds[1];

            const std::string shown = std::filesystem::path(name).filename().string();
            const Result r{shown, triangles, shading, llvmpipeMs, phongrastMs,
                           differingFraction(image, rgba, 2), differingFraction(image, rgba, 0)};
            results.push_back(r);
            std::printf("%-16s %-8s llvmpipe %9.2f ms  phongrast %9.2f ms  %6.2fx  differ >2: %.3f%%, >0: %.3f%%\n",
                        r.scene.c_str(), shadingName(shading), llvmpipeMs, phongrastMs, llvmpipeMs / phongrastMs,
                        100.0 * r.differingFraction, 100.0 * r.anyDifference);
            std::fflush(stdout);
            if (!o.dumpDir.empty()) {
                const std::string stem = fileStem(name) + "_" + shadingName(shading) + ".png";
                std::vector<std::uint8_t> gl = rgbaFromRgb(image);
                writeColorImage(colorTarget(gl.data(), o.width, o.height), o.width, o.height, o.dumpDir + "/llvmpipe_" + stem);
                writeColorImage(target, o.width, o.height, o.dumpDir + "/phongrast_" + stem);
            }
        }
    }
    printTable(results, phongrast.description());

    if (!o.jsonPath.empty()) {
        nlohmann::json j;
        j["llvmpipe"] = {{"renderer", context.renderer()}, {"version", context.version()},
                         {"depth", context.clipControl() ? "clip control" : "perspectiveRH_NO"}};
        j["phongrast"] = phongrast.description();
        j["threads"] = threads;
        j["nproc"] = nproc();
        j["width"] = o.width;
        j["height"] = o.height;
        j["frames"] = o.frames;
        j["malloc"] = tunables ? tunables : "default";
        j["warmup"] = o.warmup;
        for (const Result& r : results)
            j["results"].push_back({{"scene", r.scene}, {"triangles", r.triangles},
                                    {"shading", shadingName(r.shading)}, {"llvmpipe_ms", r.llvmpipeMs},
                                    {"phongrast_ms", r.phongrastMs}, {"speedup", r.llvmpipeMs / r.phongrastMs},
                                    {"differing_fraction", r.differingFraction},
                                    {"any_difference_fraction", r.anyDifference}});
        std::ofstream out(o.jsonPath);
        out << j.dump(2) << "\n";
        if (!out) throw Error(o.jsonPath + ": cannot write");
    }
    return 0;
}

} // namespace
} // namespace phongrast::bench

int main(int argc, char** argv)
{
    try {
        const phongrast::bench::Options options = phongrast::bench::parseOptions(argc, argv);
        // Tunables are read when the process starts: set them and start again.
        if (!options.untunedMalloc && !std::getenv("GLIBC_TUNABLES")) {
            setenv("GLIBC_TUNABLES", phongrast::bench::kMallocTunables, 1);
            execv("/proc/self/exe", argv);
            throw phongrast::Error(std::string("cannot re-execute with GLIBC_TUNABLES: ") + std::strerror(errno));
        }
        return phongrast::bench::run(options);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "phongrast_bench_llvmpipe: %s\n", e.what());
        return 1;
    }
}

// `phongrast view SCENE [options]`: the options, then the window.
#include "cli/arguments.h"
#include "cli/commands.h"
#include "viewer/viewer.h"

#include "phongrast/renderer.h"

#include <algorithm>

namespace phongrast::viewer {
namespace {

using cli::UsageError;

std::optional<Shading> parseShading(const std::string& text)
{
    if (text == "flat") return Shading::Flat;
    if (text == "gouraud") return Shading::Gouraud;
    if (text == "phong") return Shading::Phong;
    if (text == "own") return std::nullopt;
    throw UsageError("--shading: '" + text + "' is not flat, gouraud, phong or own");
}

// The loading options as `phongrast render` would be given them again.
std::vector<std::string> loadArguments(const LoadOptions& load)
{
    const LoadOptions defaults;
    std::vector<std::string> out;
    if (load.limits.maxTriangles != defaults.limits.maxTriangles)
        out.insert(out.end(), {"--max-triangles", std::to_string(load.limits.maxTriangles)});
    if (load.limits.maxBytes != defaults.limits.maxBytes)
        out.insert(out.end(), {"--max-memory", std::to_string(load.limits.maxBytes)});
    if (load.allowAnyPath) out.push_back("--allow-any-path");
    if (load.strict) out.push_back("--strict");
    if (load.gltfCamera != defaults.gltfCamera)
        out.insert(out.end(), {"--gltf-camera", load.gltfCamera == LoadOptions::kQuickLookCamera
                                                    ? std::string("quick-look")
                                                    : std::to_string(load.gltfCamera)});
    return out;
}

} // namespace

int runView(const std::vector<std::string>& args)
{
    ViewerSetup setup;
    std::optional<std::string> scene, scriptPath;
    std::optional<Isa> isa;
    std::optional<int> threads;
    cli::ArgumentCursor cursor(args);
    while (!cursor.done()) {
        const std::string arg = cursor.next();
        if (arg == "--size") {
            const auto [w, h] = cli::parseSize(arg, cursor.value(arg), 1, kMaxImageSide);
            setup.width = w;
            setup.height = h;
        } else if (arg == "--shading") setup.settings.shading = parseShading(cursor.value(arg));
        else if (arg == "--cull") setup.settings.cull = cli::parseCull(cursor.value(arg));
        else if (arg == "--isa") isa = cli::parseIsaOption(cursor.value(arg));
        else if (arg == "--threads") threads = cli::parseInt(arg, cursor.value(arg), 1, kMaxThreads);
        else if (arg == "--reference") {
            if (cursor.hasInlineValue()) throw UsageError(arg + " takes no value");
            setup.settings.reference = true;
        } else if (arg == "--script") scriptPath = cursor.value(arg);
        else if (cli::parseLoadOption(cursor, arg, setup.load)) continue;
        else if (!arg.empty() && arg[0] == '-') throw UsageError("unknown option '" + arg + "'");
        else if (!scene) scene = arg;
        else throw UsageError("unexpected argument '" + arg + "'");
    }
    if (!scene) throw UsageError("view needs a SCENE (a .json, .obj, .ply, .gltf file or sphere:N, torus:N, quads:K)");
    setup.scene = *scene;
    setup.loadArguments = loadArguments(setup.load);
    // The switches start where `render` would: the machine's instruction set
    // (or the one asked for, capped to it) and every CPU.
    const Isa machine = machineIsa();
    setup.settings.isa = !isa || *isa == Isa::Auto ? machine : std::min(*isa, machine);
    setup.settings.threads = threads ? *threads : availableCpus();
    // A bad script is refused before anything opens.
    std::optional<std::vector<ScriptStep>> script;
    if (scriptPath) script = readEventScript(*scriptPath);
    return runViewer(setup, script);
}

} // namespace phongrast::viewer

#include "mpi_cli/mpi_job.h"

#include "cli/arguments.h"

namespace phongrast::mpi_cli {

const char* const kMpiUsage =
    "usage: mpirun -np P phongrast-mpi SCENE [options]\n"
    "\n"
    "Renders SCENE (as `phongrast render` takes it) on P ranks: each renders its\n"
    "share of the triangles, the frames are composited by depth and ids (binary\n"
    "swap) and rank 0 writes the images, byte for byte those of `phongrast render`.\n"
    "\n"
    "  --size WxH             image size (default 1920x1080)\n"
    "  --shading flat|gouraud|phong   override every mesh's shading\n"
    "  -o, --output FILE      colour image (default render.png)\n"
    "  --depth FILE           window depth image (.exr, .tif, .png ...)\n"
    "  --ids FILE             triangle and object ids (.tif or .exr)\n"
    "  --frames N             render N times and report the median times\n"
    "  --stats                compositing figures, triangles held and peak memory per\n"
    "                         rank as JSON on stdout (rank 0)\n"
    "  --threads N, --tile WxH|auto, --isa ISA, --cull none|back|front, --linear\n"
    "  --max-triangles N, --max-memory BYTES, --allow-any-path\n";

MpiJob parseMpiJob(const std::vector<std::string>& args)
{
    using cli::UsageError;
    MpiJob job;
    std::string output = "render.png", depthOutput, idOutput;
    bool haveScene = false;
    cli::ArgumentCursor cursor(args);
    while (!cursor.done()) {
        const std::string arg = cursor.next();
        if (arg == "--size") {
            const auto [w, h] = cli::parseSize(arg, cursor.value(arg), 1, kMaxImageSide);
            job.options.width = w;
            job.options.height = h;
        } else if (arg == "--shading") {
            const std::string text = cursor.value(arg);
            if (text == "flat") job.options.shading = Shading::Flat;
            else if (text == "gouraud") job.options.shading = Shading::Gouraud;
            else if (text == "phong") job.options.shading = Shading::Phong;
            else throw UsageError("--shading: '" + text + "' is not flat, gouraud or phong");
        } else if (arg == "-o" || arg == "--output") output = cursor.value(arg);
        else if (arg == "--depth") depthOutput = cursor.value(arg);
        else if (arg == "--ids") idOutput = cursor.value(arg);
        else if (arg == "--frames") job.frames = cli::parseInt(arg, cursor.value(arg), 1, 100000);
        else if (arg == "--stats") {
            if (cursor.hasInlineValue()) throw UsageError("--stats takes no value");
            job.stats = true;
        } else if (arg == "--threads") job.options.threads = cli::parseInt(arg, cursor.value(arg), 1, kMaxThreads);
        else if (arg == "--tile") {
            const auto [w, h] = cli::parseTile(cursor.value(arg));
            job.options.tileWidth = w;
            job.options.tileHeight = h;
        } else if (arg == "--isa") job.options.isa = cli::parseIsaOption(cursor.value(arg));
        else if (arg == "--cull") job.options.cull = cli::parseCull(cursor.value(arg));
        else if (arg == "--linear") {
            if (cursor.hasInlineValue()) throw UsageError("--linear takes no value");
            job.options.interpolation = Interpolation::Linear;
        } else if (cli::parseLoadOption(cursor, arg, job.load)) continue;
        else if (!arg.empty() && arg[0] == '-') throw UsageError("unknown option '" + arg + "'");
        else if (!haveScene) {
            job.scene = arg;
            haveScene = true;
        } else throw UsageError("unexpected argument '" + arg + "'");
    }
    if (!haveScene) throw UsageError("phongrast-mpi needs a SCENE (a .json, .obj, .ply, .gltf file or sphere:N, torus:N, quads:K)");
    job.outputs.color = cli::FramePattern::parse("-o", output);
    if (!depthOutput.empty()) job.outputs.depth = cli::FramePattern::parse("--depth", depthOutput);
    if (!idOutput.empty()) job.outputs.ids = cli::FramePattern::parse("--ids", idOutput);
    job.outputs.checkNames(1, "");
    return job;
}

} // namespace phongrast::mpi_cli

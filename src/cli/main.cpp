// phongrast command line: a thin client of the library.
//
//   phongrast                      render the built-in demo scene
//   phongrast render SCENE [...]   render a scene file, mesh file or procedural scene
//   phongrast pick SCENE --at X,Y  what is under a pixel
//   phongrast view SCENE           a window to turn it in (src/viewer/)
#include "cli/commands.h"
#include "viewer/viewer.h"

#include "phongrast/error.h"
#include "phongrast/version.h"

#include <csignal>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

int main(int argc, char** argv)
{
    // Past a file-size limit (ulimit -f) a write then fails with EFBIG, which
    // image_io reports and cleans up after, instead of SIGXFSZ killing the
    // process and leaving its temporary file behind.
    std::signal(SIGXFSZ, SIG_IGN);
    std::vector<std::string> args(argv + 1, argv + argc);
    for (const std::string& a : args) {
        if (a == "--help" || a == "-h" || a == "help") {
            std::fputs(phongrast::cli::kUsage, stdout);
            return 0;
        }
        if (a == "--version") {
            std::printf("phongrast %s\n", phongrast::version());
            return 0;
        }
    }
    try {
        if (args.empty()) return phongrast::cli::runDemo({});
        const std::string command = args.front();
        const std::vector<std::string> rest(args.begin() + 1, args.end());
        if (command == "render") return phongrast::cli::runRender(rest);
        if (command == "demo") return phongrast::cli::runDemo(rest);
        if (command == "pick") return phongrast::cli::runPick(rest);
        if (command == "view") return phongrast::viewer::runView(rest);
        std::fprintf(stderr, "phongrast: unknown command '%s'\n\n%s", command.c_str(), phongrast::cli::kUsage);
        return 2;
    } catch (const phongrast::cli::UsageError& e) {
        std::fprintf(stderr, "phongrast: %s\n(see phongrast --help)\n", e.what());
        return 2;
    } catch (const std::bad_alloc&) {
        std::fprintf(stderr, "phongrast: out of memory\n");
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "phongrast: %s\n", e.what());
        return 1;
    }
}

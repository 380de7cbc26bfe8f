#include "cli/load_report.h"

#include <iostream>
#include <map>

namespace phongrast::cli {

Scene loadSceneReported(const std::string& scene, int width, int height, const LoadOptions& options)
{
    std::vector<LoadWarning> warnings;
    LoadOptions o = options;
    o.warnings = &warnings;
    Scene s = loadScene(scene, width, height, o);
    reportWarnings(warnings, std::cerr);
    return s;
}

void reportWarnings(const std::vector<LoadWarning>& warnings, std::ostream& out)
{
    // Kinds in the order they first happened.
    std::map<std::string, std::size_t> kind;
    std::vector<LoadWarning> merged;
    std::vector<std::size_t> files;
    for (const LoadWarning& w : warnings) {
        const auto [it, inserted] = kind.try_emplace(w.feature, merged.size());
        if (inserted) {
            merged.push_back(w);
            files.push_back(1);
        } else {
            merged[it->second].count += w.count;
            ++files[it->second];
        }
    }
    for (std::size_t i = 0; i < merged.size(); ++i) {
        out << "phongrast: warning: " << describe(merged[i]);
        if (files[i] > 1) out << " in " << files[i] << " files";
        out << "\n";
    }
}

} // namespace phongrast::cli

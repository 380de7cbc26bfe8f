#include "scene/load_warnings.h"

#include "phongrast/error.h"

#include <algorithm>
#include <cctype>

namespace phongrast {

std::string describe(const LoadWarning& w)
{
    // A line number follows the file name as in the loaders' errors ("a.obj:12: ..."),
    // a JSON path after a colon and space ("a.gltf: materials[0]: ...").
    const bool isLine = !w.where.empty() && std::all_of(w.where.begin(), w.where.end(), [](char c) {
        return std::isdigit(static_cast<unsigned char>(c)) != 0;
    });
    std::string out = w.file + (isLine ? ":" + w.where + ": " : w.where.empty() ? ": " : ": " + w.where + ": ");
    out += w.feature + ": " + w.message;
    if (w.count > 1) out += " (" + std::to_string(w.count) + " times)";
    return out;
}

void LoadWarnings::add(const std::string& file, const std::string& where, const std::string& feature,
                       const std::string& message)
{
    LoadWarning w{feature, file, where, message, 1};
    if (strict_) throw Error(describe(w) + " (strict loading: warnings are errors)");
    const auto [it, inserted] = index_.try_emplace(file + '\0' + feature, sink_->size());
    if (inserted) sink_->push_back(std::move(w));
    else ++(*sink_)[it->second].count;
}

} // namespace phongrast

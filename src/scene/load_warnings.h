// The loaders' side of LoadWarning (load_scene.h): one place that counts each
// kind of warning once per file and, under LoadOptions::strict, turns the
// first one into an Error, so that no loader decides either on its own.
#pragma once

#include "phongrast/load_scene.h"

#include <string>
#include <unordered_map>
#include <vector>

namespace phongrast {

class LoadWarnings {
public:
    // sink may be null (warnings are then counted here only).
    LoadWarnings(std::vector<LoadWarning>* sink, bool strict) : sink_(sink ? sink : &own_), strict_(strict) {}

    // A warning of this feature in file at where (a line number or a JSON
    // path); a repeat of the feature in the same file only counts. Throws
    // Error under strict.
    void add(const std::string& file, const std::string& where, const std::string& feature, const std::string& message);
    // The same for a line of a text file.
    void addLine(const std::string& file, std::size_t line, const std::string& feature, const std::string& message)
    {
        add(file, std::to_string(line), feature, message);
    }

    const std::vector<LoadWarning>& all() const { return *sink_; }

private:
    std::vector<LoadWarning>* sink_;
    std::vector<LoadWarning> own_;
    bool strict_;
    std::unordered_map<std::string, std::size_t> index_; // file + '\0' + feature -> position in *sink_
};

} // namespace phongrast

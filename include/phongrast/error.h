// phongrast — the one exception type the library throws.
//
// Errors are thrown only at the edges: loaders, scene files, image I/O, option
// parsing and Embree. Kernels never throw. Every message names what was wrong
// and where ("scene.json: byte 120: ...", "mesh.obj:12: ...").
#pragma once

#include "phongrast/export.h"

#include <stdexcept>
#include <string>

namespace phongrast {

class PHONGRAST_API Error : public std::runtime_error {
public:
    explicit Error(const std::string& what) : std::runtime_error(what) {}
};

} // namespace phongrast

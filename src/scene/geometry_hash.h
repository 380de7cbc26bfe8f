// A 64-bit fingerprint of a mesh's geometry (positions, triangles and colours, bit
// for bit), for caches of what is derived from it: equal geometry gives equal
// hashes, and a change anywhere changes the hash except with a chance of
// about 2^-64 (it is not a cryptographic hash: do not use it against an
// adversary). Hashing reads each byte once, far cheaper than deriving
// normals.
#pragma once

#include "phongrast/scene.h"

#include <cstdint>

namespace phongrast {

std::uint64_t geometryHash(const Mesh& mesh);

} // namespace phongrast

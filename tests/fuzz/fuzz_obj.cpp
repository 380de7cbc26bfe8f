// Wavefront OBJ through loadMeshFromMemory (tests/fuzz/README.md).
#include "fuzz_common.h"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    phongrast::fuzz::loadMeshes(std::string(reinterpret_cast<const char*>(data), size), "fuzz.obj");
    return 0;
}

// glTF and GLB through loadMeshFromMemory (tests/fuzz/README.md). The first
// byte chooses the name, so the format: even "fuzz.gltf" (JSON), odd
// "fuzz.glb" (binary container). The resolver answers for "fuzz.bin" with
// the input itself, so external buffers are reached as well as data URIs and
// the GLB's own chunk; any other file does not exist.
#include "fuzz_common.h"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    if (size == 0) return 0;
    const std::string bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
    const phongrast::FileResolver resolver = [&](const std::string& path) {
        if (path != "fuzz.bin") throw phongrast::Error(path + ": no such file");
        return bytes;
    };
    phongrast::fuzz::loadMeshes(bytes, data[0] % 2 ? "fuzz.glb" : "fuzz.gltf", resolver);
    return 0;
}

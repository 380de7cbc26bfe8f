// PLY through loadMeshFromMemory (tests/fuzz/README.md). The first byte
// chooses the encoding, so that mutations of the data reach all three
// without having to find the format line: 0, 1 and 2 (mod 4) put
// "ply\nformat ascii 1.0\n", "... binary_little_endian 1.0\n" or
// "... binary_big_endian 1.0\n" before the rest; 3 passes the rest as it is
// (the magic and format lines fuzzed too).
#include "fuzz_common.h"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    if (size == 0) return 0;
    static const char* const formats[] = {"ascii", "binary_little_endian", "binary_big_endian"};
    const int choice = data[0] % 4;
    const std::string rest(reinterpret_cast<const char*>(data) + 1, size - 1);
    const std::string bytes = choice == 3 ? rest : std::string("ply\nformat ") + formats[choice] + " 1.0\n" + rest;
    phongrast::fuzz::loadMeshes(bytes, "fuzz.ply");
    return 0;
}

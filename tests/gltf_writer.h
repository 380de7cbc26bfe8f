// Small glTF files written by the tests: one buffer (embedded as a data URI,
// or external), accessors and primitives as JSON text.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace phongrast::testing {

inline std::string base64(const std::string& bytes)
{
    static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    std::size_t i = 0;
    for (; i + 2 < bytes.size(); i += 3) {
        const std::uint32_t v = std::uint32_t(std::uint8_t(bytes[i])) << 16 | std::uint32_t(std::uint8_t(bytes[i + 1])) << 8 |
                                std::uint8_t(bytes[i + 2]);
        for (int k = 3; k >= 0; --k) out += table[(v >> (6 * k)) & 63];
    }
    if (i < bytes.size()) {
        const std::uint32_t v = std::uint32_t(std::uint8_t(bytes[i])) << 16 |
                                (i + 1 < bytes.size() ? std::uint32_t(std::uint8_t(bytes[i + 1])) << 8 : 0);
        out += table[(v >> 18) & 63];
        out += table[(v >> 12) & 63];
        out += i + 1 < bytes.size() ? table[(v >> 6) & 63] : '=';
        out += '=';
    }
    return out;
}

template <class T>
void appendBytes(std::string& out, const std::vector<T>& values)
{
    const std::size_t at = out.size();
    out.resize(at + values.size() * sizeof(T));
    if (!values.empty()) std::memcpy(out.data() + at, values.data(), values.size() * sizeof(T));
}

inline std::string dataUri(const std::string& bytes)
{
    return "data:application/octet-stream;base64," + base64(bytes);
}

// A .gltf whose `nodes` nodes all use mesh 0, a triangle strip over 4
// vertices with `indices` byte indices (indices - 2 triangles); node i is
// translated by (i, 0, 0). Everything is embedded: the file is about 40
// bytes per node and 1.4 per index.
inline std::string instancedGltf(int nodes, int indices)
{
    std::string buffer;
    appendBytes(buffer, std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}});
    std::vector<std::uint8_t> strip(static_cast<std::size_t>(indices));
    for (int i = 0; i < indices; ++i) strip[std::size_t(i)] = std::uint8_t(i % 4);
    appendBytes(buffer, strip);
    // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) about
    // operator+ of a literal and a temporary string.
    std::string nodeList, roots;
    for (int i = 0; i < nodes; ++i) {
        if (i > 0) nodeList += ',', roots += ',';
        nodeList.append(R"({"mesh":0,"translation":[)").append(std::to_string(i)).append(",0,0]}");
        roots.append(std::to_string(i));
    }
    return R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [)" + roots + R"(]}], "nodes": [)" + nodeList +
           R"(], "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "mode": 5}]}],
 "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3"},
               {"bufferView": 1, "componentType": 5121, "count": )" +
           std::to_string(indices) + R"(, "type": "SCALAR"}],
 "bufferViews": [{"buffer": 0, "byteLength": 48}, {"buffer": 0, "byteOffset": 48, "byteLength": )" +
           std::to_string(indices) + R"(}],
 "buffers": [{"byteLength": )" + std::to_string(buffer.size()) + R"(, "uri": ")" +
           dataUri(buffer) + R"("}]})";
}

} // namespace phongrast::testing

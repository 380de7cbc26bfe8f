// Small parsers for command-line values; each throws UsageError naming the
// option and the offending text.
#pragma once

#include "cli/commands.h"

#include "phongrast/load_scene.h"
#include "phongrast/render.h"

#include <cstdint>

#include <string>
#include <utility>
#include <vector>

namespace phongrast::cli {

// Walks argv-style arguments: "--name value" and "--name=value" alike.
class ArgumentCursor {
public:
    explicit ArgumentCursor(const std::vector<std::string>& args) : args_(args) {}
    bool done() const { return i_ >= args_.size(); }
    // The next argument; for "--name=value" only "--name" (value kept for value()).
    std::string next();
    // The value of the option just returned by next().
    std::string value(const std::string& option);
    bool hasInlineValue() const { return !inline_.empty() || inlineSet_; }

private:
    const std::vector<std::string>& args_;
    std::size_t i_ = 0;
    std::string inline_;
    bool inlineSet_ = false;
};

int parseInt(const std::string& option, const std::string& text, int lo, int hi);
// A whole number from lo to hi (no sign, no suffix).
std::uint64_t parseCount(const std::string& option, const std::string& text, std::uint64_t lo, std::uint64_t hi);
// A number of bytes, whole, with an optional suffix K, M, G or T (powers of
// 1024, either case, "B" or "iB" after it allowed): "512M", "4G", "1000".
std::uint64_t parseBytes(const std::string& option, const std::string& text);

// --max-triangles N, --max-memory BYTES and --allow-any-path of render and
// pick into options; false when arg is none of them.
bool parseLoadOption(ArgumentCursor& cursor, const std::string& arg, LoadOptions& options);
// --cull's value: none, back or front.
Cull parseCull(const std::string& text);
// --isa's value: scalar, sse4, avx2, avx512 or auto.
Isa parseIsaOption(const std::string& text);
// --tile's value: WxH, both sides multiples of 8 from 8 to kMaxTileSide, or
// auto (0x0: chosen per frame).
std::pair<int, int> parseTile(const std::string& text);
// "1920x1080" -> {1920, 1080}
std::pair<int, int> parseSize(const std::string& option, const std::string& text, int lo, int hi);
// "12.5,40" -> {12.5, 40}; count numbers separated by commas.
std::vector<double> parseNumbers(const std::string& option, const std::string& text, std::size_t count);

} // namespace phongrast::cli

#include "cli/arguments.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace phongrast::cli {

std::string ArgumentCursor::next()
{
    inline_.clear();
    inlineSet_ = false;
    std::string arg = args_[i_++];
    const auto eq = arg.find('=');
    if (arg.rfind("--", 0) == 0 && eq != std::string::npos) {
        inline_ = arg.substr(eq + 1);
        inlineSet_ = true;
        arg.resize(eq);
    }
    return arg;
}

std::string ArgumentCursor::value(const std::string& option)
{
    if (inlineSet_) {
        inlineSet_ = false;
        return inline_;
    }
    if (i_ >= args_.size()) throw UsageError(option + " needs a value");
    return args_[i_++];
}

int parseInt(const std::string& option, const std::string& text, int lo, int hi)
{
    errno = 0;
    char* end = nullptr;
    const long v = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || *end != '\0' || errno == ERANGE || v < lo || v > hi)
        throw UsageError(option + ": '" + text + "' is not a whole number from " + std::to_string(lo) +
                         " to " + std::to_string(hi));
    return int(v);
}

std::uint64_t parseCount(const std::string& option, const std::string& text, std::uint64_t lo, std::uint64_t hi)
{
    errno = 0;
    char* end = nullptr;
    const bool digits = !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
    const unsigned long long v = digits ? std::strtoull(text.c_str(), &end, 10) : 0;
    if (!digits || errno == ERANGE || v < lo || v > hi)
        throw UsageError(option + ": '" + text + "' is not a whole number from " + std::to_string(lo) + " to " +
                         std::to_string(hi));
    return v;
}

std::uint64_t parseBytes(const std::string& option, const std::string& text)
{
    const auto bad = [&] {
        return UsageError(option + ": '" + text + "' is not a number of bytes (a whole number, optionally followed by K, "
                                                  "M, G or T for powers of 1024: 512M, 4G)");
    };
    const std::size_t digits = text.find_first_not_of("0123456789");
    if (digits == 0 || text.empty()) throw bad();
    std::string suffix = digits == std::string::npos ? "" : text.substr(digits);
    for (char& c : suffix) c = char(std::toupper(static_cast<unsigned char>(c)));
    int shift = 0;
    if (!suffix.empty()) {
        const std::string units = "KMGT";
        const std::size_t unit = units.find(suffix[0]);
        const std::string rest = suffix.substr(1);
        if (unit == std::string::npos || !(rest.empty() || rest == "B" || rest == "IB")) throw bad();
        shift = 10 * int(unit + 1);
    } else if (digits != std::string::npos) {
        throw bad();
    }
    errno = 0;
    const unsigned long long v = std::strtoull(text.substr(0, digits).c_str(), nullptr, 10);
    if (errno == ERANGE || v == 0 || v > (~0ULL >> shift))
        throw UsageError(option + ": '" + text + "' is not a number of bytes from 1 to 2^64 - 1");
    return std::uint64_t(v) << shift;
}

bool parseLoadOption(ArgumentCursor& cursor, const std::string& arg, LoadOptions& options)
{
    if (arg == "--max-triangles") options.limits.maxTriangles = parseCount(arg, cursor.value(arg), 1, ~0ULL);
    else if (arg == "--max-memory") options.limits.maxBytes = parseBytes(arg, cursor.value(arg));
    else if (arg == "--allow-any-path") {
        if (cursor.hasInlineValue()) throw UsageError(arg + " takes no value");
        options.allowAnyPath = true;
    } else if (arg == "--strict") {
        if (cursor.hasInlineValue()) throw UsageError(arg + " takes no value");
        options.strict = true;
    } else if (arg == "--gltf-camera") {
        const std::string v = cursor.value(arg);
        options.gltfCamera = v == "quick-look" ? LoadOptions::kQuickLookCamera : int(parseCount(arg, v, 0, 1'000'000'000));
    } else return false;
    return true;
}

Cull parseCull(const std::string& text)
{
    if (text == "none") return Cull::None;
    if (text == "back") return Cull::Back;
    if (text == "front") return Cull::Front;
    throw UsageError("--cull: '" + text + "' is not none, back or front");
}

Isa parseIsaOption(const std::string& text)
{
    const auto isa = parseIsa(text);
    if (!isa) throw UsageError("--isa: '" + text + "' is not scalar, sse4, avx2, avx512 or auto");
    return *isa;
}

std::pair<int, int> parseTile(const std::string& text)
{
    if (text == "auto") return {0, 0};
    const auto size = parseSize("--tile", text, 8, kMaxTileSide);
    if (size.first % 8 || size.second % 8) throw UsageError("--tile: both sides must be multiples of 8");
    return size;
}

std::pair<int, int> parseSize(const std::string& option, const std::string& text, int lo, int hi)
{
    const auto x = text.find('x');
    if (x == std::string::npos || x == 0 || x + 1 == text.size())
        throw UsageError(option + ": '" + text + "' is not WIDTHxHEIGHT (e.g. 1920x1080)");
    // Each side's error quotes the whole value: "'3xy' is not..." alone would not say which side.
    const auto side = [&](const std::string& part, const char* name) {
        try {
            return parseInt(option, part, lo, hi);
        } catch (const UsageError&) {
            throw UsageError(option + ": the " + name + " in '" + text + "' is not a whole number from " +
                             std::to_string(lo) + " to " + std::to_string(hi));
        }
    };
    return {side(text.substr(0, x), "width"), side(text.substr(x + 1), "height")};
}

std::vector<double> parseNumbers(const std::string& option, const std::string& text, std::size_t count)
{
    std::vector<double> out;
    std::size_t start = 0;
    while (start <= text.size()) {
        const auto comma = text.find(',', start);
        const std::string part = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        char* end = nullptr;
        const double v = std::strtod(part.c_str(), &end);
        if (part.empty() || *end != '\0' || !std::isfinite(v))
            throw UsageError(option + ": '" + text + "' needs " + std::to_string(count) + " finite numbers separated by commas");
        out.push_back(v);
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    if (out.size() != count)
        throw UsageError(option + ": '" + text + "' needs " + std::to_string(count) + " numbers separated by commas");
    return out;
}

} // namespace phongrast::cli

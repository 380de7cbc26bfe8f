// What the mesh and scene loaders share: reading a whole file under a size
// limit, walking it line by line, splitting and parsing numbers exactly,
// turning them into floats and unit vectors, and the hard limits that keep
// absurd input from exhausting memory.
//
// Conventions:
// - Lines count from 1; byte offsets count from 0 at the start of the file.
// - Error messages read "path:LINE: what" for text and "path: byte N: what"
//   for binary data (see lineError / byteError), so every loader reports
//   positions the same way.
// - Number parsing is locale-independent (std::from_chars) and rejects
//   trailing garbage; "nan" and "inf" parse, so callers check finiteness where
//   a value is used.
#pragma once

#include <glm/glm.hpp>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace phongrast {

// Hard limits for every loader. 100M vertices are 1.2 GB of positions alone;
// anything beyond is a corrupt count or a file this renderer cannot hold.
constexpr std::size_t kMaxLoadedVertices = 100'000'000;
constexpr std::size_t kMaxLoadedTriangles = 100'000'000;
// A file beyond 4 GiB is not read at all (text files of 100M vertices are
// about this size).
constexpr std::uintmax_t kMaxFileBytes = std::uintmax_t(4) << 30;

// The whole file as bytes. Throws Error "path: cannot open ...", "path: is not
// a regular file" (a FIFO would block forever, a device never ends) or "path:
// file is larger than ..." . beforeReading, when given, sees the file's size
// before anything is allocated for it (and may throw to refuse it).
std::string readWholeFile(const std::string& path,
                          const std::function<void(std::uintmax_t size)>& beforeReading = nullptr);

// The last component of path ("models/a.obj" -> "a.obj").
std::string fileNameOf(const std::string& path);
// The extension in lower case including the dot (".PLY" -> ".ply"), or "".
std::string lowerExtension(const std::string& path);

[[noreturn]] void throwLineError(const std::string& path, std::size_t line, const std::string& what);
[[noreturn]] void throwByteError(const std::string& path, std::uintmax_t offset, const std::string& what);

// Lines of a text buffer without their "\n" or "\r\n".
class LineCursor {
public:
    explicit LineCursor(std::string_view text, std::size_t firstOffset = 0) : text_(text), pos_(firstOffset) {}

    // Next line into out; false at the end of the text.
    bool next(std::string_view& out);
    std::size_t lineNumber() const { return line_; } // of the line last returned
    std::size_t offset() const { return pos_; }     // where the next line starts

private:
    std::string_view text_;
    std::size_t pos_ = 0;
    std::size_t line_ = 0;
};

// Whitespace-separated tokens of one line.
class TokenCursor {
public:
    explicit TokenCursor(std::string_view line) : rest_(line) {}
    // Next token into out; false when the line has no more.
    bool next(std::string_view& out);
    bool empty() const; // only whitespace left

private:
    std::string_view rest_;
};

std::string_view trimSpace(std::string_view s);

// The statements of an OBJ or MTL file: each line with its '#' comment cut
// off, as its first token (the keyword) and a cursor over the tokens after
// it; lines with no token are skipped.
class StatementCursor {
public:
    explicit StatementCursor(std::string_view text) : lines_(text) {}
    // The next statement into keyword and tokens, and its line (without the
    // comment) into line; false at the end of the text.
    bool next(std::string_view& keyword, TokenCursor& tokens, std::string_view& line);
    std::size_t lineNumber() const { return lines_.lineNumber(); } // of the statement last returned

private:
    LineCursor lines_;
};

// text made safe for an error message: at most maxChars characters, bytes
// outside printable ASCII as \xNN (binary garbage, UTF-16 files).
std::string printable(std::string_view text, std::size_t maxChars = 40);

// JSON nesting: the byte offset of the first '[' or '{' that opens a level
// deeper than maxDepth, or npos. Strings are skipped; syntax is not checked
// (the JSON parser reports that). Parsers that recurse per level, or keep a
// path per open level, are only given text that passes this.
std::size_t jsonNestingBeyond(std::string_view json, std::size_t maxDepth);

// Exact parses of a whole token; false on anything else (garbage, overflow).
bool parseDouble(std::string_view token, double& value);
bool parseInteger(std::string_view token, long long& value);

// v as a float, or NaN when it lies beyond float range: converting such a
// double to float is undefined behaviour in C++. Callers' finiteness checks
// then refuse it.
float toFloatOrNaN(double v);

// v / |v| with the length taken in double: a float's square overflows beyond
// 1.8e19 and vanishes below 1e-19, yet such a vector has a direction. Empty
// when v is zero or not finite.
std::optional<glm::vec3> unitInDouble(const glm::vec3& v);

} // namespace phongrast

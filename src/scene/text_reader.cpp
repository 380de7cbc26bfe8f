#include "scene/text_reader.h"

#include "phongrast/error.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cfloat>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>

namespace phongrast {
namespace {

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v' || c == '\n'; }

} // namespace

std::string readWholeFile(const std::string& path, const std::function<void(std::uintmax_t size)>& beforeReading)
{
    // Opened without blocking, then checked through the descriptor itself:
    // opening a FIFO would block until a writer comes and a device may never
    // end, so only regular files are read (symbolic links to them are fine),
    // and a file swapped in after a check by name cannot slip past it.
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) throw Error(path + ": cannot open: " + std::strerror(errno));
    struct Closer {
        int fd;
        ~Closer() { ::close(fd); }
    } closer{fd};
    struct stat st;
    if (::fstat(fd, &st) != 0) throw Error(path + ": cannot open: " + std::strerror(errno));
    if (S_ISDIR(st.st_mode)) throw Error(path + ": is a directory, not a file");
    if (!S_ISREG(st.st_mode)) throw Error(path + ": is not a regular file");
    if (std::uintmax_t(st.st_size) > kMaxFileBytes)
        throw Error(path + ": file is " + std::to_string(st.st_size) + " bytes, more than the limit of " +
                    std::to_string(kMaxFileBytes));
    if (beforeReading) beforeReading(std::uintmax_t(st.st_size));
    std::string bytes(std::size_t(st.st_size), '\0');
    std::size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::read(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) throw Error(path + ": read error: " + std::strerror(errno));
        if (n == 0) throw Error(path + ": read error: the file shrank while it was read");
        done += std::size_t(n);
    }
    return bytes;
}

std::string fileNameOf(const std::string& path) { return std::filesystem::path(path).filename().string(); }

std::string lowerExtension(const std::string& path)
{
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return ext;
}

void throwLineError(const std::string& path, std::size_t line, const std::string& what)
{
    throw Error(path + ":" + std::to_string(line) + ": " + what);
}

void throwByteError(const std::string& path, std::uintmax_t offset, const std::string& what)
{
    throw Error(path + ": byte " + std::to_string(offset) + ": " + what);
}

bool StatementCursor::next(std::string_view& keyword, TokenCursor& tokens, std::string_view& line)
{
    while (lines_.next(line)) {
        if (const std::size_t hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
        tokens = TokenCursor(line);
        if (tokens.next(keyword)) return true;
    }
    return false;
}

bool LineCursor::next(std::string_view& out)
{
    if (pos_ >= text_.size()) return false;
    const std::size_t end = text_.find('\n', pos_);
    const std::size_t stop = end == std::string_view::npos ? text_.size() : end;
    out = text_.substr(pos_, stop - pos_);
    if (!out.empty() && out.back() == '\r') out.remove_suffix(1);
    pos_ = end == std::string_view::npos ? text_.size() : end + 1;
    ++line_;
    return true;
}

bool TokenCursor::next(std::string_view& out)
{
    std::size_t i = 0;
    while (i < rest_.size() && isSpace(rest_[i])) ++i;
    if (i == rest_.size()) {
        rest_ = {};
        return false;
    }
    std::size_t j = i;
    while (j < rest_.size() && !isSpace(rest_[j])) ++j;
    out = rest_.substr(i, j - i);
    rest_ = rest_.substr(j);
    return true;
}

bool TokenCursor::empty() const
{
    return std::all_of(rest_.begin(), rest_.end(), isSpace);
}

std::string_view trimSpace(std::string_view s)
{
    while (!s.empty() && isSpace(s.front())) s.remove_prefix(1);
    while (!s.empty() && isSpace(s.back())) s.remove_suffix(1);
    return s;
}

std::string printable(std::string_view text, std::size_t maxChars)
{
    static const char* hex = "0123456789abcdef";
    std::string out;
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (i == maxChars) return out + "...";
        const unsigned char c = static_cast<unsigned char>(text[i]);
        if (c >= 0x20 && c < 0x7f) out += char(c);
        else out += std::string("\\x") + hex[c >> 4] + hex[c & 15];
    }
    return out;
}

std::size_t jsonNestingBeyond(std::string_view json, std::size_t maxDepth)
{
    std::size_t depth = 0;
    bool inString = false;
    for (std::size_t i = 0; i < json.size(); ++i) {
        const char c = json[i];
        if (inString) {
            if (c == '\\') ++i; // the escaped character cannot end the string
            else if (c == '"') inString = false;
        } else if (c == '"') {
            inString = true;
        } else if (c == '[' || c == '{') {
            if (++depth > maxDepth) return i;
        } else if ((c == ']' || c == '}') && depth > 0) {
            --depth;
        }
    }
    return std::string_view::npos;
}

bool parseDouble(std::string_view token, double& value)
{
    // from_chars does not take a leading '+', which some exporters write.
    if (token.size() > 1 && token.front() == '+' && token[1] != '-') token.remove_prefix(1);
    if (token.empty()) return false;
    const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    return ec == std::errc() && end == token.data() + token.size();
}

bool parseInteger(std::string_view token, long long& value)
{
    if (token.size() > 1 && token.front() == '+' && token[1] != '-') token.remove_prefix(1);
    if (token.empty()) return false;
    const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    return ec == std::errc() && end == token.data() + token.size();
}

float toFloatOrNaN(double v)
{
    return std::abs(v) <= double(FLT_MAX) ? float(v) : std::numeric_limits<float>::quiet_NaN();
}

std::optional<glm::vec3> unitInDouble(const glm::vec3& v)
{
    const glm::dvec3 d(v);
    const double len = glm::length(d);
    if (!(len > 0.0) || !std::isfinite(len)) return std::nullopt;
    return glm::vec3(d / len);
}

} // namespace phongrast

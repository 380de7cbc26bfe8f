#include "viewer/event_script.h"

#include "viewer/key_bindings.h"

#include "phongrast/error.h"

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace phongrast::viewer {
namespace {

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r'; }

std::vector<std::string_view> words(std::string_view line)
{
    std::vector<std::string_view> out;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && isSpace(line[i])) ++i;
        const std::size_t start = i;
        while (i < line.size() && !isSpace(line[i])) ++i;
        if (i > start) out.push_back(line.substr(start, i - start));
    }
    return out;
}

std::string_view trim(std::string_view s)
{
    while (!s.empty() && isSpace(s.front())) s.remove_prefix(1);
    while (!s.empty() && isSpace(s.back())) s.remove_suffix(1);
    return s;
}

class LineParser {
public:
    LineParser(const std::string& name, int line) : where_(name + ":" + std::to_string(line) + ": ") {}

    [[noreturn]] void fail(const std::string& what) const { throw Error(where_ + what); }

    int number(std::string_view text, const char* what, long lo, long hi) const
    {
        const std::string s(text);
        errno = 0;
        char* end = nullptr;
        const long v = std::strtol(s.c_str(), &end, 10);
        if (s.empty() || *end != '\0' || errno == ERANGE || v < lo || v > hi)
            fail(std::string(what) + " '" + s + "' is not a whole number from " + std::to_string(lo) + " to " +
                 std::to_string(hi));
        return int(v);
    }

    void expectWords(const std::vector<std::string_view>& w, std::size_t n, const char* usage) const
    {
        if (w.size() != n) fail("'" + std::string(w[0]) + "' takes the form '" + usage + "'");
    }

private:
    std::string where_;
};

ScriptStep parseStep(std::string_view line, const std::string& name, int lineNumber)
{
    const LineParser p(name, lineNumber);
    const std::vector<std::string_view> w = words(line);
    ScriptStep step;
    step.line = lineNumber;
    const std::string_view verb = w[0];
    if (verb == "orbit" || verb == "pan") {
        p.expectWords(w, 3, verb == "orbit" ? "orbit DX DY" : "pan DX DY");
        step.kind = verb == "orbit" ? ScriptStep::Kind::Orbit : ScriptStep::Kind::Pan;
        step.x = p.number(w[1], "DX", -100000, 100000);
        step.y = p.number(w[2], "DY", -100000, 100000);
    } else if (verb == "zoom") {
        p.expectWords(w, 2, "zoom N");
        step.kind = ScriptStep::Kind::Zoom;
        step.y = p.number(w[1], "N", -1000, 1000);
    } else if (verb == "key") {
        // A key's name may hold a space ("Keypad +"): the rest of the line.
        std::string_view key = trim(line.substr(line.find("key") + 3));
        if (key.empty()) p.fail("'key' takes the form 'key NAME' or 'key shift+NAME'");
        step.kind = ScriptStep::Kind::Key;
        if (key.size() > 6 && (key.substr(0, 6) == "shift+" || key.substr(0, 6) == "Shift+")) {
            step.shift = true;
            key.remove_prefix(6);
        }
        if (!actionForKey(key, step.shift))
            p.fail("the viewer binds no action to the key '" + std::string(key) + "'" +
                   (step.shift ? " with Shift" : "") + " (phongrast --help lists the keys)");
        step.text = std::string(key);
    } else if (verb == "resize") {
        p.expectWords(w, 3, "resize W H");
        step.kind = ScriptStep::Kind::Resize;
        step.x = p.number(w[1], "W", 1, 16384);
        step.y = p.number(w[2], "H", 1, 16384);
    } else if (verb == "save") {
        const std::string_view path = trim(line.substr(line.find("save") + 4));
        if (path.empty()) p.fail("'save' takes the form 'save PATH'");
        step.kind = ScriptStep::Kind::Save;
        step.text = std::string(path);
    } else if (verb == "quit") {
        p.expectWords(w, 1, "quit");
        step.kind = ScriptStep::Kind::Quit;
    } else {
        p.fail("unknown step '" + std::string(verb) + "' (orbit, pan, zoom, key, resize, save, quit)");
    }
    return step;
}

} // namespace

std::vector<ScriptStep> parseEventScript(std::string_view text, const std::string& name)
{
    if (text.size() > kMaxScriptBytes)
        throw Error(name + ": the script has " + std::to_string(text.size()) + " bytes, more than the " +
                    std::to_string(kMaxScriptBytes) + " a script may hold");
    std::vector<ScriptStep> steps;
    int lineNumber = 0;
    std::size_t start = 0;
    while (start < text.size()) {
        const std::size_t newline = text.find('\n', start);
        std::string_view line = text.substr(start, newline == std::string_view::npos ? std::string_view::npos
                                                                                      : newline - start);
        start = newline == std::string_view::npos ? text.size() : newline + 1;
        ++lineNumber;
        if (line.find('\0') != std::string_view::npos)
            throw Error(name + ":" + std::to_string(lineNumber) + ": a NUL byte (is this a text file?)");
        if (const std::size_t hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
        if (trim(line).empty()) continue;
        if (steps.size() == kMaxScriptSteps)
            throw Error(name + ":" + std::to_string(lineNumber) + ": more than " + std::to_string(kMaxScriptSteps) +
                        " steps");
        steps.push_back(parseStep(trim(line), name, lineNumber));
    }
    return steps;
}

std::vector<ScriptStep> readEventScript(const std::string& path)
{
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) throw Error(path + ": is a directory, not a script");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(path + ": cannot open the script");
    std::string text;
    // One byte past the limit is enough to refuse the file.
    text.resize(kMaxScriptBytes + 1);
    in.read(text.data(), std::streamsize(text.size()));
    text.resize(std::size_t(in.gcount()));
    if (in.bad()) throw Error(path + ": cannot read the script");
    return parseEventScript(text, path);
}

} // namespace phongrast::viewer

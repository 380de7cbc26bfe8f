#include "viewer/render_command.h"

#include <charconv>
#include <cstdio>
#include <cstdlib>

namespace phongrast::viewer {
namespace {

std::string vectorText(const glm::vec3& v) { return floatText(v.x) + "," + floatText(v.y) + "," + floatText(v.z); }

} // namespace

std::string floatText(float v)
{
    // The shortest text that reads back as v through float parsing...
    char buf[64];
    const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
    std::string text(buf, ec == std::errc() ? end : buf);
    // ...and through strtod then float, as the command line reads it (a
    // double rounding there could in principle land on the neighbour). 17
    // digits of the float's value as a double are that value exactly.
    if (text.empty() || float(std::strtod(text.c_str(), nullptr)) != v) {
        std::snprintf(buf, sizeof buf, "%.17g", double(v));
        text = buf;
    }
    return text;
}

std::string shellQuote(const std::string& word)
{
    static const char* const kPlain = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_@%+=:,./-";
    if (!word.empty() && word.find_first_not_of(kPlain) == std::string::npos) return word;
    std::string out = "'";
    for (char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

std::string renderCommandLine(const RenderCommand& c)
{
    std::vector<std::string> words = {"phongrast", "render", c.scene};
    words.insert(words.end(), c.loadArguments.begin(), c.loadArguments.end());
    if (c.camera) {
        const Camera& cam = *c.camera;
        words.insert(words.end(), {"--eye", vectorText(cam.eye), "--target", vectorText(cam.target), "--up",
                                   vectorText(cam.up)});
        if (cam.projection == Projection::Perspective) words.insert(words.end(), {"--fov", floatText(cam.fovyDegrees)});
        words.insert(words.end(), {"--near", floatText(cam.near), "--far", floatText(cam.far)});
    }
    words.insert(words.end(), {"--size", std::to_string(c.width) + "x" + std::to_string(c.height)});
    if (c.settings.shading) words.insert(words.end(), {"--shading", shadingName(c.settings.shading)});
    if (c.settings.cull != Cull::None) words.insert(words.end(), {"--cull", cullName(c.settings.cull)});
    if (c.settings.reference) words.push_back("--reference");
    else words.insert(words.end(), {"--isa", isaName(c.settings.isa), "--threads", std::to_string(c.settings.threads)});
    words.insert(words.end(), {"-o", c.output});
    std::string line;
    for (const std::string& w : words) {
        if (!line.empty()) line += ' ';
        line += shellQuote(w);
    }
    return line;
}

} // namespace phongrast::viewer

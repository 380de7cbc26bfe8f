#include "scene/obj_materials.h"

#include "phongrast/error.h"
#include "scene/quick_look.h"
#include "scene/text_reader.h"

#include <cmath>
#include <optional>
#include <vector>

namespace phongrast {
namespace {

// The rest of a line after its keyword, trimmed: names may hold spaces.
std::string_view restAfter(std::string_view line, std::string_view keyword)
{
    return trimSpace(line.substr(std::size_t(keyword.data() + keyword.size() - line.data())));
}

bool isTextureStatement(std::string_view k)
{
    return k.substr(0, 4) == "map_" || k == "bump" || k == "disp" || k == "decal" || k == "refl" || k == "norm";
}

class MtlParser {
public:
    MtlParser(const std::string& path, LoadWarnings& warnings, ObjMaterials& materials)
        : path_(path), warnings_(warnings), materials_(materials)
    {
    }

    void parse(std::string_view text)
    {
        StatementCursor statements(text);
        std::string_view keyword, line;
        TokenCursor tokens(line);
        while (statements.next(keyword, tokens, line)) {
            line_ = statements.lineNumber();
            if (keyword == "newmtl") {
                finish();
                // An empty name is a name (Blender writes "newmtl " for a
                // material without one, and "usemtl " for its faces).
                name_ = std::string(restAfter(line, keyword));
                current_ = quickLookMaterial();
                hasKa_ = false;
                open_ = true;
                continue;
            }
            if (!open_) fail("'" + printable(keyword) + "' before the first newmtl");
            if (keyword == "Ka") {
                if (colour(tokens, keyword, current_.ka)) hasKa_ = true;
            } else if (keyword == "Kd") colour(tokens, keyword, current_.kd);
            else if (keyword == "Ks") colour(tokens, keyword, current_.ks);
            else if (keyword == "Ke") colour(tokens, keyword, current_.ke);
            else if (keyword == "Ns") {
                const double ns = single(tokens, "Ns", 1e6);
                current_.n = std::max(1.0f, float(ns));
                noHighlight_ = ns == 0;
            }
            else if (keyword == "illum") illum(tokens);
            else if (keyword == "d") opacity(single(tokens, "d", 1.0), 1.0, "d");
            else if (keyword == "Tr") opacity(single(tokens, "Tr", 1.0), 0.0, "Tr");
            else if (isTextureStatement(keyword))
                warn(std::string(keyword) + " texture", "texture maps are not supported, ignored");
            else warn("MTL statement '" + printable(keyword) + "'", "not part of the Phong model, ignored");
        }
        finish();
    }

private:
    [[noreturn]] void fail(const std::string& what) const { throwLineError(path_, line_, what); }
    void warn(const std::string& feature, const std::string& message) { warnings_.addLine(path_, line_, feature, message); }

    double number(std::string_view token, std::string_view what, double max) const
    {
        double v;
        if (!parseDouble(token, v)) fail("bad " + std::string(what) + " value '" + printable(token) + "'");
        if (!std::isfinite(v) || v < 0 || v > max)
            fail(std::string(what) + " value " + printable(token) + " is outside 0 .. " + printable(std::to_string(max)));
        return v;
    }

    double single(TokenCursor& tokens, std::string_view what, double max) const
    {
        std::string_view t;
        if (!tokens.next(t)) fail(std::string(what) + " needs a number");
        const double v = number(t, what, max);
        if (!tokens.empty()) fail(std::string(what) + " has too many numbers");
        return v;
    }

    // "r g b" or one grey number into c; false for a colour we cannot read
    // (spectral, xyz), which is warned about.
    bool colour(TokenCursor& tokens, std::string_view what, glm::vec3& c)
    {
        std::vector<std::string_view> t;
        std::string_view token;
        while (tokens.next(token) && t.size() < 4) t.push_back(token);
        if (!t.empty() && (t[0] == "spectral" || t[0] == "xyz")) {
            warn(std::string(what) + " " + std::string(t[0]), "colours other than RGB are not supported, ignored");
            return false;
        }
        if (t.size() != 1 && t.size() != 3) fail(std::string(what) + " needs 1 or 3 numbers");
        constexpr double kMax = 1e6; // beyond any sensible coefficient, and finite in float
        if (t.size() == 1) c = glm::vec3(float(number(t[0], what, kMax)));
        else c = glm::vec3(float(number(t[0], what, kMax)), float(number(t[1], what, kMax)), float(number(t[2], what, kMax)));
        return true;
    }

    void illum(TokenCursor& tokens)
    {
        const double model = single(tokens, "illum", 10);
        if (model != std::floor(model)) fail("illum needs a whole number from 0 to 10");
        illum_ = int(model);
        if (illum_ > 2) warn("illum " + std::to_string(illum_), "reflection and transparency are not supported; drawn as illum 2");
    }

    void opacity(double value, double opaque, const char* what)
    {
        if (value != opaque) warn(std::string("transparency (") + what + ")", "not supported, drawn opaque");
    }

    void finish()
    {
        if (!open_) return;
        if (!hasKa_) current_.ka = 0.1f * current_.kd;
        if (illum_ == 0 || illum_ == 1 || noHighlight_) current_.ks = glm::vec3(0.0f);
        materials_.try_emplace(name_, current_);
        open_ = false;
        illum_ = 2;
        noHighlight_ = false;
    }

    const std::string& path_;
    LoadWarnings& warnings_;
    ObjMaterials& materials_;
    std::size_t line_ = 0;
    std::string name_;
    Material current_;
    bool hasKa_ = false, open_ = false;
    int illum_ = 2;
    bool noHighlight_ = false; // Ns 0
};

} // namespace

void parseMtl(std::string_view text, const std::string& path, LoadWarnings& warnings, ObjMaterials& materials)
{
    MtlParser(path, warnings, materials).parse(text);
}

void readMaterialLibraries(std::string_view names, const std::string& objPath, std::size_t line, LoadContext& context,
                           ObjMaterials& materials, std::unordered_set<std::string>* alreadyRead)
{
    const std::string what = "line " + std::to_string(line) + ": mtllib";
    // The whole argument as one name first (names with spaces), then each word.
    std::vector<std::string> candidates{std::string(names)};
    {
        TokenCursor tokens(names);
        std::string_view t;
        std::vector<std::string> words;
        while (tokens.next(t)) words.emplace_back(t);
        if (words.size() > 1) candidates.insert(candidates.end(), words.begin(), words.end());
    }
    if (names.empty()) throwLineError(objPath, line, "mtllib needs a file name");
    bool wholeFound = false;
    for (std::size_t i = 0; i < candidates.size(); ++i) {
        if (i > 0 && wholeFound) break;
        // Refused paths and budgets are errors, as for any file a scene reads.
        const std::string path = context.resolvePath(objPath, candidates[i], what);
        if (alreadyRead && alreadyRead->count(path)) {
            if (i == 0) wholeFound = true;
            continue;
        }
        bool budgetRefused = false;
        std::string bytes;
        try {
            bytes = context.readResolved(path, [&](std::uint64_t size) {
                budgetRefused = !context.budget().fits({}, size);
                context.budget().require(objPath + ":" + std::to_string(line) + ": mtllib " + path, {}, size);
            });
        } catch (const Error& e) {
            if (budgetRefused) throw;
            // Only a missing file after the whole name and every word failed.
            if (i == 0 && candidates.size() > 1) continue;
            context.warnings().addLine(objPath, line, "missing mtllib file",
                                       std::string(e.what()) + "; its materials are drawn with the quick-look material");
            continue;
        }
        if (i == 0) wholeFound = true;
        if (alreadyRead) alreadyRead->insert(path);
        const HeldBytes held(context.budget(), bytes.size());
        parseMtl(bytes, path, context.warnings(), materials);
    }
}

} // namespace phongrast

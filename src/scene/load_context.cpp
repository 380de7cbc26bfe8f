#include "scene/load_context.h"

#include "phongrast/error.h"
#include "scene/text_reader.h"

#include <algorithm>
#include <filesystem>
#include <limits>

namespace phongrast {
namespace {

namespace fs = std::filesystem;

constexpr std::uint64_t kAll = std::numeric_limits<std::uint64_t>::max();

// Sums that stop at the largest value instead of wrapping: the budget must
// refuse a count of 2^64 - 1, not take it for a small one.
std::uint64_t sum(std::uint64_t a, std::uint64_t b) { return a > kAll - b ? kAll : a + b; }

std::uint64_t bytesOf(const GeometryCount& c)
{
    const std::uint64_t elements = sum(sum(c.vertices, c.normals), c.triangles);
    return elements > kAll / 12 ? kAll : 12 * elements;
}

std::string n(std::uint64_t v) { return std::to_string(v); }

// p with "." and ".." resolved and no trailing separator.
fs::path tidy(const fs::path& p)
{
    fs::path t = p.lexically_normal();
    if (t.has_relative_path() && t.filename().empty()) t = t.parent_path();
    return t;
}

// Whether path lies in dir (or is dir), both taken through every symbolic
// link that exists (weakly_canonical: the part of a path that does not exist
// is only normalised). Both made absolute first: weakly_canonical leaves a
// relative path of which nothing exists relative ("a.mtl" beside a file
// named without its directory), which would then never lie in the
// (absolute) directory.
bool insideOnDisk(const fs::path& path, const fs::path& dir)
{
    std::error_code ec;
    const fs::path base = tidy(fs::weakly_canonical(fs::absolute(dir.empty() ? fs::path(".") : dir, ec), ec));
    if (ec) return false;
    const fs::path target = tidy(fs::weakly_canonical(fs::absolute(path.empty() ? fs::path(".") : path, ec), ec));
    if (ec) return false;
    auto b = base.begin(), t = target.begin();
    for (; b != base.end(); ++b, ++t)
        if (t == target.end() || *b != *t) return false;
    return true;
}

} // namespace

bool LoadBudget::fits(const GeometryCount& more, std::uint64_t moreBytesHeld) const
{
    return sum(made_.triangles, more.triangles) <= limits_.maxTriangles &&
           sum(made_.vertices, more.vertices) <= limits_.maxVertices &&
           sum(sum(bytesOf(made_), bytesOf(more)), sum(held_, moreBytesHeld)) <= limits_.maxBytes;
}

void LoadBudget::refuse(const std::string& source, const GeometryCount& more, std::uint64_t moreBytesHeld) const
{
    const std::uint64_t triangles = sum(made_.triangles, more.triangles);
    const std::uint64_t vertices = sum(made_.vertices, more.vertices);
    std::string what;
    if (triangles > limits_.maxTriangles)
        what = n(more.triangles) + " triangles would bring the scene to " + n(triangles) + ", beyond its budget of " +
               n(limits_.maxTriangles) + " triangles (LoadLimits::maxTriangles, --max-triangles)";
    else if (vertices > limits_.maxVertices)
        what = n(more.vertices) + " vertices would bring the scene to " + n(vertices) + ", beyond its budget of " +
               n(limits_.maxVertices) + " vertices (LoadLimits::maxVertices)";
    else {
        const std::uint64_t geometry = bytesOf(more);
        const std::uint64_t total = sum(sum(bytesOf(made_), geometry), sum(held_, moreBytesHeld));
        what = (moreBytesHeld > 0 ? "a file of " + n(moreBytesHeld) + " bytes" : n(geometry) + " bytes of geometry") +
               " would bring the scene's memory to " + n(total) + " bytes, beyond its budget of " +
               n(limits_.maxBytes) + " bytes (LoadLimits::maxBytes, --max-memory)";
    }
    throw Error(source + ": " + what);
}

std::string LoadContext::readTop(const std::string& path)
{
    return readWholeFile(path, [&](std::uintmax_t size) { budget_.require(path, {}, size); });
}

std::string LoadContext::resolvePath(const std::string& referrer, const std::string& reference,
                                     const std::string& what) const
{
    // Appended, not "\"" + ...: GCC 12 warns falsely (-Wrestrict) about
    // operator+ of a literal and a temporary.
    std::string quoted(1, '"');
    quoted.append(printable(reference, 512)).push_back('"'); // a path in full, but not a megabyte of one
    const auto refuse = [&](const std::string& why) {
        throw Error(referrer + ": " + what + ": " + quoted + " " + why +
                    " (refused; LoadOptions::allowAnyPath or --allow-any-path allows it)");
    };
    if (reference.empty()) throw Error(referrer + ": " + what + ": the path is empty");
    // A NUL would end the path the operating system sees early: another file.
    if (reference.find('\0') != std::string::npos) throw Error(referrer + ": " + what + ": " + quoted + " contains a NUL byte");
    const fs::path ref(reference);
    const fs::path dir = fs::path(referrer).parent_path();
    const fs::path joined = (ref.has_root_directory() ? ref : dir / ref).lexically_normal();
    if (!options_.allowAnyPath) {
        if (ref.has_root_directory()) refuse("is an absolute path");
        const fs::path relative = ref.lexically_normal();
        if (!relative.empty() && *relative.begin() == "..") refuse("climbs out of the directory of " + referrer);
        if (!inMemory_ && !insideOnDisk(joined, dir))
            refuse("leads out of the directory of " + referrer + " through a symbolic link");
    }
    return joined.string();
}

std::string LoadContext::readResolved(const std::string& path, const std::function<void(std::uint64_t size)>& checkSize)
{
    if (!inMemory_) return readWholeFile(path, [&](std::uintmax_t size) { checkSize(size); });
    if (!resolver_) throw Error(path + ": no FileResolver was given, so a file in memory cannot name other files");
    std::string bytes = resolver_(path);
    checkSize(bytes.size());
    return bytes;
}

ReferencedFile LoadContext::readReferenced(const std::string& referrer, const std::string& reference,
                                           const std::string& what)
{
    ReferencedFile file;
    file.path = resolvePath(referrer, reference, what);
    try {
        file.bytes = readResolved(file.path, [&](std::uint64_t size) { budget_.require(file.path, {}, size); });
    } catch (const Error& e) {
        throw Error(referrer + ": " + what + ": " + e.what());
    }
    return file;
}

bool isMeshFileName(const std::string& name)
{
    const std::string ext = lowerExtension(name);
    return ext == ".obj" || ext == ".ply" || ext == ".gltf" || ext == ".glb";
}

} // namespace phongrast

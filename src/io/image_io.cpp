#include "io/image_io.h"

#include "phongrast/error.h"

#include <OpenImageIO/imageio.h>

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace phongrast {
namespace {

std::string lowerExtension(const std::string& path)
{
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return ext;
}

bool hasFloat(const std::string& ext) { return ext == ".exr" || ext == ".hdr" || ext == ".pfm" || ext == ".tif" || ext == ".tiff"; }

// The hidden temporary beside `path` that a write goes through, with the same
// extension (OpenImageIO picks the format from it).
std::string temporaryPath(const std::string& path)
{
    const std::filesystem::path target(path);
    // Built by appends: GCC 12 warns (-Wrestrict, a false positive) on "." + std::string&&.
    std::string name = ".";
    name += target.stem().string();
    name += ".tmp" + std::to_string(::getpid());
    name += target.extension().string();
    return (target.parent_path() / name).string();
}

// What a kind of image is written as.
OIIO::ImageSpec specFor(const std::string& path, ImageKind kind, int width, int height)
{
    const bool floats = hasFloat(lowerExtension(path));
    switch (kind) {
    case ImageKind::Color: return OIIO::ImageSpec(width, height, 3, floats ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8);
    case ImageKind::Depth: return OIIO::ImageSpec(width, height, 1, floats ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT16);
    case ImageKind::Ids: break;
    }
    OIIO::ImageSpec spec(width, height, 2, OIIO::TypeDesc::UINT32);
    spec.channelnames = {"triangle", "object"};
    return spec;
}

// Opens `temp` for writing in `path`'s format. Throws naming `path` when the
// format has no writer, refuses the spec (channel count, size) or would store
// depth or ids in a narrower type than asked (a .jpg keeps 8 bits of the
// 16-bit depth, a .fits makes it signed): such a file would be corrupt.
std::unique_ptr<OIIO::ImageOutput> openOutput(const std::string& path, const std::string& temp,
                                              const OIIO::ImageSpec& spec, ImageKind kind)
{
    auto out = OIIO::ImageOutput::create(path);
    if (!out) throw Error(path + ": cannot write this image format (" + OIIO::geterror() + ")");
    if (!out->open(temp, spec)) {
        const std::string why = out->geterror();
        std::remove(temp.c_str()); // some writers leave an empty file when open fails
        throw Error(path + ": cannot write this image: " + why);
    }
    if (kind != ImageKind::Color && out->spec().format != spec.format) {
        const std::string stored = out->spec().format.c_str();
        out->close();
        std::remove(temp.c_str());
        throw Error(path + ": this format would store the " + (kind == ImageKind::Depth ? "depth" : "ids") + " as " +
                    stored + ", not " + spec.format.c_str() +
                    (kind == ImageKind::Depth ? ": use .png, .tif or .exr" : ": use .tif, .tiff or .exr"));
    }
    return out;
}

// Writes through a temporary file, then renames it over the target.
void writeAtomically(const std::string& path, ImageKind kind, const OIIO::ImageSpec& spec, const void* pixels)
{
    const std::string temp = temporaryPath(path);
    auto out = openOutput(path, temp, spec, kind);
    const bool ok = out->write_image(spec.format, pixels) && out->close();
    if (!ok) {
        const std::string why = out->geterror();
        std::remove(temp.c_str());
        throw Error(path + ": write failed: " + why);
    }
    std::error_code ec;
    std::filesystem::rename(temp, path, ec);
    if (ec) {
        std::remove(temp.c_str());
        throw Error(path + ": cannot move the written image into place: " + ec.message());
    }
}

void requireIdFormat(const std::string& path)
{
    const std::string ext = lowerExtension(path);
    if (ext != ".tif" && ext != ".tiff" && ext != ".exr")
        throw Error(path + ": id images need 32-bit integers: use .tif, .tiff or .exr");
}

} // namespace

void checkImageOutput(const std::string& path, ImageKind kind)
{
    if (kind == ImageKind::Ids) requireIdFormat(path);
    if (!OIIO::ImageOutput::create(path)) throw Error(path + ": cannot write this image format (" + OIIO::geterror() + ")");
    const std::filesystem::path target(path);
    const std::filesystem::path parent = target.parent_path();
    if (!parent.empty() && !std::filesystem::is_directory(parent))
        throw Error(path + ": the directory " + parent.string() + " does not exist");
    if (std::filesystem::is_directory(target)) throw Error(path + ": is a directory");
    // A real write of a 1x1 image of this kind to the temporary name: it
    // finds an unwritable directory and a format that cannot hold this kind
    // of image before the caller spends time rendering.
    const std::string temp = temporaryPath(path);
    // Created here, not found: a symbolic link planted at the (predictable)
    // temporary name is refused instead of followed.
    const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd < 0) throw Error(path + ": cannot create a file in " + (parent.empty() ? std::string(".") : parent.string()) +
                            ": " + std::strerror(errno));
    ::close(fd);
    const OIIO::ImageSpec spec = specFor(path, kind, 1, 1);
    auto out = openOutput(path, temp, spec, kind);
    const std::vector<unsigned char> zero(spec.pixel_bytes(), 0);
    const bool ok = out->write_image(spec.format, zero.data()) && out->close();
    const std::string why = ok ? "" : out->geterror();
    std::remove(temp.c_str());
    if (!ok) throw Error(path + ": cannot write this image: " + why);
}

void writeColorImage(const Framebuffer& fb, const std::string& path)
{
    const std::string ext = lowerExtension(path);
    if (hasFloat(ext)) {
        writeAtomically(path, ImageKind::Color, specFor(path, ImageKind::Color, fb.width, fb.height), fb.color.data());
        return;
    }
    std::vector<unsigned char> bytes(fb.color.size());
    std::transform(fb.color.begin(), fb.color.end(), bytes.begin(), toByte);
    writeAtomically(path, ImageKind::Color, specFor(path, ImageKind::Color, fb.width, fb.height), bytes.data());
}

void writeDepthImage(const Framebuffer& fb, const std::string& path)
{
    const std::string ext = lowerExtension(path);
    if (hasFloat(ext)) {
        writeAtomically(path, ImageKind::Depth, specFor(path, ImageKind::Depth, fb.width, fb.height), fb.depth.data());
        return;
    }
    std::vector<unsigned short> words(fb.depth.size());
    std::transform(fb.depth.begin(), fb.depth.end(), words.begin(), [](float z) {
        return static_cast<unsigned short>(std::clamp(z, 0.0f, 1.0f) * 65535.0f + 0.5f);
    });
    writeAtomically(path, ImageKind::Depth, specFor(path, ImageKind::Depth, fb.width, fb.height), words.data());
}

void writeIdImage(const Framebuffer& fb, const std::string& path)
{
    requireIdFormat(path);
    std::vector<std::uint32_t> ids(2 * fb.triangleId.size());
    for (std::size_t i = 0; i < fb.triangleId.size(); ++i) {
        ids[2 * i] = fb.triangleId[i];
        ids[2 * i + 1] = fb.objectId[i];
    }
    writeAtomically(path, ImageKind::Ids, specFor(path, ImageKind::Ids, fb.width, fb.height), ids.data());
}

} // namespace phongrast

#include "io/image_io.h"

#include "phongrast/error.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <unistd.h>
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

// Writes through a temporary file with the same extension (OpenImageIO picks
// the format from it), then renames it over the target.
void writeAtomically(const std::string& path, const OIIO::ImageSpec& spec, OIIO::TypeDesc type, const void* pixels)
{
    const std::filesystem::path target(path);
    // Built by appends: GCC 12 warns (-Wrestrict, a false positive) on "." + std::string&&.
    std::string name = ".";
    name += target.stem().string();
    name += ".tmp" + std::to_string(::getpid());
    name += target.extension().string();
    const std::string temp = (target.parent_path() / name).string();
    auto out = OIIO::ImageOutput::create(path);
    if (!out) throw Error(path + ": cannot write this image format (" + OIIO::geterror() + ")");
    if (!out->open(temp, spec)) {
        const std::string why = out->geterror();
        std::remove(temp.c_str());
        throw Error(path + ": cannot open for writing: " + why);
    }
    const bool ok = out->write_image(type, pixels) && out->close();
    if (!ok) {
        const std::string why = out->geterror();
        std::remove(temp.c_str());
        throw Error(path + ": write failed: " + why);
    }
    std::error_code ec;
    std::filesystem::rename(temp, target, ec);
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
    const std::filesystem::path parent = std::filesystem::path(path).parent_path();
    if (!parent.empty() && !std::filesystem::is_directory(parent))
        throw Error(path + ": the directory " + parent.string() + " does not exist");
}

void writeColorImage(const Framebuffer& fb, const std::string& path)
{
    const std::string ext = lowerExtension(path);
    if (hasFloat(ext)) {
        OIIO::ImageSpec spec(fb.width, fb.height, 3, OIIO::TypeDesc::FLOAT);
        writeAtomically(path, spec, OIIO::TypeDesc::FLOAT, fb.color.data());
        return;
    }
    std::vector<unsigned char> bytes(fb.color.size());
    std::transform(fb.color.begin(), fb.color.end(), bytes.begin(), toByte);
    OIIO::ImageSpec spec(fb.width, fb.height, 3, OIIO::TypeDesc::UINT8);
    writeAtomically(path, spec, OIIO::TypeDesc::UINT8, bytes.data());
}

void writeDepthImage(const Framebuffer& fb, const std::string& path)
{
    const std::string ext = lowerExtension(path);
    if (hasFloat(ext)) {
        OIIO::ImageSpec spec(fb.width, fb.height, 1, OIIO::TypeDesc::FLOAT);
        writeAtomically(path, spec, OIIO::TypeDesc::FLOAT, fb.depth.data());
        return;
    }
    std::vector<unsigned short> words(fb.depth.size());
    std::transform(fb.depth.begin(), fb.depth.end(), words.begin(), [](float z) {
        return static_cast<unsigned short>(std::clamp(z, 0.0f, 1.0f) * 65535.0f + 0.5f);
    });
    OIIO::ImageSpec spec(fb.width, fb.height, 1, OIIO::TypeDesc::UINT16);
    writeAtomically(path, spec, OIIO::TypeDesc::UINT16, words.data());
}

void writeIdImage(const Framebuffer& fb, const std::string& path)
{
    requireIdFormat(path);
    std::vector<std::uint32_t> ids(2 * fb.triangleId.size());
    for (std::size_t i = 0; i < fb.triangleId.size(); ++i) {
        ids[2 * i] = fb.triangleId[i];
        ids[2 * i + 1] = fb.objectId[i];
    }
    OIIO::ImageSpec spec(fb.width, fb.height, 2, OIIO::TypeDesc::UINT32);
    spec.channelnames = {"triangle", "object"};
    writeAtomically(path, spec, OIIO::TypeDesc::UINT32, ids.data());
}

} // namespace phongrast

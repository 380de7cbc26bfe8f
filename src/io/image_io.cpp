#include "phongrast/image_io.h"

#include "frame/render_target.h"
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

// Writes through a temporary file, then renames it over the target. pixels
// holds spec.format values, xstride bytes from one pixel to the next and
// ystride from one row to the next (AutoStride: packed).
void writeAtomically(const std::string& path, ImageKind kind, const OIIO::ImageSpec& spec, const void* pixels,
                     OIIO::stride_t xstride = OIIO::AutoStride, OIIO::stride_t ystride = OIIO::AutoStride)
{
    const std::string temp = temporaryPath(path);
    auto out = openOutput(path, temp, spec, kind);
    const bool ok = out->write_image(spec.format, pixels, xstride, ystride) && out->close();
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

PixelFormat colorFormatFor(const std::string& path)
{
    return hasFloat(lowerExtension(path)) ? PixelFormat::RgbFloat : PixelFormat::Rgba8;
}

namespace {

// Row y of a plane.
template <class T> const T* row(const PlaneView& plane, int y)
{
    return reinterpret_cast<const T*>(static_cast<const unsigned char*>(plane.data) + std::size_t(y) * plane.rowBytes);
}

// The plane a writer needs, checked for a width x height frame.
void requirePlane(const char* name, const PlaneView& plane, const RenderTarget& target, int width, int height,
                  const std::string& path)
{
    if (!plane.data) throw Error(path + ": the frame has no " + name + " plane to write");
    validateTarget(target, width, height);
}

} // namespace

void writeColorImage(const RenderTarget& t, int width, int height, const std::string& path)
{
    requirePlane("colour", t.color, t, width, height, path);
    OIIO::ImageSpec spec = specFor(path, ImageKind::Color, width, height);
    const auto rowBytes = OIIO::stride_t(t.color.rowBytes);
    if (t.colorFormat == PixelFormat::RgbFloat) {
        if (spec.format == OIIO::TypeDesc::FLOAT) {
            writeAtomically(path, ImageKind::Color, spec, t.color.data, 3 * sizeof(float), rowBytes);
            return;
        }
        // PHONG_SPEC.md's 8-bit conversion, as the tiles do it for Rgba8.
        std::vector<unsigned char> bytes(3 * std::size_t(width) * std::size_t(height));
        for (int y = 0; y < height; ++y)
            std::transform(row<float>(t.color, y), row<float>(t.color, y) + 3 * width,
                           bytes.begin() + std::ptrdiff_t(3 * std::size_t(width) * std::size_t(y)), toByte);
        writeAtomically(path, ImageKind::Color, spec, bytes.data());
        return;
    }
    // 8-bit pixels: R G B straight from the plane (alpha skipped by the
    // stride); B G R A reordered first. A float file gets them as bytes / 255.
    const PixelLayout8 layout = pixelLayout8(t.colorFormat);
    spec.format = OIIO::TypeDesc::UINT8;
    if (layout.srgb) spec.attribute("oiio:ColorSpace", "sRGB");
    if (layout.offset[0] == 0) {
        writeAtomically(path, ImageKind::Color, spec, t.color.data, 4, rowBytes);
        return;
    }
    std::vector<unsigned char> rgb(3 * std::size_t(width) * std::size_t(height));
    for (int y = 0; y < height; ++y) {
        const unsigned char* in = row<unsigned char>(t.color, y);
        unsigned char* out = rgb.data() + 3 * std::size_t(width) * std::size_t(y);
        for (int x = 0; x < width; ++x, in += 4, out += 3)
            for (int c = 0; c < 3; ++c) out[c] = in[layout.offset[c]];
    }
    writeAtomically(path, ImageKind::Color, spec, rgb.data());
}

void writeDepthImage(const RenderTarget& t, int width, int height, const std::string& path)
{
    requirePlane("depth", t.depth, t, width, height, path);
    const OIIO::ImageSpec spec = specFor(path, ImageKind::Depth, width, height);
    if (spec.format == OIIO::TypeDesc::FLOAT) {
        writeAtomically(path, ImageKind::Depth, spec, t.depth.data, sizeof(float), OIIO::stride_t(t.depth.rowBytes));
        return;
    }
    std::vector<unsigned short> words(std::size_t(width) * std::size_t(height));
    for (int y = 0; y < height; ++y)
        std::transform(row<float>(t.depth, y), row<float>(t.depth, y) + width,
                       words.begin() + std::ptrdiff_t(std::size_t(width) * std::size_t(y)), [](float z) {
                           return static_cast<unsigned short>(std::clamp(z, 0.0f, 1.0f) * 65535.0f + 0.5f);
                       });
    writeAtomically(path, ImageKind::Depth, spec, words.data());
}

void writeIdImage(const RenderTarget& t, int width, int height, const std::string& path)
{
    requireIdFormat(path);
    requirePlane("triangle id", t.triangleIds, t, width, height, path);
    requirePlane("object id", t.objectIds, t, width, height, path);
    std::vector<std::uint32_t> ids(2 * std::size_t(width) * std::size_t(height));
    for (int y = 0; y < height; ++y) {
        const std::uint32_t* triangles = row<std::uint32_t>(t.triangleIds, y);
        const std::uint32_t* objects = row<std::uint32_t>(t.objectIds, y);
        std::uint32_t* out = ids.data() + 2 * std::size_t(width) * std::size_t(y);
        for (int x = 0; x < width; ++x) {
            out[2 * x] = triangles[x];
            out[2 * x + 1] = objects[x];
        }
    }
    writeAtomically(path, ImageKind::Ids, specFor(path, ImageKind::Ids, width, height), ids.data());
}

// A Framebuffer is a target of all four planes; the writers only read it.
void writeColorImage(const Framebuffer& fb, const std::string& path)
{
    writeColorImage(targetOf(const_cast<Framebuffer&>(fb)), fb.width, fb.height, path);
}

void writeDepthImage(const Framebuffer& fb, const std::string& path)
{
    writeDepthImage(targetOf(const_cast<Framebuffer&>(fb)), fb.width, fb.height, path);
}

void writeIdImage(const Framebuffer& fb, const std::string& path)
{
    writeIdImage(targetOf(const_cast<Framebuffer&>(fb)), fb.width, fb.height, path);
}

} // namespace phongrast

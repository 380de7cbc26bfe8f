#include "phongrast/image_io.h"

#include "frame/render_target.h"
#include "io/image_pixels.h"
#include "io/oiio_file_writer.h"
#include "io/png_file.h"
#include "phongrast/error.h"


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
// extension (the writers pick the format from it).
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

bool isPng(const std::string& path) { return lowerExtension(path) == ".png"; }

// What a kind of image is written as (data and strides are the caller's).
ImagePixels pixelsFor(const std::string& path, ImageKind kind, int width, int height)
{
    const bool floats = hasFloat(lowerExtension(path));
    ImagePixels p;
    p.width = width, p.height = height;
    switch (kind) {
    case ImageKind::Color: p.channels = 3, p.type = floats ? PixelType::Float : PixelType::UInt8; break;
    case ImageKind::Depth: p.channels = 1, p.type = floats ? PixelType::Float : PixelType::UInt16; break;
    case ImageKind::Ids: p.channels = 2, p.type = PixelType::UInt32, p.ids = true; break;
    }
    p.pixelBytes = std::ptrdiff_t(std::size_t(p.channels) * bytesOf(p.type));
    p.rowBytes = p.pixelBytes * width;
    return p;
}

// Writes pixels to `temp` in path's format: PNG through libpng, the others
// through OpenImageIO (loaded on first use, oiio_file_writer.h).
void writeFile(const std::string& path, const std::string& temp, const ImagePixels& pixels)
{
    if (isPng(path)) {
        writePng(path, temp, pixels);
        return;
    }
    const std::string why = oiioFileWriter(path).write(path.c_str(), temp.c_str(), pixels);
    if (!why.empty()) throw Error(path + ": " + why);
}

// Writes through a temporary file, then renames it over the target.
void writeAtomically(const std::string& path, const ImagePixels& pixels)
{
    const std::string temp = temporaryPath(path);
    writeFile(path, temp, pixels);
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
    if (!isPng(path)) {
        const std::string why = oiioFileWriter(path).formatError(path.c_str());
        if (!why.empty()) throw Error(path + ": " + why);
    }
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
    ImagePixels pixels = pixelsFor(path, kind, 1, 1);
    const std::vector<unsigned char> zero(std::size_t(pixels.pixelBytes), 0);
    pixels.data = zero.data();
    try {
        writeFile(path, temp, pixels);
    } catch (...) {
        std::remove(temp.c_str());
        throw;
    }
    std::remove(temp.c_str());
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
    ImagePixels pixels = pixelsFor(path, ImageKind::Color, width, height);
    if (t.colorFormat == PixelFormat::RgbFloat) {
        if (pixels.type == PixelType::Float) {
            pixels.data = t.color.data;
            pixels.rowBytes = std::ptrdiff_t(t.color.rowBytes);
            writeAtomically(path, pixels);
            return;
        }
        // PHONG_SPEC.md's 8-bit conversion, as the tiles do it for Rgba8.
        std::vector<unsigned char> bytes(3 * std::size_t(width) * std::size_t(height));
        for (int y = 0; y < height; ++y)
            std::transform(row<float>(t.color, y), row<float>(t.color, y) + 3 * width,
                           bytes.begin() + std::ptrdiff_t(3 * std::size_t(width) * std::size_t(y)), toByte);
        pixels.data = bytes.data();
        writeAtomically(path, pixels);
        return;
    }
    // 8-bit pixels: R G B straight from the plane (alpha skipped by the
    // stride); B G R A reordered first. A float file gets them as bytes / 255.
    const PixelLayout8 layout = pixelLayout8(t.colorFormat);
    pixels.type = PixelType::UInt8;
    pixels.srgb = layout.srgb;
    if (layout.offset[0] == 0) {
        pixels.data = t.color.data;
        pixels.pixelBytes = 4;
        pixels.rowBytes = std::ptrdiff_t(t.color.rowBytes);
        writeAtomically(path, pixels);
        return;
    }
    std::vector<unsigned char> rgb(3 * std::size_t(width) * std::size_t(height));
    for (int y = 0; y < height; ++y) {
        const unsigned char* in = row<unsigned char>(t.color, y);
        unsigned char* out = rgb.data() + 3 * std::size_t(width) * std::size_t(y);
        for (int x = 0; x < width; ++x, in += 4, out += 3)
            for (int c = 0; c < 3; ++c) out[c] = in[layout.offset[c]];
    }
    pixels.pixelBytes = 3;
    pixels.rowBytes = 3 * std::ptrdiff_t(width);
    pixels.data = rgb.data();
    writeAtomically(path, pixels);
}

void writeDepthImage(const RenderTarget& t, int width, int height, const std::string& path)
{
    requirePlane("depth", t.depth, t, width, height, path);
    ImagePixels pixels = pixelsFor(path, ImageKind::Depth, width, height);
    if (pixels.type == PixelType::Float) {
        pixels.data = t.depth.data;
        pixels.rowBytes = std::ptrdiff_t(t.depth.rowBytes);
        writeAtomically(path, pixels);
        return;
    }
    std::vector<unsigned short> words(std::size_t(width) * std::size_t(height));
    for (int y = 0; y < height; ++y)
        std::transform(row<float>(t.depth, y), row<float>(t.depth, y) + width,
                       words.begin() + std::ptrdiff_t(std::size_t(width) * std::size_t(y)), [](float z) {
                           return static_cast<unsigned short>(std::clamp(z, 0.0f, 1.0f) * 65535.0f + 0.5f);
                       });
    pixels.data = words.data();
    writeAtomically(path, pixels);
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
    ImagePixels pixels = pixelsFor(path, ImageKind::Ids, width, height);
    pixels.data = ids.data();
    writeAtomically(path, pixels);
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

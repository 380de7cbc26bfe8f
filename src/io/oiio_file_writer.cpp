// OpenImageIO's writers behind OiioFileWriter: the module phongrast_oiio.so
// of a shared build, or linked into a static one (oiio_file_writer.h).
#include "io/oiio_file_writer.h"

#include <OpenImageIO/imageio.h>

#include <cstdio>
#include <memory>
#include <string>

namespace phongrast {
namespace {

OIIO::TypeDesc typeOf(PixelType type)
{
    switch (type) {
    case PixelType::UInt8: return OIIO::TypeDesc::UINT8;
    case PixelType::UInt16: return OIIO::TypeDesc::UINT16;
    case PixelType::UInt32: return OIIO::TypeDesc::UINT32;
    case PixelType::Float: break;
    }
    return OIIO::TypeDesc::FLOAT;
}

std::string formatError(const char* path)
{
    if (OIIO::ImageOutput::create(path)) return "";
    return std::string("cannot write this image format (") + OIIO::geterror() + ")";
}

std::string write(const char* path, const char* temp, const ImagePixels& pixels)
{
    auto out = OIIO::ImageOutput::create(path);
    if (!out) return std::string("cannot write this image format (") + OIIO::geterror() + ")";
    OIIO::ImageSpec spec(pixels.width, pixels.height, pixels.channels, typeOf(pixels.type));
    if (pixels.ids) spec.channelnames = {"triangle", "object"};
    if (pixels.srgb) spec.attribute("oiio:ColorSpace", "sRGB");
    if (!out->open(temp, spec)) {
        const std::string why = out->geterror();
        std::remove(temp); // some writers leave an empty file when open fails
        return "cannot write this image: " + why;
    }
    // Depth and ids must keep their type (a .jpg keeps 8 bits of the 16-bit
    // depth, a .fits makes it signed); colour may be converted.
    if (pixels.channels != 3 && out->spec().format != spec.format) {
        const std::string stored = out->spec().format.c_str();
        out->close();
        std::remove(temp);
        const bool depth = pixels.channels == 1;
        return std::string("this format would store the ") + (depth ? "depth" : "ids") + " as " + stored + ", not " +
               spec.format.c_str() + (depth ? ": use .png, .tif or .exr" : ": use .tif, .tiff or .exr");
    }
    const bool ok = out->write_image(spec.format, pixels.data, pixels.pixelBytes, pixels.rowBytes) && out->close();
    if (!ok) {
        const std::string why = out->geterror();
        std::remove(temp);
        return "write failed: " + why;
    }
    return "";
}

const OiioFileWriter kWriter{formatError, write};

} // namespace
} // namespace phongrast

extern "C" __attribute__((visibility("default"))) const phongrast::OiioFileWriter* phongrast_oiio_file_writer_v1()
{
    return &phongrast::kWriter;
}

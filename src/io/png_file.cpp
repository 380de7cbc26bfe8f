#include "io/png_file.h"

#include "phongrast/error.h"

#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <vector>

namespace phongrast {
namespace {

// libpng reports errors by longjmp: everything between the setjmp and the
// last libpng call is plain data (no destructor is skipped), and the message
// is copied out here.
struct PngErrors {
    char message[256] = "unknown libpng error";
};

void onError(png_structp png, png_const_charp message)
{
    auto* errors = static_cast<PngErrors*>(png_get_error_ptr(png));
    std::snprintf(errors->message, sizeof errors->message, "%s", message);
    png_longjmp(png, 1);
}

void onWarning(png_structp, png_const_charp) {}

// Writes the rows to file; false with errors.message on failure.
bool encode(std::FILE* file, const ImagePixels& p, png_bytep* rows, PngErrors& errors)
{
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &errors, onError, onWarning);
    if (!png) return false;
    png_infop info = png_create_info_struct(png);
    if (!info) {
        png_destroy_write_struct(&png, nullptr);
        return false;
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        return false;
    }
    png_init_io(png, file);
    const int colorType = p.channels == 3 ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_GRAY;
    png_set_IHDR(png, info, png_uint_32(p.width), png_uint_32(p.height), p.type == PixelType::UInt16 ? 16 : 8,
                 colorType, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    if (p.srgb) png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
    png_write_info(png, info);
    // After png_write_info, as libpng's transformations must be.
    if (p.type == PixelType::UInt16) png_set_swap(png); // ours are little-endian, PNG's big
    if (p.channels == 3 && p.pixelBytes == 4) png_set_filler(png, 0, PNG_FILLER_AFTER); // an RGBx plane's x is dropped
    png_write_image(png, rows);
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    return true;
}

} // namespace

bool pngHolds(const ImagePixels& p)
{
    if (p.type == PixelType::UInt8) return p.channels == 1 || p.channels == 3;
    return p.type == PixelType::UInt16 && p.channels == 1;
}

void writePng(const std::string& path, const std::string& temp, const ImagePixels& p)
{
    if (!pngHolds(p)) throw Error(path + ": PNG cannot hold these pixels");
    const std::ptrdiff_t packed = std::ptrdiff_t(p.channels * bytesOf(p.type));
    // Pixels are packed, or RGB with one byte more (RGBA8 planes): libpng takes nothing else.
    if (p.pixelBytes != packed && !(p.channels == 3 && p.type == PixelType::UInt8 && p.pixelBytes == 4))
        throw Error(path + ": PNG rows must be packed");
    std::vector<png_bytep> rows(std::size_t(p.height));
    for (int y = 0; y < p.height; ++y)
        rows[std::size_t(y)] = const_cast<png_bytep>(static_cast<const png_byte*>(p.data) + std::ptrdiff_t(y) * p.rowBytes);
    std::FILE* file = std::fopen(temp.c_str(), "wb");
    if (!file) throw Error(path + ": cannot write this image: " + std::strerror(errno));
    PngErrors errors;
    const bool encoded = encode(file, p, rows.data(), errors);
    const bool flushed = std::fflush(file) == 0 && !std::ferror(file);
    int writeErrno = errno; // the flush's, when it failed
    const bool closed = std::fclose(file) == 0;
    if (flushed) writeErrno = errno; // else the close's
    if (!encoded || !flushed || !closed) {
        std::remove(temp.c_str());
        throw Error(path + ": write failed: " + (encoded ? std::strerror(writeErrno) : errors.message));
    }
}

} // namespace phongrast

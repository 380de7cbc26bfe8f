// Writing framebuffers to image files through OpenImageIO. The format comes
// from the file extension. Files are written to a temporary name beside the
// target and renamed into place, so a failed write never leaves a corrupt file.
#pragma once

#include "phongrast/render.h"

#include <string>

namespace phongrast {

// 8-bit formats get round(clamp(c, 0, 1) 255) per channel; float formats
// (.exr, .hdr, .pfm, .tif) keep the unclamped linear values.
void writeColorImage(const Framebuffer& fb, const std::string& path);
// Window depth in [0, 1] (1 = far and background): float where the format has
// it, else 16-bit; a format that would narrow it (.jpg, .bmp, .fits) is an Error.
void writeDepthImage(const Framebuffer& fb, const std::string& path);
// Two 32-bit unsigned channels: triangle id + 1 and object id + 1 (0 =
// background). Needs a format with 32-bit integers: .tif, .tiff or .exr.
void writeIdImage(const Framebuffer& fb, const std::string& path);

enum class ImageKind { Color, Depth, Ids };
// Throws Error when `path` cannot be written as that kind of image (unknown
// format, a format without the channels or the pixel type, ids in a format
// without 32-bit integers, a missing or unwritable directory), so a caller
// can refuse before it spends time rendering. It writes and removes a 1x1
// image at the temporary name the write would use.
void checkImageOutput(const std::string& path, ImageKind kind);

// The 8-bit value of one channel: uint8(clamp(c, 0, 1) 255 + 0.5).
inline unsigned char toByte(float c)
{
    const float v = c < 0.0f ? 0.0f : (c > 1.0f ? 1.0f : c);
    return static_cast<unsigned char>(v == v ? v * 255.0f + 0.5f : 0.0f); // NaN -> 0
}

} // namespace phongrast

// phongrast::io — frames to image files (link phongrast::io): PNG through
// libpng, every other format through OpenImageIO, which is loaded only when
// one of them is written. The format comes from the file extension. Files
// are written to a temporary name beside the target and renamed into place,
// so a failed write never leaves a corrupt file.
#pragma once

#include "phongrast/export.h"
#include "phongrast/render.h"

#include <string>

namespace phongrast {

// 8-bit formats get round(clamp(c, 0, 1) 255) per channel; float formats
// (.exr, .hdr, .pfm, .tif) keep the unclamped linear values.
PHONGRAST_API void writeColorImage(const Framebuffer& fb, const std::string& path);
// Window depth in [0, 1] (1 = far and background): float where the format has
// it, else 16-bit; a format that would narrow it (.jpg, .bmp, .fits) is an Error.
PHONGRAST_API void writeDepthImage(const Framebuffer& fb, const std::string& path);
// Two 32-bit unsigned channels: triangle id + 1 and object id + 1 (0 =
// background). Needs a format with 32-bit integers: .tif, .tiff or .exr.
PHONGRAST_API void writeIdImage(const Framebuffer& fb, const std::string& path);

enum class ImageKind { Color, Depth, Ids };
// Throws Error when `path` cannot be written as that kind of image (unknown
// format, a format without the channels or the pixel type, ids in a format
// without 32-bit integers, a missing or unwritable directory), so a caller
// can refuse before it spends time rendering. It writes and removes a 1x1
// image at the temporary name the write would use.
PHONGRAST_API void checkImageOutput(const std::string& path, ImageKind kind);

// The same from the planes of a target that holds a width x height frame (a
// Renderer's output): colour from target.color in its format, depth from
// target.depth, ids from target.triangleIds and target.objectIds (both).
// An 8-bit file of an Rgba8 or Bgra8 plane holds exactly its bytes, which are
// those writeColorImage(fb, ...) writes for the same frame; an sRGB plane's
// bytes are written as they are, and the file is marked sRGB. A plane the
// image needs but the target lacks is an Error.
PHONGRAST_API void writeColorImage(const RenderTarget& target, int width, int height, const std::string& path);
PHONGRAST_API void writeDepthImage(const RenderTarget& target, int width, int height, const std::string& path);
PHONGRAST_API void writeIdImage(const RenderTarget& target, int width, int height, const std::string& path);

// The colour format that loses nothing a colour image at path keeps: RgbFloat
// for the float formats (.exr, .hdr, .pfm, .tif, .tiff), else Rgba8.
PHONGRAST_API PixelFormat colorFormatFor(const std::string& path);

} // namespace phongrast

// PNG files through libpng: 8-bit grey or RGB, and 16-bit grey (depth).
// PNG is the default image format, so it is written without OpenImageIO
// (oiio_file_writer.h says why).
#pragma once

#include "io/image_pixels.h"

#include <string>

namespace phongrast {

// Whether a PNG holds pixels of this shape (channels 1 or 3, 8-bit, or one
// 16-bit channel).
bool pngHolds(const ImagePixels& pixels);

// Writes pixels to the new file `temp` as a PNG (path names it in the
// messages). Throws Error on failure, with `temp` removed.
void writePng(const std::string& path, const std::string& temp, const ImagePixels& pixels);

} // namespace phongrast

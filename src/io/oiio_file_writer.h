// The image formats other than PNG, written through OpenImageIO.
//
// OpenImageIO is loaded only when one of them is written: Debian's build of
// it brings ~290 shared libraries into the process (OpenVDB, GDAL, Poppler,
// OpenCV, FFmpeg, ...), ~100 MB of resident memory and a few tenths of a
// second of start-up, which a program that writes PNG, or no file at all,
// should not pay. In a shared build the writer is a module of its own,
// <libdir>/phongrast_modules/phongrast_oiio.so beside libphongrast_io, opened on
// first use (oiio_module_loader.cpp); a static build links it in
// (oiio_module_linked.cpp). The module shares nothing with the library but
// this table and ImagePixels, and is built from the same tree: the entry
// point's name carries the table's version.
#pragma once

#include "io/image_pixels.h"

#include <string>

namespace phongrast {

struct OiioFileWriter {
    // "" when OpenImageIO has a writer for path's format (from its
    // extension), else why not.
    std::string (*formatError)(const char* path);
    // Writes pixels to `temp` in path's format (path names it in messages).
    // "" on success, else why it failed; on failure `temp` is removed. A
    // format that would store depth (1 channel) or ids (2) in another type
    // than pixels.type is a failure: the file would be corrupt.
    std::string (*write)(const char* path, const char* temp, const ImagePixels& pixels);
};

// The writer; throws Error naming `forPath` when it cannot be had (the
// module is missing or does not load).
const OiioFileWriter& oiioFileWriter(const std::string& forPath);

} // namespace phongrast

// The module's one exported symbol.
extern "C" const phongrast::OiioFileWriter* phongrast_oiio_file_writer_v1();

// The image files one `render` writes, per frame: colour (-o), window depth
// (--depth), ids (--ids), each named by a FramePattern, and the planes of
// memory the frame is rendered into for them.
#pragma once

#include "cli/frame_pattern.h"

#include "phongrast/render.h"
#include "phongrast/target.h"

#include <cstdint>

namespace phongrast::cli {

struct RenderOutputs {
    FramePattern color;
    FramePattern depth, ids; // text() empty when not asked for

    bool wantsDepth() const { return !depth.text().empty(); }
    bool wantsIds() const { return !ids.text().empty(); }

    // For a run of `images` frames (UsageError otherwise): with more than one,
    // every output has a frame number; no two outputs name the same file in
    // any frame (the second would silently replace the first).
    void checkNames(int images, const std::string& why) const;
    // Each output's frame-0 file can be written as its kind of image (format,
    // directory), checked before time is spent rendering (Error otherwise).
    void checkWritable() const;
    // Bytes a pixel of the planes below takes.
    std::size_t bytesPerPixel() const;
};

// The planes the outputs need, in memory of their own: -o alone renders the
// colour (8 bits, or floats for a float file format) and nothing else.
struct OutputPlanes {
    ImagePlane<std::uint32_t> color8;
    ImagePlane<float> colorFloat, depth;
    ImagePlane<std::uint32_t> triangleIds, objectIds;
    RenderTarget target;

    OutputPlanes(const RenderOutputs& outputs, int width, int height);
};

// Frame `frame`'s files from the planes. Each goes through a temporary file
// (image_io), so one that fails leaves no partial file; those written before
// it stay.
void writeImages(const OutputPlanes& planes, const RenderOutputs& outputs, int frame, int width, int height);

} // namespace phongrast::cli

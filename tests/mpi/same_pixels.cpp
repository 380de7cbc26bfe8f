// same_pixels A B: exit 0 when two image files hold the same pixels, bit for
// bit in the files' own pixel type (size, channels and type equal too);
// 1, naming the first difference, otherwise. TIFF and EXR files carry the
// time they were written, so two writes of one frame differ as files.
#include <OpenImageIO/imageio.h>

#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

namespace {

bool readPixels(const std::string& path, OIIO::ImageSpec& spec, std::vector<unsigned char>& pixels)
{
    auto in = OIIO::ImageInput::open(path);
    if (!in) {
        std::fprintf(stderr, "same_pixels: %s: %s\n", path.c_str(), OIIO::geterror().c_str());
        return false;
    }
    spec = in->spec();
    pixels.resize(spec.image_bytes(true));
    const bool ok = in->read_image(0, 0, 0, spec.nchannels, spec.format, pixels.data());
    if (!ok) std::fprintf(stderr, "same_pixels: %s: %s\n", path.c_str(), in->geterror().c_str());
    return ok;
}

} // namespace

int main(int argc, char** argv)
{
    if (argc != 3) {
        std::fprintf(stderr, "usage: same_pixels A B\n");
        return 2;
    }
    OIIO::ImageSpec a, b;
    std::vector<unsigned char> pa, pb;
    if (!readPixels(argv[1], a, pa) || !readPixels(argv[2], b, pb)) return 2;
    if (a.width != b.width || a.height != b.height || a.nchannels != b.nchannels || a.format != b.format) {
        std::printf("%s and %s differ in size, channels or pixel type\n", argv[1], argv[2]);
        return 1;
    }
    if (pa.size() != pb.size() || std::memcmp(pa.data(), pb.data(), pa.size()) != 0) {
        std::size_t i = 0;
        while (pa[i] == pb[i]) ++i;
        const std::size_t pixel = i / a.pixel_bytes(true);
        std::printf("%s and %s differ at pixel (%zu, %zu)\n", argv[1], argv[2], pixel % std::size_t(a.width),
                    pixel / std::size_t(a.width));
        return 1;
    }
    return 0;
}

#include "viewer/sdl_window.h"

#include "phongrast/error.h"

#include <SDL.h>

#include <cstdlib>

namespace phongrast::viewer {
namespace {

bool isSet(const char* name)
{
    const char* v = std::getenv(name);
    return v && *v;
}

[[noreturn]] void sdlFailed(const std::string& what)
{
    std::string message = what + ": SDL: " + SDL_GetError();
    if (!isSet("DISPLAY") && !isSet("WAYLAND_DISPLAY"))
        message += " (DISPLAY and WAYLAND_DISPLAY are not set: headless, run the viewer under xvfb-run -a)";
    throw Error(message);
}

} // namespace

void requireDisplay()
{
    // With SDL_VIDEODRIVER set (x11, wayland, dummy, offscreen) the user has
    // chosen; SDL says whether that works.
    if (isSet("SDL_VIDEODRIVER") || isSet("DISPLAY") || isSet("WAYLAND_DISPLAY")) return;
    throw Error("no display: neither DISPLAY nor WAYLAND_DISPLAY is set, so there is nowhere to open the viewer's "
                "window. Headless, run it under a virtual X server (xvfb-run -a phongrast view SCENE --script FILE) "
                "or use `phongrast render`");
}

SdlVideo::SdlVideo()
{
    if (SDL_Init(SDL_INIT_VIDEO) != 0) sdlFailed("cannot start SDL's video");
}

SdlVideo::~SdlVideo() { SDL_Quit(); }

SdlWindow::SdlWindow(const std::string& title, int width, int height)
{
    window_ = SDL_CreateWindow(title.c_str(), SDL_WINDOWPOS_UNDEFINED, SDL_WINDOWPOS_UNDEFINED, width, height,
                               SDL_WINDOW_RESIZABLE | SDL_WINDOW_ALLOW_HIGHDPI);
    if (!window_) sdlFailed("cannot open a window");
    // No vsync: the title's frame time is the frame's, not the display's.
    renderer_ = SDL_CreateRenderer(window_, -1, 0);
    if (!renderer_) {
        SDL_DestroyWindow(window_);
        sdlFailed("cannot draw into the window");
    }
    SDL_RendererInfo info;
    SDL_GetRendererInfo(renderer_, &info);
    sdlFormat_ = 0;
    for (std::uint32_t i = 0; i < info.num_texture_formats && !sdlFormat_; ++i)
        if (info.texture_formats[i] == SDL_PIXELFORMAT_BGRA32 || info.texture_formats[i] == SDL_PIXELFORMAT_RGBA32)
            sdlFormat_ = info.texture_formats[i];
    if (!sdlFormat_) {
        // A 32-bit surface with red in its first byte in memory (ABGR8888 or
        // XBGR8888 on little-endian) takes RGBA8; everything else is taken
        // as the common B G R order.
        int bits = 0;
        std::uint32_t r = 0, g = 0, b = 0, a = 0;
        const bool known = SDL_PixelFormatEnumToMasks(SDL_GetWindowPixelFormat(window_), &bits, &r, &g, &b, &a);
        const std::uint32_t firstByte = SDL_BYTEORDER == SDL_LIL_ENDIAN ? 0x000000ffu : 0xff000000u;
        sdlFormat_ = known && bits == 32 && r == firstByte ? SDL_PIXELFORMAT_RGBA32 : SDL_PIXELFORMAT_BGRA32;
    }
    format_ = sdlFormat_ == SDL_PIXELFORMAT_RGBA32 ? PixelFormat::Rgba8 : PixelFormat::Bgra8;
}

SdlWindow::~SdlWindow()
{
    if (texture_) SDL_DestroyTexture(texture_);
    SDL_DestroyRenderer(renderer_);
    SDL_DestroyWindow(window_);
}

std::pair<int, int> SdlWindow::pixelSize() const
{
    int w = 0, h = 0;
    if (SDL_GetRendererOutputSize(renderer_, &w, &h) != 0) SDL_GetWindowSize(window_, &w, &h);
    return {w, h};
}

std::pair<int, int> SdlWindow::size() const
{
    int w = 0, h = 0;
    SDL_GetWindowSize(window_, &w, &h);
    return {w, h};
}

void SdlWindow::requestSize(int width, int height) { SDL_SetWindowSize(window_, width, height); }

std::uint32_t SdlWindow::id() const { return SDL_GetWindowID(window_); }

RenderTarget SdlWindow::lock(int width, int height)
{
    if (!texture_ || width != textureWidth_ || height != textureHeight_) {
        if (texture_) SDL_DestroyTexture(texture_);
        texture_ = SDL_CreateTexture(renderer_, sdlFormat_, SDL_TEXTUREACCESS_STREAMING, width, height);
        if (!texture_) sdlFailed("cannot make a " + std::to_string(width) + "x" + std::to_string(height) + " texture");
        // Alpha is always 255: the texture is copied, not blended.
        SDL_SetTextureBlendMode(texture_, SDL_BLENDMODE_NONE);
        textureWidth_ = width;
        textureHeight_ = height;
        drawn_ = false;
    }
    void* pixels = nullptr;
    int pitch = 0;
    if (SDL_LockTexture(texture_, nullptr, &pixels, &pitch) != 0) sdlFailed("cannot write the texture");
    locked_ = true;
    RenderTarget target;
    target.colorFormat = format_;
    target.color.data = pixels;
    target.color.rowBytes = std::size_t(pitch);
    target.color.sizeBytes = std::size_t(pitch) * std::size_t(height);
    return target;
}

void SdlWindow::unlock()
{
    if (!locked_) return;
    SDL_UnlockTexture(texture_);
    locked_ = false;
    drawn_ = true;
}

void SdlWindow::present()
{
    SDL_RenderClear(renderer_);
    if (texture_ && drawn_) SDL_RenderCopy(renderer_, texture_, nullptr, nullptr);
    SDL_RenderPresent(renderer_);
}

void SdlWindow::setTitle(const std::string& title) { SDL_SetWindowTitle(window_, title.c_str()); }

std::string SdlWindow::describe() const
{
    SDL_RendererInfo info;
    SDL_GetRendererInfo(renderer_, &info);
    return std::string("SDL renderer '") + info.name + "', " + pixelFormatName(format_) +
           " streaming texture drawn into directly";
}

} // namespace phongrast::viewer

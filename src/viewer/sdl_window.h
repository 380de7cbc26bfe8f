// The viewer's window through SDL2: a resizable window, an SDL renderer and
// one streaming texture that the phongrast Renderer writes into directly.
//
// The texture's format is chosen so that SDL has nothing to convert: the
// first of BGRA8 and RGBA8 (bytes in memory, SDL_PIXELFORMAT_BGRA32 and
// SDL_PIXELFORMAT_RGBA32) that the SDL renderer lists as native, or, for a
// renderer that lists none (SDL's software renderer takes any), the one
// matching the window surface. SDL_LockTexture's pixels and pitch become the
// RenderTarget's colour plane, so a frame is drawn straight into the memory
// SDL uploads or blits from.
#pragma once

#include "phongrast/target.h"

#include <string>
#include <utility>

struct SDL_Window;
struct SDL_Renderer;
struct SDL_Texture;

namespace phongrast::viewer {

// Throws Error when there is no display to open a window on: SDL_VIDEODRIVER
// unset (SDL chooses) and neither DISPLAY nor WAYLAND_DISPLAY set. Checked
// before SDL starts, so that the user reads why in our words.
void requireDisplay();

// SDL's video subsystem for the lifetime of the object (Error when it fails).
class SdlVideo {
public:
    SdlVideo();
    ~SdlVideo();
    SdlVideo(const SdlVideo&) = delete;
    SdlVideo& operator=(const SdlVideo&) = delete;
};

class SdlWindow {
public:
    SdlWindow(const std::string& title, int width, int height); // Error naming SDL's reason
    ~SdlWindow();
    SdlWindow(const SdlWindow&) = delete;
    SdlWindow& operator=(const SdlWindow&) = delete;

    // The drawable size in pixels (on a high-DPI display, more than the
    // window's size in points).
    std::pair<int, int> pixelSize() const;
    std::pair<int, int> size() const; // in points, as requestSize takes it
    void requestSize(int width, int height); // the window manager may refuse or take its time
    std::uint32_t id() const;

    // The texture's pixels as a width x height target (the texture is made
    // again when the size changed); unlock() hands them to SDL.
    RenderTarget lock(int width, int height);
    void unlock();
    // The texture to the window (again, after an expose, without redrawing).
    void present();
    void setTitle(const std::string& title);

    PixelFormat format() const { return format_; }
    std::string describe() const; // "SDL renderer 'opengl', BGRA8 texture"

private:
    SDL_Window* window_ = nullptr;
    SDL_Renderer* renderer_ = nullptr;
    SDL_Texture* texture_ = nullptr;
    int textureWidth_ = 0, textureHeight_ = 0;
    bool locked_ = false, drawn_ = false;
    PixelFormat format_ = PixelFormat::Bgra8;
    std::uint32_t sdlFormat_ = 0;
};

} // namespace phongrast::viewer

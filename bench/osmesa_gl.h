// An OSMesa (Mesa llvmpipe) context and the GL entry points the llvmpipe
// benchmark uses.
//
// Why a loader: libOSMesa exports most GL functions, but not all of them
// (glClipControl is missing in Debian 12's Mesa 22.3), and nothing promises
// which ones. Every entry point beyond OpenGL 1.1 is therefore fetched with
// OSMesaGetProcAddress, so the target links against libOSMesa alone (no
// libGL, no extension loader).
//
// Conventions: GL's window origin is the lower-left corner, so rows read back
// with glReadPixels are bottom row first; readColor() flips them to
// phongrast's top-row-first order.
#pragma once

#include <GL/osmesa.h>
#include <GL/glext.h>

#include <cstdint>
#include <string>
#include <vector>

namespace phongrast::bench {

// OpenGL entry points beyond 1.1, fetched once the context is current.
struct GlFunctions {
    PFNGLGENBUFFERSPROC genBuffers;
    PFNGLBINDBUFFERPROC bindBuffer;
    PFNGLBUFFERDATAPROC bufferData;
    PFNGLDELETEBUFFERSPROC deleteBuffers;
    PFNGLGENVERTEXARRAYSPROC genVertexArrays;
    PFNGLBINDVERTEXARRAYPROC bindVertexArray;
    PFNGLDELETEVERTEXARRAYSPROC deleteVertexArrays;
    PFNGLENABLEVERTEXATTRIBARRAYPROC enableVertexAttribArray;
    PFNGLVERTEXATTRIBPOINTERPROC vertexAttribPointer;
    PFNGLCREATESHADERPROC createShader;
    PFNGLSHADERSOURCEPROC shaderSource;
    PFNGLCOMPILESHADERPROC compileShader;
    PFNGLGETSHADERIVPROC getShaderiv;
    PFNGLGETSHADERINFOLOGPROC getShaderInfoLog;
    PFNGLDELETESHADERPROC deleteShader;
    PFNGLCREATEPROGRAMPROC createProgram;
    PFNGLATTACHSHADERPROC attachShader;
    PFNGLBINDATTRIBLOCATIONPROC bindAttribLocation;
    PFNGLBINDFRAGDATALOCATIONPROC bindFragDataLocation;
    PFNGLLINKPROGRAMPROC linkProgram;
    PFNGLGETPROGRAMIVPROC getProgramiv;
    PFNGLGETPROGRAMINFOLOGPROC getProgramInfoLog;
    PFNGLDELETEPROGRAMPROC deleteProgram;
    PFNGLUSEPROGRAMPROC useProgram;
    PFNGLGETUNIFORMLOCATIONPROC getUniformLocation;
    PFNGLUNIFORM1FPROC uniform1f;
    PFNGLUNIFORM1IPROC uniform1i;
    PFNGLUNIFORM3FVPROC uniform3fv;
    PFNGLUNIFORMMATRIX3FVPROC uniformMatrix3fv;
    PFNGLUNIFORMMATRIX4FVPROC uniformMatrix4fv;
    PFNGLGENFRAMEBUFFERSPROC genFramebuffers;
    PFNGLBINDFRAMEBUFFERPROC bindFramebuffer;
    PFNGLDELETEFRAMEBUFFERSPROC deleteFramebuffers;
    PFNGLFRAMEBUFFERRENDERBUFFERPROC framebufferRenderbuffer;
    PFNGLCHECKFRAMEBUFFERSTATUSPROC checkFramebufferStatus;
    PFNGLGENRENDERBUFFERSPROC genRenderbuffers;
    PFNGLBINDRENDERBUFFERPROC bindRenderbuffer;
    PFNGLRENDERBUFFERSTORAGEPROC renderbufferStorage;
    PFNGLDELETERENDERBUFFERSPROC deleteRenderbuffers;
    PFNGLGETSTRINGIPROC getStringi;
    PFNGLPROVOKINGVERTEXPROC provokingVertex;
    PFNGLCLIPCONTROLPROC clipControl; // null when neither GL 4.5 nor ARB_clip_control
};

// One OSMesa context with a core-profile GL 3.3 or later (Mesa 22 gives 4.5),
// rendering into an offscreen framebuffer
// object of the requested size: RGBA8 colour and 24-bit depth. Rendering to an
// FBO keeps OSMesa from copying its colour buffer into the user buffer at
// every glFinish, which phongrast does not have to do either.
class OsMesaContext {
public:
    // threads: llvmpipe's rasterizer threads (LP_NUM_THREADS), set before the
    // context exists because llvmpipe reads it when its screen is created.
    OsMesaContext(int width, int height, int threads);
    ~OsMesaContext();
    OsMesaContext(const OsMesaContext&) = delete;
    OsMesaContext& operator=(const OsMesaContext&) = delete;

    const GlFunctions& gl() const { return gl_; }
    int width() const { return width_; }
    int height() const { return height_; }
    bool clipControl() const { return gl_.clipControl != nullptr; }
    // GL_RENDERER, GL_VERSION and GL_SHADING_LANGUAGE_VERSION.
    std::string renderer() const;
    std::string version() const;
    std::string glslVersion() const;

    // The FBO's colour as 8-bit RGB, top row first (3 bytes per pixel).
    std::vector<std::uint8_t> readColor() const;

private:
    int width_, height_;
    OSMesaContext context_ = nullptr;
    std::vector<std::uint8_t> defaultBuffer_; // OSMesa's own (unused, 1x1) buffer
    GlFunctions gl_{};
    GLuint framebuffer_ = 0, colorBuffer_ = 0, depthBuffer_ = 0;
};

// Threads of this process whose name starts with "llvmpipe" (its rasterizer
// workers), to confirm that LP_NUM_THREADS took effect.
int countLlvmpipeThreads();

// Throws Error("GL error 0x... after WHAT") when glGetError reports one.
void checkGl(const char* what);

} // namespace phongrast::bench

#include "bench/osmesa_gl.h"

#include "phongrast/error.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <dirent.h>
#include <fstream>

namespace phongrast::bench {
namespace {

template <typename F>
void load(F& f, const char* name, bool required = true)
{
    f = reinterpret_cast<F>(OSMesaGetProcAddress(name));
    if (!f && required) throw Error(std::string("OSMesa: GL entry point ") + name + " not found");
}

void loadFunctions(GlFunctions& gl)
{
    load(gl.genBuffers, "glGenBuffers");
    load(gl.bindBuffer, "glBindBuffer");
    load(gl.bufferData, "glBufferData");
    load(gl.deleteBuffers, "glDeleteBuffers");
    load(gl.genVertexArrays, "glGenVertexArrays");
    load(gl.bindVertexArray, "glBindVertexArray");
    load(gl.deleteVertexArrays, "glDeleteVertexArrays");
    load(gl.enableVertexAttribArray, "glEnableVertexAttribArray");
    load(gl.vertexAttribPointer, "glVertexAttribPointer");
    load(gl.createShader, "glCreateShader");
    load(gl.shaderSource, "glShaderSource");
    load(gl.compileShader, "glCompileShader");
    load(gl.getShaderiv, "glGetShaderiv");
    load(gl.getShaderInfoLog, "glGetShaderInfoLog");
    load(gl.deleteShader, "glDeleteShader");
    load(gl.createProgram, "glCreateProgram");
    load(gl.attachShader, "glAttachShader");
    load(gl.bindAttribLocation, "glBindAttribLocation");
    load(gl.bindFragDataLocation, "glBindFragDataLocation");
    load(gl.linkProgram, "glLinkProgram");
    load(gl.getProgramiv, "glGetProgramiv");
    load(gl.getProgramInfoLog, "glGetProgramInfoLog");
    load(gl.deleteProgram, "glDeleteProgram");
    load(gl.useProgram, "glUseProgram");
    load(gl.getUniformLocation, "glGetUniformLocation");
    load(gl.uniform1f, "glUniform1f");
    load(gl.uniform1i, "glUniform1i");
    load(gl.uniform3fv, "glUniform3fv");
    load(gl.uniformMatrix3fv, "glUniformMatrix3fv");
    load(gl.uniformMatrix4fv, "glUniformMatrix4fv");
    load(gl.genFramebuffers, "glGenFramebuffers");
    load(gl.bindFramebuffer, "glBindFramebuffer");
    load(gl.deleteFramebuffers, "glDeleteFramebuffers");
    load(gl.framebufferRenderbuffer, "glFramebufferRenderbuffer");
    load(gl.checkFramebufferStatus, "glCheckFramebufferStatus");
    load(gl.genRenderbuffers, "glGenRenderbuffers");
    load(gl.bindRenderbuffer, "glBindRenderbuffer");
    load(gl.renderbufferStorage, "glRenderbufferStorage");
    load(gl.deleteRenderbuffers, "glDeleteRenderbuffers");
    load(gl.getStringi, "glGetStringi");
    load(gl.provokingVertex, "glProvokingVertex");
    load(gl.clipControl, "glClipControl", false);
}

bool hasExtension(const GlFunctions& gl, const char* name)
{
    GLint count = 0;
    glGetIntegerv(GL_NUM_EXTENSIONS, &count);
    for (GLint i = 0; i < count; ++i) {
        const GLubyte* e = gl.getStringi(GL_EXTENSIONS, GLuint(i));
        if (e && std::strcmp(reinterpret_cast<const char*>(e), name) == 0) return true;
    }
    return false;
}

std::string glString(GLenum name)
{
    const GLubyte* s = glGetString(name);
    return s ? reinterpret_cast<const char*>(s) : "?";
}

} // namespace

void checkGl(const char* what)
{
    const GLenum e = glGetError();
    if (e != GL_NO_ERROR) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "0x%04x", unsigned(e));
        throw Error(std::string("GL error ") + buf + " after " + what);
    }
}

OsMesaContext::OsMesaContext(int width, int height, int threads) : width_(width), height_(height)
{
    // llvmpipe reads both when its screen is created, i.e. at the first context.
    setenv("LP_NUM_THREADS", std::to_string(threads).c_str(), 1);
    setenv("GALLIUM_DRIVER", "llvmpipe", 0); // softpipe would be chosen only without LLVM

    const int core[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 0,
                        OSMESA_ACCUM_BITS, 0, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                        OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
    context_ = OSMesaCreateContextAttribs(core, nullptr);
    // No compatibility-3.0 fallback: flat shading needs geometry shaders (GL
    // 3.2), and every OSMesa since Mesa 12 offers a core profile.
    if (!context_) throw Error("OSMesa: could not create a GL 3.3 core-profile context");

    defaultBuffer_.assign(4, 0);
    if (!OSMesaMakeCurrent(context_, defaultBuffer_.data(), GL_UNSIGNED_BYTE, 1, 1)) {
        OSMesaDestroyContext(context_);
        throw Error("OSMesa: OSMesaMakeCurrent failed");
    }
    loadFunctions(gl_);
    // glClipControl is core in 4.5; an older context has it only as an extension.
    GLint major = 0, minor = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &major);
    glGetIntegerv(GL_MINOR_VERSION, &minor);
    const bool core45 = major > 4 || (major == 4 && minor >= 5);
    if (gl_.clipControl && !core45 && !hasExtension(gl_, "GL_ARB_clip_control")) gl_.clipControl = nullptr;

    gl_.genRenderbuffers(1, &colorBuffer_);
    gl_.bindRenderbuffer(GL_RENDERBUFFER, colorBuffer_);
    gl_.renderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    gl_.genRenderbuffers(1, &depthBuffer_);
    gl_.bindRenderbuffer(GL_RENDERBUFFER, depthBuffer_);
    gl_.renderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
    gl_.genFramebuffers(1, &framebuffer_);
    gl_.bindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    gl_.framebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colorBuffer_);
    gl_.framebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depthBuffer_);
    const GLenum status = gl_.checkFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) throw Error("OSMesa: offscreen framebuffer incomplete");
    glViewport(0, 0, width, height);
    checkGl("creating the offscreen framebuffer");
}

OsMesaContext::~OsMesaContext()
{
    gl_.deleteFramebuffers(1, &framebuffer_);
    gl_.deleteRenderbuffers(1, &colorBuffer_);
    gl_.deleteRenderbuffers(1, &depthBuffer_);
    OSMesaDestroyContext(context_);
}

std::string OsMesaContext::renderer() const { return glString(GL_RENDERER); }
std::string OsMesaContext::version() const { return glString(GL_VERSION); }
std::string OsMesaContext::glslVersion() const { return glString(GL_SHADING_LANGUAGE_VERSION); }

std::vector<std::uint8_t> OsMesaContext::readColor() const
{
    const std::size_t row = std::size_t(width_) * 3;
    std::vector<std::uint8_t> bottomUp(row * std::size_t(height_));
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width_, height_, GL_RGB, GL_UNSIGNED_BYTE, bottomUp.data());
    checkGl("glReadPixels");
    std::vector<std::uint8_t> topDown(bottomUp.size());
    for (int y = 0; y < height_; ++y)
        std::memcpy(&topDown[std::size_t(y) * row], &bottomUp[std::size_t(height_ - 1 - y) * row], row);
    return topDown;
}

int countLlvmpipeThreads()
{
    DIR* dir = opendir("/proc/self/task");
    if (!dir) return -1;
    int count = 0;
    while (const dirent* entry = readdir(dir)) {
        if (entry->d_name[0] == '.') continue;
        std::ifstream comm(std::string("/proc/self/task/") + entry->d_name + "/comm");
        std::string name;
        std::getline(comm, name);
        if (name.rfind("llvmpipe", 0) == 0) ++count;
    }
    closedir(dir);
    return count;
}

} // namespace phongrast::bench

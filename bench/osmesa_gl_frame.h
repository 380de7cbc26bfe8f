// One phongrast frame drawn by llvmpipe: the meshes of a resolved
// FrameContext uploaded once into static GL buffers, then drawn with the very
// matrices and eye-space lights phongrast uses.
//
// Depth convention: phongrast projects with glm::perspectiveRH_ZO (window
// depth z/w in [0, 1]). With glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE)
// (GL 4.5 / ARB_clip_control, which Mesa 22's llvmpipe has) GL takes the same
// clip coordinates unchanged, so clipFromObject is phongrast's own matrix and
// depth equals phongrast's z/w. Without it, the projection is rebuilt with
// glm::perspectiveRH_NO from the same fovy, aspect, near and far (the same
// image; depth mapped to [-1, 1] then to [0, 1] by the depth range).
//
// State: depth test LESS, depth writes on, no face culling, black clear
// colour (the scene's background), depth cleared to 1.
#pragma once

#include "bench/osmesa_gl.h"
#include "bench/osmesa_shaders.h"
#include "frame/frame_context.h"

#include <memory>
#include <vector>

namespace phongrast::bench {

class GlFrame {
public:
    // frame must outlive this object (its meshes are referenced, not copied).
    // flat: how flat-shaded meshes are drawn (see osmesa_shaders.h).
    GlFrame(const OsMesaContext& context, const FrameContext& frame, FlatMethod flat);
    ~GlFrame();
    GlFrame(const GlFrame&) = delete;
    GlFrame& operator=(const GlFrame&) = delete;

    // Clears and draws the frame; does not wait for llvmpipe (call glFinish).
    void draw() const;
    // "clip control" or "perspectiveRH_NO".
    const char* depthConvention() const;

private:
    struct GlMesh {
        GLuint vertexArray = 0, positions = 0, normals = 0, indices = 0;
        GLsizei indexCount = 0;
        GLint firstProvoking = 0; // FlatMethod::Vertex: the per-triangle vertices start here
        glm::mat4 clipFromObject;
        const MeshFrame* frame;
        const ShadingProgram* program;
    };

    const OsMesaContext& context_;
    const FrameContext& frame_;
    std::unique_ptr<ShadingProgram> programs_[3]; // by Shading, built when used
    std::vector<GlMesh> meshes_;
};

} // namespace phongrast::bench

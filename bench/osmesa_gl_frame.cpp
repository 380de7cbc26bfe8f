#include "bench/osmesa_gl_frame.h"

#include "phongrast/error.h"

#include <glm/gtc/matrix_transform.hpp>

namespace phongrast::bench {

namespace {

// FlatMethod::Vertex: the mesh's vertices (a, b unused, c = position), then
// one provoking vertex per triangle at its last corner carrying a, b, c; the
// triangles become (a, b, provoking).
struct ProvokingMesh {
    std::vector<glm::vec3> corners; // 3 per vertex
    std::vector<glm::uvec3> triangles;
};

ProvokingMesh provokingMesh(const Mesh& mesh)
{
    ProvokingMesh out;
    out.corners.reserve((mesh.positions.size() + mesh.triangles.size()) * 3);
    for (const glm::vec3& p : mesh.positions) out.corners.insert(out.corners.end(), {p, p, p});
    const std::uint32_t first = std::uint32_t(mesh.positions.size());
    out.triangles.reserve(mesh.triangles.size());
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const glm::uvec3 i = mesh.triangles[t];
        out.corners.insert(out.corners.end(), {mesh.positions[i.x], mesh.positions[i.y], mesh.positions[i.z]});
        out.triangles.push_back({i.x, i.y, first + std::uint32_t(t)});
    }
    return out;
}

} // namespace

GlFrame::GlFrame(const OsMesaContext& context, const FrameContext& frame, FlatMethod flat)
    : context_(context), frame_(frame)
{
    const GlFunctions& gl = context.gl();
    glm::mat4 clipFromEye = frame.clipFromEye;
    if (context.clipControl()) {
        gl.clipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
    } else {
        // OpenGL's depth runs from -1 at the near plane: z' = 2 z - w.
        glm::mat4 depthToMinusOne(1.0f);
        depthToMinusOne[2][2] = 2.0f;
        depthToMinusOne[3][2] = -1.0f;
        clipFromEye = depthToMinusOne * frame.clipFromEye;
    }
    for (const MeshFrame& m : frame.meshes) {
        const Mesh& mesh = *m.mesh;
        if (mesh.triangles.empty()) continue;
        if (mesh.triangles.size() * 3 > std::size_t(0x7fffffff))
            throw Error("llvmpipe bench: mesh '" + mesh.name + "' has too many triangles for one draw");
        auto& program = programs_[int(m.shading)];
        if (!program)
            program = std::make_unique<ShadingProgram>(gl, m.shading, flat, int(frame.lights.points.size()),
                                                       int(frame.lights.directionals.size()));
        GlMesh g;
        g.frame = &m;
        g.program = program.get();
        // Phongrast's own clipFromObject where the depth conventions agree,
        // so both renderers transform with bit-identical matrices.
        g.clipFromObject = context.clipControl() ? m.clipFromObject : clipFromEye * m.eyeFromObject;
        g.indexCount = GLsizei(mesh.triangles.size() * 3);
        gl.genVertexArrays(1, &g.vertexArray);
        gl.bindVertexArray(g.vertexArray);
        if (m.shading == Shading::Flat && flat == FlatMethod::Vertex) {
            if (mesh.positions.size() + mesh.triangles.size() > std::size_t(0x7fffffff))
                throw Error("llvmpipe bench: mesh '" + mesh.name + "' has too many vertices for one draw");
            const ProvokingMesh p = provokingMesh(mesh);
            g.firstProvoking = GLint(mesh.positions.size());
            gl.genBuffers(1, &g.positions);
            gl.bindBuffer(GL_ARRAY_BUFFER, g.positions);
            gl.bufferData(GL_ARRAY_BUFFER, GLsizeiptr(p.corners.size() * sizeof(glm::vec3)), p.corners.data(),
                          GL_STATIC_DRAW);
            for (GLuint k = 0; k < 3; ++k) {
                gl.enableVertexAttribArray(k);
                gl.vertexAttribPointer(k, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(glm::vec3),
                                       reinterpret_cast<const void*>(k * sizeof(glm::vec3)));
            }
            gl.genBuffers(1, &g.indices);
            gl.bindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.indices);
            gl.bufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(p.triangles.size() * sizeof(glm::uvec3)),
                          p.triangles.data(), GL_STATIC_DRAW);
            meshes_.push_back(g);
            continue;
        }
        // One static buffer per vec3 attribute, at shader location `location`.
        const auto uploadAttribute = [&](GLuint& buffer, GLuint location, const std::vector<glm::vec3>& values) {
            gl.genBuffers(1, &buffer);
            gl.bindBuffer(GL_ARRAY_BUFFER, buffer);
            gl.bufferData(GL_ARRAY_BUFFER, GLsizeiptr(values.size() * sizeof(glm::vec3)), values.data(), GL_STATIC_DRAW);
            gl.enableVertexAttribArray(location);
            gl.vertexAttribPointer(location, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
        };
        uploadAttribute(g.positions, 0, mesh.positions);
        uploadAttribute(g.normals, 1, mesh.normals);
        gl.genBuffers(1, &g.indices);
        gl.bindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.indices);
        gl.bufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(mesh.triangles.size() * sizeof(glm::uvec3)),
                      mesh.triangles.data(), GL_STATIC_DRAW);
        meshes_.push_back(g);
    }
    gl.bindVertexArray(0);

    gl.provokingVertex(GL_LAST_VERTEX_CONVENTION); // GL's default, relied on by FlatMethod::Vertex
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    glClearColor(frame.background.x, frame.background.y, frame.background.z, 1.0f);
    glClearDepth(1.0);
    checkGl("uploading the frame");
}

GlFrame::~GlFrame()
{
    const GlFunctions& gl = context_.gl();
    for (GlMesh& g : meshes_) {
        gl.deleteBuffers(1, &g.positions);
        if (g.normals) gl.deleteBuffers(1, &g.normals);
        gl.deleteBuffers(1, &g.indices);
        gl.deleteVertexArrays(1, &g.vertexArray);
    }
}

void GlFrame::draw() const
{
    const GlFunctions& gl = context_.gl();
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (const GlMesh& g : meshes_) {
        g.program->use();
        g.program->setLights(frame_.lights);
        g.program->setMaterial(g.frame->mesh->material);
        g.program->setMatrices(g.frame->eyeFromObject, g.clipFromObject, g.frame->normalToEye);
        g.program->setFirstProvoking(g.firstProvoking);
        gl.bindVertexArray(g.vertexArray);
        glDrawElements(GL_TRIANGLES, g.indexCount, GL_UNSIGNED_INT, nullptr);
    }
    gl.bindVertexArray(0);
}

const char* GlFrame::depthConvention() const
{
    return context_.clipControl() ? "glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE), perspectiveRH_ZO"
                                  : "perspectiveRH_NO";
}

} // namespace phongrast::bench

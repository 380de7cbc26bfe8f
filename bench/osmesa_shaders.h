// GLSL programs that draw phongrast's three shadings in llvmpipe with the
// illumination equation of src/shade/phong_lighting.h, term for term:
//
//   I = ke + Ia ka + sum_j fatt_j Ip_j (kd max(N.Lj, 0) + ks max(Rj.V, 0)^n [N.Lj > 0])
//   fatt = min(1 / (c1 + c2 d + c3 d^2), 1) for point lights, 1 for directional ones
//
// in eye space, with V = -P / |P| (the viewer at the eye-space origin).
//
// - Flat lights each triangle once per primitive, at its eye-space centroid
//   with the unit geometric normal normalize((b - a) x (c - a)) — what
//   flatColor() in src/geometry/vertex_stage.cpp computes — in one of two
//   ways (FlatMethod):
//   - Vertex (default): the indexed mesh plus one extra vertex per triangle,
//     placed at its last corner c and carrying all three object-space
//     positions a, b, c; the triangle is drawn as (a, b, extra), so the extra
//     vertex is the provoking vertex (GL_LAST_VERTEX_CONVENTION). Only the
//     extra vertices (gl_VertexID >= firstProvoking) light — from a, b, c,
//     exactly like flatColor() — and their colour reaches the pixels as a
//     flat varying; the shared vertices only transform. One lighting per
//     triangle, and llvmpipe stays on its fast path (no geometry shader).
//   - Geometry: the indexed mesh; a geometry shader lights each triangle once
//     and emits the colour on all three vertices. Closer to phongrast's work
//     per triangle, but llvmpipe runs geometry shaders slowly (about 3x the
//     frame time on sphere:1000000).
// - Gouraud: the vertex shader lights each vertex with its renormalised
//   eye-space normal; the colour is a smooth (perspective-correct) varying.
// - Phong: the vertex shader passes eye position and normal as smooth
//   varyings; the fragment shader renormalises the normal and lights the pixel.
//
// The light counts are compiled in (loops of constant length, as a GL
// application specialising its shaders would do); the light and material
// values are uniforms. Vertex attributes: 0 = object-space position,
// 1 = object-space normal; for FlatMethod::Vertex 0, 1, 2 = corners a, b, c
// (c is the vertex's own position).
#pragma once

#include "bench/osmesa_gl.h"
#include "phongrast/scene.h"
#include "shade/eye_lights.h"

#include <glm/glm.hpp>

namespace phongrast::bench {

enum class FlatMethod { Vertex, Geometry };

// A linked program for one shading and one light configuration.
class ShadingProgram {
public:
    ShadingProgram(const GlFunctions& gl, Shading shading, FlatMethod flat, int pointLights,
                   int directionalLights);
    ~ShadingProgram();
    ShadingProgram(const ShadingProgram&) = delete;
    ShadingProgram& operator=(const ShadingProgram&) = delete;

    void use() const;
    // Call with the program in use.
    void setLights(const EyeLights& lights) const;
    void setMaterial(const Material& material) const;
    void setMatrices(const glm::mat4& eyeFromObject, const glm::mat4& clipFromObject,
                     const glm::mat3& normalToEye) const;
    // FlatMethod::Vertex: index of the first vertex that lights its triangle.
    void setFirstProvoking(GLint first) const;

private:
    GLint location(const char* name) const;

    const GlFunctions& gl_;
    GLuint program_ = 0;
    int pointLights_, directionalLights_;
};

} // namespace phongrast::bench

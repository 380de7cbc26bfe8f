// GLSL programs that draw phongrast's three shadings in llvmpipe with the
// illumination equation of src/shade/phong_lighting.h, term for term:
//
//   I = ke + Ia ka + sum_j fatt_j Ip_j (kd max(N.Lj, 0) + ks max(Rj.V, 0)^n [N.Lj > 0])
//   fatt = min(1 / (c1 + c2 d + c3 d^2), 1) for point lights, 1 for directional ones
//
// in eye space, with V = -P / |P| (the viewer at the eye-space origin).
//
// - Flat: a geometry shader lights each triangle once, at its eye-space
//   centroid with the unit geometric normal normalize((b - a) x (c - a)), and
//   emits that colour as a flat varying on all three vertices — what
//   flatColor() in src/geometry/vertex_stage.cpp computes, on the same
//   indexed mesh, once per triangle (no un-indexed copy, no provoking-vertex
//   convention involved).
// - Gouraud: the vertex shader lights each vertex with its renormalised
//   eye-space normal; the colour is a smooth (perspective-correct) varying.
// - Phong: the vertex shader passes eye position and normal as smooth
//   varyings; the fragment shader renormalises the normal and lights the pixel.
//
// The light counts are compiled in (loops of constant length, as a GL
// application specialising its shaders would do); the light and material
// values are uniforms. Vertex attributes: 0 = object-space position,
// 1 = object-space normal.
#pragma once

#include "bench/osmesa_gl.h"
#include "phongrast/scene.h"
#include "shade/eye_lights.h"

#include <glm/glm.hpp>

namespace phongrast::bench {

// A linked program for one shading and one light configuration.
class ShadingProgram {
public:
    ShadingProgram(const GlFunctions& gl, Shading shading, int pointLights, int directionalLights);
    ~ShadingProgram();
    ShadingProgram(const ShadingProgram&) = delete;
    ShadingProgram& operator=(const ShadingProgram&) = delete;

    void use() const;
    // Call with the program in use.
    void setLights(const EyeLights& lights) const;
    void setMaterial(const Material& material) const;
    void setMatrices(const glm::mat4& eyeFromObject, const glm::mat4& clipFromObject,
                     const glm::mat3& normalToEye) const;

private:
    GLint location(const char* name) const;

    const GlFunctions& gl_;
    GLuint program_ = 0;
    int pointLights_, directionalLights_;
};

} // namespace phongrast::bench

#include "bench/osmesa_shaders.h"

#include "phongrast/error.h"

#include <glm/gtc/type_ptr.hpp>

#include <string>
#include <vector>

namespace phongrast::bench {
namespace {

// The illumination equation; mirrors shadePoint() in src/shade/phong_lighting.h.
const char* kLighting = R"(
uniform vec3 ke, ka, kd, ks;
uniform float shininess;
uniform vec3 ambient;
#if POINT_LIGHTS > 0
uniform vec3 pointPosition[POINT_LIGHTS];
uniform vec3 pointIntensity[POINT_LIGHTS];
uniform vec3 pointAttenuation[POINT_LIGHTS]; // c1, c2, c3
#endif
#if DIRECTIONAL_LIGHTS > 0
uniform vec3 directionalTowards[DIRECTIONAL_LIGHTS]; // unit
uniform vec3 directionalIntensity[DIRECTIONAL_LIGHTS];
#endif

// Diffuse plus specular of one light of unit direction L, before fatt and Ip.
vec3 reflectedTerms(vec3 N, vec3 L, vec3 V)
{
    float nDotL = dot(N, L);
    if (!(nDotL > 0.0)) return vec3(0.0); // light behind the surface adds nothing
    vec3 R = 2.0 * nDotL * N - L;
    float rDotV = max(dot(R, V), 0.0);
    return kd * nDotL + ks * pow(rDotV, shininess);
}

// P: eye-space position, N: unit eye-space normal.
vec3 shadePoint(vec3 P, vec3 N)
{
    vec3 I = ke + ambient * ka;
    float pLen = length(P);
    vec3 V = pLen > 0.0 ? -P / pLen : vec3(0.0, 0.0, 1.0);
#if POINT_LIGHTS > 0
    for (int j = 0; j < POINT_LIGHTS; ++j) {
        vec3 toLight = pointPosition[j] - P;
        float d = length(toLight);
        if (!(d > 0.0)) continue; // a light inside the surface has no direction
        vec3 c = pointAttenuation[j];
        float fatt = min(1.0 / (c.x + c.y * d + c.z * d * d), 1.0);
        I += fatt * pointIntensity[j] * reflectedTerms(N, toLight / d, V);
    }
#endif
#if DIRECTIONAL_LIGHTS > 0
    for (int j = 0; j < DIRECTIONAL_LIGHTS; ++j)
        I += directionalIntensity[j] * reflectedTerms(N, directionalTowards[j], V);
#endif
    return I;
}
)";

const char* kTransform = R"(
in vec3 position;
in vec3 normal;
uniform mat4 eyeFromObject;
uniform mat4 clipFromObject;
uniform mat3 normalToEye;

vec3 eyeNormal()
{
    vec3 n = normalToEye * normal;
    float len = length(n);
    return len > 0.0 ? n / len : vec3(0.0, 0.0, 1.0);
}
)";

const char* kFlatCornersVertex = R"(
in vec3 cornerA;
in vec3 cornerB;
in vec3 cornerC; // this vertex's own position
uniform mat4 eyeFromObject;
uniform mat4 clipFromObject;
uniform int firstProvoking;
flat out vec3 fColor;
void main()
{
    fColor = vec3(0.0);
    // The shared vertices come first, so whole SIMD batches skip the lighting.
    if (gl_VertexID >= firstProvoking) {
        vec3 a = (eyeFromObject * vec4(cornerA, 1.0)).xyz;
        vec3 b = (eyeFromObject * vec4(cornerB, 1.0)).xyz;
        vec3 c = (eyeFromObject * vec4(cornerC, 1.0)).xyz;
        vec3 n = cross(b - a, c - a);
        float len = length(n);
        vec3 N = len > 0.0 ? n / len : vec3(0.0, 0.0, 1.0);
        fColor = shadePoint((a + b + c) / 3.0, N);
    }
    gl_Position = clipFromObject * vec4(cornerC, 1.0);
}
)";

const char* kFlatVertex = R"(
out vec3 vEyePos;
void main()
{
    vEyePos = (eyeFromObject * vec4(position, 1.0)).xyz;
    gl_Position = clipFromObject * vec4(position, 1.0);
}
)";

const char* kFlatGeometry = R"(
layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;
in vec3 vEyePos[];
flat out vec3 fColor;
void main()
{
    vec3 n = cross(vEyePos[1] - vEyePos[0], vEyePos[2] - vEyePos[0]);
    float len = length(n);
    vec3 N = len > 0.0 ? n / len : vec3(0.0, 0.0, 1.0);
    vec3 color = shadePoint((vEyePos[0] + vEyePos[1] + vEyePos[2]) / 3.0, N);
    for (int i = 0; i < 3; ++i) {
        gl_Position = gl_in[i].gl_Position;
        fColor = color;
        EmitVertex();
    }
    EndPrimitive();
}
)";

const char* kFlatFragment = R"(
flat in vec3 fColor;
out vec4 fragColor;
void main() { fragColor = vec4(fColor, 1.0); }
)";

const char* kGouraudVertex = R"(
smooth out vec3 vColor;
void main()
{
    vec4 eyePos = eyeFromObject * vec4(position, 1.0);
    vColor = shadePoint(eyePos.xyz, eyeNormal());
    gl_Position = clipFromObject * vec4(position, 1.0);
}
)";

const char* kGouraudFragment = R"(
smooth in vec3 vColor;
out vec4 fragColor;
void main() { fragColor = vec4(vColor, 1.0); }
)";

const char* kPhongVertex = R"(
smooth out vec3 vEyePos;
smooth out vec3 vEyeNormal;
void main()
{
    vEyePos = (eyeFromObject * vec4(position, 1.0)).xyz;
    vEyeNormal = eyeNormal();
    gl_Position = clipFromObject * vec4(position, 1.0);
}
)";

const char* kPhongFragment = R"(
smooth in vec3 vEyePos;
smooth in vec3 vEyeNormal;
out vec4 fragColor;
void main()
{
    float len = length(vEyeNormal);
    vec3 N;
    if (len > 0.0) {
        N = vEyeNormal / len;
    } else {
        // The geometric normal, as phongrast falls back to: the screen-space
        // derivatives span the face; orient it like (b - a) x (c - a). Never
        // taken on the benchmark scenes; llvmpipe takes derivatives over
        // whole 2x2 quads whatever the branch mask, so they are defined here.
        vec3 g = normalize(cross(dFdx(vEyePos), dFdy(vEyePos)));
        N = gl_FrontFacing ? g : -g;
    }
    fragColor = vec4(shadePoint(vEyePos, N), 1.0);
}
)";

// "name[j]", the uniform array element GL looks up.
std::string element(const char* name, int j)
{
    std::string s(name);
    s += '[';
    s += std::to_string(j);
    s += ']';
    return s;
}

GLuint compile(const GlFunctions& gl, GLenum stage, const std::string& header,
               std::initializer_list<const char*> parts, const char* what)
{
    std::string source = header;
    for (const char* part : parts) source += part;
    const GLuint shader = gl.createShader(stage);
    const char* text = source.c_str();
    gl.shaderSource(shader, 1, &text, nullptr);
    gl.compileShader(shader);
    GLint ok = 0;
    gl.getShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        GLint length = 0;
        gl.getShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
        std::string log(std::size_t(length > 0 ? length : 1), '\0');
        gl.getShaderInfoLog(shader, GLsizei(log.size()), nullptr, log.data());
        gl.deleteShader(shader);
        throw Error(std::string("GLSL: ") + what + " does not compile:\n" + log);
    }
    return shader;
}

} // namespace

ShadingProgram::ShadingProgram(const GlFunctions& gl, Shading shading, FlatMethod flat, int pointLights,
                               int directionalLights)
    : gl_(gl), pointLights_(pointLights), directionalLights_(directionalLights)
{
    const std::string header = "#version 330 core\n#define POINT_LIGHTS " + std::to_string(pointLights) +
                               "\n#define DIRECTIONAL_LIGHTS " + std::to_string(directionalLights) + "\n";
    std::vector<GLuint> shaders;
    switch (shading) {
    case Shading::Flat:
        if (flat == FlatMethod::Vertex) {
            shaders.push_back(compile(gl, GL_VERTEX_SHADER, header, {kLighting, kFlatCornersVertex}, "flat vertex shader"));
            shaders.push_back(compile(gl, GL_FRAGMENT_SHADER, header, {kFlatFragment}, "flat fragment shader"));
            break;
        }
        shaders.push_back(compile(gl, GL_VERTEX_SHADER, header, {kTransform, kFlatVertex}, "flat vertex shader"));
        shaders.push_back(compile(gl, GL_GEOMETRY_SHADER, header, {kLighting, kFlatGeometry}, "flat geometry shader"));
        shaders.push_back(compile(gl, GL_FRAGMENT_SHADER, header, {kFlatFragment}, "flat fragment shader"));
        break;
    case Shading::Gouraud:
        shaders.push_back(compile(gl, GL_VERTEX_SHADER, header, {kLighting, kTransform, kGouraudVertex}, "Gouraud vertex shader"));
        shaders.push_back(compile(gl, GL_FRAGMENT_SHADER, header, {kGouraudFragment}, "Gouraud fragment shader"));
        break;
    case Shading::Phong:
        shaders.push_back(compile(gl, GL_VERTEX_SHADER, header, {kTransform, kPhongVertex}, "Phong vertex shader"));
        shaders.push_back(compile(gl, GL_FRAGMENT_SHADER, header, {kLighting, kPhongFragment}, "Phong fragment shader"));
        break;
    }
    program_ = gl.createProgram();
    for (GLuint s : shaders) gl.attachShader(program_, s);
    gl.bindAttribLocation(program_, 0, "position");
    gl.bindAttribLocation(program_, 1, "normal");
    gl.bindAttribLocation(program_, 0, "cornerA");
    gl.bindAttribLocation(program_, 1, "cornerB");
    gl.bindAttribLocation(program_, 2, "cornerC");
    gl.bindFragDataLocation(program_, 0, "fragColor");
    gl.linkProgram(program_);
    for (GLuint s : shaders) gl.deleteShader(s); // freed with the program
    GLint ok = 0;
    gl.getProgramiv(program_, GL_LINK_STATUS, &ok);
    if (!ok) {
        GLint length = 0;
        gl.getProgramiv(program_, GL_INFO_LOG_LENGTH, &length);
        std::string log(std::size_t(length > 0 ? length : 1), '\0');
        gl.getProgramInfoLog(program_, GLsizei(log.size()), nullptr, log.data());
        gl.deleteProgram(program_);
        throw Error("GLSL: program does not link:\n" + log);
    }
}

ShadingProgram::~ShadingProgram() { gl_.deleteProgram(program_); }

void ShadingProgram::use() const { gl_.useProgram(program_); }

GLint ShadingProgram::location(const char* name) const { return gl_.getUniformLocation(program_, name); }

void ShadingProgram::setLights(const EyeLights& lights) const
{
    if (int(lights.points.size()) != pointLights_ || int(lights.directionals.size()) != directionalLights_)
        throw Error("llvmpipe bench: program compiled for other light counts");
    gl_.uniform3fv(location("ambient"), 1, glm::value_ptr(lights.ambient));
    for (int j = 0; j < pointLights_; ++j) {
        const EyePointLight& p = lights.points[std::size_t(j)];
        const glm::vec3 c(p.c1, p.c2, p.c3);
        gl_.uniform3fv(location(element("pointPosition", j).c_str()), 1, glm::value_ptr(p.position));
        gl_.uniform3fv(location(element("pointIntensity", j).c_str()), 1, glm::value_ptr(p.intensity));
        gl_.uniform3fv(location(element("pointAttenuation", j).c_str()), 1, glm::value_ptr(c));
    }
    for (int j = 0; j < directionalLights_; ++j) {
        const EyeDirectionalLight& d = lights.directionals[std::size_t(j)];
        gl_.uniform3fv(location(element("directionalTowards", j).c_str()), 1, glm::value_ptr(d.towardsLight));
        gl_.uniform3fv(location(element("directionalIntensity", j).c_str()), 1, glm::value_ptr(d.intensity));
    }
}

void ShadingProgram::setFirstProvoking(GLint first) const { gl_.uniform1i(location("firstProvoking"), first); }

void ShadingProgram::setMaterial(const Material& m) const
{
    gl_.uniform3fv(location("ke"), 1, glm::value_ptr(m.ke));
    gl_.uniform3fv(location("ka"), 1, glm::value_ptr(m.ka));
    gl_.uniform3fv(location("kd"), 1, glm::value_ptr(m.kd));
    gl_.uniform3fv(location("ks"), 1, glm::value_ptr(m.ks));
    gl_.uniform1f(location("shininess"), m.n);
}

void ShadingProgram::setMatrices(const glm::mat4& eyeFromObject, const glm::mat4& clipFromObject,
                                 const glm::mat3& normalToEye) const
{
    gl_.uniformMatrix4fv(location("eyeFromObject"), 1, GL_FALSE, glm::value_ptr(eyeFromObject));
    gl_.uniformMatrix4fv(location("clipFromObject"), 1, GL_FALSE, glm::value_ptr(clipFromObject));
    gl_.uniformMatrix3fv(location("normalToEye"), 1, GL_FALSE, glm::value_ptr(normalToEye));
}

} // namespace phongrast::bench

#include "geometry/vertex_stage.h"

#include "debug/dcheck.h"
#include "geometry/face_normal.h"
#include "shade/phong_lighting.h"

#include <cmath>

namespace phongrast {

ClipVertex transformVertex(const MeshFrame& m, std::size_t i)
{
    // Validation gave every mesh one normal per position (or derived them).
    PHONGRAST_DCHECK_LT(i, m.mesh->positions.size());
    PHONGRAST_DCHECK_LT(i, m.mesh->normals.size());
    const glm::vec4 p(m.mesh->positions[i], 1.0f);
    ClipVertex v;
    v.eyePos = glm::vec3(m.eyeFromObject * p);
    v.clip = m.clipFromObject * p;
    const glm::vec3 n = m.normalToEye * m.mesh->normals[i];
    const float len = glm::length(n);
    v.eyeNormal = len > 0.0f ? n / len : glm::vec3(0.0f, 0.0f, 1.0f);
    v.color = glm::vec3(0.0f);
    return v;
}

void runVertexStage(const MeshFrame& m, const EyeLights& lights, std::vector<ClipVertex>& out)
{
    out.resize(m.mesh->positions.size());
    const std::vector<glm::vec3>& colors = m.mesh->colors; // empty, or one per position (validated)
    for (std::size_t i = 0; i < out.size(); ++i) {
        out[i] = transformVertex(m, i);
        if (m.shading == Shading::Gouraud)
            out[i].color = shadePoint(colors.empty() ? m.mesh->material : withVertexColor(m.mesh->material, colors[i]),
                                      lights, out[i].eyePos, out[i].eyeNormal);
        else if (!colors.empty())
            out[i].color = colors[i]; // the coefficients, interpolated (Phong) or averaged (Flat) later
    }
}

glm::vec3 flatColor(const MeshFrame& m, const EyeLights& lights, const ClipVertex& a,
                    const ClipVertex& b, const ClipVertex& c)
{
    const glm::vec3 normal = unitFaceNormal(a.eyePos, b.eyePos, c.eyePos, glm::vec3(0.0f, 0.0f, 1.0f));
    const glm::vec3 centroid = (a.eyePos + b.eyePos + c.eyePos) / 3.0f;
    if (m.mesh->colors.empty()) return shadePoint(m.mesh->material, lights, centroid, normal);
    // The vertex colours at the centroid: their average (the vertex stage put them in color).
    const glm::vec3 color = (a.color + b.color + c.color) / 3.0f;
    return shadePoint(withVertexColor(m.mesh->material, color), lights, centroid, normal);
}

bool isFinite(const ClipVertex& v)
{
    return std::isfinite(v.clip.x) && std::isfinite(v.clip.y) && std::isfinite(v.clip.z) &&
           std::isfinite(v.clip.w) && std::isfinite(v.eyePos.x) && std::isfinite(v.eyePos.y) &&
           std::isfinite(v.eyePos.z);
}

} // namespace phongrast

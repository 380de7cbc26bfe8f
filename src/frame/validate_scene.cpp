// Checks a scene and render options before anything is drawn, so that bad
// input is an Error naming the mesh and element, never a crash or NaN image.
#include "phongrast/error.h"
#include "phongrast/render.h"

#include <cmath>
#include <sstream>
#include <string>

namespace phongrast {
namespace {

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

std::string meshLabel(const Mesh& mesh, std::size_t index)
{
    std::ostringstream s;
    s << "mesh " << index;
    if (!mesh.name.empty()) s << " '" << mesh.name << "'";
    return s.str();
}

void requireFinite(const glm::vec3& v, const std::string& what)
{
    if (!finite(v)) throw Error(what + " is not finite");
}

void validateMaterial(const Material& m, const std::string& where)
{
    const glm::vec3* coefficients[] = {&m.ke, &m.ka, &m.kd, &m.ks};
    const char* names[] = {"ke", "ka", "kd", "ks"};
    for (int i = 0; i < 4; ++i) {
        requireFinite(*coefficients[i], where + ": material " + names[i]);
        if (glm::any(glm::lessThan(*coefficients[i], glm::vec3(0.0f))))
            throw Error(where + ": material " + names[i] + " is negative");
    }
    if (!(m.n >= 1.0f && m.n <= 1e6f)) throw Error(where + ": material exponent n must be in [1, 1e6]");
}

} // namespace

void validateScene(const Scene& scene, const RenderOptions& o)
{
    if (o.width < 1 || o.height < 1 || o.width > kMaxImageSide || o.height > kMaxImageSide)
        throw Error("image size " + std::to_string(o.width) + "x" + std::to_string(o.height) +
                    " is outside 1x1 .. " + std::to_string(kMaxImageSide) + "x" + std::to_string(kMaxImageSide));
    if (o.tileWidth < 8 || o.tileHeight < 8 || o.tileWidth > 1024 || o.tileHeight > 1024 ||
        o.tileWidth % 8 != 0 || o.tileHeight % 8 != 0)
        throw Error("tile size " + std::to_string(o.tileWidth) + "x" + std::to_string(o.tileHeight) +
                    " must be a multiple of 8 from 8 to 1024 on each side");
    if (o.threads < 0 || o.threads > 4096) throw Error("thread count " + std::to_string(o.threads) + " is outside 0 .. 4096");

    for (std::size_t mi = 0; mi < scene.meshes.size(); ++mi) {
        const Mesh& mesh = scene.meshes[mi];
        const std::string where = meshLabel(mesh, mi);
        for (std::size_t i = 0; i < mesh.positions.size(); ++i)
            if (!finite(mesh.positions[i])) throw Error(where + ": position " + std::to_string(i) + " is not finite");
        if (!mesh.normals.empty()) {
            if (mesh.normals.size() != mesh.positions.size())
                throw Error(where + ": " + std::to_string(mesh.normals.size()) + " normals for " +
                            std::to_string(mesh.positions.size()) + " positions");
            for (std::size_t i = 0; i < mesh.normals.size(); ++i)
                if (!finite(mesh.normals[i]) || glm::length(mesh.normals[i]) == 0.0f)
                    throw Error(where + ": normal " + std::to_string(i) + " is not a finite non-zero vector");
        }
        for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
            for (int k = 0; k < 3; ++k)
                if (mesh.triangles[t][k] >= mesh.positions.size())
                    throw Error(where + ": triangle " + std::to_string(t) + " uses vertex " +
                                std::to_string(mesh.triangles[t][k]) + " of " +
                                std::to_string(mesh.positions.size()));
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r)
                if (!std::isfinite(mesh.model[c][r])) throw Error(where + ": model matrix is not finite");
        if (std::abs(glm::determinant(glm::mat3(mesh.model))) < 1e-30f)
            throw Error(where + ": model matrix is singular (normals cannot be transformed)");
        if (!(mesh.creaseDegrees >= 0.0f && mesh.creaseDegrees <= 180.0f))
            throw Error(where + ": crease angle must be in [0, 180] degrees");
        validateMaterial(mesh.material, where);
    }

    if (scene.camera) {
        const Camera& c = *scene.camera;
        requireFinite(c.eye, "camera eye");
        requireFinite(c.target, "camera target");
        requireFinite(c.up, "camera up");
        const glm::vec3 forward = c.target - c.eye;
        if (glm::length(forward) == 0.0f) throw Error("camera eye and target are the same point");
        if (glm::length(glm::cross(forward, c.up)) <= 1e-6f * glm::length(forward) * glm::length(c.up))
            throw Error("camera up is zero or parallel to the view direction");
        if (!(c.fovyDegrees > 0.0f && c.fovyDegrees < 180.0f)) throw Error("camera fovy must be in (0, 180) degrees");
        if (!(c.near > 0.0f && c.far > c.near && std::isfinite(c.far)))
            throw Error("camera needs 0 < near < far (finite)");
    }
    if (scene.lighting) {
        const Lighting& l = *scene.lighting;
        requireFinite(l.ambient, "ambient light");
        for (std::size_t i = 0; i < l.points.size(); ++i) {
            const PointLight& p = l.points[i];
            const std::string where = "point light " + std::to_string(i);
            requireFinite(p.position, where + " position");
            requireFinite(p.intensity, where + " intensity");
            if (!(p.c1 >= 0.0f && p.c2 >= 0.0f && p.c3 >= 0.0f && std::isfinite(p.c1 + p.c2 + p.c3)))
                throw Error(where + ": attenuation c1, c2, c3 must be finite and >= 0");
        }
        for (std::size_t i = 0; i < l.directionals.size(); ++i) {
            const DirectionalLight& d = l.directionals[i];
            const std::string where = "directional light " + std::to_string(i);
            requireFinite(d.towardsLight, where + " direction");
            requireFinite(d.intensity, where + " intensity");
            if (glm::length(d.towardsLight) == 0.0f) throw Error(where + ": direction is zero");
        }
    }
    requireFinite(scene.background, "background colour");
}

} // namespace phongrast

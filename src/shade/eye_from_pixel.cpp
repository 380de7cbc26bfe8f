#include "shade/eye_from_pixel.h"

namespace phongrast {

EyeFromPixel makeEyeFromPixel(const View& view)
{
    // glm is column-major: p[c][r] is the coefficient of eye coordinate c in
    // clip coordinate r. NDC from pixel centres: ndc_x = 2 px / W - 1,
    // ndc_y = 1 - 2 py / H.
    const glm::dmat4 p(view.clipFromEye);
    const double sx = 2.0 / double(view.width), sy = -2.0 / double(view.height);
    EyeFromPixel e;
    e.perspective = view.perspective;
    if (view.perspective) {
        // z = -w; clip_x = ndc_x w gives p00 x + p10 y = w (ndc_x + p20) - p30,
        // and likewise for y: a 2x2 system for (x, y).
        const glm::dmat2 a(p[0][0], p[0][1], p[1][0], p[1][1]);
        const glm::dmat2 inv = glm::inverse(a);
        const double u0 = p[2][0] - 1.0, v0 = p[2][1] + 1.0; // ndc + p2 at px = py = 0
        for (int k = 0; k < 2; ++k) {
            const double ik0 = inv[0][k], ik1 = inv[1][k]; // row k of the inverse
            glm::vec3& r = k == 0 ? e.rx : e.ry;
            r = glm::vec3(float(ik0 * sx), float(ik1 * sy), float(ik0 * u0 + ik1 * v0));
            e.shift[k] = float(-(ik0 * p[3][0] + ik1 * p[3][1]));
        }
        return e;
    }
    // clip = M e + t with w = 1, so e = M^-1 (ndc - t), ndc_z = d.
    const glm::dmat3 m(p);
    const glm::dmat3 inv = glm::inverse(m);
    const glm::dvec3 t(p[3]);
    for (int k = 0; k < 3; ++k) {
        const double mk0 = inv[0][k], mk1 = inv[1][k], mk2 = inv[2][k];
        const double constant = -(mk0 * t.x + mk1 * t.y + mk2 * t.z) - mk0 + mk1; // ndc at px = py = 0: (-1, 1)
        e.row[k] = glm::vec4(float(mk0 * sx), float(mk1 * sy), float(mk2), float(constant));
    }
    return e;
}

} // namespace phongrast

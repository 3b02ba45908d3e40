#include "precomp.hpp"
#include "solvers/e3q3/variable_change.hpp"

namespace cv { namespace poly4 { namespace e3q3 { namespace detail {

// First the appendix's (109-111): x' = x + 2y + 3z, y' = 3x + y + z, z' = x + 2y + 2z, inverted as in
// (112-114); then two rotations, which keep the scale of the unknowns: by sqrt(0.3) about (1, sqrt 2, 0.5)
// and by pi/e about (0.3, -sqrt 3, 1.1).
const double kVariableChange[kVariableChanges][9] = {
    {0, 0.4, -0.2, -1, -0.2, 1.6, 1, 0, -1},
    {0.8987241770786618, -0.08077264153216999, 0.4310111760896667, 0.2080843235907055, 0.9437356539325898,
     -0.2570290446082416, -0.3859996992357386, 0.3206848856375094, 0.8649655694382157},
    {0.415743103820879, -0.5575357020482041, -0.7185482673884879, 0.4133129995985986, 0.819588131821174,
     -0.3967967471397499, 0.8101419850792765, -0.1320198285088037, 0.5711748671749445},
};

Quadrics changedVariables(const Quadrics& q, const double T[9])
{
    Quadrics r;
    const Matx33d t(T);
    for (int i = 0; i < 3; i++)
    {
        const double* c = q.c[i];
        const Matx33d S(c[0], c[3] / 2, c[4] / 2, c[3] / 2, c[1], c[5] / 2, c[4] / 2, c[5] / 2, c[2]);
        const Matx33d St = t.t() * S * t;
        const Vec3d b = t.t() * Vec3d(c[6], c[7], c[8]);
        double* o = r.c[i];
        const double v[10] = {St(0, 0), St(1, 1), St(2, 2), 2 * St(0, 1), 2 * St(0, 2), 2 * St(1, 2), b[0], b[1], b[2], c[9]};
        double largest = 0;
        for (int k = 0; k < 10; k++)
            largest = std::max(largest, std::abs(v[k]));
        for (int k = 0; k < 10; k++)
            o[k] = largest > 0 ? v[k] / largest : 0.0;
    }
    return r;
}

void applyChange(const double T[9], const double v[3], double u[3])
{
    for (int i = 0; i < 3; i++)
        u[i] = T[3 * i] * v[0] + T[3 * i + 1] * v[1] + T[3 * i + 2] * v[2];
}

}}}}  // namespace cv::poly4::e3q3::detail

// solve3Q3 and e3q3Case: the InputArray entries of E3Q3 (opencv2/poly4/e3q3.hpp).
#include "precomp.hpp"
#include "opencv2/poly4/e3q3.hpp"

namespace cv { namespace poly4 {

namespace {

void readCoefficients(InputArray coefficients, const char* func, double c[30])
{
    const Mat m = coefficients.getMat();
    if (m.empty() || m.total() * m.channels() != 30 || m.depth() > CV_64F)
        CV_Error_(Error::StsBadArg, ("%s: coefficients must hold 30 numbers (3 quadrics x 10, the order of "
                                     "[x^2, y^2, z^2, xy, xz, yz, x, y, z, 1]); got %d values of depth %d", func,
                                     static_cast<int>(m.total() * m.channels()), m.depth()));
    Mat values;
    m.reshape(1, 1).convertTo(values, CV_64F);
    for (int k = 0; k < 30; k++)
    {
        c[k] = values.at<double>(0, k);
        if (!std::isfinite(c[k]))
            CV_Error_(Error::StsBadArg, ("%s: coefficients[%d][%d] is not finite", func, k / 10, k % 10));
    }
}

}  // namespace

int solve3Q3(InputArray coefficients, OutputArray solutions)
{
    double c[30], s[3 * e3q3::kMaxSolutions];
    readCoefficients(coefficients, "solve3Q3", c);
    const int k = e3q3::solve(c, s);
    if (solutions.needed())
    {
        // K x 3, or K points of 3 channels where the output holds points (std::vector<Vec3d>)
        const bool points = solutions.kind() == _InputArray::STD_VECTOR ||
                            (solutions.fixedType() && CV_MAT_CN(solutions.type()) == 3);
        const Mat values = points ? Mat(k, 1, CV_64FC3, s) : Mat(k, 3, CV_64F, s);
        solutions.create(values.size(), values.type());
        if (k > 0)
            values.copyTo(solutions);
    }
    return k;
}

int e3q3Case(InputArray coefficients)
{
    double c[30];
    readCoefficients(coefficients, "e3q3Case", c);
    return e3q3::canonicalCase(c);
}

}}  // namespace cv::poly4

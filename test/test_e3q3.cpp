// E3Q3 (e3q3.hpp, solve3Q3): every case I-VIII on systems built to land in it, with y and z interchanged,
// near each degenerate form, at any scale, the appendix's example of multiplicity, and bad input.
#include "test_precomp.hpp"
#include "e3q3_systems.hpp"

namespace opencv_test { namespace {

using namespace e3q3_systems;

struct CaseTally
{
    int systems = 0, wrongCase = 0, plantedMissed = 0, newtonMissed = 0, badSolutions = 0;
};

// `systems` systems of case k with 1..3 planted solutions; the case, the planted solutions (1e-8), the
// multi-start Newton solutions, and the residual of every returned solution
CaseTally runCase(int k, bool swap, double perturbation, int systems, uint64 seed)
{
    RNG rng(seed);
    CaseTally t;
    for (int n = 0; n < systems; n++)
    {
        const double alpha = rng.uniform(0.3, 2.0) * (rng.uniform(0, 2) ? 1 : -1);
        double beta = rng.uniform(0.3, 2.0) * (rng.uniform(0, 2) ? 1 : -1);
        if (k == 7 && std::abs(1 - alpha * beta) < 0.1)
            beta = -beta;
        std::vector<Vec3d> planted = randomPoints(rng, 1 + n % 3, 2.0);
        double c[30];
        plantedSystem(rng, canonicalForm(k, alpha, beta), planted, c, perturbation);
        if (swap)
        {
            swapYZ(c);
            for (Vec3d& p : planted)
                std::swap(p[1], p[2]);
        }
        t.systems++;
        const int expected = swap ? caseAfterSwap(k) : k;
        if (perturbation == 0 || perturbation < 1e-10)
            t.wrongCase += cv::poly4::e3q3::canonicalCase(c) != expected;
        const std::vector<Vec3d> solutions = solveAll(c);
        // (to 1e-8, or to what the solution's condition number allows in double precision)
        for (const Vec3d& p : planted)
            t.plantedMissed += !contains(solutions, p, std::max(1e-8, 1e-15 * conditionNumber(c, p)));
        for (const Vec3d& p : multiStartNewton(c, rng, 300, 4.0))
            t.newtonMissed += !contains(solutions, p, 1e-6);
        for (const Vec3d& s : solutions)
            t.badSolutions += !(relativeResidual(c, s) <= 1e-8);
        t.badSolutions += static_cast<int>(solutions.size()) > (perturbation == 0 ? caseDegree(k) : 8);
    }
    return t;
}

class Poly4_E3Q3_Case : public testing::TestWithParam<int>
{
};

TEST_P(Poly4_E3Q3_Case, planted_and_newton_solutions_are_found_in_the_case_it_lands_in)
{
    const int k = GetParam();
    for (int swap = 0; swap < 2; swap++)
    {
        const CaseTally t = runCase(k, swap != 0, 0, 300, 100 + k * 2 + swap);
        EXPECT_EQ(t.wrongCase, 0) << "case " << k << " swap " << swap;
        EXPECT_EQ(t.plantedMissed, 0) << "case " << k << " swap " << swap;
        EXPECT_EQ(t.newtonMissed, 0) << "case " << k << " swap " << swap;
        EXPECT_EQ(t.badSolutions, 0) << "case " << k << " swap " << swap;
    }
}

INSTANTIATE_TEST_CASE_P(cases, Poly4_E3Q3_Case, testing::Range(1, 9));

// Systems within 1e-12..1e-6 of each degenerate form: on both sides of the case tolerance (1e-10) the
// planted and Newton solutions are found.
TEST(Poly4_E3Q3, near_each_degenerate_form_every_solution_is_found)
{
    const double distances[] = {1e-12, 1e-10, 1e-9, 1e-8, 1e-7, 1e-6, 1e-5};
    for (int k = 1; k <= 7; k++)
        for (double d : distances)
        {
            const CaseTally t = runCase(k, false, d, 60, 1000 + k);
            EXPECT_EQ(t.plantedMissed, 0) << "case " << k << " at " << d;
            EXPECT_EQ(t.newtonMissed, 0) << "case " << k << " at " << d;
            EXPECT_EQ(t.badSolutions, 0) << "case " << k << " at " << d;
        }
}

// each quadric is scaled by a power of two inside: a power-of-two scale gives the same bits, any other
// scale the same solutions up to the rounding of the scaled coefficients
TEST(Poly4_E3Q3, each_quadric_may_have_any_scale)
{
    RNG rng(5);
    for (int n = 0; n < 200; n++)
    {
        double c[30];
        plantedSystem(rng, canonicalForm(1 + n % 8, 0.7, -1.3), randomPoints(rng, 3, 2.0), c);
        const std::vector<Vec3d> reference = solveAll(c);
        double binary[30], decimal[30];
        for (int i = 0; i < 3; i++)
        {
            const int exponent = rng.uniform(-500, 500);
            const double scale = std::pow(10.0, rng.uniform(-150.0, 150.0));
            for (int k = 0; k < 10; k++)
            {
                binary[10 * i + k] = std::ldexp(c[10 * i + k], exponent);
                decimal[10 * i + k] = c[10 * i + k] * scale;
            }
        }
        const std::vector<Vec3d> fromBinary = solveAll(binary), fromDecimal = solveAll(decimal);
        ASSERT_EQ(fromBinary.size(), reference.size()) << n;
        ASSERT_EQ(fromDecimal.size(), reference.size()) << n;
        for (size_t i = 0; i < reference.size(); i++)
        {
            EXPECT_EQ(fromBinary[i], reference[i]) << n;
            EXPECT_LE(relativeDistance(fromDecimal[i], reference[i]), 1e-10) << n;
        }
    }
}

// A.2.1.2: the equilateral P3P with R = 2 sqrt 3 and cos = 20/32. x has the roots 4 and -4 of
// multiplicity three; M(4) vanishes. The change of unknowns (109-115) recovers all eight (108).
TEST(Poly4_E3Q3, the_appendix_example_of_multiplicity_gives_its_eight_solutions)
{
    const double k = -2 * 20.0 / 32.0, R2 = 12;
    const double c[30] = {1, 1, 0, k, 0, 0, 0, 0, 0, -R2,   // x^2 + y^2 - 2 xy cos - R^2
                          1, 0, 1, 0, k, 0, 0, 0, 0, -R2,   // x^2 + z^2 - 2 xz cos - R^2
                          0, 1, 1, 0, 0, k, 0, 0, 0, -R2};  // y^2 + z^2 - 2 yz cos - R^2
    const std::vector<Vec3d> expected = {Vec3d(4, 4, 4),  Vec3d(-4, -4, -4), Vec3d(4, 4, 1),  Vec3d(-4, -4, -1),
                                         Vec3d(4, 1, 4),  Vec3d(-4, -1, -4), Vec3d(1, 4, 4),  Vec3d(-1, -4, -4)};
    const std::vector<Vec3d> solutions = solveAll(c);
    EXPECT_EQ(solutions.size(), 8u);
    for (const Vec3d& e : expected)
        EXPECT_TRUE(contains(solutions, e, 1e-8)) << e;
    EXPECT_EQ(cv::poly4::e3q3Case(Mat(3, 10, CV_64F, const_cast<double*>(c))), 8);
}

TEST(Poly4_E3Q3, the_full_count_of_eight_real_solutions)
{
    // (x^2 - 1)(...) style: three products of two planes each, x = +-1, y = +-2, z = +-3 in turn
    // q1 = x^2 - 1, q2 = y^2 - 4, q3 = z^2 - 9 plus multiples of the others: eight real solutions
    RNG rng(3);
    for (int n = 0; n < 100; n++)
    {
        const double base[3][10] = {{1, 0, 0, 0, 0, 0, 0, 0, 0, -1}, {0, 1, 0, 0, 0, 0, 0, 0, 0, -4}, {0, 0, 1, 0, 0, 0, 0, 0, 0, -9}};
        const Matx33d G = randomMixing(rng);
        double c[30];
        for (int i = 0; i < 3; i++)
            for (int k = 0; k < 10; k++)
                c[10 * i + k] = G(i, 0) * base[0][k] + G(i, 1) * base[1][k] + G(i, 2) * base[2][k];
        const std::vector<Vec3d> solutions = solveAll(c);
        ASSERT_EQ(solutions.size(), 8u) << n;
        for (int s = 0; s < 8; s++)
            EXPECT_TRUE(contains(solutions, Vec3d(s & 1 ? 1 : -1, s & 2 ? 2 : -2, s & 4 ? 3 : -3), 1e-10)) << n;
    }
}

TEST(Poly4_E3Q3, degenerate_systems_return_no_solution_and_never_nan)
{
    double c[30] = {1, 1, 1, 0, 0, 0, 0, 0, 0, -1};  // the sphere, then two copies of it: a surface
    std::copy(c, c + 10, c + 10);
    std::copy(c, c + 10, c + 20);
    double s[24];
    EXPECT_EQ(cv::poly4::e3q3::solve(c, s), 0);
    const double zero[30] = {0};
    EXPECT_EQ(cv::poly4::e3q3::solve(zero, s), 0);
    EXPECT_EQ(cv::poly4::e3q3::canonicalCase(zero), 0);
    // two spheres meeting in a circle, and the plane of that circle: a curve of solutions
    const double circle[30] = {1, 1, 1, 0, 0, 0, 0, 0, 0, -4, 1, 1, 1, 0, 0, 0, -2, 0, 0, -3,
                               0, 0, 0, 0, 0, 0, 1, 0, 0, -0.5};
    const int k = cv::poly4::e3q3::solve(circle, s);
    for (int i = 0; i < 3 * k; i++)
        EXPECT_TRUE(std::isfinite(s[i]));
    // no real solution: three disjoint conditions
    const double none[30] = {1, 1, 1, 0, 0, 0, 0, 0, 0, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0, -1, 0, 1, 0, 0, 0, 0, 0, 0, 0, -1};
    EXPECT_EQ(cv::poly4::e3q3::solve(none, s), 0);
}

TEST(Poly4_E3Q3, solve3Q3_reads_any_layout_and_names_bad_input)
{
    RNG rng(9);
    double c[30];
    const std::vector<Vec3d> planted = randomPoints(rng, 3, 1.0);
    plantedSystem(rng, Matx33d::eye(), planted, c);
    Mat rows(3, 10, CV_64F, c), flat(1, 30, CV_64F, c), asFloat;
    rows.convertTo(asFloat, CV_32F);
    Mat sol1, sol2;
    const int k = cv::poly4::solve3Q3(rows, sol1);
    EXPECT_EQ(cv::poly4::solve3Q3(flat, sol2), k);
    EXPECT_EQ(sol1.type(), CV_64F);
    EXPECT_EQ(sol1.rows, k);
    EXPECT_EQ(sol1.cols, 3);
    EXPECT_EQ(cv::norm(sol1, sol2, NORM_INF), 0);
    std::vector<Vec3d> fromFloat;
    EXPECT_GE(cv::poly4::solve3Q3(asFloat, fromFloat), 1);
    for (const Vec3d& p : planted)
        EXPECT_TRUE(contains(solveAll(c), p, 1e-8));
    expectCvError([&] { cv::poly4::solve3Q3(Mat(3, 9, CV_64F, Scalar(1)), noArray()); }, "coefficients must hold 30");
    expectCvError([&] { cv::poly4::solve3Q3(Mat(3, 10, CV_16F, Scalar(1)), noArray()); }, "coefficients must hold 30");
    // integers: x^2 - 1, y^2 - 4, z^2 - 9
    const int integers[30] = {1, 0, 0, 0, 0, 0, 0, 0, 0, -1, 0, 1, 0, 0, 0, 0, 0, 0, 0, -4, 0, 0, 1, 0, 0, 0, 0, 0, 0, -9};
    EXPECT_EQ(cv::poly4::solve3Q3(Mat(3, 10, CV_32S, const_cast<int*>(integers)), noArray()), 8);
    Mat withNan = rows.clone();
    withNan.at<double>(1, 4) = std::numeric_limits<double>::quiet_NaN();
    expectCvError([&] { cv::poly4::solve3Q3(withNan, noArray()); }, "coefficients[1][4] is not finite");
    withNan.at<double>(1, 4) = std::numeric_limits<double>::infinity();
    expectCvError([&] { cv::poly4::e3q3Case(withNan); }, "coefficients[1][4] is not finite");
}

}}  // namespace opencv_test

// P3P on E3Q3 (e3q3::solveP3P, poly4::solveP3P, SOLVEPNP_P3P_E3Q3): completeness on noise-free random
// scenes, the drop-in for cv::solveP3P, the flag in solvePnP, solvePnPGeneric and solvePnPRansac,
// degenerate and bad input.
#include "test_precomp.hpp"
#include "random_quads.hpp"

namespace opencv_test { namespace {

using poly4_data::randomPoint;
using poly4_data::randomPose;

// three (or n) points of a random scene, their rays (x, y, 1) and the pose
struct Scene
{
    Matx33d R;
    Vec3d t;
    std::vector<Vec3d> X, rays;
};

Scene randomScene(RNG& rng, int n = 3)
{
    Scene s;
    randomPose(rng, s.R, s.t);
    for (int i = 0; i < n; i++)
    {
        s.X.push_back(randomPoint(rng));
        const Vec3d c = s.R * s.X.back() + s.t;
        s.rays.push_back(c / c[2]);
    }
    return s;
}

double poseError(const Matx33d& R, const Vec3d& t, const Scene& s)
{
    return std::max(cv::norm(R - s.R, NORM_INF), cv::norm(t - s.t) / cv::norm(s.t));
}

TEST(Poly4_E3Q3_P3P, the_true_pose_is_among_the_solutions_on_noise_free_scenes)
{
    RNG rng(21);
    const int scenes = 50000;
    int missed = 0, solutions = 0;
    for (int n = 0; n < scenes; n++)
    {
        const Scene s = randomScene(rng);
        Matx33d R[4];
        Vec3d t[4];
        const int k = poly4::e3q3::solveP3P(s.X.data(), s.rays.data(), R, t);
        solutions += k;
        double best = HUGE_VAL;
        for (int i = 0; i < k; i++)
        {
            best = std::min(best, poseError(R[i], t[i], s));
            // every solution puts each point on its ray, in front, with a rotation
            EXPECT_LE(cv::norm(R[i] * R[i].t() - Matx33d::eye(), NORM_INF), 1e-12);
            EXPECT_GT(determinant(R[i]), 0);
            for (int j = 0; j < 3; j++)
            {
                const Vec3d c = R[i] * s.X[j] + t[i];
                EXPECT_GT(c[2], 0);
                EXPECT_LE(cv::norm(c / cv::norm(c) - s.rays[j] / cv::norm(s.rays[j])), 1e-9);
            }
        }
        missed += !(best <= 1e-6);
    }
    // the target: >= 99.99%
    EXPECT_LE(missed, scenes / 10000) << "of " << scenes << " scenes, " << solutions << " solutions";
}

// Scenes of the random test where a closed-form quartic in w = x^2 loses the true pose without care:
// the true root next to the root that squaring mirrors (a depth of y or z near its double root), and
// nearly parallel rays, whose quartic has two roots far beyond the others (design.md, "P3P on E3Q3").
// Each row: the three object points, then their camera coordinates.
TEST(Poly4_E3Q3_P3P, hard_scenes_of_the_quartic_keep_the_true_pose)
{
    const double scenes[][18] = {
        {0.52197355214377383, -0.55042164488373546, -0.75226305419084705, 0.6464650006177719, 0.12121824798360903,
         -0.29696432845022314, 0.91646811424261587, 0.62869466147678277, 0.8765334605659465, -0.29423636731031499,
         -0.37143593748392389, 6.1758278033098355, 0.49257305487518627, -0.49890981090138375, 6.3722369193180155,
         1.7221426158840054, -0.056699214759598715, 6.3604243943826217},
        {-0.54724518023530466, -0.57578072546954751, -0.51493662524982575, 0.72086390612407714, -0.90882258100754287,
         0.99185581053679339, 0.37438398215502611, 0.21536978944453899, 0.042123405191638597, 1.3035753395029885,
         1.1895870822121544, 5.2032078084486884, 0.15099688352787533, 0.81774098412496898, 6.7915196037680303,
         0.094525351079139841, 0.62760187959173108, 5.2926845387227957},
        {0.17836920962944247, 0.46315362409967853, -0.43150925798587647, -0.93535687310888471, 0.8811873514294768,
         -0.63661976751353966, -0.62664800462432146, 0.37537033690291666, 0.071294081974113466, 0.29181789241975908,
         -1.3681134134962321, 7.5460645209766248, 0.35608393372570013, -1.5922101562343727, 8.7304879383002696,
         -0.3127627598964331, -1.1687399729108221, 8.2555025277573062},
        {-0.065453691584987039, 0.90256343457159383, 0.70783365122602349, 0.53363632748420287, 0.68467311178800405,
         0.91077543874870659, 0.51251155587165953, -0.72676908915507266, -0.63232229139694218, -0.03284686068760978,
         -0.28644003189010026, 6.773869909249612, -0.039458892611029861, -0.26245731797913918, 6.1053255776595003,
         -1.170530755213375, 1.4937134646401742, 6.2068468624371347},
        {-0.66694017579486775, -0.83450088177002368, -0.23510221382027208, -0.17633986449300521, 0.36673957722806994,
         0.41663761302288393, -0.25712656410583001, -0.90223697896518662, 0.33528259889797574, -1.4088651105925978,
         -1.1644135523626205, 4.8842742797668803, -0.03465707308662519, -1.393721250558023, 4.4751259486212032,
         -1.2168981799619649, -0.98745420997260125, 4.2287528854145506}};
    for (const double* sc : scenes)
    {
        const Vec3d X[3] = {Vec3d(sc), Vec3d(sc + 3), Vec3d(sc + 6)}, C[3] = {Vec3d(sc + 9), Vec3d(sc + 12), Vec3d(sc + 15)};
        Matx33d R[4];
        Vec3d t[4];
        const int k = poly4::e3q3::solveP3P(X, C, R, t);
        double best = HUGE_VAL;
        for (int i = 0; i < k; i++)
        {
            double worst = 0;
            for (int j = 0; j < 3; j++)
                worst = std::max(worst, cv::norm(R[i] * X[j] + t[i] - C[j]) / cv::norm(C[j]));
            best = std::min(best, worst);
        }
        EXPECT_LE(best, 1e-6) << "scene starting " << sc[0] << ", " << k << " solutions";
    }
}

TEST(Poly4_E3Q3_P3P, solveP3P_finds_what_cv_solveP3P_AP3P_finds)
{
    RNG rng(22);
    for (int n = 0; n < 1000; n++)
    {
        const Scene s = randomScene(rng);
        const Matx33d K(800, 0, 320, 0, 800, 240, 0, 0, 1);
        std::vector<Point2d> image;
        for (const Vec3d& r : s.rays)
            image.push_back(Point2d(800 * r[0] + 320, 800 * r[1] + 240));
        std::vector<Mat> rv, tv, rvCv, tvCv;
        const int k = poly4::solveP3P(s.X, image, K, noArray(), rv, tv, poly4::SOLVEPNP_P3P_E3Q3);
        const int kCv = cv::solveP3P(s.X, image, K, noArray(), rvCv, tvCv, SOLVEPNP_AP3P);
        ASSERT_EQ(static_cast<int>(rv.size()), k);
        for (int j = 0; j < kCv; j++)
        {
            Matx33d Rcv;
            Rodrigues(rvCv[j], Rcv);
            // (AP3P also returns poses that do not put the points on their rays, or put them behind)
            bool exact = true;
            for (int i = 0; i < 3; i++)
            {
                const Vec3d c = Rcv * s.X[i] + Vec3d(tvCv[j]);
                exact = exact && c[2] > 0 && cv::norm(Vec2d(c[0] / c[2] - s.rays[i][0], c[1] / c[2] - s.rays[i][1])) < 1e-8;
            }
            if (!exact)
                continue;
            double best = HUGE_VAL;
            for (int i = 0; i < k; i++)
            {
                Matx33d Ri;
                Rodrigues(rv[i], Ri);
                EXPECT_EQ(rv[i].type(), CV_64F);
                EXPECT_EQ(rv[i].size(), Size(1, 3));
                best = std::min(best, std::max(cv::norm(Ri - Rcv, NORM_INF), cv::norm(tv[i] - tvCv[j]) / cv::norm(tvCv[j])));
            }
            EXPECT_LE(best, 1e-6) << n;  // (AP3P's own solutions are accurate to about 1e-8)
        }
    }
}

TEST(Poly4_E3Q3_P3P, four_points_give_the_pose_the_fourth_fits)
{
    RNG rng(23);
    const Matx33d K(800, 0, 320, 0, 800, 240, 0, 0, 1);
    for (int n = 0; n < 300; n++)
    {
        const Scene s = randomScene(rng, 4);
        std::vector<Point2d> image;
        for (const Vec3d& r : s.rays)
            image.push_back(Point2d(800 * r[0] + 320, 800 * r[1] + 240));
        std::vector<Vec3d> rv, tv;
        ASSERT_EQ(poly4::solveP3P(s.X, image, K, noArray(), rv, tv, poly4::SOLVEPNP_P3P_E3Q3), 1);
        Matx33d R;
        Rodrigues(rv[0], R);
        EXPECT_LE(poseError(R, tv[0], s), 1e-6) << n;
        Vec3d r1, t1;
        ASSERT_TRUE(poly4::solvePnP(s.X, image, K, noArray(), r1, t1, false, poly4::SOLVEPNP_P3P_E3Q3));
        Rodrigues(r1, R);
        EXPECT_LE(poseError(R, t1, s), 1e-6) << n;
    }
}

TEST(Poly4_E3Q3_P3P, the_flag_in_solvePnPGeneric_solvePnP_and_the_ransac)
{
    RNG rng(24);
    const Matx33d K(800, 0, 320, 0, 800, 240, 0, 0, 1);
    // 3 points: every solution, as solveP3P
    const Scene three = randomScene(rng);
    std::vector<Point2d> image3;
    for (const Vec3d& r : three.rays)
        image3.push_back(Point2d(800 * r[0] + 320, 800 * r[1] + 240));
    std::vector<Mat> rv, tv, rvP3P, tvP3P;
    Mat errors;
    const int k = poly4::solvePnPGeneric(three.X, image3, K, noArray(), rv, tv, false, poly4::SOLVEPNP_P3P_E3Q3, noArray(),
                                         noArray(), errors);
    EXPECT_EQ(k, poly4::solveP3P(three.X, image3, K, noArray(), rvP3P, tvP3P, poly4::SOLVEPNP_P3P_E3Q3));
    ASSERT_GE(k, 1);
    EXPECT_EQ(errors.rows, k);
    for (int i = 0; i < k; i++)
        EXPECT_LE(errors.at<double>(i), 1e-6);
    // 20 noisy points (0.5 px): the seed search with P3P seeds, as accurate as POLY4's
    const Scene many = randomScene(rng, 20);
    std::vector<Point2d> image;
    for (const Vec3d& r : many.rays)
        image.push_back(Point2d(800 * r[0] + 320 + rng.gaussian(0.5), 800 * r[1] + 240 + rng.gaussian(0.5)));
    Vec3d rE3Q3, tE3Q3, rPoly4, tPoly4;
    ASSERT_TRUE(poly4::solvePnP(many.X, image, K, noArray(), rE3Q3, tE3Q3, false, poly4::SOLVEPNP_P3P_E3Q3));
    ASSERT_TRUE(poly4::solvePnP(many.X, image, K, noArray(), rPoly4, tPoly4, false, poly4::SOLVEPNP_POLY4));
    EXPECT_LE(cv::norm(rE3Q3 - rPoly4), 1e-6);  // the same minimum of the reprojection error
    EXPECT_LE(cv::norm(tE3Q3 - tPoly4), 1e-6 * cv::norm(tPoly4));
    // with 40% outliers: the RANSAC on P3P seeds finds the inliers
    std::vector<Point2d> withOutliers = image;
    for (int i = 0; i < 8; i++)
        withOutliers[i] = Point2d(rng.uniform(0, 640), rng.uniform(0, 480));
    poly4::RansacParams params;
    params.solver = poly4::SOLVEPNP_P3P_E3Q3;
    params.threshold = 3;
    std::vector<int> inliers;
    Vec3d r, t;
    ASSERT_TRUE(poly4::solvePnPRansac(many.X, withOutliers, K, noArray(), r, t, inliers, params));
    EXPECT_GE(inliers.size(), 12u);
    EXPECT_LE(cv::norm(r - rPoly4), 0.01);
    ASSERT_TRUE(poly4::solvePnPRansac(many.X, withOutliers, K, noArray(), r, t, false, 100, 3.0f, 0.99, inliers,
                                      poly4::SOLVEPNP_P3P_E3Q3));
    EXPECT_LE(cv::norm(r - rPoly4), 0.01);
}

TEST(Poly4_E3Q3_P3P, other_flags_are_cv_solveP3P_and_bad_input_is_named)
{
    RNG rng(25);
    const Scene s = randomScene(rng);
    const Matx33d K(800, 0, 320, 0, 800, 240, 0, 0, 1);
    std::vector<Point2d> image;
    for (const Vec3d& r : s.rays)
        image.push_back(Point2d(800 * r[0] + 320, 800 * r[1] + 240));
    std::vector<Mat> rv, tv, rvCv, tvCv;
    EXPECT_EQ(poly4::solveP3P(s.X, image, K, noArray(), rv, tv, SOLVEPNP_AP3P),
              cv::solveP3P(s.X, image, K, noArray(), rvCv, tvCv, SOLVEPNP_AP3P));
    for (size_t i = 0; i < rv.size(); i++)
        EXPECT_EQ(cv::norm(rv[i], rvCv[i], NORM_INF), 0);
    // collinear object points: no pose, and nothing written
    std::vector<Vec3d> collinear = {Vec3d(0, 0, 0), Vec3d(1, 0, 0), Vec3d(2, 0, 0)};
    EXPECT_EQ(poly4::solveP3P(collinear, image, K, noArray(), rv, tv, poly4::SOLVEPNP_P3P_E3Q3), 0);
    EXPECT_TRUE(rv.empty());
    // two points on one ray (the same image point)
    std::vector<Point2d> coincident = {image[0], image[0], image[2]};
    const int k = poly4::solveP3P(s.X, coincident, K, noArray(), rv, tv, poly4::SOLVEPNP_P3P_E3Q3);
    for (int i = 0; i < k; i++)
        EXPECT_TRUE(std::isfinite(cv::norm(rv[i])) && std::isfinite(cv::norm(tv[i])));
    std::vector<Vec3d> five(5, Vec3d(1, 2, 3));
    std::vector<Point2d> image5(5, Point2d(1, 2));
    expectCvError([&] { poly4::solveP3P(five, image5, K, noArray(), rv, tv, poly4::SOLVEPNP_P3P_E3Q3); },
                  "must hold 3 or 4 points");
    std::vector<Vec3d> withNan = s.X;
    withNan[1][2] = std::numeric_limits<double>::quiet_NaN();
    expectCvError([&] { poly4::solveP3P(withNan, image, K, noArray(), rv, tv, poly4::SOLVEPNP_P3P_E3Q3); }, "objectPoints");
    std::vector<Point2d> two = {image[0], image[1]};
    std::vector<Vec3d> twoX = {s.X[0], s.X[1]};
    expectCvError([&] { poly4::solveP3P(twoX, two, K, noArray(), rv, tv, poly4::SOLVEPNP_P3P_E3Q3); }, "3");
}

}}  // namespace opencv_test

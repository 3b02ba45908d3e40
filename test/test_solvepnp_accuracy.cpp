// OpenCV's accuracy protocol for solvePnP (modules/calib3d/test/test_solvepnp_ransac.cpp, 4.x):
// 1000 random cases per mode (camera fx, fy, cx, cy in [1e-3, 100], a random pose with every point in
// front, projections stored as float), non-planar (500 points), planar (30) and planar tag (4), with
// and without distortion. A case passes when the L2 distances of rvec and tvec to the truth are both
// below eps. OpenCV asks 70% of its methods at their own eps; POLY4 must pass 99% at eps = 1e-6.
// OpenCV's pose generator gives up after 10 draws and then keeps a pose that puts some points behind
// the camera (about a quarter of the planar cases). Those are counted apart, and the 99% is over the
// other cases: for them POLY4 must return false (it refuses a planar image whose homography puts
// points behind the camera; a few with points only just behind get through) and never a pose with a
// point behind the camera.
#include "opencv_protocol.hpp"

namespace opencv_test { namespace {

struct ProtocolResult
{
    int passed = 0, failedToSolve = 0, cases = 0;
    int behindCamera = 0, behindAccepted = 0;  //!< cases with points behind the camera; those solved anyway
    int acceptedWithPointsBehind = 0;          //!< of those, solutions that put a point behind the camera
    double medianRot = 0, medianTrans = 0;
};

ProtocolResult runProtocol(int kind, bool distortion, int flag, int cases, double eps, bool floatImagePoints)
{
    RNG rng(0x1234 + kind);
    const vector<Point3f> points = protocolPoints(kind, rng);
    ProtocolResult res;
    vector<double> rotErr, transErr;
    for (int c = 0; c < cases; c++)
    {
        const ProtocolCase pc = protocolCase(points, distortion, rng);
        const Mat &K = pc.K, &dist = pc.dist, &rvecTrue = pc.rvecTrue, &tvecTrue = pc.tvecTrue;
        const vector<Point2d>& projected64 = pc.projected;
        vector<Point2f> projected32(projected64.begin(), projected64.end());
        InputArray projected = floatImagePoints ? _InputArray(projected32) : _InputArray(projected64);
        Mat rvec, tvec;
        const bool inFront = pc.inFront;
        if (!inFront)
        {
            res.behindCamera++;
            if (poly4::solvePnP(points, projected, K, dist, rvec, tvec, false, flag))
            {
                res.behindAccepted++;
                Matx33d Rs;
                Rodrigues(rvec, Rs);
                for (const Point3f& p : points)
                    if ((Rs * Vec3d(p.x, p.y, p.z) + Vec3d(tvec))[2] <= 0)
                    {
                        res.acceptedWithPointsBehind++;
                        break;
                    }
            }
            continue;
        }
        res.cases++;
        if (!poly4::solvePnP(points, projected, K, dist, rvec, tvec, false, flag))
        {
            res.failedToSolve++;
            rotErr.push_back(DBL_MAX);
            transErr.push_back(DBL_MAX);
            continue;
        }
        const double dr = cv::norm(rvec, rvecTrue, NORM_L2), dt = cv::norm(tvec, tvecTrue, NORM_L2);
        rotErr.push_back(dr);
        transErr.push_back(dt);
        res.passed += (dr < eps && dt < eps) ? 1 : 0;
    }
    const size_t mid = rotErr.size() / 2;
    std::nth_element(rotErr.begin(), rotErr.begin() + mid, rotErr.end());
    std::nth_element(transErr.begin(), transErr.begin() + mid, transErr.end());
    res.medianRot = rotErr[mid];
    res.medianTrans = transErr[mid];
    return res;
}

// (kind, distortion, image points stored as float as in OpenCV's file, the module's flag)
typedef testing::TestWithParam<std::tuple<int, bool, bool, int>> Poly4_SolvePnP_Accuracy;

TEST_P(Poly4_SolvePnP_Accuracy, opencv_protocol)
{
    const int kind = std::get<0>(GetParam());
    const bool distortion = std::get<1>(GetParam()), floatPoints = std::get<2>(GetParam());
    const int flag = std::get<3>(GetParam());
    const ProtocolResult poly4 = runProtocol(kind, distortion, flag, 1000, 1e-6, floatPoints);
    const ProtocolResult iterative = runProtocol(kind, distortion, SOLVEPNP_ITERATIVE, 1000, 1e-6, floatPoints);
    std::cout << (flag == poly4::SOLVEPNP_POLY4 ? "POLY4 " : "GAO_TANG ") << 100.0 * poly4.passed / poly4.cases << "% of " << poly4.cases << " (median rvec err "
              << poly4.medianRot << ", tvec err " << poly4.medianTrans << ", " << poly4.failedToSolve
              << " returned false); ITERATIVE " << 100.0 * iterative.passed / iterative.cases << "%; "
              << poly4.behindCamera << " cases with points behind the camera, " << poly4.behindAccepted
              << " of them solved by POLY4, " << iterative.behindAccepted << " by ITERATIVE" << std::endl;
    if (floatPoints)
    {
        // Float storage rounds a pixel to ~6e-8 of (|u| + cx): at fx = 1e-3..1 that is a normalized error
        // of 1e-5 and more, a pose error above 1e-6 for every method. There POLY4 must do as well as
        // OpenCV's own iterative refinement on the same data (one case in 200 of slack).
        EXPECT_GE(poly4.passed, iterative.passed - 5);
    }
    else
        EXPECT_GE(poly4.passed, 0.99 * poly4.cases);  // distortion included (undistortion by Newton)
    EXPECT_GE(poly4.cases, 700);
    EXPECT_EQ(poly4.acceptedWithPointsBehind, 0);
    EXPECT_LE(poly4.behindAccepted, 0.02 * poly4.behindCamera);  // measured: 0 of 236 and 0 of 256
}

INSTANTIATE_TEST_CASE_P(Poly4, Poly4_SolvePnP_Accuracy,
                        testing::Combine(testing::Values(int(NONPLANAR), int(PLANAR), int(PLANAR_TAG)),
                                         testing::Bool(), testing::Bool(),
                                         testing::Values(int(poly4::SOLVEPNP_POLY4), int(poly4::SOLVEPNP_GAO_TANG))));

}}  // namespace opencv_test

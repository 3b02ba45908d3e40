// A pose never worse than a peer's, call by call (issue 19, "accuracy as reliability"): on ordinary
// noisy 4-point problems POLY4's RMS reprojection error is within 1% + 0.01 px of the best of OpenCV's
// solvers' poses, each refined by the module's own refinement, on at least 99.9% of the calls.
#include "test_precomp.hpp"

namespace opencv_test { namespace {

struct PeerScene
{
    vector<Point3d> object;
    vector<Point2d> image;
};

PeerScene peerScene(RNG& rng, bool planar, double noise, const Matx33d& K)
{
    PeerScene s;
    for (int i = 0; i < 4; i++)
        s.object.push_back(Point3d(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), planar ? 0.0 : rng.uniform(-1.0, 1.0)));
    const Vec3d rvec(rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0));
    const double depth = rng.uniform(4.0, 8.0);
    const Vec3d tvec(rng.uniform(-0.3, 0.3) * depth, rng.uniform(-0.2, 0.2) * depth, depth);
    projectPoints(s.object, rvec, tvec, K, noArray(), s.image);
    for (Point2d& p : s.image)
        p += Point2d(rng.gaussian(noise), rng.gaussian(noise));
    return s;
}

double rmsError(const PeerScene& s, const Matx33d& K, const Mat& rvec, const Mat& tvec)
{
    vector<Point2d> projected;
    projectPoints(s.object, rvec, tvec, K, noArray(), projected);
    return cv::norm(projected, s.image, NORM_L2) / std::sqrt(2.0 * s.object.size());
}

bool inFront(const PeerScene& s, const Mat& rvec, const Mat& tvec)
{
    Matx33d R;
    Rodrigues(rvec, R);
    for (const Point3d& p : s.object)
        if (!((R * Vec3d(p) + Vec3d(tvec))[2] > 0))
            return false;
    return true;
}

// the best RMS error of the peers' poses (every pose of their solvePnPGeneric), each refined by
// solvePnPRefineCeres, among those with every point in front of the camera
double bestPeerRms(const PeerScene& s, const Matx33d& K, bool planar)
{
    double best = HUGE_VAL;
    vector<int> peers = {SOLVEPNP_AP3P, SOLVEPNP_SQPNP, SOLVEPNP_EPNP};
    if (planar)
        peers.push_back(SOLVEPNP_IPPE);
    for (int flag : peers)
    {
        vector<Mat> rvecs, tvecs;
        int n = 0;
        try
        {
            n = solvePnPGeneric(s.object, s.image, K, noArray(), rvecs, tvecs, false, static_cast<SolvePnPMethod>(flag));
        }
        catch (const cv::Exception&)
        {
            continue;
        }
        for (int k = 0; k < n; k++)
        {
            Mat r = rvecs[k].clone(), t = tvecs[k].clone();
            if (!checkRange(r) || !checkRange(t))
                continue;
            poly4::solvePnPRefineCeres(s.object, s.image, K, noArray(), r, t,
                                       TermCriteria(TermCriteria::COUNT + TermCriteria::EPS, 100, 1e-14));
            if (inFront(s, r, t))
                best = std::min(best, rmsError(s, K, r, t));
        }
    }
    return best;
}

typedef testing::TestWithParam<bool> Poly4_PeerAccuracy;

TEST_P(Poly4_PeerAccuracy, four_points_under_noise_no_worse_than_the_best_peer)
{
    const bool planar = GetParam();
    const Matx33d K(800, 0, 320, 0, 800, 240, 0, 0, 1);
    RNG rng(planar ? 20261219 : 20261218);
    int calls = 0, worse = 0;
    double worst = 0;
    for (double noise : {0.5, 1.0, 2.0})
        for (int c = 0; c < 2000; c++)
        {
            const PeerScene s = peerScene(rng, planar, noise, K);
            const double peer = bestPeerRms(s, K, planar);
            Mat rvec, tvec;
            const bool ok = poly4::solvePnP(s.object, s.image, K, noArray(), rvec, tvec, false, poly4::SOLVEPNP_POLY4);
            calls++;
            const double ours = ok ? rmsError(s, K, rvec, tvec) : HUGE_VAL;
            if (ours > 1.01 * peer + 0.01)
            {
                worse++;
                worst = std::max(worst, ours - peer);
                if (worse <= 20)
                    std::cout << "noise " << noise << ", case " << c << ": POLY4 " << ours << " px, best peer " << peer
                              << " px" << std::endl;
            }
        }
    std::cout << (planar ? "planar" : "non-planar") << ": POLY4 worse than the best refined peer in " << worse << " of "
              << calls << " calls (largest excess " << worst << " px)" << std::endl;
    EXPECT_LE(worse, 0.001 * calls);
}

INSTANTIATE_TEST_CASE_P(Poly4, Poly4_PeerAccuracy, testing::Values(false, true));

// Nearly collinear objects, noise-free: four points within 1e-4 to 1e-3 of a line (of length up to
// 2). Exact (RMS below 1e-6 px: 1e-9 of the focal length) wherever a refined peer is.
TEST(Poly4_PeerAccuracy, nearly_collinear_four_points_exact_where_a_peer_is)
{
    const Matx33d K(800, 0, 320, 0, 800, 240, 0, 0, 1);
    RNG rng(4);
    int peerExact = 0, missed = 0, solved = 0;
    for (int trial = 0; trial < 400; trial++)
    {
        const double offset = std::pow(10.0, rng.uniform(-4.0, -3.0));
        const Vec3d d = normalize(Vec3d(rng.gaussian(1), rng.gaussian(1), rng.gaussian(1)));
        const Vec3d u = normalize(d.cross(Vec3d(rng.gaussian(1), rng.gaussian(1), rng.gaussian(1)))), v = d.cross(u);
        PeerScene s;
        for (int i = 0; i < 4; i++)
            s.object.push_back(Point3d(rng.uniform(-1.0, 1.0) * d + offset * rng.gaussian(1) * u + offset * rng.gaussian(1) * v));
        const Vec3d rvec(rng.gaussian(1), rng.gaussian(1), rng.gaussian(1));
        const Vec3d tvec(rng.gaussian(0.3), rng.gaussian(0.3), 6 + rng.gaussian(0.3));
        projectPoints(s.object, rvec, tvec, K, noArray(), s.image);
        const double peer = bestPeerRms(s, K, false);
        if (!(peer < 1e-6))
            continue;
        peerExact++;
        Mat r, t;
        const bool ok = poly4::solvePnP(s.object, s.image, K, noArray(), r, t, false, poly4::SOLVEPNP_POLY4);
        solved += ok ? 1 : 0;
        if (!ok || !(rmsError(s, K, r, t) < 1e-6))
        {
            missed++;
            if (missed <= 5)
                std::cout << "trial " << trial << ": POLY4 " << (ok ? rmsError(s, K, r, t) : HUGE_VAL) << " px" << std::endl;
        }
    }
    std::cout << "a refined peer exact in " << peerExact << " of 400; POLY4 not exact in " << missed << " of those ("
              << peerExact - solved << " returned false)" << std::endl;
    EXPECT_GE(peerExact, 300);
    EXPECT_LE(missed, 0.001 * peerExact);
}

// Distant objects, noise-free: 10 points at 1e3 to 1e5 times their size, where the view is nearly
// affine and the flipped (Necker) pose is a near minimum (0.1-0.4 px on an image of a few pixels).
// Exact wherever a refined peer is.
TEST(Poly4_PeerAccuracy, distant_objects_exact_where_a_peer_is)
{
    const Matx33d K(800, 0, 320, 0, 800, 240, 0, 0, 1);
    RNG rng(9);
    int peerExact = 0, missed = 0;
    for (double ratio : {1e3, 1e4, 1e5})
        for (int trial = 0; trial < 200; trial++)
        {
            PeerScene s;
            for (int i = 0; i < 10; i++)
                s.object.push_back(Point3d(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0)));
            const Vec3d rvec(rng.gaussian(1), rng.gaussian(1), rng.gaussian(1));
            const double depth = ratio * rng.uniform(1.0, 2.0);
            const Vec3d tvec(rng.uniform(-0.2, 0.2) * depth, rng.uniform(-0.2, 0.2) * depth, depth);
            projectPoints(s.object, rvec, tvec, K, noArray(), s.image);
            Mat r = Mat(rvec).clone(), t;
            // the peer: EPnP refined (SQPnP refuses points this close in the image)
            if (!solvePnP(s.object, s.image, K, noArray(), r, t, false, SOLVEPNP_EPNP))
                continue;
            poly4::solvePnPRefineCeres(s.object, s.image, K, noArray(), r, t,
                                       TermCriteria(TermCriteria::COUNT + TermCriteria::EPS, 100, 1e-14));
            if (!(rmsError(s, K, r, t) < 1e-6))
                continue;
            peerExact++;
            Mat r2, t2;
            const bool ok = poly4::solvePnP(s.object, s.image, K, noArray(), r2, t2, false, poly4::SOLVEPNP_POLY4);
            if (!ok || !(rmsError(s, K, r2, t2) < 1e-6))
            {
                missed++;
                if (missed <= 5)
                    std::cout << "depth/size " << ratio << ", trial " << trial << ": POLY4 "
                              << (ok ? rmsError(s, K, r2, t2) : HUGE_VAL) << " px" << std::endl;
            }
        }
    std::cout << "a refined peer exact in " << peerExact << " of 600; POLY4 not exact in " << missed << std::endl;
    EXPECT_GE(peerExact, 500);
    EXPECT_LE(missed, 0.001 * peerExact);
}

// A square-ish planar object seen nearly edge-on (its image a thin strip; case 1268 at 2 px of the
// planar family above): the quadrics' seeds find no pose there, the P3P seeds do, as the peers do.
TEST(Poly4_PeerAccuracy, planar_object_seen_nearly_edge_on)
{
    const Matx33d K(800, 0, 320, 0, 800, 240, 0, 0, 1);
    PeerScene s;
    s.object = {{0.36112067465225373, -0.34576048500354983, 0},
                {0.79758062700332522, 0.27731877736269572, 0},
                {-0.62349557332084038, -0.94472166086160247, 0},
                {0.75482967510237908, 0.93167988351960029, 0}};
    s.image = {{182.9381105496727, 165.63842072078501},
               {177.37169012235563, 136.3928637925531},
               {197.87722298145707, 185.727718148257},
               {164.21744163851017, 73.424419090547076}};
    const double peer = bestPeerRms(s, K, true);
    ASSERT_LT(peer, 3.0);  // (2.33 px: the data's own noise, 2 px)
    Mat rvec, tvec;
    ASSERT_TRUE(poly4::solvePnP(s.object, s.image, K, noArray(), rvec, tvec, false, poly4::SOLVEPNP_POLY4));
    EXPECT_TRUE(inFront(s, rvec, tvec));
    EXPECT_LE(rmsError(s, K, rvec, tvec), 1.01 * peer + 0.01);
    vector<Mat> rvecs, tvecs;
    EXPECT_GE(poly4::solvePnPGeneric(s.object, s.image, K, noArray(), rvecs, tvecs, false, poly4::SOLVEPNP_POLY4), 1);
}

}}  // namespace opencv_test

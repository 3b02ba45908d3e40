// The fuzz target: one input byte string drives one public entry point (solvePnP, solvePnPGeneric,
// solvePnPRefineCeres and solvePnPRansac with every flag, solveP4PBatch, p4pBatchPoses, solveP3PBatch,
// refineSquareTagPose, solve3Q3 and solve3Q3Batch, solveP3P, the P4Pf calls with solveP4PfBatch,
// calibrateHandEyeKnownTranslation) with arrays of any count, type, layout and content. The oracle: only
// cv::Exception escapes; a true POLY4 result is a finite pose with every point in front of the camera;
// Generic's errors are finite, sorted and the returned poses' own; solvePnP and Generic agree on
// whether a pose exists; RANSAC's inliers are valid indices; every call returns within a time bound.
// A violation prints what failed and aborts (a finding for libFuzzer and for the random driver).
#include "fuzz_target.hpp"
#include "fuzz_input.hpp"
#include "pose_layouts.hpp"

#include <opencv2/poly4/pose_module.hpp>
#include <opencv2/poly4.hpp>
#include <opencv2/poly4/batch.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>

namespace poly4_fuzz {

namespace {

// the time bound of one call: 20 s, or POLY4_FUZZ_SECONDS_PER_CALL (sanitized builds run 10-30x slower)
double secondsPerCall()
{
    static const double seconds = [] {
        const char* v = std::getenv("POLY4_FUZZ_SECONDS_PER_CALL");
        return v ? std::atof(v) : 20.0;
    }();
    return seconds;
}

[[noreturn]] void violation(const char* what)
{
    std::fprintf(stderr, "poly4 fuzz: oracle violated: %s\n", what);
    std::abort();
}

void require(bool ok, const char* what)
{
    if (!ok)
        violation(what);
}

struct Problem
{
    cv::Mat object, image, K, dist;
    std::vector<double> objectValues, imageValues;
    cv::Matx33d Kvalues;
    int count = 0;
};

Problem problem(FuzzInput& in)
{
    Problem p;
    p.count = in.pick(8) == 0 ? 4 * in.pick(64) : 3 + in.pick(12);
    sceneValues(in, p.count, p.objectValues, p.imageValues, p.Kvalues);
    p.object = pointArray(in, p.objectValues, p.count, 3);
    p.image = pointArray(in, p.imageValues, in.pick(16) == 0 ? p.count / 2 : p.count, 2);
    p.K = cameraMatrix(in, p.Kvalues);
    p.dist = distortion(in);
    return p;
}

bool isModuleFlag(int flag)
{
    return flag == cv::poly4::SOLVEPNP_POLY4 || flag == cv::poly4::SOLVEPNP_GAO_TANG || flag == cv::poly4::SOLVEPNP_P3P_E3Q3;
}

int flagOf(FuzzInput& in)
{
    static const int flags[] = {cv::poly4::SOLVEPNP_POLY4, cv::poly4::SOLVEPNP_POLY4, cv::poly4::SOLVEPNP_POLY4,
                                cv::poly4::SOLVEPNP_POLY4, cv::poly4::SOLVEPNP_POLY4, cv::poly4::SOLVEPNP_GAO_TANG,
                                cv::SOLVEPNP_ITERATIVE, cv::SOLVEPNP_EPNP, cv::SOLVEPNP_P3P, cv::SOLVEPNP_AP3P,
                                cv::SOLVEPNP_SQPNP, cv::SOLVEPNP_IPPE, cv::SOLVEPNP_IPPE_SQUARE, 77, -1,
                                cv::poly4::SOLVEPNP_P3P_E3Q3};  // (new flags at the end: the regressions' choices stay)
    return flags[in.pick(sizeof(flags) / sizeof(flags[0]))];
}

bool finite(const cv::Mat& m)
{
    return !m.empty() && cv::checkRange(m);
}

// the pose puts every point in front of the camera (the object points read back as doubles)
bool inFront(const Problem& p, const cv::Mat& rvec, const cv::Mat& tvec)
{
    cv::Matx33d R;
    cv::Mat r64, t64;
    rvec.convertTo(r64, CV_64F);
    tvec.convertTo(t64, CV_64F);
    cv::Rodrigues(r64.reshape(1, 3), R);
    const cv::Vec3d t(t64.ptr<double>());
    for (int i = 0; i < p.count; i++)
    {
        const cv::Vec3d X = R * cv::Vec3d(&p.objectValues[3 * i]) + t;
        if (!(X[2] > 0))
            return false;
    }
    return true;
}

// the RMS reprojection error of a pose, as cv::solvePnPGeneric defines it
double rmsOf(const Problem& p, const cv::Mat& rvec, const cv::Mat& tvec)
{
    cv::Mat obj, img, proj;
    p.object.reshape(1, p.count).convertTo(obj, CV_64F);
    p.image.reshape(1, p.count).convertTo(img, CV_64F);
    cv::projectPoints(obj.reshape(3), rvec, tvec, p.K, p.dist, proj);
    return cv::norm(proj.reshape(1, p.count), img, cv::NORM_L2) / std::sqrt(2.0 * p.count);  // OpenCV: over 2N coordinates
}

// a 3-vector in one of the layouts a pose output may have: 3x1, 1x3, 1x1 three-channel, CV_64F or CV_32F
cv::Mat poseVector(int layout, const cv::Vec3d& v)
{
    cv::Mat m(v);
    if (layout % 3 == 1)
        m = m.t();
    else if (layout % 3 == 2)
        m = m.reshape(3, 1);
    cv::Mat out;
    m.convertTo(out, layout >= 3 ? CV_32F : CV_64F);
    return out;
}

cv::Vec3d valuesOf(const cv::Mat& m)
{
    cv::Mat d;
    m.reshape(1, 3).convertTo(d, CV_64F);
    return cv::Vec3d(d.ptr<double>());
}

void fuzzSolvePnP(FuzzInput& in, const Problem& p)
{
    const int flag = flagOf(in);
    const bool guess = in.pick(4) == 0;
    const int layout = in.pick(6);
    cv::Mat rvec = poseVector(layout, in.vec3());
    cv::Mat tvec = poseVector(layout, in.vec3() + cv::Vec3d(0, 0, 1));
    const bool ok = cv::poly4::solvePnP(p.object, p.image, p.K, p.dist, rvec, tvec, guess, flag);
    if (ok && isModuleFlag(flag))
    {
        require(finite(rvec) && finite(tvec), "solvePnP (module flag) returned true with a non-finite pose");
        if (!guess)
            require(inFront(p, rvec, tvec), "solvePnP (module flag) returned a pose with a point behind the camera");
    }
}

// the largest magnitude among the image points and the camera matrix
double pixelScale(const Problem& p)
{
    double a, b;
    cv::minMaxIdx(cv::abs(p.image.reshape(1, 1)), nullptr, &a);
    cv::minMaxIdx(cv::abs(p.K.reshape(1, 1)), nullptr, &b);
    return std::max(a, b);
}

// Generic's solutions against the oracle: finite, sorted, every point in front of the camera, each
// reported error the returned pose's own (recomputed by cv::projectPoints from the pose as returned)
void checkGenericSolutions(const Problem& p, const std::vector<cv::Mat>& rvecs, const std::vector<cv::Mat>& tvecs,
                           const cv::Mat& errors)
{
    const int n = static_cast<int>(rvecs.size());
    std::vector<double> e;
    if (n > 0)
        errors.reshape(1, 1).convertTo(e, CV_64F);
    require((int)e.size() == n, "Generic's reprojectionError has one value per solution");
    for (int i = 0; i < n; i++)
    {
        require(finite(rvecs[i]) && finite(tvecs[i]), "Generic returned a non-finite pose");
        require(std::isfinite(e[i]) && e[i] >= 0, "Generic returned a non-finite error");
        require(i == 0 || e[i] >= e[i - 1], "Generic's errors are not sorted");
        require(inFront(p, rvecs[i], tvecs[i]), "Generic returned a pose with a point behind the camera");
        const double rms = rmsOf(p, rvecs[i], tvecs[i]);
        // (rounding: relative to the error, and to the scale of the pixel coordinates themselves)
        if (!(std::abs(rms - e[i]) <= 1e-6 * (1 + rms) + 1e-12 * pixelScale(p)))
        {
            char what[256];
            std::snprintf(what, sizeof(what),
                          "Generic's reported error is not the returned pose's (solution %d of %d: reported %.9g, pose's %.9g; "
                          "%d points, object type %d, image type %d, pose type %d, %d distortion coefficients)",
                          i, n, e[i], rms, p.count, p.object.type(), p.image.type(), rvecs[i].type(), (int)p.dist.total());
            if (std::getenv("POLY4_FUZZ_WHY"))
            {
                cv::FileStorage fs("poly4-fuzz-problem.yml", cv::FileStorage::WRITE);
                fs << "object" << p.object << "image" << p.image << "K" << p.K << "dist" << p.dist << "rvec" << rvecs[i]
                   << "tvec" << tvecs[i] << "reported" << e[i];
            }
            violation(what);
        }
    }
}

void fuzzGeneric(FuzzInput& in, const Problem& p)
{
    const int flag = flagOf(in);
    std::vector<cv::Mat> rvecs, tvecs;
    cv::Mat errors;
    const int n = cv::poly4::solvePnPGeneric(p.object, p.image, p.K, p.dist, rvecs, tvecs, false, flag, cv::noArray(),
                                            cv::noArray(), errors);
    if (!isModuleFlag(flag))
        return;
    require(n >= 0 && n <= 4 && (int)rvecs.size() == n && (int)tvecs.size() == n, "Generic's count");
    checkGenericSolutions(p, rvecs, tvecs, errors);
    cv::Mat rvec, tvec;
    const bool ok = cv::poly4::solvePnP(p.object, p.image, p.K, p.dist, rvec, tvec, false, flag);
    require(ok == (n > 0), "solvePnP and solvePnPGeneric disagree on whether a pose exists");
    // (read after the others: inputs written before keep their meaning) the poses as float vectors and
    // the errors as float: the same oracle on what was returned
    if (in.pick(2) == 0)
        return;
    std::vector<cv::Vec3f> rf, tf;
    cv::Mat errorsF(0, 1, CV_32F);
    const int nf = cv::poly4::solvePnPGeneric(p.object, p.image, p.K, p.dist, rf, tf, false, flag, cv::noArray(),
                                             cv::noArray(), errorsF);
    require(nf == n && (int)rf.size() == nf && (int)tf.size() == nf, "Generic's count with float outputs");
    std::vector<cv::Mat> rm, tm;
    for (int i = 0; i < nf; i++)
    {
        rm.push_back(cv::Mat(cv::Vec3d(rf[i])));
        tm.push_back(cv::Mat(cv::Vec3d(tf[i])));
    }
    checkGenericSolutions(p, rm, tm, errorsF);
}

// the refinement in any pair of the layouts a pose may have (pose_layouts.hpp) gives what 3x1 CV_64F gives
// from the same values: the same doubles, or their float rounding in a float layout
void fuzzRefine(FuzzInput& in, const Problem& p)
{
    const cv::Vec3d r0 = in.vec3(), t0 = in.vec3() + cv::Vec3d(0, 0, 3);
    const int type = in.pick(4), maxCount = in.pick(8) == 0 ? in.int32() : in.pick(40);
    const double eps = in.pick(2) ? in.number() : 1e-9;
    const int lossChoice = in.pick(5);
    const int loss = lossChoice - (in.pick(8) == 0);  // -1 .. 4: two invalid values
    const double scale = in.pick(3) == 0 ? in.number() : 1.0;
    const int layout = in.pick(3);  // rvec and tvec alike, one of the three CV_64F Mat layouts
    // (read after the others: inputs written before mixed layouts keep their meaning)
    const bool mixed = in.pick(2) == 1;
    const int rLayout = mixed ? in.pick(PoseVector::kLayouts) : layout;
    const int tLayout = mixed ? in.pick(PoseVector::kLayouts) : layout;
    PoseVector rOther(rLayout, r0), tOther(tLayout, t0);
    cv::Mat rvec(rOther.values()), tvec(tOther.values());
    const cv::TermCriteria criteria(type, maxCount, eps);
    if (std::getenv("POLY4_FUZZ_WHY"))
        std::printf("solvePnPRefineCeres: criteria (%d, %d, %g), loss %d, scale %g, start r %g %g %g t %g %g %g, "
                    "layouts %d %d\n", type, maxCount, eps, loss, scale, r0[0], r0[1], r0[2], t0[0], t0[1], t0[2],
                    rLayout, tLayout);
    std::fflush(stdout);
    cv::poly4::solvePnPRefineCeres(p.object, p.image, p.K, p.dist, rvec, tvec, criteria, loss, scale);
    require(finite(rvec) && finite(tvec), "solvePnPRefineCeres left a non-finite pose");
    cv::poly4::solvePnPRefineCeres(p.object, p.image, p.K, p.dist, rOther.arg(), tOther.arg(), criteria, loss, scale);
    const cv::Vec3d r = valuesOf(rvec), t = valuesOf(tvec);
    if (std::getenv("POLY4_FUZZ_WHY"))
    {
        const cv::Vec3d ro = rOther.values(), to = tOther.values();
        std::printf("3x1: r %.17g %.17g %.17g t %.17g %.17g %.17g\nlayouts: r %.17g %.17g %.17g t %.17g %.17g %.17g\n",
                    r[0], r[1], r[2], t[0], t[1], t[2], ro[0], ro[1], ro[2], to[0], to[1], to[2]);
        std::fflush(stdout);
    }
    require(rOther.values() == (rOther.isFloat() ? roundedToFloat(r) : r) &&
                tOther.values() == (tOther.isFloat() ? roundedToFloat(t) : t),
            "solvePnPRefineCeres gives another pose in another pair of output layouts");
}

void checkInliers(const cv::Mat& inliers, int count)
{
    if (inliers.empty())
        return;
    require(inliers.type() == CV_32S && inliers.cols == 1, "RANSAC's inliers are not N x 1 CV_32S");
    for (int i = 0; i < inliers.rows; i++)
    {
        const int k = inliers.at<int>(i);
        require(k >= 0 && k < count && (i == 0 || k > inliers.at<int>(i - 1)), "RANSAC's inliers are not sorted indices");
    }
}

void fuzzRansac(FuzzInput& in, const Problem& p)
{
    cv::Mat rvec, tvec, inliers;
    bool ok;
    if (in.pick(2))
    {
        const int flag = flagOf(in);
        const int iterations = in.pick(300);
        const float threshold = in.pick(8) == 7 ? (float)in.number() : 1.0f + in.pick(8);
        const double confidence = in.pick(8) == 7 ? in.number() : 0.99;
        ok = cv::poly4::solvePnPRansac(p.object, p.image, p.K, p.dist, rvec, tvec, false, iterations, threshold, confidence,
                                       inliers, flag);
        if (!isModuleFlag(flag))
            return;
    }
    else
    {
        cv::poly4::RansacParams params;
        params.threshold = in.pick(8) == 7 ? in.number() : 3.0;  // (each a statement: read in order)
        params.confidence = in.pick(8) == 7 ? in.number() : 0.99;
        params.maxIterations = in.pick(4) == 0 ? in.int32() : in.pick(300);
        params.seedsPerFamily = in.pick(20) - 1;
        params.seedRejection = in.pick(2) ? in.number() : 3.0;
        params.unitingTolerance = in.pick(2) ? in.number() : 3.0;
        params.localOptimization = in.pick(2);
        params.finalLoss = in.pick(4);
        params.finalLoss -= in.pick(8) == 0;
        cv::poly4::RansacStats stats;
        ok = cv::poly4::solvePnPRansac(p.object, p.image, p.K, p.dist, rvec, tvec, inliers, params, &stats);
    }
    if (ok)
    {
        require(finite(rvec) && finite(tvec), "solvePnPRansac (module flag) returned true with a non-finite pose");
        require(inliers.rows >= 4, "solvePnPRansac (module flag) returned true with fewer than 4 inliers");
        checkInliers(inliers, p.count);
    }
}

// whether the row-major 3x3 at R is a rotation to 1e-6
bool isRotation(const double* R)
{
    const cv::Matx33d M(R);
    return cv::norm(M * M.t() - cv::Matx33d::eye(), cv::NORM_INF) <= 1e-6;
}

// whether row[from, to) is all zeros (a batch row past its count)
bool zerosFrom(const double* row, int from, int to)
{
    for (int i = from; i < to; i++)
        if (row[i] != 0)
            return false;
    return true;
}

// solveP3PBatch on the first three points of each 4-tuple (12 numbers a row): counts 0..4 summing to
// the total, finite poses with rotations, zeros past each count
void fuzzP3PBatch(const cv::Mat& quads, const cv::Mat& rayQuads)
{
    const cv::Mat X = quads.colRange(0, 9).clone(), L = rayQuads.colRange(0, 9).clone();
    cv::Mat poses, counts;
    const int total = cv::poly4::solveP3PBatch(X, L, poses, counts);
    int sum = 0;
    for (int r = 0; r < X.rows; r++)
    {
        const int k = counts.at<int>(r);
        require(k >= 0 && k <= 4, "solveP3PBatch: a count outside 0..4");
        sum += k;
        const double* row = poses.ptr<double>(r);
        for (int s = 0; s < k; s++)
        {
            require(cv::checkRange(cv::Mat(1, 12, CV_64F, const_cast<double*>(row + 12 * s))), "solveP3PBatch returned a non-finite pose");
            require(isRotation(row + 12 * s), "solveP3PBatch returned a non-rotation");
        }
        require(zerosFrom(row, 12 * k, 48), "solveP3PBatch: no zeros past the count");
    }
    require(total == sum, "solveP3PBatch: the total is not the sum of the counts");
}

void fuzzBatch(FuzzInput& in, const Problem& p)
{
    const int tuples = p.count / 4;
    cv::Mat P = p.object.isContinuous() ? p.object.reshape(1, 1) : p.object;
    cv::Mat L = p.image.isContinuous() ? p.image.reshape(1, 1) : p.image;
    if (in.pick(2) && tuples > 0)
    {
        cv::Mat obj, img;
        p.object.reshape(1, p.count).convertTo(obj, CV_64F);
        p.image.reshape(1, p.count).convertTo(img, CV_64F);
        cv::Mat rays(p.count, 3, CV_64F, cv::Scalar(1));
        img.copyTo(rays.colRange(0, 2));
        P = obj.rowRange(0, 4 * tuples).reshape(1, tuples);
        L = rays.rowRange(0, 4 * tuples).reshape(1, tuples);
    }
    cv::Mat X, E, valid, poses, posesValid;
    const int solutions = in.pick(8) == 0 ? in.pick(20) - 1 : 1 + in.pick(4);
    int polish = in.pick(6);
    polish -= in.pick(8) == 0;
    const double minCosine = in.pick(8) == 7 ? in.number() : 1e-3;
    if (P.cols == 12 && P.type() == CV_64F && L.cols == 12 && L.type() == CV_64F && P.rows == L.rows)
        fuzzP3PBatch(P, L);  // (the tuples made of the problem's points)
    const int found = cv::poly4::solveP4PBatch(P, L, X, E, valid, solutions, polish, minCosine);
    require(found >= 0 && found <= X.rows * std::max(1, solutions), "solveP4PBatch's count");
    for (int r = 0; r < valid.rows; r++)
        for (int s = 0; s < valid.cols; s++)
            if (valid.at<uchar>(r, s))
                require(cv::checkRange(X.row(r).colRange(12 * s, 12 * s + 12)), "a valid batch solution is not finite");
    if (found > 0)
    {
        const int posesFound = cv::poly4::p4pBatchPoses(P, X, poses, posesValid);
        require(posesFound >= 0 && posesFound <= found, "p4pBatchPoses' count");
    }
}

void fuzzSquareTag(FuzzInput& in)
{
    const int w = 8 + in.pick(120);
    const int h = 8 + in.pick(120);
    const int stripe = 1 + in.pick(16);
    cv::Mat image(h, w, CV_8U);
    for (int y = 0; y < h; y++)  // a checkerboard of stripe x 8 cells: steps everywhere
        for (int x = 0; x < w; x++)
            image.at<uchar>(y, x) = (uchar)((x / stripe + y / 8) % 2 ? 230 : 20);
    const int fx = 100 + in.pick(500), fy = 100 + in.pick(500);
    const cv::Matx33d K(fx, 0, w / 2.0, 0, fy, h / 2.0, 0, 0, 1);
    cv::Vec3d r = in.vec3(), t = in.vec3() + cv::Vec3d(0, 0, 0.5);
    const cv::Vec3d r0 = r, t0 = t;
    const double size = in.pick(8) == 7 ? in.number() : 0.16;
    const int cells = in.pick(12);
    const cv::Mat dist = distortion(in);
    const bool ok = cv::poly4::refineSquareTagPose(image, size, cells, K, dist, r, t);
    if (ok)
        require(cv::checkRange(r) && cv::checkRange(t) && t[2] > 0, "refineSquareTagPose returned a bad pose");
    else
        require(r == r0 && t == t0, "refineSquareTagPose changed the pose it refused");
}

}  // namespace

FuzzStats& fuzzStats()
{
    static FuzzStats stats;
    return stats;
}

// whether (x, y, z) satisfies the quadrics c (3 x 10) to 1e-6 of their terms' size, as solve3Q3 documents
bool satisfiesQuadrics(const cv::Mat& c, double x, double y, double z)
{
    const double m[10] = {x * x, y * y, z * z, x * y, x * z, y * z, x, y, z, 1};
    for (int q = 0; q < 3; q++)
    {
        double value = 0, size = 0;
        for (int j = 0; j < 10; j++)
        {
            value += c.at<double>(q, j) * m[j];
            size += std::abs(c.at<double>(q, j) * m[j]);
        }
        if (!(std::abs(value) <= 1e-6 * size || !std::isfinite(size)))
            return false;
    }
    return true;
}

// solve3Q3Batch on the one row of c: a count of 0..8 and the total, finite solutions that satisfy the
// quadrics, zeros past the count. (Its count is solve3Q3's on well-conditioned systems; on systems
// like the fuzzer's, coefficients over hundreds of orders of magnitude, the two roundings of the
// elimination can differ by a root: batch.hpp says so.)
void fuzzSolve3Q3Batch(const cv::Mat& c)
{
    cv::Mat solutions, counts;
    const int total = cv::poly4::solve3Q3Batch(c.reshape(1, 1), solutions, counts);
    const int k = counts.at<int>(0);
    require(k >= 0 && k <= 8 && total == k, "solve3Q3Batch: a wrong count");
    const double* row = solutions.ptr<double>(0);
    for (int i = 0; i < k; i++)
    {
        const double x = row[3 * i], y = row[3 * i + 1], z = row[3 * i + 2];
        require(std::isfinite(x) && std::isfinite(y) && std::isfinite(z), "solve3Q3Batch returned a non-finite solution");
        require(satisfiesQuadrics(c, x, y, z), "solve3Q3Batch returned a non-solution");
    }
    require(zerosFrom(row, 3 * k, 24), "solve3Q3Batch: no zeros past the count");
}

// solve3Q3 and e3q3Case on 30 fuzzed numbers: a cv::Exception for a non-finite one; otherwise at most
// 8 finite solutions, each satisfying the quadrics to its documented 1e-8 of their terms' size
void fuzzSolve3Q3(FuzzInput& in)
{
    cv::Mat c(3, 10, CV_64F);
    const bool small = in.pick(2) == 0;  // (numbers near 1, or anything number() gives)
    for (int k = 0; k < 30; k++)
        c.at<double>(k / 10, k % 10) = small ? in.unit() : in.number();
    const int kase = cv::poly4::e3q3Case(c);
    require(kase >= 0 && kase <= 8, "e3q3Case outside 0..8");
    cv::Mat solutions;
    const int k = cv::poly4::solve3Q3(c, solutions);
    require(k >= 0 && k <= 8 && (k == 0 || (solutions.rows == k && solutions.cols == 3)), "solve3Q3: a wrong count");
    for (int i = 0; i < k; i++)
    {
        const double x = solutions.at<double>(i, 0), y = solutions.at<double>(i, 1), z = solutions.at<double>(i, 2);
        require(std::isfinite(x) && std::isfinite(y) && std::isfinite(z), "solve3Q3 returned a non-finite solution");
        require(satisfiesQuadrics(c, x, y, z), "solve3Q3 returned a non-solution");
    }
    fuzzSolve3Q3Batch(c);
}

// solveP3P on the problem's first 3 or 4 points (its own arrays when it has that many): poses finite
// and in front of the camera for SOLVEPNP_P3P_E3Q3
void fuzzSolveP3P(FuzzInput& in, const Problem& p)
{
    const int n = 3 + in.pick(2);
    Problem q = p;
    if (p.count != n && p.count >= n)
    {
        q.count = n;
        q.object = cv::Mat(n, 3, CV_64F, const_cast<double*>(p.objectValues.data())).clone();
        q.image = cv::Mat(n, 2, CV_64F, const_cast<double*>(p.imageValues.data())).clone();
    }
    // the points as the solver reads them (a 3 x 3 array is 3 points in rows, whatever it was made as)
    cv::Mat asRead;
    q.object.clone().reshape(1, static_cast<int>(q.object.total() * q.object.channels() / 3)).convertTo(asRead, CV_64F);
    if (asRead.rows == q.count)
        q.objectValues.assign(asRead.ptr<double>(), asRead.ptr<double>() + 3 * q.count);
    const int flag = in.pick(4) == 0 ? static_cast<int>(cv::SOLVEPNP_AP3P) : static_cast<int>(cv::poly4::SOLVEPNP_P3P_E3Q3);
    std::vector<cv::Mat> rvecs, tvecs;
    const int k = cv::poly4::solveP3P(q.object, q.image, q.K, q.dist, rvecs, tvecs, flag);
    require(k >= 0 && k <= 4 && static_cast<int>(rvecs.size()) == k && static_cast<int>(tvecs.size()) == k,
            "solveP3P: a wrong count");
    if (flag != cv::poly4::SOLVEPNP_P3P_E3Q3)
        return;
    for (int i = 0; i < k; i++)
    {
        require(finite(rvecs[i]) && finite(tvecs[i]), "solveP3P returned a non-finite pose");
        require(inFront(q, rvecs[i], tvecs[i]), "solveP3P returned a pose with a point behind the camera");
    }
}

// solveP4PfBatch on the problem's 4 points (which solveP4Pf took) as one row: a count of 0..8, the
// total, finite solutions with rotations and a positive focal length, zeros past the count
void fuzzP4PfBatch(const Problem& p, const cv::Point2d& pp)
{
    cv::Mat object, image;
    p.object.clone().reshape(1, 4).convertTo(object, CV_64F);
    p.image.clone().reshape(1, 4).convertTo(image, CV_64F);
    image.col(0) -= pp.x;
    image.col(1) -= pp.y;
    cv::Mat poses, counts;
    const int total = cv::poly4::solveP4PfBatch(object.reshape(1, 1), image.reshape(1, 1), poses, counts);
    const int k = counts.at<int>(0);
    require(k >= 0 && k <= 8 && total == k, "solveP4PfBatch: a wrong count");
    const double* row = poses.ptr<double>(0);
    for (int s = 0; s < k; s++)
    {
        const double* solution = row + 13 * s;
        require(cv::checkRange(cv::Mat(1, 13, CV_64F, const_cast<double*>(solution))), "solveP4PfBatch: a non-finite solution");
        require(isRotation(solution), "solveP4PfBatch returned a non-rotation");
        require(solution[12] > 0, "solveP4PfBatch returned a focal length <= 0");
    }
    require(zerosFrom(row, 13 * k, 104), "solveP4PfBatch: no zeros past the count");
}

// solveP4Pf (4 points), solvePnPf and solvePnPfRansac on the problem, the principal point from its
// camera matrix: poses finite with the points in front and a positive focal length
void fuzzFocal(FuzzInput& in, const Problem& p)
{
    const cv::Point2d pp(p.Kvalues(0, 2), p.Kvalues(1, 2));
    const int which = in.pick(3);
    std::vector<cv::Mat> rvecs, tvecs;
    cv::Mat rvec, tvec, focals, inliers;
    double f = 0;
    if (which == 0)
    {
        const int k = cv::poly4::solveP4Pf(p.object, p.image, rvecs, tvecs, focals, pp);
        require(k >= 0 && k <= 8 && static_cast<int>(rvecs.size()) == k && focals.total() == static_cast<size_t>(k),
                "solveP4Pf: a wrong count");
        for (int i = 0; i < k; i++)
        {
            require(finite(rvecs[i]) && finite(tvecs[i]) && focals.at<double>(i) > 0, "solveP4Pf: a non-finite solution");
            require(inFront(p, rvecs[i], tvecs[i]), "solveP4Pf returned a pose with a point behind the camera");
        }
        fuzzP4PfBatch(p, pp);
        return;
    }
    cv::poly4::RansacParams params;
    params.threshold = in.pick(8) == 7 ? in.number() : 3.0;
    params.maxIterations = in.pick(8) == 0 ? in.int32() % 1000 : in.pick(60);  // (negative and zero: refused)
    params.localOptimization = in.pick(2);
    const bool ok = which == 1 ? cv::poly4::solvePnPf(p.object, p.image, pp, rvec, tvec, f)
                               : cv::poly4::solvePnPfRansac(p.object, p.image, pp, rvec, tvec, f, inliers, params);
    require(finite(rvec) && finite(tvec) && std::isfinite(f), "solvePnPf: non-finite outputs");
    require(!ok || f > 0, "solvePnPf: success with a focal length <= 0");
    if (ok && which == 2)
        checkInliers(inliers, p.count);
}

// calibrateHandEyeKnownTranslation on 1-4 fuzzed motions (rotation vectors, or 3x3 matrices that may
// not be rotations): a cv::Exception for bad input, or finite rotations and translations
void fuzzHandEye(FuzzInput& in)
{
    const int motions = 1 + in.pick(4);
    const bool matrices = in.pick(2);
    std::vector<cv::Mat> RA, tA, tB;
    for (int i = 0; i < motions; i++)
    {
        const cv::Vec3d r(in.unit() * 3, in.unit() * 3, in.unit() * 3);
        cv::Matx33d R;
        cv::Rodrigues(r, R);
        if (matrices && in.pick(8) == 0)
            R(in.pick(3), in.pick(3)) += in.number();
        RA.push_back(matrices ? cv::Mat(R, true) : cv::Mat(r, true));
        tA.push_back((cv::Mat_<double>(3, 1) << in.number(), in.unit(), in.unit()));
        tB.push_back((cv::Mat_<double>(3, 1) << in.unit(), in.number(), in.unit()));
    }
    std::vector<cv::Mat> RX, tX;
    const int k = cv::poly4::calibrateHandEyeKnownTranslation(RA, tA, tB, RX, tX);
    require(k >= 0 && k <= 8 && static_cast<int>(RX.size()) == k && static_cast<int>(tX.size()) == k,
            "calibrateHandEyeKnownTranslation: a wrong count");
    for (int i = 0; i < k; i++)
    {
        require(finite(RX[i]) && finite(tX[i]), "calibrateHandEyeKnownTranslation: a non-finite solution");
        require(std::abs(cv::determinant(RX[i]) - 1) < 1e-6, "calibrateHandEyeKnownTranslation: R_X not a rotation");
    }
}

int fuzzOneInput(const uint8_t* data, size_t size)
{
    FuzzInput in(data, size);
    // (pick(n) is a byte modulo n: the regressions, which write choices below 8, keep their entries)
    const int entry = in.pick(kFuzzEntries);
    const auto start = std::chrono::steady_clock::now();
    try
    {
        if (entry == 7)
            fuzzSquareTag(in);
        else if (entry == 8)
            fuzzSolve3Q3(in);
        else if (entry == 11)
            fuzzHandEye(in);
        else
        {
            const Problem p = problem(in);
            switch (entry)
            {
            case 0: fuzzSolvePnP(in, p); break;
            case 1:
            case 2: fuzzGeneric(in, p); break;
            case 3: fuzzRefine(in, p); break;
            case 4:
            case 5: fuzzRansac(in, p); break;
            case 9: fuzzSolveP3P(in, p); break;
            case 10: fuzzFocal(in, p); break;
            default: fuzzBatch(in, p); break;
            }
        }
    }
    catch (const cv::Exception& e)
    {
        fuzzStats().refused++;  // the documented way to refuse input
        static const bool why = std::getenv("POLY4_FUZZ_WHY") != nullptr;  // tuning the input's reading
        if (why)
            std::printf("entry %d refused: %s\n", entry, e.err.c_str());
    }
    fuzzStats().calls[entry]++;
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    fuzzStats().seconds[entry] += seconds;
    require(seconds < secondsPerCall(), "a call took longer than the time bound");
    return 0;
}

}  // namespace poly4_fuzz

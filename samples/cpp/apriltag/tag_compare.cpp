#include "tag_compare.hpp"

#include <apriltag/apriltag.h>
#include <apriltag/apriltag_pose.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/poly4.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <ostream>

namespace tag_samples {

const std::vector<std::string>& comparedMethods()
{
    static const std::vector<std::string> names = {"POLY4", "POLY4 corners", "AprilTag", "IPPE_SQUARE", "SQPNP", "ITERATIVE"};
    return names;
}

namespace {

MethodPose timed(const std::function<bool(cv::Vec3d&, cv::Vec3d&)>& solve)
{
    MethodPose pose;
    const int64 start = cv::getTickCount();
    pose.ok = solve(pose.rvec, pose.tvec);
    pose.seconds = (cv::getTickCount() - start) / cv::getTickFrequency();
    return pose;
}

// libapriltag 3.3 exports estimate_tag_pose but not matd_create / matd_destroy: a matd_t is one
// calloc'd block (its data a flexible array member), which is what these two make and free.
matd_t* newMatd(unsigned rows, unsigned cols)
{
    matd_t* m = static_cast<matd_t*>(std::calloc(1, sizeof(matd_t) + rows * cols * sizeof(double)));
    CV_Assert(m);
    m->nrows = rows;
    m->ncols = cols;
    return m;
}
void freeMatd(matd_t* m)
{
    std::free(m);
}

// AprilTag's estimate_tag_pose on a copy of the detection holding the undistorted corners, in
// AprilTag's pixel convention, and their homography from the tag square [-1, 1]^2
bool aprilTagPose(const apriltag_detection* detection, const TagDetection& tag, double tagSize, const Camera& camera,
                  cv::Vec3d& rvec, cv::Vec3d& tvec)
{
    std::vector<cv::Point2d> corners(tag.corners.begin(), tag.corners.end()), undistorted;
    cv::undistortPoints(corners, undistorted, camera.matrix, camera.distortion, cv::noArray(), camera.matrix);
    const std::vector<cv::Point2d> square = {{-1, 1}, {1, 1}, {1, -1}, {-1, -1}};
    std::vector<cv::Point2d> shifted;
    for (const cv::Point2d& p : undistorted)
        shifted.push_back(p + cv::Point2d(0.5, 0.5));
    const cv::Mat H = cv::findHomography(square, shifted);
    if (H.empty())
        return false;
    apriltag_detection copy = *detection;
    copy.H = newMatd(3, 3);
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++)
            MATD_EL(copy.H, r, c) = H.at<double>(r, c);
    for (int i = 0; i < 4; i++)
    {
        copy.p[i][0] = shifted[i].x;
        copy.p[i][1] = shifted[i].y;
    }
    const cv::Matx33d& K = camera.matrix;
    apriltag_detection_info_t info = {&copy, tagSize, K(0, 0), K(1, 1), K(0, 2) + 0.5, K(1, 2) + 0.5};
    apriltag_pose_t pose = {nullptr, nullptr};
    estimate_tag_pose(&info, &pose);
    freeMatd(copy.H);
    if (!pose.R || !pose.t)
        return false;
    cv::Matx33d R;
    for (int r = 0; r < 3; r++)
    {
        for (int c = 0; c < 3; c++)
            R(r, c) = MATD_EL(pose.R, r, c);
        tvec[r] = MATD_EL(pose.t, r, 0);
    }
    freeMatd(pose.R);
    freeMatd(pose.t);
    cv::Rodrigues(R, rvec);
    return cv::checkRange(rvec) && cv::checkRange(tvec);
}

double quantile(std::vector<double> v, double q)
{
    if (v.empty())
        return NAN;
    std::sort(v.begin(), v.end());
    const double pos = q * (v.size() - 1);
    const size_t i = (size_t)pos;
    return i + 1 < v.size() ? v[i] + (pos - i) * (v[i + 1] - v[i]) : v[i];
}

struct SizeClass
{
    const char* name;
    double minWidth, maxWidth;
};
const SizeClass kSizeClasses[] = {{"all tags", 0, 1e9}, {"narrower than 60 px", 0, 60}, {"60-100 px", 60, 100},
                                  {"wider than 100 px", 100, 1e9}};

struct MethodSummary
{
    int count = 0, missing = 0, flips = 0;
    double rotMedian = NAN, rotP90 = NAN, transMedian = NAN, transP90 = NAN, microseconds = NAN;
};

}  // namespace

std::vector<MethodPose> estimateWithAllMethods(const cv::Mat& gray, const apriltag_detection* detection, const TagDetection& tag,
                                               double tagSize, const std::string& family, const Camera& camera)
{
    const std::vector<cv::Point3d> object = tagObjectPoints(tagSize);
    const std::vector<cv::Point2d> image(tag.corners.begin(), tag.corners.end());
    auto opencv = [&](int flag) {
        return [&, flag](cv::Vec3d& r, cv::Vec3d& t) {
            return cv::solvePnP(object, image, camera.matrix, camera.distortion, r, t, false, flag);
        };
    };
    std::vector<MethodPose> poses;
    // (the corners back in AprilTag's pixel convention, which estimateSquareTagPose takes for its detector)
    std::vector<cv::Point2d> aprilTagCorners;
    for (const cv::Point2d& c : tag.corners)
        aprilTagCorners.push_back(c + cv::Point2d(0.5, 0.5));
    auto poly4 = [&](bool onBorder) {
        return [&, onBorder](cv::Vec3d& r, cv::Vec3d& t) {
            cv::poly4::SquareTagPose pose;
            if (!cv::poly4::estimateSquareTagPose(aprilTagCorners, tagSize, camera.matrix, camera.distortion, pose,
                                                  onBorder ? gray : cv::Mat(), cv::poly4::TAG_DETECTOR_APRILTAG, family))
                return false;
            r = pose.rvec;
            t = pose.tvec;
            return true;
        };
    };
    poses.push_back(timed(poly4(true)));
    poses.push_back(timed(poly4(false)));
    poses.push_back(timed([&](cv::Vec3d& r, cv::Vec3d& t) { return aprilTagPose(detection, tag, tagSize, camera, r, t); }));
    poses.push_back(timed(opencv(cv::SOLVEPNP_IPPE_SQUARE)));
    poses.push_back(timed(opencv(cv::SOLVEPNP_SQPNP)));
    poses.push_back(timed(opencv(cv::SOLVEPNP_ITERATIVE)));
    return poses;
}

PoseError poseError(const cv::Vec3d& rvec, const cv::Vec3d& tvec, const TruthTag& truth)
{
    PoseError e;
    e.rotationDeg = rotationAngleDeg(rvec, truth.rvec);
    e.translationPct = 100 * cv::norm(tvec - truth.tvec) / cv::norm(truth.tvec);
    cv::Matx33d R, Rt;
    cv::Rodrigues(rvec, R);
    cv::Rodrigues(truth.rvec, Rt);
    const cv::Vec3d n(R(0, 2), R(1, 2), R(2, 2)), nt(Rt(0, 2), Rt(1, 2), Rt(2, 2));
    const cv::Vec3d sight = cv::normalize(truth.tvec);
    const cv::Vec3d mirrored = 2 * nt.dot(sight) * sight - nt;
    e.flipped = n.dot(mirrored) > n.dot(nt);
    return e;
}

void ComparisonTable::add(double widthPx, const std::vector<MethodPose>& poses, const TruthTag& truth)
{
    Row row{widthPx, poses, {}};
    for (const MethodPose& p : poses)
        row.errors.push_back(p.ok ? poseError(p.rvec, p.tvec, truth) : PoseError{NAN, NAN, false});
    rows_.push_back(row);
}

namespace {

MethodSummary summarize(const std::vector<const ComparisonTable::Row*>& rows, size_t method)
{
    MethodSummary s;
    std::vector<double> rot, trans, times;
    for (const ComparisonTable::Row* row : rows)
    {
        const PoseError& e = row->errors[method];
        s.count++;
        times.push_back(row->poses[method].seconds * 1e6);
        if (std::isnan(e.rotationDeg))
        {
            s.missing++;
            continue;
        }
        rot.push_back(e.rotationDeg);
        trans.push_back(e.translationPct);
        s.flips += e.flipped;
    }
    s.rotMedian = quantile(rot, 0.5);
    s.rotP90 = quantile(rot, 0.9);
    s.transMedian = quantile(trans, 0.5);
    s.transP90 = quantile(trans, 0.9);
    s.microseconds = quantile(times, 0.5);
    return s;
}

// summary[size class][method]
std::vector<std::vector<MethodSummary>> summaryTable(const std::vector<ComparisonTable::Row>& rows)
{
    std::vector<std::vector<MethodSummary>> table;
    for (const SizeClass& size : kSizeClasses)
    {
        std::vector<const ComparisonTable::Row*> selected;
        for (const ComparisonTable::Row& row : rows)
            if (row.widthPx >= size.minWidth && row.widthPx < size.maxWidth)
                selected.push_back(&row);
        table.emplace_back();
        for (size_t m = 0; m < comparedMethods().size(); m++)
            table.back().push_back(summarize(selected, m));
    }
    return table;
}

}  // namespace

void ComparisonTable::print(std::ostream& out) const
{
    const std::vector<std::string>& methods = comparedMethods();
    const std::vector<std::vector<MethodSummary>> table = summaryTable(rows_);
    char line[256];
    for (size_t g = 0; g < table.size(); g++)
    {
        out << "\n" << kSizeClasses[g].name << " (" << table[g][0].count << " tags)\n";
        out << "| method | rotation deg median / p90 | translation % median / p90 | flips | failed | us per tag |\n";
        out << "|---|---|---|---|---|---|\n";
        for (size_t m = 0; m < methods.size(); m++)
        {
            const MethodSummary& s = table[g][m];
            std::snprintf(line, sizeof(line), "| %s | %.3f / %.3f | %.3f / %.3f | %d | %d | %.1f |\n", methods[m].c_str(),
                          s.rotMedian, s.rotP90, s.transMedian, s.transP90, s.flips, s.missing, s.microseconds);
            out << line;
        }
    }
}

void ComparisonTable::savePng(const std::string& path) const
{
    // rotation error median (filled) and p90 (outline) per method, one group per size class
    const std::vector<std::string>& methods = comparedMethods();
    const int width = 1040, height = 420, left = 40, bottom = 360, groupWidth = 245;
    cv::Mat plot(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
    const cv::Scalar colors[] = {{30, 180, 230}, {40, 40, 220}, {60, 160, 60}, {200, 120, 30}, {150, 60, 150}, {90, 90, 90}};
    const std::vector<std::vector<MethodSummary>> table = summaryTable(rows_);
    // the scale: the largest p90, but at most four times the largest median (a far outlier's bar is
    // clipped and labelled with its value)
    double top = 0, medians = 0;
    for (const auto& group : table)
        for (const MethodSummary& m : group)
            if (std::isfinite(m.rotP90))
            {
                top = std::max(top, m.rotP90);
                medians = std::max(medians, m.rotMedian);
            }
    top = top > 0 ? std::min(top, 4 * medians) * 1.1 : 1;
    auto y = [&](double v) {
        return bottom - (int)std::lround(std::isfinite(v) ? std::min(v, top) / top * (bottom - 50) : 0);
    };
    for (size_t g = 0; g < table.size(); g++)
    {
        const int x0 = left + (int)g * groupWidth;
        cv::putText(plot, kSizeClasses[g].name, {x0, bottom + 25}, cv::FONT_HERSHEY_SIMPLEX, 0.45, {0, 0, 0}, 1, cv::LINE_AA);
        for (size_t m = 0; m < methods.size(); m++)
        {
            const int x = x0 + 10 + (int)m * 34;
            cv::rectangle(plot, {x, y(table[g][m].rotMedian)}, {x + 26, bottom}, colors[m], cv::FILLED);
            cv::rectangle(plot, {x, y(table[g][m].rotP90)}, {x + 26, bottom}, colors[m], 1);
            if (table[g][m].rotP90 > top)
            {
                char value[16];
                std::snprintf(value, sizeof(value), "%.2f", table[g][m].rotP90);
                cv::putText(plot, value, {x - 2, y(top) - 4}, cv::FONT_HERSHEY_SIMPLEX, 0.35, colors[m], 1, cv::LINE_AA);
            }
        }
    }
    for (size_t m = 0; m < methods.size(); m++)
    {
        cv::rectangle(plot, {left + (int)m * 165, 12}, {left + (int)m * 165 + 14, 26}, colors[m], cv::FILLED);
        cv::putText(plot, methods[m], {left + (int)m * 165 + 20, 25}, cv::FONT_HERSHEY_SIMPLEX, 0.45, {0, 0, 0}, 1, cv::LINE_AA);
    }
    char label[96];
    std::snprintf(label, sizeof(label), "rotation error, degrees: median (bar), p90 (box); top of the scale %.2f", top);
    cv::putText(plot, label, {left, height - 15}, cv::FONT_HERSHEY_SIMPLEX, 0.45, {0, 0, 0}, 1, cv::LINE_AA);
    cv::line(plot, {left, bottom}, {width - 20, bottom}, {0, 0, 0});
    if (!cv::imwrite(path, plot))
        throw UsageError("cannot write " + path);
}

}  // namespace tag_samples

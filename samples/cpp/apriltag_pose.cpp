// AprilTag poses with SOLVEPNP_POLY4: detects the tags of one family in images, a directory, a video
// or a camera, finds each tag's pose with cv::poly4::estimateSquareTagPose (both planar solutions from
// its four corners, the pick, the refinement on its border), and draws, prints and writes them.
//
//   apriltag_pose INPUT (--camera CAMERA.yml | --intrinsics fx,fy,cx,cy) (--tag-size METRES | --tag-sizes ID=M,...)
//                 [options]
//
// INPUT is an image, a directory of images, a video file or a camera index. --help lists the options
// (apriltag/tag_options.cpp); samples/README.md says more.
#include "apriltag/tag_compare.hpp"
#include "apriltag/tag_detector.hpp"
#include "apriltag/tag_io.hpp"
#include "apriltag/tag_options.hpp"
#include "apriltag/pose_json.hpp"
#include "apriltag/tag_pose.hpp"

#include <apriltag/apriltag.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/poly4.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/core/utils/filesystem.hpp>
#include <opencv2/videoio.hpp>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <sys/stat.h>

using namespace tag_samples;

namespace {

Camera cameraFromOptions(const Options& o)
{
    if (!o.cameraFile.empty())
        return readCamera(o.cameraFile);
    Camera c;
    c.matrix = cv::Matx33d(o.intrinsics[0], 0, o.intrinsics[2], 0, o.intrinsics[1], o.intrinsics[3], 0, 0, 1);
    const size_t n = o.distortion.size();
    if (n != 0 && n != 4 && n != 5 && n != 8 && n != 12 && n != 14)
        throw UsageError("--distortion needs 4, 5, 8, 12 or 14 numbers");
    if (n)
        c.distortion = cv::Mat(o.distortion, true).reshape(1, 1);
    return c;
}

bool hasImageExtension(const std::string& path)
{
    const size_t dot = path.find_last_of('.');
    if (dot == std::string::npos)
        return false;
    std::string ext = path.substr(dot + 1);
    for (char& c : ext)
        c = (char)std::tolower((unsigned char)c);
    for (const char* e : {"png", "jpg", "jpeg", "bmp", "tif", "tiff", "pgm", "ppm", "pbm", "webp", "jp2", "exr", "hdr"})
        if (ext == e)
            return true;
    return false;
}

std::string baseName(const std::string& path)
{
    const size_t slash = path.find_last_of('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

// Frames of an image, a directory of images (sorted by name), a video file or a camera index
class FrameSource
{
public:
    explicit FrameSource(const std::string& input)
    {
        struct stat st;
        const bool digits = input.find_first_not_of("0123456789") == std::string::npos;
        if (digits)
            openVideo(cv::VideoCapture(std::stoi(input)), "camera " + input);
        else if (stat(input.c_str(), &st) != 0)
            throw UsageError("no such file or directory: " + input);
        else if (S_ISDIR(st.st_mode))
            listDirectory(input);
        else if (hasImageExtension(input) || cv::haveImageReader(input))
            files_.push_back(input);  // read (or refused) as an image, never handed to a video decoder
        else
            openVideo(cv::VideoCapture(input), input);
    }
    bool isVideo() const { return video_.isOpened(); }
    bool next(cv::Mat& frame, std::string& name)
    {
        if (isVideo())
        {
            name = videoName_ + ":" + std::to_string(index_);
            if (video_.read(frame) && !frame.empty())
                return ++index_, true;
            if (index_ == 0)
                throw UsageError("cannot read a frame from " + videoName_);
            return false;
        }
        if (index_ >= (int)files_.size())
            return false;
        name = files_[index_++];
        frame = cv::imread(name, cv::IMREAD_GRAYSCALE);
        if (frame.empty())
            throw UsageError("cannot read the image " + name);
        return true;
    }

private:
    void openVideo(cv::VideoCapture capture, const std::string& name)
    {
        if (!capture.isOpened())
            throw UsageError("cannot open " + name + " as an image or a video");
        video_ = capture;
        videoName_ = baseName(name);
    }
    void listDirectory(const std::string& dir)
    {
        std::vector<cv::String> all;
        cv::glob(dir + "/*", all, false);
        for (const cv::String& f : all)
            if (hasImageExtension(f) || cv::haveImageReader(f))
                files_.push_back(f);
        if (files_.empty())
            throw UsageError("no images in " + dir);
    }
    std::vector<std::string> files_;
    cv::VideoCapture video_;
    std::string videoName_;
    int index_ = 0;
};

TagSolution solution(const cv::Vec3d& rvec, const cv::Vec3d& tvec, double rms)
{
    TagSolution s;
    s.rvec = rvec;
    s.tvec = tvec;
    s.rms = rms;
    return s;
}

// One detection's poses through cv::poly4::estimateSquareTagPose, from AprilTag's own corners: both
// planar solutions, the pick (the closest to `previous` among those of nearly the lowest error, when
// given) and its refinement on the border (with `gray`); no pose without a size.
TagDetection solveDetection(const cv::Mat& gray, const apriltag_detection_t* raw, double tagSize,
                            const std::string& family, const Camera& camera, const TagSolution* previous)
{
    TagDetection d;
    d.id = raw->id;
    d.hamming = raw->hamming;
    d.decisionMargin = raw->decision_margin;
    d.tagSize = tagSize;
    std::vector<cv::Point2d> corners;
    for (int i = 0; i < 4; i++)
    {
        d.corners[i] = aprilTagToOpenCVPixel(raw->p[i]);
        corners.push_back(cv::Point2d(raw->p[i][0], raw->p[i][1]));
    }
    if (!(tagSize > 0))
        return d;
    cv::poly4::SquareTagPose pose;
    const cv::Mat previousRvec = previous ? cv::Mat(previous->rvec) : cv::Mat();
    const bool found = cv::poly4::estimateSquareTagPose(corners, tagSize, camera.matrix, camera.distortion, pose, gray,
                                                        cv::poly4::TAG_DETECTOR_APRILTAG, family, previousRvec);
    for (size_t i = 0; i < pose.solutionRvecs.size(); i++)
        d.solutions.push_back(solution(pose.solutionRvecs[i], pose.solutionTvecs[i], pose.solutionErrors[i]));
    if (!found)
        return d;
    d.picked = pose.picked;
    d.pose = solution(pose.rvec, pose.tvec, pose.rms);
    d.onBorder = pose.refinedOnBorder;
    return d;
}

// A tag farther than kFarthestPlausibleDistance most likely has its size in the wrong unit: said once
void warnIfFar(const TagDetection& d, bool& warned)
{
    const double distance = cv::norm(d.pose.tvec);
    if (distance > kFarthestPlausibleDistance && !warned)
        std::fprintf(stderr,
                     "apriltag_pose: warning: tag %d is %.0f m away with a size of %g m: is the size in metres? "
                     "(said once)\n", d.id, distance, d.tagSize);
    warned = warned || distance > kFarthestPlausibleDistance;
}

void drawDetection(cv::Mat& canvas, const TagDetection& d, const Camera& camera)
{
    const cv::Scalar green(40, 200, 40), red(40, 40, 230);
    for (int i = 0; i < 4; i++)
        cv::line(canvas, d.corners[i], d.corners[(i + 1) % 4], green, 2, cv::LINE_AA);
    cv::putText(canvas, std::to_string(d.id), d.corners[3] + cv::Point2d(2, -6), cv::FONT_HERSHEY_SIMPLEX, 0.5, red, 1,
                cv::LINE_AA);
    if (d.picked >= 0)
        cv::drawFrameAxes(canvas, camera.matrix, camera.distortion, d.pose.rvec, d.pose.tvec, (float)(d.tagSize / 2), 2);
}

void printDetection(const std::string& name, const TagDetection& d)
{
    std::printf("%s id %d", baseName(name).c_str(), d.id);
    if (d.picked < 0)
    {
        std::printf(d.tagSize > 0 ? ": no pose\n" : ": no pose (no size given for this id)\n");
        return;
    }
    const TagSolution& s = d.pose;
    std::printf(": rvec [%.6f %.6f %.6f] tvec [%.6f %.6f %.6f] rms %.3f px", s.rvec[0], s.rvec[1], s.rvec[2], s.tvec[0],
                s.tvec[1], s.tvec[2], s.rms);
    if (d.onBorder)
        std::printf(" (refined on the border)");
    if (d.solutions.size() > 1)
        std::printf(" (other solution: rms %.3f px)", d.solutions[1 - d.picked].rms);
    std::printf("\n");
}

// Accumulates each tag's error against the ground truth and, with --compare, every method's
struct TruthReport
{
    GroundTruth truth;
    ComparisonTable comparison;
    std::vector<std::string> lines;
    int matched = 0, missed = 0;
};

void reportAgainstTruth(TruthReport& report, const cv::Mat& gray, const std::string& name, const TagDetection& d,
                        const apriltag_detection* raw, const Options& o, const Camera& camera)
{
    const TruthTag* t = report.truth.find(baseName(name), d.id);
    if (!t)
        return;
    report.matched++;
    char line[200];
    if (d.picked < 0)
        std::snprintf(line, sizeof(line), "| %s | %d | %.1f | no pose | | |", baseName(name).c_str(), d.id, tagWidthPx(d.corners));
    else
    {
        const PoseError e = poseError(d.pose.rvec, d.pose.tvec, *t);
        std::snprintf(line, sizeof(line), "| %s | %d | %.1f | %.3f | %.3f | %s |", baseName(name).c_str(), d.id,
                      tagWidthPx(d.corners), e.rotationDeg, e.translationPct, e.flipped ? "yes" : "no");
    }
    report.lines.push_back(line);
    if (o.compare && d.tagSize > 0)
        report.comparison.add(tagWidthPx(d.corners), estimateWithAllMethods(o.onBorder ? gray : cv::Mat(), raw, d, d.tagSize, o.family, camera), *t);
}

void printTruthReport(TruthReport& report, const Options& o)
{
    std::printf("\nPOLY4 against the ground truth (%d tags detected of %d)\n", report.matched, [&] {
        int n = 0;
        for (const auto& image : report.truth.images)
            n += (int)image.second.size();
        return n;
    }());
    std::printf("| image | id | width px | rotation deg | translation %% | flipped |\n|---|---|---|---|---|---|\n");
    for (const std::string& l : report.lines)
        std::printf("%s\n", l.c_str());
    if (!o.compare)
        return;
    std::ostringstream table;
    report.comparison.print(table);
    std::printf("\nComparison on the same corners%s", table.str().c_str());
    if (!o.plot.empty())
        report.comparison.savePng(o.plot);
}

int run(const Options& o)
{
    const Camera camera = cameraFromOptions(o);
    TagDetector detector(o.family);
    FrameSource source(o.input);
    const bool track = o.track < 0 ? source.isVideo() : o.track == 1;
    TruthReport report;
    if (!o.groundTruth.empty())
        report.truth = readGroundTruth(o.groundTruth);
    if (!o.outDir.empty())
        cv::utils::fs::createDirectories(o.outDir);
    std::vector<ImageResult> results;
    std::map<int, TagSolution> previous;  // the last frame's pose of each tag id (--track)
    bool warnedFar = false;               // warnIfFar
    cv::Mat gray;
    std::string name;
    while (source.next(gray, name))
    {
        if (gray.channels() == 3)
            cv::cvtColor(gray, gray, cv::COLOR_BGR2GRAY);
        ImageResult result{baseName(name), {}};
        std::map<int, TagSolution> current;
        cv::Mat canvas;
        cv::cvtColor(gray, canvas, cv::COLOR_GRAY2BGR);
        for (const apriltag_detection_t* raw : detector.detect(gray))
        {
            const auto last = previous.find(raw->id);
            TagDetection d = solveDetection(o.onBorder ? gray : cv::Mat(), raw, o.sizeOf(raw->id), o.family, camera,
                                            track && last != previous.end() ? &last->second : nullptr);
            if (d.picked >= 0)
            {
                current[d.id] = d.pose;
                warnIfFar(d, warnedFar);
            }
            printDetection(name, d);
            drawDetection(canvas, d, camera);
            if (!o.groundTruth.empty())
                reportAgainstTruth(report, gray, name, d, raw, o, camera);
            result.detections.push_back(d);
        }
        previous = current;
        if (!o.outDir.empty() && !cv::imwrite(o.outDir + "/" + result.file + (source.isVideo() ? ".png" : ""), canvas))
            throw UsageError("cannot write into " + o.outDir);
        results.push_back(result);
    }
    if (!o.json.empty())
        writePoseJson(o.json, camera, o.family, results);
    if (!o.groundTruth.empty())
        printTruthReport(report, o);
    return 0;
}

}  // namespace

int main(int argc, char** argv)
{
    Options options;
    try
    {
        options = parseOptions(argc, argv);
    }
    catch (const UsageError& e)
    {
        std::fprintf(stderr, "usage: apriltag_pose INPUT --camera CAMERA.yml --tag-size METRES [options] (--help lists them)\n"
                             "apriltag_pose: %s\n", e.what());
        return 2;
    }
    if (options.help)
    {
        printUsage(stdout);
        return 0;
    }
    try
    {
        return run(options);
    }
    catch (const UsageError& e)
    {
        std::fprintf(stderr, "apriltag_pose: %s\n", e.what());
        return 2;
    }
    catch (const cv::Exception& e)
    {
        std::fprintf(stderr, "apriltag_pose: OpenCV error: %s\n", e.what());
        return 1;
    }
}

#include "pose_json.hpp"

#include <opencv2/calib3d.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace tag_samples {

namespace {

// Written here rather than through cv::FileStorage's JSON: that writes a number that is not finite as
// .Nan or .Inf and, in OpenCV 4.6, an apostrophe as \', neither of which JSON parsers accept.
std::string number(double v)
{
    if (!std::isfinite(v))
        return "null";
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%.17g", v);
    return buf;
}

// RFC 8259's escapes: the quote, the backslash and every control character
std::string quoted(const std::string& s)
{
    std::string out = "\"";
    for (const char c : s)
    {
        if (c == '"' || c == '\\')
            out += std::string("\\") + c;
        else if ((unsigned char)c < 0x20)
        {
            char buf[8];
            std::snprintf(buf, sizeof(buf), "\\u%04x", (unsigned)(unsigned char)c);
            out += buf;
        }
        else
            out += c;
    }
    return out + "\"";
}

std::string numbers(const double* v, int n)
{
    std::string out = "[";
    for (int i = 0; i < n; i++)
        out += (i ? ", " : "") + number(v[i]);
    return out + "]";
}

std::string matrixRows(const cv::Matx33d& m)
{
    return "[" + numbers(m.val, 3) + ", " + numbers(m.val + 3, 3) + ", " + numbers(m.val + 6, 3) + "]";
}

std::string solutionFields(const TagSolution& s)
{
    return "\"rvec\": " + numbers(s.rvec.val, 3) + ", \"tvec\": " + numbers(s.tvec.val, 3) + ", \"rms\": " + number(s.rms);
}

// the reported pose: rvec, tvec, R, quaternion (w, x, y, z; from the axis and angle of rvec) and rms
std::string poseFields(const TagSolution& s)
{
    cv::Matx33d R;
    cv::Rodrigues(s.rvec, R);
    const double angle = cv::norm(s.rvec), half = angle / 2;
    const double k = angle > 0 ? std::sin(half) / angle : 0.5;
    const double q[4] = {std::cos(half), k * s.rvec[0], k * s.rvec[1], k * s.rvec[2]};
    return "\"rvec\": " + numbers(s.rvec.val, 3) + ", \"tvec\": " + numbers(s.tvec.val, 3) +
           ", \"R\": " + matrixRows(R) + ", \"quaternion\": " + numbers(q, 4) + ", \"rms\": " + number(s.rms);
}

std::string detectionJson(const TagDetection& d, const std::string& family)
{
    std::ostringstream out;
    out << "{\"id\": " << d.id << ", \"family\": " << quoted(family) << ", \"hamming\": " << d.hamming
        << ", \"decision_margin\": " << number(d.decisionMargin) << ", \"tag_size\": " << number(d.tagSize)
        << ", \"corners\": [";
    for (int i = 0; i < 4; i++)
        out << (i ? ", " : "") << "[" << number(d.corners[i].x) << ", " << number(d.corners[i].y) << "]";
    out << "], \"pose_found\": " << (d.picked >= 0 ? "true" : "false");
    if (d.picked >= 0)
        out << ", " << poseFields(d.pose);
    out << ", \"refined_on_border\": " << (d.onBorder ? "true" : "false") << ", \"solutions\": [";
    for (size_t i = 0; i < d.solutions.size(); i++)
        out << (i ? ", " : "") << "{" << solutionFields(d.solutions[i]) << "}";
    out << "]}";
    return out.str();
}

std::string cameraJson(const Camera& camera)
{
    const cv::Mat d = camera.distortion;
    return "{\"camera_matrix\": " + matrixRows(camera.matrix) + ", \"distortion_coefficients\": " +
           numbers(d.empty() ? nullptr : d.ptr<double>(), (int)d.total()) + "}";
}

}  // namespace

void writePoseJson(const std::string& path, const Camera& camera, const std::string& family,
                   const std::vector<ImageResult>& images)
{
    std::ofstream out(path);
    if (!out)
        throw UsageError("cannot write " + path);
    out << "{\"camera\": " << cameraJson(camera) << ",\n"
        << " \"units\": {\"length\": \"m\", \"angle\": \"rad\", \"image\": \"px\"},\n"
        << " \"images\": [\n";
    for (size_t i = 0; i < images.size(); i++)
    {
        out << " {\"file\": " << quoted(images[i].file) << ", \"detections\": [";
        for (size_t k = 0; k < images[i].detections.size(); k++)
            out << (k ? ",\n  " : "\n  ") << detectionJson(images[i].detections[k], family);
        out << "]}" << (i + 1 < images.size() ? "," : "") << "\n";
    }
    out << "]}\n";
    if (!out)
        throw UsageError("cannot write " + path);
}

}  // namespace tag_samples

#include "tag_io.hpp"

#include <opencv2/core/utils/filesystem.hpp>

#include <cstdio>
#include <fstream>
#include <sstream>

namespace tag_samples {

namespace {

cv::FileStorage openStorage(const std::string& path, const char* what)
{
    cv::FileStorage fs;
    if (!cv::utils::fs::exists(path) || cv::utils::fs::isDirectory(path))  // before OpenCV logs its own error
        throw UsageError(std::string("cannot read the ") + what + " file " + path);
    try
    {
        fs.open(path, cv::FileStorage::READ);
    }
    catch (const cv::Exception&)
    {
        throw UsageError(std::string("cannot parse the ") + what + " file " + path);
    }
    if (!fs.isOpened())
        throw UsageError(std::string("cannot read the ") + what + " file " + path);
    return fs;
}

cv::Vec3d readVec3(const cv::FileNode& node, const std::string& where)
{
    std::vector<double> v;
    node >> v;
    if (v.size() != 3)
        throw UsageError(where + ": expected 3 numbers");
    return cv::Vec3d(v[0], v[1], v[2]);
}

std::string number(double v)
{
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%.17g", v);
    return buf;
}

std::string vec3(const cv::Vec3d& v)
{
    return "[" + number(v[0]) + ", " + number(v[1]) + ", " + number(v[2]) + "]";
}

std::string solutionFields(const TagSolution& s)
{
    return "\"rvec\": " + vec3(s.rvec) + ", \"tvec\": " + vec3(s.tvec) + ", \"rms\": " + number(s.rms);
}

std::string detectionJson(const TagDetection& d)
{
    std::ostringstream out;
    out << "{\"id\": " << d.id << ", \"corners\": [";
    for (int i = 0; i < 4; i++)
        out << (i ? ", " : "") << "[" << number(d.corners[i].x) << ", " << number(d.corners[i].y) << "]";
    out << "]";
    if (d.picked >= 0)
        out << ", " << solutionFields(d.pose);
    else
        out << ", \"rvec\": null, \"tvec\": null, \"rms\": null";
    out << ", \"refined_on_border\": " << (d.onBorder ? "true" : "false");
    out << ", \"solutions\": [";
    for (size_t i = 0; i < d.solutions.size(); i++)
        out << (i ? ", " : "") << "{" << solutionFields(d.solutions[i]) << "}";
    out << "]}";
    return out.str();
}

}  // namespace

Camera readCamera(const std::string& path)
{
    cv::FileStorage fs = openStorage(path, "camera");
    Camera camera;
    cv::Mat K;
    fs["camera_matrix"] >> K;
    if (K.rows != 3 || K.cols != 3 || K.channels() != 1)
        throw UsageError("the camera file " + path + " has no 3x3 camera_matrix");
    K.convertTo(K, CV_64F);
    camera.matrix = cv::Matx33d(K.ptr<double>());
    if (!(camera.matrix(0, 0) > 0 && camera.matrix(1, 1) > 0 && cv::checkRange(K)))
        throw UsageError("the camera file " + path + ": camera_matrix needs positive finite focal lengths");
    cv::Mat d;
    fs["distortion_coefficients"] >> d;
    if (!d.empty())
    {
        const int n = (int)d.total();
        if (d.channels() != 1 || (n != 4 && n != 5 && n != 8 && n != 12 && n != 14))
            throw UsageError("the camera file " + path + ": distortion_coefficients needs 4, 5, 8, 12 or 14 numbers");
        d.reshape(1, 1).convertTo(camera.distortion, CV_64F);
    }
    return camera;
}

void writeJson(const std::string& path, const std::vector<ImageResult>& images)
{
    std::ofstream out(path);
    if (!out)
        throw UsageError("cannot write " + path);
    out << "{\"images\": [\n";
    for (size_t i = 0; i < images.size(); i++)
    {
        out << " {\"file\": \"" << images[i].file << "\", \"detections\": [";
        for (size_t k = 0; k < images[i].detections.size(); k++)
            out << (k ? ",\n  " : "\n  ") << detectionJson(images[i].detections[k]);
        out << "]}" << (i + 1 < images.size() ? "," : "") << "\n";
    }
    out << "]}\n";
}

const TruthTag* GroundTruth::find(const std::string& file, int id) const
{
    const auto it = images.find(file);
    if (it == images.end())
        return nullptr;
    for (const TruthTag& t : it->second)
        if (t.id == id)
            return &t;
    return nullptr;
}

GroundTruth readGroundTruth(const std::string& path)
{
    cv::FileStorage fs = openStorage(path, "ground truth");
    GroundTruth truth;
    fs["tag_size"] >> truth.tagSize;
    const cv::FileNode images = fs["images"];
    if (!images.isSeq() || !(truth.tagSize > 0))
        throw UsageError("the ground truth file " + path + " needs tag_size and images");
    for (const cv::FileNode& image : images)
    {
        const std::string file = (std::string)image["file"];
        std::vector<TruthTag>& tags = truth.images[file];
        for (const cv::FileNode& tag : image["tags"])
            tags.push_back({(int)tag["id"], readVec3(tag["rvec"], path + " " + file),
                            readVec3(tag["tvec"], path + " " + file)});
    }
    return truth;
}

}  // namespace tag_samples

#include "camera_file.hpp"

#include "usage_error.hpp"

#include <opencv2/core/utils/filesystem.hpp>

#include <fstream>
#include <sstream>

namespace tag_samples {

namespace {

std::string readText(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    if (!cv::utils::fs::exists(path) || cv::utils::fs::isDirectory(path) || !in)
        throw UsageError("cannot read the camera file " + path);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// FileStorage reads YAML only after a "%YAML" line, which ROS's files do not have
cv::FileStorage openCameraStorage(const std::string& path)
{
    std::string text = readText(path);
    const size_t start = text.find_first_not_of(" \t\r\n");
    const bool yaml = start != std::string::npos && text[start] != '<' && text[start] != '{';
    if (yaml && text.compare(start, 5, "%YAML") != 0)
        text = "%YAML:1.0\n---\n" + text;
    cv::FileStorage fs;
    try
    {
        fs.open(text, cv::FileStorage::READ | cv::FileStorage::MEMORY |
                          (yaml ? cv::FileStorage::FORMAT_YAML : cv::FileStorage::FORMAT_AUTO));
    }
    catch (const cv::Exception&)
    {
    }
    if (!fs.isOpened())
        throw UsageError("cannot parse the camera file " + path + " (an OpenCV FileStorage or ROS camera_info file)");
    return fs;
}

// a matrix node: OpenCV's !!opencv-matrix, or ROS's {rows, cols, data}; empty when absent
cv::Mat readMatrix(const cv::FileNode& node, const std::string& what)
{
    cv::Mat m;
    if (node.empty() || node.isNone())
        return m;
    try
    {
        if (node.isMap() && node["dt"].empty())
        {
            std::vector<double> data;
            node["data"] >> data;
            const int rows = (int)node["rows"], cols = (int)node["cols"];
            if (rows <= 0 || cols <= 0 || (size_t)rows * cols != data.size())
                throw UsageError(what + " has rows x cols different from its data's length");
            return cv::Mat(data, true).reshape(1, rows);
        }
        node >> m;
    }
    catch (const cv::Exception&)
    {
        throw UsageError(what + " is not a matrix");
    }
    if (m.channels() != 1)
        throw UsageError(what + " is not a matrix of numbers");
    m.convertTo(m, CV_64F);
    return m;
}

}  // namespace

Camera readCamera(const std::string& path)
{
    cv::FileStorage fs = openCameraStorage(path);
    const std::string where = "the camera file " + path + ": ";
    const std::string model = fs["distortion_model"].isString() ? (std::string)fs["distortion_model"] : "";
    if (model == "equidistant" || model == "fisheye")
        throw UsageError(where + "the " + model + " (fisheye) model is not OpenCV's camera model");
    const cv::Mat K = readMatrix(fs["camera_matrix"], where + "camera_matrix");
    if (K.rows != 3 || K.cols != 3)
        throw UsageError(where + "no 3x3 camera_matrix");
    Camera camera;
    camera.matrix = cv::Matx33d(K.ptr<double>());
    if (!(camera.matrix(0, 0) > 0 && camera.matrix(1, 1) > 0 && cv::checkRange(K)))
        throw UsageError(where + "camera_matrix needs positive finite focal lengths");
    const cv::Mat d = readMatrix(fs["distortion_coefficients"], where + "distortion_coefficients");
    const int n = (int)d.total();
    if (n != 0 && n != 4 && n != 5 && n != 8 && n != 12 && n != 14)
        throw UsageError(where + "distortion_coefficients needs 4, 5, 8, 12 or 14 numbers");
    if (n && !cv::checkRange(d))
        throw UsageError(where + "distortion_coefficients has a number that is not finite");
    if (n)
        camera.distortion = d.reshape(1, 1).clone();
    return camera;
}

}  // namespace tag_samples

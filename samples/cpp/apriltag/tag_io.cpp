#include "tag_io.hpp"

#include <opencv2/core/utils/filesystem.hpp>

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

}  // namespace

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

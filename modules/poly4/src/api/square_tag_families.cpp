#include "precomp.hpp"
#include "api/square_tag_families.hpp"

namespace cv { namespace poly4 { namespace detail {

namespace {

struct Family
{
    const char* name;
    int borderCells;
};

// libapriltag 3.3's families (width_at_border; the reversed-border ones 0)
const Family kAprilTagFamilies[] = {
    {"tag36h11", 8}, {"tag36h10", 8}, {"tag25h9", 7}, {"tag16h5", 6}, {"tagCircle21h7", 0}, {"tagCircle49h12", 0},
    {"tagStandard41h12", 0}, {"tagStandard52h13", 0}, {"tagCustom48h12", 0},
};

// cv::aruco's predefined dictionaries (DICT_4X4_50 and its sizes stand for their group): the marker's
// bits and the one-cell border each side
const Family kArucoFamilies[] = {
    {"DICT_4X4_", 6}, {"DICT_5X5_", 7}, {"DICT_6X6_", 8}, {"DICT_7X7_", 9}, {"DICT_ARUCO_ORIGINAL", 7},
    {"DICT_ARUCO_MIP_36h12", 8}, {"DICT_APRILTAG_16h5", 6}, {"DICT_APRILTAG_25h9", 7}, {"DICT_APRILTAG_36h10", 8},
    {"DICT_APRILTAG_36h11", 8},
};

const int kArucoGroupSizes[] = {50, 100, 250, 1000};

bool isArucoGroup(const std::string& prefix)
{
    return prefix.size() == 9 && prefix.compare(0, 5, "DICT_") == 0 && prefix[8] == '_';
}

int arucoBorderCells(const std::string& family)
{
    for (const Family& f : kArucoFamilies)
    {
        const std::string name = f.name;
        if (!isArucoGroup(name) && family == name)
            return f.borderCells;
        if (isArucoGroup(name))
            for (int size : kArucoGroupSizes)
                if (family == name + std::to_string(size))
                    return f.borderCells;
    }
    return -1;
}

}  // namespace

int squareTagBorderCells(int detector, const std::string& family)
{
    if (detector == TAG_DETECTOR_ARUCO)
        return arucoBorderCells(family);
    for (const Family& f : kAprilTagFamilies)
        if (family == f.name)
            return f.borderCells;
    return -1;
}

std::string squareTagFamilyNames(int detector)
{
    std::string names;
    if (detector == TAG_DETECTOR_ARUCO)
    {
        for (const Family& f : kArucoFamilies)
            names += (names.empty() ? "" : ", ") + std::string(f.name) + (isArucoGroup(f.name) ? "{50,100,250,1000}" : "");
        return names;
    }
    for (const Family& f : kAprilTagFamilies)
        names += (names.empty() ? "" : ", ") + std::string(f.name);
    return names;
}

}}}  // namespace cv::poly4::detail

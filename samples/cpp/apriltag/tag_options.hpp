// The AprilTag sample's command line: the options (one table, which --help prints), their parsing,
// and the checks a complete command line passes. samples/python/apriltag_pose.py has the same options.
#ifndef POLY4_SAMPLES_TAG_OPTIONS_HPP
#define POLY4_SAMPLES_TAG_OPTIONS_HPP

#include <cstdio>
#include <map>
#include <string>
#include <vector>

namespace tag_samples {

struct Options
{
    std::string input, cameraFile, family = "tag36h11", json, outDir, groundTruth, plot;
    std::vector<double> intrinsics, distortion;
    double tagSize = 0;               // metres; 0: only the ids of tagSizes get a pose
    std::map<int, double> tagSizes;   // --tag-sizes: metres per tag id
    bool compare = false, onBorder = true, help = false;
    int track = -1;  // -1: on for video and cameras, off for images

    //! The size of tag `id` in metres, 0 when none was given.
    double sizeOf(int id) const;
};

//! Parses argv (throws UsageError on a bad command line; with --help, returns at once with help set).
Options parseOptions(int argc, char** argv);

//! The usage line and one line per option.
void printUsage(std::FILE* out);

//! Tag sizes above this are taken for a unit mistake and warned about (metres).
constexpr double kLargestPlausibleTagSize = 2.0;
//! Poses farther than this are warned about: a size given in the wrong unit puts tags there (metres).
constexpr double kFarthestPlausibleDistance = 50.0;

}  // namespace tag_samples

#endif

// Side-by-side accuracy study: POLY4 and OpenCV's solvers on the same random 4-point cases.
#ifndef OPENCV_POLY4_NOISE_STUDY_HPP
#define OPENCV_POLY4_NOISE_STUDY_HPP

#include <string>
#include <vector>

namespace poly4_study {

enum Scene
{
    SCENE_NONPLANAR = 0,  //!< 4 points uniform in [-1,1]^3
    SCENE_PLANAR = 1,     //!< 4 points uniform in [-1,1]^2 x {0}
    SCENE_TAG = 2,        //!< the corners of a 2 x 2 square, in cv::SOLVEPNP_IPPE_SQUARE order
    SCENE_FAR_TAG = 3     //!< the same square at depth 15-40 (40-110 px wide): the mirror ambiguity's range
};

struct MethodStats
{
    std::string name;
    int flag;
    std::vector<double> rms;       //!< RMS pixel reprojection error per case (inf where the method failed)
    std::vector<double> rotation;  //!< rotation error in degrees per case (inf where the method failed)
    double seconds = 0;            //!< time spent in solvePnP over all cases (for the table only, never asserted)
};

/** Runs `cases` random cases: f = 800 px, cx = 320, cy = 240, a uniformly random rotation, the object
centre at depth 4-8 (15-40 for the far tag) and inside the field of view, Gaussian pixel noise of
`noisePx`. Methods: POLY4, GAO_TANG, AP3P, SQPNP, EPNP and, for planar scenes, IPPE (and IPPE_SQUARE for the
tags). The same cases for every
method (one RNG seeded by `seed`). */
std::vector<MethodStats> runNoiseStudy(Scene scene, double noisePx, int cases, unsigned long long seed);

double percentile(std::vector<double> v, double q);  //!< q in [0, 1], nearest rank

const char* sceneName(Scene scene);

}  // namespace poly4_study

#endif

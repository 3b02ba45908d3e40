// The fuzz target shared by the libFuzzer build (libfuzzer_main.cpp) and the random-input driver
// (random_driver.cpp): see fuzz_target.cpp.
#ifndef POLY4_FUZZ_TARGET_HPP
#define POLY4_FUZZ_TARGET_HPP

#include <cstddef>
#include <cstdint>

namespace poly4_fuzz {

//! the entries an input picks among: solvePnP, Generic x2, RefineCeres, RANSAC x2, batch, square tag,
//! solve3Q3, solveP3P, P4Pf (solveP4Pf, solvePnPf, solvePnPfRansac), hand-eye
const int kFuzzEntries = 12;

//! What the calls did: per entry, and how many raised cv::Exception.
struct FuzzStats
{
    long long calls[kFuzzEntries] = {};
    double seconds[kFuzzEntries] = {};  //!< the time the calls of each entry took
    long long refused = 0;
};
FuzzStats& fuzzStats();

//! One input: aborts with a message if the oracle is violated, returns 0 otherwise.
int fuzzOneInput(const uint8_t* data, size_t size);

}  // namespace poly4_fuzz

#endif

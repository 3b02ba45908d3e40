#include "test_precomp.hpp"

int main(int argc, char** argv)
{
    ::testing::InitGoogleTest(&argc, argv);
    cv::setNumThreads(1);  // results and timings that do not depend on the thread pool
    return RUN_ALL_TESTS();
}

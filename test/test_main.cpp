#include "test_precomp.hpp"

// results and timings that do not depend on the thread pool
#ifdef POLY4_OPENCV_TS
CV_TEST_MAIN("", cv::setNumThreads(1))
#else
int main(int argc, char** argv)
{
    ::testing::InitGoogleTest(&argc, argv);
    cv::setNumThreads(1);
    return RUN_ALL_TESTS();
}
#endif

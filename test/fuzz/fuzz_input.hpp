// The fuzz target's reading of its input bytes: small choices, numbers (with NaN, infinities,
// denormals and huge values among them), and the arrays every public entry point takes, in every
// layout and type OpenCV accepts (and some it does not). Short inputs read as zeros, so every byte
// string is a valid input; test/fuzz/make_regressions.py writes inputs in this encoding. Every read
// is its own statement: C++ leaves the order of reads within one expression to the compiler, and the
// order is the encoding (the GCC driver and the clang libFuzzer build must read inputs alike).
#ifndef POLY4_FUZZ_INPUT_HPP
#define POLY4_FUZZ_INPUT_HPP

#include <opencv2/core.hpp>

#include <cstdint>
#include <cstring>
#include <vector>

namespace poly4_fuzz {

class FuzzInput
{
public:
    FuzzInput(const uint8_t* data, size_t size) : data_(data), size_(size) {}

    uint8_t byte() { return pos_ < size_ ? data_[pos_++] : 0; }
    //! 0 .. n-1
    int pick(int n) { return n <= 1 ? 0 : byte() % n; }
    int32_t int32()
    {
        uint32_t v = 0;
        for (int i = 0; i < 4; i++)
            v |= uint32_t(byte()) << (8 * i);
        return (int32_t)v;
    }
    //! A number: one byte picks its kind (specials, small integers, a two-byte fraction in [-4, 4],
    //! or eight raw bytes)
    double number()
    {
        static const double specials[] = {0.0, -0.0, 1.0, -1.0, NAN, HUGE_VAL, -HUGE_VAL, 5e-324, 1e-308, 1e308,
                                          -1e308, 1e-12, 1e12, 0.5, 2.0, 1e-3};
        const int kind = byte();
        if (kind < 16)
            return specials[kind];
        if (kind < 32)
            return kind - 24;
        if (kind < 250)
        {
            const int lo = byte(), hi = byte();  // (one read per statement: the order is the encoding)
            return ((lo | (hi << 8)) - 32768) / 8192.0;
        }
        uint64_t bits = 0;
        for (int i = 0; i < 8; i++)
            bits |= uint64_t(byte()) << (8 * i);
        double d;
        std::memcpy(&d, &bits, sizeof(d));
        return d;
    }
    //! a plain number: a two-byte fraction in [-4, 4]
    double unit()
    {
        const int lo = byte(), hi = byte();
        return ((lo | (hi << 8)) - 32768) / 8192.0;
    }
    //! three numbers, in order
    cv::Vec3d vec3()
    {
        const double x = number(), y = number(), z = number();
        return cv::Vec3d(x, y, z);
    }
    bool exhausted() const { return pos_ >= size_; }

private:
    const uint8_t* data_;
    size_t size_, pos_ = 0;
};

//! `count` points of `dims` coordinates as one of the layouts the solvePnP family takes: N x dims
//! one channel, N x 1 or 1 x N with dims channels, a ROI of a larger matrix (not continuous), a
//! transposed dims x N; CV_64F, CV_32F, or (rarely) a type the functions refuse.
cv::Mat pointArray(FuzzInput& in, const std::vector<double>& values, int count, int dims);

//! The values of `count` points of `dims` coordinates: a scene (random pose, projected points,
//! noise), degenerate geometry (coincident, collinear, coplanar), huge or tiny scales, or raw numbers.
void sceneValues(FuzzInput& in, int count, std::vector<double>& object, std::vector<double>& image, cv::Matx33d& K);

//! A camera matrix in one of its forms (3x3 CV_64F or CV_32F, a wrong size, non-finite entries).
cv::Mat cameraMatrix(FuzzInput& in, const cv::Matx33d& K);

//! Distortion coefficients of any length (0 to 15), mostly small, sometimes wild.
cv::Mat distortion(FuzzInput& in);

}  // namespace poly4_fuzz

#endif

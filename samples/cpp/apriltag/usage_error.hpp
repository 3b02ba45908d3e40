// The AprilTag sample's expected failures (a bad option, an unreadable file).
#ifndef POLY4_SAMPLES_USAGE_ERROR_HPP
#define POLY4_SAMPLES_USAGE_ERROR_HPP

#include <stdexcept>

namespace tag_samples {

//! main prints the message and exits with status 2.
struct UsageError : std::runtime_error
{
    using std::runtime_error::runtime_error;
};

}  // namespace tag_samples

#endif

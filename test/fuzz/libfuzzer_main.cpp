// The libFuzzer entry point (clang: -fsanitize=fuzzer,address,undefined; see test/fuzz/run_campaign.sh).
#include "fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    return poly4_fuzz::fuzzOneInput(data, size);
}

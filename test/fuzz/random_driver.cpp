// The fuzz target without libFuzzer: replays the files and directories given (the corpus, the
// regressions), then feeds random byte strings from a seeded generator for a number of runs or
// seconds. A violated oracle aborts, printing the input's file or the seed and run that made it.
//
//   poly4_fuzz_driver [--runs N] [--seconds S] [--seed K] [--max-len L] [--quiet] [--save-accepted DIR]
//                     [FILE | DIR]...
// --save-accepted writes the random inputs that no entry point refused into DIR (how the committed
// corpus was made: --seed 1 --runs 400 --save-accepted test/fuzz/corpus).
#include "fuzz_target.hpp"

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <dirent.h>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

namespace {

// the random input being run, written to poly4-fuzz-crash-<seed>-<run> when the oracle aborts
const std::vector<uint8_t>* currentInput = nullptr;
char crashFile[128] = "";

void saveCrashInput(int sig)
{
    if (currentInput && crashFile[0])
        if (FILE* f = std::fopen(crashFile, "wb"))
        {
            std::fwrite(currentInput->data(), 1, currentInput->size(), f);
            std::fclose(f);
            std::fprintf(stderr, "poly4_fuzz_driver: the input is in %s\n", crashFile);
        }
    std::signal(sig, SIG_DFL);
    std::raise(sig);
}

std::vector<std::string> filesOf(const std::string& path)
{
    struct stat st;
    if (stat(path.c_str(), &st) != 0)
    {
        std::fprintf(stderr, "poly4_fuzz_driver: no such file or directory: %s\n", path.c_str());
        std::exit(2);
    }
    if (!S_ISDIR(st.st_mode))
        return {path};
    std::vector<std::string> files;
    if (DIR* d = opendir(path.c_str()))
    {
        while (dirent* e = readdir(d))
            if (e->d_name[0] != '.')
                files.push_back(path + "/" + e->d_name);
        closedir(d);
    }
    std::sort(files.begin(), files.end());
    return files;
}

void replay(const std::string& file, bool quiet)
{
    std::ifstream in(file, std::ios::binary);
    const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (!quiet)  // (a crash report follows this line)
    {
        std::printf("replay %s (%zu bytes)\n", file.c_str(), bytes.size());
        std::fflush(stdout);
    }
    poly4_fuzz::fuzzOneInput(bytes.data(), bytes.size());
}

struct DriverOptions
{
    long long runs = 0;
    double seconds = 0;
    unsigned long long seed = 1;
    size_t maxLen = 4096;
    bool quiet = false;
    std::string saveDir;
    std::vector<std::string> inputs;
};

DriverOptions parseArguments(int argc, char** argv)
{
    DriverOptions o;
    for (int i = 1; i < argc; i++)
    {
        const std::string a = argv[i];
        auto value = [&] { return i + 1 < argc ? std::string(argv[++i]) : std::string("0"); };
        if (a == "--runs") o.runs = std::atoll(value().c_str());
        else if (a == "--seconds") o.seconds = std::atof(value().c_str());
        else if (a == "--seed") o.seed = std::strtoull(value().c_str(), nullptr, 10);
        else if (a == "--max-len") o.maxLen = std::strtoul(value().c_str(), nullptr, 10);
        else if (a == "--quiet") o.quiet = true;
        else if (a == "--save-accepted") o.saveDir = value();
        else o.inputs.push_back(a);
    }
    return o;
}

// a hang is a finding too: an input still running after a minute (or POLY4_FUZZ_WATCHDOG seconds) is
// saved and aborts the driver; returns the watchdog's seconds
unsigned installSignalHandlers()
{
    std::signal(SIGABRT, saveCrashInput);
    const char* watchdogEnv = std::getenv("POLY4_FUZZ_WATCHDOG");
    std::signal(SIGALRM, [](int) {
        std::fprintf(stderr, "poly4 fuzz: oracle violated: an input ran past the watchdog\n");
        std::abort();
    });
    return watchdogEnv ? (unsigned)std::atoi(watchdogEnv) : 60u;
}

// the seeded random inputs, for o.runs runs or o.seconds seconds; returns the number run
long long runRandomInputs(const DriverOptions& o, unsigned watchdog)
{
    std::mt19937_64 rng(o.seed);
    const auto start = std::chrono::steady_clock::now();
    long long done = 0;
    std::vector<uint8_t> bytes;
    for (; o.runs > 0 ? done < o.runs : o.seconds > 0; done++)
    {
        if (o.seconds > 0 && std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >= o.seconds)
            break;
        bytes.resize(rng() % (o.maxLen + 1));
        for (uint8_t& b : bytes)
            b = (uint8_t)rng();
        if (!o.quiet && done % 1000 == 0)
        {
            std::printf("seed %llu run %lld\n", o.seed, done);
            std::fflush(stdout);
        }
        std::snprintf(crashFile, sizeof(crashFile), "poly4-fuzz-crash-%llu-%lld", o.seed, done);
        currentInput = &bytes;
        alarm(watchdog);
        const long long refusedBefore = poly4_fuzz::fuzzStats().refused;
        poly4_fuzz::fuzzOneInput(bytes.data(), bytes.size());
        alarm(0);
        if (!o.saveDir.empty() && poly4_fuzz::fuzzStats().refused == refusedBefore)
        {
            char name[64];
            std::snprintf(name, sizeof(name), "/seed%llu-run%lld", o.seed, done);
            std::ofstream(o.saveDir + name, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), bytes.size());
        }
        currentInput = nullptr;
    }
    return done;
}

}  // namespace

int main(int argc, char** argv)
{
    const DriverOptions o = parseArguments(argc, argv);
    long long replayed = 0;
    for (const std::string& path : o.inputs)
        for (const std::string& f : filesOf(path))
        {
            replay(f, o.quiet);
            replayed++;
        }
    const unsigned watchdog = installSignalHandlers();
    const auto start = std::chrono::steady_clock::now();
    const long long done = runRandomInputs(o, watchdog);
    const poly4_fuzz::FuzzStats& s = poly4_fuzz::fuzzStats();
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("poly4_fuzz_driver: %lld inputs replayed, %lld random runs (seed %llu) in %.1f s; calls: solvePnP %lld, "
                "Generic %lld, RefineCeres %lld, RANSAC %lld, batch %lld, square tag %lld, solve3Q3 %lld, solveP3P %lld, "
                "P4Pf %lld, hand-eye %lld; "
                "%lld raised cv::Exception; "
                "no oracle violated\n",
                replayed, done, o.seed, elapsed, s.calls[0], s.calls[1] + s.calls[2], s.calls[3], s.calls[4] + s.calls[5],
                s.calls[6], s.calls[7], s.calls[8], s.calls[9], s.calls[10], s.calls[11], s.refused);
    if (std::getenv("POLY4_FUZZ_TIMES"))
        for (int e = 0; e < poly4_fuzz::kFuzzEntries; e++)
            std::printf("  entry %d: %lld calls, %.2f s\n", e, s.calls[e], s.seconds[e]);
    return 0;
}

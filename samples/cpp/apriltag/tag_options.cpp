#include "tag_options.hpp"

#include "usage_error.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <sstream>

namespace tag_samples {

namespace {

std::vector<std::string> splitList(const std::string& text)
{
    std::vector<std::string> items;
    std::stringstream in(text);
    std::string item;
    while (std::getline(in, item, ','))
        items.push_back(item);
    if (!text.empty() && text.back() == ',')
        items.push_back("");
    return items;
}

double parseNumber(const std::string& item, const std::string& text, const std::string& option)
{
    char* end = nullptr;
    const double x = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || !std::isfinite(x))
        throw UsageError(option + ": '" + text + "' is not a comma-separated list of numbers");
    return x;
}

std::vector<double> parseNumbers(const std::string& text, const std::string& option)
{
    std::vector<double> v;
    for (const std::string& item : splitList(text))
        v.push_back(parseNumber(item, text, option));
    return v;
}

double parseSize(const std::string& text, const std::string& option)
{
    const std::vector<double> v = parseNumbers(text, option);
    if (v.size() != 1 || !(v[0] > 0))
        throw UsageError(option + " must be a positive number of metres (got '" + text + "')");
    return v[0];
}

// --tag-sizes ID=M,ID=M
std::map<int, double> parseTagSizes(const std::string& text, const std::string& option)
{
    std::map<int, double> sizes;
    for (const std::string& item : splitList(text))
    {
        const size_t eq = item.find('=');
        const std::string number = eq == std::string::npos ? "" : item.substr(eq + 1);
        char *idEnd = nullptr, *sizeEnd = nullptr;
        const long id = std::strtol(item.c_str(), &idEnd, 10);
        const double size = std::strtod(number.c_str(), &sizeEnd);
        if (eq == std::string::npos || eq == 0 || idEnd != item.c_str() + eq || id < 0 || id > 1000000 ||
            number.empty() || *sizeEnd != '\0' || !(size > 0) || !std::isfinite(size))
            throw UsageError(option + ": '" + item + "' is not ID=METRES with a positive size (for example 3=0.16)");
        sizes[(int)id] = size;
    }
    return sizes;
}

struct OptionSpec
{
    const char* name;
    const char* value;  // the value's name in the usage, nullptr for an option without one
    const char* help;
    std::function<void(Options&, const std::string& value, const std::string& option)> set;
};

const std::vector<OptionSpec>& optionSpecs()
{
    typedef const std::string& S;
    static const std::vector<OptionSpec> specs = {
        {"--camera", "CAMERA.yml",
         "the camera: an OpenCV FileStorage file (YAML, XML or JSON) with camera_matrix and "
         "distortion_coefficients, as OpenCV's calibration writes it, or a ROS camera_info YAML",
         [](Options& o, S v, S) { o.cameraFile = v; }},
        {"--intrinsics", "fx,fy,cx,cy", "the camera matrix's entries, in place of --camera",
         [](Options& o, S v, S a) { o.intrinsics = parseNumbers(v, a); }},
        {"--distortion", "k1,k2,p1,p2[,k3...]", "OpenCV's distortion coefficients (4, 5, 8, 12 or 14), with --intrinsics",
         [](Options& o, S v, S a) { o.distortion = parseNumbers(v, a); }},
        {"--tag-size", "METRES",
         "the side of the square through the four detected corners: for tag36h11, tag25h9 and tag16h5 the black "
         "border's outer edge; for the other families a square inside the printed tag, 5 of its 9 cells "
         "(tagStandard41h12, tagCircle21h7), 6 of 10 (tagStandard52h13, tagCustom48h12) or 5 of 11 (tagCircle49h12)",
         [](Options& o, S v, S a) { o.tagSize = parseSize(v, a); }},
        {"--tag-sizes", "ID=M,ID=M", "sizes of single tags by id, in metres; other ids take --tag-size (or get no pose)",
         [](Options& o, S v, S a) { o.tagSizes = parseTagSizes(v, a); }},
        {"--family", "NAME", "the tag family (default tag36h11)", [](Options& o, S v, S) { o.family = v; }},
        {"--json", "OUT.json", "write the camera and every tag's poses, corners and detection quality",
         [](Options& o, S v, S) { o.json = v; }},
        {"--out-dir", "DIR", "write each image with the tags' outlines, ids and axes",
         [](Options& o, S v, S) { o.outDir = v; }},
        {"--ground-truth", "TRUTH.json", "print each tag's error against these poses (samples/data/render_apriltags.py)",
         [](Options& o, S v, S) { o.groundTruth = v; }},
        {"--compare", nullptr, "with --ground-truth: compare POLY4 with the other solvers on the same corners",
         [](Options& o, S, S) { o.compare = true; }},
        {"--plot", "PLOT.png", "with --compare: draw the comparison", [](Options& o, S v, S) { o.plot = v; }},
        {"--track", nullptr, "prefer the planar solution closest to the tag's pose in the previous frame (default for video)",
         [](Options& o, S, S) { o.track = 1; }},
        {"--no-track", nullptr, "always take the planar solution of the lower error (default for images)",
         [](Options& o, S, S) { o.track = 0; }},
        {"--no-border", nullptr, "report the pose from the corners, without the refinement on the tag's border",
         [](Options& o, S, S) { o.onBorder = false; }},
        {"--help", nullptr, "print this help and exit", [](Options& o, S, S) { o.help = true; }},
    };
    return specs;
}

const OptionSpec* findSpec(const std::string& name)
{
    for (const OptionSpec& s : optionSpecs())
        if (name == s.name || (name == "-h" && std::string(s.name) == "--help"))
            return &s;
    return nullptr;
}

// what a complete command line needs
void checkOptions(const Options& o)
{
    if (o.input.empty())
        throw UsageError("no INPUT (an image, a directory of images, a video file or a camera index)");
    if (o.tagSize <= 0 && o.tagSizes.empty())
        throw UsageError("--tag-size (or --tag-sizes) must give the tags' size in metres");
    if (o.cameraFile.empty() == o.intrinsics.empty())
        throw UsageError("give the camera as --camera CAMERA.yml or as --intrinsics fx,fy,cx,cy (one of them)");
    if (!o.intrinsics.empty() && (o.intrinsics.size() != 4 || !(o.intrinsics[0] > 0 && o.intrinsics[1] > 0)))
        throw UsageError("--intrinsics needs fx,fy,cx,cy with positive focal lengths");
    if (o.compare && o.groundTruth.empty())
        throw UsageError("--compare needs --ground-truth TRUTH.json");
    if (!o.plot.empty() && !o.compare)
        throw UsageError("--plot needs --compare");
}

void warnAboutSizes(const Options& o)
{
    std::map<int, double> all = o.tagSizes;
    all[-1] = o.tagSize;
    for (const auto& s : all)
        if (s.second > kLargestPlausibleTagSize)
            std::fprintf(stderr, "apriltag_pose: warning: a tag size of %g m%s: are the sizes in metres?\n", s.second,
                         s.first < 0 ? "" : (" (id " + std::to_string(s.first) + ")").c_str());
}

}  // namespace

double Options::sizeOf(int id) const
{
    const auto s = tagSizes.find(id);
    return s != tagSizes.end() ? s->second : tagSize;
}

Options parseOptions(int argc, char** argv)
{
    Options o;
    for (int i = 1; i < argc; i++)
    {
        const std::string a = argv[i];
        const OptionSpec* spec = findSpec(a);
        if (spec && spec->value)
        {
            if (i + 1 >= argc)
                throw UsageError(a + " needs a value (" + spec->value + ")");
            spec->set(o, argv[++i], a);
        }
        else if (spec)
            spec->set(o, "", a);
        else if (!a.empty() && a[0] == '-' && a.size() > 1 && !std::isdigit((unsigned char)a[1]))
            throw UsageError("unknown option " + a + " (--help lists them)");
        else if (o.input.empty())
            o.input = a;
        else
            throw UsageError("more than one INPUT: " + o.input + ", " + a);
        if (o.help)
            return o;
    }
    checkOptions(o);
    warnAboutSizes(o);
    return o;
}

void printUsage(std::FILE* out)
{
    std::fprintf(out,
                 "usage: apriltag_pose INPUT (--camera CAMERA.yml | --intrinsics fx,fy,cx,cy) (--tag-size METRES | "
                 "--tag-sizes ID=M,...) [options]\n\n"
                 "AprilTag poses with SOLVEPNP_POLY4: both planar solutions of each tag from its four corners, the\n"
                 "pick refined on the tag's border.\n\n"
                 "INPUT  an image, a directory of images, a video file or a camera index\n\n");
    const size_t indent = 24, width = 100;
    for (const OptionSpec& s : optionSpecs())
    {
        std::string line = "  " + std::string(s.name) + (s.value ? std::string(" ") + s.value : "");
        line += line.size() + 1 < indent ? std::string(indent - line.size(), ' ') : "\n" + std::string(indent, ' ');
        // the help, wrapped at `width`
        std::stringstream words(s.help);
        std::string word;
        size_t column = line.size() - line.rfind('\n') - 1;
        bool first = true;
        while (words >> word)
        {
            if (!first && column + 1 + word.size() > width)
            {
                line += "\n" + std::string(indent, ' ');
                column = indent;
            }
            else if (!first)
                line += ' ', column++;
            line += word;
            column += word.size();
            first = false;
        }
        std::fprintf(out, "%s\n", line.c_str());
    }
}

}  // namespace tag_samples

// Solves a pose with SOLVEPNP_POLY4 from a file of correspondences, or from built-in example data,
// and prints it beside cv::solvePnP's AP3P and SQPnP on the same input.
//
//   poly4_demo                 built-in data: a 10 cm square tag seen by a 800 px camera
//   poly4_demo points.txt      a file: "fx fy cx cy" on the first line, then "X Y Z u v" per point
#include <opencv2/poly4.hpp>

#include <fstream>
#include <iostream>

static bool readFile(const char* path, std::vector<cv::Point3d>& obj, std::vector<cv::Point2d>& img, cv::Matx33d& K)
{
    std::ifstream in(path);
    double fx, fy, cx, cy;
    if (!(in >> fx >> fy >> cx >> cy))
        return false;
    K = cv::Matx33d(fx, 0, cx, 0, fy, cy, 0, 0, 1);
    cv::Point3d P;
    cv::Point2d p;
    while (in >> P.x >> P.y >> P.z >> p.x >> p.y)
    {
        obj.push_back(P);
        img.push_back(p);
    }
    return true;
}

static void builtIn(std::vector<cv::Point3d>& obj, std::vector<cv::Point2d>& img, cv::Matx33d& K)
{
    const double h = 0.05;  // a 10 cm tag, corners in the order cv::SOLVEPNP_IPPE_SQUARE expects
    obj = {{-h, h, 0}, {h, h, 0}, {h, -h, 0}, {-h, -h, 0}};
    K = cv::Matx33d(800, 0, 320, 0, 800, 240, 0, 0, 1);
    const cv::Vec3d rvec(0.3, -0.4, 0.1), tvec(0.02, -0.01, 0.6);
    cv::projectPoints(obj, rvec, tvec, K, cv::noArray(), img);
    const cv::Point2d noise[4] = {{0.3, -0.2}, {-0.25, 0.1}, {0.1, 0.35}, {-0.3, -0.15}};  // ~0.3 px
    for (int i = 0; i < 4; i++)
        img[i] += noise[i];
    std::cout << "built-in data: 10 cm square tag, true rvec " << rvec << ", tvec " << tvec << ", 0.3 px noise\n";
}

int main(int argc, char** argv)
{
    std::vector<cv::Point3d> obj;
    std::vector<cv::Point2d> img;
    cv::Matx33d K;
    if (argc > 1)
    {
        if (!readFile(argv[1], obj, img, K))
        {
            std::cerr << "cannot read " << argv[1] << " (expected 'fx fy cx cy' then 'X Y Z u v' lines)\n";
            return 2;
        }
    }
    else
        builtIn(obj, img, K);

    const struct { const char* name; int flag; } methods[] = {
        {"SOLVEPNP_POLY4", cv::poly4::SOLVEPNP_POLY4},
        {"SOLVEPNP_AP3P", cv::SOLVEPNP_AP3P},
        {"SOLVEPNP_SQPNP", cv::SOLVEPNP_SQPNP},
    };
    for (const auto& m : methods)
    {
        cv::Mat rvec, tvec;
        bool ok = false;
        try
        {
            ok = cv::poly4::solvePnP(obj, img, K, cv::noArray(), rvec, tvec, false, m.flag);
        }
        catch (const cv::Exception& e)
        {
            std::cout << m.name << ": error: " << e.what() << "\n";
            continue;
        }
        if (!ok)
        {
            std::cout << m.name << ": no pose (degenerate data)\n";
            continue;
        }
        std::vector<cv::Point2d> proj;
        cv::projectPoints(obj, rvec, tvec, K, cv::noArray(), proj);
        const double rms = cv::norm(proj, img, cv::NORM_L2) / std::sqrt(2.0 * obj.size());
        std::cout << m.name << ": rvec " << rvec.t() << " tvec " << tvec.t() << " rms reprojection " << rms << " px\n";
    }
    return 0;
}

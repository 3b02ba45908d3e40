#include "tag_detector.hpp"
#include "usage_error.hpp"

#include <apriltag/apriltag.h>
#include <apriltag/tag16h5.h>
#include <apriltag/tag25h9.h>
#include <apriltag/tag36h11.h>
#include <apriltag/tagCircle21h7.h>
#include <apriltag/tagCircle49h12.h>
#include <apriltag/tagCustom48h12.h>
#include <apriltag/tagStandard41h12.h>
#include <apriltag/tagStandard52h13.h>

namespace tag_samples {

namespace {

struct FamilyEntry
{
    const char* name;
    apriltag_family_t* (*create)();
    void (*destroy)(apriltag_family_t*);
};

const FamilyEntry kFamilies[] = {
    {"tag36h11", tag36h11_create, tag36h11_destroy},
    {"tag25h9", tag25h9_create, tag25h9_destroy},
    {"tag16h5", tag16h5_create, tag16h5_destroy},
    {"tagCircle21h7", tagCircle21h7_create, tagCircle21h7_destroy},
    {"tagCircle49h12", tagCircle49h12_create, tagCircle49h12_destroy},
    {"tagStandard41h12", tagStandard41h12_create, tagStandard41h12_destroy},
    {"tagStandard52h13", tagStandard52h13_create, tagStandard52h13_destroy},
    {"tagCustom48h12", tagCustom48h12_create, tagCustom48h12_destroy},
};

const FamilyEntry* findFamily(const std::string& name)
{
    for (const FamilyEntry& f : kFamilies)
        if (name == f.name)
            return &f;
    return nullptr;
}

}  // namespace

std::vector<std::string> tagFamilyNames()
{
    std::vector<std::string> names;
    for (const FamilyEntry& f : kFamilies)
        names.push_back(f.name);
    return names;
}

TagDetector::TagDetector(const std::string& family) : family_(family)
{
    const FamilyEntry* entry = findFamily(family);
    if (!entry)
    {
        std::string known;
        for (const std::string& n : tagFamilyNames())
            known += (known.empty() ? "" : ", ") + n;
        throw UsageError("unknown tag family '" + family + "' (known: " + known + ")");
    }
    tagFamily_ = entry->create();
    detector_ = apriltag_detector_create();
    // python3-apriltag's defaults: one thread, no decimation, no blur, edge refinement, one corrected bit
    detector_->nthreads = 1;
    detector_->quad_decimate = 1.0f;
    detector_->quad_sigma = 0.0f;
    detector_->refine_edges = 1;
    apriltag_detector_add_family_bits(detector_, tagFamily_, 1);
}

TagDetector::~TagDetector()
{
    clear();
    apriltag_detector_destroy(detector_);
    findFamily(family_)->destroy(tagFamily_);
}

void TagDetector::clear()
{
    if (raw_)
        apriltag_detections_destroy(raw_);
    raw_ = nullptr;
    detections_.clear();
}

const std::vector<apriltag_detection*>& TagDetector::detect(const cv::Mat& gray)
{
    CV_Assert(gray.type() == CV_8UC1);
    clear();
    image_u8_t image = {gray.cols, gray.rows, (int32_t)gray.step[0], const_cast<uint8_t*>(gray.ptr<uint8_t>())};
    raw_ = apriltag_detector_detect(detector_, &image);
    for (int i = 0; i < zarray_size(raw_); i++)
    {
        apriltag_detection_t* d = nullptr;
        zarray_get(raw_, i, &d);
        detections_.push_back(d);
    }
    return detections_;
}

}  // namespace tag_samples

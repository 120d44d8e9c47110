// This file is part of the beem module. See README.md at the top of the repository.
#include "precomp.hpp"

namespace cv {
namespace beem {

static void checkCaseSizes(const TwoViewCase& c, const char* where, const String& filename) {
    const size_t n = c.keypoints1.size();
    if (c.keypoints2.size() != n || c.ratios.size() != n || (!c.labels.empty() && c.labels.size() != n))
        CV_Error(Error::StsUnmatchedSizes,
                 format("%s: '%s': keypoints1 (%zu), keypoints2 (%zu), ratios (%zu) and labels (%zu, or "
                        "empty) must have the same length",
                        where, filename.c_str(), n, c.keypoints2.size(), c.ratios.size(), c.labels.size()));
}

static void checkCaseValues(const TwoViewCase& c, const char* where, const String& filename) {
    for (float r : c.ratios)
        if (!(r >= 0.f && r <= 1.f))
            CV_Error(Error::StsOutOfRange,
                     format("%s: '%s': node 'ratios' has %g, outside [0, 1]", where, filename.c_str(), r));
    for (int l : c.labels)
        if (l != LABEL_OUTLIER && l != LABEL_INLIER && l != LABEL_DEGENERATE_INLIER)
            CV_Error(Error::StsOutOfRange, format("%s: '%s': node 'labels' has %d; labels are 0, 1 or 2",
                                                  where, filename.c_str(), l));
}

static void writeSize(FileStorage& fs, const char* name, const Size& s) {
    fs << name << "[" << s.width << s.height << "]";
}

void writeCase(const String& filename, const TwoViewCase& c) {
    checkCaseSizes(c, "writeCase", filename);
    checkCaseValues(c, "writeCase", filename);
    if (!c.F.empty() && (c.F.rows != 3 || c.F.cols != 3 || c.F.channels() != 1))
        CV_Error(Error::StsBadSize, format("writeCase: '%s': F must be 3x3", filename.c_str()));
    FileStorage fs(filename, FileStorage::WRITE);
    if (!fs.isOpened())
        CV_Error(Error::StsError, format("writeCase: cannot open '%s' for writing", filename.c_str()));
    write(fs, "keypoints1", c.keypoints1);
    write(fs, "keypoints2", c.keypoints2);
    fs << "ratios" << c.ratios;
    if (!c.labels.empty()) fs << "labels" << c.labels;
    if (!c.F.empty()) {
        Mat F;
        c.F.convertTo(F, CV_64F);
        fs << "F" << F;
    }
    if (c.image1Size != Size()) writeSize(fs, "image1_size", c.image1Size);
    if (c.image2Size != Size()) writeSize(fs, "image2_size", c.image2Size);
    if (!c.image1.empty()) fs << "image1" << c.image1;
    if (!c.image2.empty()) fs << "image2" << c.image2;
    if (!c.description.empty()) fs << "description" << c.description;
}

[[noreturn]] static void badNode(const String& filename, const char* node, const String& what) {
    CV_Error(Error::StsParseError,
             format("readCase: '%s': node '%s' %s", filename.c_str(), node, what.c_str()));
}

static std::vector<KeyPoint> readKeypoints(const FileStorage& fs, const String& filename, const char* name) {
    const FileNode node = fs[name];
    if (node.isNone()) badNode(filename, name, "is missing");
    if (!node.isSeq()) badNode(filename, name, "is not a sequence of keypoints");
    std::vector<KeyPoint> keypoints;
    if (node.size() == 0) return keypoints;  // cv::read dereferences the first element unconditionally
    // cv::write produces one 7-field sequence per keypoint; older files are one flat sequence.
    const bool nested = (*node.begin()).isSeq();
    if (nested) {
        for (const FileNode& k : node)
            if (!k.isSeq() || k.size() != 7) badNode(filename, name, "has a keypoint that is not 7 numbers");
    } else if (node.size() % 7 != 0) {
        badNode(filename, name, "is a flat sequence whose length is not a multiple of 7");
    }
    read(node, keypoints);
    return keypoints;
}

template <typename T>
static std::vector<T> readNumbers(const FileStorage& fs, const String& filename, const char* name,
                                  bool required, bool integers) {
    const FileNode node = fs[name];
    std::vector<T> values;
    if (node.isNone()) {
        if (required) badNode(filename, name, "is missing");
        return values;
    }
    if (!node.isSeq()) badNode(filename, name, "is not a sequence");
    for (const FileNode& v : node)
        if (!v.isInt() && (integers || !v.isReal()))
            badNode(
                filename, name,
                integers ? "has an element that is not an integer" : "has an element that is not a number");
    node >> values;
    return values;
}

static Size readSize(const FileStorage& fs, const String& filename, const char* name) {
    const FileNode node = fs[name];
    if (node.isNone()) return Size();
    if (!node.isSeq() || node.size() != 2 || !node[0].isInt() || !node[1].isInt())
        badNode(filename, name, "is not [width, height]");
    const Size s((int)node[0], (int)node[1]);
    if (s.width < 0 || s.height < 0) badNode(filename, name, "has a negative width or height");
    return s;
}

static String readString(const FileStorage& fs, const String& filename, const char* name) {
    const FileNode node = fs[name];
    if (node.isNone()) return String();
    if (!node.isString()) badNode(filename, name, "is not a string");
    return node.string();
}

TwoViewCase readCase(const String& filename) {
    FileStorage fs;
    try {
        fs.open(filename, FileStorage::READ);
    } catch (const cv::Exception& e) {
        CV_Error(Error::StsParseError, format("readCase: cannot parse '%s': %s", filename.c_str(), e.what()));
    }
    if (!fs.isOpened())
        CV_Error(Error::StsObjectNotFound, format("readCase: cannot open '%s'", filename.c_str()));

    TwoViewCase c;
    c.keypoints1 = readKeypoints(fs, filename, "keypoints1");
    c.keypoints2 = readKeypoints(fs, filename, "keypoints2");
    c.ratios = readNumbers<float>(fs, filename, "ratios", true, false);
    c.labels = readNumbers<int>(fs, filename, "labels", false, true);
    checkCaseSizes(c, "readCase", filename);
    checkCaseValues(c, "readCase", filename);

    const FileNode fNode = fs["F"];
    if (!fNode.isNone()) {
        Mat F;
        try {
            fNode >> F;
        } catch (const cv::Exception&) {
            badNode(filename, "F", "is not a matrix");
        }
        if (F.rows != 3 || F.cols != 3 || F.channels() != 1) badNode(filename, "F", "is not a 3x3 matrix");
        F.convertTo(c.F, CV_64F);
    }
    c.image1Size = readSize(fs, filename, "image1_size");
    c.image2Size = readSize(fs, filename, "image2_size");
    c.image1 = readString(fs, filename, "image1");
    c.image2 = readString(fs, filename, "image2");
    c.description = readString(fs, filename, "description");
    return c;
}

}  // namespace beem
}  // namespace cv

// This file is part of the beem module. See README.md at the top of the repository.
//
// Real two-view cases from the sample images: SIFT matching of image files, ground-truth labels
// of a rectified pair from its disparity map, and unrelated pairs.
#include "beem_eval/real_scenes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <opencv2/beem.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace cv {
namespace beem {

std::string sampleDataDir() {
    const char* dir = std::getenv("BEEM_DATA_DIR");
    if (dir && *dir) return dir;
    const char* home = std::getenv("HOME");
    return std::string(home ? home : ".") + "/.cache/beem/data";
}

static void detectSift(const Mat& image, double scale, std::vector<KeyPoint>& keypoints, Mat& descriptors,
                       Size& size) {
    CV_Assert(!image.empty() && scale > 0);
    Mat gray;
    if (image.channels() == 1)
        gray = image;
    else
        cvtColor(image, gray, image.channels() == 4 ? COLOR_BGRA2GRAY : COLOR_BGR2GRAY);
    // INTER_AREA averages the pixels a smaller pixel covers; other filters would alias and give
    // SIFT keypoints a finer image would not have.
    if (scale != 1) resize(gray, gray, Size(), scale, scale, INTER_AREA);
    size = gray.size();
    SIFT::create()->detectAndCompute(gray, noArray(), keypoints, descriptors);
}

TwoViewCase matchImages(const Mat& image1, const Mat& image2, double scale1, double scale2) {
    std::vector<KeyPoint> k1, k2;
    Mat d1, d2;
    Size s1, s2;
    detectSift(image1, scale1, k1, d1, s1);
    detectSift(image2, scale2, k2, d2, s2);
    TwoViewCase c = matchDescriptors(k1, d1, k2, d2);
    c.image1Size = s1;
    c.image2Size = s2;
    return c;
}

static std::string baseName(const std::string& path) {
    const size_t slash = path.find_last_of("/\\");
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

static Mat readImage(const std::string& path, int flags) {
    Mat image = imread(path, flags);
    if (image.empty())
        CV_Error(Error::StsObjectNotFound,
                 format("cannot read the image '%s' (scripts/setup.sh fetches the sample images; "
                        "BEEM_DATA_DIR moves them)",
                        path.c_str()));
    return image;
}

TwoViewCase matchImageFiles(const std::string& path1, const std::string& path2, double scale1,
                            double scale2) {
    TwoViewCase c =
        matchImages(readImage(path1, IMREAD_GRAYSCALE), readImage(path2, IMREAD_GRAYSCALE), scale1, scale2);
    c.image1 = baseName(path1);
    c.image2 = baseName(path2);
    return c;
}

Matx33d rectifiedPairFundamental() { return Matx33d(0, 0, 0, 0, 0, -1, 0, 1, 0); }

LabelCounts labelByDisparity(TwoViewCase& c, const Mat& disparity, double scale, double inlierTolerance,
                             double outlierTolerance) {
    CV_Assert(!disparity.empty() && disparity.channels() == 1 && scale > 0);
    CV_Assert(0 < inlierTolerance && inlierTolerance <= outlierTolerance);
    CV_Assert(c.keypoints1.size() == c.keypoints2.size());
    Mat map;
    disparity.convertTo(map, CV_32F);
    LabelCounts counts;
    c.labels.assign(c.keypoints1.size(), LABEL_OUTLIER);
    for (size_t i = 0; i < c.keypoints1.size(); i++) {
        const Point2f p1 = c.keypoints1[i].pt, p2 = c.keypoints2[i].pt;
        // Pixel k of an image resized by `scale` covers map pixels [k / scale, (k + 1) / scale).
        const int u = cvRound((p1.x + 0.5) / scale - 0.5), v = cvRound((p1.y + 0.5) / scale - 0.5);
        const bool inside = u >= 0 && v >= 0 && u < map.cols && v < map.rows;
        const float dMap = inside ? map.at<float>(v, u) : 0.f;
        const double dy = std::abs(p2.y - p1.y);
        if (dy > outlierTolerance) {
            counts.outliers++;
            continue;
        }
        if (!(dMap > 0)) {
            counts.ambiguous++;  // on its epipolar line, but where the disparity is unknown
            continue;
        }
        const double dx = std::abs(p2.x - (p1.x - dMap * scale));
        if (dx <= inlierTolerance && dy <= inlierTolerance) {
            c.labels[i] = LABEL_INLIER;
            counts.inliers++;
        } else if (dx > outlierTolerance) {
            counts.outliers++;
        } else {
            counts.ambiguous++;
        }
    }
    c.F = Mat(rectifiedPairFundamental());
    return counts;
}

TwoViewCase makeAloeCase(const std::string& dataDir, double scale) {
    const Mat gt = readImage(dataDir + "/aloeGT.png", IMREAD_UNCHANGED);
    TwoViewCase c = matchImageFiles(dataDir + "/aloeL.jpg", dataDir + "/aloeR.jpg", scale, scale);
    const double tIn = 2, tOut = 8;
    const LabelCounts n = labelByDisparity(c, gt, scale, tIn, tOut);
    c.description = format(
        "aloe, SIFT at scale %g; labels from aloeGT: %d inliers (<= %g px), %d outliers (> %g px), "
        "%d ambiguous kept as label 0",
        scale, n.inliers, tIn, n.outliers, tOut, n.ambiguous);
    return c;
}

TwoViewCase makeUnrelatedCase(const std::string& path1, const std::string& path2, double scale1,
                              double scale2) {
    TwoViewCase c = matchImageFiles(path1, path2, scale1, scale2);
    c.labels.assign(c.ratios.size(), LABEL_OUTLIER);
    c.description =
        format("unrelated pair %s / %s: every match is wrong", c.image1.c_str(), c.image2.c_str());
    return c;
}

}  // namespace beem
}  // namespace cv

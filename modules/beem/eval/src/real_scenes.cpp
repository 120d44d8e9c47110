// This file is part of the beem module. See README.md at the top of the repository.
//
// Real two-view cases from the sample images: SIFT matching of image files, ground-truth labels
// of a rectified pair from its disparity map, and unrelated pairs.
#include "beem_eval/real_scenes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <opencv2/beem.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace cv {
namespace beem {

std::string sampleDataDir() {
    const char* dir = std::getenv("BEEM_DATA_DIR");
    if (dir && *dir) return dir;
    const char* cache = std::getenv("BEEM_CACHE_DIR");  // the setup's cache, moved
    if (cache && *cache) return std::string(cache) + "/data";
    const char* home = std::getenv("HOME");
    return std::string(home ? home : ".") + "/.cache/beem/data";
}

static void detectFeatures(int detector, const Mat& image, double scale, std::vector<KeyPoint>& keypoints,
                           Mat& descriptors, Size& size) {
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
    createPriorFeatures(detector)->detectAndCompute(gray, noArray(), keypoints, descriptors);
}

static AloeFeatures detectAloeFeatures(bool binary) {
    AloeFeatures f;
    const Mat im1 = imread(sampleDataDir() + "/aloeL.jpg", IMREAD_GRAYSCALE);
    const Mat im2 = imread(sampleDataDir() + "/aloeR.jpg", IMREAD_GRAYSCALE);
    if (im1.empty() || im2.empty())
        CV_Error_(Error::StsError,
                  ("aloeFeatures: cannot read aloeL.jpg / aloeR.jpg in %s", sampleDataDir().c_str()));
    const Ptr<Feature2D> detector =
        binary ? Ptr<Feature2D>(ORB::create(5000)) : Ptr<Feature2D>(SIFT::create(5000));
    detector->detectAndCompute(im1, noArray(), f.k1, f.d1);
    detector->detectAndCompute(im2, noArray(), f.k2, f.d2);
    return f;
}

const AloeFeatures& aloeFeatures(bool binary) {
    if (binary) {
        static const AloeFeatures orb = detectAloeFeatures(true);
        return orb;
    }
    static const AloeFeatures sift = detectAloeFeatures(false);
    return sift;
}

TwoViewCase matchFeatures(int detector, const std::vector<KeyPoint>& keypoints1, const Mat& descriptors1,
                          const std::vector<KeyPoint>& keypoints2, const Mat& descriptors2) {
    if (detector == DETECTOR_SIFT)
        return matchDescriptors(keypoints1, descriptors1, keypoints2, descriptors2);
    TwoViewCase c;
    std::vector<DMatch> matches;
    ratioMatch(keypoints1, descriptors1, keypoints2, descriptors2, c.keypoints1, c.keypoints2, c.ratios,
               matches);
    return c;
}

TwoViewCase matchImages(const Mat& image1, const Mat& image2, double scale1, double scale2, int detector) {
    std::vector<KeyPoint> k1, k2;
    Mat d1, d2;
    Size s1, s2;
    detectFeatures(detector, image1, scale1, k1, d1, s1);
    detectFeatures(detector, image2, scale2, k2, d2, s2);
    TwoViewCase c = matchFeatures(detector, k1, d1, k2, d2);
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

TwoViewCase matchImageFiles(const std::string& path1, const std::string& path2, double scale1, double scale2,
                            int detector) {
    TwoViewCase c = matchImages(readImage(path1, IMREAD_GRAYSCALE), readImage(path2, IMREAD_GRAYSCALE),
                                scale1, scale2, detector);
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

std::string Degradation::describe() const {
    if (isNone()) return "none";
    std::string s;
    const auto add = [&s](const std::string& part) { s += (s.empty() ? "" : ", ") + part; };
    if (scale != 1) add(format("x%.2f", scale));
    if (blurSigma > 0) add(format("blur %.1f", blurSigma));
    if (noiseSigma > 0) add(format("noise %.1f", noiseSigma));
    if (jpegQuality > 0) add(format("JPEG %d", jpegQuality));
    return s;
}

Degradation drawDegradation(RNG& rng) {
    Degradation d;
    d.scale = rng.uniform(0.5, 0.7);
    d.blurSigma = rng.uniform(1.0, 2.0);
    d.noiseSigma = rng.uniform(3.0, 8.0);
    d.jpegQuality = rng.uniform(30, 61);
    d.seed = (uint64)rng.next() << 32 | rng.next();
    return d;
}

Mat degradeImage(const Mat& image, const Degradation& d) {
    CV_Assert(!image.empty() && image.depth() == CV_8U && d.scale > 0);
    Mat out = image.clone();
    if (d.scale != 1) resize(image, out, Size(), d.scale, d.scale, INTER_AREA);
    if (d.blurSigma > 0) GaussianBlur(out, out, Size(), d.blurSigma);
    if (d.noiseSigma > 0) {
        Mat noise(out.size(), CV_32FC(out.channels())), f;
        RNG rng(d.seed);
        rng.fill(noise, RNG::NORMAL, 0, d.noiseSigma);
        out.convertTo(f, CV_32F);
        Mat(f + noise).convertTo(out, CV_8U);  // saturates at 0 and 255
    }
    if (d.jpegQuality > 0) {
        std::vector<uchar> buffer;
        imencode(".jpg", out, buffer, {IMWRITE_JPEG_QUALITY, d.jpegQuality});
        out = imdecode(buffer, out.channels() == 1 ? IMREAD_GRAYSCALE : IMREAD_COLOR);
    }
    return out;
}

Matx33d degradedToOriginal(const Degradation& d) {
    // Pixel k of the resized image covers original pixels [k / s, (k + 1) / s).
    const double s = d.scale, t = 0.5 / s - 0.5;
    return Matx33d(1 / s, 0, t, 0, 1 / s, t, 0, 0, 1);
}

TwoViewCase matchDegraded(const Mat& image1, const Mat& image2, const Degradation& d, TwoViewCase& original,
                          int detector) {
    TwoViewCase c = matchImages(image1, degradeImage(image2, d), 1, 1, detector);
    original = c;
    const Matx33d A = degradedToOriginal(d);
    for (KeyPoint& k : original.keypoints2) {
        k.pt = Point2f((float)(A(0, 0) * k.pt.x + A(0, 2)), (float)(A(1, 1) * k.pt.y + A(1, 2)));
        k.size = (float)(k.size / d.scale);
    }
    original.image2Size = image2.size();
    return c;
}

void carryLabels(const TwoViewCase& original, const Degradation& d, TwoViewCase& c) {
    c.labels = original.labels;
    if (!original.F.empty()) c.F = Mat(degradedToOriginal(d).t() * Matx33d(original.F));
}

static Mat readGrayAtScale(const std::string& path, double scale) {
    Mat g = readImage(path, IMREAD_GRAYSCALE);
    if (scale != 1) resize(g, g, Size(), scale, scale, INTER_AREA);
    return g;
}

TwoViewCase makeAloeCase(const std::string& dataDir, double scale, const Degradation& degradation2,
                         std::vector<uchar>* ambiguous, int detector) {
    const Mat gt = readImage(dataDir + "/aloeGT.png", IMREAD_UNCHANGED);
    const Mat left = readGrayAtScale(dataDir + "/aloeL.jpg", scale);
    const Mat right = readGrayAtScale(dataDir + "/aloeR.jpg", scale);
    TwoViewCase original;
    TwoViewCase c = matchDegraded(left, right, degradation2, original, detector);
    const double tIn = 2, tOut = 8;
    const LabelCounts n = labelByDisparity(original, gt, scale, tIn, tOut);
    carryLabels(original, degradation2, c);
    if (ambiguous) {
        // labelByDisparity's rule again, for the ones it leaves ambiguous.
        Mat map;
        gt.convertTo(map, CV_32F);
        ambiguous->assign(c.ratios.size(), 0);
        for (size_t i = 0; i < c.ratios.size(); i++) {
            if (original.labels[i] != LABEL_OUTLIER) continue;
            const Point2f p1 = original.keypoints1[i].pt, p2 = original.keypoints2[i].pt;
            const int u = cvRound((p1.x + 0.5) / scale - 0.5), v = cvRound((p1.y + 0.5) / scale - 0.5);
            const bool inside = u >= 0 && v >= 0 && u < map.cols && v < map.rows;
            const float dMap = inside ? map.at<float>(v, u) : 0.f;
            const double dy = std::abs(p2.y - p1.y);
            if (dy > tOut) continue;
            (*ambiguous)[i] = !(dMap > 0) || std::abs(p2.x - (p1.x - dMap * scale)) <= tOut;
        }
    }
    c.image1 = "aloeL.jpg";
    c.image2 = "aloeR.jpg";
    c.description = format(
        "aloe, %s at scale %g, aloeR degraded (%s); labels from aloeGT: %d inliers (<= %g px), %d "
        "outliers (> %g px), %d ambiguous kept as label 0",
        priorDetectorName(detector).c_str(), scale, degradation2.describe().c_str(), n.inliers, tIn,
        n.outliers, tOut, n.ambiguous);
    return c;
}

LabelCounts labelByHomography(TwoViewCase& c, const Matx33d& H, Size image2Size, double inlierTolerance,
                              double outlierTolerance, std::vector<uchar>* ambiguous) {
    CV_Assert(0 < inlierTolerance && inlierTolerance <= outlierTolerance);
    LabelCounts counts;
    c.labels.assign(c.keypoints1.size(), LABEL_OUTLIER);
    if (ambiguous) ambiguous->assign(c.keypoints1.size(), 0);
    for (size_t i = 0; i < c.keypoints1.size(); i++) {
        const Point2f p = c.keypoints1[i].pt;
        const Vec3d q = H * Vec3d(p.x, p.y, 1);
        const Point2d x(q[0] / q[2], q[1] / q[2]);
        const bool inside =
            q[2] > 0 && x.x >= 0 && x.y >= 0 && x.x < image2Size.width && x.y < image2Size.height;
        const double e = inside ? norm(x - Point2d(c.keypoints2[i].pt)) : HUGE_VAL;
        if (e <= inlierTolerance) {
            c.labels[i] = LABEL_INLIER;
            counts.inliers++;
        } else if (e > outlierTolerance) {
            counts.outliers++;
        } else {
            counts.ambiguous++;
            if (ambiguous) (*ambiguous)[i] = 1;
        }
    }
    return counts;
}

TwoViewCase makeGrafCase(const std::string& dataDir, const Degradation& degradation2,
                         std::vector<uchar>* ambiguous, int detector) {
    const Mat g1 = readImage(dataDir + "/graf1.png", IMREAD_GRAYSCALE);
    const Mat g3 = readImage(dataDir + "/graf3.png", IMREAD_GRAYSCALE);
    FileStorage fs(dataDir + "/H1to3p.xml", FileStorage::READ);
    Mat H;
    if (fs.isOpened()) fs.getFirstTopLevelNode() >> H;
    if (H.empty()) CV_Error(Error::StsObjectNotFound, "cannot read " + dataDir + "/H1to3p.xml");
    TwoViewCase original;
    TwoViewCase c = matchDegraded(g1, g3, degradation2, original, detector);
    const double tIn = 2, tOut = 10;
    const LabelCounts n = labelByHomography(original, Matx33d(H), g3.size(), tIn, tOut, ambiguous);
    carryLabels(original, degradation2, c);
    c.F.release();
    c.image1 = "graf1.png";
    c.image2 = "graf3.png";
    c.description = format(
        "graf1 / graf3, %s, graf3 degraded (%s); labels from H1to3p: %d inliers (<= %g px), %d outliers "
        "(> %g px or no true match), %d ambiguous kept as label 0",
        priorDetectorName(detector).c_str(), degradation2.describe().c_str(), n.inliers, tIn, n.outliers,
        tOut, n.ambiguous);
    return c;
}

std::vector<std::string> priorTrainingWarpImages() {
    return {"building.jpg", "home.jpg",        "fruits.jpg",       "baboon.jpg",          "messi5.jpg",
            "board.jpg",    "butterfly.jpg",   "starry_night.jpg", "squirrel_cls.jpg",    "aero1.jpg",
            "leuvenA.jpg",  "basketball1.png", "rubberwhale1.png", "Blender_Suzanne1.jpg"};
}

std::vector<std::pair<std::string, std::string>> priorTrainingUnrelatedPairs() {
    return {{"building.jpg", "fruits.jpg"},
            {"home.jpg", "baboon.jpg"},
            {"aero1.jpg", "leuvenA.jpg"},
            {"basketball1.png", "messi5.jpg"},
            {"rubberwhale1.png", "board.jpg"},
            {"Blender_Suzanne1.jpg", "butterfly.jpg"},
            {"starry_night.jpg", "building.jpg"},
            {"squirrel_cls.jpg", "aero3.jpg"},
            {"Blender_Suzanne2.jpg", "home.jpg"},
            {"leuvenB.jpg", "board.jpg"},
            {"basketball2.png", "rubberwhale2.png"},
            {"aero3.jpg", "leuvenB.jpg"}};
}

std::vector<std::pair<std::string, std::string>> priorTrainingRealPairs() {
    return {{"aero1.jpg", "aero3.jpg"},
            {"leuvenA.jpg", "leuvenB.jpg"},
            {"basketball1.png", "basketball2.png"},
            {"rubberwhale1.png", "rubberwhale2.png"},
            {"Blender_Suzanne1.jpg", "Blender_Suzanne2.jpg"}};
}

std::vector<std::string> priorTrainingImages() {
    std::vector<std::string> all = priorTrainingWarpImages();
    for (const auto& p : priorTrainingRealPairs()) {
        all.push_back(p.first);
        all.push_back(p.second);
    }
    for (const auto& p : priorTrainingUnrelatedPairs()) {
        all.push_back(p.first);
        all.push_back(p.second);
    }
    std::sort(all.begin(), all.end());
    all.erase(std::unique(all.begin(), all.end()), all.end());
    return all;
}

std::vector<std::string> accuracyTestImages() {
    std::vector<std::string> all = {"aloeL.jpg", "aloeR.jpg",  "aloeGT.png", "graf1.png",
                                    "graf3.png", "H1to3p.xml", "box.png",    "box_in_scene.png"};
    for (const char* i : {"01", "02", "03", "04", "05", "06", "07", "08", "09", "11", "12", "13", "14"}) {
        all.push_back(std::string("left") + i + ".jpg");
        all.push_back(std::string("right") + i + ".jpg");
    }
    std::sort(all.begin(), all.end());
    return all;
}

TwoViewCase makeUnrelatedCase(const std::string& path1, const std::string& path2, double scale1,
                              double scale2, int detector) {
    TwoViewCase c = matchImageFiles(path1, path2, scale1, scale2, detector);
    c.labels.assign(c.ratios.size(), LABEL_OUTLIER);
    c.description =
        format("unrelated pair %s / %s: every match is wrong", c.image1.c_str(), c.image2.c_str());
    return c;
}

}  // namespace beem
}  // namespace cv

// This file is part of the beem module. See README.md at the top of the repository.
//
// Real dominant-plane cases from a calibrated-by-chessboard stereo rig: the rig's F from the corners
// of all its pairs, and SIFT matches of one pair labelled by their epipolar distance to it.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <opencv2/beem.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "beem_eval/real_scenes.hpp"

namespace cv {
namespace beem {

static bool fileExists(const std::string& path) { return std::ifstream(path).good(); }

static bool findCorners(const Mat& gray, Size patternSize, std::vector<Point2f>& corners) {
    if (!findChessboardCorners(gray, patternSize, corners,
                               CALIB_CB_ADAPTIVE_THRESH | CALIB_CB_NORMALIZE_IMAGE))
        return false;
    cornerSubPix(gray, corners, Size(11, 11), Size(-1, -1),
                 TermCriteria(TermCriteria::COUNT + TermCriteria::EPS, 30, 0.01));
    return true;
}

static Mat readGray(const std::string& path) {
    const Mat gray = imread(path, IMREAD_GRAYSCALE);
    if (gray.empty()) CV_Error(Error::StsObjectNotFound, format("cannot read the image '%s'", path.c_str()));
    return gray;
}

// The corners, in the distorted images as found, of the pairs in which both images show the board.
static std::vector<ChessboardPair> findPairs(const std::string& dataDir, Size patternSize, Size& imageSize) {
    std::vector<String> lefts;
    glob(dataDir + "/left*.jpg", lefts, false);
    std::sort(lefts.begin(), lefts.end());
    std::vector<ChessboardPair> pairs;
    for (const String& left : lefts) {
        const size_t at = left.rfind("left");
        const std::string right = left.substr(0, at) + "right" + left.substr(at + 4);
        if (!fileExists(right)) continue;
        const Mat gray1 = readGray(left), gray2 = readGray(right);
        if (imageSize == Size()) imageSize = gray1.size();
        if (gray1.size() != imageSize || gray2.size() != imageSize)
            CV_Error(Error::StsBadSize,
                     format("calibrateChessboardRig: '%s' or '%s' is not %dx%d", left.c_str(), right.c_str(),
                            imageSize.width, imageSize.height));
        ChessboardPair p;
        p.image1 = left;
        p.image2 = right;
        if (!findCorners(gray1, patternSize, p.corners1) || !findCorners(gray2, patternSize, p.corners2))
            continue;
        // findChessboardCorners may start from either end of the board (a 180-degree turn of the pattern
        // looks the same); the rig's two cameras are not turned against each other, so the board's
        // first-to-last direction agrees in both images when the orders agree.
        const Point2f d1 = p.corners1.back() - p.corners1.front(),
                      d2 = p.corners2.back() - p.corners2.front();
        if (d1.dot(d2) < 0) std::reverse(p.corners2.begin(), p.corners2.end());
        pairs.push_back(p);
    }
    return pairs;
}

ChessboardRig calibrateChessboardRig(const std::string& dataDir, Size patternSize) {
    ChessboardRig rig;
    rig.pairs = findPairs(dataDir, patternSize, rig.imageSize);
    if (rig.pairs.size() < 3)
        CV_Error(
            Error::StsError,
            format("calibrateChessboardRig: %zu stereo pairs with a %dx%d chessboard in '%s'; 3 are needed",
                   rig.pairs.size(), patternSize.width, patternSize.height, dataDir.c_str()));
    // The board's own coordinates; the square size does not matter for intrinsics and distortion.
    std::vector<Point3f> board;
    for (int y = 0; y < patternSize.height; y++)
        for (int x = 0; x < patternSize.width; x++) board.push_back(Point3f((float)x, (float)y, 0.f));
    std::vector<std::vector<Point3f>> objects(rig.pairs.size(), board);
    std::vector<std::vector<Point2f>> views1, views2;
    for (const ChessboardPair& p : rig.pairs) {
        views1.push_back(p.corners1);
        views2.push_back(p.corners2);
    }
    std::vector<Mat> rvecs, tvecs;
    rig.reprojectionError1 =
        calibrateCamera(objects, views1, rig.imageSize, rig.cameraMatrix1, rig.distCoeffs1, rvecs, tvecs);
    rig.reprojectionError2 =
        calibrateCamera(objects, views2, rig.imageSize, rig.cameraMatrix2, rig.distCoeffs2, rvecs, tvecs);
    for (ChessboardPair& p : rig.pairs) {
        // P = K keeps the undistorted images' pixel scale and centre those of the originals.
        undistortPoints(p.corners1, p.corners1, rig.cameraMatrix1, rig.distCoeffs1, noArray(),
                        rig.cameraMatrix1);
        undistortPoints(p.corners2, p.corners2, rig.cameraMatrix2, rig.distCoeffs2, noArray(),
                        rig.cameraMatrix2);
    }
    rig.F = fundamentalFromChessboards(rig.pairs);
    return rig;
}

static void epipolarDistances(const Matx33d& F, const Point2d& x1, const Point2d& x2, double& toLine2,
                              double& toLine1, double& sampson) {
    const Vec3d a(x1.x, x1.y, 1), b(x2.x, x2.y, 1);
    const Vec3d l2 = F * a, l1 = F.t() * b;
    const double r = b.dot(l2);
    const double n2 = l2[0] * l2[0] + l2[1] * l2[1], n1 = l1[0] * l1[0] + l1[1] * l1[1];
    toLine2 = std::abs(r) / std::sqrt(n2);
    toLine1 = std::abs(r) / std::sqrt(n1);
    sampson = std::abs(r) / std::sqrt(n1 + n2);
}

static double rmsSampson(const Matx33d& F, const std::vector<Point2d>& p1, const std::vector<Point2d>& p2) {
    double sum = 0, a, b, s;
    for (size_t i = 0; i < p1.size(); i++) {
        epipolarDistances(F, p1[i], p2[i], a, b, s);
        sum += s * s;
    }
    return std::sqrt(sum / (double)p1.size());
}

static Matx33d rankTwo(const Matx33d& F) {
    Matx33d u, vt;
    Matx31d w;
    SVD::compute(F, w, u, vt);
    return u * Matx33d::diag(Vec3d(w(0), w(1), 0)) * vt;
}

// Moves the points' centroid to the origin and their mean distance from it to sqrt(2).
static Matx33d normalizingTransform(const std::vector<Point2d>& p) {
    Point2d c(0, 0);
    for (const Point2d& x : p) c += x;
    c *= 1.0 / (double)p.size();
    double d = 0;
    for (const Point2d& x : p) d += norm(x - c);
    const double s = std::sqrt(2.0) * (double)p.size() / std::max(d, 1e-12);
    return Matx33d(s, 0, -s * c.x, 0, s, -s * c.y, 0, 0, 1);
}

// One eight-point solve in normalized coordinates with each equation divided by its Sampson
// denominator under the previous F: with the weights fixed the algebraic error is then the
// Sampson error.
static Matx33d reweightedEightPoint(const Matx33d& previous, const std::vector<Point2d>& p1,
                                    const std::vector<Point2d>& p2, const Matx33d& T1, const Matx33d& T2) {
    Matx<double, 9, 9> ata = Matx<double, 9, 9>::zeros();
    for (size_t i = 0; i < p1.size(); i++) {
        const Vec3d a(p1[i].x, p1[i].y, 1), b(p2[i].x, p2[i].y, 1);
        const Vec3d l2 = previous * a, l1 = previous.t() * b;
        const double w = 1.0 / std::max(1e-12, l2[0] * l2[0] + l2[1] * l2[1] + l1[0] * l1[0] + l1[1] * l1[1]);
        const Vec3d an = T1 * a, bn = T2 * b;
        double row[9];
        for (int r = 0; r < 3; r++)
            for (int k = 0; k < 3; k++) row[3 * r + k] = bn[r] * an[k];
        for (int r = 0; r < 9; r++)
            for (int k = 0; k < 9; k++) ata(r, k) += w * row[r] * row[k];
    }
    Mat values, vectors;
    eigen(Mat(ata), values, vectors);  // descending: the last row is the smallest eigenvector
    Matx33d Fn;
    for (int k = 0; k < 9; k++) Fn(k / 3, k % 3) = vectors.at<double>(8, k);
    const Matx33d F = T2.t() * rankTwo(Fn) * T1;
    return F * (1.0 / norm(F));
}

Mat fundamentalFromChessboards(const std::vector<ChessboardPair>& pairs) {
    std::vector<Point2d> p1, p2;
    for (const ChessboardPair& p : pairs) {
        CV_Assert(p.corners1.size() == p.corners2.size());
        for (size_t i = 0; i < p.corners1.size(); i++) {
            p1.push_back(Point2d(p.corners1[i]));
            p2.push_back(Point2d(p.corners2[i]));
        }
    }
    if (p1.size() < 8) return Mat();
    Mat F0 = findFundamentalMat(p1, p2, FM_8POINT);
    if (F0.rows != 3 || F0.cols != 3) return Mat();
    Matx33d best = Matx33d(F0) * (1.0 / norm(F0));
    double bestError = rmsSampson(best, p1, p2);
    const Matx33d T1 = normalizingTransform(p1), T2 = normalizingTransform(p2);
    Matx33d F = best;
    for (int iteration = 0; iteration < 10; iteration++) {
        F = reweightedEightPoint(F, p1, p2, T1, T2);
        const double error = rmsSampson(F, p1, p2);
        if (error < bestError) {
            bestError = error;
            best = F;
        }
    }
    return Mat(best, true);
}

double rmsSymmetricEpipolarDistance(const Mat& F, const std::vector<Point2f>& points1,
                                    const std::vector<Point2f>& points2) {
    CV_Assert(points1.size() == points2.size());
    if (F.empty() || points1.empty()) return std::numeric_limits<double>::infinity();
    const Matx33d f(F);
    double sum = 0, a, b, s;
    for (size_t i = 0; i < points1.size(); i++) {
        epipolarDistances(f, Point2d(points1[i]), Point2d(points2[i]), a, b, s);
        sum += 0.5 * (a * a + b * b);
    }
    return std::sqrt(sum / (double)points1.size());
}

LabelCounts labelByEpipolarDistance(TwoViewCase& c, const Mat& F, double threshold,
                                    const std::vector<Point2f>& degenerateRegion1) {
    CV_Assert(F.rows == 3 && F.cols == 3 && threshold > 0);
    CV_Assert(c.keypoints1.size() == c.keypoints2.size());
    const Matx33d f(F);
    LabelCounts counts;
    c.labels.assign(c.keypoints1.size(), LABEL_OUTLIER);
    for (size_t i = 0; i < c.keypoints1.size(); i++) {
        if (sampsonDistance(f, Point2d(c.keypoints1[i].pt), Point2d(c.keypoints2[i].pt)) >= threshold) {
            counts.outliers++;
            continue;
        }
        const bool degenerate = degenerateRegion1.size() >= 3 &&
                                pointPolygonTest(degenerateRegion1, c.keypoints1[i].pt, false) >= 0;
        c.labels[i] = degenerate ? LABEL_DEGENERATE_INLIER : LABEL_INLIER;
        (degenerate ? counts.degenerate : counts.inliers)++;
    }
    F.convertTo(c.F, CV_64F);
    return counts;
}

TwoViewCase makeChessboardCase(const ChessboardRig& rig, size_t index, double threshold) {
    CV_Assert(index < rig.pairs.size() && !rig.F.empty());
    const ChessboardPair& pair = rig.pairs[index];
    Mat image1, image2;
    undistort(readGray(pair.image1), image1, rig.cameraMatrix1, rig.distCoeffs1, rig.cameraMatrix1);
    undistort(readGray(pair.image2), image2, rig.cameraMatrix2, rig.distCoeffs2, rig.cameraMatrix2);
    TwoViewCase c = matchImages(image1, image2);
    c.image1 = pair.image1.substr(pair.image1.find_last_of("/\\") + 1);
    c.image2 = pair.image2.substr(pair.image2.find_last_of("/\\") + 1);
    std::vector<Point2f> board;
    convexHull(pair.corners1, board);
    const LabelCounts n = labelByEpipolarDistance(c, rig.F, threshold, board);
    c.description = format(
        "chessboard pair %s / %s, undistorted; labels by Sampson distance < %g px to the rig's F: %d "
        "board inliers (label 2), %d off-board inliers, %d outliers",
        c.image1.c_str(), c.image2.c_str(), threshold, n.degenerate, n.inliers, n.outliers);
    return c;
}

TwoViewCase makeChessboardCase(const ChessboardRig& rig, size_t index, double threshold,
                               const Degradation& degradation2, std::vector<uchar>* ambiguous, int detector) {
    CV_Assert(index < rig.pairs.size() && !rig.F.empty());
    const ChessboardPair& pair = rig.pairs[index];
    Mat image1, image2;
    undistort(readGray(pair.image1), image1, rig.cameraMatrix1, rig.distCoeffs1, rig.cameraMatrix1);
    undistort(readGray(pair.image2), image2, rig.cameraMatrix2, rig.distCoeffs2, rig.cameraMatrix2);
    TwoViewCase original;
    TwoViewCase c = matchDegraded(image1, image2, degradation2, original, detector);
    std::vector<Point2f> board;
    convexHull(pair.corners1, board);
    const LabelCounts n = labelByEpipolarDistance(original, rig.F, threshold, board);
    carryLabels(original, degradation2, c);
    if (ambiguous) {
        const Matx33d f(rig.F);
        ambiguous->assign(c.ratios.size(), 0);
        for (size_t i = 0; i < c.ratios.size(); i++)
            (*ambiguous)[i] = original.labels[i] == LABEL_OUTLIER &&
                              sampsonDistance(f, Point2d(original.keypoints1[i].pt),
                                              Point2d(original.keypoints2[i].pt)) < 8;
    }
    c.image1 = pair.image1.substr(pair.image1.find_last_of("/\\") + 1);
    c.image2 = pair.image2.substr(pair.image2.find_last_of("/\\") + 1);
    c.description = format(
        "chessboard pair %s / %s, %s, undistorted, image 2 degraded (%s); labels by Sampson distance < %g "
        "px to the rig's F: %d board inliers (label 2), %d off-board inliers, %d outliers",
        c.image1.c_str(), c.image2.c_str(), priorDetectorName(detector).c_str(),
        degradation2.describe().c_str(), threshold, n.degenerate, n.inliers, n.outliers);
    return c;
}

}  // namespace beem
}  // namespace cv

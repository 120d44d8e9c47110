// This file is part of the beem module. See LICENSE and README.md at the top of the repository.
#ifndef BEEM_EVAL_REAL_SCENES_HPP
#define BEEM_EVAL_REAL_SCENES_HPP

#include <opencv2/beem/prior.hpp>
#include <opencv2/beem/two_view_case.hpp>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace cv {
namespace beem {

/** The folder of the sample images: $BEEM_DATA_DIR, else $BEEM_CACHE_DIR/data, else
    $HOME/.cache/beem/data (where scripts/setup.sh puts them, as BEEM_CACHE_DIR says). */
std::string sampleDataDir();

/** @brief Putative correspondences of two sets of features of @p detector (a beem::PriorDetector),
matched as its shipped prior was learned: SIFT by matchDescriptors, ORB and AKAZE by ratioMatch with
its default parameters. */
TwoViewCase matchFeatures(int detector, const std::vector<KeyPoint>& keypoints1, const Mat& descriptors1,
                          const std::vector<KeyPoint>& keypoints2, const Mat& descriptors2);

/** @brief Putative correspondences of two images: the features of @p detector
(beem::createPriorFeatures; default SIFT) on each image (converted to grayscale and, when its scale
is not 1, resized by it with INTER_AREA), then matchFeatures.

Keypoints are in the pixel coordinates of the resized images, whose sizes are stored in the case.
Same images, same case. */
TwoViewCase matchImages(const Mat& image1, const Mat& image2, double scale1 = 1, double scale2 = 1,
                        int detector = DETECTOR_SIFT);

/** matchImages on two image files; throws cv::Exception naming a file that cannot be read. The case's
    image1 / image2 are the file names without their folder. */
TwoViewCase matchImageFiles(const std::string& path1, const std::string& path2, double scale1 = 1,
                            double scale2 = 1, int detector = DETECTOR_SIFT);

/** @brief Keypoints and descriptors of the full-size aloe pair (aloeL.jpg, aloeR.jpg of
sampleDataDir(), grayscale) for the matching tests and perf tests: SIFT::create(5000), or with
@p binary ORB::create(5000). Detected once per process and kind. */
struct AloeFeatures {
    std::vector<KeyPoint> k1, k2;
    Mat d1, d2;
};
const AloeFeatures& aloeFeatures(bool binary);

/** The fundamental matrix of a rectified pair, x_R = x_L - d, y_R = y_L: x2^T F x1 = y1 - y2 = 0 with
    F = [[0, 0, 0], [0, 0, -1], [0, 1, 0]]. */
Matx33d rectifiedPairFundamental();

/** @brief How many correspondences a labelling put in each class. */
struct LabelCounts {
    int inliers = 0;     //!< label 1
    int degenerate = 0;  //!< label 2
    int outliers = 0;    //!< label 0, clearly wrong
    int ambiguous = 0;   //!< label 0 too, but neither clearly right nor clearly wrong
};

/** @brief Labels the correspondences of a rectified pair (first image left) from the ground-truth
disparity of the left image, and sets c.F to rectifiedPairFundamental().

With d the disparity at the keypoint (nearest pixel of the map, times @p scale), a correspondence is
an inlier (1) when d is known, |x_R - (x_L - d)| <= inlierTolerance and |y_R - y_L| <= inlierTolerance;
an outlier when |y_R - y_L| > outlierTolerance, or d is known and |x_R - (x_L - d)| > outlierTolerance.
The rest (near misses, and matches at pixels of unknown disparity that are on their epipolar line)
are labelled 0 as well but counted as ambiguous: they stay in the case, so that every method is
given the real matches, and no method is credited or blamed for them, since the success rule and
the inlier counts only look at labelled inliers.

@param c the case; keypoints in the coordinates of the map times @p scale.
@param disparity left-image disparity in pixels of the map's resolution, CV_8U or CV_32F, 0 = unknown.
@param scale keypoint coordinates over map coordinates (0.5 for keypoints found on images halved in
       size); pixel centres are aligned as INTER_AREA resizing aligns them.
@param inlierTolerance px, at the keypoints' scale. @param outlierTolerance px, at the keypoints' scale.
*/
LabelCounts labelByDisparity(TwoViewCase& c, const Mat& disparity, double scale, double inlierTolerance = 2,
                             double outlierTolerance = 8);

/** @brief The aloe case: aloeL.jpg / aloeR.jpg of @p dataDir matched by matchImages at @p scale and
labelled by labelByDisparity with aloeGT.png (the full-resolution disparity of aloeL), tolerances
2 and 8 px at that scale. There is no degenerate configuration: every inlier has label 1. */
TwoViewCase makeAloeCase(const std::string& dataDir = sampleDataDir(), double scale = 0.5);

/** @brief A photometric and scale degradation of an image: resized by @p scale (INTER_AREA), blurred
(Gaussian of @p blurSigma px of the resized image), Gaussian noise of @p noiseSigma grey levels (drawn
from @p seed) added, and JPEG-compressed at @p jpegQuality, in that order; each step is skipped at its
neutral value (1, 0, 0, 0). */
struct Degradation {
    double scale = 1;
    double blurSigma = 0;
    double noiseSigma = 0;
    int jpegQuality = 0;  //!< 1..100; 0: no JPEG
    uint64 seed = 0;
    bool isNone() const { return scale == 1 && blurSigma == 0 && noiseSigma == 0 && jpegQuality == 0; }
    std::string describe() const;  //!< e.g. "x0.62, blur 1.4, noise 5.1, JPEG 41"
};

/** The degraded copies of issue #14: scale uniform in [0.5, 0.7], blur sigma in [1, 2], noise sigma in
    [3, 8], JPEG quality in [30, 60], all from @p rng. */
Degradation drawDegradation(RNG& rng);

/** @p image (grayscale or colour) degraded by @p d; the same call gives the same image. */
Mat degradeImage(const Mat& image, const Degradation& d);

/** A, x_original = A x_degraded in homogeneous pixel coordinates (pixel centres aligned as
    INTER_AREA aligns them): a geometry known in the original image carries over through A. */
Matx33d degradedToOriginal(const Degradation& d);

/** @brief matchImages(image1, degradeImage(image2, d)), keypoints of image 2 in the degraded image;
@p original receives the same case with those keypoints moved to image 2's original frame
(positions through degradedToOriginal, sizes divided by the scale), to be labelled by a geometry of
the original images; carryLabels then gives the result its labels and F. */
TwoViewCase matchDegraded(const Mat& image1, const Mat& image2, const Degradation& d, TwoViewCase& original,
                          int detector = DETECTOR_SIFT);
/** Copies the labels of @p original (as from matchDegraded) to @p c, and its F, if any, as
    A^T F with A = degradedToOriginal(d). */
void carryLabels(const TwoViewCase& original, const Degradation& d, TwoViewCase& c);

/** makeAloeCase with aloeR degraded by @p degradation2 after the resize by @p scale, the labels
    carried over through degradedToOriginal. @p ambiguous (optional) receives per correspondence
    whether the labelling left it ambiguous (labelled 0, but neither clearly right nor wrong).
    @p detector: the features matched (a beem::PriorDetector, matchImages). */
TwoViewCase makeAloeCase(const std::string& dataDir, double scale, const Degradation& degradation2,
                         std::vector<uchar>* ambiguous = nullptr, int detector = DETECTOR_SIFT);

/** @brief Labels correspondences by the homography @p H (x2 ~ H x1) of a planar scene: inlier (1) when
keypoints2's point is within @p inlierTolerance px of H x1, outlier beyond @p outlierTolerance or
when H x1 falls outside the image 2 of @p image2Size (no true match exists), ambiguous in between
(labelled 0; @p ambiguous, when given, marks them). c.F is left as it is: a plane does not determine
F. */
LabelCounts labelByHomography(TwoViewCase& c, const Matx33d& H, Size image2Size, double inlierTolerance,
                              double outlierTolerance, std::vector<uchar>* ambiguous = nullptr);

/** @brief graf1.png / graf3.png of @p dataDir (a painted wall, 40 degrees apart) with image 2
degraded by @p degradation2, labelled by labelByHomography with H1to3p.xml, tolerances 2 and 10 px
(of the original images). A planar scene: the case is for the inlier rate of the ratios, not for F
(c.F is empty). @p detector: the features matched (a beem::PriorDetector, matchImages). */
TwoViewCase makeGrafCase(const std::string& dataDir = sampleDataDir(),
                         const Degradation& degradation2 = Degradation(),
                         std::vector<uchar>* ambiguous = nullptr, int detector = DETECTOR_SIFT);

/** @brief The inner chessboard corners found in both images of one stereo pair. */
struct ChessboardPair {
    std::string image1, image2;               //!< paths of the left and right images
    std::vector<Point2f> corners1, corners2;  //!< corners1[i] <-> corners2[i], in the undistorted images
};

/** @brief A stereo rig calibrated from chessboard views: each camera's intrinsics and lens distortion,
and one F for all pairs, in the coordinates of the undistorted images. */
struct ChessboardRig {
    std::vector<ChessboardPair> pairs;
    Size imageSize;                  //!< of every image of the rig
    Mat cameraMatrix1, distCoeffs1;  //!< left camera (cv::calibrateCamera)
    Mat cameraMatrix2, distCoeffs2;  //!< right camera
    double reprojectionError1 = 0;   //!< RMS px of the left camera's calibration
    double reprojectionError2 = 0;   //!< RMS px of the right camera's calibration
    Mat F;                           //!< fundamentalFromChessboards(pairs), 3x3 CV_64F
};

/** @brief Calibrates the stereo rig of the pairs left*.jpg / right*.jpg of @p dataDir (matched by the
rest of the name; a left image without its right one is skipped).

The pairs are those in which cv::findChessboardCorners finds the @p patternSize inner corners in both
images (refined with cornerSubPix). Each camera is calibrated with cv::calibrateCamera on its views
and the corners are undistorted: a fundamental matrix does not model lens distortion, and these
lenses bend lines by several pixels at the image border, where much of a scene's SIFT matches are.
F is then fundamentalFromChessboards of the undistorted corners of all pairs. Throws when fewer than
three pairs are found. */
ChessboardRig calibrateChessboardRig(const std::string& dataDir = sampleDataDir(),
                                     Size patternSize = Size(9, 6));

/** @brief One F for a stereo rig from the chessboard corners of all its pairs together: the
normalized eight-point algorithm (cv::findFundamentalMat, FM_8POINT) on all corners, then a few
iterations of Sampson-weighted eight-point reweighting with rank 2 enforced, keeping the iterate
of smallest RMS Sampson distance (the eight-point solution minimises an algebraic error, which
weights the corners unevenly). Empty when there are fewer than 8 corners. */
Mat fundamentalFromChessboards(const std::vector<ChessboardPair>& pairs);

/** RMS of the symmetric epipolar distance, sqrt((d(x2, F x1)^2 + d(x1, F^T x2)^2) / 2) per point
    pair, over all pairs; infinity for an empty F. */
double rmsSymmetricEpipolarDistance(const Mat& F, const std::vector<Point2f>& points1,
                                    const std::vector<Point2f>& points2);

/** @brief Labels correspondences by their Sampson distance to a known F and sets c.F: inlier when
below @p threshold, with label 2 (degenerate) when keypoints1's point lies inside the polygon
@p degenerateRegion1 (image 1 coordinates; empty: none is degenerate), outlier otherwise.
Only the distance to the epipolar lines is checked, so a wrong match that happens to lie along its
epipolar line is labelled inlier; none is ambiguous. */
LabelCounts labelByEpipolarDistance(TwoViewCase& c, const Mat& F, double threshold,
                                    const std::vector<Point2f>& degenerateRegion1);

/** @brief A real case from pair @p index of a chessboard rig: SIFT matches (matchImages) of the two
images undistorted with the rig's calibration, labelled by labelByEpipolarDistance with the rig's F
and @p threshold, degenerate (label 2) inside the convex hull of the pair's corners in image 1 (the
board plane). Keypoints are in the undistorted images. */
TwoViewCase makeChessboardCase(const ChessboardRig& rig, size_t index, double threshold = 1.5);

/** makeChessboardCase with the undistorted image 2 degraded by @p degradation2, the labels carried
    over through degradedToOriginal. @p ambiguous (optional) marks the outliers whose Sampson
    distance to the rig's F (in the original images) is below 8 px, the outlier tolerance of the
    aloe case: neither clearly right nor clearly wrong. @p detector: the features matched (a
    beem::PriorDetector, matchImages). */
TwoViewCase makeChessboardCase(const ChessboardRig& rig, size_t index, double threshold,
                               const Degradation& degradation2, std::vector<uchar>* ambiguous = nullptr,
                               int detector = DETECTOR_SIFT);

/** @brief A pair of unrelated images: SIFT matches (matchImageFiles), every one labelled outlier, no F.
The right answer of an estimator is no model at all. */
TwoViewCase makeUnrelatedCase(const std::string& path1, const std::string& path2, double scale1 = 1,
                              double scale2 = 1, int detector = DETECTOR_SIFT);

/** @brief The image files of opencv-doc that samples/beem_learn_prior learns the default priors
from (modules/beem/doc/priors.md): single images warped onto themselves, and the images of the unrelated pairs
of priorTrainingUnrelatedPairs(). None of them is used by a test: see accuracyTestImages(). */
std::vector<std::string> priorTrainingImages();
/** The images warped onto themselves (with degradations) for the ratio samples S_in and S_out. */
std::vector<std::string> priorTrainingWarpImages();
/** Real pairs of training images (image 1, image 2) without a known geometry: labelled by a robust
    fit for the ratio samples. */
std::vector<std::pair<std::string, std::string>> priorTrainingRealPairs();
/** The unrelated pairs (image 1, image 2) of training images whose chance support gives P_om. */
std::vector<std::pair<std::string, std::string>> priorTrainingUnrelatedPairs();

/** The image files the real-scene tests read (aloe, graf, the chessboard rig, the unrelated
    pairs of the tests), disjoint from priorTrainingImages(). */
std::vector<std::string> accuracyTestImages();

}  // namespace beem
}  // namespace cv

#endif  // BEEM_EVAL_REAL_SCENES_HPP

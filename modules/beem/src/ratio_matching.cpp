// This file is part of the beem module. See README.md at the top of the repository.
//
// knnMatch output to BEEM's inputs, and the approximate 2-NN ratio matcher (cv::flann: randomized
// kd-trees for float descriptors, LSH for binary ones). modules/beem/doc/matching.md has the measurements.
#include <opencv2/flann.hpp>

#include "precomp.hpp"

namespace cv {
namespace beem {

RatioMatcherParams::RatioMatcherParams()
    : trees(1), checks(28), lshTables(8), lshKeySize(16), lshMultiProbeLevel(1), randomSeed(0) {}

void fromKnnMatches(const std::vector<KeyPoint>& queryKeypoints, const std::vector<KeyPoint>& trainKeypoints,
                    const std::vector<std::vector<DMatch>>& knnMatches, std::vector<KeyPoint>& keypoints1,
                    std::vector<KeyPoint>& keypoints2, std::vector<float>& ratios,
                    std::vector<DMatch>& matches) {
    // Filled aside, so that an output may be one of the inputs, and an error leaves the outputs alone.
    std::vector<KeyPoint> k1, k2;
    std::vector<float> r;
    std::vector<DMatch> m;
    k1.reserve(knnMatches.size());
    k2.reserve(knnMatches.size());
    r.reserve(knnMatches.size());
    m.reserve(knnMatches.size());
    for (size_t q = 0; q < knnMatches.size(); q++) {
        const std::vector<DMatch>& list = knnMatches[q];
        if (list.size() < 2) continue;
        const DMatch &a = list[0], &b = list[1];
        if (a.queryIdx < 0 || (size_t)a.queryIdx >= queryKeypoints.size())
            CV_Error(
                Error::StsOutOfRange,
                format("fromKnnMatches: knnMatches[%zu][0].queryIdx = %d, but there are %zu query keypoints",
                       q, a.queryIdx, queryKeypoints.size()));
        if (a.trainIdx < 0 || (size_t)a.trainIdx >= trainKeypoints.size())
            CV_Error(
                Error::StsOutOfRange,
                format("fromKnnMatches: knnMatches[%zu][0].trainIdx = %d, but there are %zu train keypoints",
                       q, a.trainIdx, trainKeypoints.size()));
        if (!(a.distance >= 0) || !(b.distance >= a.distance))
            CV_Error(
                Error::StsBadArg,
                format("fromKnnMatches: knnMatches[%zu] has distances %g, %g; they must be >= 0 and sorted "
                       "(nearest first, as knnMatch returns them)",
                       q, a.distance, b.distance));
        k1.push_back(queryKeypoints[a.queryIdx]);
        k2.push_back(trainKeypoints[a.trainIdx]);
        r.push_back(b.distance > 0 ? a.distance / b.distance : 1.f);
        m.push_back(a);
    }
    keypoints1.swap(k1);
    keypoints2.swap(k2);
    ratios.swap(r);
    matches.swap(m);
}

namespace {

Mat checkedDescriptors(InputArray descriptors, size_t keypoints, const char* name) {
    const Mat d = descriptors.getMat();
    if (d.empty() && keypoints == 0) return d;
    if (d.type() != CV_32FC1 && d.type() != CV_8UC1)
        CV_Error(
            Error::StsUnsupportedFormat,
            format("ratioMatch: %s must be CV_32FC1 (float descriptors such as SIFT's) or CV_8UC1 (binary "
                   "ones such as ORB's)",
                   name));
    if ((size_t)d.rows != keypoints)
        CV_Error(Error::StsUnmatchedSizes,
                 format("ratioMatch: %s has %d rows for %zu keypoints", name, d.rows, keypoints));
    return d;
}

// Runs f with the calling thread's cv::theRNG() in a fixed state (the randomized trees and the LSH
// hash functions draw from it), then gives the caller's state back, also when f throws.
template <typename F>
void withSeed(uint64 seed, F f) {
    RNG& rng = theRNG();
    const uint64 callerState = rng.state;
    rng.state = seed;
    try {
        f();
    } catch (...) {
        rng.state = callerState;
        throw;
    }
    rng.state = callerState;
}

}  // namespace

void ratioMatch(const std::vector<KeyPoint>& queryKeypoints, InputArray queryDescriptors,
                const std::vector<KeyPoint>& trainKeypoints, InputArray trainDescriptors,
                std::vector<KeyPoint>& keypoints1, std::vector<KeyPoint>& keypoints2,
                std::vector<float>& ratios, std::vector<DMatch>& matches, const RatioMatcherParams& params) {
    Mat query = checkedDescriptors(queryDescriptors, queryKeypoints.size(), "queryDescriptors");
    Mat train = checkedDescriptors(trainDescriptors, trainKeypoints.size(), "trainDescriptors");
    if (!query.empty() && !train.empty()) {
        if (query.type() != train.type())
            CV_Error(Error::StsUnmatchedFormats,
                     "ratioMatch: queryDescriptors and trainDescriptors must have the same type");
        if (query.cols != train.cols)
            CV_Error(Error::StsUnmatchedSizes, format("ratioMatch: queryDescriptors has %d columns, "
                                                      "trainDescriptors %d",
                                                      query.cols, train.cols));
    }
    if (params.trees < 1 || params.checks < 1 || params.lshTables < 1 || params.lshKeySize < 1 ||
        params.lshKeySize > 32 || params.lshMultiProbeLevel < 0)
        CV_Error(Error::StsOutOfRange,
                 format("ratioMatch: parameters out of range (trees %d, checks %d: >= 1; lshTables %d >= 1, "
                        "lshKeySize %d in [1, 32], lshMultiProbeLevel %d >= 0)",
                        params.trees, params.checks, params.lshTables, params.lshKeySize,
                        params.lshMultiProbeLevel));
    if (query.empty() || train.rows < 2) {
        keypoints1.clear();
        keypoints2.clear();
        ratios.clear();
        matches.clear();
        return;
    }

    const bool binary = query.type() == CV_8UC1;
    // cv::flann reads rows at a stride of one row's width: continuous copies of views.
    if (!query.isContinuous()) query = query.clone();
    if (!train.isContinuous()) train = train.clone();
    Ptr<flann::Index> index;
    withSeed(0x5eed0000u + (uint64)(unsigned)params.randomSeed, [&] {
        if (binary)
            index = makePtr<flann::Index>(
                train, flann::LshIndexParams(params.lshTables, params.lshKeySize, params.lshMultiProbeLevel),
                cvflann::FLANN_DIST_HAMMING);
        else
            index =
                makePtr<flann::Index>(train, flann::KDTreeIndexParams(params.trees), cvflann::FLANN_DIST_L2);
    });

    // -1: no neighbour found (LSH can find fewer than two); such lists are skipped.
    Mat indices(query.rows, 2, CV_32S, Scalar(-1));
    Mat distances(query.rows, 2, binary ? CV_32S : CV_32F, Scalar(-1));
    const flann::SearchParams search(params.checks);
    // Each query is searched on its own, so splitting them changes nothing in the result. The outputs
    // are row ranges of continuous matrices, which knnSearch fills in place.
    const int stripes = std::max(1, std::min(getNumThreads() * 4, query.rows / 64));
    parallel_for_(
        Range(0, query.rows),
        [&](const Range& rows) {
            Mat i = indices.rowRange(rows), d = distances.rowRange(rows);
            index->knnSearch(query.rowRange(rows), i, d, 2, search);
            CV_Assert(i.data == indices.ptr(rows.start) && d.data == distances.ptr(rows.start));
        },
        stripes);

    std::vector<std::vector<DMatch>> knn(query.rows);
    for (int q = 0; q < query.rows; q++) {
        const int* idx = indices.ptr<int>(q);
        for (int j = 0; j < 2 && idx[j] >= 0; j++) {
            // kd-trees report squared L2 distances; BFMatcher and the ratio use L2.
            const float dist = binary ? (float)distances.at<int>(q, j) : std::sqrt(distances.at<float>(q, j));
            knn[q].push_back(DMatch(q, idx[j], 0, dist));
        }
    }
    fromKnnMatches(queryKeypoints, trainKeypoints, knn, keypoints1, keypoints2, ratios, matches);
}

Ptr<Feature2D> createPriorFeatures(int detector) {
    switch (detector) {
        case DETECTOR_SIFT:
            return SIFT::create();
        case DETECTOR_ORB:
            return ORB::create(5000);
        case DETECTOR_AKAZE:
            return AKAZE::create();
        default:
            CV_Error_(Error::StsOutOfRange,
                      ("createPriorFeatures: detector = %d is not a beem::PriorDetector (DETECTOR_SIFT = 0, "
                       "DETECTOR_ORB = 1, DETECTOR_AKAZE = 2)",
                       detector));
    }
}

}  // namespace beem
}  // namespace cv

// This file is part of the beem module. See README.md at the top of the repository.
#include "test_accuracy_common.hpp"

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>

#include "test_precomp.hpp"

namespace opencv_test {

EvaluationTable& accuracyTable() {
    static EvaluationTable table;
    return table;
}

namespace {

// Prints the table once, after the last test: one table per run of the suite is what notes quote.
class AccuracyTablePrinter : public ::testing::Environment {
public:
    void TearDown() override {
        const EvaluationTable& table = accuracyTable();
        if (table.sceneSets().empty()) return;
        std::cout << "\nAccuracy of BEEM and cv::findFundamentalMat (threshold " << kAccuracyThreshold
                  << " px, maxIters " << kAccuracyMaxIters << ", ratio <= 0.8 given to every method):\n\n";
        table.print(std::cout);
        std::cout << std::endl;
        const char* path = std::getenv("BEEM_ACCURACY_TABLE");
        if (path && *path) {
            std::ofstream file(path);
            table.print(file);
        }
    }
};

::testing::Environment* const printer = ::testing::AddGlobalTestEnvironment(new AccuracyTablePrinter);

}  // namespace

void expectValidBeemModel(const TwoViewCase& c, const Mat& F, const Mat& mask, double inlierThreshold,
                          double ratioThreshold) {
    ASSERT_EQ((int)c.ratios.size(), mask.rows);
    ASSERT_EQ(CV_8UC1, mask.type());
    if (F.empty()) {
        EXPECT_EQ(0, countNonZero(mask)) << "a mask without a model";
        return;
    }
    ASSERT_EQ(Size(3, 3), F.size());
    ASSERT_EQ(CV_64FC1, F.type());
    Mat w;
    SVD::compute(F, w);
    EXPECT_LT(w.at<double>(2), 1e-9 * w.at<double>(0)) << "F is not of rank 2: singular values " << w.t();
    // The mask is the consensus set of F: every usable correspondence whose centre is within the
    // threshold, and no other.
    const Matx33d Fm(F);
    int outside = 0, missed = 0;
    for (int i = 0; i < mask.rows; i++) {
        const bool masked = mask.at<uchar>(i) != 0;
        const bool usable = c.ratios[i] <= ratioThreshold;
        const double d = sampsonDistance(Fm, Point2d(c.keypoints1[i].pt), Point2d(c.keypoints2[i].pt));
        if (masked && (!usable || d > inlierThreshold + 1e-9) && outside++ < 5)
            ADD_FAILURE() << "reported inlier " << i << " is " << d << " px from F, ratio " << c.ratios[i];
        if (!masked && usable && d < inlierThreshold - 1e-9 && missed++ < 5)
            ADD_FAILURE() << "usable correspondence " << i << " is " << d << " px from F, not in the mask";
    }
    EXPECT_EQ(0, outside) << "reported inliers beyond the threshold or above the ratio threshold";
    EXPECT_EQ(0, missed) << "usable correspondences within the threshold left out of the mask";
}

void expectValidBeemResult(const TwoViewCase& usable, const MethodRun& beem) {
    expectValidBeemModel(usable, beem.F, beem.mask, kAccuracyThreshold, 0.8);
}

std::vector<MethodRun> runAllMethods(const std::string& sceneSet, const TwoViewCase& usable, int seed,
                                     int priorDetector) {
    std::vector<MethodRun> runs;
    for (int m = 0; m < METHOD_COUNT; m++) {
        runs.push_back(runMethod(usable, m, kAccuracyThreshold, kAccuracyMaxIters, seed, 0.8, priorDetector));
        accuracyTable().add(sceneSet, m, scoreRun(usable, runs.back()), runs.back().milliseconds);
    }
    expectValidBeemResult(usable, runs[METHOD_BEEM]);
    return runs;
}

std::vector<MethodRun> runAllMethods(const std::string& sceneSet, const TwoViewCase& usable, int seed,
                                     double trueInlierRate, int priorDetector) {
    std::vector<MethodRun> runs = runAllMethods(sceneSet, usable, seed, priorDetector);
    accuracyTable().addInlierRateError(sceneSet,
                                       std::abs(runs[METHOD_BEEM].estimatedInlierRate - trueInlierRate));
    return runs;
}

void expectBeemNotBehindUsac(const std::string& sceneSet, double points) {
    const EvaluationTable& table = accuracyTable();
    const double beem = table.successRate(sceneSet, METHOD_BEEM);
    ASSERT_GE(beem, 0) << "no BEEM runs in " << sceneSet;
    int best = -1;
    for (int m : {METHOD_USAC_DEFAULT, METHOD_USAC_ACCURATE, METHOD_USAC_MAGSAC, METHOD_USAC_PROSAC,
                  METHOD_USAC_FAST})
        if (best < 0 || table.successRate(sceneSet, m) > table.successRate(sceneSet, best)) best = m;
    EXPECT_GE(beem, table.successRate(sceneSet, best) - points - 1e-12)
        << sceneSet << ": BEEM " << 100 * beem << "%, " << methodName(best) << " "
        << 100 * table.successRate(sceneSet, best) << "%";
}

double labelledInlierRate(const TwoViewCase& c) {
    if (c.labels.empty()) return 0;
    const size_t outliers = std::count(c.labels.begin(), c.labels.end(), (int)LABEL_OUTLIER);
    return (double)(c.labels.size() - outliers) / (double)c.labels.size();
}

std::string usableSummary(const std::vector<TwoViewCase>& usableCases) {
    CV_Assert(!usableCases.empty());
    size_t nMin = SIZE_MAX, nMax = 0;
    double rMin = 1, rMax = 0;
    for (const TwoViewCase& c : usableCases) {
        nMin = std::min(nMin, c.ratios.size());
        nMax = std::max(nMax, c.ratios.size());
        rMin = std::min(rMin, labelledInlierRate(c));
        rMax = std::max(rMax, labelledInlierRate(c));
    }
    const std::string n = nMin == nMax ? format("%zu", nMin) : format("%zu-%zu", nMin, nMax);
    const std::string r = cvRound(100 * rMin) == cvRound(100 * rMax)
                              ? format("%d%%", cvRound(100 * rMin))
                              : format("%d-%d%%", cvRound(100 * rMin), cvRound(100 * rMax));
    return "usable N " + n + ", inliers " + r;
}

void saveCaseIfRequested(const std::string& sceneSet, int index, const TwoViewCase& c) {
    const char* dir = std::getenv("BEEM_ACCURACY_CASES_DIR");
    if (!dir || !*dir) return;
    // The scene set's name, reduced to characters that are safe in a file name.
    std::string slug;
    for (char ch : sceneSet) {
        if (std::isalnum((unsigned char)ch))
            slug += ch;
        else if (!slug.empty() && slug.back() != '-')
            slug += '-';
    }
    while (!slug.empty() && slug.back() == '-') slug.pop_back();
    TwoViewCase named = c;
    named.description = sceneSet;  // beem_eval groups the cases of one set by their description
    writeCase(format("%s/%s-%02d.yml.gz", dir, slug.c_str(), index), named);
}

const TwoViewCase& aloeCase() {
    static const TwoViewCase c = makeAloeCase(sampleDataDir(), 0.5);
    return c;
}

const ChessboardRig& chessboardRig() {
    static const ChessboardRig rig = calibrateChessboardRig(sampleDataDir());
    return rig;
}

namespace {

double inlierRateOf(const TwoViewCase& c, const std::vector<uchar>& ambiguous, double ratioThreshold) {
    int in = 0, out = 0;
    for (size_t i = 0; i < c.ratios.size(); i++) {
        if (c.ratios[i] > ratioThreshold || (!ambiguous.empty() && ambiguous[i])) continue;
        (c.labels[i] != LABEL_OUTLIER ? in : out)++;
    }
    return in + out ? (double)in / (in + out) : 0;
}

std::vector<LabelledRealCase> makeLabelledTestCases(bool degraded, int detector) {
    std::vector<LabelledRealCase> out;
    RNG rng(degraded ? 1401 : 0);
    const int copies = degraded ? 2 : 1;
    const auto add = [&out](const std::string& kind, const std::string& name, const Degradation& d,
                            const TwoViewCase& c, const std::vector<uchar>& ambiguous) {
        LabelledRealCase r;
        r.kind = kind;
        r.name = name + (d.isNone() ? "" : " (" + d.describe() + ")");
        r.c = c;
        r.ambiguous = ambiguous;
        r.inlierRate = inlierRateOf(c, ambiguous, 0.8);
        out.push_back(r);
    };
    for (int k = 0; k < copies; k++) {
        std::vector<uchar> ambiguous;
        const Degradation d = degraded ? drawDegradation(rng) : Degradation();
        add("aloe", "aloe", d, makeAloeCase(sampleDataDir(), 0.5, d, &ambiguous, detector), ambiguous);
    }
    const ChessboardRig& rig = chessboardRig();
    for (size_t p = 0; p < rig.pairs.size(); p++)
        for (int k = 0; k < copies; k++) {
            std::vector<uchar> ambiguous;
            const Degradation d = degraded ? drawDegradation(rng) : Degradation();
            const TwoViewCase c = makeChessboardCase(rig, p, 1.5, d, &ambiguous, detector);
            add("chessboard", c.image1, d, c, ambiguous);
        }
    for (int k = 0; k < copies; k++) {
        std::vector<uchar> ambiguous;
        const Degradation d = degraded ? drawDegradation(rng) : Degradation();
        add("graf", "graf", d, makeGrafCase(sampleDataDir(), d, &ambiguous, detector), ambiguous);
    }
    return out;
}

}  // namespace

const std::vector<LabelledRealCase>& labelledTestCases(bool degraded, int detector) {
    // Per detector and kind, made on first use; the tests run on one thread.
    static std::map<std::pair<bool, int>, std::vector<LabelledRealCase>> made;
    const std::pair<bool, int> key(degraded, detector);
    auto it = made.find(key);
    if (it == made.end()) it = made.emplace(key, makeLabelledTestCases(degraded, detector)).first;
    return it->second;
}

// alpha-hat with a prior learned from the pair's own labelled matches (its inlier and outlier
// ratios at or below the threshold, the ambiguous ones left out), fitted on the same matches without
// a stretch: what a fit of learned densities gives at best on this pair. NaN when either kind has
// fewer than the ten ratios a RatioPrior needs.
double ownDensitiesEstimate(const LabelledRealCase& l) {
    const BEEMParams p;
    std::vector<float> in, out, all;
    for (size_t i = 0; i < l.c.ratios.size(); i++) {
        const float r = l.c.ratios[i];
        if (r > p.ratioThreshold || (!l.ambiguous.empty() && l.ambiguous[i])) continue;
        all.push_back(r);
        (l.c.labels[i] != LABEL_OUTLIER ? in : out).push_back(r);
    }
    if (in.size() < 10 || out.size() < 10) return std::numeric_limits<double>::quiet_NaN();
    return RatioPrior(in, out).fitInlierRateEM(all, p.ratioThreshold, p.cdfPoints, false).alpha;
}

TwoViewCase syntheticScene(int kind, double inlierRate, double degenerateShare, int n, uint64 seed) {
    SyntheticSceneParams p;
    p.kind = kind;
    p.inlierRate = inlierRate;
    p.degenerateShare = degenerateShare;
    p.numCorrespondences = n;
    p.seed = seed;
    return makeSyntheticScene(p);
}

void expectThrowNaming(const std::function<void()>& f, const std::string& name) {
    try {
        f();
        ADD_FAILURE() << "no exception; expected one naming " << name;
    } catch (const cv::Exception& e) {
        EXPECT_NE(std::string::npos, e.msg.find(name)) << e.msg;
    }
}

}  // namespace opencv_test

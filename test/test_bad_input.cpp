// This file is part of the beem module. See README.md at the top of the repository.
//
// Every bad or degenerate input of modules/beem/doc/bad-input.md and what it gets: one table row
// there, one row of a table here, under the same name.
#include "test_accuracy_common.hpp"
#include "test_precomp.hpp"

namespace opencv_test {
namespace {

const float kNaN = std::numeric_limits<float>::quiet_NaN();
const float kInf = std::numeric_limits<float>::infinity();

// One call of findFundamentalMatBEEM: the keypoints, the ratios (any InputArray layout, as a Mat)
// and the parameters.
struct Call {
    std::vector<KeyPoint> k1, k2;
    Mat ratios;
    BEEMParams params;
};

// What the call gets, as the table of modules/beem/doc/bad-input.md says it.
enum Outcome {
    THROWS,        // cv::Exception whose message holds `names`
    EMPTY,         // an empty F, the mask all zeros, report.modelFound false
    NOT_SEARCHED,  // EMPTY, and the search did not run (STOP_NONE)
    MODEL,         // a valid F: rank 2, its mask exactly the usable correspondences within the threshold
    FLAGGED,       // a valid F with report.degenerateSupport
    EMPTY_OR_FLAGGED,
    EMPTY_OR_MODEL  // either; a model is valid
};

struct Row {
    std::string name;  // the row of modules/beem/doc/bad-input.md
    Call call;
    Outcome outcome;
    std::string names;  // THROWS: a part of the message
};

Mat column(const std::vector<float>& r) { return Mat(r, true); }

Call callOf(const TwoViewCase& c) {
    Call call;
    call.k1 = c.keypoints1;
    call.k2 = c.keypoints2;
    call.ratios = column(c.ratios);
    return call;
}

// A solvable scene with a unique F: 40% inliers spread in depth.
Call good(int n = 200, uint64 seed = 11) { return callOf(syntheticScene(SCENE_GENERAL, 0.4, 0, n, seed)); }

// Correspondences related by one homography H (a plane, or a camera turning about its centre):
// the second keypoint's size and angle follow H's local linear map at the point.
Call throughHomography(const Matx33d& H, const std::vector<Point2f>& points, uint64 seed) {
    RNG rng(seed);
    Call call;
    for (const Point2f& p : points) {
        const Vec3d x = H * Vec3d(p.x, p.y, 1);
        const Point2d q(x[0] / x[2], x[1] / x[2]);
        // The Jacobian of x -> H x at p.
        Matx22d J;
        for (int r = 0; r < 2; r++)
            for (int c = 0; c < 2; c++) J(r, c) = (H(r, c) - (r == 0 ? q.x : q.y) * H(2, c)) / x[2];
        const float size = (float)rng.uniform(3.0, 10.0), angle = (float)rng.uniform(0.0, 360.0);
        const double t = angle * CV_PI / 180;
        const Vec2d d = J * Vec2d(std::cos(t), std::sin(t));
        const double scale = std::sqrt(std::abs(determinant(J)));
        double angle2 = std::atan2(d[1], d[0]) * 180 / CV_PI;
        if (angle2 < 0) angle2 += 360;
        call.k1.push_back(KeyPoint(p, size, angle));
        call.k2.push_back(KeyPoint(Point2f((float)q.x, (float)q.y), (float)(size * scale), (float)angle2));
        call.ratios.push_back(rng.uniform(0.2f, 0.6f));
    }
    return call;
}

std::vector<Point2f> randomPoints(int n, uint64 seed) {
    RNG rng(seed);
    std::vector<Point2f> p(n);
    for (Point2f& q : p) q = Point2f(rng.uniform(20.f, 620.f), rng.uniform(20.f, 460.f));
    return p;
}

Matx33d pureRotation() {
    // K R K^-1: a camera turning by a few degrees about its centre sees no parallax.
    const Matx33d K(600, 0, 320, 0, 600, 240, 0, 0, 1);
    Matx33d R;
    Rodrigues(Vec3d(0.02, -0.05, 0.03), R);
    return K * R * K.inv();
}

Call withKeypointValue(int image, int index, const std::string& field, float v) {
    Call c = good(40);
    KeyPoint& k = (image == 1 ? c.k1 : c.k2)[index];
    if (field == "x") k.pt.x = v;
    if (field == "y") k.pt.y = v;
    if (field == "size") k.size = v;
    if (field == "angle") k.angle = v;
    return c;
}

Call withRatios(const Mat& ratios) {
    Call c = good(40);
    c.ratios = ratios;
    return c;
}

// The ratios of good(40) with ratios[5] = v, in layout 0 (N x 1), 1 (1 x N), 2 (2 x N/2).
Mat badRatios(int depth, int layout, double v) {
    Mat r;
    good(40).ratios.convertTo(r, depth);
    if (depth == CV_32F) r.at<float>(5) = (float)v;
    if (depth == CV_64F) r.at<double>(5) = v;
    if (layout == 1) r = r.reshape(1, 1);
    if (layout == 2) r = r.reshape(1, 2);
    return r;
}

template <typename T>
Call withParam(T BEEMParams::*field, T value) {
    Call c = good();
    c.params.*field = value;
    return c;
}

std::vector<Row> badInputTable() {
    std::vector<Row> t;
    const auto add = [&t](const std::string& name, const Call& call, Outcome o,
                          const std::string& names = "") {
        t.push_back(Row{name, call, o, names});
    };
    // Sizes and layouts.
    {
        Call c = good(40);
        c.k2.pop_back();
        add("sizes-differ/keypoints", c, THROWS, "keypoints2");
        add("sizes-differ/ratios", withRatios(Mat(39, 1, CV_32F, Scalar(0.5))), THROWS, "ratios");
        add("sizes-differ/ratios-empty", withRatios(Mat()), THROWS, "ratios");
        add("ratios-2d", withRatios(Mat(2, 20, CV_32F, Scalar(0.5))), THROWS, "ratios");
        add("ratios-channels", withRatios(Mat(20, 1, CV_32FC2, Scalar::all(0.5))), THROWS, "ratios");
        add("ratios-type", withRatios(Mat(40, 1, CV_32S, Scalar(0))), THROWS, "ratios");
        Call g = good();
        Mat wide(g.ratios.rows, 3, CV_64F, Scalar(0.9)), middle = wide.col(1);
        g.ratios.convertTo(middle, CV_64F);  // in place: the same size and type
        g.ratios = middle;
        add("ratios-not-continuous", g, MODEL);
    }
    // Empty input and too few usable correspondences.
    add("empty", Call(), NOT_SEARCHED);
    for (int usable = 1; usable <= 7; usable++) {
        Call c = good(40);
        for (int i = usable; i < 40; i++) c.ratios.at<float>(i) = 0.95f;  // above ratioThreshold
        add(format("usable-1-7/%d", usable), c, NOT_SEARCHED);
    }
    // Non-finite values anywhere in the keypoints.
    const char* fields[] = {"x", "y", "size", "angle"};
    const float nonFinite[] = {kNaN, kInf, -kInf};
    for (int image = 1; image <= 2; image++)
        for (const char* f : fields)
            for (float v : nonFinite) {
                const std::string member = std::string(f) == "x" || std::string(f) == "y" ? "pt" : f;
                add(format("non-finite/keypoints%d.%s=%g", image, f, v), withKeypointValue(image, 7, f, v),
                    THROWS, format("keypoints%d[7].%s", image, member.c_str()));
            }
    // Ratios outside [0, 1] or NaN, in both depths and layouts; the bounds themselves are valid.
    const double badValues[] = {-0.1, 1.5, std::numeric_limits<double>::quiet_NaN(), -kInf, 1 + 1e-12};
    for (int depth : {CV_32F, CV_64F})
        for (int layout = 0; layout < 3; layout++)
            for (double v : badValues) {
                if (depth == CV_32F && v == 1 + 1e-12) continue;  // not representable
                add(format("ratios-out-of-range/%s-%s/%g", depth == CV_32F ? "32F" : "64F",
                           layout == 0   ? "Nx1"
                           : layout == 1 ? "1xN"
                                         : "2-D",
                           v),
                    withRatios(badRatios(depth, layout, v)), THROWS, layout == 2 ? "ratios" : "ratios[5]");
            }
    {
        Call c = good();
        c.ratios.at<float>(3) = 0;
        c.ratios.at<float>(4) = 1;
        add("ratios-bounds", c, MODEL);
        std::vector<double> r;
        Call g = good();
        g.ratios.convertTo(r, CV_64F);
        g.ratios = Mat(r, true).t();
        add("ratios-1xN-double", g, MODEL);
    }
    // Keypoint size and angle.
    add("size-negative", withKeypointValue(1, 3, "size", -2.f), THROWS, "keypoints1[3].size");
    // Without a scale or an orientation the call runs on point samples (#13).
    add("size-zero", withKeypointValue(2, 3, "size", 0.f), MODEL);
    add("angle-minus-1", withKeypointValue(1, 4, "angle", -1.f), MODEL);
    {
        Call c = good(200);
        for (KeyPoint& k : c.k2) k.angle = k.angle > 180 ? k.angle - 360 : k.angle + 360;  // same directions
        add("angle-any-finite", c, MODEL);
    }
    // Degenerate geometry.
    {
        Call c = good(1);
        const KeyPoint a = c.k1[0], b = c.k2[0];
        c = Call();
        for (int i = 0; i < 50; i++) {
            c.k1.push_back(a);
            c.k2.push_back(b);
            c.ratios.push_back(0.3f);
        }
        add("all-identical", c, NOT_SEARCHED);
        Call same = throughHomography(pureRotation(), std::vector<Point2f>(60, Point2f(300, 200)), 5);
        add("all-one-location", same, EMPTY_OR_FLAGGED);
        std::vector<Point2f> line = randomPoints(100, 6);
        for (Point2f& p : line) p.y = 0.5f * p.x + 30;
        const Matx33d H(1.1, 0.05, -20, -0.03, 0.95, 15, 1e-4, -5e-5, 1);
        add("all-collinear", throughHomography(H, line, 6), EMPTY_OR_FLAGGED);
        add("one-plane", throughHomography(H, randomPoints(150, 7), 7), FLAGGED);
        add("one-plane-synthetic",
            callOf(usableSubset(syntheticScene(SCENE_DOMINANT_PLANE, 1.0, 1.0, 200, 8))), FLAGGED);
        add("pure-rotation", throughHomography(pureRotation(), randomPoints(150, 9), 9), FLAGGED);
    }
    // Every invalid value of every BEEMParams field (the bool fields have none; the priors are
    // checked by their own constructors).
    const double dNaN = std::numeric_limits<double>::quiet_NaN(),
                 dInf = std::numeric_limits<double>::infinity();
    for (double v : {0.0, -1.0, dNaN, dInf, -dInf})
        add(format("param/threshold=%g", v), withParam(&BEEMParams::threshold, v), THROWS, "threshold");
    for (double v : {0.0, 1.0, -0.5, 1.5, dNaN, dInf})
        add(format("param/confidence=%g", v), withParam(&BEEMParams::confidence, v), THROWS, "confidence");
    for (int v : {0, -1, INT_MIN})
        add(format("param/maxIterations=%d", v), withParam(&BEEMParams::maxIterations, v), THROWS,
            "maxIterations");
    for (double v : {0.0, -0.1, 1.01, dNaN, dInf})
        add(format("param/ratioThreshold=%g", v), withParam(&BEEMParams::ratioThreshold, v), THROWS,
            "ratioThreshold");
    for (double v : {0.0, -1.0, dNaN, dInf})
        add(format("param/pointOffset=%g", v), withParam(&BEEMParams::pointOffset, v), THROWS, "pointOffset");
    for (int v : {7, 0, -1, INT_MIN})
        add(format("param/maxInnerSample=%d", v), withParam(&BEEMParams::maxInnerSample, v), THROWS,
            "maxInnerSample");
    for (int v : {0, -1, INT_MIN})
        add(format("param/maxNoImprovement=%d", v), withParam(&BEEMParams::maxNoImprovement, v), THROWS,
            "maxNoImprovement");
    for (double v : {0.0, -0.1, 1.01, dNaN, dInf})
        add(format("param/outlierSupportLimit=%g", v), withParam(&BEEMParams::outlierSupportLimit, v), THROWS,
            "outlierSupportLimit");
    for (int v : {0, -1, 10001, INT_MAX})
        add(format("param/cdfPoints=%d", v), withParam(&BEEMParams::cdfPoints, v), THROWS, "cdfPoints");
    for (double v : {-0.01, 1.0, dNaN, dInf})
        add(format("param/minPriorInlierRate=%g", v), withParam(&BEEMParams::minPriorInlierRate, v), THROWS,
            "minPriorInlierRate");
    for (double v : {-0.01, 1.0, dNaN, dInf})
        add(format("param/unrelatedInlierRate=%g", v), withParam(&BEEMParams::unrelatedInlierRate, v), THROWS,
            "unrelatedInlierRate");
    for (int v : {-1, 1001, INT_MAX})
        add(format("param/refineIterations=%d", v), withParam(&BEEMParams::refineIterations, v), THROWS,
            "refineIterations");
    for (int v : {-1, 3, INT_MAX, INT_MIN})
        add(format("param/detector=%d", v), withParam(&BEEMParams::detector, v), THROWS, "detector");
    // The extreme valid values: they run.
    add("param-valid/maxIterations=1", withParam(&BEEMParams::maxIterations, 1), EMPTY_OR_MODEL);
    add("param-valid/randomSeed=INT_MIN", withParam(&BEEMParams::randomSeed, INT_MIN), MODEL);
    add("param-valid/maxInnerSample=INT_MAX", withParam(&BEEMParams::maxInnerSample, INT_MAX), MODEL);
    add("param-valid/maxNoImprovement=INT_MAX", withParam(&BEEMParams::maxNoImprovement, INT_MAX), MODEL);
    add("param-valid/cdfPoints=10000", withParam(&BEEMParams::cdfPoints, 10000), MODEL);
    add("param-valid/refineIterations=0", withParam(&BEEMParams::refineIterations, 0), MODEL);
    add("param-valid/minPriorInlierRate=0", withParam(&BEEMParams::minPriorInlierRate, 0.0), MODEL);
    add("param-valid/unrelatedInlierRate=0", withParam(&BEEMParams::unrelatedInlierRate, 0.0), MODEL);
    add("param-valid/detector=AKAZE", withParam(&BEEMParams::detector, (int)DETECTOR_AKAZE), MODEL);
    return t;
}

void expectOutcome(const Row& row) {
    const Call& c = row.call;
    Mat F, mask;
    BEEMReport report;
    try {
        F = findFundamentalMatBEEM(c.k1, c.k2, c.ratios, mask, c.params, report);
    } catch (const cv::Exception& e) {
        EXPECT_EQ(THROWS, row.outcome) << row.name << ": " << e.msg;
        if (row.outcome == THROWS) {
            EXPECT_NE(std::string::npos, e.msg.find(row.names)) << row.name << ": " << e.msg;
            EXPECT_NE(std::string::npos, e.msg.find("findFundamentalMatBEEM")) << row.name << ": " << e.msg;
        }
        return;
    }
    ASSERT_NE(THROWS, row.outcome) << row.name << ": no exception, expected one naming " << row.names;
    EXPECT_EQ(!F.empty(), report.modelFound) << row.name;
    TwoViewCase tv;
    tv.keypoints1 = c.k1;
    tv.keypoints2 = c.k2;
    if (!c.k1.empty()) {
        Mat r;
        Mat(c.ratios.clone().reshape(1, (int)c.ratios.total())).convertTo(r, CV_32F);
        tv.ratios.assign(r.begin<float>(), r.end<float>());
        expectValidBeemModel(tv, F, mask, c.params.threshold, c.params.ratioThreshold);
    }
    switch (row.outcome) {
        case NOT_SEARCHED:
            EXPECT_EQ(BEEMReport::STOP_NONE, report.stopReason) << row.name;
            EXPECT_EQ(0, report.iterations) << row.name;
            /* fall through */
        case EMPTY:
            EXPECT_TRUE(F.empty()) << row.name;
            break;
        case MODEL:
            EXPECT_FALSE(F.empty()) << row.name;
            break;
        case FLAGGED:
            EXPECT_FALSE(F.empty()) << row.name;
            EXPECT_TRUE(report.degenerateSupport) << row.name;
            break;
        case EMPTY_OR_FLAGGED:
            EXPECT_TRUE(F.empty() || report.degenerateSupport) << row.name;
            break;
        default:
            break;
    }
}

TEST(BEEM_BadInput, every_row_of_the_table) {
    const std::vector<Row> table = badInputTable();
    for (const Row& row : table) {
        SCOPED_TRACE(row.name);
        expectOutcome(row);
    }
}

// ---- duplicated correspondences ---------------------------------------------------------------

// The call on @p c with the correspondences of @p copies appended again (copies[j] is an index of c).
void expectCopiesChangeNothing(const Call& c, const std::vector<int>& copies, const std::string& what) {
    Call d = c;
    for (int i : copies) {
        d.k1.push_back(c.k1[i]);
        d.k2.push_back(c.k2[i]);
        d.ratios.push_back(c.ratios.at<float>(i));
    }
    Mat F1, F2, m1, m2;
    BEEMReport r1, r2;
    F1 = findFundamentalMatBEEM(c.k1, c.k2, c.ratios, m1, c.params, r1);
    F2 = findFundamentalMatBEEM(d.k1, d.k2, d.ratios, m2, d.params, r2);
    ASSERT_EQ(F1.empty(), F2.empty()) << what;
    if (!F1.empty()) {
        EXPECT_EQ(0, cvtest::norm(F1, F2, NORM_INF)) << what;
    }
    EXPECT_EQ(0, cvtest::norm(m1, m2.rowRange(0, m1.rows), NORM_INF)) << what;
    for (size_t j = 0; j < copies.size(); j++)
        EXPECT_EQ(m1.at<uchar>(copies[j]), m2.at<uchar>(m1.rows + (int)j)) << what << ", copy " << j;
    EXPECT_EQ((int)copies.size(), r2.duplicates) << what;
    EXPECT_EQ(countNonZero(m2), r2.inliers) << what << ": the copies are inliers of the mask";
    EXPECT_EQ(r1.iterations, r2.iterations) << what;
    EXPECT_EQ(r1.usedCorrespondences, r2.usedCorrespondences) << what;
}

TEST(BEEM_BadInput, duplicated_correspondences_change_nothing) {
    const Call c = good(200, 21);
    std::vector<int> all(200);
    for (int i = 0; i < 200; i++) all[i] = i;
    expectCopiesChangeNothing(c, all, "every correspondence twice");
    // A few wrong matches copied many times must not look like a model.
    const TwoViewCase hopeless = syntheticScene(SCENE_GENERAL, 0.0, 0.0, 150, 22);
    std::vector<int> many;
    for (int k = 0; k < 40; k++)
        for (int i = 0; i < 4; i++) many.push_back(i);
    expectCopiesChangeNothing(callOf(hopeless), many, "four wrong matches 40 times each");
    // Copies in the middle, not only appended: the same mask for every copy.
    Call d = c;
    d.k1.insert(d.k1.begin() + 10, c.k1.begin(), c.k1.begin() + 5);
    d.k2.insert(d.k2.begin() + 10, c.k2.begin(), c.k2.begin() + 5);
    std::vector<float> r(c.ratios.begin<float>(), c.ratios.end<float>());
    r.insert(r.begin() + 10, r.begin(), r.begin() + 5);
    Mat m;
    BEEMReport report;
    findFundamentalMatBEEM(d.k1, d.k2, r, m, BEEMParams(), report);
    EXPECT_EQ(5, report.duplicates);
    for (int i = 0; i < 5; i++) EXPECT_EQ(m.at<uchar>(i), m.at<uchar>(10 + i)) << i;
    // A match at the same places with another size or angle in either image is not a copy.
    Call e = c;
    for (int field = 0; field < 4; field++) {
        KeyPoint a = c.k1[field], b = c.k2[field];
        (field == 0 ? a.angle : field == 1 ? b.angle : field == 2 ? a.size : b.size) += 1.0f;
        e.k1.push_back(a);
        e.k2.push_back(b);
    }
    std::vector<float> re(c.ratios.begin<float>(), c.ratios.end<float>());
    for (int field = 0; field < 4; field++) re.push_back(re[field]);
    findFundamentalMatBEEM(e.k1, e.k2, re, m, BEEMParams(), report);
    EXPECT_EQ(0, report.duplicates);
    // It is a match at the same two locations (BEEMParams::countLocationsOnce): counted once, with
    // its location's value in the mask.
    EXPECT_EQ(4, report.sameLocation);
    BEEMReport base;
    findFundamentalMatBEEM(c.k1, c.k2, c.ratios, noArray(), BEEMParams(), base);
    EXPECT_EQ(base.usedCorrespondences, report.usedCorrespondences);
    for (int field = 0; field < 4; field++) EXPECT_EQ(m.at<uchar>(field), m.at<uchar>(200 + field)) << field;
    BEEMParams every;
    every.countLocationsOnce = false;
    findFundamentalMatBEEM(e.k1, e.k2, re, m, every, report);
    EXPECT_EQ(0, report.sameLocation);
    int passing = 0;  // of the four, those that the ratio test keeps
    for (int field = 0; field < 4; field++) passing += re[field] <= every.ratioThreshold;
    EXPECT_EQ(base.usedCorrespondences + passing, report.usedCorrespondences);
}

}  // namespace
}  // namespace opencv_test

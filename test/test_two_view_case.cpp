// This file is part of the beem module. See README.md at the top of the repository.
#include <cstdio>

#include "test_precomp.hpp"

namespace opencv_test {
namespace {

// Every KeyPoint field differs between keypoints so that a swapped or dropped field shows.
TwoViewCase makeSmallCase(bool optionalNodes) {
    TwoViewCase c;
    for (int i = 0; i < 5; i++) {
        c.keypoints1.push_back(KeyPoint(Point2f(10.25f + i, 20.125f * (i + 1)), 3.3f + i, 17.5f * i,
                                        0.01f * (i + 1), i - 2, 100 + i));
        c.keypoints2.push_back(
            KeyPoint(Point2f(300.5f - i, 1e-3f + i), 1.0f / 3 + i, 359.9f - i, 0.5f, i, -1));
        c.ratios.push_back(0.1f * i + 1.0f / 7);
    }
    if (optionalNodes) {
        c.labels = {0, 1, 2, 1, 0};
        c.F = (Mat_<double>(3, 3) << 1e-7, -2e-5, 0.01, 3e-5, 1.0 / 3, -0.2, -0.01, 0.3, 0.9);
        c.image1Size = Size(640, 480);
        c.image2Size = Size(800, 600);
        c.image1 = "left image.png";
        c.image2 = "right.jpg";
        c.description = "hand-made: five correspondences";
    }
    return c;
}

void expectKeypointsEqual(const std::vector<KeyPoint>& expected, const std::vector<KeyPoint>& actual) {
    ASSERT_EQ(expected.size(), actual.size());
    for (size_t i = 0; i < expected.size(); i++) {
        EXPECT_EQ(expected[i].pt, actual[i].pt) << i;
        EXPECT_EQ(expected[i].size, actual[i].size) << i;
        EXPECT_EQ(expected[i].angle, actual[i].angle) << i;
        EXPECT_EQ(expected[i].response, actual[i].response) << i;
        EXPECT_EQ(expected[i].octave, actual[i].octave) << i;
        EXPECT_EQ(expected[i].class_id, actual[i].class_id) << i;
    }
}

void expectCasesEqual(const TwoViewCase& expected, const TwoViewCase& actual) {
    expectKeypointsEqual(expected.keypoints1, actual.keypoints1);
    expectKeypointsEqual(expected.keypoints2, actual.keypoints2);
    EXPECT_EQ(expected.ratios, actual.ratios);
    EXPECT_EQ(expected.labels, actual.labels);
    ASSERT_EQ(expected.F.empty(), actual.F.empty());
    if (!expected.F.empty()) {
        EXPECT_EQ(CV_64FC1, actual.F.type());
        EXPECT_EQ(0, cvtest::norm(expected.F, actual.F, NORM_INF));
    }
    EXPECT_EQ(expected.image1Size, actual.image1Size);
    EXPECT_EQ(expected.image2Size, actual.image2Size);
    EXPECT_EQ(expected.image1, actual.image1);
    EXPECT_EQ(expected.image2, actual.image2);
    EXPECT_EQ(expected.description, actual.description);
}

// A temporary file removed when the test ends, passed or not.
struct TempFile {
    explicit TempFile(const char* suffix) : path(cv::tempfile(suffix)) {}
    ~TempFile() { std::remove(path.c_str()); }
    String path;
};

typedef testing::TestWithParam<std::tuple<std::string, bool>> BEEM_TwoViewCase_RoundTrip;

TEST_P(BEEM_TwoViewCase_RoundTrip, preservesEveryNode) {
    const std::string suffix = std::get<0>(GetParam());
    const bool optionalNodes = std::get<1>(GetParam());
    TempFile file(suffix.c_str());
    const TwoViewCase c = makeSmallCase(optionalNodes);
    writeCase(file.path, c);
    expectCasesEqual(c, readCase(file.path));
}

INSTANTIATE_TEST_CASE_P(/**/, BEEM_TwoViewCase_RoundTrip,
                        testing::Combine(testing::Values(".yml", ".json", ".yml.gz"), testing::Bool()));

TEST(BEEM_TwoViewCase, roundTripOfAnEmptyCase) {
    TempFile file(".yml");
    writeCase(file.path, TwoViewCase());
    expectCasesEqual(TwoViewCase(), readCase(file.path));
}

TEST(BEEM_TwoViewCase, readsWhatOtherWritersProduce) {
    // As a script might write it: integer ratios, a CV_32F F, keypoints as one flat sequence.
    TempFile file(".json");
    {
        FileStorage fs(file.path, FileStorage::WRITE);
        write(fs, "keypoints1", std::vector<KeyPoint>{KeyPoint(1, 2, 3, 4), KeyPoint(5, 6, 7, 8)});
        fs << "keypoints2"
           << "[" << 1 << 2 << 3 << 4 << 0 << 0 << -1 << 5 << 6 << 7 << 8 << 0.5 << 1 << 9 << "]";
        fs << "ratios"
           << "[" << 0 << 0.5 << "]";
        fs << "labels"
           << "[" << 1 << 2 << "]";
        fs << "F" << Mat(Matx33f::eye());
        fs << "image1_size"
           << "[" << 320 << 240 << "]";
    }
    const TwoViewCase c = readCase(file.path);
    ASSERT_EQ(2u, c.keypoints1.size());
    ASSERT_EQ(2u, c.keypoints2.size());
    EXPECT_EQ(Point2f(5, 6), c.keypoints2[1].pt);
    EXPECT_EQ(8.f, c.keypoints2[1].angle);
    EXPECT_EQ(0.5f, c.keypoints2[1].response);
    EXPECT_EQ(9, c.keypoints2[1].class_id);
    EXPECT_EQ(std::vector<float>({0.f, 0.5f}), c.ratios);
    EXPECT_EQ(CV_64FC1, c.F.type());
    EXPECT_EQ(1.0, c.F.at<double>(2, 2));
    EXPECT_EQ(Size(320, 240), c.image1Size);
    EXPECT_EQ(Size(), c.image2Size);
    EXPECT_TRUE(c.description.empty());
}

// Writes the small case with one node replaced (or dropped, when value is empty) by hand.
void writeEdited(const String& path, const std::string& node,
                 const std::function<void(FileStorage&)>& value) {
    const TwoViewCase c = makeSmallCase(true);
    FileStorage fs(path, FileStorage::WRITE);
    auto put = [&](const std::string& name, const std::function<void(FileStorage&)>& original) {
        if (name != node)
            original(fs);
        else if (value)
            value(fs);
    };
    put("keypoints1", [&](FileStorage& f) { write(f, "keypoints1", c.keypoints1); });
    put("keypoints2", [&](FileStorage& f) { write(f, "keypoints2", c.keypoints2); });
    put("ratios", [&](FileStorage& f) { f << "ratios" << c.ratios; });
    put("labels", [&](FileStorage& f) { f << "labels" << c.labels; });
    put("F", [&](FileStorage& f) { f << "F" << c.F; });
    put("image1_size", [&](FileStorage& f) {
        f << "image1_size"
          << "[" << 640 << 480 << "]";
    });
}

void expectReadError(const std::string& node, const std::function<void(FileStorage&)>& value) {
    TempFile file(".yml");
    writeEdited(file.path, node, value);
    try {
        readCase(file.path);
        ADD_FAILURE() << "no exception for node " << node;
    } catch (const cv::Exception& e) {
        // The message must say which node is wrong.
        EXPECT_NE(std::string::npos, e.err.find(node)) << e.err;
        EXPECT_NE(std::string::npos, e.err.find(file.path)) << e.err;
    }
}

TEST(BEEM_TwoViewCase, readErrorsNameTheNode) {
    // The unedited file reads.
    {
        TempFile file(".yml");
        writeEdited(file.path, "", nullptr);
        EXPECT_NO_THROW(readCase(file.path));
    }
    expectReadError("keypoints1", nullptr);
    expectReadError("keypoints2", nullptr);
    expectReadError("ratios", nullptr);
    expectReadError("keypoints2", [](FileStorage& f) { write(f, "keypoints2", std::vector<KeyPoint>(4)); });
    expectReadError("ratios", [](FileStorage& f) { f << "ratios" << std::vector<float>(6, 0.5f); });
    expectReadError("ratios", [](FileStorage& f) {
        f << "ratios" << std::vector<float>{0.1f, 0.2f, 1.5f, 0, 0};
    });
    expectReadError("ratios", [](FileStorage& f) {
        f << "ratios"
          << "not a sequence";
    });
    expectReadError("labels", [](FileStorage& f) { f << "labels" << std::vector<int>{0, 1, 3, 1, 0}; });
    expectReadError("labels", [](FileStorage& f) { f << "labels" << std::vector<int>{0, 1, -1, 1, 0}; });
    expectReadError("labels", [](FileStorage& f) { f << "labels" << std::vector<int>{0, 1}; });
    expectReadError("labels", [](FileStorage& f) { f << "labels" << std::vector<float>{0, 1, 2, 1.5f, 0}; });
    expectReadError("F", [](FileStorage& f) { f << "F" << Mat::eye(2, 3, CV_64F); });
    expectReadError("F", [](FileStorage& f) { f << "F" << Mat::eye(4, 4, CV_32F); });
    expectReadError("image1_size", [](FileStorage& f) {
        f << "image1_size"
          << "[" << 640 << "]";
    });
}

TEST(BEEM_TwoViewCase, readErrorsForMissingOrBrokenFiles) {
    TempFile missing(".yml");  // never written
    EXPECT_THROW(readCase(missing.path), cv::Exception);
    try {
        readCase(missing.path);
    } catch (const cv::Exception& e) {
        EXPECT_NE(std::string::npos, e.err.find(missing.path)) << e.err;
    }

    TempFile broken(".json");
    FILE* f = fopen(broken.path.c_str(), "w");
    ASSERT_TRUE(f != NULL);
    fputs("{ \"keypoints1\": [ [1, 2", f);
    fclose(f);
    EXPECT_THROW(readCase(broken.path), cv::Exception);
}

TEST(BEEM_TwoViewCase, writeRejectsInconsistentCases) {
    TempFile file(".yml");
    TwoViewCase c = makeSmallCase(true);
    c.ratios.pop_back();
    EXPECT_THROW(writeCase(file.path, c), cv::Exception);
    c = makeSmallCase(true);
    c.labels.push_back(1);
    EXPECT_THROW(writeCase(file.path, c), cv::Exception);
    c = makeSmallCase(true);
    c.F = Mat::eye(3, 4, CV_64F);
    EXPECT_THROW(writeCase(file.path, c), cv::Exception);
    c = makeSmallCase(true);
    c.labels[1] = 3;
    EXPECT_THROW(writeCase(file.path, c), cv::Exception);
    c = makeSmallCase(true);
    c.ratios[1] = -0.5f;
    EXPECT_THROW(writeCase(file.path, c), cv::Exception);
}

// 4 inliers outside the degenerate configuration (label 1), 4 inside (label 2), 2 outliers.
TwoViewCase makeLabelledCase() {
    TwoViewCase c;
    c.labels = {1, 2, 0, 1, 2, 2, 1, 0, 2, 1};
    const size_t n = c.labels.size();
    c.keypoints1.resize(n);
    c.keypoints2.resize(n);
    c.ratios.assign(n, 0.5f);
    return c;
}

// Mask accepting the first `outside` label-1 inliers, the first `inside` label-2 ones, and every outlier.
std::vector<uchar> acceptFirst(const TwoViewCase& c, int outside, int inside) {
    std::vector<uchar> mask(c.labels.size(), 0);
    for (size_t i = 0; i < c.labels.size(); i++) {
        if (c.labels[i] == LABEL_OUTLIER) mask[i] = 1;
        if (c.labels[i] == LABEL_INLIER && outside-- > 0) mask[i] = 1;
        if (c.labels[i] == LABEL_DEGENERATE_INLIER && inside-- > 0) mask[i] = 255;
    }
    return mask;
}

TEST(BEEM_TwoViewCase, isSuccessBoundaries) {
    const TwoViewCase c = makeLabelledCase();
    // 8 labelled inliers: 75% is 6; 4 label-1 inliers: 50% is 2.
    EXPECT_TRUE(isSuccess(c, acceptFirst(c, 4, 4)));
    EXPECT_TRUE(isSuccess(c, acceptFirst(c, 2, 4)));  // exactly 6 of 8 and 2 of 4
    EXPECT_TRUE(isSuccess(c, acceptFirst(c, 3, 3)));
    EXPECT_FALSE(isSuccess(c, acceptFirst(c, 1, 4)));  // 5 of 8
    EXPECT_FALSE(isSuccess(c, acceptFirst(c, 2, 3)));  // 5 of 8
    EXPECT_FALSE(isSuccess(c, acceptFirst(c, 1, 5)));  // only 4 label-2 exist: 5 of 8, 1 of 4
    EXPECT_FALSE(isSuccess(c, acceptFirst(c, 0, 0)));

    // 2 label-1 and 8 label-2 inliers: 75% of 10 is 7.5, so 8 are needed, and 1 label-1 inlier.
    TwoViewCase d = c;
    d.labels = {1, 2, 2, 2, 2, 1, 2, 2, 2, 2};
    EXPECT_TRUE(isSuccess(d, acceptFirst(d, 1, 7)));  // the fewest that pass
    EXPECT_TRUE(isSuccess(d, acceptFirst(d, 2, 6)));
    EXPECT_FALSE(isSuccess(d, acceptFirst(d, 0, 8)));  // enough inliers, but no label-1 one
    EXPECT_FALSE(isSuccess(d, acceptFirst(d, 1, 6)));  // half the label-1 ones, but 7 of 10
}

TEST(BEEM_TwoViewCase, isSuccessWithoutLabelOneInliers) {
    TwoViewCase c = makeLabelledCase();
    c.labels = {2, 2, 0, 2, 0, 0, 2, 0, 0, 0};
    EXPECT_TRUE(isSuccess(c, acceptFirst(c, 0, 3)));   // 3 of 4: the label-1 condition holds trivially
    EXPECT_FALSE(isSuccess(c, acceptFirst(c, 0, 2)));  // 2 of 4

    // Outliers in the mask neither help nor hurt.
    std::vector<int> mask(c.labels.size(), 0);
    for (size_t i = 0; i < c.labels.size(); i++) mask[i] = c.labels[i] == LABEL_OUTLIER ? 1 : 0;
    EXPECT_FALSE(isSuccess(c, mask));
}

TEST(BEEM_TwoViewCase, isSuccessRejectsBadInput) {
    TwoViewCase c = makeLabelledCase();
    EXPECT_THROW(isSuccess(c, std::vector<uchar>(c.labels.size() - 1, 1)), cv::Exception);
    EXPECT_THROW(isSuccess(c, std::vector<uchar>(c.labels.size() + 1, 1)), cv::Exception);
    c.labels.clear();
    EXPECT_THROW(isSuccess(c, std::vector<uchar>(c.ratios.size(), 1)), cv::Exception);
}

}  // namespace
}  // namespace opencv_test

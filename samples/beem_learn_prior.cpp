// This file is part of the beem module. See README.md at the top of the repository.
//
// Learns the samples behind BEEM's priors from real images, and writes them as a FileStorage file
// and (with --inc) as the C++ include that the library ships as its default:
//   - S_in / S_out, distance ratios of correct and wrong SIFT matches, from image pairs whose
//     mapping is known exactly: graf1 -> graf3 with its homography, and each image against a
//     copy of itself warped by a random homography (perspective, rotation, scale, mild noise);
//   - P_om samples, the chance support of 2-SIFT-NSC models fitted to two wrong matches, on
//     pairs of unrelated images (every match is wrong).
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <opencv2/beem.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "beem_eval/real_scenes.hpp"

using namespace cv;

namespace {

struct Features {
    std::vector<KeyPoint> keypoints;
    Mat descriptors;
};

Features detect(const Mat& image) {
    Features f;
    SIFT::create()->detectAndCompute(image, noArray(), f.keypoints, f.descriptors);
    return f;
}

Mat load(const std::string& dir, const std::string& name) {
    Mat m = imread(dir + "/" + name, IMREAD_GRAYSCALE);
    if (m.empty()) CV_Error_(Error::StsError, ("cannot read %s/%s", dir.c_str(), name.c_str()));
    return m;
}

// Labels the matches of a pair related by homography H: inlier within 2 px, outlier beyond 10 px;
// the ambiguous ones in between are left out of both samples.
void collectRatios(const beem::TwoViewCase& c, const Matx33d& H, Size size2, std::vector<float>& in,
                   std::vector<float>& out) {
    for (size_t i = 0; i < c.ratios.size(); i++) {
        const Point2f p = c.keypoints1[i].pt;
        const Vec3d q = H * Vec3d(p.x, p.y, 1);
        const Point2d x(q[0] / q[2], q[1] / q[2]);
        if (x.x < 0 || x.y < 0 || x.x >= size2.width || x.y >= size2.height)
            continue;  // no true match exists
        const double e = norm(x - Point2d(c.keypoints2[i].pt));
        if (e < 2)
            in.push_back(c.ratios[i]);
        else if (e > 10)
            out.push_back(c.ratios[i]);
    }
}

Matx33d randomHomography(RNG& rng, Size size) {
    const double angle = rng.uniform(-30.0, 30.0) * CV_PI / 180, scale = std::exp(rng.uniform(-0.25, 0.25));
    const double cx = size.width / 2.0, cy = size.height / 2.0;
    const Matx33d T(1, 0, -cx, 0, 1, -cy, 0, 0, 1), Ti(1, 0, cx, 0, 1, cy, 0, 0, 1);
    const Matx33d S(scale * std::cos(angle), -scale * std::sin(angle), 0, scale * std::sin(angle),
                    scale * std::cos(angle), 0, rng.uniform(-4e-4, 4e-4), rng.uniform(-4e-4, 4e-4), 1);
    const Matx33d shift(1, 0, rng.uniform(-30.0, 30.0), 0, 1, rng.uniform(-30.0, 30.0), 0, 0, 1);
    return shift * Ti * S * T;
}

// Chance support of 2-SIFT-NSC models on wrong matches, beyond the sample's own two.
void collectOutlierSupport(const beem::TwoViewCase& c, double threshold, double offset, int models, RNG& rng,
                           std::vector<float>& fractions) {
    const int n = (int)c.ratios.size();
    if (n < 20) return;
    std::vector<Point2d> p1(8), p2(8);
    for (int m = 0; m < models; m++) {
        const int a = rng.uniform(0, n);
        int b = rng.uniform(0, n - 1);
        if (b >= a) b++;
        Point2d q1[4], q2[4];
        for (int s = 0; s < 2; s++) {
            const int i = s ? b : a;
            beem::twoSiftPoints(c.keypoints1[i], offset, q1);
            beem::twoSiftPoints(c.keypoints2[i], offset, q2);
            for (int k = 0; k < 4; k++) {
                p1[4 * s + k] = q1[k];
                p2[4 * s + k] = q2[k];
            }
        }
        Matx33d F;
        if (!beem::fundamentalFromEightPoints(p1, p2, false, F)) continue;
        int support = 0;
        for (int i = 0; i < n; i++)
            if (i != a && i != b &&
                beem::isSiftConsistent(F, c.keypoints1[i], c.keypoints2[i], threshold, offset))
                support++;
        fractions.push_back((float)support / (float)(n - 2));
    }
}

std::vector<float> subsample(std::vector<float> v, size_t maxCount, RNG& rng) {
    for (size_t i = 0; i < v.size() && i < maxCount; i++)
        std::swap(v[i], v[i + rng.uniform(0, (int)(v.size() - i))]);
    if (v.size() > maxCount) v.resize(maxCount);
    for (float& x : v) x = std::round(x * 10000.f) / 10000.f;
    std::sort(v.begin(), v.end());
    return v;
}

void writeArray(std::ofstream& f, const char* name, const std::vector<float>& v) {
    f << "const float " << name << "[] = {" << std::fixed << std::setprecision(4);
    for (size_t i = 0; i < v.size(); i++) f << (i % 12 ? " " : "\n    ") << v[i] << "f,";
    f << "\n};\n";
}

}  // namespace

int main(int argc, char** argv) {
    const String keys =
        "{help h | | print this help}"
        "{data | | folder with the opencv-doc sample images (default: $BEEM_DATA_DIR or ~/.cache/beem/data)}"
        "{out | beem_prior.yml | FileStorage file to write}"
        "{inc | | also write the library's default_prior_data.inc here}"
        "{threshold | 1.5 | threshold (px) at which P_om is learned}"
        "{warps | 4 | random homography warps per image}"
        "{seed | 1 | random seed}";
    CommandLineParser parser(argc, argv, keys);
    parser.about("Learns the ratio densities and P_om samples of BEEM's priors from real images.");
    if (parser.has("help")) {
        parser.printMessage();
        return 0;
    }
    std::string dir = parser.get<std::string>("data");
    if (dir.empty()) dir = beem::sampleDataDir();
    const double threshold = parser.get<double>("threshold");
    const double offset = BEEMParams().pointOffset;
    RNG rng((uint64)parser.get<int>("seed"));

    std::vector<float> in, out, pom;
    {
        const Mat g1 = load(dir, "graf1.png"), g3 = load(dir, "graf3.png");
        FileStorage fs(dir + "/H1to3p.xml", FileStorage::READ);
        Mat H;
        fs.getFirstTopLevelNode() >> H;
        const Features f1 = detect(g1), f3 = detect(g3);
        collectRatios(beem::matchDescriptors(f1.keypoints, f1.descriptors, f3.keypoints, f3.descriptors),
                      Matx33d(H), g3.size(), in, out);
        std::printf("graf1-graf3: %zu inlier, %zu outlier ratios\n", in.size(), out.size());
    }
    const char* images[] = {"aloeL.jpg",        "left01.jpg", "right07.jpg",
                            "box_in_scene.png", "graf1.png",  "box.png"};
    for (const char* name : images) {
        const Mat img = load(dir, name);
        const Features f1 = detect(img);
        for (int w = 0; w < parser.get<int>("warps"); w++) {
            const Matx33d H = randomHomography(rng, img.size());
            Mat warped, noise(img.size(), CV_16S);
            warpPerspective(img, warped, Mat(H), img.size(), INTER_LINEAR, BORDER_REFLECT);
            randn(noise, 0, 2);
            warped.convertTo(warped, CV_16S);
            Mat(warped + noise).convertTo(warped, CV_8U);
            const Features f2 = detect(warped);
            collectRatios(beem::matchDescriptors(f1.keypoints, f1.descriptors, f2.keypoints, f2.descriptors),
                          H, img.size(), in, out);
        }
        std::printf("after %s: %zu inlier, %zu outlier ratios\n", name, in.size(), out.size());
    }
    const char* unrelated[][2] = {{"box.png", "aloeL.jpg"},     {"graf1.png", "left01.jpg"},
                                  {"aloeR.jpg", "right03.jpg"}, {"box_in_scene.png", "graf3.png"},
                                  {"left05.jpg", "aloeL.jpg"},  {"box.png", "graf1.png"}};
    for (auto& pair : unrelated) {
        const Features f1 = detect(load(dir, pair[0])), f2 = detect(load(dir, pair[1]));
        const beem::TwoViewCase c =
            beem::matchDescriptors(f1.keypoints, f1.descriptors, f2.keypoints, f2.descriptors);
        collectOutlierSupport(c, threshold, offset, 2000, rng, pom);
        std::printf("%s vs %s: %zu matches, %zu outlier models so far\n", pair[0], pair[1], c.ratios.size(),
                    pom.size());
    }
    in = subsample(in, 3000, rng);
    out = subsample(out, 6000, rng);
    std::vector<float> pomSample = pom;
    std::sort(pomSample.begin(), pomSample.end());
    std::printf("P_om: %zu models, median %.5f, 99%% %.5f, max %.5f\n", pomSample.size(),
                pomSample[pomSample.size() / 2], pomSample[(size_t)(0.99 * (pomSample.size() - 1))],
                pomSample.back());
    pomSample = subsample(pomSample, 6000, rng);

    beem::RatioPrior prior(in, out);
    beem::OutlierSupportDistribution support(pomSample);
    {
        FileStorage fs(parser.get<std::string>("out"), FileStorage::WRITE);
        prior.write(fs);
        support.write(fs);
    }
    if (parser.has("inc")) {
        std::ofstream f(parser.get<std::string>("inc"));
        f << "// Generated by samples/beem_learn_prior (threshold " << threshold
          << " px for P_om) from the images of Debian's opencv-doc\n"
             "// package: graf1/graf3 with H1to3p, random homography warps of aloeL, left01, right07,\n"
             "// box_in_scene, graf1 and box, and six unrelated pairs. Do not edit; run the tool again.\n";
        writeArray(f, "kDefaultInlierRatios", prior.inlierSamples());
        writeArray(f, "kDefaultOutlierRatios", prior.outlierSamples());
        writeArray(f, "kDefaultOutlierSupportFractions", support.samples());
    }
    std::printf("wrote %s: %zu inlier, %zu outlier ratios, %zu outlier-model supports\n",
                parser.get<std::string>("out").c_str(), in.size(), out.size(), pomSample.size());
    return 0;
}

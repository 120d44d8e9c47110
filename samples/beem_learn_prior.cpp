// This file is part of the beem module. See README.md at the top of the repository.
//
// Learns the samples behind BEEM's priors from real images, and writes them as a FileStorage file
// and (with --inc) as the C++ include that the library ships as its default, for the features of
// --detector (SIFT, ORB or AKAZE: beem::createPriorFeatures, matched by beem_eval's matchFeatures):
//   - S_in / S_out, distance ratios of correct and wrong SIFT matches, from each training image
//     (beem::priorTrainingWarpImages()) against a copy of itself warped by a random homography
//     (perspective, rotation, scale) and, on half of the warps, degraded as issue #14's test copies
//     are (rescale, blur, noise, JPEG);
//   - P_om samples, the chance support of 2-SIFT-NSC models fitted to two wrong matches, on
//     unrelated pairs of training images (beem::priorTrainingUnrelatedPairs()).
// No image of the tests is read (beem::accuracyTestImages(); modules/beem/doc/priors.md lists both).
// --evaluate prints the error of the inlier-rate fit on the training warps, each warp's image left
// out of the prior it is fitted with: what the fit's constants were chosen on.
//
// Calibration on your own data (modules/beem/doc/priors.md, "Calibrating for a new detector"):
// --cases= takes labelled case files (modules/beem/doc/case-files.md; a case with an F but no labels is
// labelled by it) and --pairs= a list of image pairs with a known F or homography; their inliers
// and outliers give S_in / S_out, and the wrong matches (of unrelated pairs, or else the outliers
// of the labelled ones) P_om. --plot= writes the densities, P_in(r) for several alpha, P_om and P_q
// as PNG plots like the paper's Figures 3 and 8, of a learned prior or (--plot-prior=) of a saved
// or shipped one.
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <opencv2/beem.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "beem_eval/real_scenes.hpp"
#include "benchmark_plot.hpp"

using namespace cv;

namespace {

struct Features {
    std::vector<KeyPoint> keypoints;
    Mat descriptors;
};

Features detect(int detector, const Mat& image) {
    Features f;
    beem::createPriorFeatures(detector)->detectAndCompute(image, noArray(), f.keypoints, f.descriptors);
    return f;
}

Mat load(const std::string& dir, const std::string& name) {
    Mat m = imread(dir + "/" + name, IMREAD_GRAYSCALE);
    if (m.empty()) CV_Error_(Error::StsError, ("cannot read %s/%s", dir.c_str(), name.c_str()));
    return m;
}

// A warp of a training image: its ratios and labels (1 inlier within 2 px of the homography's
// point, 0 outlier beyond 10 px or without a true match, -1 ambiguous in between).
struct LabelledWarp {
    int image = 0;
    bool degraded = false;
    int kind = 0;  // 0 sharp, 1 degraded, 2 tilted, 3 tilted and degraded
    std::vector<float> ratios;
    std::vector<int> labels;
};

LabelledWarp labelWarp(const beem::TwoViewCase& inOriginalFrame, const Matx33d& H, Size size2) {
    beem::TwoViewCase c = inOriginalFrame;
    std::vector<uchar> ambiguous;
    beem::labelByHomography(c, H, size2, 2, 10, &ambiguous);
    LabelledWarp w;
    w.ratios = c.ratios;
    w.labels.resize(c.ratios.size());
    for (size_t i = 0; i < c.ratios.size(); i++)
        w.labels[i] = ambiguous[i] ? -1 : c.labels[i] == beem::LABEL_INLIER ? 1 : 0;
    return w;
}

// A random homography about the image centre: rotation (uniform in +-@p maxRotation degrees, 30 by
// default), scale (e^u, u uniform in +-@p maxLogScale, 0.25 by default), perspective and a shift;
// with @p tilted also the foreshortening of a plane seen 37-63 degrees off its normal (an affine tilt
// of 0.45-0.8 in a random direction), the viewpoint change of a real pair. The angle and the scale
// are drawn for every range, 0 too, so that the other draws of @p rng stay those of the default.
Matx33d randomHomography(RNG& rng, Size size, bool tilted, double maxRotation, double maxLogScale) {
    const double angle = rng.uniform(-maxRotation, maxRotation) * CV_PI / 180,
                 scale = std::exp(rng.uniform(-maxLogScale, maxLogScale));
    const double cx = size.width / 2.0, cy = size.height / 2.0;
    const Matx33d T(1, 0, -cx, 0, 1, -cy, 0, 0, 1), Ti(1, 0, cx, 0, 1, cy, 0, 0, 1);
    const double p = tilted ? 8e-4 : 4e-4;
    const Matx33d S(scale * std::cos(angle), -scale * std::sin(angle), 0, scale * std::sin(angle),
                    scale * std::cos(angle), 0, rng.uniform(-p, p), rng.uniform(-p, p), 1);
    Matx33d tilt = Matx33d::eye();
    if (tilted) {
        const double phi = rng.uniform(0.0, CV_PI), t = rng.uniform(0.45, 0.8);
        const Matx33d R(std::cos(phi), -std::sin(phi), 0, std::sin(phi), std::cos(phi), 0, 0, 0, 1);
        tilt = R * Matx33d(t, 0, 0, 0, 1, 0, 0, 0, 1) * R.t();
    }
    const Matx33d shift(1, 0, rng.uniform(-30.0, 30.0), 0, 1, rng.uniform(-30.0, 30.0), 0, 0, 1);
    return shift * Ti * S * tilt * T;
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

// Maximum likelihood of the mixture alpha f_in(r / s) / s + (1 - alpha) f_out(r) over r <= t, the
// outlier density fixed and the inlier density stretched by s (log-spaced over [sMin, sMax]): EM on
// alpha at each s, the best likelihood kept.
beem::InlierRateFit emFit(const beem::RatioPrior& prior, const std::vector<float>& ratios, double t,
                          double sMin, double sMax, int steps) {
    std::vector<float> used;
    for (float r : ratios)
        if (r <= t) used.push_back(r);
    beem::InlierRateFit best;
    if (used.empty()) return best;
    const double outMass = std::max(1e-12, prior.outlierCdf(t));
    std::vector<double> fo(used.size()), fi(used.size());
    for (size_t i = 0; i < used.size(); i++) fo[i] = prior.outlierDensity(used[i]) / outMass;
    double bestLl = -HUGE_VAL;
    for (int k = 0; k < steps; k++) {
        const double s =
            steps > 1 ? std::exp(std::log(sMin) + k * (std::log(sMax) - std::log(sMin)) / (steps - 1)) : sMin;
        const double inMass = prior.inlierCdf(t, s);
        if (!(inMass > 0)) continue;
        for (size_t i = 0; i < used.size(); i++) fi[i] = prior.inlierDensity(used[i], s) / inMass;
        double a = 0.5;
        for (int it = 0; it < 500; it++) {
            double sum = 0;
            for (size_t i = 0; i < used.size(); i++) sum += a * fi[i] / (a * fi[i] + (1 - a) * fo[i]);
            const double next = sum / used.size();
            const bool done = std::abs(next - a) < 1e-7;
            a = next;
            if (done) break;
        }
        double ll = 0;
        for (size_t i = 0; i < used.size(); i++) ll += std::log(a * fi[i] + (1 - a) * fo[i]);
        if (ll > bestLl) {
            bestLl = ll;
            best.alpha = a;
            best.scale = s;
            best.residual = -ll / used.size();
        }
    }
    return best;
}

// EM on the weights of a mixture of the inlier density stretched by K scales over [0.7, sMax] and
// the fixed outlier density; alpha is the inlier components' total weight. Binned ratios.
double mixFit(const beem::RatioPrior& prior, const std::vector<float>& ratios, double t, double sMax, int K,
              const std::vector<const beem::RatioPrior*>& bank = {}) {
    if (!bank.empty()) K = (int)bank.size() * std::max(1, K);
    const int bins = 160;
    std::vector<double> count(bins, 0);
    double n = 0;
    for (float r : ratios)
        if (r <= t) {
            count[std::min(bins - 1, (int)(r / t * bins))] += 1;
            n += 1;
        }
    if (n == 0) return 0;
    std::vector<std::vector<double>> f(K + 1, std::vector<double>(bins));
    for (int k = 0; k <= K; k++)
        for (int b = 0; b < bins; b++) {
            const double r = (b + 0.5) * t / bins;
            if (k == K) {
                f[k][b] = prior.outlierDensity(r) / std::max(1e-12, prior.outlierCdf(t));
            } else {
                if (!bank.empty()) {
                    const int per = K / (int)bank.size(), j = k % per;
                    const double sc =
                        per > 1 ? std::exp(std::log(1 / sMax) + j * 2 * std::log(sMax) / (per - 1)) : 1;
                    const beem::RatioPrior& p = *bank[k / per];
                    f[k][b] = p.inlierDensity(r, sc) / std::max(1e-12, p.inlierCdf(t, sc));
                    continue;
                }
                const double sc =
                    K > 1 ? std::exp(std::log(0.7) + k * (std::log(sMax) - std::log(0.7)) / (K - 1)) : 1;
                f[k][b] = prior.inlierDensity(r, sc) / std::max(1e-12, prior.inlierCdf(t, sc));
            }
        }
    std::vector<double> w(K + 1, 1.0 / (K + 1)), next(K + 1);
    for (int it = 0; it < 500; it++) {
        std::fill(next.begin(), next.end(), 0.0);
        for (int b = 0; b < bins; b++) {
            if (count[b] == 0) continue;
            double mix = 0;
            for (int k = 0; k <= K; k++) mix += w[k] * f[k][b];
            for (int k = 0; k <= K; k++) next[k] += count[b] * w[k] * f[k][b] / mix;
        }
        for (int k = 0; k <= K; k++) w[k] = next[k] / n;
    }
    return 1 - w[K];
}

// The inlier rate among the ratios <= threshold, ambiguous matches left out.
double trueInlierRate(const LabelledWarp& w, double threshold) {
    int in = 0, out = 0;
    for (size_t i = 0; i < w.ratios.size(); i++)
        if (w.ratios[i] <= threshold && w.labels[i] >= 0) (w.labels[i] ? in : out)++;
    return in + out ? (double)in / (in + out) : 0;
}

// The stretch range of --stretch, given to the priors that --evaluate fits with ("lib-em").
double evaluatedStretch[2] = {0.7, 2.5};

beem::RatioPrior priorFrom(const std::vector<LabelledWarp>& warps, int leaveOut, RNG& rng,
                           int degraded = -1) {
    std::vector<float> in, out;
    for (const LabelledWarp& w : warps) {
        if (w.image < 0 || w.image == leaveOut || (degraded >= 0 && w.kind != degraded)) continue;
        for (size_t i = 0; i < w.ratios.size(); i++)
            if (w.labels[i] == 1)
                in.push_back(w.ratios[i]);
            else if (w.labels[i] == 0)
                out.push_back(w.ratios[i]);
    }
    beem::RatioPrior prior(subsample(in, 3000, rng), subsample(out, 6000, rng));
    prior.setInlierStretchRange(evaluatedStretch[0], evaluatedStretch[1]);  // what "lib-em" fits with
    return prior;
}

void evaluate(const std::vector<LabelledWarp>& warps, int images,
              const std::vector<beem::TwoViewCase>& unrelated, RNG& rng) {
    {
        // Unrelated pairs: every match is wrong, alpha is 0.
        const beem::RatioPrior prior = priorFrom(warps, -1, rng);
        double worst = 0, sum = 0;
        for (const beem::TwoViewCase& c : unrelated) {
            const double a = prior.fitInlierRateEM(c.ratios, 0.8, 20, true).alpha;
            sum += a;
            worst = std::max(worst, a);
            std::printf("unrelated %s / %s: alpha-hat %.3f (least squares %.3f)\n", c.image1.c_str(),
                        c.image2.c_str(), a, prior.fitInlierRate(c.ratios, 0.8, 20, true).alpha);
        }
        std::printf("unrelated training pairs: mean alpha-hat %.3f, largest %.3f\n", sum / unrelated.size(),
                    worst);
    }
    const double t = 0.8;
    struct Err {
        double sum = 0, worst = 0;
        int n = 0, collapsed = 0;
    };
    std::map<std::string, Err> errors[5];
    for (int leave = 0; leave < images; leave++) {
        const beem::RatioPrior prior = priorFrom(warps, leave, rng);
        const beem::RatioPrior k0 = priorFrom(warps, leave, rng, 0), k1 = priorFrom(warps, leave, rng, 1),
                               k2 = priorFrom(warps, leave, rng, 2), k3 = priorFrom(warps, leave, rng, 3);
        const std::vector<const beem::RatioPrior*> bank = {&k0, &k1, &k2, &k3};
        for (const LabelledWarp& w : warps) {
            if (w.image != leave && w.image != -1 - leave) continue;
            const double truth = trueInlierRate(w, t);
            std::map<std::string, double> est;
            est["ls"] = prior.fitInlierRate(w.ratios, t, 20, false).alpha;
            est["ls+scale"] = prior.fitInlierRate(w.ratios, t, 20, true).alpha;
            est["em"] = emFit(prior, w.ratios, t, 1, 1, 1).alpha;
            est["em+s[.7,1.6]"] = emFit(prior, w.ratios, t, 0.7, 1.6, 31).alpha;
            est["lib-em"] = prior.fitInlierRateEM(w.ratios, t, 20, true).alpha;
            est["em+s[.7,2.5]"] = emFit(prior, w.ratios, t, 0.7, 2.5, 41).alpha;
            est["em+s[.7,3.5]"] = emFit(prior, w.ratios, t, 0.7, 3.5, 51).alpha;
            est["em+s[.5,2.5]"] = emFit(prior, w.ratios, t, 0.5, 2.5, 51).alpha;
            for (double smax : {1.6, 2.5}) est[format("mix%.1f", smax)] = mixFit(prior, w.ratios, t, smax, 9);
            est["bank3x1.25"] = mixFit(prior, w.ratios, t, 1.25, 3, bank);
            std::printf("%d %s truth %.3f", w.image, w.degraded ? "degraded" : "clean", truth);
            for (const auto& e : est) {
                Err& x = errors[w.kind][e.first];
                const double d = std::abs(e.second - truth);
                x.sum += d;
                x.worst = std::max(x.worst, d);
                x.n++;
                x.collapsed += truth >= 0.2 && e.second < 0.05;
                std::printf("  %s %.3f", e.first.c_str(), e.second);
            }
            std::printf("\n");
        }
    }
    const char* kinds[] = {"sharp", "degraded", "tilted", "tilted+degraded", "real pairs"};
    for (int d = 0; d < 5; d++)
        for (const auto& e : errors[d])
            std::printf("%-16s %-14s mean |err| %.3f, worst %.3f, collapsed %d of %d\n", kinds[d],
                        e.first.c_str(), e.second.sum / e.second.n, e.second.worst, e.second.collapsed,
                        e.second.n);
}

// Ticks at 1, 2 or 5 times a power of ten, about five over [0, top].
std::vector<double> ticksTo(double top) {
    const double raw = top / 5, power = std::pow(10.0, std::floor(std::log10(raw)));
    const double step = raw / power < 1.5 ? power : raw / power < 3.5 ? 2 * power : 5 * power;
    std::vector<double> t;
    for (double v = 0; v <= top * (1 + 1e-9); v += step) t.push_back(std::round(v / step) * step);
    return t;
}

benchmark_plot::Series curve(const std::string& name, const Scalar& color,
                             const std::vector<Point2d>& points) {
    benchmark_plot::Series s;
    s.name = name;
    s.color = color;
    s.points = points;
    s.markers = false;
    return s;
}

benchmark_plot::Panel linearPanel(const std::string& title, const std::string& xLabel,
                                  const std::string& yLabel, const std::vector<double>& xTicks, double yMax) {
    benchmark_plot::Panel p;
    p.title = title;
    p.xLabel = xLabel;
    p.yLabel = yLabel;
    p.xTicks = xTicks;
    p.logY = false;
    p.yMin = 0;
    p.yTicks = ticksTo(yMax);
    p.yMax = std::max(yMax, p.yTicks.back());
    return p;
}

// The plots of the paper's Figures 3 and 8 for a prior: <prefix>_ratios.png (the two ratio
// densities; P_in(r) for several alpha, eq. 2) and <prefix>_pom.png (the CDF P_om of the outlier
// models' support fraction; P_q as a function of N_best at |C| = 400 for I = 10, 100, 1000).
void writePlots(const std::string& prefix, const std::string& name, const beem::RatioPrior& prior,
                const beem::OutlierSupportDistribution& pom, double ratioThreshold, double supportLimit) {
    // BGR: the two densities in blue and red, the families of curves in colours of their own.
    const Scalar blue(200, 90, 30), red(40, 40, 210);
    const Scalar colors[] = {Scalar(0, 170, 240), Scalar(60, 160, 60), Scalar(150, 60, 150),
                             Scalar(110, 110, 0), Scalar(20, 20, 20)};
    std::vector<Point2d> fin, fout;
    double top = 0;
    for (int k = 0; k <= 500; k++) {
        const double r = k / 500.0;
        fin.emplace_back(r, prior.inlierDensity(r));
        fout.emplace_back(r, prior.outlierDensity(r));
        top = std::max(top, std::max(fin.back().y, fout.back().y));
    }
    const std::vector<double> unit = {0, 0.2, 0.4, 0.6, 0.8, 1};
    benchmark_plot::Panel densities =
        linearPanel(format("(a) ratio densities (%zu inlier, %zu outlier ratios)",
                           prior.inlierSamples().size(), prior.outlierSamples().size()),
                    "distance ratio r", "density", unit, 1.05 * top);
    densities.series.push_back(curve("f_in(r), inliers", blue, fin));
    densities.series.push_back(curve("f_out(r), outliers", red, fout));
    benchmark_plot::Panel pin = linearPanel(format("(b) P_in(r) for several alpha (r <= %g)", ratioThreshold),
                                            "distance ratio r", "P_in", unit, 1.0);
    const double alphas[] = {0.1, 0.25, 0.5, 0.75, 0.9};
    for (int a = 0; a < 5; a++) {
        std::vector<Point2d> pts;
        for (int k = 0; k <= 400; k++) {
            const double r = ratioThreshold * k / 400.0;
            pts.emplace_back(r, prior.inlierProbability(r, alphas[a], 1, ratioThreshold));
        }
        pin.series.push_back(curve(format("P_in, alpha = %g", alphas[a]), colors[a], pts));
    }
    const std::string a = prefix + "_ratios.png", b = prefix + "_pom.png";
    imwrite(a,
            benchmark_plot::drawPlot({densities, pin}, name + ": distance-ratio prior (paper's Fig. 3)", ""));

    std::vector<Point2d> cdf;
    const double xMax = 0.05;
    for (int k = 0; k <= 500; k++) {
        const double f = xMax * k / 500.0;
        cdf.emplace_back(f, pom.cdf(f, supportLimit));
    }
    benchmark_plot::Panel pomPanel = linearPanel(
        format("(a) P_om, %zu outlier models (limit %g)", pom.samples().size(), supportLimit),
        "support fraction i / N of an outlier model", "P_om", {0, 0.01, 0.02, 0.03, 0.04, 0.05}, 1.0);
    pomPanel.series.push_back(curve("P_om(i / N)", blue, cdf));
    const int n = 400;
    benchmark_plot::Panel pq =
        linearPanel("(b) P_q against N_best, |C| = 400", "N_best", "P_q", {0, 5, 10, 15, 20, 25, 30}, 1.0);
    const int iterations[] = {10, 100, 1000};
    for (int k = 0; k < 3; k++) {
        std::vector<Point2d> pts;
        for (int best = 0; best <= 30; best++)
            pts.emplace_back(best, beem::modelQuality(pom, best, n, iterations[k], supportLimit));
        pq.series.push_back(curve(format("P_q, I = %d", iterations[k]), colors[k + 1], pts));
    }
    imwrite(b,
            benchmark_plot::drawPlot({pomPanel, pq}, name + ": outlier-model support (paper's Fig. 8)", ""));
    std::printf("wrote %s and %s\n", a.c_str(), b.c_str());
}

// A pair of the user's with its labels: 1 inlier, 0 outlier, -1 ambiguous (in neither sample).
struct UserCase {
    std::string name;
    beem::TwoViewCase c;
    std::vector<int> labels;
    bool unrelated = false;  // every match wrong: P_om's pairs
};

// Labels by a known F: inlier below the threshold (Sampson distance), outlier from 8 px, as the real
// training pairs are labelled.
std::vector<int> labelsByF(const beem::TwoViewCase& c, const Matx33d& F, double threshold) {
    std::vector<int> labels(c.ratios.size());
    for (size_t i = 0; i < labels.size(); i++) {
        const double e = beem::sampsonDistance(F, Point2d(c.keypoints1[i].pt), Point2d(c.keypoints2[i].pt));
        labels[i] = e < threshold ? 1 : e < 8 ? -1 : 0;
    }
    return labels;
}

UserCase fromCase(const std::string& name, const beem::TwoViewCase& c, double threshold) {
    UserCase u;
    u.name = name;
    u.c = c;
    if (!c.labels.empty()) {
        u.labels.resize(c.labels.size());
        for (size_t i = 0; i < c.labels.size(); i++) u.labels[i] = c.labels[i] != beem::LABEL_OUTLIER;
        u.unrelated = std::count(u.labels.begin(), u.labels.end(), 1) == 0;
    } else if (!c.F.empty()) {
        u.labels = labelsByF(c, Matx33d(c.F), threshold);
    } else {
        CV_Error_(Error::StsBadArg, ("%s has neither labels nor F: nothing to learn from", name.c_str()));
    }
    return u;
}

std::vector<std::string> splitList(const std::string& list) {
    std::vector<std::string> out;
    std::stringstream ss(list);
    std::string item;
    while (std::getline(ss, item, ','))
        if (!item.empty()) out.push_back(item);
    return out;
}

// Lines "image1 image2 geometry": geometry a FileStorage file with a node F (3x3, x2^T F x1 = 0) or
// H (3x3, x2 ~ H x1, a plane; without either node its first matrix is taken as H), or "-" for two
// unrelated images; paths relative to the list's folder;
// '#' starts a comment.
std::vector<UserCase> readPairList(const std::string& list, int detector, double threshold) {
    std::ifstream in(list);
    if (!in) CV_Error_(Error::StsError, ("cannot read the pair list %s", list.c_str()));
    const size_t slash = list.find_last_of('/');
    const std::string dir = slash == std::string::npos ? "" : list.substr(0, slash + 1);
    const auto resolve = [&](const std::string& f) { return f.empty() || f[0] == '/' ? f : dir + f; };
    std::vector<UserCase> out;
    std::string line;
    while (std::getline(in, line)) {
        line = line.substr(0, line.find('#'));
        std::stringstream ss(line);
        std::string a, b, g;
        if (!(ss >> a)) continue;
        if (!(ss >> b >> g))
            CV_Error_(Error::StsParseError,
                      ("%s: '%s' is not 'image1 image2 geometry'", list.c_str(), line.c_str()));
        beem::TwoViewCase c = beem::matchImageFiles(resolve(a), resolve(b), 1, 1, detector);
        UserCase u;
        u.name = a + " / " + b;
        if (g == "-") {
            u.unrelated = true;
            u.labels.assign(c.ratios.size(), 0);
        } else {
            FileStorage fs(resolve(g), FileStorage::READ);
            if (!fs.isOpened()) CV_Error_(Error::StsError, ("cannot read %s", resolve(g).c_str()));
            Mat F, H;
            fs["F"] >> F;
            fs["H"] >> H;
            // Neither node: the file's first matrix is a homography, as opencv-doc's H1to3p.xml.
            if (F.empty() && H.empty()) fs.getFirstTopLevelNode() >> H;
            if ((!F.empty() && F.size() != Size(3, 3)) || (F.empty() && !H.empty() && H.size() != Size(3, 3)))
                CV_Error_(Error::StsParseError, ("%s: F or H must be 3x3", resolve(g).c_str()));
            if (!F.empty()) {
                F.convertTo(F, CV_64F);
                u.labels = labelsByF(c, Matx33d(F), threshold);
            } else if (!H.empty()) {
                H.convertTo(H, CV_64F);
                std::vector<uchar> ambiguous;
                beem::labelByHomography(c, Matx33d(H), c.image2Size, 2, 10, &ambiguous);
                u.labels.resize(c.ratios.size());
                for (size_t i = 0; i < c.ratios.size(); i++)
                    u.labels[i] = ambiguous[i] ? -1 : c.labels[i] == beem::LABEL_INLIER ? 1 : 0;
            } else {
                CV_Error_(Error::StsParseError, ("%s has no node F or H", resolve(g).c_str()));
            }
        }
        u.c = c;
        out.push_back(u);
    }
    return out;
}

// The inlier rate among the ratios <= threshold, ambiguous matches left out.
double inlierRateOf(const UserCase& u, double threshold) {
    int in = 0, out = 0;
    for (size_t i = 0; i < u.labels.size(); i++)
        if (u.c.ratios[i] <= threshold && u.labels[i] >= 0) (u.labels[i] ? in : out)++;
    return in + out ? (double)in / (in + out) : 0;
}

}  // namespace

int main(int argc, char** argv) {
    const String keys =
        "{help h | | print this help}"
        "{data | | folder with the opencv-doc sample images (default: $BEEM_DATA_DIR, $BEEM_CACHE_DIR/data "
        "or ~/.cache/beem/data)}"
        "{detector | SIFT | features: SIFT, ORB or AKAZE (beem::createPriorFeatures, matched by "
        "matchFeatures)}"
        "{out | beem_prior.yml | FileStorage file to write (YAML, JSON or XML by its extension)}"
        "{inc | | also write the library's default prior include here (default_prior_data.inc for SIFT)}"
        "{threshold | 1.5 | threshold (px) at which P_om is learned, and the inlier bound of pairs labelled "
        "by F}"
        "{warps | 8 | random homography warps per image (sharp, degraded, tilted, tilted and degraded in "
        "turn)}"
        "{evaluate | | print the inlier-rate fit's errors on the warps, leaving each image out}"
        "{real-in-samples | false | also pool the real training pairs' ratios into S_in / S_out}"
        "{cases | | your labelled case files, comma-separated: learn from them instead of the training "
        "images}"
        "{pairs | | a list of your image pairs with known geometry (lines 'image1 image2 geometry.yml|-')}"
        "{plot | | write <plot>_ratios.png and <plot>_pom.png (the paper's Figures 3 and 8) of the prior}"
        "{plot-prior | | plot this prior file (or 'shipped': the library's prior of --detector) and stop}"
        "{stretch | 0.7,2.5 | the inlier density's stretch range of the prior "
        "(RatioPrior::setInlierStretchRange; "
        "lo,hi, or one value): what the alpha fit searches}"
        "{max-rotation | 30 | the training warps' rotation is drawn uniformly in +-this many degrees}"
        "{max-scale | 0.25 | the training warps' scale is e^u, u drawn uniformly in +-this}"
        "{seed | 1 | random seed}";
    CommandLineParser parser(argc, argv, keys);
    parser.about("Learns the ratio densities and P_om samples of BEEM's priors from real images.");
    if (parser.has("help")) {
        parser.printMessage();
        return 0;
    }
    const int detector = beem::priorDetectorFromName(parser.get<std::string>("detector"));
    if (detector < 0) {
        std::fprintf(stderr, "--detector=%s: SIFT, ORB or AKAZE\n",
                     parser.get<std::string>("detector").c_str());
        return 2;
    }
    const std::string detectorName = beem::priorDetectorName(detector);
    std::string dir = parser.get<std::string>("data");
    if (dir.empty()) dir = beem::sampleDataDir();
    const double threshold = parser.get<double>("threshold");
    const double offset = BEEMParams().pointOffset;
    const double ratioThreshold = BEEMParams().ratioThreshold,
                 supportLimit = BEEMParams().outlierSupportLimit;
    RNG rng((uint64)parser.get<int>("seed"));
    const std::vector<std::string> stretchText = splitList(parser.get<std::string>("stretch"));
    if (stretchText.empty() || stretchText.size() > 2) {
        std::fprintf(stderr, "--stretch=%s: lo,hi or one value\n",
                     parser.get<std::string>("stretch").c_str());
        return 2;
    }
    const double stretchLo = std::stod(stretchText[0]), stretchHi = std::stod(stretchText.back());
    evaluatedStretch[0] = stretchLo;
    evaluatedStretch[1] = stretchHi;
    const double maxRotation = parser.get<double>("max-rotation");
    if (!(maxRotation >= 0 && maxRotation <= 180)) {
        std::fprintf(stderr, "--max-rotation=%s: degrees in [0, 180]\n",
                     parser.get<std::string>("max-rotation").c_str());
        return 2;
    }
    const double maxScale = parser.get<double>("max-scale");
    if (!(maxScale >= 0 && maxScale <= 2)) {
        std::fprintf(stderr, "--max-scale=%s: a log scale in [0, 2]\n",
                     parser.get<std::string>("max-scale").c_str());
        return 2;
    }

    if (parser.has("plot-prior")) {
        const std::string file = parser.get<std::string>("plot-prior");
        const std::string prefix = parser.has("plot") ? parser.get<std::string>("plot") : "beem_prior";
        if (file == "shipped") {
            writePlots(prefix, detectorName + " (shipped)", *beem::RatioPrior::createDefault(detector),
                       *beem::OutlierSupportDistribution::createDefault(detector), ratioThreshold,
                       supportLimit);
        } else {
            writePlots(prefix, file, *beem::RatioPrior::load(file),
                       *beem::OutlierSupportDistribution::load(file), ratioThreshold, supportLimit);
        }
        return 0;
    }

    if (parser.has("cases") || parser.has("pairs")) {
        // Calibration on the user's own pairs.
        std::vector<UserCase> cases;
        for (const std::string& f : splitList(parser.get<std::string>("cases")))
            cases.push_back(fromCase(f, beem::readCase(f), threshold));
        if (parser.has("pairs")) {
            const std::vector<UserCase> p =
                readPairList(parser.get<std::string>("pairs"), detector, threshold);
            cases.insert(cases.end(), p.begin(), p.end());
        }
        std::vector<float> in, out, pom;
        for (const UserCase& u : cases) {
            int counts[3] = {0, 0, 0};
            for (int l : u.labels) counts[l + 1]++;
            std::printf("%s: %zu matches, %s%d inliers, %d outliers, %d ambiguous\n", u.name.c_str(),
                        u.c.ratios.size(), u.unrelated ? "unrelated, " : "", counts[2], counts[1], counts[0]);
            if (u.unrelated) continue;
            for (size_t i = 0; i < u.labels.size(); i++)
                if (u.labels[i] == 1)
                    in.push_back(u.c.ratios[i]);
                else if (u.labels[i] == 0)
                    out.push_back(u.c.ratios[i]);
        }
        if (in.size() < 10 || out.size() < 10) {
            std::fprintf(stderr, "%zu inlier and %zu outlier ratios: at least 10 of each are needed\n",
                         in.size(), out.size());
            return 1;
        }
        // P_om from the wrong matches (all of them, as for the shipped priors): of the unrelated pairs,
        // then, if they gave none, the outliers of the labelled pairs; failing both, the shipped
        // distribution of the detector.
        for (int pass = 0; pass < 2 && pom.empty(); pass++) {
            for (const UserCase& u : cases) {
                if (u.unrelated != (pass == 0)) continue;
                beem::TwoViewCase wrong;
                for (size_t i = 0; i < u.labels.size(); i++)
                    if (u.labels[i] == 0) {
                        wrong.keypoints1.push_back(u.c.keypoints1[i]);
                        wrong.keypoints2.push_back(u.c.keypoints2[i]);
                        wrong.ratios.push_back(u.c.ratios[i]);
                    }
                collectOutlierSupport(wrong, threshold, offset, 2000, rng, pom);
            }
            if (!pom.empty())
                std::printf("P_om from the %s: %zu outlier models\n",
                            pass == 0 ? "unrelated pairs" : "outliers of the labelled pairs", pom.size());
        }
        if (pom.empty()) {
            pom = beem::OutlierSupportDistribution::createDefault(detector)->samples();
            std::printf("no pair has 20 wrong matches for P_om: the shipped %s distribution is kept\n",
                        detectorName.c_str());
        }
        beem::RatioPrior prior(subsample(in, 3000, rng), subsample(out, 6000, rng));
        prior.setInlierStretchRange(stretchLo, stretchHi);
        const beem::OutlierSupportDistribution support(subsample(pom, 6000, rng));
        // alpha-hat of each labelled pair with a prior learned without it.
        double sum = 0;
        int fitted = 0;
        for (size_t k = 0; k < cases.size(); k++) {
            if (cases[k].unrelated) continue;
            std::vector<float> in2, out2;
            for (size_t j = 0; j < cases.size(); j++) {
                if (j == k || cases[j].unrelated) continue;
                for (size_t i = 0; i < cases[j].labels.size(); i++)
                    if (cases[j].labels[i] == 1)
                        in2.push_back(cases[j].c.ratios[i]);
                    else if (cases[j].labels[i] == 0)
                        out2.push_back(cases[j].c.ratios[i]);
            }
            if (in2.size() < 10 || out2.size() < 10) continue;
            beem::RatioPrior without(subsample(in2, 3000, rng), subsample(out2, 6000, rng));
            without.setInlierStretchRange(stretchLo, stretchHi);
            const double truth = inlierRateOf(cases[k], ratioThreshold);
            const double estimate =
                without.fitInlierRateEM(cases[k].c.ratios, ratioThreshold, 20, true).alpha;
            std::printf("  %s: alpha %.3f, alpha-hat %.3f with the prior of the other pairs\n",
                        cases[k].name.c_str(), truth, estimate);
            sum += std::abs(estimate - truth);
            fitted++;
        }
        if (fitted)
            std::printf("mean |alpha-hat - alpha|, each pair left out: %.3f over %d pairs\n", sum / fitted,
                        fitted);
        {
            FileStorage fs(parser.get<std::string>("out"), FileStorage::WRITE);
            fs << "detector" << detectorName;
            prior.write(fs);
            support.write(fs);
        }
        std::printf("wrote %s: %zu inlier, %zu outlier ratios, %zu outlier-model supports\n",
                    parser.get<std::string>("out").c_str(), prior.inlierSamples().size(),
                    prior.outlierSamples().size(), support.samples().size());
        if (parser.has("plot"))
            writePlots(parser.get<std::string>("plot"), parser.get<std::string>("out"), prior, support,
                       ratioThreshold, supportLimit);
        return 0;
    }
    const std::vector<std::string> images = beem::priorTrainingWarpImages();
    const bool realInSamples = parser.get<bool>("real-in-samples");
    std::vector<LabelledWarp> warps;
    for (size_t k = 0; k < images.size(); k++) {
        const Mat img = load(dir, images[k]);
        for (int w = 0; w < parser.get<int>("warps"); w++) {
            // Four kinds in turn: sharp, degraded, tilted, tilted and degraded.
            const Matx33d H = randomHomography(rng, img.size(), w % 4 >= 2, maxRotation, maxScale);
            Mat warped;
            warpPerspective(img, warped, Mat(H), img.size(), INTER_LINEAR, BORDER_REFLECT);
            beem::Degradation d;
            if (w % 2) {
                d = beem::drawDegradation(rng);
            } else {
                d.noiseSigma = 2;  // the sensor noise of a sharp image
                d.seed = rng.next();
            }
            beem::TwoViewCase original;
            beem::matchDegraded(img, warped, d, original, detector);
            LabelledWarp lw = labelWarp(original, H, img.size());
            lw.image = (int)k;
            lw.degraded = w % 2;
            lw.kind = w % 4;
            warps.push_back(lw);
        }
        std::printf("%s: %d warps\n", images[k].c_str(), parser.get<int>("warps"));
    }
    // Real pairs of training images, labelled by a robust F (USAC_MAGSAC at 1 px on the matches
    // under the ratio threshold): inlier below 1.5 px Sampson distance, outlier from 8 px, as the
    // chessboard rig's pairs; ambiguous in between. Kind 4; left out with their first image.
    for (const auto& pair : beem::priorTrainingRealPairs()) {
        const beem::TwoViewCase c =
            beem::matchImageFiles(dir + "/" + pair.first, dir + "/" + pair.second, 1, 1, detector);
        std::vector<Point2f> p1, p2;
        for (size_t i = 0; i < c.ratios.size(); i++)
            if (c.ratios[i] <= 0.8f) {
                p1.push_back(c.keypoints1[i].pt);
                p2.push_back(c.keypoints2[i].pt);
            }
        cv::setRNGSeed(1);
        const Mat F = findFundamentalMat(p1, p2, USAC_MAGSAC, 1.0, 0.999, 10000);
        if (F.rows != 3) {
            std::printf("%s / %s: no F, skipped\n", pair.first.c_str(), pair.second.c_str());
            continue;
        }
        LabelledWarp lw;
        lw.kind = 4;
        lw.degraded = false;
        lw.image = (int)(std::find(images.begin(), images.end(), pair.first) - images.begin());
        lw.ratios = c.ratios;
        lw.labels.resize(c.ratios.size());
        int counts[3] = {0, 0, 0};
        for (size_t i = 0; i < c.ratios.size(); i++) {
            const double e =
                beem::sampsonDistance(Matx33d(F), Point2d(c.keypoints1[i].pt), Point2d(c.keypoints2[i].pt));
            lw.labels[i] = e < 1.5 ? 1 : e < 8 ? -1 : 0;
            counts[lw.labels[i] + 1]++;
        }
        std::printf("%s / %s: %d inliers, %d outliers, %d ambiguous\n", pair.first.c_str(),
                    pair.second.c_str(), counts[2], counts[1], counts[0]);
        if (!realInSamples) lw.image = -1 - lw.image;  // evaluated with its image left out, never pooled
        warps.push_back(lw);
    }
    if (parser.has("evaluate")) {
        std::vector<beem::TwoViewCase> unrelated;
        for (const auto& pair : beem::priorTrainingUnrelatedPairs())
            unrelated.push_back(
                beem::matchImageFiles(dir + "/" + pair.first, dir + "/" + pair.second, 1, 1, detector));
        evaluate(warps, (int)images.size(), unrelated, rng);
        return 0;
    }
    std::vector<float> in, out, pom;
    for (const LabelledWarp& w : warps)
        for (size_t i = 0; i < w.ratios.size() && w.image >= 0; i++)
            if (w.labels[i] == 1)
                in.push_back(w.ratios[i]);
            else if (w.labels[i] == 0)
                out.push_back(w.ratios[i]);
    std::printf("warps: %zu inlier, %zu outlier ratios\n", in.size(), out.size());
    for (const auto& pair : beem::priorTrainingUnrelatedPairs()) {
        const Features f1 = detect(detector, load(dir, pair.first)),
                       f2 = detect(detector, load(dir, pair.second));
        const beem::TwoViewCase c =
            beem::matchFeatures(detector, f1.keypoints, f1.descriptors, f2.keypoints, f2.descriptors);
        collectOutlierSupport(c, threshold, offset, 2000, rng, pom);
        std::printf("%s vs %s: %zu matches, %zu outlier models so far\n", pair.first.c_str(),
                    pair.second.c_str(), c.ratios.size(), pom.size());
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
    prior.setInlierStretchRange(stretchLo, stretchHi);
    beem::OutlierSupportDistribution support(pomSample);
    {
        FileStorage fs(parser.get<std::string>("out"), FileStorage::WRITE);
        fs << "detector" << detectorName;
        prior.write(fs);
        support.write(fs);
    }
    if (parser.has("inc")) {
        std::ofstream f(parser.get<std::string>("inc"));
        f << "// Generated by samples/beem_learn_prior "
          << (detector != beem::DETECTOR_SIFT ? "--detector=" + detectorName + " " : std::string())
          << "--warps=" << parser.get<int>("warps") << " --seed=" << parser.get<int>("seed")
          << " --threshold=" << threshold << " --stretch=" << format("%g,%g", stretchLo, stretchHi)
          << (maxRotation != 30 ? format(" --max-rotation=%g", maxRotation) : std::string())
          << (maxScale != 0.25 ? format(" --max-scale=%g", maxScale) : std::string())
          << (realInSamples ? " --real-in-samples=true" : "")
          << " --inc=<this file>\n"
             "// from the training images of Debian's opencv-doc (modules/beem/doc/priors.md), none of "
             "which a test reads:\n"
             "// S_in and S_out from random homography warps (sharp, degraded, tilted, tilted and degraded\n"
             "// in turn) of\n//  ";
        for (const std::string& name : images) f << " " << name;
        if (realInSamples) {
            f << ",\n// and the real pairs (labelled by a robust F)\n//  ";
            for (const auto& p : beem::priorTrainingRealPairs()) f << " " << p.first << "/" << p.second;
        }
        f << ";\n// P_om from the unrelated pairs\n//  ";
        for (const auto& p : beem::priorTrainingUnrelatedPairs()) f << " " << p.first << "/" << p.second;
        if (detector != beem::DETECTOR_SIFT)
            f << ".\n// Features: beem::createPriorFeatures(DETECTOR_" << detectorName
              << "), matched by beem::ratioMatch (default parameters)";
        f << ".\n// Do not edit; run the tool again.\n";
        f << "const char* const kDefaultPriorTrainingImages[] = {";
        const std::vector<std::string> all = beem::priorTrainingImages();
        for (size_t i = 0; i < all.size(); i++) f << (i % 6 ? " " : "\n    ") << '"' << all[i] << "\",";
        f << "\n};\n";
        writeArray(f, "kDefaultInlierRatios", prior.inlierSamples());
        writeArray(f, "kDefaultOutlierRatios", prior.outlierSamples());
        writeArray(f, "kDefaultOutlierSupportFractions", support.samples());
        f << format("const double kDefaultInlierStretchRange[] = {%g, %g};\n", stretchLo, stretchHi);
    }
    std::printf("wrote %s: %zu inlier, %zu outlier ratios, %zu outlier-model supports\n",
                parser.get<std::string>("out").c_str(), in.size(), out.size(), pomSample.size());
    if (parser.has("plot"))
        writePlots(parser.get<std::string>("plot"), detectorName + " prior of the training images", prior,
                   support, ratioThreshold, supportLimit);
    return 0;
}

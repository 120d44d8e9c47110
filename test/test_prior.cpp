// This file is part of the beem module. See README.md at the top of the repository.
#include "test_precomp.hpp"

namespace opencv_test {
namespace {

float clip01(double v) { return (float)std::min(0.999, std::max(0.001, v)); }

// Inlier ratios around 0.45, outlier ratios around 0.85, as SIFT's are; stretch > 1 mimics a blurred pair.
std::vector<float> drawRatios(RNG& rng, int n, bool inlier, double stretch = 1) {
    std::vector<float> v(n);
    for (int i = 0; i < n; i++)
        v[i] = inlier ? clip01(stretch * rng.gaussian(0.12) + stretch * 0.45)
                      : clip01(0.85 + rng.gaussian(0.07));
    return v;
}

RatioPrior makePrior(RNG& rng) {
    return RatioPrior(drawRatios(rng, 3000, true), drawRatios(rng, 6000, false));
}

// A mixture with a known inlier rate among the ratios below the threshold.
std::vector<float> mixture(RNG& rng, int n, double alpha, double stretch, double threshold,
                           double& trueAlpha) {
    std::vector<float> in = drawRatios(rng, (int)std::lround(n * alpha), true, stretch);
    std::vector<float> out = drawRatios(rng, n - (int)in.size(), false);
    const auto below = [threshold](const std::vector<float>& v) {
        return (double)std::count_if(v.begin(), v.end(), [threshold](float r) { return r <= threshold; });
    };
    trueAlpha = below(in) / (below(in) + below(out));
    in.insert(in.end(), out.begin(), out.end());
    return in;
}

TEST(BEEM_RatioPrior, kde_is_a_density) {
    RNG rng(1);
    const RatioPrior prior = makePrior(rng);
    double in = 0, out = 0;
    for (int k = 0; k < 1000; k++) {
        in += prior.inlierDensity((k + 0.5) / 1000) / 1000;
        out += prior.outlierDensity((k + 0.5) / 1000) / 1000;
    }
    EXPECT_NEAR(1.0, in, 0.01);
    EXPECT_NEAR(1.0, out, 0.01);
    EXPECT_GT(prior.inlierDensity(0.45), 5 * prior.inlierDensity(0.85));
    EXPECT_GT(prior.outlierDensity(0.85), 5 * prior.outlierDensity(0.45));
    EXPECT_NEAR(0.5, prior.inlierCdf(0.45), 0.03);
}

TEST(BEEM_RatioPrior, cdfs_count_the_samples_at_or_below) {
    // The CDFs are looked up through a grid of cells; they must equal a plain count, at the
    // samples themselves (ties), between them, at the cell bounds, and outside [0, 2).
    RNG rng(5);
    std::vector<float> in = drawRatios(rng, 3000, true), out = drawRatios(rng, 6000, false);
    in.push_back(0.5f);  // on a cell bound, and repeated
    in.push_back(0.5f);
    const RatioPrior prior(in, out);
    const auto count = [](const std::vector<float>& v, double r) {
        return (double)std::count_if(v.begin(), v.end(), [r](float x) { return x <= (float)r; }) / v.size();
    };
    std::vector<double> queries = {-0.1, 0.0, 0.5, 1.0, 1.5, 2.0, 3.0, 0.5 + 1e-9, 0.5 - 1e-9};
    for (int k = 0; k < 200; k++) queries.push_back(in[k]);
    for (int k = 0; k < 200; k++) queries.push_back(out[k]);
    for (int k = 0; k < 2000; k++) queries.push_back(rng.uniform(0.0, 2.2));
    for (double r : queries) {
        ASSERT_EQ(count(in, r), prior.inlierCdf(r)) << "r = " << r;
        ASSERT_EQ(count(out, r), prior.outlierCdf(r)) << "r = " << r;
        ASSERT_EQ(count(in, r / 0.7), prior.inlierCdf(r, 0.7)) << "r = " << r << ", scale 0.7";
    }
}

TEST(BEEM_RatioPrior, alpha_fit_recovers_a_known_mixture) {
    RNG rng(2);
    const RatioPrior prior = makePrior(rng);
    for (double alpha : {0.1, 0.2, 0.4, 0.6}) {
        double truth;
        const std::vector<float> r = mixture(rng, 2000, alpha, 1.0, 0.8, truth);
        const InlierRateFit fit = prior.fitInlierRate(r, 0.8, 20, true);
        EXPECT_NEAR(truth, fit.alpha, 0.03) << "alpha " << alpha;
        EXPECT_EQ(1.0, fit.scale) << "no stretch on data that fit the learned densities";
        EXPECT_LT(fit.residual, 0.03);
    }
}

TEST(BEEM_RatioPrior, blurred_pair_collapses_the_plain_fit_and_the_adapted_fit_recovers) {
    RNG rng(3);
    const RatioPrior prior = makePrior(rng);
    double truth;
    // Inlier ratios stretched by 1.6: a prior learned on sharp images sees them as outliers.
    const std::vector<float> r = mixture(rng, 1000, 0.3, 1.6, 0.8, truth);
    const InlierRateFit plain = prior.fitInlierRate(r, 0.8, 20, false);
    const InlierRateFit adapted = prior.fitInlierRate(r, 0.8, 20, true);
    EXPECT_LT(plain.alpha, 0.5 * truth) << "the case to handle: alpha-hat collapses";
    EXPECT_NEAR(truth, adapted.alpha, 0.08);
    EXPECT_GT(adapted.scale, 1.3);
    EXPECT_LT(adapted.residual, 0.5 * plain.residual);
    // And the adapted probabilities still single out the (shifted) inliers.
    EXPECT_GT(prior.inlierProbability(0.6, adapted.alpha, adapted.scale, 0.8),
              3 * prior.inlierProbability(0.78, adapted.alpha, adapted.scale, 0.8));
}

TEST(BEEM_RatioPrior, likelihood_fit_reports_the_cdf_residual_at_its_fit) {
    // The residual is the RMS, over the N_R points rho_j = j T / (N_R + 1), of the empirical CDF
    // of the used ratios less the mixture's CDF at the fitted alpha and stretch. Here it is
    // computed from a sorted copy; a third of the ratios sit exactly on a point rho_j (as floats),
    // where "at or below" must count them.
    RNG rng(9);
    const RatioPrior prior = makePrior(rng);
    double truth;
    std::vector<float> r = mixture(rng, 600, 0.4, 1.0, 0.8, truth);
    for (int cdfPoints : {1, 7, 20, 100}) {
        std::vector<float> ratios = r;
        for (int j = 1; j <= cdfPoints; j += 2) ratios.push_back((float)(j * 0.8 / (cdfPoints + 1)));
        ratios.push_back(0.9f);  // above the threshold: not used
        const InlierRateFit fit = prior.fitInlierRateEM(ratios, 0.8, cdfPoints, true);
        std::vector<float> used;
        for (float v : ratios)
            if (v <= 0.8f) used.push_back(v);
        std::sort(used.begin(), used.end());
        const double inT = prior.inlierCdf(0.8, fit.scale), outT = prior.outlierCdf(0.8);
        double ss = 0;
        for (int j = 1; j <= cdfPoints; j++) {
            const double rho = j * 0.8 / (cdfPoints + 1);
            const double empirical =
                (double)(std::upper_bound(used.begin(), used.end(), (float)rho) - used.begin()) / used.size();
            const double model = fit.alpha * prior.inlierCdf(rho, fit.scale) / inT +
                                 (1 - fit.alpha) * prior.outlierCdf(rho) / outT;
            ss += (empirical - model) * (empirical - model);
        }
        EXPECT_NEAR(std::sqrt(ss / cdfPoints), fit.residual, 1e-12) << cdfPoints << " points";
    }
}

TEST(BEEM_RatioPrior, likelihood_fit_recovers_known_mixtures) {
    RNG rng(6);
    const RatioPrior prior = makePrior(rng);
    for (double alpha : {0.1, 0.3, 0.6}) {
        double truth;
        const std::vector<float> r = mixture(rng, 2000, alpha, 1.0, 0.8, truth);
        const InlierRateFit fit = prior.fitInlierRateEM(r, 0.8, 20, true);
        EXPECT_NEAR(truth, fit.alpha, 0.03) << "alpha " << alpha;
        EXPECT_NEAR(1.0, fit.scale, 0.1) << "alpha " << alpha;
        EXPECT_LT(fit.residual, 0.03);
        const InlierRateFit fixed = prior.fitInlierRateEM(r, 0.8, 20, false);
        EXPECT_EQ(1.0, fixed.scale);
        EXPECT_NEAR(truth, fixed.alpha, 0.03);
    }
    // Inlier ratios stretched by 1.3, as a blurred pair's: the stretch is found and alpha with it.
    // (Stretched by 1.6, most of these inliers are above the threshold and those left overlap the
    // outliers: a stretch of the inliers and more outliers then explain the data about as well.)
    double truth;
    const std::vector<float> r = mixture(rng, 1000, 0.3, 1.3, 0.8, truth);
    const InlierRateFit fit = prior.fitInlierRateEM(r, 0.8, 20, true);
    EXPECT_NEAR(truth, fit.alpha, 0.05);
    EXPECT_NEAR(1.3, fit.scale, 0.1);
    // The ends: no inlier, and no ratio under the threshold.
    const std::vector<float> outliersOnly = drawRatios(rng, 1000, false);
    EXPECT_LT(prior.fitInlierRateEM(outliersOnly, 0.8, 20, true).alpha, 0.03);
    EXPECT_EQ(0.0, prior.fitInlierRateEM(std::vector<float>(10, 0.9f), 0.8, 20, true).alpha);
}

TEST(BEEM_RatioPrior, inlier_probability_is_bayes_rule) {
    RNG rng(4);
    const RatioPrior prior = makePrior(rng);
    for (double r : {0.2, 0.5, 0.7}) {
        const double a = 0.25, t = 0.8;
        const double fin = prior.inlierDensity(r) / prior.inlierCdf(t),
                     fout = prior.outlierDensity(r) / prior.outlierCdf(t);
        EXPECT_NEAR(fin * a / (fin * a + fout * (1 - a)), prior.inlierProbability(r, a, 1, t), 1e-12);
    }
    double last = 1;
    for (double r = 0.45; r <= 0.8; r += 0.05) {  // monotone above the inlier mode
        const double p = prior.inlierProbability(r, 0.2, 1, 0.8);
        EXPECT_LE(p, last + 1e-12);
        last = p;
    }
    EXPECT_GT(prior.inlierProbability(0.5, 0.4, 1, 0.8), prior.inlierProbability(0.5, 0.1, 1, 0.8));
    const std::vector<float> ratios = {0.1f, 0.45f, 0.7f, 0.79f};
    const std::vector<double> batch = prior.inlierProbabilities(ratios, 0.3, 1.2, 0.8);
    ASSERT_EQ(ratios.size(), batch.size());
    for (size_t i = 0; i < ratios.size(); i++)
        EXPECT_EQ(prior.inlierProbability(ratios[i], 0.3, 1.2, 0.8), batch[i])
            << "the batch is the same rule";
}

TEST(BEEM_RatioPrior, save_and_load_round_trip) {
    RNG rng(5);
    const RatioPrior prior = makePrior(rng);
    const std::string path = cv::tempfile(".yml");
    prior.save(path);
    Ptr<RatioPrior> loaded = RatioPrior::load(path);
    std::remove(path.c_str());
    ASSERT_EQ(prior.inlierSamples().size(), loaded->inlierSamples().size());
    EXPECT_EQ(prior.inlierDensity(0.4), loaded->inlierDensity(0.4));
    EXPECT_EQ(prior.outlierCdf(0.7), loaded->outlierCdf(0.7));
}

TEST(BEEM_RatioPrior, bad_samples_are_rejected) {
    std::vector<float> ok(20, 0.5f), bad = ok;
    bad[3] = 1.5f;
    EXPECT_THROW(RatioPrior(bad, ok), cv::Exception);
    EXPECT_THROW(RatioPrior(ok, std::vector<float>(5, 0.5f)), cv::Exception);
    EXPECT_THROW(RatioPrior::load("/nonexistent/prior.yml"), cv::Exception);
}

TEST(BEEM_RatioPrior, default_prior_separates_inliers_from_outliers) {
    Ptr<RatioPrior> prior = RatioPrior::createDefault();
    ASSERT_FALSE(prior.empty());
    EXPECT_GE(prior->inlierSamples().size(), 500u);
    EXPECT_GE(prior->outlierSamples().size(), 500u);
    EXPECT_GT(prior->inlierProbability(0.4, 0.2, 1, 0.8), 0.5);
    EXPECT_LT(prior->inlierProbability(0.79, 0.2, 1, 0.8), 0.2);
}

TEST(BEEM_OutlierSupport, cdf_and_model_quality_by_hand) {
    const OutlierSupportDistribution pom({0.f, 0.f, 0.01f, 0.02f});
    // One extra sample at the limit: 5 in all.
    EXPECT_DOUBLE_EQ(0.0, pom.cdf(-0.1, 0.035));
    EXPECT_DOUBLE_EQ(2.0 / 5, pom.cdf(0.005, 0.035));
    EXPECT_DOUBLE_EQ(4.0 / 5, pom.cdf(0.02, 0.035));
    EXPECT_DOUBLE_EQ(4.0 / 5, pom.cdf(0.034, 0.035));
    EXPECT_DOUBLE_EQ(1.0, pom.cdf(0.035, 0.035));
    // P_om of a finite set: the learned fractions, and one more at the limit, as rates of a
    // binomial count. Reference: the binomial sums written out.
    const auto binomialCdf = [](int k, int n, double f) {
        double sum = 0;
        for (int j = 0; j <= k; j++)
            sum += std::exp(std::lgamma(n + 1.0) - std::lgamma(j + 1.0) - std::lgamma(n - j + 1.0)) *
                   std::pow(f, j) * std::pow(1 - f, n - j);
        return sum;
    };
    const auto mixture = [&](int k, int n) {
        // The samples are floats; the limit is a double.
        return (2 * binomialCdf(k, n, 0.0) + binomialCdf(k, n, (double)0.01f) +
                binomialCdf(k, n, (double)0.02f) + binomialCdf(k, n, 0.035)) /
               5;
    };
    EXPECT_NEAR(mixture(1, 100), pom.supportCdf(1, 100, 0.035), 1e-12);
    EXPECT_NEAR(mixture(3, 100), pom.supportCdf(3, 100, 0.035), 1e-12);
    // N = 102, N_best = 4: one chance supporter beyond the sample.
    EXPECT_NEAR(std::pow(mixture(1, 100), 2), modelQuality(pom, 4, 102, 2, 0.035), 1e-12);
    EXPECT_NEAR(std::pow(mixture(1, 100), 10), modelQuality(pom, 4, 102, 10, 0.035), 1e-12);
    // 17 chance supporters of 100: even at the limit rate (3.5 expected) that is beyond 1/1000.
    EXPECT_LT(1 - binomialCdf(17, 100, 0.035), 1e-3);
    EXPECT_DOUBLE_EQ(1.0, modelQuality(pom, 20, 102, 1000, 0.035));
    EXPECT_DOUBLE_EQ(0.0, modelQuality(pom, 2, 102, 5, 0.035));  // only the sample itself
    // Two chance supporters of 48 pass the fraction 0.035 but not the finite-set form: a model at
    // the limit rate has three or more with probability 0.23.
    EXPECT_DOUBLE_EQ(1.0, pom.cdf(2.0 / 48, 0.035));
    EXPECT_NEAR(mixture(2, 48), pom.supportCdf(2, 48, 0.035), 1e-12);
    EXPECT_LT(pom.supportCdf(2, 48, 0.035), 1.0);
    EXPECT_LT(modelQuality(pom, 5, 50, 100, 0.035), 0.01);  // so global exploration goes on
    // For many candidates the count concentrates at the rate: the finite-set form tends to cdf().
    EXPECT_NEAR(pom.cdf(0.015, 0.035), pom.supportCdf(1500, 100000, 0.035), 1e-6);
    EXPECT_THROW(OutlierSupportDistribution({0.f, 2.f}), cv::Exception);
}

TEST(BEEM_OutlierSupport, default_distribution_is_below_the_limit) {
    Ptr<OutlierSupportDistribution> pom = OutlierSupportDistribution::createDefault();
    ASSERT_GE(pom->samples().size(), 1000u);
    EXPECT_LT(pom->samples().back(), 0.035f);
    EXPECT_GT(pom->cdf(0.0, 0.035), 0.5) << "most outlier models have no chance supporter";
}

TEST(BEEM_Termination, stops_after_N_minus_best_stable_samples) {
    BEEMTermination t(10);
    t.update(true, 1.0, 6);
    EXPECT_FALSE(t.done());
    for (int k = 0; k < 3; k++) {
        t.update(false, 1.0, 6);
        EXPECT_FALSE(t.done());
    }
    t.update(false, 1.0, 6);  // the fourth: |C| - |S_best| = 4
    EXPECT_TRUE(t.done());
    t.update(true, 1.0, 7);  // a new best restarts the count
    EXPECT_FALSE(t.done());
    EXPECT_EQ(0, t.stableSamples());
    t.update(false, 0.9, 7);  // P_q < 1 does not count
    t.update(false, 1.0, 7);
    t.update(false, 1.0, 7);
    EXPECT_FALSE(t.done());
    t.update(false, 1.0, 7);
    EXPECT_TRUE(t.done());
}

}  // namespace
}  // namespace opencv_test

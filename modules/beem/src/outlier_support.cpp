// This file is part of the beem module. See README.md at the top of the repository.
#include "precomp.hpp"

namespace cv {
namespace beem {

OutlierSupportDistribution::OutlierSupportDistribution(const std::vector<float>& supportFractions)
    : samples_(supportFractions) {
    for (size_t i = 0; i < samples_.size(); i++)
        if (!(samples_[i] >= 0.f && samples_[i] <= 1.f))
            CV_Error_(Error::StsOutOfRange, ("OutlierSupportDistribution: supportFractions[%d] = %g is "
                                             "outside [0, 1]",
                                             (int)i, (double)samples_[i]));
    if (!std::is_sorted(samples_.begin(), samples_.end())) std::sort(samples_.begin(), samples_.end());
    // The learned fractions take few distinct values (multiples of 1 / (N - 2) of a few pairs).
    for (size_t i = 0; i < samples_.size();) {
        size_t j = i;
        while (j < samples_.size() && samples_[j] == samples_[i]) j++;
        rates_.push_back(samples_[i]);
        rateWeights_.push_back((double)(j - i) / (double)(samples_.size() + 1));
        i = j;
    }
}

namespace {
// P(X <= k) for X ~ Binomial(n, f), summed in log space: (1 - f)^n alone underflows for large n f.
double binomialCdf(int k, int n, double f) {
    if (k < 0) return 0.0;
    if (k >= n || f <= 0) return 1.0;
    if (f >= 1) return 0.0;
    const double logRatio = std::log(f) - std::log1p(-f);
    double logTerm = n * std::log1p(-f), largest = logTerm;
    // The k + 1 log terms, on the stack for the small k of most calls (with a vector allocated each
    // time, 0.6% more instructions a call at N = 300 and 10% inliers; the same values).
    double small[64];
    std::vector<double> large;
    double* logs = small;
    if (k + 1 > 64) {
        large.resize((size_t)k + 1);
        logs = large.data();
    }
    logs[0] = logTerm;
    for (int j = 0; j < k; j++) {
        logTerm += std::log((double)(n - j) / (j + 1)) + logRatio;
        logs[j + 1] = logTerm;
        largest = std::max(largest, logTerm);
    }
    double sum = 0;
    for (int j = 0; j <= k; j++) sum += std::exp(logs[j] - largest);
    return std::min(1.0, std::exp(largest) * sum);
}
}  // namespace

double OutlierSupportDistribution::supportCdf(int supporters, int candidates, double supportLimit) const {
    if (supporters < 0) return 0.0;
    if (candidates <= 0) return 1.0;
    // Beyond the limit: not even a model at the limit rate gets that many supporters but by a
    // 1/1000 chance. Hoeffding's bound decides the clear cases without the sum:
    // P(X > m L + t) <= exp(-2 t^2 / m) < 1/1000 for t^2 > m ln(1000) / 2.
    const double m = candidates;
    if (supporters > m * supportLimit + std::sqrt(0.5 * std::log(1000.0) * m)) return 1.0;
    if (1.0 - binomialCdf(supporters, candidates, supportLimit) < 1e-3) return 1.0;
    double p = binomialCdf(supporters, candidates, supportLimit) / (double)(samples_.size() + 1);
    for (size_t i = 0; i < rates_.size(); i++)
        p += rateWeights_[i] * binomialCdf(supporters, candidates, rates_[i]);
    return std::min(p, 1.0);
}

Ptr<OutlierSupportDistribution> OutlierSupportDistribution::load(const String& filename) {
    FileStorage fs(filename, FileStorage::READ);
    if (!fs.isOpened())
        CV_Error_(Error::StsError, ("OutlierSupportDistribution: cannot open '%s'", filename.c_str()));
    FileNode node = fs["outlier_support_fractions"];
    if (node.empty())
        CV_Error(Error::StsParseError,
                 "OutlierSupportDistribution: node 'outlier_support_fractions' is missing");
    std::vector<float> v;
    node >> v;
    return makePtr<OutlierSupportDistribution>(v);
}

void OutlierSupportDistribution::write(FileStorage& fs) const {
    fs << "outlier_support_fractions" << samples_;
}

void OutlierSupportDistribution::save(const String& filename) const {
    FileStorage fs(filename, FileStorage::WRITE);
    if (!fs.isOpened())
        CV_Error_(Error::StsError, ("OutlierSupportDistribution: cannot write '%s'", filename.c_str()));
    write(fs);
}

double OutlierSupportDistribution::cdf(double fraction, double supportLimit) const {
    if (fraction >= supportLimit) return 1.0;
    if (fraction < 0) return 0.0;
    // One extra sample at the limit: beyond the largest support ever seen for an outlier model,
    // but below the limit, the model is still not certain to be an inlier model.
    const size_t below =
        std::upper_bound(samples_.begin(), samples_.end(), (float)fraction) - samples_.begin();
    return (double)below / (double)(samples_.size() + 1);
}

double bestModelPom(const OutlierSupportDistribution& pom, int bestSupport, int numCorrespondences,
                    double supportLimit) {
    if (numCorrespondences <= 2 || bestSupport < 3) return 0.0;
    return pom.supportCdf(bestSupport - 1 - 2, numCorrespondences - 2, supportLimit);
}

double modelQuality(double bestModelPom, int iterations) {
    if (bestModelPom >= 1.0) return 1.0;
    return std::pow(bestModelPom, (double)std::max(1, iterations));
}

double modelQuality(const OutlierSupportDistribution& pom, int bestSupport, int numCorrespondences,
                    int iterations, double supportLimit) {
    return modelQuality(bestModelPom(pom, bestSupport, numCorrespondences, supportLimit), iterations);
}

void BEEMTermination::update(bool bestUpdated, double quality, int bestSupport) {
    best_ = bestSupport;
    if (bestUpdated || quality < 1.0)
        stable_ = 0;
    else
        stable_++;
}

}  // namespace beem
}  // namespace cv

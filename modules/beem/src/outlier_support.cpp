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
    std::sort(samples_.begin(), samples_.end());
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

double modelQuality(const OutlierSupportDistribution& pom, int bestSupport, int numCorrespondences,
                    int iterations, double supportLimit) {
    if (numCorrespondences <= 2 || bestSupport < 3) return 0.0;
    const double fraction = (double)(bestSupport - 1 - 2) / (double)(numCorrespondences - 2);
    const double p = pom.cdf(fraction, supportLimit);
    if (p >= 1.0) return 1.0;
    return std::pow(p, (double)std::max(1, iterations));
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

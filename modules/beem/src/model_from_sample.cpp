// This file is part of the beem module. See README.md at the top of the repository.
#include "model_from_sample.hpp"

#include "precomp.hpp"

namespace cv {
namespace beem {
namespace detail {

namespace {
void addCentre(const SiftCorrespondence& c, std::vector<PointPair>& out) {
    out.emplace_back(c.x1(0), c.y1(0), c.x2(0), c.y2(0));
}
void addFour(const SiftCorrespondence& c, std::vector<PointPair>& out) {
    for (int k = 0; k < 4; k++) out.emplace_back(c.x1(k), c.y1(k), c.x2(k), c.y2(k));
}
// A local-exploration sample of |S| >= 7: the centres of the sample and the four points of the extra.
void setCentresAndExtra(const std::vector<SiftCorrespondence>& corr, const std::vector<int>& sample,
                        int extra, std::vector<PointPair>& out) {
    out.clear();
    for (int i : sample) addCentre(corr[i], out);
    addFour(corr[extra], out);
}
}  // namespace

int modelFromWholeSet(const std::vector<SiftCorrespondence>& corr, const std::vector<int>& set, int extra,
                      std::vector<PointPair>& buffer, Eigen::Matrix3d& F) {
    buffer.clear();
    for (int i : set) addFour(corr[i], buffer);
    if (extra >= 0) addFour(corr[extra], buffer);
    if (buffer.size() < 8) return 0;
    return fundamental8pt(buffer.data(), nullptr, (int)buffer.size(), false, F);
}

int modelFromSample(const std::vector<SiftCorrespondence>& corr, const std::vector<int>& sample, int extra,
                    std::vector<PointPair>& buffer, Eigen::Matrix3d F[3], bool pointSamples) {
    buffer.clear();
    const int size = (int)sample.size() + (extra >= 0 ? 1 : 0);
    if (pointSamples) {
        if (size < 7) return 0;
        for (int i : sample) addCentre(corr[i], buffer);
        if (extra >= 0) addCentre(corr[extra], buffer);
        if (size == 7) return fundamental7pt(buffer.data(), F);
        return fundamental8pt(buffer.data(), nullptr, (int)buffer.size(), true, F[0]);
    }
    if (size < 2) return 0;
    if (size < 7) return modelFromWholeSet(corr, sample, extra, buffer, F[0]);
    if (extra >= 0) {
        setCentresAndExtra(corr, sample, extra, buffer);
        return fundamental8pt(buffer.data(), nullptr, (int)buffer.size(), true, F[0]);
    }
    for (int i : sample) addCentre(corr[i], buffer);
    if (size == 7) return fundamental7pt(buffer.data(), F);
    return fundamental8pt(buffer.data(), nullptr, (int)buffer.size(), true, F[0]);
}

int modelFromSupport(const std::vector<SiftCorrespondence>& corr, const std::vector<int>& support,
                     SupportMoments& moments, std::vector<PointPair>& buffer, Eigen::Matrix3d& F,
                     bool pointSamples) {
    buffer.clear();
    if (support.size() < 2 || (pointSamples && support.size() < 8)) return 0;
    if (support.size() < 8) return modelFromWholeSet(corr, support, -1, buffer, F);
    moments.moveTo(corr, support);
    if (!moments.valid()) return 0;
    return fundamentalFromNormalMatrix(moments.normalMatrix(), moments.normalization1(),
                                       moments.normalization2(), true, F);
}

}  // namespace detail
}  // namespace beem
}  // namespace cv

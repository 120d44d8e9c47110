// This file is part of the beem module. See README.md at the top of the repository.
#include "fundamental_solvers.hpp"
#include "precomp.hpp"
#include "sift_correspondences.hpp"
#include "support_scorer.hpp"

namespace cv {
namespace beem {

static Eigen::Matrix3d toEigen(const Matx33d& F) {
    Eigen::Matrix3d E;
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++) E(r, c) = F(r, c);
    return E;
}

double sampsonDistance(const Matx33d& F, const Point2d& x1, const Point2d& x2) {
    return std::sqrt(detail::sampsonSquared(toEigen(F), x1.x, x1.y, x2.x, x2.y));
}

bool isSiftConsistent(const Matx33d& F, const KeyPoint& k1, const KeyPoint& k2, double threshold,
                      double pointOffset) {
    Point2d p1[4], p2[4];
    twoSiftPoints(k1, pointOffset, p1);
    twoSiftPoints(k2, pointOffset, p2);
    const Eigen::Matrix3d E = toEigen(F);
    if (!detail::withinSampson(E, p1[0].x, p1[0].y, p2[0].x, p2[0].y, threshold * threshold)) return false;
    // Sizes are diameters; the paper's SIFT scale s is the radius-like sigma, size / 2.
    const double off2 = threshold * threshold * (0.5 * k1.size) * (0.5 * k2.size);
    for (int k = 1; k < 4; k++)
        if (!detail::withinSampson(E, p1[k].x, p1[k].y, p2[k].x, p2[k].y, off2)) return false;
    return true;
}

int fundamentalFromTwoSift(const KeyPoint& a1, const KeyPoint& a2, const KeyPoint& b1, const KeyPoint& b2,
                           double pointOffset, Matx33d& F) {
    std::vector<Point2d> p1(8), p2(8);
    twoSiftPoints(a1, pointOffset, &p1[0]);
    twoSiftPoints(a2, pointOffset, &p2[0]);
    twoSiftPoints(b1, pointOffset, &p1[4]);
    twoSiftPoints(b2, pointOffset, &p2[4]);
    return fundamentalFromEightPoints(p1, p2, false, F);
}

struct SiftSupport::Impl {
    std::vector<detail::SiftCorrespondence> corr;
    detail::SupportScorer scorer;
    Impl(const std::vector<KeyPoint>& k1, const std::vector<KeyPoint>& k2, double threshold, double offset)
        : corr(correspondences(k1, k2, threshold, offset)), scorer(corr, threshold) {}
    static std::vector<detail::SiftCorrespondence> correspondences(const std::vector<KeyPoint>& k1,
                                                                   const std::vector<KeyPoint>& k2,
                                                                   double threshold, double offset) {
        std::vector<int> all(k1.size());
        for (size_t i = 0; i < all.size(); i++) all[i] = (int)i;
        std::vector<detail::SiftCorrespondence> c;
        detail::makeSiftCorrespondences(k1, k2, all, threshold, offset, c);
        return c;
    }
};

SiftSupport::SiftSupport(const std::vector<KeyPoint>& keypoints1, const std::vector<KeyPoint>& keypoints2,
                         double threshold, double pointOffset) {
    CV_Assert(keypoints1.size() == keypoints2.size() && threshold > 0);
    impl_ = makePtr<Impl>(keypoints1, keypoints2, threshold, pointOffset);
}

SiftSupport::~SiftSupport() {}

int SiftSupport::count(const Matx33d& F) const { return impl_->scorer.score(toEigen(F), nullptr); }

void SiftSupport::members(const Matx33d& F, std::vector<int>& out) const {
    impl_->scorer.score(toEigen(F), &out);
}

}  // namespace beem
}  // namespace cv

// This file is part of the beem module. See README.md at the top of the repository.
#include "fundamental_solvers.hpp"
#include "normal_matrix.hpp"
#include "precomp.hpp"

namespace cv {
namespace beem {
namespace detail {

namespace {
// The null vector f of the normalized problem as F in pixels: rank 2 if asked, unit norm.
int fromNullVector(const Vector9d& f, const Normalization& t1, const Normalization& t2, bool enforceRank2,
                   Eigen::Matrix3d& F) {
    Eigen::Matrix3d Fn;
    Fn << f(0), f(1), f(2), f(3), f(4), f(5), f(6), f(7), f(8);
    if (enforceRank2) Fn = closestRank2(Fn);
    F = t2.matrix().transpose() * Fn * t1.matrix();
    const double norm = F.norm();
    if (!(norm > 0) || !std::isfinite(norm)) return 0;
    F /= norm;
    return 1;
}
}  // namespace

int fundamentalFromNormalMatrix(const Matrix9d& M, const Normalization& t1, const Normalization& t2,
                                bool enforceRank2, Eigen::Matrix3d& F) {
    // A unique solution needs a one-dimensional null space of the normal matrix.
    Vector9d f;
    if (!nullSpace(M, 1, &f)) return 0;
    return fromNullVector(f, t1, t2, enforceRank2, F);
}

int fundamental8pt(const PointPair* pairs, const double* weights, int n, bool enforceRank2,
                   Eigen::Matrix3d& F) {
    if (n < 8) return 0;
    Normalization t1, t2;
    if (!computeNormalizations(pairs, weights, n, t1, t2)) return 0;
    return fundamentalFromNormalMatrix(epipolarNormalMatrix(pairs, weights, n, t1, t2), t1, t2, enforceRank2,
                                       F);
}

}  // namespace detail

int fundamentalFromEightPoints(const std::vector<Point2d>& points1, const std::vector<Point2d>& points2,
                               bool enforceRank2, Matx33d& F) {
    CV_Assert(points1.size() == points2.size());
    std::vector<detail::PointPair> pairs(points1.size());
    for (size_t i = 0; i < pairs.size(); i++)
        pairs[i] << points1[i].x, points1[i].y, points2[i].x, points2[i].y;
    Eigen::Matrix3d Fe;
    const int count = detail::fundamental8pt(pairs.data(), nullptr, (int)pairs.size(), enforceRank2, Fe);
    if (count)
        for (int r = 0; r < 3; r++)
            for (int c = 0; c < 3; c++) F(r, c) = Fe(r, c);
    return count;
}

}  // namespace beem
}  // namespace cv

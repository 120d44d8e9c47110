// This file is part of the beem module. See README.md at the top of the repository.
#include "fundamental_solvers.hpp"
#include "precomp.hpp"

namespace cv {
namespace beem {
namespace detail {

int fundamental7pt(const PointPair* pairs, Eigen::Matrix3d F[3]) { return fundamentalPencil(pairs, 7, F); }

}  // namespace detail

int fundamentalFromSevenPoints(const std::vector<Point2d>& points1, const std::vector<Point2d>& points2,
                               std::vector<Matx33d>& Fs) {
    CV_Assert(points1.size() == 7 && points2.size() == 7);
    detail::PointPair pairs[7];
    for (int i = 0; i < 7; i++) pairs[i] << points1[i].x, points1[i].y, points2[i].x, points2[i].y;
    Eigen::Matrix3d F[3];
    const int count = detail::fundamental7pt(pairs, F);
    Fs.resize(count);
    for (int k = 0; k < count; k++)
        for (int r = 0; r < 3; r++)
            for (int c = 0; c < 3; c++) Fs[k](r, c) = F[k](r, c);
    return count;
}

}  // namespace beem
}  // namespace cv

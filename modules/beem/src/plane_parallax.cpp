// This file is part of the beem module. See README.md at the top of the repository.
#include "plane_parallax.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>

#include "fundamental_solvers.hpp"
#include "point_normalization.hpp"
#include "precomp.hpp"
#include "random_subsets.hpp"
#include "support_scorer.hpp"

namespace cv {
namespace beem {
namespace detail {

namespace {
void appendPoints(const SiftCorrespondence& c, std::vector<PointPair>& pts) {
    for (int k = 0; k < 4; k++) pts.emplace_back(c.x1(k), c.y1(k), c.x2(k), c.y2(k));
}

// All four points of c within the scorer's tolerances of F (f: its coefficients row by row): the
// scorer's verdict in doubles.
bool consistent(const double* f, const SiftCorrespondence& c, double thr2) {
    return siftCentreConsistent(f, c, thr2) && siftExtraPointsConsistent(f, c);
}
}  // namespace

bool onPlane(const SiftCorrespondence& c, const Eigen::Matrix3d& H, double threshold) {
    for (int k = 0; k < 4; k++) {
        const Eigen::Vector3d q = H * Eigen::Vector3d(c.x1(k), c.y1(k), 1);
        if (!(std::abs(q(2)) > 1e-12)) return false;
        const double dx = q(0) / q(2) - c.x2(k), dy = q(1) / q(2) - c.y2(k);
        const double tol2 = 4 * (k == 0 ? threshold * threshold : c.offThreshold2);
        if (!(dx * dx + dy * dy <= tol2)) return false;
    }
    return true;
}

bool supportPlane(const std::vector<SiftCorrespondence>& corr, const std::vector<int>& support,
                  double threshold, Eigen::Matrix3d& H, std::vector<int>& off) {
    const int m = (int)support.size();
    if (m < 4) return false;
    std::vector<PointPair> pts;
    for (int i : support) pts.emplace_back(corr[i].x1(0), corr[i].y1(0), corr[i].x2(0), corr[i].y2(0));
    // The four-point solver wants coordinates of order one.
    Normalization t1, t2;
    if (!computeNormalizations(pts.data(), nullptr, m, t1, t2)) return false;
    for (PointPair& q : pts)
        q = PointPair(t1.s * (q(0) - t1.cx), t1.s * (q(1) - t1.cy), t2.s * (q(2) - t2.cx),
                      t2.s * (q(3) - t2.cy));
    const Eigen::Matrix3d T1 = t1.matrix(), T2inverse = t2.matrix().inverse();
    const auto held = [&](const Eigen::Matrix3d& h) {
        int count = 0;
        for (int i : support) count += onPlane(corr[i], h, threshold);
        return count;
    };
    const int samples = (int)std::ceil(std::log(1e-3) / std::log(1 - std::pow(0.5, 4)));
    RNG rng(0x50u + (uint64)m);
    Eigen::Matrix3d G;
    int best = 0;
    for (int s = 0; s < samples; s++) {
        int idx[4];
        drawFourDistinct(rng, m, idx);
        const PointPair quad[4] = {pts[idx[0]], pts[idx[1]], pts[idx[2]], pts[idx[3]]};
        if (homography4pt(quad, G) != 1) continue;
        G = T2inverse * G * T1;
        const int count = held(G);
        if (count > best) {
            best = count;
            H = G;
        }
    }
    if (best < 4) return false;
    // A four-point homography carries the noise of its centres; the fit on all four points of the
    // members it holds holds the plane's other members as well.
    pts.clear();
    for (int i : support)
        if (onPlane(corr[i], H, threshold)) appendPoints(corr[i], pts);
    if (homographyLeastSquares(pts.data(), (int)pts.size(), G) == 1 && held(G) >= best) H = G;
    off.clear();
    for (int i : support)
        if (!onPlane(corr[i], H, threshold)) off.push_back(i);
    return true;
}

bool parallaxModel(const std::vector<SiftCorrespondence>& corr, const Eigen::Matrix3d& H,
                   const std::vector<int>& candidates, int maxPairs, double threshold, Eigen::Matrix3d& F) {
    const double thr2 = threshold * threshold;
    const int pairs = std::min((int)candidates.size(), maxPairs);
    // The line of each candidate's centre: x2, H x1 and e' are collinear.
    std::vector<Eigen::Vector3d> line(pairs);
    for (int j = 0; j < pairs; j++) {
        const SiftCorrespondence& c = corr[candidates[j]];
        line[j] = Eigen::Vector3d(c.x2(0), c.y2(0), 1).cross(H * Eigen::Vector3d(c.x1(0), c.y1(0), 1));
    }
    // The candidates that a model holds.
    const auto held = [&](const Eigen::Matrix3d& model) {
        double f[9];
        rowMajorCoefficients(model, f);
        int count = 0;
        for (int i : candidates) count += consistent(f, corr[i], thr2);
        return count;
    };
    int best = 0;
    Eigen::Matrix3d G;
    for (int a = 0; a < pairs; a++)
        for (int b = a + 1; b < pairs; b++) {
            const Eigen::Vector3d e = line[a].cross(line[b]);
            const double norm = e.norm();
            if (!(norm > 0) || !std::isfinite(norm)) continue;
            G = crossMatrix(e / norm) * H;
            const int count = held(G);
            if (count > best) {
                best = count;
                F = G;
            }
        }
    if (best < 2) return false;
    // The least-squares epipole of all the candidates that F holds, where it holds as many.
    std::vector<PointPair> pts;
    double f[9];
    rowMajorCoefficients(F, f);
    for (int i : candidates)
        if (consistent(f, corr[i], thr2)) appendPoints(corr[i], pts);
    if (fundamentalPlaneParallax(H, pts.data(), (int)pts.size(), G) == 1 && held(G) >= best) F = G;
    F /= F.norm();
    return true;
}

}  // namespace detail
}  // namespace beem
}  // namespace cv

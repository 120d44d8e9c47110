// This file is part of the beem module. See README.md at the top of the repository.
#include "support_degeneracy.hpp"

#include <Eigen/Dense>

#include "normal_matrix.hpp"
#include "precomp.hpp"
#include "random_subsets.hpp"

namespace cv {
namespace beem {
namespace detail {

namespace {

// The centres of a subset, each view moved to its centroid and scaled to unit RMS distance, so that
// the homography's linear systems are well conditioned.
struct NormalizedCentres {
    std::vector<double> x1, y1, x2, y2;
    double scale1 = 1, scale2 = 1;  // pixels to the normalized units of each view
};

NormalizedCentres normalizedCentres(const std::vector<SiftCorrespondence>& corr,
                                    const std::vector<int>& members) {
    NormalizedCentres p;
    const size_t m = members.size();
    p.x1.resize(m);
    p.y1.resize(m);
    p.x2.resize(m);
    p.y2.resize(m);
    double s[4] = {0, 0, 0, 0};
    for (int i : members) {
        s[0] += corr[i].x1(0);
        s[1] += corr[i].y1(0);
        s[2] += corr[i].x2(0);
        s[3] += corr[i].y2(0);
    }
    for (double& v : s) v /= (double)m;
    double d1 = 0, d2 = 0;
    for (size_t j = 0; j < m; j++) {
        const SiftCorrespondence& c = corr[members[j]];
        p.x1[j] = c.x1(0) - s[0];
        p.y1[j] = c.y1(0) - s[1];
        p.x2[j] = c.x2(0) - s[2];
        p.y2[j] = c.y2(0) - s[3];
        d1 += p.x1[j] * p.x1[j] + p.y1[j] * p.y1[j];
        d2 += p.x2[j] * p.x2[j] + p.y2[j] * p.y2[j];
    }
    const double k1 = d1 > 0 ? std::sqrt(m / d1) : 1, k2 = d2 > 0 ? std::sqrt(m / d2) : 1;
    for (size_t j = 0; j < m; j++) {
        p.x1[j] *= k1;
        p.y1[j] *= k1;
        p.x2[j] *= k2;
        p.y2[j] *= k2;
    }
    p.scale1 = k1;
    p.scale2 = k2;
    return p;
}

// The homography through four correspondences (homography4pt); false when they do not determine
// one (three of them on a line in either view).
bool homographyFromFour(const NormalizedCentres& p, const int idx[4], Eigen::Matrix<double, 9, 1>& h) {
    PointPair pairs[4];
    for (int k = 0; k < 4; k++) pairs[k] = PointPair(p.x1[idx[k]], p.y1[idx[k]], p.x2[idx[k]], p.y2[idx[k]]);
    Eigen::Matrix3d H;
    if (homography4pt(pairs, H) != 1) return false;
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++) h(3 * r + c) = H(r, c);
    return h.allFinite();
}

// The least-squares homography of the listed correspondences (DLT: the smallest eigenvector of the
// normal matrix); false with fewer than four.
bool homographyFromMany(const NormalizedCentres& p, const std::vector<int>& idx,
                        Eigen::Matrix<double, 9, 1>& h) {
    if (idx.size() < 4) return false;
    // The rows of point (x, y) -> (u, v) are (a, 0, -u a) and (0, a, -v a) with a = (x, y, 1), so
    // the normal matrix is made of four weighted sums of a a^T (weights 1, -u, -v, u^2 + v^2), six
    // entries each: 24 sums a point instead of two rank-one updates of the 9 x 9 matrix (those were
    // most of a degeneracy assessment at N = 300, 70% inliers with a plane).
    double s[4][6] = {};  // per weight: xx, xy, x, yy, y, 1
    for (int j : idx) {
        const double x = p.x1[j], y = p.y1[j], u = p.x2[j], v = p.y2[j];
        const double a[6] = {x * x, x * y, x, y * y, y, 1.0};
        const double w[4] = {1.0, -u, -v, u * u + v * v};
        for (int k = 0; k < 4; k++)
            for (int e = 0; e < 6; e++) s[k][e] += w[k] * a[e];
    }
    const auto block = [&](int k) {
        Eigen::Matrix3d B;
        B << s[k][0], s[k][1], s[k][2], s[k][1], s[k][3], s[k][4], s[k][2], s[k][4], s[k][5];
        return B;
    };
    Eigen::Matrix<double, 9, 9> M = Eigen::Matrix<double, 9, 9>::Zero();
    M.block<3, 3>(0, 0) = M.block<3, 3>(3, 3) = block(0);
    M.block<3, 3>(0, 6) = block(1);
    M.block<3, 3>(3, 6) = block(2);
    M.block<3, 3>(6, 0) = block(1);
    M.block<3, 3>(6, 3) = block(2);
    M.block<3, 3>(6, 6) = block(3);
    // The smallest eigenvector, as the eight-point fits find theirs (a fraction of the cost of an
    // eigensolver); false when it is not unique.
    return nullSpace(M, 1, &h) && h.allFinite();
}

// Whether h maps correspondence j from view 1 to within sqrt(thr2) of view 2 (normalized units):
// |p - q w|^2 <= thr2 w^2 for w^2 above 1e-24, the distance test without the division by the third
// coordinate w, and without a branch, so that a count over all of them vectorises.
struct HomographyTest {
    double h[9], thr2;
    bool operator()(double x, double y, double u, double v) const {
        const double w = h[6] * x + h[7] * y + h[8];
        const double du = h[0] * x + h[1] * y + h[2] - u * w;
        const double dv = h[3] * x + h[4] * y + h[5] - v * w;
        const double w2 = w * w;
        return du * du + dv * dv <= thr2 * w2 && w2 > 1e-24;
    }
};

HomographyTest homographyTest(const Eigen::Matrix<double, 9, 1>& h, double thr2) {
    HomographyTest t;
    for (int k = 0; k < 9; k++) t.h[k] = h(k);
    t.thr2 = thr2;
    return t;
}

// The number of correspondences that h maps to within the threshold. Only the count of most
// samples matters; the indices are collected (homographyInliers) only for a count that beats the
// best. The count is summed in a double, with which the loop vectorises (an integer sum of the
// comparisons does not): at |S| = 200 the test with the division and a push_back per inlier was 6%
// of a call's time.
size_t homographyInlierCount(const NormalizedCentres& p, const HomographyTest& test) {
    const double *x1 = p.x1.data(), *y1 = p.y1.data(), *x2 = p.x2.data(), *y2 = p.y2.data();
    const int m = (int)p.x1.size();
    double count = 0;
    for (int j = 0; j < m; j++) count += test(x1[j], y1[j], x2[j], y2[j]) ? 1.0 : 0.0;
    return (size_t)count;
}

void homographyInliers(const NormalizedCentres& p, const HomographyTest& test, std::vector<int>& inliers) {
    inliers.clear();
    for (size_t j = 0; j < p.x1.size(); j++)
        if (test(p.x1[j], p.y1[j], p.x2[j], p.y2[j])) inliers.push_back((int)j);
}

// The least-squares homography of the correspondences that @p test holds (listed in @p inliers,
// the caller's buffer), as a test in @p refitted, and how many of them that one holds in @p held;
// false when there is none.
bool refitOnInliers(const NormalizedCentres& p, const HomographyTest& test, double thr2,
                    std::vector<int>& inliers, HomographyTest& refitted, size_t& held) {
    homographyInliers(p, test, inliers);
    Eigen::Matrix<double, 9, 1> h;
    if (!homographyFromMany(p, inliers, h)) return false;
    refitted = homographyTest(h, thr2);
    held = homographyInlierCount(p, refitted);
    return true;
}

// The largest share of the correspondences whose centres lie within thr1 of one line in view 1 and
// within thr2 of one line in view 2 (each through two of them). No four of them determine a
// homography, yet one maps them (the points of one line onto the other), and F is not unique.
double collinearFraction(const NormalizedCentres& p, double thr1, double thr2, double share, RNG& rng) {
    const int m = (int)p.x1.size();
    const int samples = (int)std::ceil(std::log(1e-3) / std::log(1 - share * share));
    int best = 0;
    for (int s = 0; s < samples; s++) {
        const int a = rng.uniform(0, m), b = (a + 1 + rng.uniform(0, m - 1)) % m;
        // Each line as n . x = c with |n| = 1.
        const double n1x = p.y1[b] - p.y1[a], n1y = p.x1[a] - p.x1[b], n2x = p.y2[b] - p.y2[a],
                     n2y = p.x2[a] - p.x2[b];
        const double l1 = std::sqrt(n1x * n1x + n1y * n1y), l2 = std::sqrt(n2x * n2x + n2y * n2y);
        if (!(l1 > 0) || !(l2 > 0)) continue;
        // Summed in a double and without a branch, so that the count vectorises (as the
        // homography count's).
        const double *x1 = p.x1.data(), *y1 = p.y1.data(), *x2 = p.x2.data(), *y2 = p.y2.data();
        const double ax1 = x1[a], ay1 = y1[a], ax2 = x2[a], ay2 = y2[a], e1 = thr1 * l1, e2 = thr2 * l2;
        double count = 0;
        for (int j = 0; j < m; j++)
            count += ((int)(std::abs(n1x * (x1[j] - ax1) + n1y * (y1[j] - ay1)) <= e1) &
                      (int)(std::abs(n2x * (x2[j] - ax2) + n2y * (y2[j] - ay2)) <= e2))
                         ? 1.0
                         : 0.0;
        best = std::max(best, (int)count);
    }
    return (double)best / m;
}

// The k-th smallest of v (from 0; v is reordered): the value std::nth_element gives, by a quickselect
// whose partitions move each element by two stores and a counted step instead of a branch. On
// coordinates in random order nth_element's branches go either way: its three selections of 256
// values (kSubset was 256 then; now at most 128), twice a call, were 7% of a call's time at
// |C| = 250 (70% inliers).
double kthSmallest(std::vector<double>& v, size_t k) {
    double* a = v.data();
    size_t lo = 0, hi = v.size();  // the k-th is in [lo, hi)
    while (hi - lo > 16) {
        const double p0 = a[lo], p1 = a[lo + (hi - lo) / 2], p2 = a[hi - 1];
        const double pivot = std::max(std::min(p0, p1), std::min(std::max(p0, p1), p2));  // median of 3
        size_t less = lo;  // [lo, less) < pivot <= [less, hi)
        for (size_t j = lo; j < hi; j++) {
            const double x = a[j];
            a[j] = a[less];
            a[less] = x;
            less += x < pivot;
        }
        if (k < less) {
            hi = less;
            continue;
        }
        size_t equal = less;  // [less, equal) == pivot < [equal, hi); the pivot is one of them
        for (size_t j = less; j < hi; j++) {
            const double x = a[j];
            a[j] = a[equal];
            a[equal] = x;
            equal += !(pivot < x);
        }
        if (k < equal) return pivot;
        lo = equal;
    }
    std::nth_element(a + lo, a + k, a + hi);
    return a[k];
}

std::vector<int> firstMembers(const std::vector<int>& support, size_t count) {
    return std::vector<int>(support.begin(), support.begin() + std::min(count, support.size()));
}

}  // namespace

constexpr double SupportDegeneracy::kDegenerateShare;
constexpr double SupportDegeneracy::kRegionSpread;
constexpr double SupportDegeneracy::kTwoPlaneShare;
const int SupportDegeneracy::kMinOffPlane;
const int SupportDegeneracy::kSubset;

SupportDegeneracy::SupportDegeneracy(const std::vector<SiftCorrespondence>& corr, double threshold,
                                     std::function<double(int)> pom)
    : corr_(corr), threshold_(threshold), pom_(std::move(pom)), allRadius_(0) {
    std::vector<int> first(std::min(corr.size(), (size_t)kSubset));  // firstMembers of all of C
    for (size_t i = 0; i < first.size(); i++) first[i] = (int)i;
    allRadius_ = regionRadius(first);
}

double SupportDegeneracy::regionRadius(const std::vector<int>& members) const {
    if (members.empty()) return 0;
    std::vector<double> x(members.size()), y(members.size());
    for (size_t j = 0; j < members.size(); j++) {
        x[j] = corr_[members[j]].x1(0);
        y[j] = corr_[members[j]].y1(0);
    }
    const size_t mid = members.size() / 2;
    const double mx = kthSmallest(x, mid), my = kthSmallest(y, mid);
    std::vector<double> d2(members.size());
    for (size_t j = 0; j < members.size(); j++) {
        const double dx = corr_[members[j]].x1(0) - mx, dy = corr_[members[j]].y1(0) - my;
        d2[j] = dx * dx + dy * dy;
    }
    const size_t q = std::min(d2.size() - 1, (size_t)std::ceil(kDegenerateShare * d2.size()) - 1);
    return std::sqrt(kthSmallest(d2, q));
}

double SupportDegeneracy::planarFraction(const std::vector<int>& members, std::vector<int>* off) const {
    const int m = (int)members.size();
    if (off) off->clear();
    if (m < 5) return 1.0;  // four points always lie on a homography
    const NormalizedCentres p = normalizedCentres(corr_, members);
    const double thr = 2 * threshold_ * p.scale2;
    const double thr2 = thr * thr;
    // Samples for a 1/1000 chance of missing a plane that holds kDegenerateShare of the members.
    const double allPlanar = std::pow(kDegenerateShare, 4);
    const int samples = (int)std::ceil(std::log(1e-3) / std::log(1 - allPlanar));
    const size_t enough = (size_t)std::ceil(kDegenerateShare * m);
    // The least count worth a least-squares refit: half of kTwoPlaneShare, the smallest share that
    // decides anything. That a refit does not raise a smaller count to a verdict is measured, not
    // certain: the worst four-point fit of a plane seen (below) held three quarters of its plane,
    // and below 17 members four points always reach the bound. In a scene without a plane no
    // homography comes near it, and the refits of its samples were 40% of an assessment: with this
    // bound, 4.2% fewer instructions a call at N = 300, 70% inliers (1.7% at N = 1000), and on the
    // training sets of beem_search_training the same successes (18140, with twins 18108), at a
    // bound of 0.4 as well. Below it the homography's share is that of a four-point fit, and so is
    // the plane that the members off it are counted from when a line holds half of them or more.
    const size_t refitWorthy = std::max<size_t>(1, (size_t)std::ceil(0.5 * kTwoPlaneShare * m));
    RNG rng(0x48u + (uint64)m);
    std::vector<int> inliers;
    inliers.reserve(m);
    size_t best = 0;
    HomographyTest plane{};  // the best homography's test, for the members off it
    for (int s = 0; s < samples && best < enough; s++) {
        int idx[4];
        drawFourDistinct(rng, m, idx);
        Eigen::Matrix<double, 9, 1> h;
        if (!homographyFromFour(p, idx, h)) continue;
        const HomographyTest test = homographyTest(h, thr2);
        const size_t count = homographyInlierCount(p, test);
        if (count <= best) continue;
        best = count;
        plane = test;
        // A four-point homography carries the noise of its points; the fit on all its inliers
        // holds the plane's other members as well; refitted from refitWorthy members up.
        HomographyTest refitted;
        size_t held;
        if (count >= refitWorthy && refitOnInliers(p, test, thr2, inliers, refitted, held)) {
            if (held >= best) plane = refitted;
            best = std::max(best, held);
        }
    }
    // The best of them (from refitWorthy members up) is fitted again on its inliers while that
    // holds more: once only, it missed the plane of an all-planar S_best in 2 of 100 searches
    // (N = 600, 40% inliers, scene seeds 900000-900099: a sample of four close points, whose fit
    // held three quarters of the plane); fitted again until it holds no more, in none.
    HomographyTest refitted;
    size_t held;
    while (best >= refitWorthy && best < (size_t)m &&
           refitOnInliers(p, plane, thr2, inliers, refitted, held) && held > best) {
        best = held;
        plane = refitted;
    }
    if (off && best > 0) {
        off->reserve((size_t)m);
        for (int j = 0; j < m; j++)
            if (!plane(p.x1[j], p.y1[j], p.x2[j], p.y2[j])) off->push_back(members[j]);
    }
    const double onALine = collinearFraction(p, 2 * threshold_ * p.scale1, thr, kDegenerateShare, rng);
    return std::max((double)best / m, onALine);
}

SupportShape SupportDegeneracy::assess(const std::vector<int>& support) const {
    // Exploitation tests the set it settles on, and the search then tests S_best, most often that
    // same set: the second answer is the first.
    if (assessed_ && support == lastSupport_) return lastShape_;
    SupportShape shape;
    const std::vector<int> members = firstMembers(support, kSubset);
    std::vector<int> off;
    shape.planarFraction = planarFraction(members, &off);
    shape.spread = allRadius_ > 0 ? regionRadius(members) / allRadius_ : 1.0;
    const double offPlane = (1 - shape.planarFraction) * (double)support.size();
    // The members off the plane are no more than chance gives a wrong model (their P_om below 1):
    // members that no chance model could have pin F down themselves.
    const auto chanceOffPlane = [&] { return !(pom_ && pom_((int)offPlane) >= 1.0); };
    const bool planar = shape.planarFraction >= kDegenerateShare && chanceOffPlane();
    shape.degenerate = planar || offPlane < kMinOffPlane || shape.spread < kRegionSpread;
    // The members off a plane that holds half of S_best or more: on a second plane of five of them
    // or more? Any four lie on a homography, and at eight members off the plane half of them always
    // did: at the benchmark's N = 300, 10% inlier, dominant-plane cell, whose right S_best has
    // 8-9 members off the plane at random depths, that cost 10% more instructions a call on the
    // benchmark's scenes and 18% on seeds 300000-300049; with five, 0% and 12% (6 of those 50
    // calls have five of the nine on a homography). The training sets gave 18086 successes both
    // ways. And, as for the planar rule, only while the members off the plane are no more than
    // chance gives (tested first: it decides without the second plane's samples).
    if (!shape.degenerate && shape.planarFraction >= kTwoPlaneShare && off.size() >= 5 && chanceOffPlane()) {
        const double second = planarFraction(off, nullptr);
        shape.twoPlanes = second >= kTwoPlaneShare && second * (double)off.size() >= 5 - 1e-9;
    }
    assessed_ = true;
    lastSupport_ = support;
    lastShape_ = shape;
    return shape;
}

}  // namespace detail
}  // namespace beem
}  // namespace cv

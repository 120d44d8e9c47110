// This file is part of the beem module. See README.md at the top of the repository.
//
// The solvers that the final refinement tries on small supports: the seven-point algorithm on
// n >= 7 pairs (fundamentalPencil: the rank-2 members of the two-dimensional least-squares null
// space), and plane and parallax (the homographies, and F = [e']_x H); and the eight-point fit of a
// support that the refinement takes from the search's moments (SupportMoments::ownFit).
#include "test_precomp.hpp"

// The solvers are internal to the library (their symbols are hidden): their sources are compiled
// into the test.
#include <Eigen/SVD>

#include "../src/fundamental_8pt.cpp"
#include "../src/fundamental_pencil.cpp"
#include "../src/fundamental_plane_parallax.cpp"
#include "../src/homography_solvers.cpp"
#include "../src/null_space.cpp"
#include "../src/plane_parallax.cpp"
#include "../src/support_moments.cpp"

namespace opencv_test {
namespace {

using beem::detail::fundamentalPencil;
using beem::detail::fundamentalPlaneParallax;
using beem::detail::homography4pt;
using beem::detail::homographyLeastSquares;
using beem::detail::PointPair;

// A random calibrated rig's F (x2^T F x1 = 0) and n projections of points in front of it, the
// first @p offPlane of them anywhere in depth and the rest on one plane; @p sigma px of noise.
Matx33d makeRig(RNG& rng, int n, int offPlane, double sigma, std::vector<PointPair>& pairs) {
    const Matx33d K(600, 0, 320, 0, 600, 240, 0, 0, 1);
    Matx33d R;
    Rodrigues(Vec3d(rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2)), R);
    const Vec3d t(rng.uniform(-1.0, 1.0), rng.uniform(-0.3, 0.3), rng.uniform(-0.2, 0.2));
    const Matx33d tx(0, -t[2], t[1], t[2], 0, -t[0], -t[1], t[0], 0);
    Matx33d F = K.inv().t() * tx * R * K.inv();
    pairs.resize(n);
    for (int i = 0; i < n; i++) {
        const double x = rng.uniform(-3.0, 3.0), y = rng.uniform(-2.0, 2.0);
        const double z = i < offPlane ? rng.uniform(5.0, 10.0) : 7.0 + 0.2 * x - 0.1 * y;
        const Vec3d X(x, y, z), a = K * X, b = K * (R * X + t);
        pairs[i] << a[0] / a[2] + rng.gaussian(sigma), a[1] / a[2] + rng.gaussian(sigma),
            b[0] / b[2] + rng.gaussian(sigma), b[1] / b[2] + rng.gaussian(sigma);
    }
    return F * (1.0 / cv::norm(F));
}

// The smallest singular value over the largest: 0 for rank 2, whatever the scale of the entries (a
// determinant of a unit-norm F in pixels is small for any F).
double rankDeficiency(const Eigen::Matrix3d& F) {
    const Eigen::Vector3d s = Eigen::JacobiSVD<Eigen::Matrix3d>(F).singularValues();
    return s(2) / s(0);
}

double distanceUpToScale(const Eigen::Matrix3d& A, const Matx33d& B) {
    Matx33d a;
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++) a(r, c) = A(r, c);
    a *= 1.0 / cv::norm(a);
    const Matx33d b = B * (1.0 / cv::norm(B));
    return std::min(cv::norm(a - b), cv::norm(a + b));
}

TEST(BEEM_Solvers, pencil_has_the_true_F_among_its_solutions_on_exact_points) {
    RNG rng(41);
    for (int trial = 0; trial < 30; trial++) {
        std::vector<PointPair> pairs;
        const int n = 7 + trial;
        const Matx33d F = makeRig(rng, n, n, 0.0, pairs);
        Eigen::Matrix3d solutions[3];
        const int count = fundamentalPencil(pairs.data(), n, solutions);
        ASSERT_GE(count, 1) << "n " << n;
        ASSERT_LE(count, 3);
        double best = 1e9;
        for (int k = 0; k < count; k++) {
            best = std::min(best, distanceUpToScale(solutions[k], F));
            EXPECT_LT(rankDeficiency(solutions[k]), 1e-9) << "n " << n;
            EXPECT_NEAR(1.0, solutions[k].norm(), 1e-12);
        }
        EXPECT_LT(best, 1e-6) << "n " << n;
    }
}

TEST(BEEM_Solvers, pencil_is_of_the_two_smallest_singular_vectors_on_noisy_near_planar_points) {
    // Every solution is of rank 2 and, in the normalized frame, a combination of the design
    // matrix's two right singular vectors of least singular value (computed here by SVD).
    RNG rng(42);
    const int trials = 30;
    int solved = 0;
    for (int trial = 0; trial < trials; trial++) {
        std::vector<PointPair> pairs;
        const int n = 12 + trial, offPlane = 1 + trial % 3;
        makeRig(rng, n, offPlane, 0.3, pairs);
        Eigen::Matrix3d solutions[3];
        const int count = fundamentalPencil(pairs.data(), n, solutions);
        if (count == 0) continue;
        solved++;
        // The solver's normalization of each view (the subspace depends on it): centroid at 0, RMS
        // distance sqrt(2).
        Matx33d T[2];
        for (int v = 0; v < 2; v++) {
            double cx = 0, cy = 0, d2 = 0;
            for (const PointPair& p : pairs) {
                cx += p(2 * v) / n;
                cy += p(2 * v + 1) / n;
            }
            for (const PointPair& p : pairs) {
                const double dx = p(2 * v) - cx, dy = p(2 * v + 1) - cy;
                d2 += (dx * dx + dy * dy) / n;
            }
            const double s = std::sqrt(2.0 / d2);
            T[v] = Matx33d(s, 0, -s * cx, 0, s, -s * cy, 0, 0, 1);
        }
        Mat A(n, 9, CV_64F);
        for (int i = 0; i < n; i++) {
            const Vec3d a = T[0] * Vec3d(pairs[i](0), pairs[i](1), 1),
                        b = T[1] * Vec3d(pairs[i](2), pairs[i](3), 1);
            for (int r = 0; r < 3; r++)
                for (int c = 0; c < 3; c++) A.at<double>(i, 3 * r + c) = b[r] * a[c];
        }
        Mat w, u, vt;
        SVD::compute(A, w, u, vt, SVD::FULL_UV);
        ASSERT_EQ(9, vt.rows);
        for (int k = 0; k < count; k++) {
            EXPECT_LT(rankDeficiency(solutions[k]), 1e-9) << "trial " << trial;
            // Back to the normalized frame, Fn = T2^-T F T1^-1 at unit norm: its part outside the
            // span of the last two rows of vt.
            Matx33d Fk;
            for (int r = 0; r < 3; r++)
                for (int c = 0; c < 3; c++) Fk(r, c) = solutions[k](r, c);
            Matx33d Fn = T[1].inv().t() * Fk * T[0].inv();
            Fn *= 1.0 / cv::norm(Fn);
            const Mat f = Mat(Fn).reshape(1, 9);
            Mat rest = f.clone();
            for (int j = 7; j < 9; j++) rest -= vt.row(j).t() * vt.row(j).dot(f.t());
            EXPECT_LT(cv::norm(rest), 1e-6) << "trial " << trial << ", solution " << k;
        }
    }
    // The cubic has a real root whenever the pencil is found: every trial has a solution.
    EXPECT_EQ(trials, solved);
}

// Distance in view 2 between H x1 and x2 of pair p.
double transferError(const Eigen::Matrix3d& H, const PointPair& p) {
    const Eigen::Vector3d q = H * Eigen::Vector3d(p(0), p(1), 1);
    return std::hypot(q(0) / q(2) - p(2), q(1) / q(2) - p(3));
}

TEST(BEEM_Solvers, homographies_map_the_plane_on_exact_points) {
    RNG rng(43);
    for (int trial = 0; trial < 30; trial++) {
        std::vector<PointPair> pairs;
        const int n = 4 + trial;
        makeRig(rng, n, 0, 0.0, pairs);  // all on the plane
        Eigen::Matrix3d H;
        ASSERT_EQ(1, homographyLeastSquares(pairs.data(), n, H)) << "n " << n;
        EXPECT_NEAR(1.0, H.norm(), 1e-12);
        for (const PointPair& p : pairs) EXPECT_LT(transferError(H, p), 1e-6) << "n " << n;
        // The four-point solver wants coordinates of order one: pixels / 640.
        PointPair quad[4];
        for (int k = 0; k < 4; k++) quad[k] = pairs[k] / 640.0;
        Eigen::Matrix3d G;
        ASSERT_EQ(1, homography4pt(quad, G));
        for (const PointPair& p : pairs) EXPECT_LT(640.0 * transferError(G, p / 640.0), 1e-6) << "n " << n;
    }
}

TEST(BEEM_Solvers, homographies_reject_what_does_not_fix_one) {
    std::vector<PointPair> line(6);
    for (int i = 0; i < 6; i++) line[i] << 100 + 10 * i, 50 + 5 * i, 80 + 12 * i, 40 + 3 * i;  // collinear
    Eigen::Matrix3d H;
    EXPECT_EQ(0, homographyLeastSquares(line.data(), 6, H));
    EXPECT_EQ(0, homographyLeastSquares(line.data(), 3, H));  // fewer than four
    PointPair quad[4];
    for (int k = 0; k < 4; k++) quad[k] = line[k] / 640.0;
    EXPECT_EQ(0, homography4pt(quad, H));
}

TEST(BEEM_Solvers, plane_and_parallax_gives_the_true_F_on_exact_points) {
    RNG rng(44);
    for (int trial = 0; trial < 30; trial++) {
        std::vector<PointPair> pairs;
        const int offPlane = 2 + trial % 4, n = offPlane + 6 + trial;
        const Matx33d F = makeRig(rng, n, offPlane, 0.0, pairs);
        Eigen::Matrix3d H, G;
        ASSERT_EQ(1, homographyLeastSquares(pairs.data() + offPlane, n - offPlane, H));
        ASSERT_EQ(1, fundamentalPlaneParallax(H, pairs.data(), offPlane, G)) << "trial " << trial;
        EXPECT_LT(distanceUpToScale(G, F), 1e-6) << "trial " << trial;
        EXPECT_LT(rankDeficiency(G), 1e-9) << "trial " << trial;
        EXPECT_NEAR(1.0, G.norm(), 1e-12);
    }
}

TEST(BEEM_Solvers, plane_and_parallax_holds_the_plane_whatever_the_pairs_off_it) {
    // F = [e']_x H holds every pair that H maps, for any e': wrong pairs off the plane give a wrong
    // F, but not one that loses the plane. One pair, or copies of it, do not fix e'.
    RNG rng(45);
    for (int trial = 0; trial < 30; trial++) {
        std::vector<PointPair> pairs;
        const int n = 20;
        makeRig(rng, n, 0, 0.0, pairs);
        Eigen::Matrix3d H, G;
        ASSERT_EQ(1, homographyLeastSquares(pairs.data(), n, H));
        std::vector<PointPair> wrong(3);
        for (PointPair& p : wrong)
            p << rng.uniform(0., 640.), rng.uniform(0., 480.), rng.uniform(0., 640.), rng.uniform(0., 480.);
        ASSERT_EQ(1, fundamentalPlaneParallax(H, wrong.data(), 3, G));
        EXPECT_LT(rankDeficiency(G), 1e-9);
        for (const PointPair& p : pairs) {
            double g;
            const double r = beem::detail::epipolarResidual(G, p(0), p(1), p(2), p(3), g);
            EXPECT_LT(std::abs(r) / std::sqrt(g), 1e-6) << "trial " << trial;
        }
        EXPECT_EQ(0, fundamentalPlaneParallax(H, wrong.data(), 1, G));
    }
}

TEST(BEEM_Solvers, plane_and_parallax_rejects_lines_that_do_not_meet_in_one_point) {
    // Two distinct pairs whose lines x2 x H x1 are one line (both on y = 100 with H = I): e' is
    // anywhere on it.
    const Eigen::Matrix3d H = Eigen::Matrix3d::Identity();
    PointPair pairs[2];
    pairs[0] << 100, 100, 150, 100;
    pairs[1] << 200, 100, 320, 100;
    Eigen::Matrix3d G;
    EXPECT_EQ(0, fundamentalPlaneParallax(H, pairs, 2, G));
    pairs[1] << 200, 120, 320, 140;  // off that line: the lines meet
    EXPECT_EQ(1, fundamentalPlaneParallax(H, pairs, 2, G));
}

// A correspondence whose four points are its centre (no size), as the scorer's point
// correspondences are.
beem::detail::SiftCorrespondence pointCorrespondence(const PointPair& p, double threshold) {
    beem::detail::SiftCorrespondence c;
    c.v1.x = p(0);
    c.v1.y = p(1);
    c.v2.x = p(2);
    c.v2.y = p(3);
    c.offThreshold2 = threshold * threshold;
    return c;
}

TEST(BEEM_Solvers, support_plane_and_parallax_model_find_the_plane_and_the_true_F) {
    // A support of 12 members on the plane and 5 off it, on exact points: supportPlane holds the 12.
    // With the plane's homography and the members off it alone as candidates, the model is the
    // true F. With 8 wrong matches
    // among them it is the F of the pair whose epipole most candidates agree with: it holds the
    // plane and at least as many candidates as the true F (these point correspondences have only
    // their centres to test, so a wrong epipole can gather as many).
    RNG rng(46);
    const double threshold = 1.5, thr2 = threshold * threshold;
    int solved = 0;
    const int trials = 20;
    for (int trial = 0; trial < trials; trial++) {
        std::vector<PointPair> pairs;
        const int offPlane = 5, n = offPlane + 12;
        const Matx33d F = makeRig(rng, n, offPlane, 0.0, pairs);
        Eigen::Matrix3d trueF;
        for (int r = 0; r < 3; r++)
            for (int c = 0; c < 3; c++) trueF(r, c) = F(r, c);
        std::vector<beem::detail::SiftCorrespondence> corr;
        for (const PointPair& p : pairs) corr.push_back(pointCorrespondence(p, threshold));
        for (int k = 0; k < 8; k++) {
            PointPair w;
            w << rng.uniform(0., 640.), rng.uniform(0., 480.), rng.uniform(0., 640.), rng.uniform(0., 480.);
            corr.push_back(pointCorrespondence(w, threshold));
        }
        std::vector<int> support(n);
        for (int i = 0; i < n; i++) support[i] = i;
        Eigen::Matrix3d H;
        std::vector<int> offSupport;
        ASSERT_TRUE(beem::detail::supportPlane(corr, support, threshold, H, offSupport)) << "trial " << trial;
        for (int i = offPlane; i < n; i++) EXPECT_TRUE(beem::detail::onPlane(corr[i], H, threshold)) << i;
        // The members off the plane are the support's that H does not hold, the plane's none of them.
        for (int i : offSupport) {
            EXPECT_LT(i, offPlane) << "trial " << trial;
            EXPECT_FALSE(beem::detail::onPlane(corr[i], H, threshold)) << i;
        }
        // supportPlane's H is refitted on every member within twice the threshold, those of small
        // parallax too; the epipoles are tested on the plane's own homography.
        ASSERT_EQ(1, homographyLeastSquares(pairs.data() + offPlane, n - offPlane, H));
        // Points off the plane that H maps within twice the threshold stay among the plane's members.
        std::vector<int> off, candidates;
        for (int i = 0; i < (int)corr.size(); i++) {
            if (beem::detail::onPlane(corr[i], H, threshold)) continue;
            candidates.push_back(i);
            if (i < offPlane) off.push_back(i);
        }
        if (off.size() < 2) continue;
        solved++;
        const auto held = [&](const Eigen::Matrix3d& f, int i) {
            const beem::detail::SiftCorrespondence& c = corr[i];
            return beem::detail::withinSampson(f, c.x1(0), c.y1(0), c.x2(0), c.y2(0), thr2);
        };
        Eigen::Matrix3d G;
        ASSERT_TRUE(beem::detail::parallaxModel(corr, H, off, (int)off.size(), threshold, G));
        EXPECT_LT(distanceUpToScale(G, F), 1e-6) << "trial " << trial;
        ASSERT_TRUE(beem::detail::parallaxModel(corr, H, candidates, (int)candidates.size(), threshold, G));
        EXPECT_LT(rankDeficiency(G), 1e-9);
        int heldByG = 0, heldByTrue = 0;
        for (int i : candidates) {
            heldByG += held(G, i);
            heldByTrue += held(trueF, i);
        }
        EXPECT_GE(heldByG, heldByTrue) << "trial " << trial;
        for (int i = offPlane; i < n; i++)
            EXPECT_TRUE(held(G, i)) << "trial " << trial << ", plane member " << i;
    }
    EXPECT_GE(solved, trials / 2) << "too few rigs with two points off the plane for the test to tell";
}

TEST(BEEM_Solvers, support_moments_fit_is_the_eight_point_fit_of_the_set_they_moved_to) {
    // The moments start from one set and move to another that shares part of it (as exploitation's
    // re-fits do); their own fit is then the normalized eight-point fit on the centres of the second
    // set, though the sums were taken in the first set's normalization. On 1 px noise the algebraic
    // least squares depends on the normalization: the fit in the first set's frame is further off,
    // which the second check shows (so that the first can tell the two apart).
    RNG rng(47);
    const double threshold = 1.5;
    for (int trial = 0; trial < 10; trial++) {
        std::vector<PointPair> pairs;
        makeRig(rng, 200, 200, 1.0, pairs);
        std::vector<beem::detail::SiftCorrespondence> corr;
        for (const PointPair& p : pairs) corr.push_back(pointCorrespondence(p, threshold));
        // The first set a cluster (the points with x1 below its median), the second a random half of
        // all, with some of the first.
        std::vector<int> first, second, all(200);
        for (int i = 0; i < 200; i++) all[i] = i;
        std::vector<double> xs;
        for (const PointPair& p : pairs) xs.push_back(p[0]);
        std::nth_element(xs.begin(), xs.begin() + 100, xs.end());
        for (int i = 0; i < 200; i++) {
            if (pairs[i][0] < xs[100]) first.push_back(i);
            if (rng.uniform(0.0, 1.0) < 0.5) second.push_back(i);
        }
        beem::detail::SupportMoments moments;
        moments.reset(corr, first);
        moments.moveTo(corr, second);
        ASSERT_TRUE(moments.valid());
        beem::detail::CentresFit own;
        Eigen::Matrix3d direct, inFirstFrame;
        ASSERT_EQ(1, moments.ownFit(own)) << "trial " << trial;
        std::vector<PointPair> centres;
        for (int i : second) centres.push_back(pairs[i]);
        ASSERT_EQ(1,
                  beem::detail::fundamental8pt(centres.data(), nullptr, (int)centres.size(), true, direct));
        ASSERT_EQ(1,
                  beem::detail::fundamentalFromNormalMatrix(moments.normalMatrix(), moments.normalization1(),
                                                            moments.normalization2(), true, inFirstFrame));
        Matx33d d;
        for (int r = 0; r < 3; r++)
            for (int c = 0; c < 3; c++) d(r, c) = direct(r, c);
        EXPECT_LT(distanceUpToScale(own.F, d), 1e-9) << "trial " << trial;
        EXPECT_GT(distanceUpToScale(inFirstFrame, d), 1e-6) << "trial " << trial;
        EXPECT_LT(rankDeficiency(own.F), 1e-9);
        // And the normalization is the second set's own (Hartley's), as fundamental8pt's.
        beem::detail::Normalization t1, t2;
        ASSERT_TRUE(
            beem::detail::computeNormalizations(centres.data(), nullptr, (int)centres.size(), t1, t2));
        EXPECT_NEAR(t1.cx, own.t1.cx, 1e-9);
        EXPECT_NEAR(t1.cy, own.t1.cy, 1e-9);
        EXPECT_NEAR(t1.s, own.t1.s, 1e-12);
        EXPECT_NEAR(t2.cx, own.t2.cx, 1e-9);
        EXPECT_NEAR(t2.cy, own.t2.cy, 1e-9);
        EXPECT_NEAR(t2.s, own.t2.s, 1e-12);
    }
}

}  // namespace
}  // namespace opencv_test

// This file is part of the beem module. See README.md at the top of the repository.
#include "test_precomp.hpp"

namespace opencv_test {
namespace {

// A calibrated two-view rig and its F, x2^T F x1 = 0.
struct Rig {
    Matx33d K = Matx33d(600, 0, 320, 0, 600, 240, 0, 0, 1);
    Matx33d R;
    Vec3d t;
    Matx33d F;
    explicit Rig(RNG& rng) {
        Vec3d rvec(rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2));
        Rodrigues(rvec, R);
        t = Vec3d(rng.uniform(-1.0, 1.0), rng.uniform(-0.3, 0.3), rng.uniform(-0.2, 0.2));
        const Matx33d tx(0, -t[2], t[1], t[2], 0, -t[0], -t[1], t[0], 0);
        F = K.inv().t() * tx * R * K.inv();
        F *= 1.0 / cv::norm(F);
    }
    void project(const Vec3d& X, Point2d& x1, Point2d& x2) const {
        const Vec3d a = K * X, b = K * (R * X + t);
        x1 = Point2d(a[0] / a[2], a[1] / a[2]);
        x2 = Point2d(b[0] / b[2], b[1] / b[2]);
    }
};

double distanceUpToScale(const Matx33d& A, const Matx33d& B) {
    const Matx33d a = A * (1.0 / cv::norm(A)), b = B * (1.0 / cv::norm(B));
    return std::min(cv::norm(a - b), cv::norm(a + b));
}

// Gaussian noise of @p sigma px on every coordinate.
void addNoise(RNG& rng, double sigma, std::vector<Point2d>& p1, std::vector<Point2d>& p2) {
    for (size_t i = 0; i < p1.size(); i++) {
        p1[i] += Point2d(rng.gaussian(sigma), rng.gaussian(sigma));
        p2[i] += Point2d(rng.gaussian(sigma), rng.gaussian(sigma));
    }
}

void makePoints(const Rig& rig, RNG& rng, int n, std::vector<Point2d>& p1, std::vector<Point2d>& p2) {
    p1.resize(n);
    p2.resize(n);
    for (int i = 0; i < n; i++)
        rig.project(Vec3d(rng.uniform(-3.0, 3.0), rng.uniform(-2.0, 2.0), rng.uniform(5.0, 10.0)), p1[i],
                    p2[i]);
}

TEST(BEEM_Solvers, eight_point_recovers_F_from_noise_free_points) {
    RNG rng(11);
    for (int trial = 0; trial < 20; trial++) {
        Rig rig(rng);
        for (int n : {8, 30}) {
            std::vector<Point2d> p1, p2;
            makePoints(rig, rng, n, p1, p2);
            for (bool rank2 : {false, true}) {
                Matx33d F;
                ASSERT_EQ(1, fundamentalFromEightPoints(p1, p2, rank2, F));
                EXPECT_LT(distanceUpToScale(F, rig.F), 1e-6) << "n=" << n << " rank2=" << rank2;
                if (rank2) {
                    EXPECT_LT(std::abs(determinant(F)), 1e-12);
                }
            }
        }
    }
}

// Hartley's normalization (RMS distance sqrt(2), as the solver's) of one view.
Matx33d hartleyNormalization(const std::vector<Point2d>& p) {
    const double n = (double)p.size();
    Point2d c(0, 0);
    for (const Point2d& q : p) c += q * (1.0 / n);
    double meanSquare = 0;
    for (const Point2d& q : p) meanSquare += (q - c).dot(q - c) / n;
    const double s = std::sqrt(2.0 / meanSquare);
    return Matx33d(s, 0, -s * c.x, 0, s, -s * c.y, 0, 0, 1);
}

// The n x 9 design matrix of x2^T F x1 = 0 on the normalized points.
Mat designMatrix(const std::vector<Point2d>& p1, const std::vector<Point2d>& p2, const Matx33d T[2]) {
    Mat A((int)p1.size(), 9, CV_64F);
    for (int i = 0; i < A.rows; i++) {
        const Vec3d a = T[0] * Vec3d(p1[i].x, p1[i].y, 1), b = T[1] * Vec3d(p2[i].x, p2[i].y, 1);
        const double row[9] = {b[0] * a[0], b[0] * a[1], b[0], b[1] * a[0], b[1] * a[1], b[1], a[0], a[1], 1};
        for (int k = 0; k < 9; k++) A.at<double>(i, k) = row[k];
    }
    return A;
}

TEST(BEEM_Solvers, eight_point_is_the_least_squares_solution_on_noisy_points) {
    // Reference: the smallest right singular vector of the normalized design matrix (cv::SVD),
    // without the rank-2 constraint, denormalized.
    RNG rng(21);
    for (int trial = 0; trial < 30; trial++) {
        Rig rig(rng);
        const int n = 8 + trial % 20;
        std::vector<Point2d> p1, p2;
        makePoints(rig, rng, n, p1, p2);
        addNoise(rng, 1.0, p1, p2);
        const Matx33d T[2] = {hartleyNormalization(p1), hartleyNormalization(p2)};
        Mat f;
        SVD::solveZ(designMatrix(p1, p2, T), f);
        const Matx33d reference = T[1].t() * Matx33d((double*)f.data) * T[0];
        Matx33d F;
        ASSERT_EQ(1, fundamentalFromEightPoints(p1, p2, false, F));
        EXPECT_LT(distanceUpToScale(F, reference), 1e-6) << "n=" << n;
    }
}

TEST(BEEM_Solvers, eight_point_reaches_the_smallest_singular_value_on_nearly_planar_points) {
    // Most points on one plane leave several small singular values close together: the solution
    // vector is then ill-conditioned, but its residual must still be the smallest one, sigma_min.
    RNG rng(33);
    for (int trial = 0; trial < 30; trial++) {
        Rig rig(rng);
        const int n = 12 + trial % 30, offPlane = 1 + trial % 3;
        std::vector<Point2d> p1(n), p2(n);
        for (int i = 0; i < n; i++) {
            const double x = rng.uniform(-3.0, 3.0), y = rng.uniform(-2.0, 2.0);
            const double z = i < offPlane ? rng.uniform(5.0, 10.0) : 7.0 + 0.2 * x;
            rig.project(Vec3d(x, y, z), p1[i], p2[i]);
            p1[i] += Point2d(rng.gaussian(0.3), rng.gaussian(0.3));
            p2[i] += Point2d(rng.gaussian(0.3), rng.gaussian(0.3));
        }
        const Matx33d T[2] = {hartleyNormalization(p1), hartleyNormalization(p2)};
        const Mat A = designMatrix(p1, p2, T);
        Mat w, u, vt;
        SVD::compute(A, w, u, vt, SVD::FULL_UV);
        const double sigmaMin = w.rows == 9 ? w.at<double>(8) : 0.0;
        Matx33d F;
        ASSERT_EQ(1, fundamentalFromEightPoints(p1, p2, false, F)) << "trial " << trial;
        // Back to the normalized coordinates of the design matrix: Fn = T2^-T F T1^-1.
        const Matx33d Fn = T[1].inv().t() * F * T[0].inv();
        Mat f = Mat(Fn).reshape(1, 9).clone();
        f /= cv::norm(f);
        const double residual = cv::norm(A * f);
        EXPECT_LE(residual, sigmaMin * (1 + 1e-6) + 1e-12)
            << "trial " << trial << ", sigma_min " << sigmaMin << ", next " << w.at<double>(7);
    }
}

TEST(BEEM_Solvers, rank2_constraint_is_the_closest_rank2_matrix_in_normalized_coordinates) {
    // Reference: the linear solution in normalized coordinates with its smallest singular value
    // zeroed by cv::SVD, then denormalized.
    RNG rng(44);
    for (int trial = 0; trial < 40; trial++) {
        Rig rig(rng);
        const int n = 8 + trial % 30;
        std::vector<Point2d> p1, p2;
        makePoints(rig, rng, n, p1, p2);
        const double noise = trial % 4 == 0 ? 0.0 : 0.5 * (trial % 4);
        addNoise(rng, noise, p1, p2);
        Matx33d linear, rank2;
        ASSERT_EQ(1, fundamentalFromEightPoints(p1, p2, false, linear));
        ASSERT_EQ(1, fundamentalFromEightPoints(p1, p2, true, rank2));
        const Matx33d T[2] = {hartleyNormalization(p1), hartleyNormalization(p2)};
        Mat w, u, vt;
        SVD::compute(Mat(T[1].inv().t() * linear * T[0].inv()), w, u, vt);
        w.at<double>(2) = 0;
        const Matx33d reference = T[1].t() * Matx33d(Mat(u * Mat::diag(w) * vt)) * T[0];
        EXPECT_LT(distanceUpToScale(rank2, reference), 1e-7) << "trial " << trial << ", noise " << noise;
        EXPECT_LT(std::abs(cv::determinant(rank2 * (1.0 / cv::norm(rank2)))), 1e-9) << "trial " << trial;
    }
}

TEST(BEEM_Solvers, eight_point_rejects_a_two_dimensional_null_space) {
    // Eight pairs of which two are the same: seven equations, a pencil of solutions, no unique F.
    RNG rng(8);
    for (int trial = 0; trial < 10; trial++) {
        Rig rig(rng);
        std::vector<Point2d> p1, p2;
        makePoints(rig, rng, 7, p1, p2);
        p1.push_back(p1[trial % 7]);
        p2.push_back(p2[trial % 7]);
        Matx33d F;
        EXPECT_EQ(0, fundamentalFromEightPoints(p1, p2, false, F)) << "trial " << trial;
        // The same seven points and an eighth one in general position do have a unique solution.
        std::vector<Point2d> q1, q2;
        makePoints(rig, rng, 1, q1, q2);
        p1.back() = q1[0];
        p2.back() = q2[0];
        EXPECT_EQ(1, fundamentalFromEightPoints(p1, p2, false, F)) << "trial " << trial;
    }
}

TEST(BEEM_Solvers, eight_point_rejects_degenerate_input) {
    std::vector<Point2d> p1(8, Point2d(10, 20)), p2(8, Point2d(30, 40));
    Matx33d F;
    EXPECT_EQ(0, fundamentalFromEightPoints(p1, p2, true, F));
    p1.resize(7);
    p2.resize(7);
    EXPECT_EQ(0, fundamentalFromEightPoints(p1, p2, true, F));
}

TEST(BEEM_Solvers, seven_point_has_the_true_F_among_its_solutions) {
    RNG rng(12);
    for (int trial = 0; trial < 20; trial++) {
        Rig rig(rng);
        std::vector<Point2d> p1, p2;
        makePoints(rig, rng, 7, p1, p2);
        std::vector<Matx33d> Fs;
        const int count = fundamentalFromSevenPoints(p1, p2, Fs);
        ASSERT_GE(count, 1);
        ASSERT_LE(count, 3);
        double best = 1e9;
        for (const Matx33d& F : Fs) {
            best = std::min(best, distanceUpToScale(F, rig.F));
            EXPECT_LT(std::abs(determinant(F * (1.0 / cv::norm(F)))), 1e-9);
            for (int i = 0; i < 7; i++) EXPECT_LT(sampsonDistance(F, p1[i], p2[i]), 1e-6);
        }
        EXPECT_LT(best, 1e-6);
    }
}

TEST(BEEM_Solvers, two_homographies_give_F) {
    // Four points on each of two planes, each set mapped by its plane's homography: the 2-SIFT
    // principle (two region matches determine F).
    RNG rng(13);
    for (int trial = 0; trial < 10; trial++) {
        Rig rig(rng);
        std::vector<Point2d> p1, p2;
        for (int plane = 0; plane < 2; plane++) {
            const Vec3d centre(rng.uniform(-2.0, 2.0), rng.uniform(-1.5, 1.5), rng.uniform(5.0, 9.0));
            Vec3d nrm(rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), -1);
            nrm *= 1.0 / cv::norm(nrm);
            Vec3d u = nrm.cross(Vec3d(1, 0, 0)), v;
            u *= 1.0 / cv::norm(u);
            v = nrm.cross(u);
            for (int k = 0; k < 4; k++) {
                const double a = k * CV_PI / 2 + 0.3;
                Point2d x1, x2;
                rig.project(centre + 0.1 * (std::cos(a) * u + std::sin(a) * v), x1, x2);
                p1.push_back(x1);
                p2.push_back(x2);
            }
        }
        Matx33d F;
        ASSERT_EQ(1, fundamentalFromEightPoints(p1, p2, false, F));
        EXPECT_LT(distanceUpToScale(F, rig.F), 1e-5);
    }
}

TEST(BEEM_TwoSiftPoints, layout_follows_size_and_angle) {
    const KeyPoint k(Point2f(100, 50), 8.f, 30.f);
    Point2d p[4];
    twoSiftPoints(k, 2.625, p);
    EXPECT_EQ(Point2d(100, 50), p[0]);
    // The direction is computed in single precision, as KeyPoint::angle is given (a float angle
    // near 360 degrees resolves 3e-5 of a degree): within 1e-6 of the exact one.
    for (int j = 1; j < 4; j++) {
        EXPECT_NEAR(21.0, cv::norm(p[j] - p[0]), 21 * 1e-6);  // l = 2.625 * 8
        const double a = std::atan2(p[j].y - 50, p[j].x - 100) * 180 / CV_PI;
        EXPECT_NEAR(0.0, std::remainder(a - (30 + 120 * (j - 1)), 360.0), 1e-6 * 180 / CV_PI);
    }
}

TEST(BEEM_TwoSiftPoints, directions_are_within_three_float_steps_and_quarter_turns_exact) {
    // The directions of the extra points, (cos, sin) of the angle, against double precision over
    // [0, 360) in steps of 0.01 degree and at the float neighbours of the multiples of 45 degrees
    // (at the odd ones the reduction to within 45 degrees of a quarter turn changes k): within
    // 2e-7 (three float steps below 1; rounding alone gives one), and 0, 90, 180 and 270 degrees
    // exactly on the axes.
    std::vector<float> angles;
    for (int i = 0; i < 36000; i++) angles.push_back(i * 0.01f);
    for (int b = 1; b < 8; b++)
        for (float a : {std::nextafter(45.f * b, 0.f), 45.f * b, std::nextafter(45.f * b, 360.f)})
            angles.push_back(a);
    double worst = 0;
    for (float a : angles) {
        Point2d p[4];
        twoSiftPoints(KeyPoint(Point2f(0, 0), 1.f, a), 1.0, p);  // l = 1: p[1] = (cos, sin)
        const double t = a * CV_PI / 180;
        worst = std::max(worst, std::max(std::abs(p[1].x - std::cos(t)), std::abs(p[1].y - std::sin(t))));
    }
    EXPECT_LT(worst, 2e-7);
    const Point2d axes[4] = {Point2d(1, 0), Point2d(0, 1), Point2d(-1, 0), Point2d(0, -1)};
    for (int q = 0; q < 4; q++) {
        Point2d p[4];
        twoSiftPoints(KeyPoint(Point2f(0, 0), 1.f, 90.f * q), 1.0, p);
        EXPECT_EQ(axes[q], p[1]) << 90 * q << " degrees";
    }
}

TEST(BEEM_TwoSiftPoints, any_finite_angle_gives_points_at_the_offset) {
    // Angles outside [0, 360), up to float's largest: the directions stay unit vectors (OpenCV's
    // polarToCart alone gives infinities from about 1e30 degrees), and 30 + 360 k is 30.
    for (const float angle : {-330.f, 390.f, 1e7f, 1e30f, -1e30f, 3.4e38f}) {
        const KeyPoint k(Point2f(100, 50), 8.f, angle);
        Point2d p[4];
        twoSiftPoints(k, 2.625, p);
        for (int j = 1; j < 4; j++) EXPECT_NEAR(21.0, cv::norm(p[j] - p[0]), 21 * 1e-6) << angle;
    }
    Point2d a[4], b[4], c[4];
    twoSiftPoints(KeyPoint(Point2f(100, 50), 8.f, 30.f), 2.625, a);
    twoSiftPoints(KeyPoint(Point2f(100, 50), 8.f, 390.f), 2.625, b);
    twoSiftPoints(KeyPoint(Point2f(100, 50), 8.f, -330.f), 2.625, c);
    for (int j = 0; j < 4; j++) {
        EXPECT_LT(cv::norm(a[j] - b[j]), 1e-4);
        EXPECT_LT(cv::norm(a[j] - c[j]), 1e-4);
    }
}

TEST(BEEM_TwoSiftPoints, transform_under_a_known_similarity) {
    RNG rng(14);
    for (int trial = 0; trial < 50; trial++) {
        const double phi = rng.uniform(-180.0, 180.0), s = rng.uniform(0.5, 2.0);
        const Point2d shift(rng.uniform(-100.0, 100.0), rng.uniform(-100.0, 100.0));
        const double c = s * std::cos(phi * CV_PI / 180), sn = s * std::sin(phi * CV_PI / 180);
        auto apply = [&](const Point2d& p) {
            return Point2d(c * p.x - sn * p.y + shift.x, sn * p.x + c * p.y + shift.y);
        };
        const KeyPoint k(Point2f((float)rng.uniform(0.0, 640.0), (float)rng.uniform(0.0, 480.0)),
                         (float)rng.uniform(2.0, 30.0), (float)rng.uniform(0.0, 360.0));
        const Point2d moved = apply(Point2d(k.pt));
        const KeyPoint k2(Point2f((float)moved.x, (float)moved.y), (float)(k.size * s),
                          (float)(k.angle + phi));
        Point2d a[4], b[4];
        twoSiftPoints(k, 2.625, a);
        twoSiftPoints(k2, 2.625, b);
        for (int j = 0; j < 4; j++)
            EXPECT_LT(cv::norm(apply(a[j]) - b[j]), 1e-3 * (1 + k.size));  // float keypoints
    }
}

TEST(BEEM_Sampson, hand_computed_distance) {
    // Rectified pair: epipolar lines are the image rows, x2^T F x1 = y1 - y2.
    const Matx33d F(0, 0, 0, 0, 0, -1, 0, 1, 0);
    EXPECT_NEAR(3 / std::sqrt(2.0), sampsonDistance(F, Point2d(10, 5), Point2d(30, 8)), 1e-12);
    EXPECT_NEAR(0.0, sampsonDistance(F, Point2d(10, 5), Point2d(-50, 5)), 1e-12);
}

TEST(BEEM_Sampson, sift_consistency_needs_all_four_points) {
    const Matx33d F(0, 0, 0, 0, 0, -1, 0, 1, 0);
    const KeyPoint k1(Point2f(10, 5), 4.f, 30.f);
    // Same row, same size and angle: every point is on its epipolar line.
    EXPECT_TRUE(isSiftConsistent(F, k1, KeyPoint(Point2f(30, 5), 4.f, 30.f), 1.5, 2.625));
    // Centre off its line by 3 px (Sampson 2.1 > 1.5).
    EXPECT_FALSE(isSiftConsistent(F, k1, KeyPoint(Point2f(30, 8), 4.f, 30.f), 1.5, 2.625));
    // Centre exact but rotated by 90 degrees: the point at 150 degrees lands at 240 (Sampson 10 > 3).
    EXPECT_FALSE(isSiftConsistent(F, k1, KeyPoint(Point2f(30, 5), 4.f, 120.f), 1.5, 2.625));
    // A 2-degree rotation moves the extra points by < 0.4 px: within 1.5 * sqrt(2 * 2).
    EXPECT_TRUE(isSiftConsistent(F, k1, KeyPoint(Point2f(30, 5), 4.f, 32.f), 1.5, 2.625));
}

// The correspondences isSiftConsistent accepts, one by one in doubles: the reference for the
// scorer behind SiftSupport.
std::vector<int> siftConsistentIndices(const Matx33d& F, const std::vector<KeyPoint>& k1,
                                       const std::vector<KeyPoint>& k2, double threshold) {
    std::vector<int> indices;
    for (size_t j = 0; j < k1.size(); j++)
        if (isSiftConsistent(F, k1[j], k2[j], threshold, 2.625)) indices.push_back((int)j);
    return indices;
}

TEST(BEEM_SiftSupport, counts_as_isSiftConsistent_does) {
    // The scorer tests blocks of correspondences in vectorised passes, all four points at once
    // where most centres pass and the centres first elsewhere (and, on CPUs with AVX2, in a copy
    // compiled for it; CTest runs this test once more with OPENCV_CPU_DISABLE=AVX2). Whatever the
    // path, its members must be exactly the correspondences isSiftConsistent accepts: at a low and
    // a high inlier rate, for the true F, for 2-SIFT hypotheses and for perturbed models.
    RNG rng(17);
    int nearThreshold = 0;  // correspondences within 10% of the threshold: the cases that tell
    for (double rate : {0.4, 0.9}) {
        SyntheticSceneParams p;
        p.inlierRate = rate;
        p.seed = 3;
        const TwoViewCase c = makeSyntheticScene(p);
        // At the high rate, a threshold inside the spread of the inliers' errors under the true F
        // (their 80th percentile): most centres pass, and many are close to the threshold.
        std::vector<double> errors;
        for (size_t i = 0; i < c.labels.size(); i++)
            if (c.labels[i])
                errors.push_back(sampsonDistance(Matx33d(c.F), c.keypoints1[i].pt, c.keypoints2[i].pt));
        std::sort(errors.begin(), errors.end());
        const double threshold = rate < 0.5 ? 1.5 : errors[errors.size() * 8 / 10];
        const SiftSupport support(c.keypoints1, c.keypoints2, threshold, 2.625);
        std::vector<int> in;
        for (size_t i = 0; i < c.labels.size(); i++)
            if (c.labels[i]) in.push_back((int)i);
        for (int trial = 0; trial < 9; trial++) {
            Matx33d F = Matx33d(c.F);
            if (trial > 0 && trial < 5) {  // a 2-SIFT hypothesis from two inliers
                // (a pair whose eight points leave a two-dimensional null space has no model)
                int a = -1;
                for (int k = trial; k < (int)in.size() / 2 && a < 0; k += 4) {
                    const int b = in[in.size() - 1 - k];
                    if (fundamentalFromTwoSift(c.keypoints1[in[k]], c.keypoints2[in[k]], c.keypoints1[b],
                                               c.keypoints2[b], 2.625, F))
                        a = in[k];
                }
                ASSERT_GE(a, 0);
                // The hypothesis is Section IV's: the eight points built here from size and angle
                // alone (l = 2.625 size at theta, theta + 120 and theta + 240 degrees) are on it.
                const int b = in[in.size() - 1 - (std::find(in.begin(), in.end(), a) - in.begin())];
                for (int k : {a, b})
                    for (int j = 0; j < 4; j++) {
                        const KeyPoint &k1 = c.keypoints1[k], &k2 = c.keypoints2[k];
                        const double l1 = j ? 2.625 * k1.size : 0, l2 = j ? 2.625 * k2.size : 0;
                        const double t1 = (k1.angle + 120.0 * j) * CV_PI / 180;
                        const double t2 = (k2.angle + 120.0 * j) * CV_PI / 180;
                        const Point2d x1(k1.pt.x + l1 * std::cos(t1), k1.pt.y + l1 * std::sin(t1));
                        const Point2d x2(k2.pt.x + l2 * std::cos(t2), k2.pt.y + l2 * std::sin(t2));
                        // twoSiftPoints takes the direction within 1e-6 of the exact one: a point
                        // at l from the centre is within 1e-6 l of this one.
                        EXPECT_LT(sampsonDistance(F, x1, x2), 1e-6 * (1 + l1 + l2))
                            << "keypoint " << k << ", point " << j;
                    }
            } else if (trial >= 5) {  // the true F, perturbed: supports between all and none
                for (int k = 0; k < 9; k++) F.val[k] *= 1 + rng.gaussian(3e-5 * (trial - 4) * (trial - 4));
            }
            std::vector<int> expected;
            for (size_t i = 0; i < c.ratios.size(); i++) {
                if (isSiftConsistent(F, c.keypoints1[i], c.keypoints2[i], threshold, 2.625))
                    expected.push_back((int)i);
                const double d = sampsonDistance(F, c.keypoints1[i].pt, c.keypoints2[i].pt);
                nearThreshold += std::abs(d - threshold) < 0.1 * threshold;
            }
            std::vector<int> members;
            support.members(F, members);
            EXPECT_EQ((int)expected.size(), support.count(F)) << "rate " << rate << ", trial " << trial;
            EXPECT_EQ(expected, members) << "rate " << rate << ", trial " << trial;
            if (trial == 0) {  // the true F is supported by most inliers
                EXPECT_GT((double)expected.size(), (rate < 0.5 ? 0.9 : 0.4) * (double)in.size());
            }
        }
    }
    EXPECT_GE(nearThreshold, 50) << "too few correspondences near the threshold for the test to tell";
}

TEST(BEEM_SiftSupport, decides_near_ties_in_double_precision) {
    // The scorer's vectorised loops run in floats and leave to doubles every point within a bound
    // of their rounding error of the threshold. Thresholds a relative 3e-7 either side of a point's
    // own Sampson distance put that point inside the float error (about 1e-5 here) and far outside
    // the double one: the members must still be exactly what isSiftConsistent finds in doubles.
    SyntheticSceneParams p;
    p.inlierRate = 0.9;  // most centres pass: blocks are tested all four points at once
    p.seed = 11;
    const TwoViewCase c = makeSyntheticScene(p);
    const Matx33d F(c.F);
    int flips = 0;  // ties where the correspondence's verdict changes across its two thresholds
    for (size_t i = 0; i < c.labels.size() && flips < 60; i += 7) {
        if (!c.labels[i]) continue;
        Point2d p1[4], p2[4];
        twoSiftPoints(c.keypoints1[i], 2.625, p1);
        twoSiftPoints(c.keypoints2[i], 2.625, p2);
        for (int k = 0; k < 4; k++) {
            // The extra points' threshold is threshold * sqrt(s1 s2), s = size / 2.
            const double scale =
                k == 0 ? 1.0 : 0.5 * std::sqrt((double)c.keypoints1[i].size * c.keypoints2[i].size);
            const double tie = sampsonDistance(F, p1[k], p2[k]) / scale;
            bool verdict[2];
            for (int side = 0; side < 2; side++) {
                const double threshold = tie * (side ? 1 + 3e-7 : 1 - 3e-7);
                const SiftSupport support(c.keypoints1, c.keypoints2, threshold, 2.625);
                const std::vector<int> expected =
                    siftConsistentIndices(F, c.keypoints1, c.keypoints2, threshold);
                std::vector<int> members;
                support.members(F, members);
                ASSERT_EQ(expected, members)
                    << "correspondence " << i << ", point " << k << ", side " << side;
                verdict[side] = std::binary_search(expected.begin(), expected.end(), (int)i);
            }
            flips += verdict[0] != verdict[1];
        }
    }
    EXPECT_GE(flips, 20) << "too few ties that decide a verdict for the test to tell";
}

TEST(BEEM_SiftSupport, decides_near_ties_at_any_coordinate_scale) {
    // The bound on the float pass's rounding error is derived from the coordinates and F at hand:
    // it must hold for images from a hundredth of a pixel to 1e5 px across, far from the origin or
    // not, and for F with entries over six orders of magnitude. Thresholds at a correspondence's
    // own Sampson distance (a relative 1e-7 off) make the float pass wrong without its bound.
    RNG rng(5);
    int tested = 0;
    for (int trial = 0; trial < 150; trial++) {
        const double scale = std::pow(10.0, rng.uniform(-2.0, 5.0));
        const double offset = rng.uniform(0, 2) ? 0.0 : scale * rng.uniform(-50.0, 50.0);
        Matx33d F;
        for (int k = 0; k < 9; k++) F.val[k] = rng.gaussian(1.0) * std::pow(10.0, rng.uniform(-3.0, 3.0));
        const int n = rng.uniform(50, 350);
        std::vector<KeyPoint> k1(n), k2(n);
        for (int i = 0; i < n; i++) {
            const Point2f p1((float)(offset + scale * rng.uniform(0.0, 1.0)),
                             (float)(offset + scale * rng.uniform(0.0, 1.0)));
            k1[i] =
                KeyPoint(p1, (float)(scale * 0.01 * rng.uniform(0.5, 3.0)), (float)rng.uniform(0.0, 360.0));
            // The second point near the epipolar line of the first.
            const Vec3d l = F * Vec3d(p1.x, p1.y, 1);
            const double u = offset + scale * rng.uniform(0.0, 1.0);
            const double v =
                (std::abs(l[1]) > 1e-12 ? -(l[0] * u + l[2]) / l[1] : u) + scale * 1e-3 * rng.gaussian(1.0);
            k2[i] = KeyPoint(Point2f((float)u, (float)v), (float)(scale * 0.01 * rng.uniform(0.5, 3.0)),
                             (float)rng.uniform(0.0, 360.0));
        }
        for (int t = 0; t < 3; t++) {
            const int i = rng.uniform(0, n);
            const double threshold =
                sampsonDistance(F, k1[i].pt, k2[i].pt) * (rng.uniform(0, 2) ? 1 + 1e-7 : 1 - 1e-7);
            if (!(threshold > 0) || !std::isfinite(threshold)) continue;
            const SiftSupport support(k1, k2, threshold, 2.625);
            const std::vector<int> expected = siftConsistentIndices(F, k1, k2, threshold);
            std::vector<int> members;
            support.members(F, members);
            ASSERT_EQ(expected, members)
                << "trial " << trial << ", image scale " << scale << ", threshold " << threshold;
            tested++;
        }
    }
    EXPECT_GE(tested, 400);
}

}  // namespace
}  // namespace opencv_test

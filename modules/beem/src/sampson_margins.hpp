// This file is part of the beem module. See README.md at the top of the repository.
#ifndef OPENCV_BEEM_SAMPSON_MARGINS_HPP
#define OPENCV_BEEM_SAMPSON_MARGINS_HPP

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

// The loops are inlined into a copy compiled for AVX2 as well, which needs always_inline.
#if defined(__GNUC__) || defined(__clang__)
#define BEEM_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define BEEM_ALWAYS_INLINE inline
#endif

namespace cv {
namespace beem {
namespace detail {

/** f[3 i + j] = F(i, j): the coefficient form the loops below take. */
inline void rowMajorCoefficients(const Eigen::Matrix3d& F, double f[9]) {
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) f[3 * i + j] = F(i, j);
}

/** thr2 g - r^2 for the point (x1, y1) <-> (x2, y2), with r = x2^T F x1 and g its squared gradient,
    F given by its coefficients row by row (f[3 i + j] = F(i, j)): >= 0 exactly when the squared
    Sampson distance r^2 / g is at most thr2. */
BEEM_ALWAYS_INLINE double sampsonMargin(const double* f, double x1, double y1, double x2, double y2,
                                        double thr2) {
    const double a = f[0] * x1 + f[1] * y1 + f[2];
    const double b = f[3] * x1 + f[4] * y1 + f[5];
    const double c = f[6] * x1 + f[7] * y1 + f[8];
    const double d = f[0] * x2 + f[3] * y2 + f[6];
    const double e = f[1] * x2 + f[4] * y2 + f[7];
    const double r = x2 * a + y2 * b + c;
    return thr2 * (a * a + b * b + d * d + e * e) - r * r;
}

/** A model for the single-precision first pass of scoring: F's coefficients row by row (f[3 i + j])
    in floats, in a frame where the coordinates are of order one, and the constants of a bound on
    how far the margin computed from them in floats can be from the one sampsonMargin computes in
    doubles from the pixel coordinates: with r, t g and r^2 as computed in floats (t the threshold
    in that frame), the two differ by at most t g0 + r0 + r1 |r| + p (t g + r^2). */
struct FloatModel {
    float f[9];
    float g0, r0, r1, p;
};

/** sampsonMargin in floats, from a FloatModel: lo = m - bound and hi = m + bound. lo > 0 means the
    double-precision margin is >= 0 (the point is consistent), hi < 0 that it is < 0; otherwise, and
    for a NaN, only the double-precision margin can tell. */
BEEM_ALWAYS_INLINE void floatMarginBounds(const FloatModel& model, float x1, float y1, float x2, float y2,
                                          float thr2, float& lo, float& hi) {
    const float* f = model.f;
    const float a = f[0] * x1 + f[1] * y1 + f[2];
    const float b = f[3] * x1 + f[4] * y1 + f[5];
    const float c = f[6] * x1 + f[7] * y1 + f[8];
    const float d = f[0] * x2 + f[3] * y2 + f[6];
    const float e = f[1] * x2 + f[4] * y2 + f[7];
    const float r = x2 * a + y2 * b + c;
    const float tg = thr2 * (a * a + b * b + d * d + e * e);
    const float rr = r * r;
    const float m = tg - rr;
    const float bound = (thr2 * model.g0 + model.r0) + model.r1 * std::abs(r) + model.p * (tg + rr);
    lo = m - bound;
    hi = m + bound;
}

/** margin[i] = thr2 g_i - r_i^2 for the points i < n of the arrays (x1, y1) <-> (x2, y2), with
    r_i = x2^T F x1 and g_i its squared gradient: >= 0 exactly when the squared Sampson distance
    r^2 / g is at most thr2, and a NaN fails. This is the inner loop of scoring; it has no branch,
    so the compiler vectorises it, and on CPUs with AVX2 a copy compiled for AVX2 (without FMA,
    so that the verdicts are the same bit for bit) does four points at a time instead of two. */
void sampsonMargins(const Eigen::Matrix3d& F, const double* x1, const double* y1, const double* x2,
                    const double* y2, int n, double thr2, double* margin);

/** The same with a threshold per point, thr2[i]. */
void sampsonMargins(const Eigen::Matrix3d& F, const double* x1, const double* y1, const double* x2,
                    const double* y2, int n, const double* thr2, double* margin);

/** least[i] = the least of the four margins of correspondence i, its points k = 0..3 being
    (x1[k][i], y1[k][i]) <-> (x2[k][i], y2[k][i]) with threshold thr2 for the centre and thr2Extra[i]
    for the others: >= 0 exactly when the correspondence is SIFT-consistent. One vectorised pass
    for blocks where many centres pass and testing the other points one by one would not save
    work. F and the points must be finite (a minimum does not carry a NaN along). */
void siftConsistency(const Eigen::Matrix3d& F, const double* const x1[4], const double* const y1[4],
                     const double* const x2[4], const double* const y2[4], int n, double thr2,
                     const double* thr2Extra, double* least);

/** The single-precision first pass of centreMargins' test: lo[i] and hi[i] of floatMarginBounds
    for the points i < n of the float arrays, all with threshold thr2 (in the model's frame). */
void centreBounds(const FloatModel& model, const float* x1, const float* y1, const float* x2, const float* y2,
                  int n, float thr2, float* lo, float* hi);

/** The single-precision first pass of siftConsistency: lo[i] and hi[i] are the least lo and the
    least hi of the four points of correspondence i (thresholds in the model's frame), so lo[i] > 0
    means all four are consistent and hi[i] < 0 that one is not. */
void siftConsistencyBounds(const FloatModel& model, const float* const x1[4], const float* const y1[4],
                           const float* const x2[4], const float* const y2[4], int n, float thr2,
                           const float* thr2Extra, float* lo, float* hi);

}  // namespace detail
}  // namespace beem
}  // namespace cv

#endif  // OPENCV_BEEM_SAMPSON_MARGINS_HPP

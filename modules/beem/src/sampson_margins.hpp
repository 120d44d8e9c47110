// This file is part of the beem module. See README.md at the top of the repository.
#ifndef OPENCV_BEEM_SAMPSON_MARGINS_HPP
#define OPENCV_BEEM_SAMPSON_MARGINS_HPP

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>

// The loops are inlined into a copy compiled for AVX2 as well, which needs always_inline.
#if defined(__GNUC__) || defined(__clang__)
#define BEEM_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define BEEM_ALWAYS_INLINE inline
#endif

namespace cv {
namespace beem {
namespace detail {

/** f[3 i + j] = F(i, j): the coefficient form the functions below take. */
inline void rowMajorCoefficients(const Eigen::Matrix3d& F, double f[9]) {
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) f[3 * i + j] = F(i, j);
}

/** r = x2^T F x1 and g, its squared gradient, for the point (x1, y1) <-> (x2, y2), F given by its
    coefficients row by row (f[3 i + j] = F(i, j)). The one formula of every Sampson test of the
    scorer, in doubles and in floats. */
template <typename T>
BEEM_ALWAYS_INLINE void residualAndGradient(const T* f, T x1, T y1, T x2, T y2, T& r, T& g) {
    const T a = f[0] * x1 + f[1] * y1 + f[2];
    const T b = f[3] * x1 + f[4] * y1 + f[5];
    const T c = f[6] * x1 + f[7] * y1 + f[8];
    const T d = f[0] * x2 + f[3] * y2 + f[6];
    const T e = f[1] * x2 + f[4] * y2 + f[7];
    r = x2 * a + y2 * b + c;
    g = a * a + b * b + d * d + e * e;
}

/** thr2 g - r^2 in doubles: >= 0 exactly when the squared Sampson distance r^2 / g is at most thr2
    (a NaN fails). */
BEEM_ALWAYS_INLINE double sampsonMargin(const double* f, double x1, double y1, double x2, double y2,
                                        double thr2) {
    double r, g;
    residualAndGradient(f, x1, y1, x2, y2, r, g);
    return thr2 * g - r * r;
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
    float r, g;
    residualAndGradient(model.f, x1, y1, x2, y2, r, g);
    const float tg = thr2 * g;
    const float rr = r * r;
    const float m = tg - rr;
    const float bound = (thr2 * model.g0 + model.r0) + model.r1 * std::abs(r) + model.p * (tg + rr);
    lo = m - bound;
    hi = m + bound;
}

/** The inner loops of scoring, in floats, without a branch, so that the compiler vectorises them;
    on CPUs with AVX2 a copy compiled for AVX2 does eight points at a time instead of four (the
    verdicts are the same: the bound holds for either, and doubles decide the rest).
    centreBounds: lo[i] and hi[i] of floatMarginBounds for the points i < n of the arrays, all with
    threshold thr2 (in the model's frame). */
void centreBounds(const FloatModel& model, const float* x1, const float* y1, const float* x2, const float* y2,
                  int n, float thr2, float* lo, float* hi);

/** centreCandidates: the verdicts of centreBounds on n <= 64 points as bits. Bit i of the result is
    set when hi[i] is not < 0 (the float pass does not rule centre i out, or it is a NaN), bit i of
    @p accepted when lo[i] > 0 (centre i is consistent). A block where few centres pass then costs
    a visit of its set bits (lowestBit) instead of a loop over all its points. */
uint64_t centreCandidates(const FloatModel& model, const float* x1, const float* y1, const float* x2,
                          const float* y2, int n, float thr2, uint64_t& accepted);
/** The index of the lowest set bit of @p bits (which must not be 0). */
inline int lowestBit(uint64_t bits) {
#if defined(__GNUC__) || defined(__clang__)
    return __builtin_ctzll(bits);
#else
    int i = 0;
    while (!(bits & 1)) {
        bits >>= 1;
        i++;
    }
    return i;
#endif
}
/** siftConsistencyBounds: lo[i] and hi[i] are the least lo and the least hi of the four points of
    correspondence i, (x1[k][i], y1[k][i]) <-> (x2[k][i], y2[k][i]), with threshold thr2 for the
    centre (k = 0) and thr2Extra[i] for the others: lo[i] > 0 means all four are consistent, hi[i] < 0
    that one is not. One pass for blocks where many centres pass. */
void siftConsistencyBounds(const FloatModel& model, const float* const x1[4], const float* const y1[4],
                           const float* const x2[4], const float* const y2[4], int n, float thr2,
                           const float* thr2Extra, float* lo, float* hi);

}  // namespace detail
}  // namespace beem
}  // namespace cv

#endif  // OPENCV_BEEM_SAMPSON_MARGINS_HPP

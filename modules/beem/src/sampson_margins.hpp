// This file is part of the beem module. See README.md at the top of the repository.
#ifndef OPENCV_BEEM_SAMPSON_MARGINS_HPP
#define OPENCV_BEEM_SAMPSON_MARGINS_HPP

#include <Eigen/Core>

namespace cv {
namespace beem {
namespace detail {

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
    for blocks where most centres pass and testing the other points one by one would not save
    work. F and the points must be finite (a minimum does not carry a NaN along). */
void siftConsistency(const Eigen::Matrix3d& F, const double* const x1[4], const double* const y1[4],
                     const double* const x2[4], const double* const y2[4], int n, double thr2,
                     const double* thr2Extra, double* least);

}  // namespace detail
}  // namespace beem
}  // namespace cv

#endif  // OPENCV_BEEM_SAMPSON_MARGINS_HPP

// This file is part of the beem module. See README.md at the top of the repository.
#ifndef OPENCV_BEEM_SYMMETRIC_EIGENVALUES_HPP
#define OPENCV_BEEM_SYMMETRIC_EIGENVALUES_HPP

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

namespace cv {
namespace beem {
namespace detail {

/** A symmetric 9x9 matrix reduced to tridiagonal form by Householder reflections (same eigenvalues):
    diagonal d and off-diagonal e (e[i] couples i and i + 1). The eight-point solver needs only the
    smallest eigenvalue and a count of the eigenvalues near zero, which the tridiagonal form gives
    by Sturm sequences far more cheaply than a general eigensolver computes all of them. */
struct Tridiagonal9 {
    double d[9], e[8];

    explicit Tridiagonal9(const Eigen::Matrix<double, 9, 9>& M) {
        double a[9][9];
        for (int r = 0; r < 9; r++)
            for (int c = 0; c < 9; c++) a[r][c] = M(r, c);
        for (int k = 0; k < 7; k++) {
            // The reflection H = I - beta v v^T maps a[k+1..8][k] onto a multiple of the first axis.
            double norm2 = 0;
            for (int i = k + 1; i < 9; i++) norm2 += a[i][k] * a[i][k];
            const double alpha = a[k + 1][k] >= 0 ? -std::sqrt(norm2) : std::sqrt(norm2);
            double v[9] = {0};
            v[k + 1] = a[k + 1][k] - alpha;
            for (int i = k + 2; i < 9; i++) v[i] = a[i][k];
            const double vnorm2 = norm2 - a[k + 1][k] * a[k + 1][k] + v[k + 1] * v[k + 1];
            if (!(vnorm2 > 0)) continue;  // already tridiagonal in this column
            const double beta = 2.0 / vnorm2;
            // A <- H A H = A - v w^T - w v^T with p = beta A v, w = p - (beta / 2) (p^T v) v.
            double p[9] = {0}, w[9] = {0};
            double pv = 0;
            for (int i = k; i < 9; i++) {
                double s = 0;
                for (int j = k + 1; j < 9; j++) s += a[i][j] * v[j];
                p[i] = beta * s;
            }
            for (int i = k + 1; i < 9; i++) pv += p[i] * v[i];
            for (int i = k; i < 9; i++) w[i] = p[i] - 0.5 * beta * pv * v[i];
            for (int i = k; i < 9; i++)
                for (int j = k; j < 9; j++) a[i][j] -= v[i] * w[j] + w[i] * v[j];
        }
        for (int i = 0; i < 9; i++) d[i] = a[i][i];
        for (int i = 0; i < 8; i++) e[i] = a[i + 1][i];
    }

    /** Number of eigenvalues below sigma (the negative pivots of T - sigma I, Sturm). */
    int countBelow(double sigma) const {
        int count = 0;
        double q = 1;
        for (int i = 0; i < 9; i++) {
            const double coupling = i > 0 ? e[i - 1] * e[i - 1] : 0.0;
            q = (d[i] - sigma) - (i > 0 ? coupling / q : 0.0);
            if (q == 0) q = -1e-300;  // a zero pivot counts as crossing, as in LAPACK's dstebz
            count += q < 0;
        }
        return count;
    }

    /** Gershgorin bounds of the spectrum. */
    void bounds(double& low, double& high) const {
        low = HUGE_VAL;
        high = -HUGE_VAL;
        for (int i = 0; i < 9; i++) {
            const double r = (i > 0 ? std::abs(e[i - 1]) : 0.0) + (i < 8 ? std::abs(e[i]) : 0.0);
            low = std::min(low, d[i] - r);
            high = std::max(high, d[i] + r);
        }
    }

    /** An upper bound of the largest eigenvalue within 10% of it: the rank test is relative to the
        largest eigenvalue, which Gershgorin's bound can overestimate several times. */
    double largestUpperBound() const {
        double low, high;
        bounds(low, high);
        low = *std::max_element(d, d + 9);  // the largest diagonal entry bounds it from below
        for (int it = 0; it < 60 && high > 1.1 * low && high > 0; it++) {
            const double mid = 0.5 * (low + high);
            if (countBelow(mid) == 9)
                high = mid;
            else
                low = mid;
        }
        return high;
    }

    /** A lower bound of the smallest eigenvalue within relative @p tolerance of it, for a positive
        semi-definite matrix whose largest eigenvalue is about @p scale. The bisection on the Sturm
        count keeps the bound below the eigenvalue; it is geometric, because the smallest
        eigenvalue of a fit can lie anywhere from rounding level to the scale itself. An eigenvalue
        at rounding level gives a bound just below zero. */
    double smallestLowerBound(double tolerance, double scale) const {
        double low = 1e-15 * scale;
        if (countBelow(low) > 0) return -low;
        double high = *std::min_element(d, d + 9);  // the smallest diagonal entry bounds it from above
        for (int it = 0; it < 100 && high > low * (1 + tolerance); it++) {
            const double mid = std::sqrt(low * high);
            if (countBelow(mid) == 0)
                low = mid;
            else
                high = mid;
        }
        return low;
    }
};

}  // namespace detail
}  // namespace beem
}  // namespace cv

#endif  // OPENCV_BEEM_SYMMETRIC_EIGENVALUES_HPP

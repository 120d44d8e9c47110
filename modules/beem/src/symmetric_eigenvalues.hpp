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
            double* v = v_[k];
            beta_[k] = 0;
            double norm2 = 0;
            for (int i = k + 1; i < 9; i++) norm2 += a[i][k] * a[i][k];
            const double alpha = a[k + 1][k] >= 0 ? -std::sqrt(norm2) : std::sqrt(norm2);
            for (int i = 0; i <= k; i++) v[i] = 0;
            v[k + 1] = a[k + 1][k] - alpha;
            for (int i = k + 2; i < 9; i++) v[i] = a[i][k];
            const double vnorm2 = norm2 - a[k + 1][k] * a[k + 1][k] + v[k + 1] * v[k + 1];
            if (!(vnorm2 > 0)) continue;  // already tridiagonal in this column
            const double beta = 2.0 / vnorm2;
            beta_[k] = beta;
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

    /** The trace: the sum of the eigenvalues, between the largest one and nine times it for a
        positive semi-definite matrix. */
    double trace() const {
        double t = 0;
        for (int i = 0; i < 9; i++) t += d[i];
        return t;
    }

    /** A lower bound of the smallest eigenvalue of a positive semi-definite matrix within relative
        @p tolerance of it, for a matrix whose eigenvalues are at most about @p scale; an eigenvalue
        at rounding level gives a bound just below zero.
        Newton's method on det(T - x I), started below the smallest root of this polynomial with
        real roots, climbs to that root without overshooting it: its step 1 / sum_i 1 / (l_i - x)
        lies between (l_0 - x) / 9 and l_0 - x. That bounds the remaining distance by eight steps,
        which gives the stopping rule. When l_0 is well separated (a good fit) one or two steps
        suffice, against the dozens of a bisection over the range the eigenvalue can lie in. */
    double smallestLowerBound(double tolerance, double scale) const {
        const double floor = 1e-15 * scale;
        if (countBelow(floor) > 0) return -floor;
        double x = 0;
        for (int it = 0; it < 100; it++) {
            // The pivots q_i of T - x I and their derivatives in x give
            // sum_i 1 / (l_i - x) = -d/dx log det(T - x I) = -sum_i q_i' / q_i.
            double q = d[0] - x, dq = -1, sum = -dq / q;
            for (int i = 1; i < 9; i++) {
                const double r = 1.0 / q, c = e[i - 1] * e[i - 1];
                dq = -1 + c * dq * r * r;
                q = (d[i] - x) - c * r;
                if (!(q > 0)) return x;  // rounding reached the eigenvalue
                sum -= dq / q;
            }
            const double step = 1.0 / sum;
            if (!(step > 0) || !std::isfinite(step)) return x;
            x += step;
            if (8 * step <= tolerance * x) break;
        }
        return x;
    }

    /** Solves (T - sigma I) y = b in place (b becomes y) by the LDL^T factorization of the
        tridiagonal matrix: O(9) where a dense solve would be O(9^3). A pivot that vanishes, which
        a shift at an eigenvalue to rounding can cause, is replaced by a tiny one: inverse iteration
        only needs the direction of y, which such a pivot makes dominant, as it should. */
    void solveShifted(double sigma, double tiny, double* b) const {
        double q[9], l[8];
        q[0] = d[0] - sigma;
        if (std::abs(q[0]) < tiny) q[0] = tiny;
        for (int i = 1; i < 9; i++) {
            l[i - 1] = e[i - 1] / q[i - 1];
            q[i] = (d[i] - sigma) - l[i - 1] * e[i - 1];
            if (std::abs(q[i]) < tiny) q[i] = tiny;
        }
        for (int i = 1; i < 9; i++) b[i] -= l[i - 1] * b[i - 1];
        for (int i = 0; i < 9; i++) b[i] /= q[i];
        for (int i = 7; i >= 0; i--) b[i] -= l[i] * b[i + 1];
    }

    /** Maps a vector of the tridiagonal basis back to the original one: x = H_0 H_1 ... H_6 y. */
    void toOriginalBasis(const double* y, Eigen::Matrix<double, 9, 1>& x) const {
        double z[9];
        for (int i = 0; i < 9; i++) z[i] = y[i];
        for (int k = 6; k >= 0; k--) {
            if (beta_[k] == 0) continue;
            double s = 0;
            for (int i = k + 1; i < 9; i++) s += v_[k][i] * z[i];
            s *= beta_[k];
            for (int i = k + 1; i < 9; i++) z[i] -= s * v_[k][i];
        }
        for (int i = 0; i < 9; i++) x(i) = z[i];
    }

private:
    double v_[7][9], beta_[7];  // the Householder reflections, I - beta v v^T
};

}  // namespace detail
}  // namespace beem
}  // namespace cv

#endif  // OPENCV_BEEM_SYMMETRIC_EIGENVALUES_HPP

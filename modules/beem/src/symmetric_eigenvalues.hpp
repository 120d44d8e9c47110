// This file is part of the beem module. See README.md at the top of the repository.
#ifndef OPENCV_BEEM_SYMMETRIC_EIGENVALUES_HPP
#define OPENCV_BEEM_SYMMETRIC_EIGENVALUES_HPP

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

namespace cv {
namespace beem {
namespace detail {

/** A symmetric 9x9 matrix reduced to tridiagonal form by Householder reflections (same
    eigenvalues): diagonal d and off-diagonal e (e[i] couples i and i + 1). The eight-point solver
    needs only the smallest eigenvalue and a count of the eigenvalues near zero, which the
    tridiagonal form gives by Sturm sequences far more cheaply than a general eigensolver computes
    all of them. */
struct Tridiagonal {
    double d[9], e[8];

    explicit Tridiagonal(const Eigen::Matrix<double, 9, 9>& M) {
        double a[9][9];
        for (int c = 0; c < 9; c++)
            for (int r = 0; r < 9; r++) a[r][c] = M(r, c);
        // One step per column, each with its loop bounds fixed at compile time so that the
        // compiler unrolls and schedules it: the reduction is a chain of dependent steps.
        reflect<0>(a);
        reflect<1>(a);
        reflect<2>(a);
        reflect<3>(a);
        reflect<4>(a);
        reflect<5>(a);
        reflect<6>(a);
        d[7] = a[7][7];
        d[8] = a[8][8];
        e[7] = a[8][7];
    }

    /** Number of eigenvalues below sigma (the negative pivots of T - sigma I, Sturm). */
    int countBelow(double sigma) const {
        int count = 0;
        double q = 1;
        for (int i = 0; i < 9; i++) {
            q = (d[i] - sigma) - (i > 0 ? e[i - 1] * e[i - 1] / q : 0.0);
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
        @p tolerance of it, for a matrix whose eigenvalues are at most about @p scale; an
        eigenvalue at rounding level gives a bound just below zero.
        Laguerre's method on det(T - x I), started below the smallest root of this polynomial with
        real roots, climbs to that root without overshooting it, and converges cubically even when
        the next eigenvalues are close (a nearly degenerate sample), where Newton's method crawls.
        With S1 = sum_i 1 / (l_i - x) and S2 = sum_i 1 / (l_i - x)^2, the remaining distance
        l_0 - x is at most S1 / S2 (1 / (l_0 - x) is the largest term, so at least the S1-weighted
        mean S2 / S1 of the terms), which gives the stopping rule; it is tight as soon as l_0
        dominates the sums. */
    double smallestLowerBound(double tolerance, double scale) const {
        const double floor = 1e-15 * scale;
        if (countBelow(floor) > 0) return -floor;
        // det(T - x I) and its first two derivatives from the three-term recurrence of the leading
        // minors p_i, in units of scale (eigenvalues of order one or less, so no overflow): unlike
        // the pivots q_i = p_i / p_(i-1), the recurrence needs no division per step, which would
        // make each step wait for the last. S1 = -p' / p and S2 = (p'^2 - p p'') / p^2 at the end.
        double dn[9], cn[8];
        const double unit = 1.0 / scale;
        for (int i = 0; i < 9; i++) dn[i] = d[i] * unit;
        for (int i = 0; i < 8; i++) cn[i] = (e[i] * unit) * (e[i] * unit);
        double x = 0;
        for (int it = 0; it < 50; it++) {
            double p0 = 1, p1 = dn[0] - x, dp0 = 0, dp1 = -1, ddp0 = 0, ddp1 = 0;
            double least = p1;  // all leading minors > 0: x is below the smallest eigenvalue
            for (int i = 1; i < 9; i++) {
                const double a = dn[i] - x;
                const double p2 = a * p1 - cn[i - 1] * p0;
                const double dp2 = a * dp1 - p1 - cn[i - 1] * dp0;
                const double ddp2 = a * ddp1 - 2 * dp1 - cn[i - 1] * ddp0;
                p0 = p1;
                p1 = p2;
                dp0 = dp1;
                dp1 = dp2;
                ddp0 = ddp1;
                ddp1 = ddp2;
                least = std::min(least, p1);
            }
            if (!(least > 0)) break;  // rounding reached the eigenvalue
            const double r = 1.0 / p1;
            const double s1 = -dp1 * r;
            const double s2 = (dp1 * dp1 - p1 * ddp1) * r * r;
            if (!(s1 > 0) || !std::isfinite(s1) || !std::isfinite(s2)) break;
            if (s1 <= tolerance * x * s2) break;  // lambda_0 - x <= S1 / S2 <= tolerance x
            const double step = 9 / (s1 + std::sqrt(std::max(0.0, 8 * (9 * s2 - s1 * s1))));
            if (!(step > 0) || !std::isfinite(step)) break;
            x += step;
        }
        return x * scale;
    }

    /** The LDL^T factorization of T - sigma I, for solve(): O(9) where a dense one is O(9^3). A
        pivot that vanishes, which a shift at an eigenvalue to rounding can cause, is replaced by a
        tiny one: inverse iteration only needs the direction of the solution, which such a pivot
        makes dominant, as it should. */
    struct Shifted {
        double inverse[9], l[8];  // 1 / the pivots, and L's subdiagonal
    };
    Shifted factorShifted(double sigma, double tiny) const {
        Shifted f;
        double q = d[0] - sigma;
        if (std::abs(q) < tiny) q = tiny;
        f.inverse[0] = 1.0 / q;
        for (int i = 1; i < 9; i++) {
            f.l[i - 1] = e[i - 1] * f.inverse[i - 1];
            q = (d[i] - sigma) - f.l[i - 1] * e[i - 1];
            if (std::abs(q) < tiny) q = tiny;
            f.inverse[i] = 1.0 / q;
        }
        return f;
    }
    /** Solves (T - sigma I) y = b in place (b becomes y). */
    static void solve(const Shifted& f, double (&b)[9]) {
        for (int i = 1; i < 9; i++) b[i] -= f.l[i - 1] * b[i - 1];
        for (int i = 0; i < 9; i++) b[i] *= f.inverse[i];
        for (int i = 7; i >= 0; i--) b[i] -= f.l[i] * b[i + 1];
    }

    /** Maps a vector of the tridiagonal basis back to the original one: x = H_0 H_1 ... H_6 y. */
    void toOriginalBasis(const double (&y)[9], Eigen::Matrix<double, 9, 1>& x) const {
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
    /** The reflection H = I - beta v v^T that maps a[k+1..8][k] onto a multiple of the first axis,
        applied to the trailing block: A <- H A H = A - v w^T - w v^T with p = beta A v and
        w = p - (beta / 2) (p^T v) v. Row and column k are not updated: d[k] and e[k] are read
        from them first (H leaves a[k][k] alone and maps the subcolumn onto alpha e_1). A column
        that is already tridiagonal (a zero subcolumn) is left as it is, with beta = 0. */
    template <int k>
    void reflect(double (&a)[9][9]) {
        double(&v)[9] = v_[k];
        double norm2 = 0;
        for (int i = k + 1; i < 9; i++) norm2 += a[i][k] * a[i][k];
        const double head = a[k + 1][k];
        const double alpha = head >= 0 ? -std::sqrt(norm2) : std::sqrt(norm2);
        d[k] = a[k][k];
        v[k + 1] = head - alpha;
        for (int i = k + 2; i < 9; i++) v[i] = a[i][k];
        const double vnorm2 = norm2 - head * head + v[k + 1] * v[k + 1];
        const bool reflected = vnorm2 > 0;
        e[k] = reflected ? alpha : head;
        const double beta = reflected ? 2.0 / vnorm2 : 0.0;
        beta_[k] = beta;
        if (!reflected) return;
        double p[9], w[9];
        for (int i = k + 1; i < 9; i++) {
            double sum = 0;
            for (int j = k + 1; j < 9; j++) sum += a[i][j] * v[j];
            p[i] = beta * sum;
        }
        double pv = 0;
        for (int i = k + 1; i < 9; i++) pv += p[i] * v[i];
        const double half = 0.5 * beta * pv;
        for (int i = k + 1; i < 9; i++) w[i] = p[i] - half * v[i];
        for (int i = k + 1; i < 9; i++)
            for (int j = k + 1; j < 9; j++) a[i][j] -= v[i] * w[j] + w[i] * v[j];
    }

    // The Householder reflections, I - beta v v^T; only v[k + 1..8] of reflection k is used.
    double v_[7][9], beta_[7];
};

}  // namespace detail
}  // namespace beem
}  // namespace cv

#endif  // OPENCV_BEEM_SYMMETRIC_EIGENVALUES_HPP

// This file is part of the beem module. See README.md at the top of the repository.
#ifndef OPENCV_BEEM_SYMMETRIC_EIGENVALUES_HPP
#define OPENCV_BEEM_SYMMETRIC_EIGENVALUES_HPP

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

namespace cv {
namespace beem {
namespace detail {

/** L symmetric 9x9 matrices, each reduced to tridiagonal form by Householder reflections (same
    eigenvalues): diagonal d and off-diagonal e (e[i] couples i and i + 1), lane by lane. The
    eight-point solver needs only the smallest eigenvalue and a count of the eigenvalues near zero,
    which the tridiagonal form gives by Sturm sequences far more cheaply than a general eigensolver
    computes all of them.
    Every lane goes through exactly the operations of a reduction of its matrix alone, so lane l
    gives the results of TridiagonalLanes<1> on matrix l bit for bit (the module is compiled with
    -ffp-contract=off, so that no multiply-add is fused in one and not the other). Two lanes cost
    little more than one (measured: 470 ns for one matrix, 270 ns per matrix for two, in SSE2), but
    since the search no longer pairs its local fits only L = 1 is used; the lanes are left for a
    later clean-up to collapse. */
template <int L>
struct TridiagonalLanes {
    double d[9][L], e[8][L];

    explicit TridiagonalLanes(const Eigen::Matrix<double, 9, 9>* const M[L]) {
        double a[9][9][L];
        for (int c = 0; c < 9; c++)
            for (int r = 0; r < 9; r++)
                for (int l = 0; l < L; l++) a[r][c][l] = (*M[l])(r, c);
        // One step per column, each with its loop bounds fixed at compile time so that the
        // compiler unrolls and schedules it: the reduction is a chain of dependent steps.
        reflect<0>(a);
        reflect<1>(a);
        reflect<2>(a);
        reflect<3>(a);
        reflect<4>(a);
        reflect<5>(a);
        reflect<6>(a);
        for (int l = 0; l < L; l++) {
            d[7][l] = a[7][7][l];
            d[8][l] = a[8][8][l];
            e[7][l] = a[8][7][l];
        }
    }

    /** Number of eigenvalues below sigma[l] (the negative pivots of T - sigma I, Sturm). */
    void countBelow(const double* sigma, int* count) const {
        double q[L];
        for (int l = 0; l < L; l++) {
            count[l] = 0;
            q[l] = 1;
        }
        for (int i = 0; i < 9; i++) {
            for (int l = 0; l < L; l++) {
                const double coupling = i > 0 ? e[i - 1][l] * e[i - 1][l] : 0.0;
                q[l] = (d[i][l] - sigma[l]) - (i > 0 ? coupling / q[l] : 0.0);
                if (q[l] == 0) q[l] = -1e-300;  // a zero pivot counts as crossing, as in LAPACK's dstebz
                count[l] += q[l] < 0;
            }
        }
    }

    /** The trace: the sum of the eigenvalues, between the largest one and nine times it for a
        positive semi-definite matrix. */
    double trace(int l) const {
        double t = 0;
        for (int i = 0; i < 9; i++) t += d[i][l];
        return t;
    }

    /** In @p bound[l], a lower bound of the smallest eigenvalue of a positive semi-definite matrix
        within relative @p tolerance of it, for a matrix whose eigenvalues are at most about
        @p scale[l]; an eigenvalue at rounding level gives a bound just below zero.
        Laguerre's method on det(T - x I), started below the smallest root of this polynomial with
        real roots, climbs to that root without overshooting it, and converges cubically even when
        the next eigenvalues are close (a nearly degenerate sample), where Newton's method crawls.
        With S1 = sum_i 1 / (l_i - x) and S2 = sum_i 1 / (l_i - x)^2, the remaining distance
        l_0 - x is at most S1 / S2 (1 / (l_0 - x) is the largest term, so at least the S1-weighted
        mean S2 / S1 of the terms), which gives the stopping rule; it is tight as soon as l_0
        dominates the sums. A lane that has its bound keeps it while the others go on. */
    void smallestLowerBound(double tolerance, const double* scale, double* bound) const {
        double floor[L], x[L], dn[9][L], cn[8][L];
        int below[L];
        bool active[L];
        for (int l = 0; l < L; l++) floor[l] = 1e-15 * scale[l];
        countBelow(floor, below);
        bool any = false;
        for (int l = 0; l < L; l++) {
            active[l] = !(below[l] > 0);
            bound[l] = -floor[l];
            x[l] = 0;
            any |= active[l];
        }
        if (!any) return;
        // det(T - x I) and its first two derivatives from the three-term recurrence of the leading
        // minors p_i, in units of scale (eigenvalues of order one or less, so no overflow): unlike
        // the pivots q_i = p_i / p_(i-1), the recurrence needs no division per step, which would
        // make each step wait for the last. S1 = -p' / p and S2 = (p'^2 - p p'') / p^2 at the end.
        for (int l = 0; l < L; l++) {
            const double unit = 1.0 / scale[l];
            for (int i = 0; i < 9; i++) dn[i][l] = d[i][l] * unit;
            for (int i = 0; i < 8; i++) cn[i][l] = (e[i][l] * unit) * (e[i][l] * unit);
        }
        for (int it = 0; it < 50 && any; it++) {
            double p0[L], p1[L], dp0[L], dp1[L], ddp0[L], ddp1[L], least[L];
            for (int l = 0; l < L; l++) {
                p0[l] = 1;
                p1[l] = dn[0][l] - x[l];
                dp0[l] = 0;
                dp1[l] = -1;
                ddp0[l] = 0;
                ddp1[l] = 0;
                least[l] = p1[l];  // all leading minors > 0: x is below the smallest eigenvalue
            }
            for (int i = 1; i < 9; i++) {
                for (int l = 0; l < L; l++) {
                    const double a = dn[i][l] - x[l];
                    const double p2 = a * p1[l] - cn[i - 1][l] * p0[l];
                    const double dp2 = a * dp1[l] - p1[l] - cn[i - 1][l] * dp0[l];
                    const double ddp2 = a * ddp1[l] - 2 * dp1[l] - cn[i - 1][l] * ddp0[l];
                    p0[l] = p1[l];
                    p1[l] = p2;
                    dp0[l] = dp1[l];
                    dp1[l] = dp2;
                    ddp0[l] = ddp1[l];
                    ddp1[l] = ddp2;
                    least[l] = std::min(least[l], p1[l]);
                }
            }
            // The step of every lane first, without branches (the divisions and the root of the
            // lanes then run side by side), and then which lanes take it.
            double s1[L], s2[L], step[L];
            for (int l = 0; l < L; l++) {
                const double r = 1.0 / p1[l];
                s1[l] = -dp1[l] * r;
                s2[l] = (dp1[l] * dp1[l] - p1[l] * ddp1[l]) * r * r;
                const double root = std::sqrt(std::max(0.0, 8 * (9 * s2[l] - s1[l] * s1[l])));
                step[l] = 9 / (s1[l] + root);
            }
            any = false;
            for (int l = 0; l < L; l++) {
                if (!active[l]) continue;
                active[l] = false;
                bound[l] = x[l] * scale[l];
                if (!(least[l] > 0)) continue;  // rounding reached the eigenvalue
                if (!(s1[l] > 0) || !std::isfinite(s1[l]) || !std::isfinite(s2[l])) continue;
                if (s1[l] <= tolerance * x[l] * s2[l]) continue;  // lambda_0 - x <= S1 / S2 <= tolerance x
                if (!(step[l] > 0) || !std::isfinite(step[l])) continue;
                x[l] += step[l];
                bound[l] = x[l] * scale[l];
                active[l] = true;
                any = true;
            }
        }
    }

    /** The LDL^T factorizations of T - sigma I, for solve(): O(9) where a dense one is O(9^3). A
        pivot that vanishes, which a shift at an eigenvalue to rounding can cause, is replaced by a
        tiny one: inverse iteration only needs the direction of the solution, which such a pivot
        makes dominant, as it should. */
    struct Shifted {
        double inverse[9][L], l[8][L];  // 1 / the pivots, and L's subdiagonal
    };
    Shifted factorShifted(const double* sigma, double tiny) const {
        Shifted f;
        for (int l = 0; l < L; l++) {
            double q = d[0][l] - sigma[l];
            if (std::abs(q) < tiny) q = tiny;
            f.inverse[0][l] = 1.0 / q;
        }
        for (int i = 1; i < 9; i++) {
            for (int l = 0; l < L; l++) {
                f.l[i - 1][l] = e[i - 1][l] * f.inverse[i - 1][l];
                double q = (d[i][l] - sigma[l]) - f.l[i - 1][l] * e[i - 1][l];
                if (std::abs(q) < tiny) q = tiny;
                f.inverse[i][l] = 1.0 / q;
            }
        }
        return f;
    }
    /** Solves (T - sigma I) y = b in place (b becomes y), lane by lane. */
    static void solve(const Shifted& f, double (&b)[9][L]) {
        for (int i = 1; i < 9; i++)
            for (int l = 0; l < L; l++) b[i][l] -= f.l[i - 1][l] * b[i - 1][l];
        for (int i = 0; i < 9; i++)
            for (int l = 0; l < L; l++) b[i][l] *= f.inverse[i][l];
        for (int i = 7; i >= 0; i--)
            for (int l = 0; l < L; l++) b[i][l] -= f.l[i][l] * b[i + 1][l];
    }

    /** Maps lane @p lane of a vector of the tridiagonal basis back to the original one:
        x = H_0 H_1 ... H_6 y. */
    void toOriginalBasis(const double (&y)[9][L], int lane, Eigen::Matrix<double, 9, 1>& x) const {
        double z[9];
        for (int i = 0; i < 9; i++) z[i] = y[i][lane];
        for (int k = 6; k >= 0; k--) {
            if (beta_[k][lane] == 0) continue;
            double s = 0;
            for (int i = k + 1; i < 9; i++) s += v_[k][i][lane] * z[i];
            s *= beta_[k][lane];
            for (int i = k + 1; i < 9; i++) z[i] -= s * v_[k][i][lane];
        }
        for (int i = 0; i < 9; i++) x(i) = z[i];
    }

private:
    /** The reflection H = I - beta v v^T that maps a[k+1..8][k] onto a multiple of the first axis,
        applied to the trailing block: A <- H A H = A - v w^T - w v^T with p = beta A v and
        w = p - (beta / 2) (p^T v) v. Row and column k are not updated: d[k] and e[k] are read
        from them first (H leaves a[k][k] alone and maps the subcolumn onto alpha e_1). A lane
        whose column is already tridiagonal (a zero subcolumn) has beta = 0, v = w = 0 and so an
        update of exactly zero: no branch per lane. */
    template <int k>
    void reflect(double (&a)[9][9][L]) {
        double(&v)[9][L] = v_[k];
        double norm2[L], beta[L];
        bool any = false;
        for (int l = 0; l < L; l++) norm2[l] = 0;
        for (int i = k + 1; i < 9; i++)
            for (int l = 0; l < L; l++) norm2[l] += a[i][k][l] * a[i][k][l];
        // (Loops with the lane innermost, so that the lanes of each operation run side by side.)
        double head[L], alpha[L];
        for (int l = 0; l < L; l++) {
            head[l] = a[k + 1][k][l];
            alpha[l] = head[l] >= 0 ? -std::sqrt(norm2[l]) : std::sqrt(norm2[l]);
            d[k][l] = a[k][k][l];
        }
        for (int i = 0; i <= k; i++)
            for (int l = 0; l < L; l++) v[i][l] = 0;
        for (int l = 0; l < L; l++) v[k + 1][l] = head[l] - alpha[l];
        for (int i = k + 2; i < 9; i++)
            for (int l = 0; l < L; l++) v[i][l] = a[i][k][l];
        for (int l = 0; l < L; l++) {
            const double vnorm2 = norm2[l] - head[l] * head[l] + v[k + 1][l] * v[k + 1][l];
            const bool reflected = vnorm2 > 0;
            e[k][l] = reflected ? alpha[l] : head[l];
            beta[l] = reflected ? 2.0 / vnorm2 : 0.0;
            beta_[k][l] = beta[l];
            any |= reflected;
        }
        if (!any) return;
        double p[9][L], w[9][L], pv[L];
        for (int i = k + 1; i < 9; i++) {
            double sum[L];
            for (int l = 0; l < L; l++) sum[l] = 0;
            for (int j = k + 1; j < 9; j++)
                for (int l = 0; l < L; l++) sum[l] += a[i][j][l] * v[j][l];
            for (int l = 0; l < L; l++) p[i][l] = beta[l] * sum[l];
        }
        for (int l = 0; l < L; l++) pv[l] = 0;
        for (int i = k + 1; i < 9; i++)
            for (int l = 0; l < L; l++) pv[l] += p[i][l] * v[i][l];
        double half[L];
        for (int l = 0; l < L; l++) half[l] = 0.5 * beta[l] * pv[l];
        for (int i = k + 1; i < 9; i++)
            for (int l = 0; l < L; l++) w[i][l] = p[i][l] - half[l] * v[i][l];
        for (int i = k + 1; i < 9; i++)
            for (int j = k + 1; j < 9; j++)
                for (int l = 0; l < L; l++) a[i][j][l] -= v[i][l] * w[j][l] + w[i][l] * v[j][l];
    }

    double v_[7][9][L], beta_[7][L];  // the Householder reflections, I - beta v v^T
};

}  // namespace detail
}  // namespace beem
}  // namespace cv

#endif  // OPENCV_BEEM_SYMMETRIC_EIGENVALUES_HPP

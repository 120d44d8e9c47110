// This file is part of the beem module. See README.md at the top of the repository.
#include "normal_matrix.hpp"
#include "precomp.hpp"
#include "symmetric_eigenvalues.hpp"

namespace cv {
namespace beem {
namespace detail {

bool nullSpace(const Matrix9d& M, int dimension, Vector9d* basis) {
    const Tridiagonal T(M);
    const double scale = T.trace();
    if (!(scale > 0 && std::isfinite(scale))) return false;
    if (T.countBelow(1e-14 * scale) > dimension) return false;  // rounding leaves ~1e-16 of scale
    const double sigma = T.smallestLowerBound(1e-3, scale) - 1e-15 * scale;
    const Tridiagonal::Shifted shifted = T.factorShifted(sigma, 1e-300);
    double x[9], y[9];
    for (int i = 0; i < 9; i++) {  // a fixed, irregular start that no null space is orthogonal to
        x[i] = 1.0 + 0.1 * i - 0.013 * i * i;
        y[i] = (i % 2 ? -1.0 : 1.0) * (0.5 + 0.07 * i);
    }
    for (int iteration = 0; iteration < 2; iteration++) {
        Tridiagonal::solve(shifted, x);
        double nx = 0;
        for (int i = 0; i < 9; i++) nx += x[i] * x[i];
        nx = std::sqrt(nx);
        if (!(nx > 0 && std::isfinite(nx))) return false;
        const double invX = 1.0 / nx;
        for (int i = 0; i < 9; i++) x[i] *= invX;
        if (dimension == 2) {
            Tridiagonal::solve(shifted, y);
            double xy = 0, ny = 0;
            for (int i = 0; i < 9; i++) xy += x[i] * y[i];
            for (int i = 0; i < 9; i++) y[i] -= xy * x[i];
            for (int i = 0; i < 9; i++) ny += y[i] * y[i];
            ny = std::sqrt(ny);
            if (!(ny > 0 && std::isfinite(ny))) return false;
            const double invY = 1.0 / ny;
            for (int i = 0; i < 9; i++) y[i] *= invY;
        }
    }
    T.toOriginalBasis(x, basis[0]);
    if (dimension == 2) T.toOriginalBasis(y, basis[1]);
    return true;
}

}  // namespace detail
}  // namespace beem
}  // namespace cv

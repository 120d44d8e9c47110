// This file is part of the beem module. See README.md at the top of the repository.
#include "test_precomp.hpp"

// The solver's internals, header-only: the search relies on the two-lane null space giving each
// matrix exactly its one-lane result, so that pairing local-exploration fits changes no sample.
#include "../src/normal_matrix.hpp"

namespace opencv_test {
namespace {

using cv::beem::detail::Matrix9d;
using cv::beem::detail::Vector9d;

// Normal matrices of the kinds the estimator forms: random rows (well conditioned), rows with a
// smaller eighth direction (noisy near-degenerate samples), exactly eight rows (rank 8), fewer
// (a two-dimensional null space or more), and matrices whose first columns are zero below the
// diagonal (reflection steps with nothing to reflect, in one lane while the other reflects).
const int kKinds = 6;
Matrix9d normalMatrix(RNG& rng, int kind) {
    const int rows = kind == 2 ? 8 : kind == 3 ? 7 : 17;
    Eigen::MatrixXd A(rows, 9);
    for (int r = 0; r < rows; r++)
        for (int c = 0; c < 9; c++) A(r, c) = rng.gaussian(1.0);
    if (kind == 1) A.col(8) = A.col(0) + 1e-4 * A.col(8);
    Matrix9d M = A.transpose() * A;
    if (kind >= 4) {
        const int zeroed = kind == 4 ? 1 : 3;  // columns 0, or 0 to 2, with a -0 on a diagonal
        for (int k = 0; k < zeroed; k++) {
            M.row(k).setZero();
            M.col(k).setZero();
            M(k, k) = k == 1 ? -0.0 : 2.5 + k;
        }
    }
    return M;
}

TEST(BEEM_Solvers, two_null_spaces_at_once_give_each_its_own_result_bit_for_bit) {
    RNG rng(7);
    int compared = 0, solved = 0, rejected = 0;
    for (int t = 0; t < 400; t++) {
        const Matrix9d M[2] = {normalMatrix(rng, t % kKinds), normalMatrix(rng, (t / kKinds) % kKinds)};
        for (int dimension = 1; dimension <= 2; dimension++) {
            Vector9d one[2][2], two[2][2];
            bool okOne[2];
            for (int l = 0; l < 2; l++) okOne[l] = cv::beem::detail::nullSpace(M[l], dimension, one[l]);
            const Matrix9d* m[2] = {&M[0], &M[1]};
            Vector9d* b[2] = {two[0], two[1]};
            bool okTwo[2];
            cv::beem::detail::nullSpaces<2>(m, dimension, b, okTwo);
            for (int l = 0; l < 2; l++) {
                ASSERT_EQ(okOne[l], okTwo[l]) << "trial " << t << ", lane " << l;
                compared++;
                if (!okOne[l]) {
                    rejected++;
                    continue;
                }
                solved++;
                for (int k = 0; k < dimension; k++)
                    for (int i = 0; i < 9; i++)
                        ASSERT_EQ(one[l][k](i), two[l][k](i)) << "trial " << t << ", lane " << l;
                // and the vector is the smallest eigenvector's direction
                const Eigen::SelfAdjointEigenSolver<Matrix9d> eig(M[l]);
                const double rayleigh = two[l][0].dot(M[l] * two[l][0]);
                const double lambda0 = eig.eigenvalues()(0);
                EXPECT_NEAR(lambda0, rayleigh, 1e-6 * lambda0 + 1e-12 * M[l].trace()) << "trial " << t;
            }
        }
    }
    EXPECT_EQ(1600, compared);
    EXPECT_GT(solved, 400);
    EXPECT_GT(rejected, 100);  // rank below eight: the lanes must agree on the rejections too
}

}  // namespace
}  // namespace opencv_test

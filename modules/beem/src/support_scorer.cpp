// This file is part of the beem module. See README.md at the top of the repository.
#include "support_scorer.hpp"

#include <limits>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "precomp.hpp"
#include "sampson_margins.hpp"

namespace cv {
namespace beem {
namespace detail {

// C++11 needs the definition of a static member that is bound to a reference (std::min below).
const int SupportScorer::kBlock;

namespace {
// The coordinates of the first Points points (1 or 4) of correspondence i in the float frame
// x~ = (x - origin) * scale, into out[k][0..3][i] (x1, y1, x2, y2 of point k), their magnitudes into
// the maxima @p m, and the extra points' threshold in that frame. The number of points is a template
// parameter, so that the point index is a constant of the unrolled loops and SiftView's accessors
// fold.
template <int Points>
void frameOne(const SiftCorrespondence& c, int i, const double origin[4], double scale,
              float* const out[4][4], float* offThreshold2, float m[4]) {
    const SiftView* views[2] = {&c.v1, &c.v2};
    for (int v = 0; v < 2; v++) {
        const SiftView& w = *views[v];
        const double ox = origin[2 * v], oy = origin[2 * v + 1];
        for (int k = 0; k < Points; k++) {
            const float fx = (float)((w.px(k) - ox) * scale), fy = (float)((w.py(k) - oy) * scale);
            out[k][2 * v][i] = fx;
            out[k][2 * v + 1][i] = fy;
            m[2 * v] = std::max(m[2 * v], std::abs(fx));
            m[2 * v + 1] = std::max(m[2 * v + 1], std::abs(fy));
        }
    }
    offThreshold2[i] = (float)(c.offThreshold2 * scale * scale);
}

#if defined(__SSE2__)
// frameOne's point k in one register (x1, y1, x2, y2), each view's x and y computed together by
// the same double operations as SiftView::px and py (x + l d, then - origin, then * scale), so the
// floats are frameOne's to the bit.
template <int Points>
void frameRegisters(const SiftCorrespondence& c, const __m128d origin[2], __m128d scale, __m128 f[4]) {
    const __m128d half = _mm_set1_pd(SiftView::kHalf), root = _mm_set1_pd(SiftView::kRoot);
    for (int v = 0; v < 2; v++) {
        const SiftView& w = v == 0 ? c.v1 : c.v2;
        const __m128d x = _mm_set_pd(w.y, w.x);
        __m128d p[4] = {x, x, x, x};
        if (Points == 4) {
            // (dx, dy) of k = 1, 2, 3: d1 = (c, s), then d1 cos 120 +- (-s, c) sin 120.
            const __m128d l = _mm_set1_pd(w.l), d1 = _mm_set_pd(w.s, w.c);
            const __m128d a = _mm_mul_pd(d1, half), b = _mm_mul_pd(_mm_set_pd(w.c, -w.s), root);
            p[1] = _mm_add_pd(x, _mm_mul_pd(l, d1));
            p[2] = _mm_add_pd(x, _mm_mul_pd(l, _mm_add_pd(a, b)));
            p[3] = _mm_add_pd(x, _mm_mul_pd(l, _mm_sub_pd(a, b)));
        }
        for (int k = 0; k < Points; k++) {
            const __m128 fk = _mm_cvtpd_ps(_mm_mul_pd(_mm_sub_pd(p[k], origin[v]), scale));
            f[k] = v == 0 ? fk : _mm_movelh_ps(f[k], fk);
        }
    }
}
#endif

// Every correspondence's frameOne. With SSE2, four correspondences at a time, each point's four
// registers transposed into the arrays: the constructor took 170 instructions a correspondence at
// |C| = 2480 (N = 3000, 70% inliers) instead of 243 one at a time, 3.6% of the call's (2.0% at
// N = 300, 2.9% at N = 1000). The last |C| mod 4 go one at a time; the digest of 160 searches
// (N = 100-3000, all the benchmark's rates) is bit-identical to the scalar loop's.
template <int Points>
void fillFloatFrame(const std::vector<SiftCorrespondence>& corr, const double origin[4], double scale,
                    float* const out[4][4], float* offThreshold2, float maxFloat[4]) {
    const int n = (int)corr.size();
    int i = 0;
    float m[4] = {0, 0, 0, 0};
#if defined(__SSE2__)
    const __m128d o[2] = {_mm_loadu_pd(origin), _mm_loadu_pd(origin + 2)}, s = _mm_set1_pd(scale);
    const __m128 absMask = _mm_castsi128_ps(_mm_set1_epi32(0x7fffffff));
    __m128 m4 = _mm_setzero_ps();
    for (; i + 4 <= n; i += 4) {
        __m128 f[4][4];
        for (int q = 0; q < 4; q++) {
            const SiftCorrespondence& c = corr[i + q];
            frameRegisters<Points>(c, o, s, f[q]);
            for (int k = 0; k < Points; k++) m4 = _mm_max_ps(m4, _mm_and_ps(f[q][k], absMask));
            offThreshold2[i + q] = (float)(c.offThreshold2 * scale * scale);
        }
        for (int k = 0; k < Points; k++) {
            _MM_TRANSPOSE4_PS(f[0][k], f[1][k], f[2][k], f[3][k]);
            for (int j = 0; j < 4; j++) _mm_storeu_ps(out[k][j] + i, f[j][k]);
        }
    }
    _mm_storeu_ps(m, m4);
#endif
    for (; i < n; i++) frameOne<Points>(corr[i], i, origin, scale, out, offThreshold2, m);
    for (int j = 0; j < 4; j++) maxFloat[j] = m[j];
}
}  // namespace

SupportScorer::SupportScorer(const std::vector<SiftCorrespondence>& corr, double threshold, bool centresOnly,
                             std::vector<float>* storage)
    : corr_(corr), n_((int)corr.size()), thr2_(threshold * threshold), centresOnly_(centresOnly) {
    // The float frame: the centroid of each view's centres, and one scale for both views (so that
    // the gradient, hence the threshold, scales by one factor) that brings the spread to order one.
    double sum[4] = {0, 0, 0, 0};
    for (const SiftCorrespondence& c : corr) {
        sum[0] += c.x1(0);
        sum[1] += c.y1(0);
        sum[2] += c.x2(0);
        sum[3] += c.y2(0);
    }
    const double count = std::max(1, n_);
    centre1_[0] = sum[0] / count;
    centre1_[1] = sum[1] / count;
    centre2_[0] = sum[2] / count;
    centre2_[1] = sum[3] / count;
    double spread = 0;
    for (const SiftCorrespondence& c : corr)
        spread = std::max(
            spread, std::max(std::max(std::abs(c.x1(0) - centre1_[0]), std::abs(c.y1(0) - centre1_[1])),
                             std::max(std::abs(c.x2(0) - centre2_[0]), std::abs(c.y2(0) - centre2_[1]))));
    scale_ = spread > 0 && std::isfinite(spread) ? 1.0 / spread : 1.0;
    // Only the single-precision copies are kept; the rare double-precision verdicts read the
    // correspondences themselves (a copy of those too was 7% of a call at |C| = 10000).
    const int points = centresOnly_ ? 1 : 4;
    // One block for all the arrays: the caller's (kept from call to call) or the scorer's own.
    std::vector<float>& block = storage ? *storage : ownStorage_;
    block.resize((size_t)(4 * points + 1) * n_);
    float* next = block.data();
    const auto take = [&]() -> float* {
        float* a = next;
        next += n_;
        return a;
    };
    float* out[4][4];
    for (int k = 0; k < points; k++)
        for (int j = 0; j < 4; j++) out[k][j] = take();
    for (int k = 0; k < 4; k++) {
        // Centres only: the other three points are the centre and are never read, so they are not
        // copied (the maxima are the same either way); their arrays are the centre's.
        const int from = k < points ? k : 0;
        fx1_[k] = out[from][0];
        fy1_[k] = out[from][1];
        fx2_[k] = out[from][2];
        fy2_[k] = out[from][3];
    }
    float* offThreshold2 = take();
    fOffThreshold2_ = offThreshold2;
    const double origin[4] = {centre1_[0], centre1_[1], centre2_[0], centre2_[1]};
    float maxFloat[4] = {0, 0, 0, 0};
    if (centresOnly_)
        fillFloatFrame<1>(corr, origin, scale_, out, offThreshold2, maxFloat);
    else
        fillFloatFrame<4>(corr, origin, scale_, out, offThreshold2, maxFloat);
    for (int j = 0; j < 4; j++) {
        maxFloat_[j] = maxFloat[j];
        // |x| <= |origin| + |x - origin|, and |x - origin| is |x~| / scale but for the roundings
        // of x~ (relative 2^-24 and 2^-52): a bound on the largest pixel coordinate, which is all
        // the error bound of the double-precision margins needs.
        maxPixel_[j] = std::abs(origin[j]) + maxFloat[j] / scale_ * (1 + 1e-6);
    }
    fThr2_ = (float)(thr2_ * scale_ * scale_);
}

FloatModel SupportScorer::floatModel(const Eigen::Matrix3d& F) const {
    // x = x~ / scale + centre in each view (x = T x~), so F~ = T2^T F T1 gives the same x2^T F x1,
    // and the gradient in pixels is scale times the one in the frame: r^2 <= thr2 g becomes
    // r^2 <= (thr2 scale^2) g~. Both forms are divided by the norm of F~ (the sign of a margin does
    // not change with the scale of F), which keeps the coefficients of order one.
    const double a = 1 / scale_;
    double G[3][3], Fn[3][3];  // G = F T1, then F~ = T2^T G
    for (int i = 0; i < 3; i++) {
        G[i][0] = a * F(i, 0);
        G[i][1] = a * F(i, 1);
        G[i][2] = centre1_[0] * F(i, 0) + centre1_[1] * F(i, 1) + F(i, 2);
    }
    for (int j = 0; j < 3; j++) {
        Fn[0][j] = a * G[0][j];
        Fn[1][j] = a * G[1][j];
        Fn[2][j] = centre2_[0] * G[0][j] + centre2_[1] * G[1][j] + G[2][j];
    }
    double norm2 = 0;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) norm2 += Fn[i][j] * Fn[i][j];
    FloatModel model;
    if (!(norm2 > 0) || !std::isfinite(norm2)) {  // no float verdict: every point goes to doubles
        for (int k = 0; k < 9; k++) model.f[k] = 0;
        model.g0 = model.r0 = model.r1 = model.p = std::numeric_limits<float>::quiet_NaN();
        return model;
    }
    const double unit = 1 / std::sqrt(norm2);
    double A[3][3], B[3][3];  // |F~| and |F| in those units
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 3; j++) {
            const double fn = Fn[i][j] * unit;
            model.f[3 * i + j] = (float)fn;
            A[i][j] = std::abs(fn);
            B[i][j] = std::abs(F(i, j) * unit);
        }
    }

    // Rounding error bounds (Higham's gamma_k = k u / (1 - k u), u = 2^-24) from the largest
    // coordinates. Each term of a, b, c, d, e goes through at most six roundings (the coefficient,
    // the coordinate, a product, sums), each term of r through six more.
    const double u = 5.9604644775390625e-8;  // 2^-24
    const double g6 = 6 * u / (1 - 6 * u), g11 = 11 * u / (1 - 11 * u);
    const double* X = maxFloat_;                                  // |x1|, |y1|, |x2|, |y2|
    const double la = A[0][0] * X[0] + A[0][1] * X[1] + A[0][2];  // sums of |terms| of a, b, c
    const double lb = A[1][0] * X[0] + A[1][1] * X[1] + A[1][2];
    const double lc = A[2][0] * X[0] + A[2][1] * X[1] + A[2][2];
    const double ld = A[0][0] * X[2] + A[1][0] * X[3] + A[2][0];  // and of d, e
    const double le = A[0][1] * X[2] + A[1][1] * X[3] + A[2][1];
    const double ea = g6 * la, eb = g6 * lb, ec = g6 * lc, ed = g6 * ld, ee = g6 * le;
    const double wr = X[2] * (la + ea) + X[3] * (lb + eb) + (lc + ec);
    const double er = X[2] * ea + X[3] * eb + ec + g6 * wr;  // |r computed - r|
    // |a computed^2 - a^2| <= e_a (2 l_a + e_a), and so on: the part of g's error that is absolute
    const double eg = ea * (2 * la + ea) + eb * (2 * lb + eb) + ed * (2 * ld + ed) + ee * (2 * le + ee);
    // The margin in doubles from pixel coordinates is itself off the exact one by a bound of the
    // same form with u = 2^-53 and the pixel coordinates; 1e-13 is far above it.
    const double* P = maxPixel_;
    const double pa = B[0][0] * P[0] + B[0][1] * P[1] + B[0][2];
    const double pb = B[1][0] * P[0] + B[1][1] * P[1] + B[1][2];
    const double pc = B[2][0] * P[0] + B[2][1] * P[1] + B[2][2];
    const double pd = B[0][0] * P[2] + B[1][0] * P[3] + B[2][0];
    const double pe = B[0][1] * P[2] + B[1][1] * P[3] + B[2][1];
    const double pixelG = pa * pa + pb * pb + pd * pd + pe * pe;
    const double pixelR = P[2] * pa + P[3] * pb + pc;
    const double inDoubles = 1e-13;
    // m = t g - r^2: t e_g + e_r (2 |r| + e_r) for the errors of g and r, gamma_11 t g for g's
    // roundings relative to itself and t's, gamma_3 r^2 for the square and the difference (taken as
    // gamma_11 too). Every constant is doubled, which covers the roundings of the bound's own
    // evaluation in floats.
    model.g0 = (float)(2 * (eg + inDoubles * pixelG * a * a));
    // (A floor keeps the bound from vanishing in float underflow: margins that small go to doubles.)
    model.r0 = (float)std::max(2 * (er * er + inDoubles * pixelR * pixelR), 1e-30);
    model.r1 = (float)(2 * 2 * er);
    model.p = (float)(2 * g11);
    return model;
}

bool SupportScorer::centreConsistent(const double* f, int i) const {
    return siftCentreConsistent(f, corr_[i], thr2_);
}

bool SupportScorer::extraPointsConsistent(const double* f, int i) const {
    return siftExtraPointsConsistent(f, corr_[i]);
}

int SupportScorer::verdicts(const double* f, const FloatModel& model, int start, int count, bool dense,
                            int* consistent, int& centres) const {
    if (centresOnly_ || dense) {
        float lo[kBlock], hi[kBlock];
        if (centresOnly_) {
            // The other three points are the centre, with its threshold: every verdict is that of
            // sampsonMargin in doubles, so the centre's is the four points', at a quarter of the work.
            centreBounds(model, &fx1_[0][start], &fy1_[0][start], &fx2_[0][start], &fy2_[0][start], count,
                         fThr2_, lo, hi);
        } else {
            // Many centres pass: all four points of the whole block in one vectorised pass.
            const float* x1[4] = {&fx1_[0][start], &fx1_[1][start], &fx1_[2][start], &fx1_[3][start]};
            const float* y1[4] = {&fy1_[0][start], &fy1_[1][start], &fy1_[2][start], &fy1_[3][start]};
            const float* x2[4] = {&fx2_[0][start], &fx2_[1][start], &fx2_[2][start], &fx2_[3][start]};
            const float* y2[4] = {&fy2_[0][start], &fy2_[1][start], &fy2_[2][start], &fy2_[3][start]};
            siftConsistencyBounds(model, x1, y1, x2, y2, count, fThr2_, &fOffThreshold2_[start], lo, hi);
        }
        // Without a branch on the float verdict, which goes either way (the branchy loop was 7% of
        // a points-only call on aloe at 1/2 scale); the few points within the float bound of the
        // threshold (or NaN) go to doubles after.
        unsigned char ok[kBlock];
        int unsure = 0;
        for (int j = 0; j < count; j++) {
            ok[j] = lo[j] > 0;
            unsure += !(lo[j] > 0) & !(hi[j] < 0);
        }
        if (unsure) {
            for (int j = 0; j < count; j++)
                if (!(lo[j] > 0) && !(hi[j] < 0))
                    ok[j] = centreConsistent(f, start + j) &&
                            (centresOnly_ || extraPointsConsistent(f, start + j));
        }
        int m = 0;
        for (int j = 0; j < count; j++) {  // written without a branch, kept when consistent
            consistent[m] = start + j;
            m += ok[j];
        }
        centres = m;
        return m;
    }
    // Few centres pass: only theirs are visited, as the set bits of centreCandidates (instead of a
    // loop over the block that listed them and then one that wrote the members: in-process A/B, 5-15%
    // less time at 10% inliers, N = 1000-10000, 2-8% at 20%, the same verdicts). Their other three
    // points are tested without a branch per point, which costs less than the mispredicted exits of
    // testing them one by one. A centre the float pass could not accept is tested again in doubles.
    uint64_t accepted;
    uint64_t candidates = centreCandidates(model, &fx1_[0][start], &fy1_[0][start], &fx2_[0][start],
                                           &fy2_[0][start], count, fThr2_, accepted);
    int m = 0, passed = 0;
    while (candidates) {
        const int j = lowestBit(candidates);
        candidates &= candidates - 1;
        const int i = start + j;
        const bool centre = ((accepted >> j) & 1) || centreConsistent(f, i);
        consistent[m] = i;
        m += centre & extraPointsConsistent(f, i);
        passed++;
    }
    centres = passed;
    return m;
}

int SupportScorer::score(const Eigen::Matrix3d& F, std::vector<int>* members, int bar, int expected) const {
    if (!F.allFinite()) {  // no correspondence is consistent with a model that is not finite
        if (members) members->clear();
        return 0;
    }
    if (members) members->resize(n_);
    int* out = members ? members->data() : nullptr;
    const FloatModel model = floatModel(F);
    double f[9];  // F row by row, for the tests in doubles
    rowMajorCoefficients(F, f);
    int count = 0;
    int scratch[kBlock];  // the members of a block when they are not kept
    // Later blocks follow the one before; the first follows the caller's guess (or the bar: a
    // support that matters exceeds it).
    bool dense = kDenseShare * std::max(bar, expected) >= n_;
    for (int start = 0; start < n_; start += kBlock) {
        const int size = std::min(kBlock, n_ - start);
        // The centres that passed in a block choose how the next one is tested (kDenseShare).
        int centres;
        count += verdicts(f, model, start, size, dense, out ? out + count : scratch, centres);
        dense = kDenseShare * centres >= size;
        if (bar >= 0 && count + (n_ - start - size) <= bar) {
            if (members) members->clear();
            return -1;
        }
    }
    if (members) members->resize(count);
    return count;
}

bool SupportScorer::sequentialTest(const Eigen::Matrix3d& F, double epsilon, double delta,
                                   double logA) const {
    if (!F.allFinite()) return false;
    const double consistentWeight = std::log(delta / epsilon);
    const double inconsistentWeight = std::log((1 - delta) / (1 - epsilon));
    // Not even |C| inconsistent correspondences in a row would reach the bar for "bad" (each
    // consistent one takes evidence away from it when delta <= epsilon): the test
    // cannot reject, and would pass F after a pass over all of C. At a small epsilon that is the
    // rule, not the exception: the global state's best is a raw 2-SIFT support, which is 4-9 of
    // |C| = 1500 when exploitation grew S_best from such a hypothesis (N = 3000, 10% inliers:
    // epsilon 0.006, the test a fifth of the call's time and never a rejection).
    if (delta <= epsilon && n_ * inconsistentWeight < logA) return true;
    double evidence = 0;  // log-likelihood ratio of "bad" over "good"
    // The test decides after tens of correspondences: blocks this small waste few tests.
    const int block = 16;
    const FloatModel model = floatModel(F);
    double f[9];  // F row by row, for the tests in doubles
    rowMajorCoefficients(F, f);
    int consistent[block];
    bool dense = false;
    for (int start = 0; start < n_; start += block) {
        const int size = std::min(block, n_ - start);
        int centres;
        const int m = verdicts(f, model, start, size, dense, consistent, centres);
        dense = kDenseShare * centres >= size;
        for (int j = 0, next = 0; j < size; j++) {
            const bool ok = next < m && consistent[next] == start + j;
            next += ok;
            evidence += ok ? consistentWeight : inconsistentWeight;
            if (evidence >= logA) return false;
            if (evidence <= -logA) return true;
        }
    }
    return true;
}

}  // namespace detail
}  // namespace beem
}  // namespace cv

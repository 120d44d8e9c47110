// This file is part of the beem module. See README.md at the top of the repository.
#include "sampson_margins.hpp"

#include "precomp.hpp"

// GCC and Clang on x86 compile a second copy of the loops for AVX2, chosen at run time; elsewhere
// the second copy is the same as the first and never chosen.
#if (defined(__GNUC__) || defined(__clang__)) && (defined(__x86_64__) || defined(__i386__))
#define BEEM_AVX2_COPY 1
#define BEEM_TARGET_AVX2 __attribute__((target("avx2")))
#include <immintrin.h>
#else
#define BEEM_AVX2_COPY 0
#define BEEM_TARGET_AVX2
#endif

namespace cv {
namespace beem {
namespace detail {

namespace {

// The outputs are __restrict (GCC, Clang and MSVC spell it so): GCC 12 gives up on loops with more
// input streams than it will check against the output at run time.
BEEM_ALWAYS_INLINE void centreBoundsLoop(const FloatModel& model, const float* x1, const float* y1,
                                         const float* x2, const float* y2, int n, float thr2,
                                         float* __restrict lo, float* __restrict hi) {
    const FloatModel m = model;  // a local copy, which the outputs cannot alias
    for (int i = 0; i < n; i++) floatMarginBounds(m, x1[i], y1[i], x2[i], y2[i], thr2, lo[i], hi[i]);
}

BEEM_ALWAYS_INLINE void consistencyBoundsLoop(const FloatModel& model, const float* const x1[4],
                                              const float* const y1[4], const float* const x2[4],
                                              const float* const y2[4], int n, float thr2,
                                              const float* thr2Extra, float* __restrict lo,
                                              float* __restrict hi) {
    const FloatModel m = model;
    const float *x10 = x1[0], *y10 = y1[0], *x20 = x2[0], *y20 = y2[0];
    const float *x11 = x1[1], *y11 = y1[1], *x21 = x2[1], *y21 = y2[1];
    const float *x12 = x1[2], *y12 = y1[2], *x22 = x2[2], *y22 = y2[2];
    const float *x13 = x1[3], *y13 = y1[3], *x23 = x2[3], *y23 = y2[3];
    for (int i = 0; i < n; i++) {
        const float t = thr2Extra[i];
        float l0, h0, l1, h1, l2, h2, l3, h3;
        floatMarginBounds(m, x10[i], y10[i], x20[i], y20[i], thr2, l0, h0);
        floatMarginBounds(m, x11[i], y11[i], x21[i], y21[i], t, l1, h1);
        floatMarginBounds(m, x12[i], y12[i], x22[i], y22[i], t, l2, h2);
        floatMarginBounds(m, x13[i], y13[i], x23[i], y23[i], t, l3, h3);
        lo[i] = std::min(std::min(l0, l1), std::min(l2, l3));
        hi[i] = std::min(std::min(h0, h1), std::min(h2, h3));
    }
}

void centreBoundsDefault(const FloatModel& model, const float* x1, const float* y1, const float* x2,
                         const float* y2, int n, float thr2, float* lo, float* hi) {
    centreBoundsLoop(model, x1, y1, x2, y2, n, thr2, lo, hi);
}

BEEM_TARGET_AVX2 void centreBoundsAvx2(const FloatModel& model, const float* x1, const float* y1,
                                       const float* x2, const float* y2, int n, float thr2, float* lo,
                                       float* hi) {
    centreBoundsLoop(model, x1, y1, x2, y2, n, thr2, lo, hi);
}

// The bits of centreCandidates from the bounds, one point at a time.
BEEM_ALWAYS_INLINE void candidateBits(const float* lo, const float* hi, int from, int n, uint64_t& candidates,
                                      uint64_t& accepted) {
    if (from >= n) return;  // (and no shift by 64)
    uint64_t bit = (uint64_t)1 << from;
    for (int i = from; i < n; i++, bit <<= 1) {
        candidates |= bit & (0 - (uint64_t) !(hi[i] < 0));
        accepted |= bit & (0 - (uint64_t)(lo[i] > 0));
    }
}

uint64_t centreCandidatesDefault(const FloatModel& model, const float* x1, const float* y1, const float* x2,
                                 const float* y2, int n, float thr2, uint64_t& accepted) {
    float lo[64], hi[64];
    centreBoundsLoop(model, x1, y1, x2, y2, n, thr2, lo, hi);
    uint64_t candidates = 0;
    accepted = 0;
    candidateBits(lo, hi, 0, n, candidates, accepted);
    return candidates;
}

BEEM_TARGET_AVX2 uint64_t centreCandidatesAvx2(const FloatModel& model, const float* x1, const float* y1,
                                               const float* x2, const float* y2, int n, float thr2,
                                               uint64_t& accepted) {
    float lo[64], hi[64];
    centreBoundsLoop(model, x1, y1, x2, y2, n, thr2, lo, hi);
    uint64_t candidates = 0;
    accepted = 0;
    int i = 0;
#if BEEM_AVX2_COPY
    // Eight bits a comparison (the same bits one point at a time, as candidateBits: in-process A/B,
    // 10-15% more time at 10% inliers, N = 1000-10000). NLT_UQ: not less, or unordered (a NaN is a
    // candidate); GT_OQ: greater and ordered.
    const __m256 zero = _mm256_setzero_ps();
    for (; i + 8 <= n; i += 8) {
        const __m256 l = _mm256_loadu_ps(lo + i), h = _mm256_loadu_ps(hi + i);
        candidates |= (uint64_t)(unsigned)_mm256_movemask_ps(_mm256_cmp_ps(h, zero, _CMP_NLT_UQ)) << i;
        accepted |= (uint64_t)(unsigned)_mm256_movemask_ps(_mm256_cmp_ps(l, zero, _CMP_GT_OQ)) << i;
    }
#endif
    candidateBits(lo, hi, i, n, candidates, accepted);
    return candidates;
}

void consistencyBoundsDefault(const FloatModel& model, const float* const x1[4], const float* const y1[4],
                              const float* const x2[4], const float* const y2[4], int n, float thr2,
                              const float* thr2Extra, float* lo, float* hi) {
    consistencyBoundsLoop(model, x1, y1, x2, y2, n, thr2, thr2Extra, lo, hi);
}

BEEM_TARGET_AVX2 void consistencyBoundsAvx2(const FloatModel& model, const float* const x1[4],
                                            const float* const y1[4], const float* const x2[4],
                                            const float* const y2[4], int n, float thr2,
                                            const float* thr2Extra, float* lo, float* hi) {
    consistencyBoundsLoop(model, x1, y1, x2, y2, n, thr2, thr2Extra, lo, hi);
}

// OpenCV's CPU detection, which also honours OPENCV_CPU_DISABLE.
bool useAvx2() {
    static const bool use = BEEM_AVX2_COPY && checkHardwareSupport(CV_CPU_AVX2);
    return use;
}

}  // namespace

void centreBounds(const FloatModel& model, const float* x1, const float* y1, const float* x2, const float* y2,
                  int n, float thr2, float* lo, float* hi) {
    (useAvx2() ? centreBoundsAvx2 : centreBoundsDefault)(model, x1, y1, x2, y2, n, thr2, lo, hi);
}

uint64_t centreCandidates(const FloatModel& model, const float* x1, const float* y1, const float* x2,
                          const float* y2, int n, float thr2, uint64_t& accepted) {
    CV_DbgAssert(n >= 0 && n <= 64);
    return (useAvx2() ? centreCandidatesAvx2 : centreCandidatesDefault)(model, x1, y1, x2, y2, n, thr2,
                                                                        accepted);
}

void siftConsistencyBounds(const FloatModel& model, const float* const x1[4], const float* const y1[4],
                           const float* const x2[4], const float* const y2[4], int n, float thr2,
                           const float* thr2Extra, float* lo, float* hi) {
    (useAvx2() ? consistencyBoundsAvx2 : consistencyBoundsDefault)(model, x1, y1, x2, y2, n, thr2, thr2Extra,
                                                                   lo, hi);
}

}  // namespace detail
}  // namespace beem
}  // namespace cv

// This file is part of the beem module. See README.md at the top of the repository.
#include <opencv2/core/hal/hal.hpp>

#include "precomp.hpp"

namespace cv {
namespace beem {

namespace {

const int kGridSize = 501;  // density table over [0, 1], step 0.002, ten times finer than the bandwidths
const double kDensityFloor = 1e-6;  // keeps Bayes' rule defined where neither sample has mass

void checkSample(const std::vector<float>& s, const char* name) {
    if (s.size() < 10)
        CV_Error_(Error::StsBadArg, ("RatioPrior: %s needs at least 10 ratios, got %d", name, (int)s.size()));
    for (size_t i = 0; i < s.size(); i++)
        if (!(s[i] >= 0.f && s[i] <= 1.f))
            CV_Error_(Error::StsOutOfRange,
                      ("RatioPrior: %s[%d] = %g is outside [0, 1]", name, (int)i, (double)s[i]));
}

// Silverman's rule of thumb, robust to heavy tails through the inter-quartile range.
double silvermanBandwidth(const std::vector<float>& sorted) {
    const double n = (double)sorted.size();
    double mean = 0, var = 0;
    for (float v : sorted) mean += v;
    mean /= n;
    for (float v : sorted) var += (v - mean) * (v - mean);
    const double sd = std::sqrt(var / std::max(1.0, n - 1));
    const double iqr = sorted[(size_t)(0.75 * (n - 1))] - sorted[(size_t)(0.25 * (n - 1))];
    double spread = sd;
    if (iqr > 0) spread = std::min(sd, iqr / 1.34);
    return std::max(0.005, 0.9 * spread * std::pow(n, -0.2));
}

// Gaussian KDE tabulated on the grid: the sample is binned at the grid step and convolved with the
// kernel, reflected at 0 and 1 so that the density does not leak out of the ratio's range.
std::vector<float> kdeTable(const std::vector<float>& sorted) {
    const double step = 1.0 / (kGridSize - 1);
    std::vector<double> hist(kGridSize, 0.0);
    for (float v : sorted) hist[(size_t)std::lround(v / step)] += 1.0;
    const double h = silvermanBandwidth(sorted);
    const int radius = (int)std::ceil(4 * h / step);
    std::vector<double> kernel(radius + 1);
    for (int k = 0; k <= radius; k++) kernel[k] = std::exp(-0.5 * (k * step / h) * (k * step / h));
    const double norm = 1.0 / (sorted.size() * h * std::sqrt(2 * CV_PI));
    // The histogram reflected at 0 and 1 into a margin of the kernel's radius on either side (zero
    // beyond a second reflection), so that the sums below need no index arithmetic; they add the
    // same terms in the same order as with the reflections done per term.
    std::vector<double> padded(kGridSize + 2 * radius, 0.0);
    for (int t = -radius; t < kGridSize + radius; t++) {
        int j = t;
        if (j < 0) j = -j;                                // reflection at 0
        if (j >= kGridSize) j = 2 * (kGridSize - 1) - j;  // reflection at 1
        if (j >= 0 && j < kGridSize) padded[t + radius] = hist[j];
    }
    std::vector<float> table(kGridSize);
    for (int g = 0; g < kGridSize; g++) {
        const double* h0 = &padded[g + radius];
        double sum = 0;
        for (int k = -radius; k <= radius; k++) sum += h0[k] * kernel[k < 0 ? -k : k];
        table[g] = (float)(sum * norm);
    }
    return table;
}

// The stretches of the inlier density that the fit tries: 61 steps evenly spaced in log over
// [1/2, 2].
std::vector<double> stretchScales() {
    std::vector<double> scales(61);
    for (int k = 0; k <= 60; k++)
        scales[k] = std::exp(std::log(0.5) + k * (std::log(2.0) - std::log(0.5)) / 60);
    return scales;
}

double empiricalCdf(const std::vector<float>& sorted, double r) {
    return (double)(std::upper_bound(sorted.begin(), sorted.end(), (float)r) - sorted.begin()) /
           sorted.size();
}

// Cells of width 2^-11 over [0, 2): the cell bounds are exact in float.
const int kCdfCells = 4096;
const float kCdfCellsPerUnit = 2048.0f;

std::vector<int> cdfCells(const std::vector<float>& sorted) {
    // cells[g]: the first sample not below g / kCdfCellsPerUnit (a lower bound), in one pass.
    std::vector<int> cells(kCdfCells + 1);
    size_t i = 0;
    for (int g = 0; g <= kCdfCells; g++) {
        const float bound = (float)g / kCdfCellsPerUnit;
        while (i < sorted.size() && sorted[i] < bound) i++;
        cells[g] = (int)i;
    }
    return cells;
}

// The same value as empiricalCdf(sorted, r), from the cell of r and the few samples in it.
double empiricalCdf(const std::vector<float>& sorted, const std::vector<int>& cells, double r) {
    const float x = (float)r;
    if (!(x >= 0) || !(x < (float)kCdfCells / kCdfCellsPerUnit)) return empiricalCdf(sorted, r);
    const int g = std::min((int)(x * kCdfCellsPerUnit), kCdfCells - 1);  // x * 2^11 is exact
    int count = cells[g];
    while (count < cells[g + 1] && sorted[count] <= x) count++;
    return (double)count / sorted.size();
}

// The ratios a fit uses: those at or below the threshold.
std::vector<float> ratiosUsed(const std::vector<float>& ratios, double ratioThreshold) {
    std::vector<float> used;
    used.reserve(ratios.size());
    for (float r : ratios)
        if (r <= ratioThreshold) used.push_back(r);
    return used;
}

std::vector<float> readSample(const FileNode& node, const char* name) {
    if (node.empty()) CV_Error_(Error::StsParseError, ("RatioPrior: node '%s' is missing", name));
    std::vector<float> v;
    node >> v;
    return v;
}

}  // namespace

RatioPrior::RatioPrior(const std::vector<float>& inlierRatios, const std::vector<float>& outlierRatios)
    : inliers_(inlierRatios), outliers_(outlierRatios) {
    checkSample(inliers_, "inlierRatios");
    checkSample(outliers_, "outlierRatios");
    // The shipped samples are stored sorted: the check costs a pass, the sort was 60% of building
    // the default prior (which the first call of a process pays).
    if (!std::is_sorted(inliers_.begin(), inliers_.end())) std::sort(inliers_.begin(), inliers_.end());
    if (!std::is_sorted(outliers_.begin(), outliers_.end())) std::sort(outliers_.begin(), outliers_.end());
    inlierTable_ = kdeTable(inliers_);
    outlierTable_ = kdeTable(outliers_);
    inlierCells_ = cdfCells(inliers_);
    outlierCells_ = cdfCells(outliers_);
}

Ptr<RatioPrior> RatioPrior::load(const String& filename) {
    FileStorage fs(filename, FileStorage::READ);
    if (!fs.isOpened()) CV_Error_(Error::StsError, ("RatioPrior: cannot open '%s'", filename.c_str()));
    Ptr<RatioPrior> prior = makePtr<RatioPrior>(readSample(fs["inlier_ratios"], "inlier_ratios"),
                                                readSample(fs["outlier_ratios"], "outlier_ratios"));
    const FileNode range = fs["inlier_stretch_range"];
    if (!range.empty()) {
        std::vector<double> r;
        range >> r;
        if (r.size() != 2)
            CV_Error_(Error::StsParseError,
                      ("RatioPrior: inlier_stretch_range of '%s' must be two numbers", filename.c_str()));
        prior->setInlierStretchRange(r[0], r[1]);
    }
    return prior;
}

void RatioPrior::write(FileStorage& fs) const {
    fs << "inlier_ratios" << inliers_;
    fs << "outlier_ratios" << outliers_;
    fs << "inlier_stretch_range" << std::vector<double>{stretchLo_, stretchHi_};
}

void RatioPrior::setInlierStretchRange(double lo, double hi) {
    if (shipped_)
        CV_Error(Error::StsError,
                 "RatioPrior::setInlierStretchRange: this is a shipped prior (createDefault), shared by "
                 "every call of the process; change a copy, RatioPrior(inlierSamples(), outlierSamples())");
    if (!(lo > 0 && lo <= hi && std::isfinite(hi)))
        CV_Error_(Error::StsOutOfRange,
                  ("RatioPrior: inlier stretch range [%g, %g] must have 0 < lo <= hi < inf", lo, hi));
    stretchLo_ = lo;
    stretchHi_ = hi;
}

void RatioPrior::save(const String& filename) const {
    FileStorage fs(filename, FileStorage::WRITE);
    if (!fs.isOpened()) CV_Error_(Error::StsError, ("RatioPrior: cannot write '%s'", filename.c_str()));
    write(fs);
}

namespace {
// Linear interpolation in a density table over [0, 1] (kGridSize entries), kDensityFloor outside.
// A free function the fit's loops inline (through the member functions, each bin cost a call: a
// quarter of the fit's instructions).
inline double tableDensity(const float* table, double r) {
    if (!(r >= 0) || r > 1) return kDensityFloor;
    const double pos = r * (kGridSize - 1);
    const int i = std::min((int)pos, kGridSize - 2);
    const double t = pos - i;
    return std::max(kDensityFloor, (1 - t) * table[i] + t * table[i + 1]);
}

// P_in(r) by Bayes' rule from the two density tables, the inlier one stretched by a scale s, each
// density conditioned by its mass below the ratio threshold. The factors that do not depend on r
// are computed once (PosteriorFactors): one division a ratio instead of five (at |C| = 8261 all
// P_in in 0.033 ms instead of 0.048, the same values to rounding and the same search results).
struct PosteriorFactors {
    double invScale;  // 1 / s
    double inlier;    // alpha / (s * inlierMass)
    double outlier;   // (1 - alpha) / outlierMass
    PosteriorFactors(double alpha, double scale, double inlierMass, double outlierMass)
        : invScale(1 / scale), inlier(alpha / (scale * inlierMass)), outlier((1 - alpha) / outlierMass) {}
};

inline double posterior(const float* inlierTable, const float* outlierTable, double r,
                        const PosteriorFactors& k) {
    const double fin = tableDensity(inlierTable, r * k.invScale) * k.inlier;
    const double fout = tableDensity(outlierTable, r) * k.outlier;
    return fin / (fin + fout);
}
}  // namespace

double RatioPrior::densityFromTable(const std::vector<float>& table, double r) const {
    return tableDensity(table.data(), r);
}

double RatioPrior::inlierDensity(double r, double scale) const {
    return densityFromTable(inlierTable_, r / scale) / scale;
}

double RatioPrior::outlierDensity(double r) const { return densityFromTable(outlierTable_, r); }

double RatioPrior::inlierCdf(double r, double scale) const {
    return empiricalCdf(inliers_, inlierCells_, r / scale);
}

double RatioPrior::outlierCdf(double r) const { return empiricalCdf(outliers_, outlierCells_, r); }

double RatioPrior::inlierProbability(double r, double alpha, double scale, double inlierMass,
                                     double outlierMass) const {
    return posterior(inlierTable_.data(), outlierTable_.data(), r,
                     PosteriorFactors(alpha, scale, inlierMass, outlierMass));
}

double RatioPrior::inlierProbability(double r, double alpha, double scale, double ratioThreshold) const {
    // alpha is the inlier rate among the ratios used (r <= r_thresh), so both densities are
    // conditioned on r <= r_thresh.
    return inlierProbability(r, alpha, scale, std::max(1e-12, inlierCdf(ratioThreshold, scale)),
                             std::max(1e-12, outlierCdf(ratioThreshold)));
}

std::vector<double> RatioPrior::inlierProbabilities(const std::vector<float>& ratios, double alpha,
                                                    double scale, double ratioThreshold) const {
    const double inlierMass = std::max(1e-12, inlierCdf(ratioThreshold, scale));
    const double outlierMass = std::max(1e-12, outlierCdf(ratioThreshold));
    std::vector<double> p(ratios.size());
    // inlierProbability's posterior, inline here (through the member, each ratio cost a call).
    const PosteriorFactors factors(alpha, scale, inlierMass, outlierMass);
    for (size_t i = 0; i < ratios.size(); i++)
        p[i] = posterior(inlierTable_.data(), outlierTable_.data(), ratios[i], factors);
    return p;
}

InlierRateFit RatioPrior::fitInlierRate(const std::vector<float>& ratios, double ratioThreshold,
                                        int cdfPoints, bool adaptScale) const {
    CV_Assert(cdfPoints >= 1 && ratioThreshold > 0 && ratioThreshold <= 1);
    std::vector<float> used = ratiosUsed(ratios, ratioThreshold);
    InlierRateFit best;
    if (used.empty()) return best;
    std::sort(used.begin(), used.end());
    // The observed and outlier CDFs at the N_R points do not depend on the inlier scale.
    const double outT = std::max(1e-12, outlierCdf(ratioThreshold));
    std::vector<double> rho(cdfPoints), observed(cdfPoints), outlier(cdfPoints);
    for (int j = 0; j < cdfPoints; j++) {
        rho[j] = (j + 1) * ratioThreshold / (cdfPoints + 1);
        observed[j] = empiricalCdf(used, rho[j]);
        outlier[j] = outlierCdf(rho[j]) / outT;
    }

    // b does not depend on the scale; a is rewritten by every fit (up to 23 of them per call).
    std::vector<double> a(cdfPoints), b(cdfPoints);
    for (int j = 0; j < cdfPoints; j++) b[j] = observed[j] - outlier[j];
    auto fit = [&](double scale) {
        InlierRateFit f;
        f.scale = scale;
        const double inT = inlierCdf(ratioThreshold, scale);
        if (!(inT > 0)) {
            f.alpha = 0;
            f.residual = HUGE_VAL;
            return f;
        }
        double ab = 0, aa = 0;
        for (int j = 0; j < cdfPoints; j++) {
            a[j] = inlierCdf(rho[j], scale) / inT - outlier[j];
            ab += a[j] * b[j];
            aa += a[j] * a[j];
        }
        f.alpha = aa > 0 ? std::min(1.0, std::max(0.0, ab / aa)) : 0;
        double ss = 0;
        for (int j = 0; j < cdfPoints; j++) ss += (b[j] - f.alpha * a[j]) * (b[j] - f.alpha * a[j]);
        f.residual = std::sqrt(ss / cdfPoints);
        return f;
    };

    best = fit(1.0);
    const double noise = 0.4 / std::sqrt((double)used.size());
    if (adaptScale && best.residual > noise) {
        // The inlier density is stretched over [1/2, 2]; a stretched fit is kept only when the
        // learned one is off by more than the sampling noise of an empirical CDF of this many ratios
        // (RMS about 0.3 / sqrt(n) on data drawn from the learned mixture) and the stretch removes
        // a good part of that misfit.
        // The grid is searched coarse to fine: every fourth scale, then the three either side of
        // the best of those (22 fits instead of 61). On 800 synthetic scenes (4 kinds, 10-70%
        // inliers, N = 100-3000) this found the whole grid's best scale on 793, and a residual at
        // most 0.9% above it on the others.
        static const std::vector<double> scales = stretchScales();
        const int last = (int)scales.size() - 1;
        InlierRateFit stretched = best;
        int coarse = -1;
        for (int k = 0; k <= last; k += 4) {
            const InlierRateFit f = fit(scales[k]);
            if (f.residual < stretched.residual) {
                stretched = f;
                coarse = k;
            }
        }
        if (coarse >= 0) {
            for (int k = std::max(0, coarse - 3); k <= std::min(last, coarse + 3); k++) {
                if (k == coarse) continue;
                const InlierRateFit f = fit(scales[k]);
                if (f.residual < stretched.residual) stretched = f;
            }
        }
        if (stretched.residual < 0.6 * best.residual) best = stretched;
    }
    return best;
}

InlierRateFit RatioPrior::fitInlierRateEM(const std::vector<float>& ratios, double ratioThreshold,
                                          int cdfPoints, bool adaptScale) const {
    CV_Assert(cdfPoints >= 1 && ratioThreshold > 0 && ratioThreshold <= 1);
    InlierRateFit best;
    // The ratios binned at 1/125 of the threshold (0.0064 at 0.8, near the smallest KDE bandwidth,
    // 0.005): the likelihood costs the same for any number of correspondences. On the training warps
    // (beem_learn_prior --evaluate) 125 bins gave the errors of 250 to 0.001 (sharp 0.036 against
    // 0.035, degraded 0.059 / 0.060, tilted 0.227 / 0.228, tilted and degraded 0.110 / 0.109, real
    // pairs 0.059 / 0.060; unrelated pairs' mean alpha-hat 0.017 / 0.015) with about 2/3 of the fit's
    // instructions (N = 300 and |C| = 3170).
    // Read where they are, without a copy of the used ones, and binned by a multiplication (with
    // the copy and a division a ratio, the fit took 0.062 ms at |C| = 8261 instead of 0.047).
    // The same pass counts them for the CDF residual at the fit, as fitInlierRate reports it: the
    // empirical CDF at the N_R points by counting each ratio at the first point at or above it (the
    // same counts as a search in the sorted ratios, without the sort: 6% of a call on aloe at 1/2
    // scale).
    // The bins are a constant: their buffers are arrays on the stack (six heap allocations a call
    // fewer).
    const int bins = 125;
    double count[bins] = {0};
    const double toBin = bins / ratioThreshold;
    std::vector<float> rhoAt(cdfPoints);
    for (int j = 0; j < cdfPoints; j++) rhoAt[j] = (float)((j + 1) * ratioThreshold / (cdfPoints + 1));
    std::vector<int> firstAbove(cdfPoints + 1, 0);
    const double toPoint = (cdfPoints + 1) / ratioThreshold;
    size_t used = 0;
    for (float r : ratios) {
        if (!(r <= ratioThreshold)) continue;
        count[std::min(bins - 1, (int)(r * toBin))] += 1;
        used++;
        int j = std::min(cdfPoints - 1, std::max(0, (int)(r * toPoint) - 1));
        while (j > 0 && r <= rhoAt[j - 1]) j--;
        while (j < cdfPoints && r > rhoAt[j]) j++;
        firstAbove[j]++;
    }
    if (used == 0) return best;
    double center[bins], weight[bins];  // of the m bins that hold a ratio
    size_t m = 0;
    for (int b = 0; b < bins; b++)
        if (count[b] > 0) {
            center[m] = (b + 0.5) * ratioThreshold / bins;
            weight[m++] = count[b];
        }
    const double outMass = std::max(1e-12, outlierCdf(ratioThreshold));
    double fo[bins], fi[bins], mix[bins];
    for (size_t b = 0; b < m; b++) fo[b] = outlierDensity(center[b]) / outMass;
    // The stretches tried: 41 even in log over the prior's range ([0.7, 2.5] for SIFT, chosen on the
    // training warps of the default prior; modules/beem/doc/priors.md).
    const double minScale = adaptScale ? stretchLo_ : 1.0, maxScale = adaptScale ? stretchHi_ : 1.0;
    const int steps = maxScale > minScale ? 41 : 1;
    const auto scaleAt = [&](int k) {
        return steps > 1 ? std::exp(std::log(minScale) +
                                    k * (std::log(maxScale) - std::log(minScale)) / (steps - 1))
                         : minScale;
    };
    // The likelihood's maximum over alpha at one stretch. It is concave in alpha: its maximum is
    // where the derivative changes sign, found by Newton steps kept inside a shrinking bracket
    // (bisection when a step leaves it).
    const auto fitAt = [&](double s, double& alpha) {
        const double inMass = inlierCdf(ratioThreshold, s);
        if (!(inMass > 0)) return -HUGE_VAL;
        // inlierDensity(center[b], s) / inMass, inline and with the divisions by s and inMass as
        // multiplications (three divisions a bin were a quarter of a stretch's fit).
        const double invS = 1 / s, toFi = invS / inMass;
        for (size_t b = 0; b < m; b++) fi[b] = tableDensity(inlierTable_.data(), center[b] * invS) * toFi;
        // Even and odd bins in two sums each, which the compiler pairs in SSE2 registers (one sum
        // is a chain of dependent additions: the pass ran at the latency of the division).
        const auto derivatives = [&](double a, double& d1, double& d2) {
            double s1[2] = {0, 0}, s2[2] = {0, 0};
            const double* pi = fi;
            const double* po = fo;
            const double* pw = weight;
            size_t b = 0;
            for (; b + 1 < m; b += 2)
                for (int l = 0; l < 2; l++) {
                    const double t = (pi[b + l] - po[b + l]) / (a * pi[b + l] + (1 - a) * po[b + l]);
                    s1[l] += pw[b + l] * t;
                    s2[l] -= pw[b + l] * t * t;
                }
            for (; b < m; b++) {
                const double t = (pi[b] - po[b]) / (a * pi[b] + (1 - a) * po[b]);
                s1[0] += pw[b] * t;
                s2[0] -= pw[b] * t * t;
            }
            d1 = s1[0] + s1[1];
            d2 = s2[0] + s2[1];
        };
        // Newton from the neighbouring stretch's alpha. An end of [0, 1] is tested only when a step
        // leaves the interval on its side: the maximum is there when the derivative does not change
        // sign (4.4 passes over the bins per stretch instead of 6.4 with both ends tested first).
        double lo = 0, hi = 1, d1, d2;
        double a = alpha > 0 && alpha < 1 ? alpha : 0.5;
        bool loTested = false, hiTested = false;
        for (int it = 0; it < 60 && hi - lo > 1e-9; it++) {
            derivatives(a, d1, d2);
            (d1 > 0 ? lo : hi) = a;
            double next = d2 < 0 ? a - d1 / d2 : 0.5 * (lo + hi);
            if (next >= 1 && !hiTested) {
                hiTested = true;
                double e1, e2;
                derivatives(1, e1, e2);
                if (e1 >= 0) {
                    a = 1;
                    break;
                }
            } else if (next <= 0 && !loTested) {
                loTested = true;
                double e1, e2;
                derivatives(0, e1, e2);
                if (e1 <= 0) {
                    a = 0;
                    break;
                }
            }
            // Converged: tested before the bracket, since at the maximum a has just become one of
            // its ends and a step of rounding size lands on or beyond it (the bisection that then
            // followed walked back to a in ~20 passes: 5.5 passes a stretch on average at
            // N = 300, 3.5 with the test first, alpha the same to 1e-8).
            if (std::abs(next - a) < 1e-9) break;
            if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
            a = next;
        }
        alpha = a;
        // The logarithms by OpenCV's vectorised log64f, all bins in one call (std::log one by one
        // was a quarter of the fit's time).
        for (size_t b = 0; b < m; b++) mix[b] = a * fi[b] + (1 - a) * fo[b];
        hal::log64f(mix, mix, (int)m);
        double logLikelihood = 0;
        for (size_t b = 0; b < m; b++) logLikelihood += weight[b] * mix[b];
        return logLikelihood;
    };
    // Coarse to fine: every eighth stretch, then the stretches 4, 2 and 1 steps either side of the
    // best so far, each pair around the best after the last (12 fits instead of 41). Every fourth
    // stretch and then the three either side of the best of those (17 fits) gave on the training
    // warps the same mean errors to 0.002 (beem_learn_prior --evaluate; degraded 0.059 against
    // 0.061 here, one tilted warp fewer collapsed) and the same search training sets (18140, here
    // 18139), at 1.4 times the fit's instructions, which are a quarter of a call's at N = 300.
    // A coarser grid, 11 stretches (8 fits), gave 18125.
    double bestLogLikelihood = -HUGE_VAL, alpha = 0.5;
    int bestK = -1;
    const auto tryScale = [&](int k) {
        const double ll = fitAt(scaleAt(k), alpha);
        if (ll > bestLogLikelihood) {
            bestLogLikelihood = ll;
            best.alpha = alpha;
            best.scale = scaleAt(k);
            bestK = k;
        }
    };
    const int coarseStep = 8;
    for (int k = 0; k < steps; k += coarseStep) tryScale(k);
    for (int half = coarseStep / 2; half >= 1 && bestK >= 0 && steps > 1; half /= 2) {
        const int centre = bestK;
        alpha = best.alpha;
        if (centre - half >= 0) tryScale(centre - half);
        alpha = best.alpha;
        if (centre + half < steps) tryScale(centre + half);
    }
    // The CDF residual at the fit, from the counts of the first pass.
    const double inT = std::max(1e-12, inlierCdf(ratioThreshold, best.scale));
    double ss = 0;
    int below = 0;
    for (int j = 0; j < cdfPoints; j++) {
        const double rho = (j + 1) * ratioThreshold / (cdfPoints + 1);
        below += firstAbove[j];
        const double model =
            best.alpha * inlierCdf(rho, best.scale) / inT + (1 - best.alpha) * outlierCdf(rho) / outMass;
        const double e = (double)below / used - model;
        ss += e * e;
    }
    best.residual = std::sqrt(ss / cdfPoints);
    return best;
}

}  // namespace beem
}  // namespace cv

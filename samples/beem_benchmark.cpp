// This file is part of the beem module. See README.md at the top of the repository.
//
// The benchmark report of issue #5: BEEM against cv::findFundamentalMat's USAC and RANSAC flags on
// a grid of synthetic scenes (N x inlier rate x degenerate share), with repeated runs. Writes a
// Markdown report (median time and success rate of each method, the BEEM / USAC_DEFAULT time ratio,
// the machine and the command) and a PNG plot. scripts/benchmark.sh runs it for
// modules/beem/doc/benchmark.md.
//
// Everything is measured in this one process, runs interleaved, so that the ratio between methods
// is fair even when the machine is loaded: a background job slows all methods of a run alike.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <opencv2/beem.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <thread>

#include "beem_eval/evaluation.hpp"
#include "beem_eval/real_scenes.hpp"
#include "beem_eval/synthetic_scene.hpp"
#include "benchmark_plot.hpp"

using namespace cv;

namespace {

std::vector<std::string> splitList(const std::string& s) {
    std::vector<std::string> out;
    std::stringstream ss(s);
    std::string item;
    while (std::getline(ss, item, ','))
        if (!item.empty()) out.push_back(item);
    return out;
}

template <typename T>
std::vector<T> parseList(const std::string& s, const char* option) {
    std::vector<T> out;
    for (const std::string& item : splitList(s)) {
        std::istringstream is(item);
        T v;
        if (!(is >> v)) CV_Error_(Error::StsBadArg, ("--%s: cannot read '%s'", option, item.c_str()));
        out.push_back(v);
    }
    if (out.empty()) CV_Error_(Error::StsBadArg, ("--%s: empty list", option));
    return out;
}

std::string firstLineValue(const char* file, const std::string& key) {
    std::ifstream in(file);
    std::string line;
    while (std::getline(in, line))
        if (line.compare(0, key.size(), key) == 0) {
            const size_t colon = line.find(':');
            if (colon != std::string::npos) return line.substr(line.find_first_not_of(" \t", colon + 1));
        }
    return "unknown";
}

std::string loadAverage() {
    std::ifstream in("/proc/loadavg");
    std::string one, five, fifteen;
    if (!(in >> one >> five >> fifteen)) return "unknown";
    return one + " / " + five + " / " + fifteen;
}

std::string utcNow() {
    const std::time_t t = std::time(nullptr);
    char buf[64];
    std::strftime(buf, sizeof(buf), "%Y-%m-%d %H:%M UTC", std::gmtime(&t));
    return buf;
}

std::string cellName(int n, double rate, double share) {
    std::ostringstream s;
    s << "N=" << n << " rate=" << rate << " share=" << share;
    return s.str();
}

// The order in which the methods run on run @p run of a grid cell or a set of real pairs (@p name):
// a permutation drawn afresh for each run (seeded by both, so that a report can be made again), so
// that every method is first, last and after every other one about equally often. A rotation of
// one order (the earlier scheme) spreads the first place but keeps each method's predecessor: BEEM
// always ran after FM_RANSAC, and the USAC flags after each other, whose shared code and tables
// the one before had just used.
std::vector<int> runOrder(size_t methods, const std::string& name, int run) {
    std::vector<int> order(methods);
    for (size_t k = 0; k < methods; k++) order[k] = (int)k;
    uint64 seed = 1469598103934665603ull ^ (uint64)run;
    for (char ch : name) seed = (seed ^ (uchar)ch) * 1099511628211ull;
    RNG rng(seed);
    for (size_t k = 0; k + 1 < methods; k++)
        std::swap(order[k], order[k + rng.uniform(0, (int)(methods - k))]);
    return order;
}

// The state of the caches when a timed call starts (--cache). With each method only after the one
// before it (shared), a USAC flag that follows another finds OpenCV's USAC code and tables in the
// caches, and BEEM, run once per scene, never finds its own: at N = 300 and 70% inliers
// USAC_DEFAULT took 0.13-0.16 ms after another USAC flag and 0.22-0.24 ms after BEEM or a flush of
// the caches, and BEEM 0.17-0.19 ms after itself and 0.24-0.29 ms after anything else (2026-12-25,
// this machine). So every timed call starts from the same state for all methods: cold (the
// default: a buffer twice the size of a 32 MiB last-level cache written first, as the feature
// detection and matching between two estimations in a pipeline would) or warm (the same method
// first runs, untimed, on another scene of the set, as in a loop over many pairs).
enum CacheState { CACHE_COLD, CACHE_WARM, CACHE_SHARED };

CacheState parseCacheState(const std::string& s) {
    if (s == "cold") return CACHE_COLD;
    if (s == "warm") return CACHE_WARM;
    if (s == "shared") return CACHE_SHARED;
    CV_Error(Error::StsBadArg, "--cache must be cold, warm or shared, not '" + s + "'");
}

const char* cacheStateName(CacheState state) {
    return state == CACHE_COLD ? "cold" : state == CACHE_WARM ? "warm" : "shared";
}

const char* cacheStateText(CacheState state) {
    switch (state) {
        case CACHE_COLD:
            return "cold: before each timed call a 64 MiB buffer is written, so that no method finds its "
                   "code or data in the caches (as after the feature detection and matching between two "
                   "estimations)";
        case CACHE_WARM:
            return "warm: before each timed call the same method runs once, untimed, on another scene of "
                   "the set (as in a loop over many pairs)";
        default:
            return "shared: each method finds the caches as the method before it left them";
    }
}

// Brings the caches to @p state before a timed call: the flush, or @p warmUp (the same method's
// untimed call on another scene).
template <typename WarmUp>
void prepareCaches(CacheState state, WarmUp warmUp) {
    if (state == CACHE_COLD) beem::flushCaches();
    if (state == CACHE_WARM) warmUp();
}

// The grid value nearest to the requested one, so that --plot-n=300 works with any --sizes.
template <typename T>
T nearest(const std::vector<T>& values, double wanted, bool logScale) {
    T best = values[0];
    auto d = [&](double v) { return logScale ? std::abs(std::log(v / wanted)) : std::abs(v - wanted); };
    for (T v : values)
        if (d(v) < d(best)) best = v;
    return best;
}

std::string formatMs(double ms) {
    char buf[32];
    if (!std::isfinite(ms)) return "n/a";
    std::snprintf(buf, sizeof(buf), ms < 1 ? "%.3f" : ms < 100 ? "%.2f" : "%.0f", ms);
    return buf;
}

std::string directoryOf(const std::string& path) {
    const size_t slash = path.find_last_of('/');
    return slash == std::string::npos ? "" : path.substr(0, slash);
}

std::string baseName(const std::string& path) {
    const size_t slash = path.find_last_of('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

Scalar methodColor(int method) {
    // BGR, indexed by beem::EvaluatedMethod; BEEM red, the USAC family in distinct hues, RANSAC grey.
    static const Scalar colors[beem::METHOD_COUNT] = {
        Scalar(30, 30, 220),  Scalar(200, 110, 20), Scalar(60, 160, 40),   Scalar(0, 140, 255),
        Scalar(170, 60, 150), Scalar(160, 160, 0),  Scalar(110, 110, 110), Scalar(40, 90, 140)};
    return colors[method];
}

double median(std::vector<double> v) {
    if (v.empty()) return NAN;
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

// Runs of each method on real pairs: time, success (where labelled) and accepted matches.
// The key of points-only BEEM in RealRow's maps: cv::findFundamentalMatBEEM on the keypoints'
// locations and ratios (point samples), as a user with points alone calls it.
const int kPointsOnly = -1;

beem::MethodRun pointsOnlyRun(const beem::TwoViewCase& c, double threshold, int maxIters, int seed) {
    std::vector<Point2f> p1, p2;
    KeyPoint::convert(c.keypoints1, p1);
    KeyPoint::convert(c.keypoints2, p2);
    BEEMParams params;
    params.threshold = threshold;
    params.maxIterations = maxIters;
    params.randomSeed = seed;
    beem::MethodRun run;
    TickMeter tm;
    tm.start();
    run.F = findFundamentalMatBEEM(p1, p2, c.ratios, run.mask, params);
    tm.stop();
    run.milliseconds = tm.getTimeMilli();
    return run;
}

struct RealRow {
    std::string name;
    int usable = 0;
    bool labelled = true;
    std::map<int, std::vector<double>> times, accepted;
    std::map<int, int> successes, runs;
};

// One method's cell of a real pair's row: median ms, (success rate where labelled), mean accepted.
void writeRealCell(std::ostream& md, const RealRow& row, int m) {
    double acc = 0;
    for (double a : row.accepted.at(m)) acc += a;
    acc /= std::max<size_t>(1, row.accepted.at(m).size());
    md << " " << formatMs(median(row.times.at(m)));
    if (row.labelled)
        md << " (" << std::lround(100.0 * row.successes.at(m) / std::max(1, row.runs.at(m))) << "%)";
    md << ", " << std::lround(acc) << " |";
}

// The stage times of BEEM's report, medians over the runs of one grid cell.
struct ProfileRow {
    int n = 0;
    double rate = 0, share = 0;
    std::vector<double> total, input, prior, points, search, refine, usacDefault;
};

// "| a | b |" for the leading columns, one per method, and the BEEM / USAC_DEFAULT ratio; then the
// alignment row ("---:" but for the first @p leftAligned columns).
void writeTableHeader(std::ostream& md, const std::vector<std::string>& leading,
                      const std::vector<int>& methods, bool withRatio, size_t leftAligned) {
    md << "|";
    for (const std::string& c : leading) md << " " << c << " |";
    for (int m : methods) md << " " << beem::methodName(m) << " |";
    if (withRatio) md << " BEEM / USAC_DEFAULT |";
    md << "\n|";
    const size_t columns = leading.size() + methods.size() + (withRatio ? 1 : 0);
    for (size_t k = 0; k < columns; k++) md << (k < leftAligned ? " --- |" : " ---: |");
    md << "\n";
}

std::string formatRatio(double a, double b) {
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%.2f", a / b);
    return buf;
}

// Run r's scene of a grid cell: a dominant plane holding the share, a general scene at share 0.
beem::TwoViewCase cellScene(int n, double rate, double share, int r) {
    beem::SyntheticSceneParams p;
    p.numCorrespondences = n;
    p.inlierRate = rate;
    p.degenerateShare = share;
    p.kind = share > 0 ? beem::SCENE_DOMINANT_PLANE : beem::SCENE_GENERAL;
    p.seed = (uint64)r + 1;
    return beem::usableSubset(beem::makeSyntheticScene(p), 0.8);
}

struct Grid {
    std::vector<int> sizes, methods;
    std::vector<double> rates, shares;

    // f(n, rate, share, cellName) for every cell, in the report's order.
    template <typename F>
    void forEachCell(const F& f) const {
        for (int n : sizes)
            for (double rate : rates)
                for (double share : shares) f(n, rate, share, cellName(n, rate, share));
    }
};

}  // namespace

int main(int argc, char** argv) {
    const String keys =
        "{help h | | print this help}"
        "{runs | 10 | scenes (seeds 1..runs) per grid cell below 0.7 inliers (see --easy-runs), and seeds "
        "of the real pairs; every method runs on each}"
        "{easy-runs | 100 | scenes per grid cell at inlier rates of 0.7 and more, where the methods' times "
        "are close (at least --runs; 0: --runs)}"
        "{sizes | 100,300,1000,3000,10000 | N, putative correspondences per scene}"
        "{rates | 0.1,0.2,0.4,0.7 | inlier rates}"
        "{shares | 0,0.7 | degenerate shares of the inliers (dominant plane when > 0, general scene at 0)}"
        "{methods | BEEM,USAC_DEFAULT,USAC_ACCURATE,USAC_MAGSAC,USAC_PROSAC,FM_RANSAC | beem::methodName's}"
        "{threshold | 1.5 | inlier threshold in px, all methods}"
        "{max-iters | 10000 | iteration cap, all methods}"
        "{threads | 1 | cv::setNumThreads (1: all methods on one core)}"
        "{plot-n | 300 | N of the time-against-inlier-rate panel (nearest grid value)}"
        "{plot-rate | 0.4 | inlier rate of the time-against-N panel (nearest grid value)}"
        "{plot-share | 0.7 | degenerate share of both panels (nearest grid value)}"
        "{out-md | modules/beem/doc/benchmark.md | Markdown report}"
        "{out-png | modules/beem/doc/benchmark.png | plot}"
        "{out-csv | | optional CSV of every cell and method}"
        "{real | true | also time the real pairs: aloe at 1/2 and full size, the chessboard rig, graf1/graf3}"
        "{profile-sizes | 300,1000,3000,10000 | N of the per-stage profile of BEEM (empty: none)}"
        "{cache | cold,warm | cache states at each timed call: cold, warm or shared (see the report); the "
        "grid runs under each, the report's tables are of the first and the time ratios of all}"
        "{command | | the command to quote in the report (scripts/benchmark.sh passes its own)}";
    CommandLineParser parser(argc, argv, keys);
    parser.about("Times BEEM against OpenCV's USAC and RANSAC on synthetic scenes; writes a report, a plot.");
    if (parser.has("help")) {
        parser.printMessage();
        return 0;
    }
    Grid grid;
    const int runs = parser.get<int>("runs");
    // At 70% inliers BEEM's time and USAC_DEFAULT's are within a few percent, and the median of 10
    // scenes moved their ratio by 0.1-0.3 from one benchmark to the next on this machine (at N =
    // 1000: 1.33 in one benchmark, 0.96-0.98 in two runs of 100 scenes the same hour); at lower
    // rates they are 10-50 times apart. Those cells are cheap, so they get more scenes.
    const int easyRuns = parser.get<int>("easy-runs");
    const auto cellRuns = [&](double rate) { return rate >= 0.7 ? std::max(runs, easyRuns) : runs; };
    const double threshold = parser.get<double>("threshold");
    const int maxIters = parser.get<int>("max-iters");
    const int threads = parser.get<int>("threads");
    const std::string outMd = parser.get<std::string>("out-md"), outPng = parser.get<std::string>("out-png");
    const std::string outCsv = parser.get<std::string>("out-csv");
    std::string command = parser.get<std::string>("command");
    const bool withReal = parser.get<bool>("real");
    const std::string profileSizes = parser.get<std::string>("profile-sizes");
    std::vector<CacheState> caches;
    if (!parser.check()) {
        parser.printErrors();
        return 2;
    }
    try {
        for (const std::string& state : splitList(parser.get<std::string>("cache")))
            caches.push_back(parseCacheState(state));
        if (caches.empty()) CV_Error(Error::StsBadArg, "--cache needs at least one cache state");
        grid.sizes = parseList<int>(parser.get<std::string>("sizes"), "sizes");
        grid.rates = parseList<double>(parser.get<std::string>("rates"), "rates");
        grid.shares = parseList<double>(parser.get<std::string>("shares"), "shares");
        for (const std::string& name : splitList(parser.get<std::string>("methods"))) {
            const int m = beem::methodFromName(name);
            if (m < 0) CV_Error_(Error::StsBadArg, ("--methods: unknown method '%s'", name.c_str()));
            grid.methods.push_back(m);
        }
        if (grid.methods.empty()) CV_Error(Error::StsBadArg, "--methods: empty list");
        if (runs < 1) CV_Error(Error::StsBadArg, "--runs must be >= 1");
        if (easyRuns < 0) CV_Error(Error::StsBadArg, "--easy-runs must be >= 0");
    } catch (const cv::Exception& e) {
        std::fprintf(stderr, "%s\n", e.err.c_str());
        return 2;
    }
    if (command.empty()) {
        for (int i = 0; i < argc; i++) command += (i ? " " : "") + std::string(argv[i]);
    }
    // Whether some cell of the grid has --easy-runs scenes.
    bool easyCells = false;
    for (double rate : grid.rates) easyCells |= cellRuns(rate) != runs;

    // OpenCV's USAC runs parts of its search with parallel_for_; BEEM is single-threaded. The target
    // is "on one core", so by default every method gets one thread.
    setNumThreads(threads);
    const std::string loadBefore = loadAverage();
    const auto wallStart = std::chrono::steady_clock::now();

    // The grid under each cache state of --cache; the first state's table is the report's main one.
    std::vector<beem::EvaluationTable> tables(caches.size());
    int failedCalls = 0;  // runs that returned no model, under the first state
    for (size_t state = 0; state < caches.size(); state++) {
        const CacheState cache = caches[state];
        grid.forEachCell([&](int n, double rate, double share, const std::string& cell) {
            const int scenesInCell = cellRuns(rate);
            std::vector<beem::TwoViewCase> scenes;
            for (int r = 0; r < scenesInCell; r++) scenes.push_back(cellScene(n, rate, share, r));
            for (int r = 0; r < scenesInCell; r++) {
                const beem::TwoViewCase& c = scenes[(size_t)r];
                const std::vector<int> order = runOrder(grid.methods.size(), cell, r);
                for (size_t k = 0; k < grid.methods.size(); k++) {
                    const int m = grid.methods[(size_t)order[k]];
                    prepareCaches(cache, [&] {
                        beem::runMethod(scenes[(size_t)((r + 1) % scenesInCell)], m, threshold, maxIters,
                                        r + scenesInCell);
                    });
                    const beem::MethodRun run = beem::runMethod(c, m, threshold, maxIters, r);
                    if (state == 0) failedCalls += run.F.empty();
                    tables[state].add(cell, m, beem::scoreRun(c, run), run.milliseconds);
                }
            }
            std::fprintf(stderr, "%-6s %-32s", cacheStateName(cache), cell.c_str());
            for (int m : grid.methods)
                std::fprintf(stderr, " %s %s ms %.0f%%", beem::methodName(m).c_str(),
                             formatMs(tables[state].medianMilliseconds(cell, m)).c_str(),
                             100 * tables[state].successRate(cell, m));
            std::fprintf(stderr, "\n");
        });
    }
    const beem::EvaluationTable& table = tables[0];
    const CacheState cache = caches[0];

    // ---- Real pairs: every method on the same matches, seeds 0..runs-1, interleaved.
    std::vector<RealRow> realRows;
    if (withReal) {
        std::vector<std::pair<std::string, std::vector<beem::TwoViewCase>>> sets;
        const std::string dir = beem::sampleDataDir();
        sets.push_back({"aloe, 1/2 scale", {beem::makeAloeCase(dir, 0.5)}});
        sets.push_back({"aloe, full size", {beem::makeAloeCase(dir, 1.0)}});
        const beem::ChessboardRig rig = beem::calibrateChessboardRig(dir);
        std::vector<beem::TwoViewCase> pairs;
        for (size_t k = 0; k < rig.pairs.size(); k++) pairs.push_back(beem::makeChessboardCase(rig, k));
        sets.push_back({format("chessboard rig, %d pairs", (int)pairs.size()), pairs});
        beem::TwoViewCase graf = beem::matchImageFiles(dir + "/graf1.png", dir + "/graf3.png");
        graf.labels.clear();  // a plane: F is not unique, no labels
        sets.push_back({"graf1 / graf3 (one plane: F not unique)", {graf}});
        for (const auto& set : sets) {
            RealRow row;
            row.name = set.first;
            std::vector<beem::TwoViewCase> usable;
            for (const beem::TwoViewCase& full : set.second) usable.push_back(beem::usableSubset(full, 0.8));
            for (size_t p = 0; p < usable.size(); p++) {
                const beem::TwoViewCase& c = usable[p];
                row.usable += (int)c.ratios.size();
                row.labelled = row.labelled && !c.labels.empty();
                for (int r = 0; r < runs; r++) {
                    // The methods, and points-only BEEM (kPointsOnly) among them, in a fresh order.
                    const std::vector<int> order = runOrder(grid.methods.size() + 1, row.name, r);
                    for (size_t k = 0; k <= grid.methods.size(); k++) {
                        const size_t slot = (size_t)order[k];
                        const int m = slot < grid.methods.size() ? grid.methods[slot] : kPointsOnly;
                        const auto call = [&](const beem::TwoViewCase& on, int seed) {
                            return m == kPointsOnly ? pointsOnlyRun(on, threshold, maxIters, seed)
                                                    : beem::runMethod(on, m, threshold, maxIters, seed);
                        };
                        // Warm: the set's next pair, or this one with another seed in a set of one.
                        prepareCaches(cache, [&] { call(usable[(p + 1) % usable.size()], r + runs); });
                        const beem::MethodRun run = call(c, r);
                        row.times[m].push_back(run.milliseconds);
                        row.accepted[m].push_back(run.mask.empty() ? 0 : countNonZero(run.mask));
                        row.runs[m]++;
                        if (!c.labels.empty()) row.successes[m] += beem::scoreRun(c, run).success;
                    }
                }
            }
            row.usable /= (int)set.second.size();
            std::fprintf(stderr, "%-40s", row.name.c_str());
            for (int m : grid.methods)
                std::fprintf(stderr, " %s %s ms", beem::methodName(m).c_str(),
                             formatMs(median(row.times[m])).c_str());
            std::fprintf(stderr, "\n");
            realRows.push_back(row);
        }
    }

    // ---- BEEM's stage times (BEEMReport), on the grid's rates and shares at the profile sizes.
    std::vector<ProfileRow> profileRows;
    for (int n : profileSizes.empty() ? std::vector<int>() : parseList<int>(profileSizes, "profile-sizes"))
        for (double rate : grid.rates)
            for (double share : grid.shares) {
                ProfileRow row;
                row.n = n;
                row.rate = rate;
                row.share = share;
                // As many scenes as the grid's cell.
                const int scenesInCell = cellRuns(rate);
                std::vector<beem::TwoViewCase> scenes;
                for (int r = 0; r < scenesInCell; r++) scenes.push_back(cellScene(n, rate, share, r));
                // The grid's cache state before each of the two timed calls.
                const auto prepare = [&](int m, int r) {
                    prepareCaches(cache, [&] {
                        beem::runMethod(scenes[(size_t)((r + 1) % scenesInCell)], m, threshold, maxIters,
                                        r + scenesInCell);
                    });
                };
                for (int r = 0; r < scenesInCell; r++) {
                    const beem::TwoViewCase& c = scenes[(size_t)r];
                    BEEMParams params;
                    params.threshold = threshold;
                    params.maxIterations = maxIters;
                    params.randomSeed = r;
                    BEEMReport report;
                    Mat mask;
                    prepare(beem::METHOD_BEEM, r);
                    // The input made just before the call, as beem::runMethod makes every method's.
                    const std::vector<KeyPoint> keypoints1 = c.keypoints1, keypoints2 = c.keypoints2;
                    const std::vector<float> ratios = c.ratios;
                    const int64 t0 = getTickCount();
                    findFundamentalMatBEEM(keypoints1, keypoints2, ratios, mask, params, report);
                    const double total = 1000.0 * (double)(getTickCount() - t0) / getTickFrequency();
                    row.total.push_back(total);
                    // What the four stages leave out: reading and checking the input, copies and
                    // the ratio test before the first, writing the mask and F after the last.
                    row.input.push_back(total - report.priorTime - report.pointsTime - report.searchTime -
                                        report.refineTime);
                    row.prior.push_back(report.priorTime);
                    row.points.push_back(report.pointsTime);
                    row.search.push_back(report.searchTime);
                    row.refine.push_back(report.refineTime);
                    prepare(beem::METHOD_USAC_DEFAULT, r);
                    row.usacDefault.push_back(
                        beem::runMethod(c, beem::METHOD_USAC_DEFAULT, threshold, maxIters, r).milliseconds);
                }
                profileRows.push_back(row);
            }

    const double wallSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();

    const auto has = [&](int m) {
        return std::find(grid.methods.begin(), grid.methods.end(), m) != grid.methods.end();
    };
    const bool withRatio = has(beem::METHOD_BEEM) && has(beem::METHOD_USAC_DEFAULT);

    // ---- Markdown report
    std::ofstream md(outMd);
    if (!md) {
        std::fprintf(stderr, "cannot write %s\n", outMd.c_str());
        return 1;
    }
    md << "# Benchmark: BEEM against OpenCV's USAC and RANSAC {#beem_benchmark}\n\n"
       << "Generated " << utcNow() << " by\n\n```\n"
       << command << "\n```\n\n"
       << "- Machine: " << firstLineValue("/proc/cpuinfo", "model name") << ", " << getNumberOfCPUs()
       << " logical cores (" << std::thread::hardware_concurrency() << " visible to this process); "
       << "load average (1/5/15 min) " << loadBefore << " at the start, " << loadAverage() << " at the end\n"
       << "- OpenCV " << getVersionString() << "; cv::setNumThreads(" << threads
       << "), cv::getNumThreads() = " << getNumThreads()
       << (threads == 1
               ? ": every method on one core, the target of the comparison. BEEM is single-threaded; "
                 "OpenCV's USAC can search in parallel (in 4.6 only with the USAC_PARALLEL flag, not "
                 "timed here) and other OpenCV code uses parallel_for_, so one thread is set for all\n"
               : "\n")
#ifdef NDEBUG
       << "- Build: optimised (NDEBUG)\n"
#else
       << "- Build: **not** optimised (NDEBUG undefined): the times below are not representative\n"
#endif
       << "- Scenes: makeSyntheticScene, a dominant plane holding the degenerate share of the inliers when "
          "that share is > 0, a general scene otherwise; "
       << runs << " scene" << (runs > 1 ? "s" : "") << " per cell (seeds 1.." << runs << ")"
       << (easyCells ? format(", %d at inlier rates of 0.7 and more (seeds 1..%d), where the times of BEEM "
                              "and USAC_DEFAULT are close (--easy-runs)",
                              cellRuns(1.0), cellRuns(1.0))
                     : std::string())
       << "; every method is given the same correspondences, usableSubset(scene, 0.8). The inlier rate is "
          "that of all N putative correspondences; the ratio test removes more outliers than inliers, so the "
          "methods see a higher rate (about 0.2 at 0.1, 0.6 at 0.4)\n"
       << "- Settings, all methods: threshold " << threshold << " px, maxIters " << maxIters
       << ", confidence 0.99; USAC_PROSAC gets the points sorted by ratio\n"
       << "- Time: the estimator call alone (beem::runMethod), median over the runs (the upper one of "
          "an even count), in ms. In each run all methods work on the same scene one after the other, "
          "in an order drawn for that run (so that each method comes first, last and after each other one "
          "about equally often; with the caches shared, that is all that balances their state), in this "
          "one process\n"
       << "- Caches at each timed call (--cache): " << cacheStateText(cache);
    for (size_t state = 1; state < caches.size(); state++)
        md << "; the grid also ran " << cacheStateText(caches[state])
           << ", whose time ratios follow the table";
    md << "\n"
       << "- BEEM / USAC_DEFAULT: median BEEM time over median USAC_DEFAULT time in the same cell\n"
       << "- Success (the %): beem::isSuccess through beem::scoreRun on the given correspondences: the "
          "mask holds >= 75% of the labelled inliers and >= 50% of those off the degenerate "
          "configuration\n"
       << "- Runs without a model: " << failedCalls << "; wall time " << std::fixed << std::setprecision(0)
       << wallSeconds << " s\n\n";
    md.unsetf(std::ios::floatfield);
    md << std::setprecision(6);  // the grid values as given (0.15, not 0.1)

    md << "Median time in ms (success rate)\n\n";
    writeTableHeader(md, {"N", "inlier rate", "deg. share"}, grid.methods, withRatio, 0);
    std::ofstream csv;
    if (!outCsv.empty()) {
        csv.open(outCsv);
        csv << "n,inlier_rate,degenerate_share,method,runs,median_ms,success_rate\n";
    }
    grid.forEachCell([&](int n, double rate, double share, const std::string& cell) {
        md << "| " << n << " | " << rate << " | " << share << " |";
        for (int m : grid.methods) {
            const double ms = table.medianMilliseconds(cell, m), success = table.successRate(cell, m);
            md << " " << formatMs(ms) << " (" << std::lround(100 * success) << "%) |";
            if (csv.is_open())
                csv << n << "," << rate << "," << share << "," << beem::methodName(m) << "," << cellRuns(rate)
                    << "," << ms << "," << success << "\n";
        }
        if (withRatio)
            md << " "
               << formatRatio(table.medianMilliseconds(cell, beem::METHOD_BEEM),
                              table.medianMilliseconds(cell, beem::METHOD_USAC_DEFAULT))
               << " |";
        md << "\n";
    });

    // The time ratios under every cache state: how far the comparison depends on them.
    const bool withProsac = has(beem::METHOD_USAC_PROSAC);
    if (withRatio && caches.size() > 1) {
        md << "\nMedian BEEM time over the median time of USAC_DEFAULT"
           << (withProsac ? " and of USAC_PROSAC" : "")
           << " in the same cell, under each cache state (the same scenes and seeds)\n\n| N | inlier rate | "
              "deg. share |";
        for (CacheState state : caches)
            md << " " << cacheStateName(state) << ": / USAC_DEFAULT |"
               << (withProsac ? std::string(" ") + cacheStateName(state) + ": / USAC_PROSAC |" : "");
        md << "\n| ---: | ---: | ---: |";
        for (size_t state = 0; state < caches.size(); state++)
            md << (withProsac ? " ---: | ---: |" : " ---: |");
        md << "\n";
        grid.forEachCell([&](int n, double rate, double share, const std::string& cell) {
            md << "| " << n << " | " << rate << " | " << share << " |";
            for (const beem::EvaluationTable& t : tables) {
                const double beemMs = t.medianMilliseconds(cell, beem::METHOD_BEEM);
                md << " " << formatRatio(beemMs, t.medianMilliseconds(cell, beem::METHOD_USAC_DEFAULT))
                   << " |";
                if (withProsac)
                    md << " " << formatRatio(beemMs, t.medianMilliseconds(cell, beem::METHOD_USAC_PROSAC))
                       << " |";
            }
            md << "\n";
        });
    }

    if (!realRows.empty()) {
        md << "\n## Real pairs\n\nSIFT matches of the setup's images (`opencv-doc`), usable (ratio <= 0.8), "
              "every "
              "method on the same matches, seeds 0.."
           << runs - 1
           << ", interleaved. Median ms, (success rate where the pair is labelled), mean accepted matches; "
              "the chessboard row pools its pairs' runs.\n\n";
        writeTableHeader(md, {"pair", "usable N"}, grid.methods, withRatio, 1);
        for (const RealRow& row : realRows) {
            md << "| " << row.name << " | " << row.usable << " |";
            for (int m : grid.methods) {
                writeRealCell(md, row, m);
            }
            if (withRatio)
                md << " "
                   << formatRatio(median(row.times.at(beem::METHOD_BEEM)),
                                  median(row.times.at(beem::METHOD_USAC_DEFAULT)))
                   << " |";
            md << "\n";
        }
    }
    if (!realRows.empty()) {
        md << "\n### Points only\n\nThe same pairs and runs: BEEM on the keypoints' locations and ratios "
              "alone "
              "(`findFundamentalMatBEEM(points1, points2, ratios, ...)`, seven-point samples), as a user "
              "with "
              "points from another detector or from optical flow calls it, against USAC_DEFAULT of the table "
              "above.\n\n"
              "| pair | BEEM, points only | USAC_DEFAULT | BEEM, points only / USAC_DEFAULT |\n"
              "| --- | ---: | ---: | ---: |\n";
        for (const RealRow& row : realRows) {
            md << "| " << row.name << " |";
            for (int m : {kPointsOnly, (int)beem::METHOD_USAC_DEFAULT}) {
                if (!row.times.count(m)) {
                    md << " - |";
                    continue;
                }
                writeRealCell(md, row, m);
            }
            if (row.times.count(beem::METHOD_USAC_DEFAULT))
                md << " "
                   << formatRatio(median(row.times.at(kPointsOnly)),
                                  median(row.times.at(beem::METHOD_USAC_DEFAULT)))
                   << " |";
            else
                md << " - |";
            md << "\n";
        }
    }
    if (!profileRows.empty()) {
        md << "\n## Where BEEM's time goes\n\nBEEMReport's stage times, median ms over the runs of each cell "
              "(each column its own median): reading and checking the input, the copies and the ratio test, "
              "and writing the mask and F (input: the whole call less the four stages), the inlier-rate "
              "fit and P_in (prior), the four points of every keypoint (points), the search of Algorithm 1 "
              "with the scorer's set-up (search), the final rank-2 refit (refine), and the whole call; then "
              "USAC_DEFAULT's call on "
              "the same scenes, run after BEEM's, each call from the grid's first cache state, and BEEM's "
              "search and refit together against it.\n\n"
              "| N | inlier rate | deg. share | input | prior | points | search | refine | total | "
              "USAC_DEFAULT | (search + refine) / USAC_DEFAULT |\n"
              "| ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
        for (const ProfileRow& row : profileRows) {
            std::vector<double> core(row.search.size());
            for (size_t r = 0; r < core.size(); r++) core[r] = row.search[r] + row.refine[r];
            md << "| " << row.n << " | " << row.rate << " | " << row.share << " | "
               << formatMs(median(row.input)) << " | " << formatMs(median(row.prior)) << " | "
               << formatMs(median(row.points)) << " | " << formatMs(median(row.search)) << " | "
               << formatMs(median(row.refine)) << " | " << formatMs(median(row.total)) << " | "
               << formatMs(median(row.usacDefault)) << " | "
               << format("%.2f", median(core) / median(row.usacDefault)) << " |\n";
        }
    }

    // ---- Plot: time against inlier rate at one N, time against N at one inlier rate.
    const int plotN = nearest(grid.sizes, parser.get<double>("plot-n"), true);
    const double plotRate = nearest(grid.rates, parser.get<double>("plot-rate"), false);
    const double plotShare = nearest(grid.shares, parser.get<double>("plot-share"), false);
    benchmark_plot::Panel byRate, bySize;
    std::ostringstream t1, t2;
    t1 << "time against inlier rate, N = " << plotN << ", degenerate share " << plotShare;
    t2 << "time against N, inlier rate " << plotRate << ", degenerate share " << plotShare;
    byRate.title = t1.str();
    byRate.xLabel = "inlier rate (of all N, before the ratio test)";
    byRate.xTicks = grid.rates;
    bySize.title = t2.str();
    bySize.xLabel = "N (putative correspondences, log scale)";
    bySize.logX = true;
    for (int n : grid.sizes) bySize.xTicks.push_back(n);
    for (int m : grid.methods) {
        benchmark_plot::Series s;
        s.name = beem::methodName(m);
        s.color = methodColor(m);
        s.thickness = m == beem::METHOD_BEEM ? 3 : 2;
        benchmark_plot::Series a = s, b = s;
        for (double rate : grid.rates) {
            const std::string cell = cellName(plotN, rate, plotShare);
            a.points.emplace_back(rate, table.medianMilliseconds(cell, m));
            a.filled.push_back(table.successRate(cell, m) >= 0.5);
        }
        for (int n : grid.sizes) {
            const std::string cell = cellName(n, plotRate, plotShare);
            b.points.emplace_back(n, table.medianMilliseconds(cell, m));
            b.filled.push_back(table.successRate(cell, m) >= 0.5);
        }
        byRate.series.push_back(a);
        bySize.series.push_back(b);
    }
    std::ostringstream title;
    title << "Median time per call (ms, log scale), " << runs << " runs per point"
          << (easyCells ? format(" (%d at inlier rates >= 0.7)", cellRuns(1.0)) : std::string()) << ", "
          << getNumThreads() << " thread" << (getNumThreads() > 1 ? "s" : "") << ", OpenCV "
          << getVersionString();
    const Mat plot =
        benchmark_plot::drawLogTimePlot({byRate, bySize}, title.str(), "hollow marker:\nsuccess < 50%");
    // Maximum compression: the plot is committed and regenerated, and level 9 halves the file.
    if (!imwrite(outPng, plot, {IMWRITE_PNG_COMPRESSION, 9})) {
        std::fprintf(stderr, "cannot write %s\n", outPng.c_str());
        return 1;
    }
    const std::string pngRef = directoryOf(outPng) == directoryOf(outMd) ? baseName(outPng) : outPng;
    md << "\n![Median time against inlier rate and against N](" << pngRef << ")\n";
    md << "\nTime and memory at N = 100000, and hopeless against solvable input: "
          "[bounded-cost.md](bounded-cost.md).\n";
    std::printf("wrote %s and %s (%.0f s)\n", outMd.c_str(), outPng.c_str(), wallSeconds);
    return 0;
}

// This file is part of the beem module. See README.md at the top of the repository.
//
// The training sets of the search's constants (train and test apart: modules/beem/doc/priors.md).
// The scene kinds and ranges of the accuracy table's synthetic sets, plus two at N = 100, on scene
// seeds from 100000 up, which no test, perf test or benchmark uses. Prints BEEM's success, median
// time, mean samples drawn (BEEMReport::iterations) and the runs that returned no model, per set
// with the default BEEMParams:
//
//   build/samples/beem_search_training [--scale=K] [--settled=S] [--limit=L] [--unrelated=U]
//                                      [--search-seed=O]
//
// --scale=K (1 to 12) runs K times the scenes of each set, on the next seeds and a finer grid of
// rates and shares: a change of a few successes in 360 is then told apart from chance.
// --settled=S sets BEEMParams::exploitationSettledSamples (0: the paper's exploitation).
// --search-seed=O adds O to each run's BEEMParams::randomSeed: other searches on the same scenes,
// to tell a change in success from the luck of one set of search trajectories.
// --limit=L sets BEEMParams::outlierSupportLimit. With --scale=12, L = 0.0084 (the largest support
// rate of the learned SIFT P_om) instead of 0.035 lost 20 of 960 runs at N = 100 (4477 against 4457
// of 4560; "no model" 8 against 13): a partial S_best then reaches P_q = 1 early and is confirmed
// by global samples instead of being grown by local exploration. 0.02, 0.015 and 0.0126 lost 11,
// 18 and 24.
// --unrelated=U sets BEEMParams::unrelatedInlierRate (0: every scene is searched).
// --cell=N,rate,share runs one cell of the benchmark's kind instead of the sets (a dominant plane
// holding the share, a general scene at share 0; searched with BEEMParams::randomSeed = scene seed
// - 1 + search seed, as scripts/benchmark.sh does) on scene seeds --cell-seeds=FIRST-LAST, which
// should be 300000 or more so that no test or benchmark scene is among them. The N = 100, 10%
// cells on seeds 300000-300999 chose BEEMParams::wholeSmallBestFit, the refinement's pencil and
// BEEMParams::planeAndParallax (--parallax=0 turns it off).
// --twins=T gives each correspondence of every scene a location twin with probability T
// (beem::addLocationTwins: another orientation at the same two places, as SIFT gives; 0.12 is the
// share of the prior's real training pairs), and --locations=0 turns BEEMParams::countLocationsOnce
// off: with --scale=12 and T = 0.12, 4506 of 4560 successes and 107 samples a search with the rule,
// 4417 and 272 without it (the chance supports of twinned wrong matches reach P_q near 1, and local
// exploration around them runs for hundreds of samples), 4511 and 94 without twins.
// --two-planes=0 turns BEEMParams::completeTwoPlanes off: with --scale=12 and search seeds 0, 7000,
// 13000 and 29000, 18026 of 18240 successes against 18086 with it (repeated structure 1822 against
// 1879 of 1920).
// --unlikely=0 turns BEEMParams::exploitUnlikelySupports off: with the same seeds, 18086 of 18240
// successes against 18107 with it (repeated structure 1879 against 1896 of 1920).
// --chance=0 turns BEEMParams::skipChanceSupports off: with the same seeds, 18108 of 18240 successes
// either way, in 53.0 samples a search instead of 49.8 on the several-regions set at N = 1000.
// --global-sweep=0 turns BEEMParams::globalSamplesInSweep off: with the same seeds, 18107 of 18240
// successes against 18140 with it (repeated structure 1895 against 1918 of 1920).
// --real-pairs also runs the prior's training image pairs (beem::priorTrainingUnrelatedPairs in both
// directions and beem::priorTrainingRealPairs, seeds 0-9 plus the search seed), which no test uses:
// per pair alpha-hat, the runs that return a model (on an unrelated pair, every one is wrong) and
// the best supports.
//
// A constant of the search that is compiled in (SupportDegeneracy's, or the bar of local
// exploration in beem_search.cpp) is checked by changing it, rebuilding and running this again.
#include <algorithm>
#include <climits>
#include <cstdio>
#include <opencv2/beem.hpp>

#include "beem_eval/evaluation.hpp"
#include "beem_eval/real_scenes.hpp"
#include "beem_eval/synthetic_scene.hpp"

using namespace cv;

namespace {

struct TrainingSet {
    const char* name;
    int kind, n;
    double rate0, rate1, share0, share1;
    int runs;
};

const TrainingSet kSets[] = {
    {"small region, N=300", beem::SCENE_SMALL_REGION, 300, 0.08, 0.155, 0.7, 0.9, 40},
    {"dominant plane, N=300", beem::SCENE_DOMINANT_PLANE, 300, 0.08, 0.155, 0.7, 0.9, 40},
    {"several regions, N=300", beem::SCENE_SEVERAL_REGIONS, 300, 0.08, 0.155, 0.7, 0.9, 40},
    {"no degeneracy, N=300", beem::SCENE_GENERAL, 300, 0.05, 0.105, 0, 0, 40},
    {"small region, N=100", beem::SCENE_SMALL_REGION, 100, 0.17, 0.41, 0, 0.5, 40},
    {"dominant plane, N=1000", beem::SCENE_DOMINANT_PLANE, 1000, 0.08, 0.155, 0.7, 0.9, 20},
    {"several regions, N=1000", beem::SCENE_SEVERAL_REGIONS, 1000, 0.05, 0.076, 0.5, 0.7, 20},
    {"repeated structure, N=300", beem::SCENE_REPEATED_STRUCTURE, 300, 0.1, 0.2, 0.5, 0.67, 40},
    {"dominant plane, N=100", beem::SCENE_DOMINANT_PLANE, 100, 0.1, 0.3, 0.7, 0.95, 40},
    {"no degeneracy, N=100", beem::SCENE_GENERAL, 100, 0.1, 0.3, 0, 0, 40},
    // The easy scenes that most calls are (issue #11): where exploitation is most of the cost.
    {"no degeneracy, N=1000, many inliers", beem::SCENE_GENERAL, 1000, 0.5, 0.9, 0, 0, 20},
};

}  // namespace

int main(int argc, char** argv) {
    const CommandLineParser parser(
        argc, argv,
        "{help h | | print this help}"
        "{scale | 1 | scenes per set, times the default (1 to 12)}"
        "{settled | -1 | BEEMParams::exploitationSettledSamples (-1: its default)}"
        "{limit | -1 | BEEMParams::outlierSupportLimit (-1: its default)}"
        "{unrelated | -1 | BEEMParams::unrelatedInlierRate (-1: its default)}"
        "{whole | -1 | BEEMParams::wholeSmallBestFit (0 or 1; -1: its default)}"
        "{parallax | -1 | BEEMParams::planeAndParallax (0 or 1; -1: its default)}"
        "{two-planes | -1 | BEEMParams::completeTwoPlanes (0 or 1; -1: its default)}"
        "{unlikely | -1 | BEEMParams::exploitUnlikelySupports (0 or 1; -1: its default)}"
        "{chance | -1 | BEEMParams::skipChanceSupports (0 or 1; -1: its default)}"
        "{global-sweep | -1 | BEEMParams::globalSamplesInSweep (0 or 1; -1: its default)}"
        "{twins | 0 | share of the correspondences given a location twin (beem::addLocationTwins)}"
        "{locations | -1 | BEEMParams::countLocationsOnce (0 or 1; -1: its default)}"
        "{search-seed | 0 | added to each BEEMParams::randomSeed}"
        "{real-pairs | false | also the prior's training image pairs (needs opencv-doc)}"
        "{cell | | N,rate,share: one benchmark-like cell instead of the sets}"
        "{cell-seeds | 300000-300999 | FIRST-LAST scene seeds of --cell}");
    if (parser.has("help")) {
        std::printf("beem_search_training: BEEM's success and time on the search's training sets\n");
        parser.printMessage();
        return 0;
    }
    // At most 12: the seeds of a set (and its retries, 500 up) stay below the next set's.
    const int scale = parser.get<int>("scale"), settled = parser.get<int>("settled");
    const double limit = parser.get<double>("limit"), unrelated = parser.get<double>("unrelated");
    const int whole = parser.get<int>("whole");
    const int parallax = parser.get<int>("parallax");
    const int twoPlanes = parser.get<int>("two-planes");
    const int unlikely = parser.get<int>("unlikely");
    const int chance = parser.get<int>("chance");
    const int globalSweep = parser.get<int>("global-sweep");
    const int searchSeed = parser.get<int>("search-seed");
    const double twins = parser.get<double>("twins");
    const int locations = parser.get<int>("locations");
    if (!(twins >= 0 && twins <= 1)) {
        std::fprintf(stderr, "beem_search_training: --twins must be in [0, 1]\n");
        return 1;
    }
    // A scene with location twins added (none at --twins=0), before the ratio test as a matcher's
    // output would have them.
    const auto scene = [&](const beem::SyntheticSceneParams& p) {
        beem::TwoViewCase c = beem::makeSyntheticScene(p);
        if (twins > 0) beem::addLocationTwins(c, twins, p.seed);
        return beem::usableSubset(c);
    };
    if (scale < 1 || scale > 12) {
        std::fprintf(stderr, "beem_search_training: --scale must be 1 to 12\n");
        return 1;
    }
    setNumThreads(1);
    const auto withOptions = [&](int seed) {
        BEEMParams p;
        p.randomSeed = seed + searchSeed;
        if (settled >= 0) p.exploitationSettledSamples = settled;
        if (limit >= 0) p.outlierSupportLimit = limit;
        if (unrelated >= 0) p.unrelatedInlierRate = unrelated;
        if (whole >= 0) p.wholeSmallBestFit = whole != 0;
        if (parallax >= 0) p.planeAndParallax = parallax != 0;
        if (twoPlanes >= 0) p.completeTwoPlanes = twoPlanes != 0;
        if (unlikely >= 0) p.exploitUnlikelySupports = unlikely != 0;
        if (chance >= 0) p.skipChanceSupports = chance != 0;
        if (globalSweep >= 0) p.globalSamplesInSweep = globalSweep != 0;
        if (locations >= 0) p.countLocationsOnce = locations != 0;
        return p;
    };
    const std::string cell = parser.get<std::string>("cell");
    if (!cell.empty()) {
        int n = 0, first = 0, last = -1;
        double rate = 0, share = 0;
        if (std::sscanf(cell.c_str(), "%d,%lf,%lf", &n, &rate, &share) != 3 ||
            std::sscanf(parser.get<std::string>("cell-seeds").c_str(), "%d-%d", &first, &last) != 2 ||
            first > last) {
            std::fprintf(stderr, "beem_search_training: --cell=N,rate,share and --cell-seeds=FIRST-LAST\n");
            return 1;
        }
        int good = 0, empty = 0;
        double samples = 0;
        for (int seed = first; seed <= last; seed++) {
            beem::SyntheticSceneParams p;
            p.numCorrespondences = n;
            p.inlierRate = rate;
            p.degenerateShare = share;
            p.kind = share > 0 ? beem::SCENE_DOMINANT_PLANE : beem::SCENE_GENERAL;
            p.seed = (uint64)seed;
            const beem::TwoViewCase c = scene(p);
            Mat mask;
            BEEMReport report;
            const Mat F = findFundamentalMatBEEM(c.keypoints1, c.keypoints2, c.ratios, mask,
                                                 withOptions(seed - 1), report);
            good += !F.empty() && beem::isSuccess(c, mask);
            empty += F.empty();
            samples += report.iterations;
        }
        const int runs = last - first + 1;
        std::printf(
            "N = %d, inlier rate %g, degenerate share %g, seeds %d-%d: success %d / %d, no model %d, "
            "mean samples %.1f\n",
            n, rate, share, first, last, good, runs, empty, samples / runs);
        return 0;
    }
    int allGood = 0, allRuns = 0, allEmpty = 0;
    double allSamples = 0;
    std::printf(
        "| training set | success | no model | median ms | mean samples |\n| --- | ---: | ---: | ---: | ---: "
        "|\n");
    for (size_t row = 0; row < sizeof(kSets) / sizeof(kSets[0]); row++) {
        TrainingSet set = kSets[row];
        set.runs *= scale;
        int good = 0, empty = 0;
        double samples = 0;
        std::vector<double> ms;
        for (int i = 0; i < set.runs; i++) {
            // Rate and share step through their ranges in different orders, as in the accuracy table.
            const double f = (double)i / (set.runs - 1), g = (double)((7 * i) % set.runs) / (set.runs - 1);
            beem::SyntheticSceneParams p;
            p.kind = set.kind;
            p.numCorrespondences = set.n;
            p.inlierRate = set.rate0 + (set.rate1 - set.rate0) * f;
            p.degenerateShare = set.share0 + (set.share1 - set.share0) * g;
            p.seed = 100000 + 1000 * (uint64)row + (uint64)i;
            beem::TwoViewCase c;
            try {
                c = scene(p);
            } catch (const cv::Exception&) {  // no room for the repeated-structure outliers: another scene
                p.seed += 500;
                c = scene(p);
            }
            const BEEMParams params = withOptions(i);
            Mat mask;
            BEEMReport report;
            TickMeter tm;
            tm.start();
            const Mat F = findFundamentalMatBEEM(c.keypoints1, c.keypoints2, c.ratios, mask, params, report);
            tm.stop();
            samples += report.iterations;
            ms.push_back(tm.getTimeMilli());
            good += !F.empty() && beem::isSuccess(c, mask);
            empty += F.empty();
        }
        std::sort(ms.begin(), ms.end());
        std::printf("| %s | %d / %d | %d | %.3f | %.1f |\n", set.name, good, set.runs, empty,
                    ms[ms.size() / 2], samples / set.runs);
        allSamples += samples;
        allGood += good;
        allEmpty += empty;
        allRuns += set.runs;
    }
    std::printf("| all | %d / %d | %d | | %.1f |\n", allGood, allRuns, allEmpty, allSamples / allRuns);
    if (parser.get<bool>("real-pairs")) {
        std::vector<std::pair<std::string, std::string>> unrelatedPairs;
        for (const auto& u : beem::priorTrainingUnrelatedPairs()) {
            unrelatedPairs.push_back(u);
            unrelatedPairs.emplace_back(u.second, u.first);
        }
        std::printf("\n| training image pair | usable N | alpha-hat | runs with a model | best supports |\n");
        std::printf("| --- | ---: | ---: | ---: | --- |\n");
        int wrong = 0;
        for (int kind = 0; kind < 2; kind++) {
            const auto& pairs = kind == 0 ? unrelatedPairs : beem::priorTrainingRealPairs();
            for (const auto& pair : pairs) {
                // The SIFT matches of the two images (the real pairs' geometry is not known here: their
                // rows say whether a model is found, not whether it is right).
                const std::string dir = beem::sampleDataDir() + "/";
                const beem::TwoViewCase c =
                    beem::usableSubset(beem::makeUnrelatedCase(dir + pair.first, dir + pair.second));
                int models = 0, lo = INT_MAX, hi = 0;
                double alpha = 0;
                for (int seed = 0; seed < 10; seed++) {
                    BEEMReport report;
                    models += !findFundamentalMatBEEM(c.keypoints1, c.keypoints2, c.ratios, noArray(),
                                                      withOptions(seed), report)
                                   .empty();
                    lo = std::min(lo, report.bestSupport);
                    hi = std::max(hi, report.bestSupport);
                    alpha = report.estimatedInlierRate;
                }
                if (kind == 0) wrong += models;
                std::printf("| %s %s / %s | %zu | %.3f | %d / 10 | %d-%d |\n",
                            kind == 0 ? "unrelated" : "real", pair.first.c_str(), pair.second.c_str(),
                            c.ratios.size(), alpha, models, lo, hi);
            }
        }
        std::printf("\nModels returned on unrelated pairs: %d of %zu runs\n", wrong,
                    10 * unrelatedPairs.size());
    }
    return 0;
}

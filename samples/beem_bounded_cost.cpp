// This file is part of the beem module. See README.md at the top of the repository.
//
// The cost of one large call (issue #15): time and peak memory of findFundamentalMatBEEM on one
// synthetic scene, solvable (inliers spread in depth) or hopeless (every match wrong), for each of
// several maxIterations. Run one scene per process, so that the peak resident size is that call's:
//
//   build/samples/beem_bounded_cost --n=100000 --rate=0.3 --max-iters=1000,10000,100000
//   build/samples/beem_bounded_cost --n=100000 --rate=0
//
// --unrelated=U sets BEEMParams::unrelatedInlierRate. This scene's random matches are searched
// either way: its ratios are not drawn from the prior, and alpha-hat comes out above the default
// 0.05. Real unrelated pairs mostly end before the search (BEEMReport::STOP_UNRELATED).
// --parallax=0 turns BEEMParams::planeAndParallax off: its small supports are completed off their
// plane, at a cost bounded by the candidates it counts.
// --chance=0 turns BEEMParams::skipChanceSupports off (the paper's exploitation of every largest
// global support, chance ones included).
// Prints one Markdown table row per maxIterations: the CPU and wall time (medians of --runs calls,
// each on one thread: the CPU time is what the call costs, whatever else the machine runs), the samples
// drawn, the stop reason, and the peak resident memory above the scene's own.
#include <sys/resource.h>
#include <time.h>

#include <algorithm>
#include <cstdio>
#include <opencv2/beem.hpp>
#include <sstream>

#include "beem_eval/synthetic_scene.hpp"

using namespace cv;

namespace {

// Peak resident set size of this process so far, in MiB.
double peakMiB() {
    rusage u;
    getrusage(RUSAGE_SELF, &u);
    return u.ru_maxrss / 1024.0;  // kilobytes on Linux
}

// CPU time of this thread, in ms: unlike the wall time, it does not count what others on the
// machine take.
double threadCpuMs() {
    timespec t;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return 1e3 * (double)t.tv_sec + 1e-6 * (double)t.tv_nsec;
}

const char* stopName(int reason) {
    switch (reason) {
        case BEEMReport::STOP_CONVERGED:
            return "converged";
        case BEEMReport::STOP_RANSAC_BOUND:
            return "RANSAC bound";
        case BEEMReport::STOP_MAX_ITERATIONS:
            return "maxIterations";
        case BEEMReport::STOP_NOT_DEGENERATE:
            return "not degenerate";
        case BEEMReport::STOP_UNRELATED:
            return "unrelated";
        default:
            return "none";
    }
}

}  // namespace

int main(int argc, char** argv) {
    const String keys =
        "{help h | | print this help}"
        "{n | 100000 | putative correspondences}"
        "{rate | 0.3 | inlier rate (0: every match wrong)}"
        "{share | 0 | degenerate share of the inliers (dominant plane when > 0)}"
        "{max-iters | 1000,10000,100000 | BEEMParams::maxIterations values, comma-separated}"
        "{runs | 3 | calls per value (the median time is printed)}"
        "{unrelated | -1 | BEEMParams::unrelatedInlierRate (-1: its default)}"
        "{parallax | -1 | BEEMParams::planeAndParallax (0 or 1; -1: its default)}"
        "{chance | -1 | BEEMParams::skipChanceSupports (0 or 1; -1: its default)}"
        "{seed | 1 | scene seed}";
    CommandLineParser parser(argc, argv, keys);
    parser.about("Time and peak memory of one findFundamentalMatBEEM call on a large synthetic scene.");
    if (parser.has("help")) {
        parser.printMessage();
        return 0;
    }
    beem::SyntheticSceneParams sp;
    sp.numCorrespondences = parser.get<int>("n");
    sp.inlierRate = parser.get<double>("rate");
    sp.degenerateShare = parser.get<double>("share");
    sp.kind = sp.degenerateShare > 0 ? beem::SCENE_DOMINANT_PLANE : beem::SCENE_GENERAL;
    sp.seed = (uint64)parser.get<int>("seed");
    const int runs = std::max(1, parser.get<int>("runs"));
    const double unrelated = parser.get<double>("unrelated");
    const int parallax = parser.get<int>("parallax");
    const int chance = parser.get<int>("chance");
    std::vector<int> maxIters;
    std::stringstream list(parser.get<std::string>("max-iters"));
    for (std::string item; std::getline(list, item, ',');) maxIters.push_back(std::stoi(item));

    cv::setNumThreads(1);
    const beem::TwoViewCase c = beem::makeSyntheticScene(sp);
    const double sceneMiB = peakMiB();
    std::printf(
        "| N | inlier rate | maxIterations | CPU time (ms) | wall time (ms) | samples | stop | model | "
        "peak memory above the scene (MiB) |\n");
    std::printf("| ---: | ---: | ---: | ---: | ---: | ---: | --- | --- | ---: |\n");
    for (int m : maxIters) {
        BEEMParams params;
        params.maxIterations = m;
        if (unrelated >= 0) params.unrelatedInlierRate = unrelated;
        if (parallax >= 0) params.planeAndParallax = parallax != 0;
        if (chance >= 0) params.skipChanceSupports = chance != 0;
        std::vector<double> ms, cpu;
        BEEMReport report;
        Mat mask, F;
        for (int r = 0; r < runs; r++) {
            const int64 t0 = getTickCount();
            const double c0 = threadCpuMs();
            F = findFundamentalMatBEEM(c.keypoints1, c.keypoints2, c.ratios, mask, params, report);
            cpu.push_back(threadCpuMs() - c0);
            ms.push_back(1000.0 * (double)(getTickCount() - t0) / getTickFrequency());
        }
        std::sort(ms.begin(), ms.end());
        std::sort(cpu.begin(), cpu.end());
        std::printf("| %d | %.2f | %d | %.1f | %.1f | %d | %s | %s | %.1f |\n", sp.numCorrespondences,
                    sp.inlierRate, m, cpu[cpu.size() / 2], ms[ms.size() / 2], report.iterations,
                    stopName(report.stopReason), F.empty() ? "none" : "F", peakMiB() - sceneMiB);
        std::fflush(stdout);
    }
    return 0;
}

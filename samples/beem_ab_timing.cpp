// This file is part of the beem module. See README.md at the top of the repository.
//
// Times two builds of the library against each other, and each against USAC_DEFAULT, in one
// process (issue #11): the change of a call's time that one commit makes, to about 1%.
//
//   git worktree add /tmp/base HEAD~1
//   cmake -S /tmp/base -B /tmp/base/build -G Ninja -DCMAKE_BUILD_TYPE=Release
//   cmake --build /tmp/base/build --target opencv_beem
//   build/samples/beem_ab_timing --lib-a=/tmp/base/build/libopencv_beem.so --lib-b=build/libopencv_beem.so
//
// Why one process: the machine's speed drifts between runs. Two beem_benchmark runs of the same code
// 26 minutes apart differed by 5-10% in the BEEM / USAC_DEFAULT ratio of a cell, even with 100 scenes
// a cell; a change of 2-4% cannot be seen that way. Here every scene is run by A, B and
// USAC_DEFAULT in turn, --reps times, in an order that rotates through all six, each call from the
// same cache state (--cache, as in beem_benchmark) and on a fresh copy of its input, so that the
// drift falls on all three alike. Both libraries are loaded with dlopen (RTLD_LOCAL and
// RTLD_DEEPBIND, so that each calls its own functions, not those of the copy this tool links for the
// scenes). They must share BEEMParams' layout (the public header of both builds).
//
// How fine: the same library under two paths gives B / A within 0.99-1.01 on a quiet machine (a 1%
// bias towards B, the copy loaded second, in 3 of 3 runs at N = 300), 0.98-1.02 under other load
// (2026-12-25): run that null test first. Measured with it (N = 300 and 3000, 70% inliers, 50
// scenes, cold caches): SupportScorer's SSE2 frame -2.5 to -3% at N = 3000; std::nth_element in
// place of SupportDegeneracy's branch-free quickselect +5 to +8% at N = 300 (2% fewer instructions,
// but mispredicted branches); an unrolled Householder step in place of a loop, 153 fewer lines of
// code read cold, no change that shows.
//
// Prints a Markdown table: per N, the median over scenes of each scene's median time over the
// repetitions, B / A, both against USAC_DEFAULT, and on how many scenes A and B returned the same F
// (bit for bit) and the same number of inliers.
#include <dlfcn.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <opencv2/beem.hpp>
#include <opencv2/calib3d.hpp>
#include <sstream>

#include "beem_eval/evaluation.hpp"
#include "beem_eval/synthetic_scene.hpp"

using namespace cv;

namespace {

// The findFundamentalMatBEEM(keypoints1, keypoints2, ratios, mask, params) of one build, and its
// own default BEEMParams, built by that build's constructor.
struct Build {
    typedef Mat (*Estimate)(const std::vector<KeyPoint>&, const std::vector<KeyPoint>&, const _InputArray&,
                            const _OutputArray&, const BEEMParams&);
    typedef void (*Construct)(void*);
    Estimate estimate = nullptr;
    alignas(BEEMParams) unsigned char params[4 * sizeof(BEEMParams)];  // room for a grown layout

    explicit Build(const std::string& path) {
        void* library = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL | RTLD_DEEPBIND);
        if (!library) CV_Error(Error::StsError, "cannot load " + path + ": " + dlerror());
        // The Itanium C++ ABI names of the overload and of BEEMParams::BEEMParams().
        estimate =
            (Estimate)dlsym(library,
                            "_ZN2cv22findFundamentalMatBEEMERKSt6vectorINS_8KeyPointESaIS1_EES5_RKNS_11_"
                            "InputArrayERKNS_12_OutputArrayERKNS_10BEEMParamsE");
        Construct construct = (Construct)dlsym(library, "_ZN2cv10BEEMParamsC1Ev");
        if (!estimate || !construct) CV_Error(Error::StsError, path + " has no findFundamentalMatBEEM");
        construct(params);
    }
    const BEEMParams& defaults() const { return *reinterpret_cast<const BEEMParams*>(params); }
};

struct Scene {
    std::vector<KeyPoint> keypoints1, keypoints2;
    std::vector<float> ratios;
};

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::vector<int> parseInts(const std::string& list) {
    std::vector<int> out;
    std::stringstream ss(list);
    for (std::string item; std::getline(ss, item, ',');)
        if (!item.empty()) out.push_back(std::stoi(item));
    return out;
}

// One call of method m (0: A, 1: B, 2: USAC_DEFAULT) on a fresh copy of the scene; its time in ms.
double timedCall(int m, const Build* builds[2], const Scene& s, Mat& F, int& inliers) {
    std::vector<KeyPoint> k1 = s.keypoints1, k2 = s.keypoints2;
    std::vector<float> r = s.ratios;
    std::vector<Point2f> p1, p2;
    if (m == 2) {
        KeyPoint::convert(k1, p1);
        KeyPoint::convert(k2, p2);
    }
    Mat mask;
    const auto start = std::chrono::steady_clock::now();
    if (m < 2)
        F = builds[m]->estimate(k1, k2, r, mask, builds[m]->defaults());
    else
        F = findFundamentalMat(p1, p2, USAC_DEFAULT, 1.5, 0.99, 10000, mask);
    const auto end = std::chrono::steady_clock::now();
    inliers = mask.empty() ? 0 : countNonZero(mask);
    return std::chrono::duration<double, std::milli>(end - start).count();
}

}  // namespace

int main(int argc, char** argv) {
    const String keys =
        "{help h    |                | print this help}"
        "{lib-a     |                | path of build A's libopencv_beem.so (the base)}"
        "{lib-b     |                | path of build B's libopencv_beem.so (the change)}"
        "{sizes     | 300,1000,3000  | N, putative correspondences per scene}"
        "{rate      | 0.7            | inlier rate}"
        "{share     | 0              | degenerate share of the inliers (dominant plane when > 0)}"
        "{scenes    | 50             | scenes per N (seeds 1..scenes), as beem_benchmark's}"
        "{reps      | 10             | calls of each method on each scene}"
        "{cache     | cold           | cache state at each timed call: cold (a 64 MiB flush) or warm (the "
        "same method first runs, untimed, on the next scene)}";
    CommandLineParser parser(argc, argv, keys);
    parser.about("Times two builds of libopencv_beem against each other and USAC_DEFAULT, in one process.");
    if (parser.has("help") || parser.get<String>("lib-a").empty() || parser.get<String>("lib-b").empty()) {
        parser.printMessage();
        return parser.has("help") ? 0 : 1;
    }
    const std::vector<int> sizes = parseInts(parser.get<String>("sizes"));
    const double rate = parser.get<double>("rate"), share = parser.get<double>("share");
    const int sceneCount = parser.get<int>("scenes"), reps = parser.get<int>("reps");
    const String cache = parser.get<String>("cache");
    if (!parser.check() || sizes.empty() || sceneCount < 1 || reps < 1 ||
        (cache != "cold" && cache != "warm")) {
        parser.printErrors();
        parser.printMessage();
        return 1;
    }
    setNumThreads(1);  // USAC_DEFAULT on one thread, as BEEM runs
    const Build a(parser.get<String>("lib-a")), b(parser.get<String>("lib-b"));
    const Build* builds[2] = {&a, &b};

    std::printf("%s caches, inlier rate %g, degenerate share %g, %d scenes x %d repetitions\n\n",
                cache.c_str(), rate, share, sceneCount, reps);
    std::printf(
        "| N | A ms | B ms | USAC_DEFAULT ms | B / A | A / USAC_DEFAULT | B / USAC_DEFAULT | same F, inliers "
        "|\n");
    std::printf("| ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n");
    for (int n : sizes) {
        std::vector<Scene> scenes(sceneCount);
        for (int i = 0; i < sceneCount; i++) {
            beem::SyntheticSceneParams p;
            p.numCorrespondences = n;
            p.inlierRate = rate;
            p.degenerateShare = share;
            p.kind = share > 0 ? beem::SCENE_DOMINANT_PLANE : beem::SCENE_GENERAL;
            p.seed = (uint64)(i + 1);
            const beem::TwoViewCase c = beem::usableSubset(beem::makeSyntheticScene(p), 0.8);
            scenes[i] = Scene{c.keypoints1, c.keypoints2, c.ratios};
        }
        std::vector<std::vector<double>> times(3 * sceneCount);  // [scene * 3 + method]: one per rep
        int same = 0;
        for (int rep = 0; rep < reps; rep++)
            for (int i = 0; i < sceneCount; i++) {
                // All six orders of the three methods, in turn.
                static const int orders[6][3] = {{0, 1, 2}, {1, 0, 2}, {2, 0, 1},
                                                 {2, 1, 0}, {0, 2, 1}, {1, 2, 0}};
                const int* order = orders[(rep + i) % 6];
                Mat F[3];
                int inliers[3];
                for (int q = 0; q < 3; q++) {
                    const int m = order[q];
                    if (cache == "cold") {
                        beem::flushCaches();
                    } else {
                        Mat unused;
                        int unusedInliers;
                        timedCall(m, builds, scenes[(i + 1) % sceneCount], unused, unusedInliers);
                    }
                    times[3 * i + m].push_back(timedCall(m, builds, scenes[i], F[m], inliers[m]));
                }
                if (rep == 0)
                    same += inliers[0] == inliers[1] && F[0].size() == F[1].size() &&
                            (F[0].empty() || countNonZero(F[0] != F[1]) == 0);
            }
        std::vector<double> perScene[3];
        for (int i = 0; i < sceneCount; i++)
            for (int m = 0; m < 3; m++) perScene[m].push_back(median(times[3 * i + m]));
        const double ta = median(perScene[0]), tb = median(perScene[1]), tu = median(perScene[2]);
        std::printf("| %d | %.4f | %.4f | %.4f | %.4f | %.3f | %.3f | %d of %d |\n", n, ta, tb, tu, tb / ta,
                    ta / tu, tb / tu, same, sceneCount);
    }
    return 0;
}

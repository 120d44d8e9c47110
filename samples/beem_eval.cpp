// This file is part of the beem module. See README.md at the top of the repository.
//
// Runs BEEM and cv::findFundamentalMat (USAC flags, FM_RANSAC, FM_LMEDS) on labelled case files and
// prints the accuracy table of the test suite: per scene set and method the success rate (the
// paper's rule), mean accepted, inliers and non-degenerate inliers found, median inlier error and
// median time. Every method gets the same correspondences (ratio <= --ratio), threshold and
// iteration cap. Case files come from samples/beem_make_cases, from the accuracy tests
// (BEEM_ACCURACY_CASES_DIR) or from any writer of modules/beem/doc/case-files.md.
//
//   beem_eval [--runs=N] [--seed=S] [--threshold=PX] [--max-iters=N] [--methods=BEEM,USAC_MAGSAC,...]
//             [--ratio=R] [--by-file | --set=NAME] case.yml.gz ...
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <opencv2/beem.hpp>
#include <sstream>

#include "beem_eval/evaluation.hpp"

using namespace cv;
using namespace cv::beem;

namespace {

void usage() {
    std::printf(
        "Usage: beem_eval [options] CASE...\n"
        "Runs BEEM and cv::findFundamentalMat on labelled case files and prints one Markdown table.\n"
        "  --runs=N        run each case N times, seeds S..S+N-1 (default 1)\n"
        "  --seed=S        first seed (default 0)\n"
        "  --threshold=PX  inlier threshold in px for every method (default 1.5)\n"
        "  --max-iters=N   iteration cap for every method (default 10000)\n"
        "  --methods=LIST  comma-separated, of:");
    for (int m = 0; m < METHOD_COUNT; m++) std::printf(" %s", methodName(m).c_str());
    std::printf(
        " (default all)\n"
        "  --ratio=R       correspondences with a distance ratio above R are given to no method "
        "(default 0.8)\n"
        "  --by-file       one scene set per file; by default cases with the same description form "
        "one set\n"
        "  --set=NAME      all the cases form one scene set NAME\n");
}

bool parseMethods(const std::string& list, std::vector<int>& methods) {
    methods.clear();
    std::stringstream in(list);
    std::string token;
    while (std::getline(in, token, ',')) {
        std::string name;
        for (char ch : token)
            if (!std::isspace((unsigned char)ch)) name += (char)std::toupper((unsigned char)ch);
        if (name.empty()) continue;
        const int m = methodFromName(name);
        if (m < 0) {
            std::fprintf(stderr, "beem_eval: unknown method '%s'\n", token.c_str());
            return false;
        }
        methods.push_back(m);
    }
    return !methods.empty();
}

std::string baseName(const std::string& path) {
    const size_t slash = path.find_last_of("/\\");
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

}  // namespace

int main(int argc, char** argv) {
    // cv::CommandLineParser takes a fixed number of positional arguments; this takes any number of
    // case files (a shell glob expands to many).
    int runs = 1, firstSeed = 0, maxIters = 10000;
    double threshold = 1.5, ratio = 0.8;
    bool byFile = false;
    std::string setName;
    std::vector<int> methods;
    for (int m = 0; m < METHOD_COUNT; m++) methods.push_back(m);
    std::vector<std::string> files;
    for (int i = 1; i < argc; i++) {
        const std::string arg = argv[i];
        if (arg.compare(0, 2, "--") != 0) {
            files.push_back(arg);
            continue;
        }
        const size_t eq = arg.find('=');
        const std::string key = arg.substr(2, eq == std::string::npos ? std::string::npos : eq - 2);
        std::string value;
        if (eq != std::string::npos)
            value = arg.substr(eq + 1);
        else if (key != "help" && key != "by-file" && i + 1 < argc)
            value = argv[++i];
        if (key == "help") {
            usage();
            return 0;
        } else if (key == "by-file") {
            byFile = true;
        } else if (key == "runs") {
            runs = std::atoi(value.c_str());
        } else if (key == "seed") {
            firstSeed = std::atoi(value.c_str());
        } else if (key == "threshold") {
            threshold = std::atof(value.c_str());
        } else if (key == "max-iters") {
            maxIters = std::atoi(value.c_str());
        } else if (key == "set") {
            setName = value;
        } else if (key == "ratio") {
            ratio = std::atof(value.c_str());
        } else if (key == "methods") {
            if (!parseMethods(value, methods)) return 2;
        } else {
            std::fprintf(stderr, "beem_eval: unknown option '%s'\n", arg.c_str());
            usage();
            return 2;
        }
    }
    if (files.empty() || runs < 1 || !(threshold > 0) || maxIters < 1 || !(ratio > 0 && ratio <= 1)) {
        usage();
        return 2;
    }

    EvaluationTable table;
    int evaluated = 0;
    for (const std::string& file : files) {
        TwoViewCase c;
        try {
            c = readCase(file);
        } catch (const cv::Exception& e) {
            std::fprintf(stderr, "beem_eval: %s\n", e.err.c_str());
            return 1;
        }
        if (c.labels.empty()) {
            std::fprintf(stderr, "beem_eval: %s has no labels; skipped (nothing to score against)\n",
                         file.c_str());
            continue;
        }
        // Scored on what the methods are given, as the accuracy tests do.
        const TwoViewCase usable = usableSubset(c, ratio);
        const std::string set = !setName.empty()                    ? setName
                                : !byFile && !c.description.empty() ? c.description
                                                                    : baseName(file);
        for (int seed = firstSeed; seed < firstSeed + runs; seed++)
            for (int m : methods) {
                const MethodRun run = runMethod(usable, m, threshold, maxIters, seed, ratio);
                table.add(set, m, scoreRun(usable, run), run.milliseconds);
            }
        evaluated++;
    }
    if (evaluated == 0) {
        std::fprintf(stderr, "beem_eval: no labelled case to evaluate\n");
        return 1;
    }
    std::printf("%d case file(s), %d run(s) each; threshold %g px, maxIters %d, ratio <= %g\n\n", evaluated,
                runs, threshold, maxIters, ratio);
    table.print(std::cout);
    return 0;
}

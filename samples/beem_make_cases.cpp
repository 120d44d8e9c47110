// This file is part of the beem module. See README.md at the top of the repository.
//
// Writes labelled case files (modules/beem/doc/case-files.md) for samples/beem_eval: synthetic scenes
// (makeSyntheticScene) and the real cases of the accuracy tests, made by the same library
// functions (opencv2/beem/real_scenes.hpp): aloe with its ground-truth disparity, the pairs of the
// chessboard stereo rig, and unrelated pairs.
//
//   beem_make_cases synthetic --kind=dominant_plane --n=300 --rate=0.1 --share=0.8 --seed=1
//   --out=plane.yml.gz beem_make_cases synthetic --count=20 --description="plane 15-30%" --out=cases/
//   beem_make_cases all --out=cases/
#include <cstdio>
#include <filesystem>
#include <opencv2/beem.hpp>
#include <string>

#include "beem_eval/real_scenes.hpp"
#include "beem_eval/synthetic_scene.hpp"

using namespace cv;
using namespace cv::beem;

namespace {

const char* const kKinds[] = {"general", "dominant_plane", "small_region", "several_regions",
                              "repeated_structure"};

int kindFromName(const std::string& name) {
    for (int k = 0; k < 4; k++)
        if (name == kKinds[k]) return k;
    return -1;
}

void write(const std::string& path, const TwoViewCase& c) {
    writeCase(path, c);
    int inliers = 0;
    for (int l : c.labels) inliers += l != LABEL_OUTLIER;
    std::printf("%s: %zu correspondences, %d labelled inliers\n", path.c_str(), c.ratios.size(), inliers);
}

std::string inFolder(const std::string& folder, const std::string& name) {
    std::filesystem::create_directories(folder);
    return (std::filesystem::path(folder) / name).string();
}

std::string stem(const std::string& path) { return std::filesystem::path(path).stem().string(); }

void writeSynthetic(const CommandLineParser& parser, const std::string& out) {
    SyntheticSceneParams p;
    p.kind = kindFromName(parser.get<std::string>("kind"));
    if (p.kind < 0)
        CV_Error(
            Error::StsBadArg,
            "--kind must be general, dominant_plane, small_region, several_regions or repeated_structure");
    p.numCorrespondences = parser.get<int>("n");
    // CommandLineParser reads "-n 300" as an empty -n; a case with no correspondences is of no use.
    if (p.numCorrespondences < 1) CV_Error(Error::StsBadArg, "-n must be >= 1 (write it as -n=300)");
    p.inlierRate = parser.get<double>("rate");
    p.degenerateShare = parser.get<double>("share");
    const int seed = parser.get<int>("seed"), count = parser.get<int>("count");
    const std::string description = parser.get<std::string>("description");
    for (int i = 0; i < count; i++) {
        p.seed = (uint64)(seed + i);
        TwoViewCase c = makeSyntheticScene(p);
        if (!description.empty()) c.description = description;  // beem_eval's scene set
        const std::string name =
            format("synthetic-%s-n%d-seed%d.yml.gz", kKinds[p.kind], p.numCorrespondences, seed + i);
        write(count == 1 && !out.empty() ? out : inFolder(out.empty() ? "." : out, name), c);
    }
}

void writeChessboard(const std::string& data, const std::string& folder) {
    const ChessboardRig rig = calibrateChessboardRig(data);
    std::printf("chessboard rig: %zu pairs, calibration RMS %.3f / %.3f px\n", rig.pairs.size(),
                rig.reprojectionError1, rig.reprojectionError2);
    for (size_t k = 0; k < rig.pairs.size(); k++)
        write(inFolder(folder, "chessboard-" + stem(rig.pairs[k].image1) + ".yml.gz"),
              makeChessboardCase(rig, k));
}

}  // namespace

int main(int argc, char** argv) {
    const String keys =
        "{help h | | print this help}"
        "{@what | | synthetic, aloe, chessboard, unrelated or all}"
        "{out | | output file (one case) or folder (chessboard, all, synthetic with --count > 1)}"
        "{data | | folder of the sample images (default: $BEEM_DATA_DIR, $BEEM_CACHE_DIR/data or "
        "~/.cache/beem/data)}"
        "{kind | dominant_plane | synthetic: general, dominant_plane, small_region, several_regions or "
        "repeated_structure}"
        "{n | 300 | synthetic: number of correspondences N}"
        "{rate | 0.2 | synthetic: inlier rate of all N}"
        "{share | 0.7 | synthetic: share of the inliers in the degenerate configuration}"
        "{seed | 1 | synthetic: seed of the first scene}"
        "{count | 1 | synthetic: scenes to write, seeds seed .. seed + count - 1}"
        "{description | | synthetic: description to store (beem_eval groups cases by it)}"
        "{scale | 0.5 | aloe: image scale for SIFT}"
        "{image1 | box.png | unrelated: first image (in --data)}"
        "{image2 | aloeL.jpg | unrelated: second image (in --data)}"
        "{scale1 | 1 | unrelated: scale of the first image}"
        "{scale2 | 0.5 | unrelated: scale of the second image}";
    CommandLineParser parser(argc, argv, keys);
    parser.about("Writes labelled two-view case files for beem_eval.");
    const std::string what = parser.get<std::string>("@what");
    if (parser.has("help") || what.empty()) {
        parser.printMessage();
        return what.empty() && !parser.has("help") ? 2 : 0;
    }
    std::string data = parser.get<std::string>("data");
    if (data.empty()) data = sampleDataDir();
    const std::string out = parser.get<std::string>("out");
    if (!parser.check()) {
        parser.printErrors();
        return 2;
    }
    try {
        if (what == "synthetic") {
            writeSynthetic(parser, out);
        } else if (what == "aloe") {
            write(out.empty() ? "aloe.yml.gz" : out, makeAloeCase(data, parser.get<double>("scale")));
        } else if (what == "unrelated") {
            const std::string a = parser.get<std::string>("image1"), b = parser.get<std::string>("image2");
            const TwoViewCase c = makeUnrelatedCase(
                data + "/" + a, data + "/" + b, parser.get<double>("scale1"), parser.get<double>("scale2"));
            write(out.empty() ? "unrelated-" + stem(a) + "-" + stem(b) + ".yml.gz" : out, c);
        } else if (what == "chessboard") {
            writeChessboard(data, out.empty() ? "." : out);
        } else if (what == "all") {
            // The real cases of the accuracy tests.
            const std::string folder = out.empty() ? "." : out;
            write(inFolder(folder, "aloe.yml.gz"), makeAloeCase(data, 0.5));
            writeChessboard(data, folder);
            write(inFolder(folder, "unrelated-box-aloeL.yml.gz"),
                  makeUnrelatedCase(data + "/box.png", data + "/aloeL.jpg", 1, 0.5));
            write(inFolder(folder, "unrelated-graf1-left01.yml.gz"),
                  makeUnrelatedCase(data + "/graf1.png", data + "/left01.jpg", 1, 1));
        } else {
            std::fprintf(stderr, "beem_make_cases: unknown case kind '%s'\n", what.c_str());
            parser.printMessage();
            return 2;
        }
    } catch (const cv::Exception& e) {
        std::fprintf(stderr, "beem_make_cases: %s\n", e.err.c_str());
        return 1;
    }
    return 0;
}

// This file is part of the beem module. See README.md at the top of the repository.
#include "beem_eval/synthetic_scene.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/beem.hpp>
#include <opencv2/calib3d.hpp>

namespace cv {
namespace beem {

namespace {

// Keypoint neighbourhoods (a few times KeyPoint::size) should fit in the image.
const double kMargin = 30;
const double kMinDepth = 4, kMaxDepth = 10;
// Fraction of the image width/height that one small region covers.
const double kRegionFraction = 0.12;
// An outlier whose centre is this close to its epipolar line would be a chance inlier.
const double kMinOutlierSampson = 3;
// Patches seen more obliquely than this are not matched by SIFT in practice.
const double kMaxTiltCamera1 = 50 * CV_PI / 180, kMaxTiltCamera2 = 65 * CV_PI / 180;
// Patch normals within this angle of the bisector of the viewing directions; more anisotropic
// local transformations than kMaxAnisotropy (ratio of singular values) are not used.
const double kMaxPatchTilt = 40 * CV_PI / 180, kMaxAnisotropy = 1.15;
// tan of half the horizontal field of view for which the relative pose is the nominal one (a 640
// px wide image at f = 600 px), and the widest field of view accepted.
const double kReferenceTanHalfFov = 320.0 / 600.0, kMaxTanHalfFov = 1.75;
const int kMaxAttempts = 200000;

// Marsaglia and Tsang's method; shape < 1 is boosted through Gamma(a) = Gamma(a + 1) * U^(1/a).
double gammaVariate(RNG& rng, double shape) {
    if (shape < 1) {
        const double u = std::max(rng.uniform(0.0, 1.0), 1e-300);
        return gammaVariate(rng, shape + 1) * std::pow(u, 1.0 / shape);
    }
    const double d = shape - 1.0 / 3.0, c = 1.0 / std::sqrt(9.0 * d);
    for (;;) {
        const double x = rng.gaussian(1.0);
        double v = 1.0 + c * x;
        if (v <= 0) continue;
        v = v * v * v;
        const double u = rng.uniform(0.0, 1.0);
        if (u < 1.0 - 0.0331 * x * x * x * x) return d * v;
        if (std::log(u) < 0.5 * x * x + d * (1.0 - v + std::log(v))) return d * v;
    }
}

double betaVariate(RNG& rng, double a, double b) {
    const double x = gammaVariate(rng, a), y = gammaVariate(rng, b);
    return x / (x + y);
}

// Gaussian noise cut at 3 sigma, so that a labelled inlier never carries a gross error.
double truncatedGaussian(RNG& rng, double sigma) {
    if (sigma <= 0) return 0;
    for (;;) {
        const double g = rng.gaussian(1.0);
        if (std::abs(g) <= 3) return sigma * g;
    }
}

// OpenCV SIFT's keypoint sizes are roughly lognormal: most are small, a few are large.
float siftSize(RNG& rng) {
    return (float)std::min(40.0, std::max(2.0, 4.0 * std::exp(0.55 * rng.gaussian(1.0))));
}

// KeyPoint::angle in [0, 360); rounding to float could otherwise give 360 itself.
float wrapAngle(double degrees) {
    double a = std::fmod(degrees, 360.0);
    if (a < 0) a += 360.0;
    const float f = (float)a;
    return f >= 360.f ? 0.f : f;
}

Vec3d randomUnitVector(RNG& rng) {
    for (;;) {
        const Vec3d v(rng.gaussian(1.0), rng.gaussian(1.0), rng.gaussian(1.0));
        const double n = norm(v);
        if (n > 1e-6) return v / n;
    }
}

const char* kindName(int kind) {
    switch (kind) {
        case SCENE_GENERAL:
            return "general";
        case SCENE_DOMINANT_PLANE:
            return "dominant_plane";
        case SCENE_SMALL_REGION:
            return "small_region";
        case SCENE_SEVERAL_REGIONS:
            return "several_regions";
        default:
            return "repeated_structure";
    }
}

void checkParams(const SyntheticSceneParams& p) {
    if (p.numCorrespondences < 0)
        CV_Error(Error::StsOutOfRange, "makeSyntheticScene: numCorrespondences < 0");
    if (!(p.inlierRate >= 0 && p.inlierRate <= 1))
        CV_Error(Error::StsOutOfRange, "makeSyntheticScene: inlierRate must be in [0, 1]");
    if (!(p.degenerateShare >= 0 && p.degenerateShare <= 1))
        CV_Error(Error::StsOutOfRange, "makeSyntheticScene: degenerateShare must be in [0, 1]");
    if (p.kind < SCENE_GENERAL || p.kind > SCENE_REPEATED_STRUCTURE)
        CV_Error(Error::StsOutOfRange, format("makeSyntheticScene: unknown kind %d", p.kind));
    if (p.imageSize.width < 8 * kMargin || p.imageSize.height < 8 * kMargin)
        CV_Error(Error::StsOutOfRange, "makeSyntheticScene: imageSize must be at least 240x240");
    if (!(p.focalLength > 0)) CV_Error(Error::StsOutOfRange, "makeSyntheticScene: focalLength must be > 0");
    if (0.5 * std::max(p.imageSize.width, p.imageSize.height) > kMaxTanHalfFov * p.focalLength)
        CV_Error(Error::StsOutOfRange,
                 "makeSyntheticScene: the field of view is too wide (focalLength < max image side / 3.5)");
    if (!(p.positionNoise >= 0) || !(p.scaleNoise >= 0) || !(p.angleNoise >= 0))
        CV_Error(Error::StsOutOfRange, "makeSyntheticScene: noise levels must be >= 0");
    if (!(p.inlierRatioScale > 0))
        CV_Error(Error::StsOutOfRange, "makeSyntheticScene: inlierRatioScale must be > 0");
}

class SceneGenerator {
public:
    explicit SceneGenerator(const SyntheticSceneParams& p) : p_(p), rng_(p.seed) {
        const double w = p.imageSize.width, h = p.imageSize.height, f = p.focalLength;
        K_ = Matx33d(f, 0, w / 2, 0, f, h / 2, 0, 0, 1);
        Kinv_ = K_.inv();
        makeRelativePose();
        const Matx33d tx(0, -t_[2], t_[1], t_[2], 0, -t_[0], -t_[1], t_[0], 0);
        Matx33d F = Kinv_.t() * tx * R_ * Kinv_;
        F_ = F * (1.0 / norm(F));
    }

    TwoViewCase generate() {
        const int n = p_.numCorrespondences;
        const int inliers = cvRound(n * p_.inlierRate);
        const int degenerate = p_.kind == SCENE_GENERAL ? 0 : cvRound(inliers * p_.degenerateShare);

        TwoViewCase c;
        c.keypoints1.reserve(n);
        c.keypoints2.reserve(n);
        switch (p_.kind) {
            case SCENE_DOMINANT_PLANE:
            case SCENE_REPEATED_STRUCTURE:
                makePlaneScene(inliers, degenerate, c);
                break;
            case SCENE_SMALL_REGION:
                makeRegionScene(inliers, degenerate, 1, c);
                break;
            case SCENE_SEVERAL_REGIONS:
                makeRegionScene(inliers, degenerate, 3, c);
                break;
            default:
                makeRegionScene(inliers, 0, 0, c);
                break;
        }
        for (int i = 0; i < inliers; i++) c.ratios.push_back(inlierRatio());
        const int repeated =
            p_.kind == SCENE_REPEATED_STRUCTURE ? std::min(n - inliers, (inliers - degenerate) / 2) : 0;
        if (repeated > 0) addRepeatedStructureOutliers(repeated, c);
        for (int i = inliers + repeated; i < n; i++) {
            addOutlier(c);
            c.labels.push_back(LABEL_OUTLIER);
            c.ratios.push_back((float)std::min(0.999, std::max(0.01, betaVariate(rng_, 12.0, 3.0))));
        }
        shuffle(c);

        c.F = Mat(F_, true);
        c.image1Size = c.image2Size = p_.imageSize;
        c.description = format(
            "makeSyntheticScene kind=%s numCorrespondences=%d inliers=%d degenerate=%d inlierRate=%g "
            "degenerateShare=%g imageSize=%dx%d focalLength=%g positionNoise=%g scaleNoise=%g "
            "angleNoise=%g inlierRatioScale=%g seed=%llu",
            kindName(p_.kind), n, inliers, degenerate, p_.inlierRate, p_.degenerateShare, p_.imageSize.width,
            p_.imageSize.height, p_.focalLength, p_.positionNoise, p_.scaleNoise, p_.angleNoise,
            p_.inlierRatioScale, (unsigned long long)p_.seed);
        return c;
    }

private:
    // Camera 1 is [I | 0]; camera 2 sits mostly to the side, a little forward, turned partly back
    // towards the scene, as in a hand-held pair. The pose is scaled to the field of view: a narrow
    // one needs a shorter baseline and a smaller turn for the images to overlap, a wide one a smaller
    // turn for its periphery not to be distorted beyond what SIFT matches.
    void makeRelativePose() {
        const double fov = (0.5 * p_.imageSize.width / p_.focalLength) / kReferenceTanHalfFov;
        const double narrow = std::min(1.0, fov), turn = std::min(fov, 1.0 / fov);

        const double side = rng_.uniform(0, 2) ? 1.0 : -1.0;
        Vec3d dir(side, rng_.gaussian(0.1), rng_.uniform(0.1, 0.4));
        dir *= 1.0 / norm(dir);
        const double meanDepth = 0.5 * (kMinDepth + kMaxDepth);
        C2_ = dir * (rng_.uniform(0.25, 0.35) * meanDepth * narrow);

        // Turning about +y converges a camera placed at +x.
        Vec3d axis(rng_.gaussian(0.2), side, rng_.gaussian(0.2));
        axis *= rng_.uniform(5.0, 15.0) * turn * CV_PI / 180 / norm(axis);
        Rodrigues(axis, R_);
        t_ = -(R_ * C2_);
    }

    float inlierRatio() {
        const double r = betaVariate(rng_, 4.0, 4.7) * p_.inlierRatioScale;
        return (float)std::min(0.999, std::max(0.01, r));
    }

    bool inImage(const Point2d& x) const {
        return x.x >= kMargin && x.x <= p_.imageSize.width - kMargin && x.y >= kMargin &&
               x.y <= p_.imageSize.height - kMargin;
    }

    Point2d project(const Vec3d& Xc) const {
        const Vec3d x = K_ * Xc;
        return Point2d(x[0] / x[2], x[1] / x[2]);
    }

    // Image 1 point at depth Z (camera 1 frame = world frame).
    Vec3d backproject(const Point2d& x1, double Z) const { return Z * (Kinv_ * Vec3d(x1.x, x1.y, 1)); }

    Point2d randomImagePoint() {
        return Point2d(rng_.uniform(kMargin, p_.imageSize.width - kMargin),
                       rng_.uniform(kMargin, p_.imageSize.height - kMargin));
    }

    // Visible in both images and in front of both cameras.
    bool visible(const Vec3d& X) const {
        const Vec3d X2 = R_ * X + t_;
        return X[2] > 0.5 && X2[2] > 0.5 && inImage(project(X)) && inImage(project(X2));
    }

    // Both cameras see the front of the patch, not too obliquely.
    bool facesCameras(const Vec3d& X, const Vec3d& n) const {
        const double c1 = n.dot(-X) / norm(X), c2 = n.dot(C2_ - X) / norm(C2_ - X);
        return std::abs(c1) >= std::cos(kMaxTiltCamera1) && std::abs(c2) >= std::cos(kMaxTiltCamera2) &&
               c1 * c2 > 0;
    }

    // The patch's local image transformation: x1, x2 and the Jacobian J at x1 of the homography
    // K (R + t n^T / d) K^-1 that its plane n^T Y = d induces. False when SIFT would not see the patch
    // as the same feature in both views.
    bool patchTransform(const Vec3d& X, const Vec3d& n, Point2d& x1, Point2d& x2, Matx22d& J) const {
        if (!visible(X) || !facesCameras(X, n)) return false;
        const Matx33d H = K_ * (R_ + (t_ * n.t()) * (1.0 / n.dot(X))) * Kinv_;
        x1 = project(X);
        const Vec3d h = H * Vec3d(x1.x, x1.y, 1);
        x2 = Point2d(h[0] / h[2], h[1] / h[2]);
        J = Matx22d(H(0, 0) - x2.x * H(2, 0), H(0, 1) - x2.x * H(2, 1), H(1, 0) - x2.y * H(2, 0),
                    H(1, 1) - x2.y * H(2, 1)) *
            (1.0 / h[2]);
        const double det = determinant(J);
        if (!(det > 0)) return false;  // mirrored: seen from behind in one view
        // SIFT's detector and descriptor follow similarities only; under a markedly affine
        // distortion the keypoint would not be matched, or its size and angle would not follow J.
        const double f2 = J.dot(J), disc = std::sqrt(std::max(0.0, f2 * f2 - 4 * det * det));
        return f2 + disc <= kMaxAnisotropy * kMaxAnisotropy * (f2 - disc);
    }

    // Around the bisector of the two viewing directions a patch looks much the same in both views.
    Vec3d randomPatchNormal(const Vec3d& X, double maxTilt) {
        Vec3d b = -X * (1.0 / norm(X)) + (C2_ - X) * (1.0 / norm(C2_ - X));
        b *= 1.0 / norm(b);
        Vec3d w;
        do {
            w = randomUnitVector(rng_);
            w -= b * b.dot(w);
        } while (norm(w) < 1e-3);
        const double tilt = rng_.uniform(0.0, maxTilt);
        return b * std::cos(tilt) + w * (std::sin(tilt) / norm(w));
    }

    void addInlier(const Point2d& x1, const Point2d& x2, const Matx22d& J, int label, TwoViewCase& c) {
        KeyPoint k1, k2;
        k1.size = siftSize(rng_);
        k1.angle = (float)rng_.uniform(0.0, 360.0);
        const double theta1 = k1.angle * CV_PI / 180;
        const Vec2d dir2 = J * Vec2d(std::cos(theta1), std::sin(theta1));
        k2.size = (float)(k1.size * std::sqrt(determinant(J)));
        k2.angle = wrapAngle(std::atan2(dir2[1], dir2[0]) * 180 / CV_PI);

        k1.pt = Point2f((float)(x1.x + truncatedGaussian(rng_, p_.positionNoise)),
                        (float)(x1.y + truncatedGaussian(rng_, p_.positionNoise)));
        k2.pt = Point2f((float)(x2.x + truncatedGaussian(rng_, p_.positionNoise)),
                        (float)(x2.y + truncatedGaussian(rng_, p_.positionNoise)));
        // Size and angle noise go on the second view only: what matters is the relative transform.
        k2.size = (float)(k2.size * std::max(0.1, 1 + truncatedGaussian(rng_, p_.scaleNoise)));
        k2.angle = wrapAngle(k2.angle + truncatedGaussian(rng_, p_.angleNoise));

        c.keypoints1.push_back(k1);
        c.keypoints2.push_back(k2);
        c.labels.push_back(label);
    }

    // A point of a general surface: tries a few patch orientations at X.
    bool addGeneralInlier(const Vec3d& X, int label, TwoViewCase& c) {
        Point2d x1, x2;
        Matx22d J;
        for (int k = 0; k < 20; k++) {
            if (patchTransform(X, randomPatchNormal(X, kMaxPatchTilt), x1, x2, J)) {
                addInlier(x1, x2, J, label, c);
                return true;
            }
        }
        return false;
    }

    void addOutlier(TwoViewCase& c) {
        for (int attempt = 0; attempt < kMaxAttempts; attempt++) {
            const Point2d x1 = randomImagePoint(), x2 = randomImagePoint();
            if (sampsonDistance(F_, x1, x2) < kMinOutlierSampson) continue;
            KeyPoint k1, k2;
            k1.pt = Point2f((float)x1.x, (float)x1.y);
            k2.pt = Point2f((float)x2.x, (float)x2.y);
            k1.size = siftSize(rng_);
            k2.size = siftSize(rng_);
            k1.angle = (float)rng_.uniform(0.0, 360.0);
            k2.angle = (float)rng_.uniform(0.0, 360.0);
            c.keypoints1.push_back(k1);
            c.keypoints2.push_back(k2);
            return;
        }
        CV_Error(Error::StsInternal, "makeSyntheticScene: cannot place an outlier off the epipolar lines");
    }

    // Wrong matches of the plane's repeated texture: the true match of a plane point moved by one
    // period in image 2, with the local mapping's size and angle, noise as an inlier's and an
    // inlier's ratio (the copy the descriptor matched is as distinct as a right match would be).
    void addRepeatedStructureOutliers(int count, TwoViewCase& c) {
        const double length = rng_.uniform(40.0, 80.0), direction = rng_.uniform(0.0, 2 * CV_PI);
        const Point2d period(length * std::cos(direction), length * std::sin(direction));
        int attempts = 0;
        for (int added = 0; added < count;) {
            if (++attempts > kMaxAttempts)
                CV_Error(Error::StsInternal,
                         "makeSyntheticScene: cannot place the repeated-structure outliers");
            const Point2d x1 = randomImagePoint();
            const double Z = planeDepth(planeNormal_, planeDistance_, x1);
            Point2d y1, y2;
            Matx22d J;
            if (Z <= 0 || !patchTransform(backproject(x1, Z), planeNormal_, y1, y2, J)) continue;
            const Point2d shifted = y2 + period;
            if (!inImage(shifted)) continue;
            addInlier(y1, shifted, J, LABEL_OUTLIER, c);
            // A shift along the epipolar line would make a right match (noise included).
            if (sampsonDistance(F_, c.keypoints1.back().pt, c.keypoints2.back().pt) < kMinOutlierSampson) {
                c.keypoints1.pop_back();
                c.keypoints2.pop_back();
                c.labels.pop_back();
                continue;
            }
            c.ratios.push_back(inlierRatio());
            added++;
        }
    }

    // Inliers spread over the image at random depths, outside the given windows.
    void addSpreadInliers(int count, const std::vector<Rect2d>& avoid, TwoViewCase& c) {
        int attempts = 0;
        for (int added = 0; added < count;) {
            if (++attempts > kMaxAttempts)
                CV_Error(Error::StsInternal, "makeSyntheticScene: cannot place the inliers in both images");
            const Point2d x1 = randomImagePoint();
            bool inWindow = false;
            for (const Rect2d& r : avoid) inWindow = inWindow || r.contains(x1);
            if (inWindow) continue;
            const Vec3d X = backproject(x1, rng_.uniform(kMinDepth, kMaxDepth));
            if (!visible(X)) continue;
            if (addGeneralInlier(X, LABEL_INLIER, c)) added++;
        }
    }

    // A window of image 1 whose points are visible in image 2 at every depth of the scene: for a
    // fixed depth image 1 maps to image 2 by a homography, convex sets stay convex, and a point
    // moves monotonically along its epipolar line with depth, so the corners at both depth
    // limits are enough.
    bool windowVisibleAtAllDepths(const Rect2d& r) const {
        const Point2d corners[4] = {r.tl(), Point2d(r.x + r.width, r.y), r.br(),
                                    Point2d(r.x, r.y + r.height)};
        for (const Point2d& x : corners)
            for (double Z : {kMinDepth, kMaxDepth})
                if (!visible(backproject(x, Z))) return false;
        return true;
    }

    std::vector<Rect2d> makeWindows(int count) {
        const double w = kRegionFraction * p_.imageSize.width, h = kRegionFraction * p_.imageSize.height;
        for (int attempt = 0; attempt < 1000; attempt++) {
            std::vector<Rect2d> windows;
            for (int k = 0; k < count; k++) {
                const Rect2d r(rng_.uniform(kMargin, p_.imageSize.width - kMargin - w),
                               rng_.uniform(kMargin, p_.imageSize.height - kMargin - h), w, h);
                if (!windowVisibleAtAllDepths(r)) break;
                // Keep the regions apart so that they are several regions, not one larger one.
                const Rect2d grown(r.x - w / 2, r.y - h / 2, 2 * w, 2 * h);
                bool apart = true;
                for (const Rect2d& o : windows) apart = apart && (grown & o).area() <= 0;
                if (!apart) break;
                windows.push_back(r);
            }
            if ((int)windows.size() == count) return windows;
        }
        CV_Error(Error::StsInternal, "makeSyntheticScene: cannot place the small regions in both images");
    }

    void makeRegionScene(int inliers, int degenerate, int regions, TwoViewCase& c) {
        std::vector<Rect2d> windows;
        if (degenerate > 0) windows = makeWindows(regions);
        for (int k = 0; k < (int)windows.size(); k++) {
            const int count = degenerate / regions + (k < degenerate % regions ? 1 : 0);
            const Rect2d& r = windows[k];
            int attempts = 0;
            for (int added = 0; added < count;) {
                if (++attempts > kMaxAttempts)
                    CV_Error(Error::StsInternal, "makeSyntheticScene: cannot place the region inliers");
                const Point2d x1(rng_.uniform(r.x, r.x + r.width), rng_.uniform(r.y, r.y + r.height));
                const Vec3d X = backproject(x1, rng_.uniform(kMinDepth, kMaxDepth));
                if (addGeneralInlier(X, LABEL_DEGENERATE_INLIER, c)) added++;
            }
        }
        addSpreadInliers(inliers - degenerate, windows, c);
    }

    // Depth of the plane n^T Y = d along the ray of image 1 point x1; <= 0 when the ray misses it.
    double planeDepth(const Vec3d& n, double d, const Point2d& x1) const {
        const double nr = n.dot(Kinv_ * Vec3d(x1.x, x1.y, 1));
        return std::abs(nr) < 1e-12 ? -1.0 : d / nr;
    }

    // Share of image 1 where the plane gives points SIFT would match in both views.
    double planeCoverage(const Vec3d& n, double d) const {
        const int nx = 16, ny = 12;
        int good = 0;
        for (int i = 0; i < nx; i++)
            for (int j = 0; j < ny; j++) {
                const Point2d x1(kMargin + (i + 0.5) * (p_.imageSize.width - 2 * kMargin) / nx,
                                 kMargin + (j + 0.5) * (p_.imageSize.height - 2 * kMargin) / ny);
                const double Z = planeDepth(n, d, x1);
                Point2d y1, y2;
                Matx22d J;
                good += Z > 0 && patchTransform(backproject(x1, Z), n, y1, y2, J);
            }
        return good / double(nx * ny);
    }

    void makePlaneScene(int inliers, int degenerate, TwoViewCase& c) {
        // A wall or ground-like plane crossing camera 1's optical axis mid-scene, turned somewhat
        // away from the cameras, that covers most of both images.
        Vec3d n;
        double d = 0;
        for (int attempt = 0;; attempt++) {
            if (attempt == 1000)
                CV_Error(Error::StsInternal, "makeSyntheticScene: cannot place a plane that both images see");
            const Vec3d P0(0, 0, rng_.uniform(5.5, 7.5));
            n = randomPatchNormal(P0, 30 * CV_PI / 180);
            d = n.dot(P0);
            if (planeCoverage(n, d) >= 0.6) break;
        }
        planeNormal_ = n;
        planeDistance_ = d;

        int attempts = 0;
        for (int added = 0; added < degenerate;) {
            if (++attempts > kMaxAttempts)
                CV_Error(Error::StsInternal, "makeSyntheticScene: cannot place the plane inliers");
            const Point2d x1 = randomImagePoint();
            const double Z = planeDepth(n, d, x1);
            Point2d y1, y2;
            Matx22d J;
            if (Z <= 0 || !patchTransform(backproject(x1, Z), n, y1, y2, J)) continue;
            addInlier(y1, y2, J, LABEL_DEGENERATE_INLIER, c);
            added++;
        }
        // Off-plane points far enough from the plane to show parallax against its homography.
        attempts = 0;
        for (int added = degenerate; added < inliers;) {
            if (++attempts > kMaxAttempts)
                CV_Error(Error::StsInternal, "makeSyntheticScene: cannot place the off-plane inliers");
            const Point2d x1 = randomImagePoint();
            const double Z = rng_.uniform(kMinDepth, kMaxDepth), Zp = planeDepth(n, d, x1);
            if (Zp > 0 && std::abs(Z - Zp) < 0.15 * Zp) continue;
            const Vec3d X = backproject(x1, Z);
            if (!visible(X)) continue;
            if (addGeneralInlier(X, LABEL_INLIER, c)) added++;
        }
    }

    void shuffle(TwoViewCase& c) {
        for (int i = (int)c.labels.size() - 1; i > 0; i--) {
            const int j = rng_.uniform(0, i + 1);
            std::swap(c.keypoints1[i], c.keypoints1[j]);
            std::swap(c.keypoints2[i], c.keypoints2[j]);
            std::swap(c.ratios[i], c.ratios[j]);
            std::swap(c.labels[i], c.labels[j]);
        }
    }

    SyntheticSceneParams p_;
    RNG rng_;
    Matx33d K_, Kinv_, R_, F_;
    Vec3d t_, C2_;
    Vec3d planeNormal_;  // the dominant plane n^T Y = d, once makePlaneScene has placed it
    double planeDistance_ = 0;
};

}  // namespace

TwoViewCase makeSyntheticScene(const SyntheticSceneParams& params) {
    checkParams(params);
    return SceneGenerator(params).generate();
}

void addLocationTwins(TwoViewCase& c, double share, uint64 seed) {
    CV_Assert(share >= 0 && share <= 1);
    CV_Assert(c.keypoints1.size() == c.ratios.size() && c.keypoints2.size() == c.ratios.size());
    CV_Assert(c.labels.empty() || c.labels.size() == c.ratios.size());
    RNG rng(seed ^ 0x5bd1e995u);
    const size_t n = c.ratios.size();
    for (size_t i = 0; i < n; i++) {
        if (!(rng.uniform(0.0, 1.0) < share)) continue;
        KeyPoint a = c.keypoints1[i], b = c.keypoints2[i];
        const float turn = (float)rng.uniform(40.0, 320.0);
        a.angle = std::fmod(a.angle + turn, 360.f);
        b.angle = std::fmod(b.angle + turn, 360.f);
        c.keypoints1.push_back(a);
        c.keypoints2.push_back(b);
        if (!c.labels.empty()) c.labels.push_back(c.labels[i]);
        c.ratios.push_back((float)std::min(0.999, c.ratios[i] * rng.uniform(0.9, 1.1)));
    }
}

}  // namespace beem
}  // namespace cv

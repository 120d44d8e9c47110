#!/usr/bin/env python
'''
cv.findFundamentalMatBEEM from Python on real SIFT matches (the aloe pair at half size): keypoints
with ratios and points alone, against cv.findFundamentalMat(..., cv.USAC_DEFAULT) on the same
matches; BEEMParams by keyword; the report; a custom prior loaded from a file.

The images are aloeL.jpg and aloeR.jpg of $BEEM_DATA_DIR (default ~/.cache/beem/data, where the
repository's scripts/setup.sh puts them). Run through OpenCV's runner, as
scripts/build-in-opencv-tree.sh --python does:
    OPENCV_PYTEST_FILTER=test_beem python3 <opencv>/modules/python/test/test.py --repo <opencv>
'''

from __future__ import print_function

import os
import tempfile

import numpy as np
import cv2 as cv

from tests_common import NewOpenCVTests

THRESHOLD = 1.5     # px, Sampson distance: BEEMParams' default, given to USAC too
RATIO_LIMIT = 0.8   # BEEMParams.ratioThreshold's default

_pair = {}


def data_dir():
    d = os.environ.get('BEEM_DATA_DIR')
    return d if d else os.path.join(os.path.expanduser('~'), '.cache', 'beem', 'data')


def sampson(F, p1, p2):
    '''Sampson distance (px) of every row of p1 <-> p2 from F (x2^T F x1 = 0).'''
    x1 = np.hstack([p1, np.ones((len(p1), 1))])
    x2 = np.hstack([p2, np.ones((len(p2), 1))])
    Fx1 = x1.dot(F.T)
    Ftx2 = x2.dot(F)
    num = np.sum(x2 * Fx1, axis=1)
    den = Fx1[:, 0] ** 2 + Fx1[:, 1] ** 2 + Ftx2[:, 0] ** 2 + Ftx2[:, 1] ** 2
    return np.abs(num) / np.sqrt(den)


class beem_test(NewOpenCVTests):

    def aloe(self):
        '''SIFT keypoints of aloe at half size, ratio-matched by cv.beem.ratioMatch (computed once).'''
        if not _pair:
            images = []
            for name in ('aloeL.jpg', 'aloeR.jpg'):
                path = self.find_file(name, [data_dir()])
                img = cv.imread(path, cv.IMREAD_GRAYSCALE)
                self.assertIsNotNone(img, path)
                images.append(cv.resize(img, None, fx=0.5, fy=0.5, interpolation=cv.INTER_AREA))
            sift = cv.SIFT_create()
            kq, dq = sift.detectAndCompute(images[0], None)
            kt, dt = sift.detectAndCompute(images[1], None)
            k1, k2, ratios, matches = cv.beem.ratioMatch(kq, dq, kt, dt)
            _pair.update(kq=kq, dq=dq, kt=kt, dt=dt, k1=k1, k2=k2,
                         ratios=np.asarray(ratios, np.float32).ravel(), matches=matches)
        return _pair

    def points(self, used_only=True):
        d = self.aloe()
        keep = d['ratios'] <= RATIO_LIMIT if used_only else np.ones(len(d['ratios']), bool)
        p1 = np.float32([k.pt for k in d['k1']])[keep]
        p2 = np.float32([k.pt for k in d['k2']])[keep]
        return p1, p2, d['ratios'][keep]

    def usac(self):
        p1, p2, _ = self.points()
        F, mask = cv.findFundamentalMat(p1, p2, cv.USAC_DEFAULT, THRESHOLD, 0.99, 10000)
        self.assertEqual(F.shape, (3, 3))
        return F, mask.ravel() != 0

    def check_against_usac(self, F, inliers, p1, p2):
        '''F is a rank-2 3x3 matrix whose inliers are about as many as USAC_DEFAULT's, and the two
        models agree: most of USAC's inliers are within the threshold of F and the other way round.'''
        self.assertEqual(F.shape, (3, 3))
        self.assertEqual(F.dtype, np.float64)
        s = np.linalg.svd(F, compute_uv=False)
        self.assertLess(s[2], 1e-9 * s[0])
        Fu, usac_inliers = self.usac()
        n, nu = int(np.count_nonzero(inliers)), int(np.count_nonzero(usac_inliers))
        print('    BEEM %d inliers, USAC_DEFAULT %d, of %d matches' % (n, nu, len(p1)))
        self.assertGreater(nu, 1000)
        self.assertGreaterEqual(n, 0.95 * nu)
        self.assertLessEqual(n, 1.10 * nu)
        d_own = sampson(F, p1[inliers], p2[inliers])
        d_usac = sampson(F, p1[usac_inliers], p2[usac_inliers])
        d_back = sampson(Fu, p1[inliers], p2[inliers])
        self.assertLessEqual(d_own.max(), THRESHOLD * (1 + 1e-6))
        self.assertLess(np.sqrt(np.mean(d_own ** 2)), 0.6)
        self.assertGreater(np.mean(d_usac <= THRESHOLD), 0.95)
        self.assertGreater(np.mean(d_back <= THRESHOLD), 0.95)

    def test_keypoints_with_ratios(self):
        d = self.aloe()
        F, mask = cv.findFundamentalMatBEEM(d['k1'], d['k2'], d['ratios'])
        mask = mask.ravel() != 0
        self.assertEqual(len(mask), len(d['ratios']))
        self.assertFalse(np.any(mask[d['ratios'] > RATIO_LIMIT]))
        p1, p2, _ = self.points(used_only=False)
        used = d['ratios'] <= RATIO_LIMIT
        self.check_against_usac(F, mask[used], p1[used], p2[used])

        # The same call with the report: 2-SIFT samples, and the same model (same seed).
        F2, mask2, report = cv.findFundamentalMatBEEMWithReport(d['k1'], d['k2'], d['ratios'], cv.BEEMParams())
        self.assertEqual(report.sampleKind, cv.BEEMReport_SAMPLE_2SIFT)
        self.assertTrue(report.modelFound)
        self.assertEqual(report.inliers, int(np.count_nonzero(mask)))
        self.assertEqual(report.usedCorrespondences, int(np.count_nonzero(used)))
        self.assertTrue(np.array_equal(F, F2))
        self.assertGreaterEqual(report.searchTime, 0)

    def test_points_only(self):
        p1, p2, ratios = self.points()
        # Without a prior (None) and with the ratios as the prior.
        for r in (None, ratios):
            F, mask, report = cv.findFundamentalMatBEEMWithReport(p1, p2, r, cv.BEEMParams())
            self.assertEqual(report.sampleKind, cv.BEEMReport_SAMPLE_POINTS)
            if r is None:
                self.assertEqual(report.estimatedInlierRate, -1)
            else:
                self.assertGreater(report.estimatedInlierRate, 0.3)
            self.check_against_usac(F, mask.ravel() != 0, p1, p2)
        # N x 2 float64 and N x 1 two-channel input, as for findFundamentalMat.
        F64, _ = cv.findFundamentalMatBEEM(p1.astype(np.float64), p2.astype(np.float64), ratios)
        F2c, _ = cv.findFundamentalMatBEEM(p1.reshape(-1, 1, 2), p2.reshape(-1, 1, 2), ratios)
        self.assertEqual(F64.shape, (3, 3))
        self.assertEqual(F2c.shape, (3, 3))

    def test_params_by_keyword(self):
        d = self.aloe()
        params = cv.BEEMParams()
        self.assertEqual(params.threshold, THRESHOLD)
        self.assertEqual(params.ratioThreshold, RATIO_LIMIT)
        _, wide = cv.findFundamentalMatBEEM(d['k1'], d['k2'], d['ratios'], params=params)
        params.threshold = 0.5
        params.ratioThreshold = 0.6
        _, narrow = cv.findFundamentalMatBEEM(d['k1'], d['k2'], d['ratios'], params=params)
        wide, narrow = wide.ravel() != 0, narrow.ravel() != 0
        self.assertFalse(np.any(narrow[d['ratios'] > 0.6]))
        self.assertLess(np.count_nonzero(narrow), 0.9 * np.count_nonzero(wide))
        # By keyword in the report's form too, and in the points-only form.
        _, mask, report = cv.findFundamentalMatBEEMWithReport(d['k1'], d['k2'], d['ratios'], params=params)
        self.assertEqual(report.usedCorrespondences, int(np.count_nonzero(d['ratios'] <= 0.6)))
        self.assertEqual(report.inliers, int(np.count_nonzero(mask)))
        p1, p2, ratios = self.points()
        _, _, report = cv.findFundamentalMatBEEMWithReport(points1=p1, points2=p2, ratios=ratios,
                                                           params=params)
        self.assertEqual(report.usedCorrespondences, int(np.count_nonzero(ratios <= 0.6)))

    def test_custom_prior(self):
        d = self.aloe()
        default = cv.beem.RatioPrior.createDefault()
        inl = np.asarray(default.inlierSamples(), np.float32).ravel()
        out = np.asarray(default.outlierSamples(), np.float32).ravel()
        self.assertGreater(len(inl), 100)
        self.assertGreater(len(out), 100)
        # A default BEEMParams uses the shipped priors of its detector (SIFT).
        defaults = cv.BEEMParams()
        self.assertTrue(np.array_equal(np.asarray(defaults.usedRatioPrior().inlierSamples()).ravel(), inl))
        self.assertGreater(len(defaults.usedOutlierSupport().samples()), 100)
        defaults.detector = cv.beem.DETECTOR_ORB
        orb = np.asarray(defaults.usedRatioPrior().inlierSamples()).ravel()
        self.assertFalse(np.array_equal(orb, inl))
        folder = tempfile.mkdtemp()
        try:
            # A prior saved and loaded again gives the same result as the default.
            path = os.path.join(folder, 'prior.yml')
            cv.beem.RatioPrior(inl, out).save(path)
            loaded = cv.beem.RatioPrior.load(path)
            self.assertTrue(np.array_equal(np.asarray(loaded.inlierSamples()).ravel(), inl))
            pom_path = os.path.join(folder, 'pom.yml')
            cv.beem.OutlierSupportDistribution.createDefault().save(pom_path)
            params = cv.BEEMParams()
            params.setRatioPrior(loaded)
            params.setOutlierSupport(cv.beem.OutlierSupportDistribution.load(pom_path))
            self.assertTrue(np.array_equal(np.asarray(params.usedRatioPrior().inlierSamples()).ravel(), inl))
            F, _, report = cv.findFundamentalMatBEEMWithReport(d['k1'], d['k2'], d['ratios'], params)
            F0, _, report0 = cv.findFundamentalMatBEEMWithReport(d['k1'], d['k2'], d['ratios'], cv.BEEMParams())
            self.assertTrue(np.array_equal(F, F0))
            self.assertEqual(report.estimatedInlierRate, report0.estimatedInlierRate)
            # A prior is used: with the inlier and outlier samples swapped, alpha-hat changes a lot.
            params.setRatioPrior(cv.beem.RatioPrior(out, inl))
            _, _, swapped = cv.findFundamentalMatBEEMWithReport(d['k1'], d['k2'], d['ratios'], params)
            print('    alpha-hat %.3f with the default prior, %.3f with it swapped'
                  % (report0.estimatedInlierRate, swapped.estimatedInlierRate))
            self.assertGreater(abs(swapped.estimatedInlierRate - report0.estimatedInlierRate), 0.2)
            # A file without one of the samples is a cv.error naming it.
            bad = os.path.join(folder, 'bad.yml')
            fs = cv.FileStorage(bad, cv.FILE_STORAGE_WRITE)
            fs.write('inlier_ratios', inl)
            fs.release()
            with self.assertRaises(cv.error) as e:
                cv.beem.RatioPrior.load(bad)
            self.assertIn("'outlier_ratios' is missing", str(e.exception))
        finally:
            for f in os.listdir(folder):
                os.remove(os.path.join(folder, f))
            os.rmdir(folder)

    def test_knn_matches(self):
        d = self.aloe()
        knn = cv.BFMatcher(cv.NORM_L2).knnMatch(d['dq'], d['dt'], k=2)
        k1, k2, ratios, matches = cv.beem.fromKnnMatches(d['kq'], d['kt'], knn)
        self.assertEqual(len(k1), len(matches))
        self.assertEqual(len(ratios), len(matches))
        for i in (0, len(matches) // 2, len(matches) - 1):
            m = matches[i]
            self.assertEqual(k1[i].pt, d['kq'][m.queryIdx].pt)
            self.assertEqual(k2[i].pt, d['kt'][m.trainIdx].pt)
        F, mask = cv.findFundamentalMatBEEM(k1, k2, ratios)
        self.assertEqual(F.shape, (3, 3))
        self.assertGreater(np.count_nonzero(mask), 1000)

    def test_bad_input(self):
        d = self.aloe()
        with self.assertRaises(cv.error) as e:
            cv.findFundamentalMatBEEM(d['k1'], d['k2'][:-1], d['ratios'])
        self.assertIn('keypoints2', str(e.exception))
        params = cv.BEEMParams()
        params.threshold = -1
        with self.assertRaises(cv.error) as e:
            cv.findFundamentalMatBEEM(d['k1'], d['k2'], d['ratios'], params=params)
        self.assertIn('threshold', str(e.exception))


if __name__ == '__main__':
    NewOpenCVTests.bootstrap()

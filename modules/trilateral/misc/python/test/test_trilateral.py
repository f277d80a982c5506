#!/usr/bin/env python
# The Python binding of the trilateral module: cv.trilateral.trilateralFilter, the
# TrilateralFilter Algorithm, TrilateralParams and the tuning constants.

import numpy as np
import cv2 as cv

from tests_common import NewOpenCVTests


def plane(h, w, gx, gy, offset):
    y, x = np.mgrid[0:h, 0:w]
    return (offset + gx * x + gy * y).astype(np.float32)


def noisy_step(h=48, w=96, jump=1.0, noise=0.02):
    """A ramp with a vertical step at column w/2, and a noisy copy of it."""
    clean = plane(h, w, 0.01, 0.005, 0.2)
    clean[:, w // 2:] += jump
    rng = np.random.RandomState(7)
    return clean, (clean + rng.normal(0, noise, clean.shape)).astype(np.float32)


class trilateral_test(NewOpenCVTests):

    def test_ramp_stays_a_ramp(self):
        # A tilted plane is its own piecewise-linear approximation: the trilateral filter returns
        # it unchanged up to the border. The bilateral filter keeps it only where its window
        # lies inside the image.
        src = plane(48, 64, 0.01, 0.02, 0.1)
        sigma = 4.0
        dst = cv.trilateral.trilateralFilter(src, sigma)
        self.assertEqual(dst.shape, src.shape)
        self.assertEqual(dst.dtype, np.float32)
        self.assertLess(np.abs(dst - src).max(), 1e-5)

        r = int(np.ceil(3 * sigma))
        bil = cv.bilateralFilter(src, 2 * r + 1, 0.1 * float(src.max() - src.min()), sigma)
        self.assertLess(np.abs(bil - src)[r:-r, r:-r].max(), 1e-5)
        self.assertGreater(np.abs(bil - src)[0, :].max(), 0.02)

    def test_denoises_and_keeps_the_step(self):
        clean, src = noisy_step()
        dst = cv.trilateral.trilateralFilter(src, 3.0)
        rms = lambda a: float(np.sqrt(np.mean((a - clean) ** 2)))
        self.assertLess(rms(dst), 0.5 * rms(src))
        step = src.shape[1] // 2
        jump = np.median(dst[:, step + 2] - dst[:, step - 3])   # 1.05 without noise
        self.assertGreater(jump, 0.95)

    def test_types_and_channels(self):
        _, gray = noisy_step()
        # An (h, w, 3) array is a 3-channel image, filtered as one vector signal: equal channels
        # give the one-channel result in each channel.
        colour = cv.trilateral.trilateralFilter(np.dstack([gray] * 3), 3.0)
        self.assertEqual(colour.shape, gray.shape + (3,))
        expected = cv.trilateral.trilateralFilter(gray, 3.0)
        for c in range(3):
            self.assertLess(np.abs(colour[..., c] - expected).max(), 1e-5)

        u8 = cv.trilateral.trilateralFilter(np.clip(gray * 100, 0, 255).astype(np.uint8), 3.0)
        self.assertEqual((u8.shape, u8.dtype), (gray.shape, np.uint8))
        signal = np.linspace(0, 1, 200).reshape(1, -1)
        out = cv.trilateral.trilateralFilter(signal, 5.0)
        self.assertEqual(out.dtype, np.float64)
        self.assertLess(np.abs(out - signal).max(), 1e-12)

    def test_algorithm(self):
        _, src = noisy_step()
        f = cv.trilateral.createTrilateralFilter(3.0)
        self.assertEqual(f.getSigmaSpace(), 3.0)
        self.assertEqual(f.getTuning(), cv.trilateral.TRILATERAL_TUNING_NOISE_AWARE)
        self.assertEqual(f.getUsedParams().windowRadius, 0)   # no call yet
        np.testing.assert_array_equal(f.filter(src), cv.trilateral.trilateralFilter(src, 3.0))

        f.setRegionThreshold(0.1)
        f.filter(src)
        p = f.getUsedParams()
        self.assertEqual(p.sigmaSpace, 3.0)
        self.assertEqual(p.windowRadius, 9)
        self.assertEqual(p.regionThreshold, 0.1)
        self.assertGreater(p.sigmaGradient, 0)
        self.assertGreater(p.noiseSigma, 0)

        grad = f.getSmoothedGradient()
        self.assertEqual(grad.shape, src.shape + (2,))   # (d/dx, d/dy)
        far = np.s_[:, 5:30]
        self.assertLess(abs(np.median(grad[far][..., 0]) - 0.01), 0.005)
        self.assertLess(abs(np.median(grad[far][..., 1]) - 0.005), 0.005)

        # Far from the step the region is the whole window; beside it, it stops at the step.
        radius = f.getRegionRadius()
        self.assertEqual(radius.dtype, np.int32)
        self.assertEqual(radius.shape, src.shape)
        self.assertEqual(int(np.median(radius[:, 10:30])), p.windowRadius)
        self.assertLessEqual(int(radius[:, 46:50].max()), 2)

        # No region growth: every sample is its own region, nothing is smoothed.
        f.setMaxRegionLevel(0)
        dst = f.filter(src)
        self.assertEqual(f.getUsedParams().maxRegionLevel, 0)
        self.assertEqual(int(f.getRegionRadius().max()), 0)
        np.testing.assert_array_equal(dst, src)

    def test_fast_and_tiled_modes(self):
        clean, src = noisy_step(96, 160)
        exact = cv.trilateral.trilateralFilter(src, 6.0)
        fast = cv.trilateral.trilateralFilter(src, 6.0, fast=True)
        peak = float(exact.max() - exact.min())
        psnr = 20 * np.log10(peak / float(np.sqrt(np.mean((fast - exact) ** 2))))
        self.assertGreater(psnr, 40.0)
        ramp = plane(40, 50, 0.02, -0.01, 0.3)
        self.assertLess(np.abs(cv.trilateral.trilateralFilter(ramp, 8.0, fast=True) - ramp).max(), 1e-5)
        # Tiles give the untiled result exactly, in both modes.
        for f in (False, True):
            whole = cv.trilateral.trilateralFilter(src, 3.0, fast=f)
            tiled = cv.trilateral.trilateralFilter(src, 3.0, fast=f, tileSize=40)
            np.testing.assert_array_equal(tiled, whole)

        a = cv.trilateral.createTrilateralFilter(3.0)
        self.assertFalse(a.getFast())
        self.assertEqual(a.getTileSize(), 0)
        a.setFast(True)
        a.setTileSize(40)
        self.assertTrue(a.getFast())
        self.assertEqual(a.getTileSize(), 40)
        np.testing.assert_array_equal(a.filter(src), cv.trilateral.trilateralFilter(src, 3.0, fast=True))
        with self.assertRaisesRegex(cv.error, 'tileSize'):
            a.setTileSize(-1)
        with self.assertRaisesRegex(cv.error, 'tileSize'):
            cv.trilateral.trilateralFilter(src, 3.0, tileSize=-3)

    def test_params_and_tuning(self):
        p = cv.trilateral.TrilateralParams()
        p.sigmaRange = 0.25
        self.assertEqual(p.sigmaRange, 0.25)
        self.assertNotEqual(cv.trilateral.TRILATERAL_TUNING_PAPER, cv.trilateral.TRILATERAL_TUNING_NOISE_AWARE)

        _, src = noisy_step()
        f = cv.trilateral.createTrilateralFilter(3.0, tuning=cv.trilateral.TRILATERAL_TUNING_PAPER)
        f.filter(src)
        self.assertEqual(f.getUsedParams().noiseSigma, 0)   # the paper's rules estimate no noise

    def test_read_write(self):
        f = cv.trilateral.createTrilateralFilter(5.0, 0.12, cv.trilateral.TRILATERAL_TUNING_PAPER)
        f.setSigmaRange(0.3)
        fs = cv.FileStorage('.yml', cv.FILE_STORAGE_WRITE | cv.FILE_STORAGE_MEMORY)
        f.write(fs, 'filter')
        text = fs.releaseAndGetString()

        g = cv.trilateral.createTrilateralFilter()
        fs = cv.FileStorage(text, cv.FILE_STORAGE_READ | cv.FILE_STORAGE_MEMORY)
        g.read(fs.getNode('filter'))
        self.assertEqual(g.getSigmaSpace(), 5.0)
        self.assertEqual(g.getBeta(), 0.12)
        self.assertEqual(g.getTuning(), cv.trilateral.TRILATERAL_TUNING_PAPER)
        self.assertEqual(g.getSigmaRange(), 0.3)

        bad = text.replace('sigmaSpace: 5.', 'sigmaSpace: -5.')
        self.assertNotEqual(bad, text)
        fs = cv.FileStorage(bad, cv.FILE_STORAGE_READ | cv.FILE_STORAGE_MEMORY)
        with self.assertRaisesRegex(cv.error, 'sigmaSpace'):
            g.read(fs.getNode('filter'))

    def test_bad_arguments(self):
        _, src = noisy_step()
        tri = cv.trilateral.trilateralFilter
        for sigma in (0.0, -1.0, float('nan'), float('inf')):
            with self.assertRaisesRegex(cv.error, 'sigmaSpace'):
                tri(src, sigma)
        # In Python the optional dst comes third, as in every OpenCV function: name the others.
        for beta in (0.0, 1.5):
            with self.assertRaisesRegex(cv.error, 'beta'):
                tri(src, 4.0, beta=beta)
        with self.assertRaisesRegex(cv.error, 'tuning'):
            tri(src, 4.0, tuning=7)
        with self.assertRaisesRegex(cv.error, 'depth'):
            tri(src.astype(np.int8), 4.0)
        with self.assertRaisesRegex(cv.error, 'channels'):
            tri(np.dstack([src] * 5), 4.0)
        with self.assertRaisesRegex(cv.error, 'empty'):
            tri(np.zeros((0, 0), np.float32), 4.0)

        f = cv.trilateral.createTrilateralFilter()
        with self.assertRaisesRegex(cv.error, 'sigmaSpace'):
            f.setSigmaSpace(0)
        with self.assertRaisesRegex(cv.error, 'sigmaRange'):
            f.setSigmaRange(-1)
        with self.assertRaisesRegex(cv.error, 'maxRegionLevel'):
            f.setMaxRegionLevel(-2)
        self.assertEqual(f.getSigmaSpace(), 4.0)   # a rejected value changes nothing

    def test_save_and_read_back(self):
        # Algorithm.save() names the object by getDefaultName(), which must be a valid FileStorage
        # key; the file reads back into a new object, in YAML and in JSON, for the three classes.
        import os, tempfile
        f = cv.trilateral.createTrilateralFilter(5.0, 0.12, cv.trilateral.TRILATERAL_TUNING_PAPER)
        t = cv.trilateral.createTonemapTrilateral(1.8, 3.0)
        m = cv.trilateral.createTrilateralMeshFilter(0.5, cv.trilateral.TRILATERAL_MESH_SOLVER_CLOSED_FORM, 3)
        cases = [(f, cv.trilateral.createTrilateralFilter, lambda o: (o.getSigmaSpace(), o.getBeta(), o.getTuning())),
                 (t, cv.trilateral.createTonemapTrilateral, lambda o: (o.getGamma(), o.getContrast())),
                 (m, cv.trilateral.createTrilateralMeshFilter, lambda o: (o.getSigmaSpace(), o.getSolver(), o.getIterations()))]
        folder = tempfile.mkdtemp()
        try:
            for ext in ('.yml', '.json'):
                for obj, create, state in cases:
                    path = os.path.join(folder, 'algorithm' + ext)
                    obj.save(path)
                    fs = cv.FileStorage(path, cv.FILE_STORAGE_READ)
                    self.assertFalse(fs.getNode(obj.getDefaultName()).empty())
                    fresh = create()
                    fresh.read(fs.getFirstTopLevelNode())
                    fs.release()
                    self.assertEqual(state(fresh), state(obj))
        finally:
            for name in os.listdir(folder):
                os.remove(os.path.join(folder, name))
            os.rmdir(folder)


if __name__ == '__main__':
    NewOpenCVTests.bootstrap()

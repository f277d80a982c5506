#!/usr/bin/env python
# The Python binding of cv.trilateral.TonemapTrilateral, used where a cv.Tonemap is expected.

import numpy as np
import cv2 as cv

from tests_common import NewOpenCVTests


def hdr_scene(h=96, w=128):
    """Linear BGR radiance: a bright window (x1000) beside a dim textured wall."""
    rng = np.random.RandomState(3)
    texture = np.exp(rng.normal(0, 0.2, (h, w))).astype(np.float32)
    lum = 0.01 * texture
    lum[:, w // 2:] *= 1000.0
    colour = np.array([0.8, 1.0, 1.2], np.float32)
    return (lum[:, :, None] * colour[None, None, :]).astype(np.float32)


class trilateral_tonemap_test(NewOpenCVTests):

    def test_in_the_tonemap_slot(self):
        tm = cv.trilateral.createTonemapTrilateral()
        # A cv.Tonemap; the standalone binding (opencv_trilateral, which these tests also run on)
        # has its own Tonemap class with cv.Tonemap's methods.
        self.assertTrue(isinstance(tm, getattr(cv.trilateral, 'Tonemap', cv.Tonemap)))
        self.assertAlmostEqual(tm.getGamma(), 2.2, places=5)
        hdr = hdr_scene()
        ldr = tm.process(hdr)
        self.assertEqual(ldr.shape, hdr.shape)
        self.assertEqual(ldr.dtype, np.float32)
        self.assertGreaterEqual(float(ldr.min()), 0.0)
        self.assertLessEqual(float(ldr.max()), 1.0)
        # The 1000:1 step is compressed to under 100:1 (in linear light), while the texture keeps
        # its relative contrast on both sides: under gamma 2.2 a log-normal texture of sigma 0.2
        # has std/mean of about 0.09, and the result keeps 0.086 (a global curve would flatten one side).
        grey = ldr.mean(axis=2)
        left, right = grey[:, :56], grey[:, 72:]
        self.assertLess((float(right.mean()) / float(left.mean())) ** 2.2, 100.0)
        self.assertGreater(float(left.std() / left.mean()), 0.06)
        self.assertGreater(float(right.std() / right.mean()), 0.06)
        # A constant factor on the radiance does not change the result.
        self.assertLess(float(np.abs(tm.process(hdr * 8.0) - ldr).max()), 1e-5)

    def test_bad_arguments(self):
        with self.assertRaisesRegex(cv.error, 'gamma'):
            cv.trilateral.createTonemapTrilateral(gamma=0.0)
        tm = cv.trilateral.createTonemapTrilateral()
        with self.assertRaises(cv.error):
            tm.process(np.zeros((8, 8, 3), np.uint8))


if __name__ == '__main__':
    NewOpenCVTests.bootstrap()

#!/usr/bin/env python3
# The standalone binding's own behaviour, beyond the module's tests that run_tests.py runs on it:
# arrays shared and not copied, cv2's conversion rules, cv2.error, the cv2 classes the objects
# stand for, and save()/read() through cv2.FileStorage in YAML and JSON.

import os
import tempfile
import unittest

import numpy as np
import cv2

import opencv_trilateral as tri


def ramp_with_step(h=40, w=64):
    y, x = np.mgrid[0:h, 0:w]
    img = (0.01 * x + 0.02 * y).astype(np.float32)
    img[:, w // 2:] += 1.0
    return img + np.random.RandomState(1).normal(0, 0.02, img.shape).astype(np.float32)


def grid_mesh(n=10):
    y, x = np.mgrid[0:n, 0:n]
    vertices = np.stack([x.ravel(), y.ravel(), np.zeros(n * n)], axis=1)
    vertices[:, 2] = np.random.RandomState(2).normal(0, 0.2, n * n)
    a = (y[:-1, :-1] * n + x[:-1, :-1]).ravel()
    faces = np.concatenate([np.stack([a, a + 1, a + n + 1], 1), np.stack([a, a + n + 1, a + n], 1)])
    return vertices, faces   # float64 and int64, numpy's defaults


class ArraysTest(unittest.TestCase):

    def test_output_array_is_written_in_place(self):
        src = ramp_with_step()
        expected = tri.trilateralFilter(src, 3.0)
        dst = np.zeros_like(src)
        out = tri.trilateralFilter(src, 3.0, dst)
        self.assertIs(out, dst)
        np.testing.assert_array_equal(dst, expected)
        # src as its own dst.
        inplace = src.copy()
        self.assertIs(tri.trilateralFilter(inplace, 3.0, inplace), inplace)
        np.testing.assert_array_equal(inplace, expected)

    def test_views_are_wrapped_without_copy(self):
        # Rows 5..44 of a larger array: a view with the parent's row stride. Filtered in place,
        # the parent changes there and only there: the binding wrapped its memory.
        parent = np.zeros((50, 64), np.float32)
        parent[5:45] = ramp_with_step()
        view = parent[5:45]
        expected = tri.trilateralFilter(np.ascontiguousarray(view), 3.0)
        self.assertIs(tri.trilateralFilter(view, 3.0, view), view)
        np.testing.assert_array_equal(parent[5:45], expected)
        self.assertTrue((parent[:5] == 0).all() and (parent[45:] == 0).all())

    def test_layouts_that_need_a_copy(self):
        src = ramp_with_step()
        # A transposed input is copied (as cv2 does) and filtered like its contiguous copy.
        t = src.T
        np.testing.assert_array_equal(tri.trilateralFilter(t, 3.0), tri.trilateralFilter(np.ascontiguousarray(t), 3.0))
        # An output array is never copied: a layout cv::Mat cannot hold is refused.
        with self.assertRaisesRegex(cv2.error, 'Layout of the output array dst'):
            tri.trilateralFilter(src, 3.0, np.zeros_like(src).T)
        readonly = np.zeros_like(src)
        readonly.flags.writeable = False
        with self.assertRaisesRegex(cv2.error, 'read-only'):
            tri.trilateralFilter(src, 3.0, readonly)

    def test_results_share_memory_with_the_result(self):
        f = tri.createTrilateralFilter(3.0)
        f.filter(ramp_with_step())
        g = f.getSmoothedGradient()
        self.assertEqual((g.dtype, g.shape), (np.float32, (40, 64, 2)))
        self.assertTrue(g.flags.writeable)
        self.assertIsNotNone(g.base)   # the memory of the C++ result, not a copy made for Python
        self.assertIsNone(tri.createTrilateralFilter().getSmoothedGradient())   # empty -> None, as cv2

    def test_channels_and_dimensions(self):
        src = ramp_with_step()
        colour = np.dstack([src, src, src])
        out = tri.trilateralFilter(colour, 3.0)
        self.assertEqual(out.shape, colour.shape)
        signal = np.linspace(0, 1, 300)                    # 1-D: an N x 1 signal, as in cv2
        out = tri.trilateralFilter(signal, 4.0)
        self.assertEqual((out.shape, out.dtype), ((300, 1), np.float64))
        self.assertLess(float(np.abs(out[:, 0] - signal).max()), 1e-12)

    def test_numpy_default_integers_for_faces(self):
        vertices, faces = grid_mesh()
        closed = tri.TRILATERAL_MESH_SOLVER_CLOSED_FORM
        a, na = tri.trilateralMeshFilter(vertices, faces, solver=closed)
        b, nb = tri.trilateralMeshFilter(vertices, faces.astype(np.int32), solver=closed)
        np.testing.assert_array_equal(a, b)
        self.assertEqual(na.shape, vertices.shape)
        dst = np.zeros_like(vertices)
        out, _ = tri.trilateralMeshFilter(vertices, faces, dst, solver=closed)
        self.assertIs(out, dst)


class ErrorsTest(unittest.TestCase):

    def test_cv2_error_with_cv2_attributes(self):
        with self.assertRaises(cv2.error) as ctx:
            tri.trilateralFilter(ramp_with_step(), -1.0)
        e = ctx.exception
        self.assertIn('sigmaSpace', e.err)
        self.assertIsInstance(e.code, int)
        self.assertIsInstance(e.line, int)
        self.assertTrue(e.func)
        self.assertIn(e.err, str(e))

    def test_conversion_errors(self):
        src = ramp_with_step()
        with self.assertRaisesRegex(cv2.error, 'src is not a numpy array'):
            tri.trilateralFilter('image.png', 3.0)
        with self.assertRaisesRegex(cv2.error, "'sigmaSpace' is required to be a number"):
            tri.trilateralFilter(src, 'three')
        with self.assertRaisesRegex(cv2.error, "'tuning' is required to be an integer"):
            tri.trilateralFilter(src, 3.0, tuning=1.5)
        with self.assertRaisesRegex(cv2.error, 'data type = uint32 is not supported'):
            tri.trilateralFilter(src.astype(np.uint32), 3.0)
        with self.assertRaisesRegex(cv2.error, 'gamma'):
            tri.createTonemapTrilateral().setGamma(-1.0)
        with self.assertRaisesRegex(cv2.error, "'fast' is not convertable to bool"):
            tri.trilateralFilter(src, 3.0, fast=0.5)
        with self.assertRaisesRegex(cv2.error, "'tileSize' is required to be an integer"):
            tri.trilateralFilter(src, 3.0, tileSize='big')
        with self.assertRaises(TypeError):
            tri.trilateralFilter(src, 3.0, nonsense=1)


class ClassesTest(unittest.TestCase):

    def test_the_methods_of_the_cv2_classes(self):
        tm = tri.createTonemapTrilateral()
        self.assertIsInstance(tm, tri.Tonemap)
        self.assertIsInstance(tm, tri.Algorithm)
        self.assertIsInstance(tri.createTrilateralFilter(), tri.Algorithm)
        self.assertIsInstance(tri.createTrilateralMeshFilter(), tri.Algorithm)
        # Every method of cv2.Tonemap (and so of cv2.Algorithm) is there.
        for name in dir(cv2.Tonemap):
            if not name.startswith('__') and callable(getattr(cv2.Tonemap, name)):
                self.assertTrue(callable(getattr(tm, name, None)), name)
        self.assertFalse(tm.empty())
        self.assertEqual(tm.getDefaultName(), 'opencv_trilateral_TonemapTrilateral')

    def test_code_written_for_cv2_tonemap(self):
        def tonemap_to_8bit(tonemap, hdr, gamma):
            tonemap.setGamma(gamma)
            return np.clip(tonemap.process(hdr) * 255, 0, 255).astype(np.uint8), tonemap.getGamma()

        hdr = np.exp(np.random.RandomState(4).uniform(-4, 0, (48, 64, 3))).astype(np.float32)
        for tm in (cv2.createTonemap(), cv2.createTonemapDrago(), tri.createTonemapTrilateral()):
            ldr, gamma = tonemap_to_8bit(tm, hdr, 2.0)
            self.assertEqual((ldr.shape, ldr.dtype), (hdr.shape, np.uint8))
            self.assertAlmostEqual(gamma, 2.0, places=6)
        self.assertGreater(int(ldr.max()), int(ldr.min()))

    def test_defaults_are_the_cpp_defaults(self):
        f = tri.createTrilateralFilter()
        self.assertEqual((f.getSigmaSpace(), f.getBeta(), f.getTuning()), (4.0, 0.15, tri.TRILATERAL_TUNING_NOISE_AWARE))
        tm = tri.createTonemapTrilateral()
        self.assertAlmostEqual(tm.getGamma(), 2.2, places=6)
        self.assertEqual((tm.getContrast(), tm.getSigmaSpace()), (4.0, 0.0))
        self.assertAlmostEqual(tm.getSaturation(), 0.7, places=6)
        m = tri.createTrilateralMeshFilter()
        self.assertEqual((m.getSigmaSpace(), m.getSolver(), m.getIterations()), (0.0, tri.TRILATERAL_MESH_SOLVER_AUTO, -1))
        self.assertEqual((f.getFast(), f.getTileSize()), (False, 0))
        self.assertIn('trilateralFilter(src, sigmaSpace[, dst[, beta[, tuning[, fast[, tileSize]]]]]) -> dst',
                      tri.trilateralFilter.__doc__)

    def test_stage_times(self):
        tm = tri.createTonemapTrilateral()
        tm.process(np.ones((32, 32, 3), np.float32))
        names, ms = tm.getStageTimes()
        self.assertEqual(len(names), len(ms))
        self.assertTrue(all(isinstance(n, str) for n in names))
        self.assertTrue(all(t >= 0 for t in ms))


class SaveLoadTest(unittest.TestCase):

    def objects(self):
        f = tri.createTrilateralFilter(5.0, 0.12, tri.TRILATERAL_TUNING_PAPER)
        f.setSigmaRange(0.3)
        t = tri.createTonemapTrilateral(1.8, 3.0, 0.5, 9.0, 0.2)
        t.setBaseFilter(tri.TONEMAP_BASE_BILATERAL)
        m = tri.createTrilateralMeshFilter(0.5, tri.TRILATERAL_MESH_SOLVER_CLOSED_FORM, 3)
        m.setRegionThreshold(0.25)
        return [
            (f, tri.createTrilateralFilter, lambda o: (o.getSigmaSpace(), o.getBeta(), o.getTuning(), o.getSigmaRange())),
            (t, tri.createTonemapTrilateral,
             lambda o: (o.getGamma(), o.getContrast(), o.getSaturation(), o.getSigmaSpace(), o.getBeta(), o.getBaseFilter())),
            (m, tri.createTrilateralMeshFilter,
             lambda o: (o.getSigmaSpace(), o.getSolver(), o.getIterations(), o.getRegionThreshold())),
        ]

    def test_save_and_read_back(self):
        with tempfile.TemporaryDirectory() as d:
            for ext in ('.yml', '.json'):
                for obj, create, state in self.objects():
                    path = os.path.join(d, obj.getDefaultName() + ext)
                    obj.save(path)
                    fs = cv2.FileStorage(path, cv2.FILE_STORAGE_READ)
                    node = fs.getNode(obj.getDefaultName())
                    self.assertTrue(node.isMap(), path)
                    fresh = create()
                    self.assertNotEqual(state(fresh), state(obj))
                    fresh.read(node)
                    self.assertEqual(state(fresh), state(obj), path)
                    fresh = create()
                    fresh.read(fs.getFirstTopLevelNode())
                    self.assertEqual(state(fresh), state(obj), path)

    def test_write_into_a_cv2_file_storage(self):
        fs = cv2.FileStorage('.json', cv2.FILE_STORAGE_WRITE | cv2.FILE_STORAGE_MEMORY)
        objects = self.objects()
        for i, (obj, _, _) in enumerate(objects):
            obj.write(fs, 'object%d' % i)
        text = fs.releaseAndGetString()
        fs = cv2.FileStorage(text, cv2.FILE_STORAGE_READ | cv2.FILE_STORAGE_MEMORY)
        for i, (obj, create, state) in enumerate(objects):
            fresh = create()
            fresh.read(fs.getNode('object%d' % i))
            self.assertEqual(state(fresh), state(obj))
        with self.assertRaisesRegex(cv2.error, 'opencv_trilateral_TrilateralFilter'):
            tri.createTrilateralFilter().read(fs.getNode('object1'))   # a tone mapper's node


if __name__ == '__main__':
    unittest.main()

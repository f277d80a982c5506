#!/usr/bin/env python
# The Python binding of the trilateral mesh filter: cv.trilateral.trilateralMeshFilter, the
# TrilateralMeshFilter Algorithm, its statistics and parameters.

import numpy as np
import cv2 as cv

from tests_common import NewOpenCVTests


def grid(n):
    """n x n vertices at unit spacing in the plane z = 0, two triangles per square (normal +z)."""
    y, x = np.mgrid[0:n, 0:n]
    vertices = np.stack([x.ravel(), y.ravel(), np.zeros(n * n)], axis=1).astype(np.float64)
    a = (y[:-1, :-1] * n + x[:-1, :-1]).ravel()
    b, c = a + 1, a + n
    d = c + 1
    faces = np.concatenate([np.stack([a, b, d], 1), np.stack([a, d, c], 1)]).astype(np.int32)
    return vertices, faces


def noisy_plane(n=24, noise=0.3, seed=7):
    vertices, faces = grid(n)
    noisy = vertices.copy()
    noisy[:, 2] += np.random.RandomState(seed).normal(0, noise, n * n)
    return vertices, noisy, faces


def face_normals(vertices, faces):
    n = np.cross(vertices[faces[:, 1]] - vertices[faces[:, 0]], vertices[faces[:, 2]] - vertices[faces[:, 0]])
    return n / np.linalg.norm(n, axis=1, keepdims=True)


def mean_angle_to_up(vertices, faces):
    return float(np.degrees(np.arccos(np.clip(face_normals(vertices, faces)[:, 2], -1, 1))).mean())


class trilateral_mesh_test(NewOpenCVTests):

    def test_noisy_plane_becomes_flat(self):
        clean, noisy, faces = noisy_plane()
        before = mean_angle_to_up(noisy, faces)
        self.assertGreater(before, 15.0)
        dst, normals = cv.trilateral.trilateralMeshFilter(noisy, faces)
        # Same vertices, in the same order: each moves mostly along the plane's normal.
        self.assertEqual(dst.shape, noisy.shape)
        self.assertEqual(dst.dtype, np.float64)
        self.assertLess(float(np.abs(dst[:, :2] - noisy[:, :2]).max()), 0.5)
        self.assertLess(mean_angle_to_up(dst, faces), 0.2 * before)
        self.assertLess(float(np.std(dst[:, 2])), 0.5 * float(np.std(noisy[:, 2])))
        # Output normals: unit rows, pointing up.
        self.assertEqual(normals.shape, noisy.shape)
        np.testing.assert_allclose(np.linalg.norm(normals, axis=1), 1.0, atol=1e-9)
        self.assertGreater(float(normals[:, 2].min()), 0.8)
        # Single precision in, single precision out.
        dst32, _ = cv.trilateral.trilateralMeshFilter(noisy.astype(np.float32), faces)
        self.assertEqual(dst32.dtype, np.float32)
        self.assertEqual(dst32.shape, noisy.shape)

    def test_algorithm(self):
        _, noisy, faces = noisy_plane()
        closed = cv.trilateral.TRILATERAL_MESH_SOLVER_CLOSED_FORM
        f = cv.trilateral.createTrilateralMeshFilter(0, closed)
        self.assertEqual(f.getSolver(), closed)
        self.assertEqual(f.getIterations(), -1)
        dst, _ = f.filter(noisy, faces)
        expected, _ = cv.trilateral.trilateralMeshFilter(noisy, faces, solver=closed)
        np.testing.assert_array_equal(dst, expected)

        p = f.getUsedParams()
        self.assertEqual(p.solver, closed)
        self.assertEqual(p.iterations, 2)
        self.assertAlmostEqual(p.sigmaSpace, 1.5 * p.meanEdgeLength, places=12)
        s = f.getStatistics()
        n = 24
        self.assertEqual((s.vertices, s.faces), (n * n, len(faces)))
        self.assertEqual(s.boundaryEdges, 4 * (n - 1))
        self.assertEqual(s.nonManifoldEdges, 0)
        # The closed form runs every pass it is given; the vertices it relaxed or guarded are
        # some of the mesh's (counted once per pass for the relaxation).
        self.assertEqual(s.passes, 2)
        self.assertLessEqual(s.relaxedVertices, s.passes * n * n)
        self.assertLessEqual(s.guardedVertices, n * n)
        # The filtered face normals of the last pass: one unit row per face, and no face of the
        # result turned more than 90 degrees from its own.
        fn = f.getFilteredFaceNormals()
        self.assertEqual(fn.shape, faces.shape)
        np.testing.assert_allclose(np.linalg.norm(fn, axis=1), 1.0, atol=1e-9)
        self.assertGreater(float((face_normals(dst, faces) * fn).sum(axis=1).min()), 0.0)
        regions = f.getRegionSize()
        self.assertEqual(regions.shape, (n * n, 1))
        self.assertGreaterEqual(int(regions.min()), 1)

        # An override, and a mesh filtered with no pass at all.
        f.setSigmaDistance(1e-6)
        f.filter(noisy, faces)
        self.assertEqual(f.getUsedParams().sigmaDistance, 1e-6)
        f.setIterations(0)
        dst, _ = f.filter(noisy, faces)
        np.testing.assert_array_equal(dst, noisy)

    def test_default_pipeline(self):
        _, noisy, faces = noisy_plane()
        least_squares = cv.trilateral.TRILATERAL_MESH_SOLVER_LEAST_SQUARES
        # The earlier name of the least-squares pipeline is still there, and it is the default.
        self.assertEqual(cv.trilateral.TRILATERAL_MESH_SOLVER_CERES, least_squares)
        f = cv.trilateral.createTrilateralMeshFilter()
        f.filter(noisy, faces)
        p = f.getUsedParams()
        self.assertEqual(p.solver, least_squares)
        self.assertAlmostEqual(p.sigmaSpace, p.meanEdgeLength, places=12)
        # The noise estimate behind the defaults: the plane's noise, 0.3 (its grid spacing is 1).
        self.assertAlmostEqual(p.distanceNoise, 0.3, delta=0.05)
        self.assertGreater(p.fitMembraneWeight, 0.0)
        s = f.getStatistics()
        self.assertGreaterEqual(s.passes, 1)
        self.assertLessEqual(s.passes, p.iterations)
        self.assertGreater(s.solverIterations, 0)

    def test_read_write(self):
        f = cv.trilateral.createTrilateralMeshFilter(0.5, cv.trilateral.TRILATERAL_MESH_SOLVER_CLOSED_FORM, 3)
        f.setRegionThreshold(0.25)
        fs = cv.FileStorage('.yml', cv.FILE_STORAGE_WRITE | cv.FILE_STORAGE_MEMORY)
        f.write(fs, 'mesh')
        text = fs.releaseAndGetString()
        g = cv.trilateral.createTrilateralMeshFilter()
        fs = cv.FileStorage(text, cv.FILE_STORAGE_READ | cv.FILE_STORAGE_MEMORY)
        g.read(fs.getNode('mesh'))
        self.assertEqual(g.getSigmaSpace(), 0.5)
        self.assertEqual(g.getIterations(), 3)
        self.assertEqual(g.getRegionThreshold(), 0.25)

    def test_bad_arguments(self):
        _, noisy, faces = noisy_plane(8)
        for bad in (len(noisy), -1):
            wrong = faces.copy()
            wrong[3, 1] = bad
            with self.assertRaisesRegex(cv.error, 'faces: row 3 has vertex index %d' % bad):
                cv.trilateral.trilateralMeshFilter(noisy, wrong)
        nan = noisy.copy()
        nan[5, 0] = np.nan
        with self.assertRaisesRegex(cv.error, 'vertices: row 5'):
            cv.trilateral.trilateralMeshFilter(nan, faces)
        with self.assertRaisesRegex(cv.error, 'faces must be CV_32S'):
            cv.trilateral.trilateralMeshFilter(noisy, faces.astype(np.float32))
        with self.assertRaisesRegex(cv.error, 'sigmaSpace'):
            cv.trilateral.trilateralMeshFilter(noisy, faces, sigmaSpace=-1.0)
        f = cv.trilateral.createTrilateralMeshFilter()
        with self.assertRaisesRegex(cv.error, 'solver'):
            f.setSolver(5)
        with self.assertRaisesRegex(cv.error, 'sigmaNormal'):
            f.setSigmaNormal(-1.0)


if __name__ == '__main__':
    NewOpenCVTests.bootstrap()

#!/usr/bin/env python3
# Runs the Python tests of the standalone binding (the package opencv_trilateral, found on
# PYTHONPATH): the module's own Python tests (modules/trilateral/misc/python/test, written for
# cv2.trilateral in OpenCV's build) with cv2.trilateral bound to opencv_trilateral, so that the
# same assertions hold for both bindings, and the tests of this folder (test_binding.py).
# Exits non-zero when a test fails or when no test ran.

import os
import sys
import types
import unittest

here = os.path.dirname(os.path.abspath(__file__))
module_tests = os.path.join(here, '..', '..', 'modules', 'trilateral', 'misc', 'python', 'test')

import cv2
import opencv_trilateral

# The module's tests import NewOpenCVTests from OpenCV's tests_common (OpenCV's test runner);
# they use nothing of it but the unittest.TestCase it derives from.
tests_common = types.ModuleType('tests_common')


class NewOpenCVTests(unittest.TestCase):
    @staticmethod
    def bootstrap():
        unittest.main()


tests_common.NewOpenCVTests = NewOpenCVTests
sys.modules['tests_common'] = tests_common
if hasattr(cv2, 'trilateral'):
    sys.exit('this cv2 (%s) has a trilateral module of its own: run these tests with a cv2 without it'
             % cv2.__file__)
cv2.trilateral = opencv_trilateral

print('opencv_trilateral from %s, cv2 %s from %s' % (os.path.dirname(opencv_trilateral.__file__),
                                                      cv2.__version__, cv2.__file__))
loader = unittest.TestLoader()
suite = unittest.TestSuite()
for folder in (module_tests, here):
    sys.path.insert(0, folder)
    suite.addTests(loader.discover(folder, pattern='test_*.py', top_level_dir=folder))
verbosity = 2 if '-v' in sys.argv[1:] else 1
result = unittest.TextTestRunner(verbosity=verbosity).run(suite)
if result.testsRun == 0:
    sys.exit('no test ran')
sys.exit(0 if result.wasSuccessful() else 1)

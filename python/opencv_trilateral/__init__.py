# This file is part of OpenCV project.
# It is subject to the license terms in the LICENSE file found in the top-level directory
# of this distribution and at http://opencv.org/license.html.

"""The trilateral filter (Choudhury & Tumblin 2003), tone mapping and mesh denoising, for the cv2
of an installed OpenCV (Debian's python3-opencv, or pip's opencv-python) without rebuilding it.

The names, arguments, defaults and errors are those of ``cv2.trilateral`` in an OpenCV build with
the module, so that code written for one runs on the other::

    import cv2 as cv
    import opencv_trilateral as trilateral     # instead of cv.trilateral

    dst = trilateral.trilateralFilter(src, 4.0)
    tm = trilateral.createTonemapTrilateral()  # has cv.Tonemap's methods
    ldr = tm.process(hdr)

Errors are raised as ``cv2.error``. The Algorithm objects have the methods of the cv2 classes they
stand for (``cv2.Algorithm``, ``cv2.Tonemap``: ``process``, ``getGamma``, ``save``, ``write``,
``read``...), and ``write`` and ``read`` take cv2's ``FileStorage`` and ``FileNode``; they are
instances of this package's ``Algorithm`` and ``Tonemap``, not of cv2's.
"""

import cv2 as _cv2

from . import _opencv_trilateral as _native

__all__ = [
    'Algorithm', 'Tonemap', 'trilateralFilter', 'createTrilateralFilter', 'TrilateralFilter', 'TrilateralParams',
    'createTonemapTrilateral', 'TonemapTrilateral',
    'trilateralMeshFilter', 'createTrilateralMeshFilter', 'TrilateralMeshFilter',
    'TrilateralMeshParams', 'TrilateralMeshStatistics',
    'TRILATERAL_TUNING_PAPER', 'TRILATERAL_TUNING_NOISE_AWARE',
    'TONEMAP_BASE_TRILATERAL', 'TONEMAP_BASE_BILATERAL',
    'TRILATERAL_MESH_SOLVER_AUTO', 'TRILATERAL_MESH_SOLVER_CLOSED_FORM', 'TRILATERAL_MESH_SOLVER_LEAST_SQUARES',
    'TRILATERAL_MESH_SOLVER_CERES',
]

TRILATERAL_TUNING_PAPER = _native.TRILATERAL_TUNING_PAPER
TRILATERAL_TUNING_NOISE_AWARE = _native.TRILATERAL_TUNING_NOISE_AWARE
TONEMAP_BASE_TRILATERAL = _native.TONEMAP_BASE_TRILATERAL
TONEMAP_BASE_BILATERAL = _native.TONEMAP_BASE_BILATERAL
TRILATERAL_MESH_SOLVER_AUTO = _native.TRILATERAL_MESH_SOLVER_AUTO
TRILATERAL_MESH_SOLVER_CLOSED_FORM = _native.TRILATERAL_MESH_SOLVER_CLOSED_FORM
TRILATERAL_MESH_SOLVER_LEAST_SQUARES = _native.TRILATERAL_MESH_SOLVER_LEAST_SQUARES
TRILATERAL_MESH_SOLVER_CERES = _native.TRILATERAL_MESH_SOLVER_CERES

TrilateralParams = _native.TrilateralParams
TrilateralMeshParams = _native.TrilateralMeshParams
TrilateralMeshStatistics = _native.TrilateralMeshStatistics

trilateralFilter = _native.trilateralFilter
trilateralMeshFilter = _native.trilateralMeshFilter


# --- cv2.FileStorage <-> the native objects' write()/read() ------------------------------------
# The native objects write to and read from YAML text; these copy that text's entries into a
# cv2.FileStorage and a cv2.FileNode's entries into text, with cv2's own FileStorage API.

def _copy_entries(node, fs):
    """Writes the entries of the map `node` (a cv2.FileNode) into `fs` (a cv2.FileStorage)."""
    for key in node.keys():
        _copy_value(key, node.getNode(key), fs)


def _copy_value(key, value, fs):
    if value.isMap():
        fs.startWriteStruct(key, _cv2.FileNode_MAP)
        _copy_entries(value, fs)
        fs.endWriteStruct()
    elif value.isSeq():
        fs.startWriteStruct(key, _cv2.FileNode_SEQ)
        for i in range(value.size()):
            _copy_value('', value.at(i), fs)
        fs.endWriteStruct()
    elif value.isString():
        fs.write(key, value.string())
    elif value.isInt():
        fs.write(key, int(value.real()))
    elif value.isReal():
        fs.write(key, float(value.real()))
    elif value.isNone():
        pass
    else:
        fs.write(key, value.mat())


def _write(impl, fs, name=''):
    text = impl._writeToText()
    parsed = _cv2.FileStorage(text, _cv2.FILE_STORAGE_READ | _cv2.FILE_STORAGE_MEMORY)
    entries = parsed.getNode('_')
    if name:
        fs.startWriteStruct(name, _cv2.FileNode_MAP)
        _copy_entries(entries, fs)
        fs.endWriteStruct()
    else:
        _copy_entries(entries, fs)


def _read(impl, fn):
    if not isinstance(fn, _cv2.FileNode):
        raise _cv2.error('fn must be a cv2.FileNode')
    fs = _cv2.FileStorage('.yml', _cv2.FILE_STORAGE_WRITE | _cv2.FILE_STORAGE_MEMORY)
    fs.startWriteStruct('_', _cv2.FileNode_MAP)
    if fn.isMap():
        _copy_entries(fn, fs)
    fs.endWriteStruct()
    impl._readFromText(fs.releaseAndGetString())


# --- The Algorithm classes ---------------------------------------------------------------------
# They derive from this package's Algorithm and Tonemap, which have the methods of cv2.Algorithm
# and cv2.Tonemap (cv2's own classes cannot be derived from: cv2 4.6 frees a subclass's
# instances with the wrong deallocator). write() and read() take cv2's FileStorage and FileNode.

Algorithm = _native.Algorithm
Tonemap = _native.Tonemap
Algorithm.write = lambda self, fs, name='': _write(self, fs, name)
Algorithm.write.__doc__ = 'write(fs[, name]) -> None'
Algorithm.read = lambda self, fn: _read(self, fn)
Algorithm.read.__doc__ = 'read(fn) -> None'

TrilateralFilter = _native.TrilateralFilter
TonemapTrilateral = _native.TonemapTrilateral
TrilateralMeshFilter = _native.TrilateralMeshFilter
createTrilateralFilter = _native.createTrilateralFilter
createTonemapTrilateral = _native.createTonemapTrilateral
createTrilateralMeshFilter = _native.createTrilateralMeshFilter

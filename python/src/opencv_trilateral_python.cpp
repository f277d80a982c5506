// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The Python binding of the standalone build (pybind11): the module _opencv_trilateral, which the
// package opencv_trilateral (python/opencv_trilateral/__init__.py) wraps. It follows the
// conventions of OpenCV's generated cv2 binding, so that code written for cv2.trilateral in an
// OpenCV build with the module runs unchanged on opencv_trilateral:
//  - numpy arrays in and out with cv2's rules (an (h, w, c) array with c <= CV_CN_MAX is a
//    c-channel image; no copy unless the layout or dtype needs one; results are numpy arrays that
//    share the cv::Mat's memory; an empty result is None);
//  - cv2's argument order: required inputs, then the optional outputs and optional inputs in the
//    C++ order, results returned (a tuple when there are several);
//  - defaults taken from the C++ API (the getters of a default-created object), not repeated here;
//  - every cv::Exception, and every argument that cannot be converted, raised as cv2.error with
//    cv2's attributes (code, err, func, file, line, msg).
// Adding a function: convert its arguments with the helpers below, release the GIL around the
// call, return with fromMat()/outputs. Adding an Algorithm property: one defProperty() line.

#include <opencv2/core.hpp>
#include <opencv2/photo.hpp>
#include <opencv2/trilateral.hpp>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <climits>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

namespace py = pybind11;
namespace tri = cv::trilateral;

namespace {

// ---- Errors ------------------------------------------------------------------------------------

//! cv2.error, looked up once (the reference is kept for the life of the process).
py::handle cv2Error()
{
    static PyObject* type = py::object(py::module_::import("cv2").attr("error")).release().ptr();
    return type;
}

//! Raises cv2.error for a cv::Exception, with the attributes cv2 sets.
void raiseCv2Error(const cv::Exception& e)
{
    py::object type = py::reinterpret_borrow<py::object>(cv2Error());
    py::object err = type(py::str(e.what()));
    err.attr("file") = py::str(e.file);
    err.attr("func") = py::str(e.func);
    err.attr("line") = py::int_(e.line);
    err.attr("code") = py::int_(e.code);
    err.attr("msg") = py::str(e.msg);
    err.attr("err") = py::str(e.err);
    PyErr_SetObject(type.ptr(), err.ptr());
}

//! A bad argument, reported as cv2 reports one: cv2.error with code StsBadArg.
[[noreturn]] void badArgument(const std::string& func, const std::string& message)
{
    throw cv::Exception(cv::Error::StsBadArg, message, func, "", -1);
}

// ---- Scalars -----------------------------------------------------------------------------------

double toDouble(py::handle o, const char* name, const char* func)
{
    if (PyFloat_Check(o.ptr()) || PyLong_Check(o.ptr()) || PyNumber_Check(o.ptr()))
    {
        const double v = PyFloat_AsDouble(o.ptr());
        if (!(v == -1.0 && PyErr_Occurred()))
            return v;
        PyErr_Clear();
    }
    badArgument(func, std::string("Argument '") + name + "' is required to be a number");
}

int toInt(py::handle o, const char* name, const char* func)
{
    if (!PyFloat_Check(o.ptr()) && PyIndex_Check(o.ptr()))
    {
        const py::object index = py::reinterpret_steal<py::object>(PyNumber_Index(o.ptr()));
        const long v = index ? PyLong_AsLong(index.ptr()) : -1;
        if (!(v == -1 && PyErr_Occurred()) && v >= INT_MIN && v <= INT_MAX)
            return (int)v;
        PyErr_Clear();
    }
    badArgument(func, std::string("Argument '") + name + "' is required to be an integer");
}

//! As cv2: a bool or an integer (None is not accepted here: the arguments have defaults).
bool toBool(py::handle o, const char* name, const char* func)
{
    if (PyBool_Check(o.ptr()) || (!PyFloat_Check(o.ptr()) && PyIndex_Check(o.ptr())))
    {
        const int v = PyObject_IsTrue(o.ptr());
        if (v >= 0)
            return v != 0;
        PyErr_Clear();
    }
    badArgument(func, std::string("Argument '") + name + "' is not convertable to bool");
}

std::string toString(py::handle o, const char* name, const char* func)
{
    if (!PyUnicode_Check(o.ptr()))
        badArgument(func, std::string("Argument '") + name + "' is required to be a string");
    return o.cast<std::string>();
}

// ---- Arrays ------------------------------------------------------------------------------------

const int kMaxDims = 32;   // CV_MAX_DIM, which only OpenCV's C headers define

//! An argument wrapped as a cv::Mat. `keep` holds the numpy array the Mat points into (the
//! caller's, or a converted copy) for as long as the Mat is used.
struct ArrayArg
{
    cv::Mat mat;
    py::object keep;      //!< the array the Mat's data belongs to; null when there is none
    py::object original;  //!< the Python object passed (None when omitted)
};

int depthOf(const py::dtype& dt, bool& castToInt32)
{
    castToInt32 = false;
    const char kind = dt.kind();
    const size_t size = (size_t)dt.itemsize();
    if (kind == 'u' && size == 1) return CV_8U;
    if (kind == 'i' && size == 1) return CV_8S;
    if (kind == 'u' && size == 2) return CV_16U;
    if (kind == 'i' && size == 2) return CV_16S;
    if (kind == 'i' && size == 4) return CV_32S;
    if (kind == 'f' && size == 4) return CV_32F;
    if (kind == 'f' && size == 8) return CV_64F;
    if ((kind == 'i' || kind == 'u') && size == 8)
    {
        castToInt32 = true;   // as cv2 does: 64-bit integers are converted to int32
        return CV_32S;
    }
    return -1;
}

/** Wraps a Python value as a cv::Mat by cv2's rules: None is an empty Mat; an int, a float or a
tuple of numbers a column of doubles; a numpy array is wrapped without a copy when its strides
allow (an (h, w, c) array with c <= CV_CN_MAX as c channels), and copied otherwise. An output
array (@p output) is never copied: its layout must suit cv::Mat and it must be writeable. */
ArrayArg toMat(py::handle o, const char* name, const char* func, bool output = false)
{
    ArrayArg a;
    a.original = py::reinterpret_borrow<py::object>(o);
    if (o.is_none())
        return a;
    if (!output && (PyLong_Check(o.ptr()) || PyFloat_Check(o.ptr())))
    {
        const double v[] = { PyFloat_AsDouble(o.ptr()), 0., 0., 0. };
        a.mat = cv::Mat(4, 1, CV_64F, (void*)v).clone();
        return a;
    }
    if (!output && PyTuple_Check(o.ptr()))
    {
        const py::tuple t = py::reinterpret_borrow<py::tuple>(o);
        a.mat.create((int)t.size(), 1, CV_64F);
        for (size_t i = 0; i < t.size(); i++)
        {
            if (!PyLong_Check(t[i].ptr()) && !PyFloat_Check(t[i].ptr()))
                badArgument(func, std::string(name) + " is not a numerical tuple");
            a.mat.at<double>((int)i) = PyFloat_AsDouble(t[i].ptr());
        }
        return a;
    }
    if (!py::isinstance<py::array>(o))
        badArgument(func, std::string(name) + " is not a numpy array, neither a scalar");

    py::array arr = py::reinterpret_borrow<py::array>(o);
    bool castToInt32;
    int depth = depthOf(arr.dtype(), castToInt32);
    if (depth < 0)
        badArgument(func, std::string(name) + " data type = " + py::str(arr.dtype()).cast<std::string>() +
                              " is not supported");
    int ndims = (int)arr.ndim();
    if (ndims >= kMaxDims)
        badArgument(func, std::string(name) + " dimensionality (=" + std::to_string(ndims) + ") is too high");

    auto layoutNeedsCopy = [](const py::array& x, size_t elemsize, bool multichannel) {
        const int n = (int)x.ndim();
        for (int i = n - 1; i >= 0; i--)
        {
            if (x.shape(i) <= 1)
                continue;   // the stride of a dimension of size 1 does not matter
            if (i == n - 1 ? (size_t)x.strides(i) != elemsize : x.strides(i) < x.strides(i + 1))
                return true;
        }
        return multichannel && n >= 2 && x.shape(1) > 1 && x.strides(1) != (py::ssize_t)(elemsize * x.shape(2));
    };
    const bool multichannel = ndims == 3 && arr.shape(2) <= CV_CN_MAX;
    const size_t elemsize1 = CV_ELEM_SIZE1(depth);
    if (castToInt32 || layoutNeedsCopy(arr, elemsize1, multichannel))
    {
        if (output)
            badArgument(func, std::string("Layout of the output array ") + name + " is incompatible with cv::Mat");
        py::module_ np = py::module_::import("numpy");
        arr = np.attr("ascontiguousarray")(arr, castToInt32 ? py::object(py::str("int32")) : py::object(py::none()));
    }
    if (output && !arr.writeable())
        badArgument(func, std::string("output array ") + name + " is read-only");

    int type = CV_MAKETYPE(depth, 1);
    if (multichannel)
    {
        type = CV_MAKETYPE(depth, (int)arr.shape(2));
        ndims = 2;
    }
    const size_t elemsize = CV_ELEM_SIZE(type);
    int size[kMaxDims + 1] = {};
    size_t step[kMaxDims + 1] = {};
    // Steps of dimensions of size 1 are whatever numpy says: give them the dense value.
    size_t dense = elemsize;
    for (int i = ndims - 1; i >= 0; i--)
    {
        size[i] = (int)arr.shape(i);
        step[i] = size[i] > 1 ? (size_t)arr.strides(i) : dense;
        dense = step[i] * (size_t)size[i];
    }
    if (ndims == 0)
    {
        size[0] = 1;
        step[0] = elemsize;
        ndims = 1;
    }
    a.mat = cv::Mat(ndims, size, type, (void*)arr.data(), step);
    a.keep = arr;
    return a;
}

py::dtype dtypeOf(int depth)
{
    switch (depth)
    {
    case CV_8U: return py::dtype::of<uint8_t>();
    case CV_8S: return py::dtype::of<int8_t>();
    case CV_16U: return py::dtype::of<uint16_t>();
    case CV_16S: return py::dtype::of<int16_t>();
    case CV_32S: return py::dtype::of<int32_t>();
    case CV_32F: return py::dtype::of<float>();
    case CV_64F: return py::dtype::of<double>();
    default: CV_Error(cv::Error::StsNotImplemented, "this depth has no numpy equivalent");
    }
}

/** A cv::Mat as a numpy array that shares its memory (the array holds a reference to the Mat's
data); None for an empty Mat, as in cv2. A 2-D Mat of c > 1 channels is an (h, w, c) array. */
py::object fromMat(const cv::Mat& m)
{
    if (m.empty())
        return py::none();
    std::vector<py::ssize_t> shape, strides;
    for (int i = 0; i < m.dims; i++)
    {
        shape.push_back(m.size[i]);
        strides.push_back((py::ssize_t)m.step[i]);
    }
    if (m.channels() > 1)
    {
        shape.push_back(m.channels());
        strides.push_back((py::ssize_t)m.elemSize1());
    }
    cv::Mat* owner = new cv::Mat(m);
    py::capsule base(owner, [](void* p) { delete static_cast<cv::Mat*>(p); });
    return py::array(dtypeOf(m.depth()), shape, strides, owner->data, base);
}

/** The result for an output argument: the array the caller passed when the function wrote into
it (same data, same layout), else a new array sharing the result's memory. */
py::object result(const ArrayArg& out)
{
    if (out.keep && !out.mat.empty())
    {
        const py::array given = py::reinterpret_borrow<py::array>(out.keep);
        if (given.data() == (const void*)out.mat.data && !out.original.is_none())
        {
            const ArrayArg again = toMat(given, "", "", true);
            if (again.mat.type() == out.mat.type() && again.mat.size == out.mat.size)
                return out.original;
        }
    }
    return fromMat(out.mat);
}

// ---- Algorithm persistence (used by the package's read/write with cv2.FileStorage) -------------

//! The entries that write() stores, as the text of a YAML map under the key "_".
std::string writeToText(const cv::Algorithm& a)
{
    cv::FileStorage fs(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
    fs << "_" << "{";
    a.write(fs);
    fs << "}";
    return fs.releaseAndGetString();
}

//! read() from the map under the key "_" of a YAML/JSON/XML text.
void readFromText(cv::Algorithm& a, const std::string& text)
{
    cv::FileStorage fs(text, cv::FileStorage::READ | cv::FileStorage::MEMORY);
    a.read(fs["_"]);
}

// ---- Algorithm properties ----------------------------------------------------------------------

//! getName() and setName(value) of an Algorithm, with cv2's argument conversion.
template<typename Class, typename PyClass, typename T>
void defProperty(PyClass& c, const char* getName, T (Class::*get)() const, const char* setName, void (Class::*set)(T),
                 const char* arg)
{
    c.def(getName, [get](const Class& self) { return (self.*get)(); }, (std::string(getName) + "() -> retval").c_str());
    const std::string fn = setName;
    const std::string argName = arg;
    c.def(setName, [set, fn, argName](Class& self, py::object v) {
        T value;
        if (std::is_floating_point<T>::value)
            value = (T)toDouble(v, argName.c_str(), fn.c_str());
        else if (std::is_same<T, bool>::value)
            value = (T)toBool(v, argName.c_str(), fn.c_str());
        else
            value = (T)toInt(v, argName.c_str(), fn.c_str());
        py::gil_scoped_release release;
        (self.*set)(value);
    }, py::arg(arg), (fn + "(" + argName + ") -> None").c_str());
}

//! A method that fills one OutputArray: name([, out]) -> out.
template<typename Class, typename PyClass>
void defOutput(PyClass& c, const char* name, void (Class::*method)(cv::OutputArray) const, const char* arg)
{
    const std::string fn = name, argName = arg;
    c.def(name, [method, fn, argName](const Class& self, py::object out) {
        ArrayArg o = toMat(out, argName.c_str(), fn.c_str(), true);
        {
            py::gil_scoped_release release;
            (self.*method)(o.mat);
        }
        return result(o);
    }, py::arg(arg) = py::none(), (fn + "([, " + argName + "]) -> " + argName).c_str());
}

} // namespace

PYBIND11_MODULE(_opencv_trilateral, m)
{
    py::options options;
    options.disable_function_signatures();   // the docstrings give cv2-style signatures
    m.doc() = "The native part of opencv_trilateral (use the package, not this module).";

    py::register_exception_translator([](std::exception_ptr p) {
        try
        {
            if (p)
                std::rethrow_exception(p);
        }
        catch (const cv::Exception& e)
        {
            raiseCv2Error(e);
        }
    });

    // ---- Constants (cv2 exposes enum values as module constants) -------------------------------
    m.attr("TRILATERAL_TUNING_PAPER") = (int)tri::TRILATERAL_TUNING_PAPER;
    m.attr("TRILATERAL_TUNING_NOISE_AWARE") = (int)tri::TRILATERAL_TUNING_NOISE_AWARE;
    m.attr("TONEMAP_BASE_TRILATERAL") = (int)tri::TONEMAP_BASE_TRILATERAL;
    m.attr("TONEMAP_BASE_BILATERAL") = (int)tri::TONEMAP_BASE_BILATERAL;
    m.attr("TRILATERAL_MESH_SOLVER_AUTO") = (int)tri::TRILATERAL_MESH_SOLVER_AUTO;
    m.attr("TRILATERAL_MESH_SOLVER_CLOSED_FORM") = (int)tri::TRILATERAL_MESH_SOLVER_CLOSED_FORM;
    m.attr("TRILATERAL_MESH_SOLVER_LEAST_SQUARES") = (int)tri::TRILATERAL_MESH_SOLVER_LEAST_SQUARES;
    m.attr("TRILATERAL_MESH_SOLVER_CERES") = (int)tri::TRILATERAL_MESH_SOLVER_CERES;

    // ---- Parameter structures (CV_EXPORTS_W_SIMPLE: plain fields) ------------------------------
    py::class_<tri::TrilateralParams>(m, "TrilateralParams", "The full parameter set of the trilateral filter.")
        .def(py::init<>(), "TrilateralParams() -> <TrilateralParams object>")
        .def_readwrite("sigmaSpace", &tri::TrilateralParams::sigmaSpace)
        .def_readwrite("sigmaGradient", &tri::TrilateralParams::sigmaGradient)
        .def_readwrite("regionThreshold", &tri::TrilateralParams::regionThreshold)
        .def_readwrite("sigmaRange", &tri::TrilateralParams::sigmaRange)
        .def_readwrite("windowRadius", &tri::TrilateralParams::windowRadius)
        .def_readwrite("maxRegionLevel", &tri::TrilateralParams::maxRegionLevel)
        .def_readwrite("gradientSpread", &tri::TrilateralParams::gradientSpread)
        .def_readwrite("noiseSigma", &tri::TrilateralParams::noiseSigma);

    py::class_<tri::TrilateralMeshParams>(m, "TrilateralMeshParams", "The parameters of the trilateral mesh filter.")
        .def(py::init<>(), "TrilateralMeshParams() -> <TrilateralMeshParams object>")
        .def_readwrite("sigmaSpace", &tri::TrilateralMeshParams::sigmaSpace)
        .def_readwrite("windowRadius", &tri::TrilateralMeshParams::windowRadius)
        .def_readwrite("sigmaNormal", &tri::TrilateralMeshParams::sigmaNormal)
        .def_readwrite("regionThreshold", &tri::TrilateralMeshParams::regionThreshold)
        .def_readwrite("sigmaNormalRange", &tri::TrilateralMeshParams::sigmaNormalRange)
        .def_readwrite("sigmaDistance", &tri::TrilateralMeshParams::sigmaDistance)
        .def_readwrite("iterations", &tri::TrilateralMeshParams::iterations)
        .def_readwrite("solver", &tri::TrilateralMeshParams::solver)
        .def_readwrite("fitNormalWeight", &tri::TrilateralMeshParams::fitNormalWeight)
        .def_readwrite("fitTangentWeight", &tri::TrilateralMeshParams::fitTangentWeight)
        .def_readwrite("fitMembraneWeight", &tri::TrilateralMeshParams::fitMembraneWeight)
        .def_readwrite("meanEdgeLength", &tri::TrilateralMeshParams::meanEdgeLength)
        .def_readwrite("normalSpread", &tri::TrilateralMeshParams::normalSpread)
        .def_readwrite("normalNoise", &tri::TrilateralMeshParams::normalNoise)
        .def_readwrite("distanceNoise", &tri::TrilateralMeshParams::distanceNoise);

    py::class_<tri::TrilateralMeshStatistics>(m, "TrilateralMeshStatistics", "What TrilateralMeshFilter found in the last mesh.")
        .def(py::init<>(), "TrilateralMeshStatistics() -> <TrilateralMeshStatistics object>")
        .def_readwrite("vertices", &tri::TrilateralMeshStatistics::vertices)
        .def_readwrite("faces", &tri::TrilateralMeshStatistics::faces)
        .def_readwrite("edges", &tri::TrilateralMeshStatistics::edges)
        .def_readwrite("boundaryEdges", &tri::TrilateralMeshStatistics::boundaryEdges)
        .def_readwrite("nonManifoldEdges", &tri::TrilateralMeshStatistics::nonManifoldEdges)
        .def_readwrite("repeatedIndexFaces", &tri::TrilateralMeshStatistics::repeatedIndexFaces)
        .def_readwrite("duplicateFaces", &tri::TrilateralMeshStatistics::duplicateFaces)
        .def_readwrite("zeroAreaFaces", &tri::TrilateralMeshStatistics::zeroAreaFaces)
        .def_readwrite("isolatedVertices", &tri::TrilateralMeshStatistics::isolatedVertices)
        .def_readwrite("relaxedVertices", &tri::TrilateralMeshStatistics::relaxedVertices)
        .def_readwrite("guardedVertices", &tri::TrilateralMeshStatistics::guardedVertices)
        .def_readwrite("passes", &tri::TrilateralMeshStatistics::passes)
        .def_readwrite("solverIterations", &tri::TrilateralMeshStatistics::solverIterations);

    // ---- cv::Algorithm and cv::Tonemap ---------------------------------------------------------
    py::class_<cv::Algorithm, std::shared_ptr<cv::Algorithm>>(m, "Algorithm")
        .def("clear", [](cv::Algorithm& a) { a.clear(); }, "clear() -> None")
        .def("empty", [](const cv::Algorithm& a) { return a.empty(); }, "empty() -> retval")
        .def("getDefaultName", [](const cv::Algorithm& a) { return a.getDefaultName(); }, "getDefaultName() -> retval")
        .def("save", [](const cv::Algorithm& a, py::object filename) {
            const std::string f = toString(filename, "filename", "save");
            py::gil_scoped_release release;
            a.save(f);
        }, py::arg("filename"), "save(filename) -> None")
        .def("_writeToText", &writeToText)
        .def("_readFromText", &readFromText);

    py::class_<cv::Tonemap, cv::Algorithm, std::shared_ptr<cv::Tonemap>> tonemap(m, "Tonemap");
    tonemap.def("process", [](cv::Tonemap& t, py::object src, py::object dst) {
        ArrayArg s = toMat(src, "src", "process"), d = toMat(dst, "dst", "process", true);
        {
            py::gil_scoped_release release;
            t.process(s.mat, d.mat);
        }
        return result(d);
    }, py::arg("src"), py::arg("dst") = py::none(), "process(src[, dst]) -> dst");
    defProperty(tonemap, "getGamma", &cv::Tonemap::getGamma, "setGamma", &cv::Tonemap::setGamma, "gamma");

    // ---- The trilateral filter ------------------------------------------------------------------
    const cv::Ptr<tri::TrilateralFilter> filterDefaults = tri::createTrilateralFilter();
    m.def("trilateralFilter", [](py::object src, py::object sigmaSpace, py::object dst, py::object beta, py::object tuning,
                                 py::object fast, py::object tileSize) {
        const char* fn = "trilateralFilter";
        ArrayArg s = toMat(src, "src", fn), d = toMat(dst, "dst", fn, true);
        const double sigma = toDouble(sigmaSpace, "sigmaSpace", fn), b = toDouble(beta, "beta", fn);
        const int t = toInt(tuning, "tuning", fn), tile = toInt(tileSize, "tileSize", fn);
        const bool f = toBool(fast, "fast", fn);
        {
            py::gil_scoped_release release;
            tri::trilateralFilter(s.mat, d.mat, sigma, b, t, f, tile);
        }
        return result(d);
    }, py::arg("src"), py::arg("sigmaSpace"), py::arg("dst") = py::none(), py::arg("beta") = filterDefaults->getBeta(),
       py::arg("tuning") = filterDefaults->getTuning(), py::arg("fast") = filterDefaults->getFast(),
       py::arg("tileSize") = filterDefaults->getTileSize(),
       "trilateralFilter(src, sigmaSpace[, dst[, beta[, tuning[, fast[, tileSize]]]]]) -> dst\n"
       ".   @brief Applies the trilateral filter of Choudhury and Tumblin (2003) to a 1-D, 2-D or N-D signal.");

    py::class_<tri::TrilateralFilter, cv::Algorithm, std::shared_ptr<tri::TrilateralFilter>> filter(
        m, "TrilateralFilter", "The trilateral filter as an Algorithm.");
    filter.def("filter", [](tri::TrilateralFilter& f, py::object src, py::object dst) {
        ArrayArg s = toMat(src, "src", "filter"), d = toMat(dst, "dst", "filter", true);
        {
            py::gil_scoped_release release;
            f.filter(s.mat, d.mat);
        }
        return result(d);
    }, py::arg("src"), py::arg("dst") = py::none(), "filter(src[, dst]) -> dst");
    using TF = tri::TrilateralFilter;
    defProperty(filter, "getSigmaSpace", &TF::getSigmaSpace, "setSigmaSpace", &TF::setSigmaSpace, "sigmaSpace");
    defProperty(filter, "getBeta", &TF::getBeta, "setBeta", &TF::setBeta, "beta");
    defProperty(filter, "getTuning", &TF::getTuning, "setTuning", &TF::setTuning, "tuning");
    defProperty(filter, "getSigmaGradient", &TF::getSigmaGradient, "setSigmaGradient", &TF::setSigmaGradient, "sigmaGradient");
    defProperty(filter, "getRegionThreshold", &TF::getRegionThreshold, "setRegionThreshold", &TF::setRegionThreshold, "regionThreshold");
    defProperty(filter, "getSigmaRange", &TF::getSigmaRange, "setSigmaRange", &TF::setSigmaRange, "sigmaRange");
    defProperty(filter, "getMaxRegionLevel", &TF::getMaxRegionLevel, "setMaxRegionLevel", &TF::setMaxRegionLevel, "maxRegionLevel");
    defProperty(filter, "getFast", &TF::getFast, "setFast", &TF::setFast, "fast");
    defProperty(filter, "getTileSize", &TF::getTileSize, "setTileSize", &TF::setTileSize, "tileSize");
    filter.def("getUsedParams", &TF::getUsedParams, "getUsedParams() -> retval");
    defOutput(filter, "getSmoothedGradient", &TF::getSmoothedGradient, "gradient");
    defOutput(filter, "getRegionRadius", &TF::getRegionRadius, "radius");

    m.def("createTrilateralFilter", [](py::object sigmaSpace, py::object beta, py::object tuning) {
        const char* fn = "createTrilateralFilter";
        return std::shared_ptr<TF>(tri::createTrilateralFilter(toDouble(sigmaSpace, "sigmaSpace", fn),
                                                               toDouble(beta, "beta", fn), toInt(tuning, "tuning", fn)));
    }, py::arg("sigmaSpace") = filterDefaults->getSigmaSpace(), py::arg("beta") = filterDefaults->getBeta(),
       py::arg("tuning") = filterDefaults->getTuning(),
       "createTrilateralFilter([, sigmaSpace[, beta[, tuning]]]) -> retval\n.   @brief Creates a TrilateralFilter.");

    // ---- Tone mapping ---------------------------------------------------------------------------
    const cv::Ptr<tri::TonemapTrilateral> tonemapDefaults = tri::createTonemapTrilateral();
    using TT = tri::TonemapTrilateral;
    py::class_<TT, cv::Tonemap, std::shared_ptr<TT>> tonemapTri(m, "TonemapTrilateral",
        "Base/detail contrast reduction with the trilateral filter, in OpenCV's cv::Tonemap slot.");
    defProperty(tonemapTri, "getContrast", &TT::getContrast, "setContrast", &TT::setContrast, "contrast");
    defProperty(tonemapTri, "getSaturation", &TT::getSaturation, "setSaturation", &TT::setSaturation, "saturation");
    defProperty(tonemapTri, "getSigmaSpace", &TT::getSigmaSpace, "setSigmaSpace", &TT::setSigmaSpace, "sigmaSpace");
    defProperty(tonemapTri, "getBeta", &TT::getBeta, "setBeta", &TT::setBeta, "beta");
    defProperty(tonemapTri, "getSigmaRange", &TT::getSigmaRange, "setSigmaRange", &TT::setSigmaRange, "sigmaRange");
    defProperty(tonemapTri, "getBaseFilter", &TT::getBaseFilter, "setBaseFilter", &TT::setBaseFilter, "baseFilter");
    defProperty(tonemapTri, "getReductionFactor", &TT::getReductionFactor, "setReductionFactor", &TT::setReductionFactor,
                "reductionFactor");
    defOutput(tonemapTri, "getBaseLayer", &TT::getBaseLayer, "base");
    tonemapTri.def("getUsedSigmaSpace", &TT::getUsedSigmaSpace, "getUsedSigmaSpace() -> retval");
    tonemapTri.def("getUsedReductionFactor", &TT::getUsedReductionFactor, "getUsedReductionFactor() -> retval");
    tonemapTri.def("getStageTimes", [](const TT& t) {
        std::vector<cv::String> names;
        std::vector<double> ms;
        t.getStageTimes(names, ms);
        return py::make_tuple(py::cast(std::vector<std::string>(names.begin(), names.end())), py::cast(ms));
    }, "getStageTimes() -> names, milliseconds");

    m.def("createTonemapTrilateral", [](py::object gamma, py::object contrast, py::object saturation,
                                        py::object sigmaSpace, py::object beta) {
        const char* fn = "createTonemapTrilateral";
        return std::shared_ptr<TT>(tri::createTonemapTrilateral(
            (float)toDouble(gamma, "gamma", fn), (float)toDouble(contrast, "contrast", fn),
            (float)toDouble(saturation, "saturation", fn), (float)toDouble(sigmaSpace, "sigmaSpace", fn),
            (float)toDouble(beta, "beta", fn)));
    }, py::arg("gamma") = tonemapDefaults->getGamma(), py::arg("contrast") = tonemapDefaults->getContrast(),
       py::arg("saturation") = tonemapDefaults->getSaturation(), py::arg("sigmaSpace") = tonemapDefaults->getSigmaSpace(),
       py::arg("beta") = tonemapDefaults->getBeta(),
       "createTonemapTrilateral([, gamma[, contrast[, saturation[, sigmaSpace[, beta]]]]]) -> retval\n"
       ".   @brief Creates a TonemapTrilateral.");

    // ---- Meshes ---------------------------------------------------------------------------------
    const cv::Ptr<tri::TrilateralMeshFilter> meshDefaults = tri::createTrilateralMeshFilter();
    m.def("trilateralMeshFilter", [](py::object vertices, py::object faces, py::object dst, py::object sigmaSpace,
                                     py::object solver, py::object normals, py::object dstNormals) {
        const char* fn = "trilateralMeshFilter";
        ArrayArg v = toMat(vertices, "vertices", fn), f = toMat(faces, "faces", fn), n = toMat(normals, "normals", fn);
        ArrayArg d = toMat(dst, "dst", fn, true), dn = toMat(dstNormals, "dstNormals", fn, true);
        const double sigma = toDouble(sigmaSpace, "sigmaSpace", fn);
        const int s = toInt(solver, "solver", fn);
        {
            py::gil_scoped_release release;
            tri::trilateralMeshFilter(v.mat, f.mat, d.mat, sigma, s, n.mat, dn.mat);
        }
        return py::make_tuple(result(d), result(dn));
    }, py::arg("vertices"), py::arg("faces"), py::arg("dst") = py::none(),
       py::arg("sigmaSpace") = meshDefaults->getSigmaSpace(), py::arg("solver") = meshDefaults->getSolver(),
       py::arg("normals") = py::none(), py::arg("dstNormals") = py::none(),
       "trilateralMeshFilter(vertices, faces[, dst[, sigmaSpace[, solver[, normals[, dstNormals]]]]]) -> dst, dstNormals\n"
       ".   @brief Denoises a triangle mesh with the trilateral filter (Choudhury and Tumblin 2003, Sec. 4.2).");

    using TM = tri::TrilateralMeshFilter;
    py::class_<TM, cv::Algorithm, std::shared_ptr<TM>> mesh(m, "TrilateralMeshFilter",
                                                           "The trilateral mesh filter as an Algorithm.");
    mesh.def("filter", [](TM& self, py::object vertices, py::object faces, py::object dst, py::object normals,
                          py::object dstNormals) {
        const char* fn = "filter";
        ArrayArg v = toMat(vertices, "vertices", fn), f = toMat(faces, "faces", fn), n = toMat(normals, "normals", fn);
        ArrayArg d = toMat(dst, "dst", fn, true), dn = toMat(dstNormals, "dstNormals", fn, true);
        {
            py::gil_scoped_release release;
            self.filter(v.mat, f.mat, d.mat, n.mat, dn.mat);
        }
        return py::make_tuple(result(d), result(dn));
    }, py::arg("vertices"), py::arg("faces"), py::arg("dst") = py::none(), py::arg("normals") = py::none(),
       py::arg("dstNormals") = py::none(), "filter(vertices, faces[, dst[, normals[, dstNormals]]]) -> dst, dstNormals");
    defProperty(mesh, "getSigmaSpace", &TM::getSigmaSpace, "setSigmaSpace", &TM::setSigmaSpace, "sigmaSpace");
    defProperty(mesh, "getBeta", &TM::getBeta, "setBeta", &TM::setBeta, "beta");
    defProperty(mesh, "getTuning", &TM::getTuning, "setTuning", &TM::setTuning, "tuning");
    defProperty(mesh, "getIterations", &TM::getIterations, "setIterations", &TM::setIterations, "iterations");
    defProperty(mesh, "getSolver", &TM::getSolver, "setSolver", &TM::setSolver, "solver");
    defProperty(mesh, "getSigmaNormal", &TM::getSigmaNormal, "setSigmaNormal", &TM::setSigmaNormal, "sigmaNormal");
    defProperty(mesh, "getRegionThreshold", &TM::getRegionThreshold, "setRegionThreshold", &TM::setRegionThreshold, "regionThreshold");
    defProperty(mesh, "getSigmaNormalRange", &TM::getSigmaNormalRange, "setSigmaNormalRange", &TM::setSigmaNormalRange, "sigmaNormalRange");
    defProperty(mesh, "getSigmaDistance", &TM::getSigmaDistance, "setSigmaDistance", &TM::setSigmaDistance, "sigmaDistance");
    defProperty(mesh, "getFitNormalWeight", &TM::getFitNormalWeight, "setFitNormalWeight", &TM::setFitNormalWeight, "weight");
    defProperty(mesh, "getFitTangentWeight", &TM::getFitTangentWeight, "setFitTangentWeight", &TM::setFitTangentWeight, "weight");
    defProperty(mesh, "getFitMembraneWeight", &TM::getFitMembraneWeight, "setFitMembraneWeight", &TM::setFitMembraneWeight, "weight");
    mesh.def("getUsedParams", &TM::getUsedParams, "getUsedParams() -> retval");
    mesh.def("getStatistics", &TM::getStatistics, "getStatistics() -> retval");
    defOutput(mesh, "getRegionSize", &TM::getRegionSize, "regionSize");
    defOutput(mesh, "getFilteredFaceNormals", &TM::getFilteredFaceNormals, "faceNormals");

    m.def("createTrilateralMeshFilter", [](py::object sigmaSpace, py::object solver, py::object iterations) {
        const char* fn = "createTrilateralMeshFilter";
        return std::shared_ptr<TM>(tri::createTrilateralMeshFilter(toDouble(sigmaSpace, "sigmaSpace", fn),
                                                                   toInt(solver, "solver", fn),
                                                                   toInt(iterations, "iterations", fn)));
    }, py::arg("sigmaSpace") = meshDefaults->getSigmaSpace(), py::arg("solver") = meshDefaults->getSolver(),
       py::arg("iterations") = meshDefaults->getIterations(),
       "createTrilateralMeshFilter([, sigmaSpace[, solver[, iterations]]]) -> retval\n"
       ".   @brief Creates a TrilateralMeshFilter.");
}

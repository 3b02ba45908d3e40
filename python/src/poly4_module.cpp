// poly4._poly4: the C++ solvers for Python. numpy arrays become cv::Mat headers the way cv2 maps
// them ((N, 3) -> N x 3 one channel, (N, 1, 3) -> N x 1 three channels, ...), C++ errors become
// cv2.error, and the GIL is released while C++ works. Flag routing, output dtypes and the
// cv2-compatible signatures are in the pure-Python layer (poly4/__init__.py).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <opencv2/poly4.hpp>

#include <cstring>
#include <string>
#include <vector>

namespace py = pybind11;

namespace {

py::object& cv2Error()
{
    static py::object error;  // set at import, lives as long as the module
    return error;
}

// raises cv2.error with the attributes cv2 gives its own (code, err, func, file, line, msg)
[[noreturn]] void raiseCv2Error(int code, const std::string& err, const std::string& func, const std::string& file,
                                int line, const std::string& what)
{
    py::object e = cv2Error()(what);
    e.attr("code") = code;
    e.attr("err") = err;
    e.attr("func") = func;
    e.attr("file") = file;
    e.attr("line") = line;
    e.attr("msg") = what;
    PyErr_SetObject(cv2Error().ptr(), e.ptr());
    throw py::error_already_set();
}

[[noreturn]] void badArgument(const std::string& func, const std::string& what)
{
    const std::string msg = "OpenCV(poly4) error: (-5:Bad argument) " + func + ": " + what;
    raiseCv2Error(cv::Error::StsBadArg, func + ": " + what, func, __FILE__, __LINE__, msg);
}

int depthOf(const py::dtype& dt)
{
    // numpy's type numbers (NPY_DOUBLE, ...): no dtype objects made per call. The sizes of NPY_INT and
    // NPY_LONG are those of C's int and long, known here without reading numpy's dtype struct.
    switch (dt.num())
    {
    case 12: return CV_64F;  // NPY_DOUBLE
    case 11: return CV_32F;  // NPY_FLOAT
    case 5: return sizeof(int) == 4 ? CV_32S : -1;  // NPY_INT
    case 7: return sizeof(long) == 4 ? CV_32S : -1;  // NPY_LONG (4 bytes on some platforms)
    case 3: return CV_16S;   // NPY_SHORT
    case 4: return CV_16U;   // NPY_USHORT
    case 1: return CV_8S;    // NPY_BYTE
    case 2: return CV_8U;    // NPY_UBYTE
    case 23: return CV_16F;  // NPY_HALF (a camera matrix or distortion; points are refused as cv2 refuses them)
    default: return -1;
    }
}

// obj as a C-contiguous numpy array: the array itself when it is one (the common case: no conversion
// call into numpy), else np.asarray's; cv2.error naming the argument when numpy cannot make one
py::object contiguousArray(const py::handle& obj, const char* func, const char* name)
{
    if (py::isinstance<py::array>(obj) && (py::reinterpret_borrow<py::array>(obj).flags() & py::array::c_style))
        return py::reinterpret_borrow<py::object>(obj);
    if (py::isinstance<py::str>(obj) || py::isinstance<py::bytes>(obj))
        badArgument(func, std::string(name) + " must be a numpy array or a sequence of numbers, not a string");
    py::object contiguous;
    try
    {
        contiguous = py::array::ensure(obj, py::array::c_style);
    }
    catch (const py::error_already_set&)
    {
    }
    if (!contiguous)
        badArgument(func, std::string(name) + " is not a numpy array, neither a sequence of numbers");
    return contiguous;
}

// another byte order than the machine's (e.g. '>f8' here): converted, never read as native
py::array inNativeByteOrder(py::array a)
{
    const char order = a.dtype().byteorder();
    const uint16_t probe = 1;
    const bool littleEndian = *reinterpret_cast<const unsigned char*>(&probe) == 1;
    if ((order == '>' && littleEndian) || (order == '<' && !littleEndian))
        return py::reinterpret_steal<py::array>(a.attr("astype")(a.dtype().attr("newbyteorder")("=")).release());
    return a;
}

// the cv::Mat header of a C-contiguous array of 1 to 3 dimensions (the last one channels), cv2's way
cv::Mat headerOf(const py::array& a, int depth, const char* func, const char* name)
{
    const int nd = static_cast<int>(a.ndim());
    void* data = const_cast<void*>(a.data());
    if (a.size() == 0)
        return cv::Mat();
    switch (nd)
    {
    case 0: return cv::Mat(1, 1, CV_MAKETYPE(depth, 1), data);
    case 1: return cv::Mat(static_cast<int>(a.shape(0)), 1, CV_MAKETYPE(depth, 1), data);
    case 2: return cv::Mat(static_cast<int>(a.shape(0)), static_cast<int>(a.shape(1)), CV_MAKETYPE(depth, 1), data);
    case 3:
        if (a.shape(2) <= CV_CN_MAX)
            return cv::Mat(static_cast<int>(a.shape(0)), static_cast<int>(a.shape(1)),
                           CV_MAKETYPE(depth, static_cast<int>(a.shape(2))), data);
        badArgument(func, std::string(name) + " has " + std::to_string(a.shape(2)) + " channels in its last dimension (" +
                              std::to_string(CV_CN_MAX) + " at most)");
    default: badArgument(func, std::string(name) + " must have 1 to 3 dimensions (got " + std::to_string(nd) + ")");
    }
}

// A numpy array (or anything np.asarray accepts) as a cv::Mat header, cv2's way. `keep` holds
// the contiguous array the header points into. (Handles are py::object, not py::array: a default
// py::array is a new empty numpy array, a cost per argument.)
cv::Mat toMat(const py::handle& obj, const char* func, const char* name, bool optional, py::object& keep)
{
    if (obj.is_none())
    {
        if (optional)
            return cv::Mat();
        badArgument(func, std::string(name) + " is None");
    }
    py::array a = inNativeByteOrder(py::reinterpret_borrow<py::array>(contiguousArray(obj, func, name)));
    for (py::ssize_t k = 0; k < a.ndim(); k++)
        if (a.shape(k) > INT_MAX)
            badArgument(func, std::string(name) + " has a dimension of " + std::to_string(a.shape(k)) +
                                  " elements, more than an OpenCV matrix can hold (2^31 - 1)");
    int depth = depthOf(a.dtype());
    // 64-bit integers as cv2 takes them (OpenCV 4 has no 64-bit integer depth): cast to int32; only
    // dtypes depthOf refuses are looked at again
    if (depth < 0 && (a.dtype().kind() == 'i' || a.dtype().kind() == 'u') && a.itemsize() == 8)
    {
        a = py::reinterpret_steal<py::array>(a.attr("astype")("int32").release());
        depth = CV_32S;
    }
    if (depth < 0)
        badArgument(func, std::string(name) + " has unsupported dtype " + std::string(py::str(a.dtype())) +
                              " (expected float32 or float64)");
    keep = a;
    return headerOf(a, depth, func, name);
}

// A new C-contiguous numpy array of `shape` and numpy type number `typeNum`, its strides spelled out
// from `itemSize` (the C++ element's size). pybind11's py::array(dtype, shape) derives them from the
// dtype's itemsize, read through numpy's struct layout: pybind11 before 2.12 reads NumPy 1's layout,
// and under NumPy 2 got 0, so every element aliased the first. Nothing here reads a numpy struct.
py::array newArray(int typeNum, const std::vector<py::ssize_t>& shape, size_t itemSize)
{
    CV_Assert(!shape.empty() && shape.size() <= 3);
    Py_intptr_t dims[3], strides[3];
    const int nd = static_cast<int>(shape.size());
    Py_intptr_t step = static_cast<Py_intptr_t>(itemSize);
    for (int k = nd - 1; k >= 0; k--)
    {
        dims[k] = shape[k];
        strides[k] = step;
        step *= std::max<Py_intptr_t>(shape[k], 1);
    }
    auto& api = py::detail::npy_api::get();
    PyObject* a = api.PyArray_NewFromDescr_(api.PyArray_Type_, api.PyArray_DescrFromType_(typeNum), nd, dims, strides,
                                            nullptr, 0, nullptr);
    if (!a)
        throw py::error_already_set();
    return py::reinterpret_steal<py::array>(a);
}

// numpy's type number for a cv::Mat depth the module returns (NPY_DOUBLE, NPY_FLOAT, NPY_INT32, NPY_UBYTE)
int numpyTypeOf(int depth)
{
    auto& api = py::detail::npy_api::get();
    switch (depth)
    {
    case CV_64F: return api.NPY_DOUBLE_;
    case CV_32F: return api.NPY_FLOAT_;
    case CV_32S: return api.NPY_INT32_;
    case CV_8U: return api.NPY_UBYTE_;
    default: CV_Error(cv::Error::StsInternal, "poly4: no numpy type for this output depth");
    }
}

// a copy of m as a numpy array: (rows, cols), or (rows, cols, channels) for several channels
py::array matToArray(const cv::Mat& m)
{
    const cv::Mat c = m.isContinuous() ? m : m.clone();
    std::vector<py::ssize_t> shape = {c.rows, c.cols};
    if (c.channels() > 1)
        shape.push_back(c.channels());
    py::array out = newArray(numpyTypeOf(c.depth()), shape, c.elemSize1());
    if (c.total() > 0)
        std::memcpy(out.mutable_data(), c.data, c.total() * c.elemSize());
    return out;
}

// a new numpy array of doubles or bools of the given shape (the batch functions' outputs)
py::array newDoubles(py::ssize_t rows, py::ssize_t cols)
{
    return newArray(py::detail::npy_api::get().NPY_DOUBLE_, {rows, cols}, sizeof(double));
}
py::array newBools(py::ssize_t rows, py::ssize_t cols)
{
    return newArray(py::detail::npy_api::get().NPY_BOOL_, {rows, cols}, 1);
}

// a CV_8U matrix of 0 and 1 as a numpy bool array of its shape
py::array boolsOf(const cv::Mat& ok)
{
    py::array valid = newBools(ok.rows, ok.cols);
    if (ok.total() > 0)
        std::memcpy(valid.mutable_data(), ok.clone().data, ok.total());
    return valid;
}

// A new (3, 1) float64 array from numpy's C API, as pybind11's array constructor makes it but without
// its shape and stride vectors (two heap allocations each): solvePnP returns two per call.
py::array_t<double> newColumn3()
{
    auto& api = py::detail::npy_api::get();
    Py_intptr_t shape[2] = {3, 1}, strides[2] = {sizeof(double), sizeof(double)};
    PyObject* a = api.PyArray_NewFromDescr_(api.PyArray_Type_, api.PyArray_DescrFromType_(api.NPY_DOUBLE_), 2, shape,
                                            strides, nullptr, 0, nullptr);
    if (!a)
        throw py::error_already_set();
    return py::reinterpret_steal<py::array_t<double>>(a);
}

// the arrays of one pose problem, held for as long as the C++ call runs
struct PnPArgs
{
    py::object keep[6];
    cv::Mat obj, img, K, dist, rvec, tvec;
    PnPArgs(const char* func, py::handle o, py::handle i, py::handle k, py::handle d, py::handle r, py::handle t,
            bool needPose)
    {
        obj = toMat(o, func, "objectPoints", false, keep[0]);
        img = toMat(i, func, "imagePoints", false, keep[1]);
        K = toMat(k, func, "cameraMatrix", false, keep[2]);
        dist = toMat(d, func, "distCoeffs", true, keep[3]);
        rvec = toMat(r, func, "rvec", !needPose, keep[4]);
        tvec = toMat(t, func, "tvec", !needPose, keep[5]);
    }
};

template <typename F>
auto withoutGil(F f) -> decltype(f())
{
    py::gil_scoped_release release;
    return f();
}

// Every constant of the package, declared once: the extension exports them as attributes and as
// the dict CONSTANTS, from which poly4/__init__.py takes its names and __all__ (and the test of the
// stubs checks poly4/__init__.pyi against it).
const struct
{
    const char* name;
    int value;
} kConstants[] = {
    {"SOLVEPNP_POLY4", cv::poly4::SOLVEPNP_POLY4},
    {"SOLVEPNP_GAO_TANG", cv::poly4::SOLVEPNP_GAO_TANG},
    {"SOLVEPNP_P3P_E3Q3", cv::poly4::SOLVEPNP_P3P_E3Q3},
    {"REFINE_LOSS_TRIVIAL", cv::poly4::REFINE_LOSS_TRIVIAL},
    {"REFINE_LOSS_HUBER", cv::poly4::REFINE_LOSS_HUBER},
    {"REFINE_LOSS_CAUCHY", cv::poly4::REFINE_LOSS_CAUCHY},
    {"TAG_DETECTOR_APRILTAG", cv::poly4::TAG_DETECTOR_APRILTAG},
    {"TAG_DETECTOR_ARUCO", cv::poly4::TAG_DETECTOR_ARUCO},
    {"P4P_BATCH_AUTO", cv::poly4::P4P_BATCH_AUTO},
    {"P4P_BATCH_SCALAR", cv::poly4::P4P_BATCH_SCALAR},
    {"P4P_BATCH_SIMD128", cv::poly4::P4P_BATCH_SIMD128},
    {"P4P_BATCH_AVX2", cv::poly4::P4P_BATCH_AVX2},
    {"P4P_BATCH_AVX512", cv::poly4::P4P_BATCH_AVX512},
    {"P4P_BATCH_AVX512_256", cv::poly4::P4P_BATCH_AVX512_256},
};

void registerConstants(py::module_& m)
{
    py::dict constants;
    for (const auto& c : kConstants)
    {
        m.attr(c.name) = c.value;
        constants[c.name] = c.value;
    }
    m.attr("CONSTANTS") = constants;
}

// cv::Exception -> cv2.error, with the C++ message, as cv2 reports its own errors
void registerErrors()
{
    cv2Error() = py::module_::import("cv2").attr("error");
    py::register_exception_translator([](std::exception_ptr p) {
        try
        {
            if (p)
                std::rethrow_exception(p);
        }
        catch (const cv::Exception& e)
        {
            raiseCv2Error(e.code, e.err, e.func, e.file, e.line, e.what());
        }
    });
}

// solvePnP and solvePnPGeneric with the module's flags (poly4/__init__.py routes the others to cv2)
void registerPnP(py::module_& m)
{
    m.def(
        "solvePnP",
        [](py::handle o, py::handle i, py::handle k, py::handle d, py::handle r, py::handle t, bool guess, int flags) -> py::tuple {
            PnPArgs a("poly4.solvePnP", o, i, k, d, r, t, guess);
            // the results are written straight into the (3, 1) float64 arrays returned
            py::array_t<double> rout = newColumn3(), tout = newColumn3();
            cv::Mat R(3, 1, CV_64F, rout.mutable_data()), T(3, 1, CV_64F, tout.mutable_data());
            if (guess)
            {
                a.rvec.reshape(1, 3).convertTo(R, CV_64F);
                a.tvec.reshape(1, 3).convertTo(T, CV_64F);
            }
            const bool ok = withoutGil([&] {
                return cv::poly4::solvePnP(a.obj, a.img, a.K, a.dist, R, T, guess, flags);
            });
            if (!ok)
                return py::make_tuple(false, py::none(), py::none());
            return py::make_tuple(true, rout, tout);
        },
        py::arg("objectPoints"), py::arg("imagePoints"), py::arg("cameraMatrix"), py::arg("distCoeffs"),
        py::arg("rvec"), py::arg("tvec"), py::arg("useExtrinsicGuess"), py::arg("flags"));

    m.def(
        "solvePnPGeneric",
        [](py::handle o, py::handle i, py::handle k, py::handle d, py::handle r, py::handle t, bool guess, int flags) {
            PnPArgs a("poly4.solvePnPGeneric", o, i, k, d, r, t, guess);
            std::vector<cv::Mat> rvecs, tvecs;
            cv::Mat err;
            const int n = withoutGil([&] {
                return cv::poly4::solvePnPGeneric(a.obj, a.img, a.K, a.dist, rvecs, tvecs, guess,
                                                  flags, a.rvec, a.tvec, err);
            });
            py::list rs, ts;
            for (int s = 0; s < n; s++)
            {
                rs.append(matToArray(rvecs[s].reshape(1, 3)));
                ts.append(matToArray(tvecs[s].reshape(1, 3)));
            }
            return py::make_tuple(n, py::tuple(rs), py::tuple(ts), matToArray(err.reshape(1, n)));
        },
        py::arg("objectPoints"), py::arg("imagePoints"), py::arg("cameraMatrix"), py::arg("distCoeffs"),
        py::arg("rvec"), py::arg("tvec"), py::arg("useExtrinsicGuess"), py::arg("flags"));
}

// E3Q3: the three-quadric solver and its P3P (cv2.solveP3P's routing of other flags is in poly4/__init__.py)
void registerE3Q3(py::module_& m)
{
    m.def("solve3Q3", [](py::handle c) {
        py::object keep;
        const cv::Mat C = toMat(c, "poly4.solve3Q3", "coefficients", false, keep);
        cv::Mat solutions;
        const int k = withoutGil([&] { return cv::poly4::solve3Q3(C, solutions); });
        py::array out = newDoubles(k, 3);
        if (k > 0)
            std::memcpy(out.mutable_data(), solutions.ptr<double>(), sizeof(double) * 3 * k);
        return out;
    });
    m.def("solve3Q3Batch", [](py::handle c) -> py::tuple {
        py::object keep;
        const cv::Mat C = toMat(c, "poly4.solve3Q3Batch", "coefficients", false, keep);
        cv::Mat solutions, counts;
        const int total = withoutGil([&] { return cv::poly4::solve3Q3Batch(C, solutions, counts); });
        return py::make_tuple(total, matToArray(solutions), matToArray(counts));
    });
    m.def("solveP3PBatch", [](py::handle o, py::handle r) -> py::tuple {
        py::object keep[2];
        const cv::Mat X = toMat(o, "poly4.solveP3PBatch", "objectTriples", false, keep[0]);
        const cv::Mat L = toMat(r, "poly4.solveP3PBatch", "rayTriples", false, keep[1]);
        cv::Mat poses, counts;
        const int total = withoutGil([&] { return cv::poly4::solveP3PBatch(X, L, poses, counts); });
        return py::make_tuple(total, matToArray(poses), matToArray(counts));
    });
    m.def("solveP4PfBatch", [](py::handle o, py::handle i) -> py::tuple {
        py::object keep[2];
        const cv::Mat X = toMat(o, "poly4.solveP4PfBatch", "objectQuads", false, keep[0]);
        const cv::Mat u = toMat(i, "poly4.solveP4PfBatch", "imageQuads", false, keep[1]);
        cv::Mat poses, counts;
        const int total = withoutGil([&] { return cv::poly4::solveP4PfBatch(X, u, poses, counts); });
        return py::make_tuple(total, matToArray(poses), matToArray(counts));
    });
    m.def("e3q3Case", [](py::handle c) {
        py::object keep;
        const cv::Mat C = toMat(c, "poly4.e3q3Case", "coefficients", false, keep);
        return cv::poly4::e3q3Case(C);
    });
    m.def(
        "solveP3P",
        [](py::handle o, py::handle i, py::handle k, py::handle d, int flags) -> py::tuple {
            PnPArgs a("poly4.solveP3P", o, i, k, d, py::none(), py::none(), false);
            std::vector<cv::Mat> rvecs, tvecs;
            const int n = withoutGil([&] { return cv::poly4::solveP3P(a.obj, a.img, a.K, a.dist, rvecs, tvecs, flags); });
            py::list rs, ts;
            for (int s = 0; s < n; s++)
            {
                rs.append(matToArray(rvecs[s].reshape(1, 3)));
                ts.append(matToArray(tvecs[s].reshape(1, 3)));
            }
            return py::make_tuple(n, py::tuple(rs), py::tuple(ts));
        },
        py::arg("objectPoints"), py::arg("imagePoints"), py::arg("cameraMatrix"), py::arg("distCoeffs"), py::arg("flags"));
}

// P4Pf (a pose with an unknown focal length) and hand-eye calibration with known translation, on E3Q3
cv::Point2d toPoint2d(py::handle obj, const char* func, const char* name)
{
    py::object keep;
    const cv::Mat m = toMat(obj, func, name, false, keep);
    if (m.total() * m.channels() != 2)
        badArgument(func, std::string(name) + " must hold 2 numbers (x, y), pixels");
    cv::Mat v;
    m.reshape(1, 1).convertTo(v, CV_64F);
    return cv::Point2d(v.at<double>(0), v.at<double>(1));
}

// a list (or an array whose first axis runs over the entries) of arrays
std::vector<cv::Mat> toMats(py::handle obj, const char* func, const char* name, std::vector<py::object>& keep)
{
    if (obj.is_none() || py::isinstance<py::str>(obj) || !py::isinstance<py::sequence>(obj) &&
                                                              !py::isinstance<py::array>(obj))
        badArgument(func, std::string(name) + " must be a list of arrays, one per motion");
    std::vector<cv::Mat> out;
    for (py::handle item : obj)
    {
        keep.emplace_back();
        out.push_back(toMat(item, func, name, false, keep.back()));
    }
    return out;
}

py::tuple arrays(const std::vector<cv::Mat>& mats, int rows)
{
    py::list out;
    for (const cv::Mat& m : mats)
        out.append(matToArray(m.reshape(1, rows)));
    return py::tuple(out);
}

void registerFocalAndHandEye(py::module_& m)
{
    m.def("solveP4Pf", [](py::handle o, py::handle i, py::handle pp) -> py::tuple {
        const char* func = "poly4.solveP4Pf";
        py::object keep[2];
        const cv::Mat X = toMat(o, func, "objectPoints", false, keep[0]);
        const cv::Mat x = toMat(i, func, "imagePoints", false, keep[1]);
        const cv::Point2d c = toPoint2d(pp, func, "principalPoint");
        std::vector<cv::Mat> rvecs, tvecs;
        cv::Mat focals;
        const int n = withoutGil([&] { return cv::poly4::solveP4Pf(X, x, rvecs, tvecs, focals, c); });
        return py::make_tuple(n, arrays(rvecs, 3), arrays(tvecs, 3), n > 0 ? matToArray(focals.reshape(1, n)) : newDoubles(0, 1));
    });
    m.def("solvePnPf", [](py::handle o, py::handle i, py::handle pp) -> py::tuple {
        const char* func = "poly4.solvePnPf";
        py::object keep[2];
        const cv::Mat X = toMat(o, func, "objectPoints", false, keep[0]);
        const cv::Mat x = toMat(i, func, "imagePoints", false, keep[1]);
        const cv::Point2d c = toPoint2d(pp, func, "principalPoint");
        cv::Mat r, t;
        double f = 0;
        const bool ok = withoutGil([&] { return cv::poly4::solvePnPf(X, x, c, r, t, f); });
        return py::make_tuple(ok, matToArray(r), matToArray(t), f);
    });
    m.def("solvePnPfRansac", [](py::handle o, py::handle i, py::handle pp, const cv::poly4::RansacParams& params) {
        const char* func = "poly4.solvePnPfRansac";
        py::object keep[2];
        const cv::Mat X = toMat(o, func, "objectPoints", false, keep[0]);
        const cv::Mat x = toMat(i, func, "imagePoints", false, keep[1]);
        const cv::Point2d c = toPoint2d(pp, func, "principalPoint");
        cv::Mat r, t, inliers;
        double f = 0;
        const bool ok = withoutGil([&] { return cv::poly4::solvePnPfRansac(X, x, c, r, t, f, inliers, params); });
        return py::make_tuple(ok, matToArray(r), matToArray(t), f, ok ? py::object(matToArray(inliers)) : py::none());
    });
    m.def("calibrateHandEyeKnownTranslation", [](py::handle ra, py::handle ta, py::handle tb) -> py::tuple {
        const char* func = "poly4.calibrateHandEyeKnownTranslation";
        std::vector<py::object> keep;
        const std::vector<cv::Mat> RA = toMats(ra, func, "R_A", keep), tA = toMats(ta, func, "t_A", keep),
                                   tB = toMats(tb, func, "t_B", keep);
        std::vector<cv::Mat> RX, tX;
        const int n = withoutGil([&] { return cv::poly4::calibrateHandEyeKnownTranslation(RA, tA, tB, RX, tX); });
        return py::make_tuple(n, arrays(RX, 3), arrays(tX, 3));
    });
}

// the POLY4 RANSAC: its parameter and statistics structs, and the call (cv2's flag and overload
// routing is in poly4/__init__.py)
void registerRansac(py::module_& m)
{
    using cv::poly4::RansacParams;
    using cv::poly4::RansacStats;
    py::class_<RansacParams>(m, "RansacParams", "Parameters of the SOLVEPNP_POLY4 RANSAC (see help(poly4.solvePnPRansac))")
        .def(py::init<>())
        // (each field's text is the C++ header's, opencv2/poly4.hpp)
        .def_readwrite("threshold", &RansacParams::threshold, "inlier threshold, pixels (reprojection error)")
        .def_readwrite("confidence", &RansacParams::confidence, "in (0, 1): adaptive termination")
        .def_readwrite("maxIterations", &RansacParams::maxIterations,
                       "upper bound on the hypotheses (seeds, or seed families); at most 10^6 run")
        .def_readwrite("randomSeed", &RansacParams::randomSeed, "the result is a function of the input and this seed")
        .def_readwrite("seedsPerFamily", &RansacParams::seedsPerFamily,
                       "fourth correspondences per random triple (1..16; 1: independent seeds)")
        .def_readwrite("seedRejection", &RansacParams::seedRejection,
                       "a seed whose residual of equations (4) exceeds seedRejection * (threshold / f) * (depth / size) "
                       "is dropped before any pose; <= 0: no rejection")
        .def_readwrite("unitingTolerance", &RansacParams::unitingTolerance,
                       "seeds of a family whose depths of the shared triple agree within unitingTolerance * "
                       "(threshold / f) * (depth / size) are united; <= 0: no uniting (each seed its own pose)")
        .def_readwrite("localOptimization", &RansacParams::localOptimization,
                       "refine each new best hypothesis on its inliers (LO-RANSAC)")
        .def_readwrite("useExtrinsicGuess", &RansacParams::useExtrinsicGuess,
                       "score the pose given in rvec, tvec as the first hypothesis")
        .def_readwrite("finalLoss", &RansacParams::finalLoss, "a REFINE_LOSS_* for the final refinement on the inliers")
        .def_readwrite("finalLossScale", &RansacParams::finalLossScale, "its scale, pixels (Huber, Cauchy)")
        .def_readwrite("solver", &RansacParams::solver, "the seeds' solver: SOLVEPNP_POLY4, SOLVEPNP_GAO_TANG or SOLVEPNP_P3P_E3Q3");
    py::class_<RansacStats>(m, "RansacStats", "What one SOLVEPNP_POLY4 RANSAC call did")
        .def(py::init<>())
        .def_readonly("iterations", &RansacStats::iterations)
        .def_readonly("seedsDrawn", &RansacStats::seedsDrawn)
        .def_readonly("seedsRejected", &RansacStats::seedsRejected)
        .def_readonly("seedsUnited", &RansacStats::seedsUnited)
        .def_readonly("poses", &RansacStats::poses)
        .def_readonly("posesScored", &RansacStats::posesScored)
        .def_readonly("inliers", &RansacStats::inliers);
    m.def("solvePnPRansac", [](py::handle o, py::handle i, py::handle k, py::handle d, py::handle r, py::handle t,
                               bool guess, const RansacParams& params) -> py::tuple {
        PnPArgs a("poly4.solvePnPRansac", o, i, k, d, r, t, guess);
        cv::Mat rv, tv, inliers;
        if (guess)
        {
            a.rvec.copyTo(rv);
            a.tvec.copyTo(tv);
        }
        RansacStats stats;
        RansacParams p = params;
        p.useExtrinsicGuess = guess;
        const bool ok = withoutGil(
            [&] { return cv::poly4::solvePnPRansac(a.obj, a.img, a.K, a.dist, rv, tv, inliers, p, &stats); });
        // on failure too rvec and tvec are (3, 1) arrays, as cv2's: the guess, or zeros
        py::object inlierArray = py::none();
        if (ok)
            inlierArray = matToArray(inliers.reshape(1, inliers.rows));
        return py::make_tuple(ok, matToArray(rv.reshape(1, 3)), matToArray(tv.reshape(1, 3)), inlierArray, stats);
    });
}

void registerRefine(py::module_& m)
{
    m.def(
        "solvePnPRefineCeres",
        [](py::handle o, py::handle i, py::handle k, py::handle d, py::handle r, py::handle t, int type, int maxCount,
           double epsilon, int loss, double lossScale) {
            PnPArgs a("poly4.solvePnPRefineCeres", o, i, k, d, r, t, true);
            cv::Mat rv = a.rvec.clone(), tv = a.tvec.clone();
            withoutGil([&] {
                cv::poly4::solvePnPRefineCeres(a.obj, a.img, a.K, a.dist, rv, tv, cv::TermCriteria(type, maxCount, epsilon),
                                               loss, lossScale);
                return 0;
            });
            return py::make_tuple(matToArray(rv), matToArray(tv));
        });
}

py::array vec3ToArray(const cv::Vec3d& v)
{
    return matToArray(cv::Mat(v).clone());
}

py::list vec3List(const std::vector<cv::Vec3d>& vs)
{
    py::list out;
    for (const cv::Vec3d& v : vs)
        out.append(vec3ToArray(v));
    return out;
}

// estimateSquareTagPose -> (retval, SquareTagPose), as cv2's generator returns a CV_OUT struct
void registerSquareTagPose(py::module_& m)
{
    using cv::poly4::SquareTagPose;
    py::class_<SquareTagPose>(m, "SquareTagPose", "What estimateSquareTagPose found for one tag")
        .def_property_readonly("rvec", [](const SquareTagPose& p) { return vec3ToArray(p.rvec); },
                               "the reported pose (tag frame to camera): the pick, refined when refinedOnBorder")
        .def_property_readonly("tvec", [](const SquareTagPose& p) { return vec3ToArray(p.tvec); }, "in the units of tagSize")
        .def_readonly("rms", &SquareTagPose::rms, "its reprojection error on the four corners, pixels")
        .def_readonly("refinedOnBorder", &SquareTagPose::refinedOnBorder, "whether the border refinement moved the pick")
        .def_readonly("picked", &SquareTagPose::picked, "the index of the pick in the solutions, -1 when there is none")
        .def_property_readonly("solutionRvecs", [](const SquareTagPose& p) { return vec3List(p.solutionRvecs); },
                               "both planar poses from the corners, the lower error first")
        .def_property_readonly("solutionTvecs", [](const SquareTagPose& p) { return vec3List(p.solutionTvecs); })
        .def_readonly("solutionErrors", &SquareTagPose::solutionErrors, "their reprojection errors on the corners, pixels");
    m.def("estimateSquareTagPose", [](py::handle c, double tagSize, py::handle k, py::handle d, py::handle img,
                                      int detector, const std::string& family, py::handle previous) {
        const char* func = "poly4.estimateSquareTagPose";
        py::object keep[5];
        const cv::Mat corners = toMat(c, func, "corners", false, keep[0]);
        const cv::Mat K = toMat(k, func, "cameraMatrix", false, keep[1]);
        const cv::Mat dist = toMat(d, func, "distCoeffs", true, keep[2]);
        const cv::Mat image = toMat(img, func, "image", true, keep[3]);
        const cv::Mat prev = toMat(previous, func, "previousRvec", true, keep[4]);
        SquareTagPose pose;
        const bool ok = withoutGil([&] {
            return cv::poly4::estimateSquareTagPose(corners, tagSize, K, dist, pose, image, detector, family, prev);
        });
        return py::make_tuple(ok, pose);
    });
}

// the square tags: refineSquareTagPose, estimateSquareTagPose
void registerTags(py::module_& m)
{
    m.def("refineSquareTagPose", [](py::handle img, double tagSize, int borderCells, py::handle k, py::handle d,
                                    py::handle r, py::handle t) {
        const char* func = "poly4.refineSquareTagPose";
        py::object keep[5];
        const cv::Mat image = toMat(img, func, "image", false, keep[0]);
        const cv::Mat K = toMat(k, func, "cameraMatrix", false, keep[1]);
        const cv::Mat dist = toMat(d, func, "distCoeffs", true, keep[2]);
        cv::Mat rv = toMat(r, func, "rvec", false, keep[3]).clone(), tv = toMat(t, func, "tvec", false, keep[4]).clone();
        const bool ok = withoutGil(
            [&] { return cv::poly4::refineSquareTagPose(image, tagSize, borderCells, K, dist, rv, tv); });
        return py::make_tuple(ok, matToArray(rv), matToArray(tv));
    });
    registerSquareTagPose(m);
}

// the batch core: solveP4PBatch, p4pBatchPoses, and the choice of instruction-set path
void registerBatch(py::module_& m)
{
    m.def(
        "solveP4PBatch",
        [](py::handle o, py::handle l, int solutions, int polish, double minCosine) -> py::tuple {
            py::object keep[2];
            const char* func = "poly4.solveP4PBatch";
            const cv::Mat P = toMat(o, func, "objectQuads", false, keep[0]);
            const cv::Mat L = toMat(l, func, "rayQuads", false, keep[1]);
            // the outputs are numpy arrays from the start, which the C++ call writes into (its create()
            // keeps a buffer of the right size and type): no copy of N x 12S doubles afterwards. The
            // tuple count is guessed as solveP4PBatch counts it; a wrong guess (bad input) is replaced.
            // (an out-of-range count allocates nothing here and gets solveP4PBatch's own error)
            const bool plausible = solutions >= 1 && solutions <= 16;
            const int S = plausible ? solutions : 1;
            const int n = plausible ? static_cast<int>(P.total() * P.channels() / 12) : 0;
            py::array Xa = newDoubles(n, 12 * S), Ea = newDoubles(n, S);
            py::array Va = newBools(n, S);  // numpy bool: one byte, 0 or 1
            cv::Mat X(n, 12 * S, CV_64F, Xa.mutable_data()), E(n, S, CV_64F, Ea.mutable_data()),
                ok(n, S, CV_8U, Va.mutable_data());
            const uchar *xData = X.data, *eData = E.data, *okData = ok.data;
            const int count = withoutGil([&] { return cv::poly4::solveP4PBatch(P, L, X, E, ok, solutions, polish, minCosine); });
            if (n == 0 || (X.data == xData && E.data == eData && ok.data == okData))
                return py::make_tuple(count, Xa, Ea, Va);
            return py::make_tuple(count, matToArray(X), matToArray(E), boolsOf(ok));
        });

    m.def("p4pBatchPoses", [](py::handle o, py::handle x) -> py::tuple {
        py::object keep[2];
        const char* func = "poly4.p4pBatchPoses";
        const cv::Mat P = toMat(o, func, "objectQuads", false, keep[0]);
        const cv::Mat X = toMat(x, func, "cameraPoints", false, keep[1]);
        // numpy outputs written in place, as in solveP4PBatch (a wrong size guess is replaced)
        const int n = X.rows, S = std::max(1, X.cols / 12);
        py::array Ta = newDoubles(n, 12 * S);
        py::array Va = newBools(n, S);
        cv::Mat T(n, 12 * S, CV_64F, Ta.mutable_data()), ok(n, S, CV_8U, Va.mutable_data());
        const uchar *tData = T.data, *okData = ok.data;
        const int count = withoutGil([&] { return cv::poly4::p4pBatchPoses(P, X, T, ok); });
        if (n == 0 || (T.data == tData && ok.data == okData))
            return py::make_tuple(count, Ta, Va);
        return py::make_tuple(count, matToArray(T), boolsOf(ok));
    });

    m.def("setP4PBatchPath", &cv::poly4::setP4PBatchPath);
    m.def("getP4PBatchPath", &cv::poly4::getP4PBatchPath, py::arg("batchSize") = INT_MAX);
    m.def("getRequestedP4PBatchPath", &cv::poly4::getRequestedP4PBatchPath);
    m.def("isP4PBatchPathSupported", &cv::poly4::isP4PBatchPathSupported);
    m.def("p4pBatchPathName", [](int p) { return std::string(cv::poly4::p4pBatchPathName(p)); });
}

// for python/benchmarks: the same C++ call repeated in C++, so that the binding's own cost shows
void registerBenchmarkHooks(py::module_& m)
{
    m.def(
        "_cppSolvePnPSeconds",
        [](py::handle o, py::handle i, py::handle k, py::handle d, int flags, int repeats) {
            PnPArgs a("poly4._cppSolvePnPSeconds", o, i, k, d, py::none(), py::none(), false);
            cv::Mat rv, tv;
            const int64 start = cv::getTickCount();
            for (int r = 0; r < repeats; r++)
                cv::poly4::solvePnP(a.obj, a.img, a.K, a.dist, rv, tv, false, flags);
            return static_cast<double>(cv::getTickCount() - start) / cv::getTickFrequency() / repeats;
        });
}

}  // namespace

PYBIND11_MODULE(_poly4, m)
{
    m.doc() = "C++ core of the poly4 package (use the poly4 package, not this module)";
    m.attr("__version__") = POLY4_VERSION;  // the project's version, from CMakeLists.txt
    registerErrors();
    registerConstants(m);
    registerPnP(m);
    registerE3Q3(m);
    registerFocalAndHandEye(m);
    registerRansac(m);
    registerRefine(m);
    registerTags(m);
    registerBatch(m);
    registerBenchmarkHooks(m);
}

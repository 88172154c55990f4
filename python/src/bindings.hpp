// What the binding files share: the Data wrapper whose arrays NumPy sees
// without a copy, argument conversions (names or indices), and the
// declarations of each file's part of the module. The bindings add no
// physics: every function calls the library's function of the same name.
#pragma once
#include <array>
#include <memory>
#include <optional>
#include <string>

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "eom/eom.hpp"

namespace eom::python {

namespace py = pybind11;

/// A read-only vector argument: a contiguous float64 NumPy vector is used in
/// place, anything else (a list, an int array, a strided view) is converted
/// once and kept alive for the call. Its own caster (below) because
/// pybind11's Eigen::Ref caster allocates twice per argument, which was most
/// of a call's overhead.
struct VecIn : Eigen::Map<const Eigen::VectorXd> {
  VecIn(const double* data, Eigen::Index size, py::object keep = {})
      : Eigen::Map<const Eigen::VectorXd>(data, size), converted(std::move(keep)) {}
  py::object converted;  // the converted copy, when one was needed
};

/// Data's arrays that Python sees, one view each, made on first use.
enum class Field {
  kD, kC, kCqd, kG, kTau, kQdd, kJ, kJointS, kJointdS, kP, kPdot,
  kContactP, kContactV, kContactJ, kContactJdqd, kContactForce, kContactImpulse,
  kQddDu, kQdPlus, kContactVPlus, kResetQ, kResetQd, kContactAnchor,
  kLinkR, kLinkP, kLinkCom, kLinkV, kLinkComVel,
  kDtauDq, kDtauDv, kDqddDq, kDqddDv, kDqddDtau, kDqdPlusDq, kDqdPlusDqdMinus,
  kDlambdaDq, kDlambdaDv, kDlambdaDtau, kContactDaDq, kContactDaDv,
  kCount
};

/// eom::Data for Python. The views' base holds the Data (shared_ptr) and
/// not this object, so a view outlives a dropped Data without a cycle. No
/// algorithm resizes Data, so a view stays valid: it shows the latest result
/// (as Pinocchio's data.M does); copy it to keep one.
struct PyData {
  explicit PyData(const Model& model);
  std::shared_ptr<Data> data;
  std::array<py::object, static_cast<std::size_t>(Field::kCount)> views;
  /// The read-only NumPy view of a field (cached).
  const py::object& view(Field f);
};

/// Throws ArgumentError naming the first entry of v that is NaN or infinite.
[[noreturn]] void report_not_finite(const char* function, const char* argument, const VecIn& v);
/// Inputs must be finite: a NaN in gives NaNs out, silently, deep inside.
inline void check_finite(const char* function, const char* argument, const VecIn& v) {
  if (!v.allFinite()) report_not_finite(function, argument, v);
}

/// X as a 4x4 homogeneous matrix.
inline Eigen::Matrix4d homogeneous(const Transform<double>& X) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.topLeftCorner<3, 3>() = X.R;
  T.topRightCorner<3, 1>() = X.p;
  return T;
}

/// A Data view typed as an array, so that help() shows numpy.ndarray.
inline py::array as_array(const py::object& view) { return py::reinterpret_borrow<py::array>(view); }

/// Throws ArgumentError when data was made for a model of another shape.
void check_fits(const char* function, const Model& model, const PyData& data);

/// A link given by name or index. Throws ArgumentError for an unknown name
/// (with the nearest) or an index out of range.
int link_argument(const Model& model, const py::handle& link);
/// A frame by name or index.
int frame_argument(const Model& model, const py::handle& frame);
/// Contacts by names or indices: ["foot1"], [0, 1], or one name.
ContactSet contact_set_argument(const Model& model, const py::handle& contacts);
/// The names of a contact set, in model order.
std::vector<std::string> contact_set_names(const Model& model, ContactSet set);

/// A read-only NumPy view of a column-major Eigen matrix (a vector when
/// cols == -1) whose memory `owner` keeps alive.
py::array readonly_view(const double* data, Eigen::Index rows, Eigen::Index cols, const py::handle& owner);

void bind_errors(py::module_& m);
void bind_model(py::module_& m);
void bind_data(py::module_& m);
void bind_algorithms(py::module_& m);
void bind_symbolic(py::module_& m);
void bind_simulation(py::module_& m);
/// Model's pickle state: every field, plain Python values.
py::tuple model_state(const Model& model);
Model model_from_state(const py::tuple& state);

}  // namespace eom::python

namespace pybind11::detail {
template <>
struct type_caster<eom::python::VecIn> {
  std::optional<eom::python::VecIn> value;
  static constexpr auto name = const_name("numpy.ndarray[numpy.float64[n]]");
  template <typename T>
  using cast_op_type = const eom::python::VecIn&;
  operator const eom::python::VecIn&() { return *value; }

  bool load(handle src, bool convert) {
    const auto& api = npy_api::get();
    if (api.PyArray_Check_(src.ptr())) {
      const PyArray_Proxy* a = array_proxy(src.ptr());
      const PyArrayDescr_Proxy* d = array_descriptor_proxy(a->descr);
      if (a->nd == 1 && d->type_num == npy_api::NPY_DOUBLE_ && d->byteorder != '>' &&
          (a->dimensions[0] <= 1 || a->strides[0] == static_cast<ssize_t>(sizeof(double))) &&
          (a->flags & npy_api::NPY_ARRAY_ALIGNED_) != 0) {
        value.emplace(reinterpret_cast<const double*>(a->data), static_cast<Eigen::Index>(a->dimensions[0]));
        return true;
      }
    }
    if (!convert) return false;
    auto converted = array_t<double, array::c_style | array::forcecast>::ensure(src);
    if (!converted || converted.ndim() != 1) {
      PyErr_Clear();
      return false;
    }
    value.emplace(converted.data(), static_cast<Eigen::Index>(converted.shape(0)), std::move(converted));
    return true;
  }
};
}  // namespace pybind11::detail

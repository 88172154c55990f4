// The extension module eom._eom; eom/__init__.py re-exports it with the
// parts written in Python (SymPy matrices, pickling of hybrid systems).
#include "bindings.hpp"

#include "eom/simulation/ode_integrator.hpp"
#include "eom/simulation/periodic_gait.hpp"
#include "eom/symbolic/trig_poly.hpp"

namespace eom::python {

namespace {
PyObject* input_error = nullptr;
PyObject* argument_error = nullptr;
PyObject* integration_error = nullptr;
PyObject* gait_error = nullptr;
PyObject* physics_error = nullptr;
}  // namespace

void bind_errors(py::module_& m) {
  // ValueError subclasses: bad input is a value error to Python code
  input_error = PyErr_NewExceptionWithDoc("eom.InputError",
                                          "Bad input (a model file, a value). str(e) is the line the command line "
                                          "prints, 'file:line: error: message'; e.file, e.line, e.message are its parts.",
                                          PyExc_ValueError, nullptr);
  argument_error = PyErr_NewExceptionWithDoc("eom.ArgumentError",
                                             "An argument that does not fit the model (a size, a name, an index).",
                                             PyExc_ValueError, nullptr);
  integration_error = PyErr_NewExceptionWithDoc("eom.IntegrationError", "CVODE could not integrate (a stiff or singular motion).",
                                                PyExc_RuntimeError, nullptr);
  m.add_object("InputError", py::handle(input_error));
  m.add_object("ArgumentError", py::handle(argument_error));
  gait_error = PyErr_NewExceptionWithDoc("eom.GaitError",
                                         "No periodic gait: Newton's method did not converge, a step never ended, or the orbit "
                                         "found breaks a physical check (the message says which, where and by how much).",
                                         PyExc_RuntimeError, nullptr);
  physics_error = PyErr_NewExceptionWithDoc("eom.PhysicsError",
                                            "A simulated motion that physics forbids (a ground that pulls, a foot that slips or goes "
                                            "through the floor, a fall, a joint past its limit) under a check whose policy is 'error'. "
                                            "e.check, e.subject, e.t, e.worst say which, on what, when and by how much.",
                                            PyExc_RuntimeError, nullptr);
  m.add_object("IntegrationError", py::handle(integration_error));
  m.add_object("GaitError", py::handle(gait_error));
  m.add_object("PhysicsError", py::handle(physics_error));
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      const std::string line = e.where().str() + ": error: " + e.message();
      py::object error = py::reinterpret_borrow<py::object>(input_error)(line);
      error.attr("file") = e.where().file;
      error.attr("line") = e.where().line;
      error.attr("message") = e.message();
      PyErr_SetObject(input_error, error.ptr());
    } catch (const ArgumentError& e) {
      PyErr_SetString(argument_error, e.what());
    } catch (const IntegrationError& e) {
      PyErr_SetString(integration_error, e.what());
    } catch (const GaitError& e) {
      PyErr_SetString(gait_error, e.what());
    } catch (const PhysicsError& e) {
      const CheckViolation& v = e.violation();
      py::object error = py::reinterpret_borrow<py::object>(physics_error)(v.message);
      error.attr("check") = v.check;
      error.attr("subject") = v.subject;
      error.attr("t") = v.t;
      error.attr("worst") = v.worst;
      PyErr_SetObject(physics_error, error.ptr());
    } catch (const std::bad_alloc&) {
      PyErr_SetString(PyExc_MemoryError, "a number in this model is too large to compute exactly, or memory ran out");
    }
  });
}

}  // namespace eom::python

PYBIND11_MODULE(_eom, m) {
  m.doc() = "eom: equations of motion of robots. See help(eom) and docs/python.md.";
  namespace ep = eom::python;
  // classes and signatures read eom.Model, not eom._eom.Model (eom re-exports them all)
  m.attr("__name__") = "eom";
  ep::bind_errors(m);
  ep::bind_model(m);
  ep::bind_data(m);
  ep::bind_algorithms(m);
  ep::bind_symbolic(m);
  ep::bind_simulation(m);
  m.attr("__name__") = "eom._eom";
}

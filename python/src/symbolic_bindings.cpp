// Closed forms (eom derive) and generated code (eom codegen). The closed
// forms cross into Python as the JSON the command line writes, which
// eom/_sympy.py turns into SymPy matrices: one printer, so Python's matrices
// are the CLI's.
#include <fmt/format.h>

#include "bindings.hpp"
#include "eom/codegen/codegen.hpp"
#include "eom/files/load_model.hpp"
#include "eom/symbolic/derive.hpp"
#include "eom/symbolic/output.hpp"
#include "eom/symbolic/recursive_form.hpp"
#include "eom/symbolic/trig_poly.hpp"

namespace eom::python {

namespace {

struct DeriveRequest {
  std::string path;
  std::vector<std::string> only;
  std::string form = "lagrange";
  bool regressor = false, base_parameters = false, floating_base = false, no_snap = false;
  std::vector<std::string> keep;
  ParameterValues set;
  double budget = 1e6;
};

std::string derive_json(const DeriveRequest& r, std::vector<std::string>& notes) {
  const SourceLocation where{r.path, 0};
  const auto& known = selectable_terms();
  for (const std::string& t : r.only) {
    if (std::find(known.begin(), known.end(), t) == known.end()) {
      throw ArgumentError("unknown term '" + t + "'" + did_you_mean(t, known) + "; the terms are P, Pdot, T, U, D, C, Cqd, G, B, tau");
    }
  }
  if (r.form != "lagrange" && r.form != "craig" && r.form != "recursive") {
    throw ArgumentError("form '" + r.form + "' is none of lagrange, craig, recursive");
  }
  if (r.base_parameters && !r.regressor) throw ArgumentError("base_parameters goes with regressor=True");
  if (r.base_parameters && r.form != "lagrange") throw ArgumentError("base_parameters is found from the expanded regressor (form='lagrange')");
  ModelSpec spec = read_model_spec(r.path, &notes, ExactOptions{!r.no_snap, &notes});
  if (r.floating_base) add_floating_base(spec);
  build_model(spec, r.set, &notes);  // checks the physics, as the command line does
  KeepSymbolic keep;
  if (r.keep.empty()) {
    keep.all = spec.symbolic_all;
    keep.names.insert(spec.symbolic.begin(), spec.symbolic.end());
  }
  for (const std::string& k : r.keep) {
    if (k == "all") keep.all = true;
    else if (k != "none") keep.names.insert(k);
  }
  const SymbolicModel model = build_symbolic_model(spec, keep, r.set);
  const std::set<std::string> only(r.only.begin(), r.only.end());
  Equations eq;
  if (r.form == "recursive") {
    eq = derive_recursive(model, only, r.regressor);
  } else {
    if ((r.regressor || r.form == "craig") && !only.empty()) throw ArgumentError("only goes with the Lagrange form, not with regressor or craig");
    const std::set<std::string> needed = terms_needed(only);
    check_partials_fit(only, model.model.nv);
    try {
      const WorkBudget cap(r.budget);
      eq = r.base_parameters ? derive_base_parameters(model)
           : r.regressor     ? derive_regressor(model)
           : r.form == "craig" ? derive_craig(model)
                               : derive_equations(model, needed);
      add_requested_terms(eq, only);
    } catch (const WorkBudgetExceeded&) {
      throw InputError(where, fmt::format("expanding the closed forms of {} exceeds the work budget ({:g} term products, a few "
                                          "seconds): use form='recursive', or raise budget",
                                          model.model.name, r.budget));
    }
    select_terms(eq, only);
  }
  const AngleScope scope(*model.angles);
  return write_json(eq, r.path);
}

}  // namespace

void bind_symbolic(py::module_& m) {
  m.def(
      "_derive_json",
      [](const std::string& path, const std::vector<std::string>& only, const std::string& form, bool regressor, bool base_parameters,
         const std::vector<std::string>& keep, const ParameterValues& set, bool floating_base, bool no_snap, double budget) {
        DeriveRequest r{path, only, form, regressor, base_parameters, floating_base, no_snap, keep, set, budget};
        std::vector<std::string> notes;
        std::string json;
        {
          const py::gil_scoped_release release;
          json = derive_json(r, notes);
        }
        return py::make_tuple(json, notes);
      },
      py::arg("path"), py::arg("only"), py::arg("form"), py::arg("regressor"), py::arg("base_parameters"), py::arg("keep"),
      py::arg("set"), py::arg("floating_base"), py::arg("no_snap"), py::arg("budget"),
      "(eom derive --format json as a string, the notes and warnings): eom.derive turns it into SymPy.");
  m.def(
      "generate_dynamics_header",
      [](const Model& model, const std::string& name, bool derivatives, const std::vector<std::string>& only,
         const std::vector<std::string>& contacts, double restitution) {
        const py::gil_scoped_release release;
        CodegenOptions options;
        options.derivatives = derivatives;
        options.only = only;
        options.contacts = contacts;
        options.restitution = restitution;
        return generate_dynamics_header(model, name, options);
      },
      py::arg("model"), py::arg("name"), py::arg("derivatives") = false, py::arg("only") = std::vector<std::string>{},
      py::arg("contacts") = std::vector<std::string>{}, py::arg("restitution") = 0.0,
      "eom codegen: a C++ header with mass_matrix, coriolis_vector, gravity, inverse_dynamics and forward_dynamics "
      "(with contacts also constrained_dynamics and impact for them held; with derivatives the partials of each; "
      "with only, those named) "
      "unrolled for this model, in namespace eom_generated::<name>.");
}

}  // namespace eom::python

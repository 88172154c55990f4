// Writers for closed-form equations: text, LaTeX, JSON, and code (MATLAB,
// Python/NumPy, C++/Eigen) with common subexpressions eliminated.
#pragma once

#include <string>
#include <vector>

#include <ginac/ginac.h>

#include "eom/symbolic/equations.hpp"

namespace eom {

/// One entry per line, `D[1,3] = 5/2*cos(q1+q3)` (1-based; zeros omitted).
std::string write_text(const Equations& eq, const std::string& source);
/// A complete LaTeX document, one bmatrix per term.
std::string write_latex(const Equations& eq, const std::string& source);
/// One JSON object: every entry a string that sympy.sympify parses, plus
/// `coordinates`, `velocities`, `parameters`, `bodies`, `inputs`.
std::string write_json(const Equations& eq, const std::string& source);
/// A MATLAB function file returning [D, C, G, B, ...].
std::string write_matlab(const Equations& eq, const std::string& source, const std::string& function_name = "");
/// A Python module of NumPy functions, one per term.
std::string write_python(const Equations& eq, const std::string& source);
/// A self-contained C++17 header: one allocation-free function per term on
/// Eigen fixed-size types.
std::string write_cpp(const Equations& eq, const std::string& source);

/// Common subexpressions of `entries` worth a temporary (occurring at least
/// twice and not trivial), smallest first so each may use the earlier ones.
std::vector<GiNaC::ex> common_subexpressions(const std::vector<GiNaC::ex>& entries);

/// A C/C++/Python/MATLAB identifier made from `name`.
std::string identifier(const std::string& name);

}  // namespace eom

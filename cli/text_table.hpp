// Aligned, labelled numbers for the terminal, in the layout of MATLAB's
// short format that the seed documents print.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace eom::cli {

/// A number with `precision` decimals; -0.0000 is printed as 0.0000.
std::string format_number(double value, int precision);

/// A matrix as right-aligned columns, one row per line, each line indented.
std::string format_matrix(const Eigen::MatrixXd& m, int precision, int indent = 4);
/// The same, written to `out` a row at a time (for matrices of any size).
void write_matrix(std::ostream& out, const Eigen::MatrixXd& m, int precision, int indent = 4);

/// "name = value unit" or, for a matrix, "name (description)" and its rows.
std::string labelled(const std::string& name, const std::string& description,
                     const Eigen::MatrixXd& m, int precision);
/// labelled(), written to `out`.
void write_labelled(std::ostream& out, const std::string& name, const std::string& description,
                    const Eigen::MatrixXd& m, int precision);

}  // namespace eom::cli

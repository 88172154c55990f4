#include "text_table.hpp"

#include <algorithm>
#include <charconv>
#include <sstream>

#include <fmt/format.h>

namespace eom::cli {

std::string format_number(double value, int precision) {
  std::string s = fmt::format("{:.{}f}", value, precision);
  if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

namespace {

// One cell, fixed-point; "-0.0000" prints as "0.0000": a zero is a zero.
std::size_t format_cell(double value, int precision, char* out, std::size_t size) {
  const auto [end, error] = std::to_chars(out, out + size, value, std::chars_format::fixed, precision);
  if (error != std::errc()) return 0;
  std::size_t n = static_cast<std::size_t>(end - out);
  if (out[0] == '-' && std::all_of(out + 1, out + n, [](char c) { return c == '0' || c == '.'; })) {
    std::copy(out + 1, out + n, out);
    --n;
  }
  return n;
}

}  // namespace

void write_matrix(std::ostream& out, const Eigen::MatrixXd& m, int precision, int indent) {
  // two passes over the numbers (width, then cells), a row at a time: a
  // 2,000-dof D is 4 million cells, 50 MB of text
  char cell[400];  // a double in fixed point with up to 17 decimals fits
  std::size_t width = 0;
  for (Eigen::Index k = 0; k < m.size(); ++k) width = std::max(width, format_cell(m(k), precision, cell, sizeof cell));
  std::string row;
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    row.assign(static_cast<std::size_t>(indent), ' ');
    for (Eigen::Index c = 0; c < m.cols(); ++c) {
      const std::size_t n = format_cell(m(r, c), precision, cell, sizeof cell);
      row.append(width + 2 - n, ' ');
      row.append(cell, n);
    }
    row += '\n';
    out << row;
  }
  if (m.size() == 0) out << std::string(static_cast<std::size_t>(indent), ' ') << "(empty)\n";
}

std::string format_matrix(const Eigen::MatrixXd& m, int precision, int indent) {
  std::ostringstream out;
  write_matrix(out, m, precision, indent);
  return out.str();
}

void write_labelled(std::ostream& out, const std::string& name, const std::string& description,
                    const Eigen::MatrixXd& m, int precision) {
  out << name << " (" << description << ")\n";
  write_matrix(out, m, precision);
  out << "\n";
}

std::string labelled(const std::string& name, const std::string& description,
                     const Eigen::MatrixXd& m, int precision) {
  std::ostringstream out;
  write_labelled(out, name, description, m, precision);
  return out.str();
}

}  // namespace eom::cli

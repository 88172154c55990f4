#include "text_table.hpp"

#include <algorithm>

#include <fmt/format.h>

namespace eom::cli {

std::string format_number(double value, int precision) {
  std::string s = fmt::format("{:.{}f}", value, precision);
  if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

std::string format_matrix(const Eigen::MatrixXd& m, int precision, int indent) {
  std::vector<std::string> cells;
  std::size_t width = 0;
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    for (Eigen::Index c = 0; c < m.cols(); ++c) {
      cells.push_back(format_number(m(r, c), precision));
      width = std::max(width, cells.back().size());
    }
  }
  std::string out;
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    out += std::string(static_cast<std::size_t>(indent), ' ');
    for (Eigen::Index c = 0; c < m.cols(); ++c) {
      out += fmt::format("{:>{}}", cells[static_cast<std::size_t>(r * m.cols() + c)], width + 2);
    }
    out += '\n';
  }
  if (m.size() == 0) out += std::string(static_cast<std::size_t>(indent), ' ') + "(empty)\n";
  return out;
}

std::string labelled(const std::string& name, const std::string& description,
                     const Eigen::MatrixXd& m, int precision) {
  return name + " (" + description + ")\n" + format_matrix(m, precision) + "\n";
}

}  // namespace eom::cli

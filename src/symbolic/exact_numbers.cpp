#include "eom/symbolic/exact_numbers.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <cstdlib>
#include <numbers>
#include <sstream>

namespace eom {

GiNaC::numeric exact_double(double c) {
  if (!std::isfinite(c)) throw std::invalid_argument("exact_double: not a finite number");
  int e = 0;
  const double fraction = std::frexp(c, &e);  // c = fraction 2^e, 0.5 <= |fraction| < 1
  const auto mantissa = static_cast<long>(std::ldexp(fraction, 53));
  return GiNaC::numeric(mantissa) * GiNaC::ex_to<GiNaC::numeric>(GiNaC::pow(GiNaC::numeric(2), e - 53));
}

GiNaC::numeric exact_decimal(double c) {
  if (c == std::floor(c) && std::abs(c) < 1e15) return GiNaC::numeric(static_cast<long>(c));
  // the shortest decimal that round-trips, read as an exact rational
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, c);
  std::string s(buffer, result.ptr);
  const auto e = s.find_first_of("eE");
  long exponent = 0;
  if (e != std::string::npos) {
    exponent = std::stol(s.substr(e + 1));
    s = s.substr(0, e);
  }
  const bool negative = s[0] == '-';
  if (negative) s.erase(0, 1);
  const auto dot = s.find('.');
  if (dot != std::string::npos) {
    exponent -= static_cast<long>(s.size() - dot - 1);
    s.erase(dot, 1);
  }
  GiNaC::numeric value(s.c_str());
  value = value * GiNaC::pow(GiNaC::numeric(10), GiNaC::numeric(exponent));
  return negative ? -value : value;
}


double snap_tolerance(const std::string& word) {
  // digits after the point, shifted by an exponent (6.12323e-17: 22)
  const std::size_t e = word.find_first_of("eE");
  const std::string mantissa = word.substr(0, e);
  const std::size_t dot = mantissa.find('.');
  long decimals = dot == std::string::npos ? 0 : static_cast<long>(mantissa.size() - dot - 1);
  if (e != std::string::npos) decimals -= std::strtol(word.c_str() + e + 1, nullptr, 10);
  const double half_unit = 0.5 * std::pow(10.0, -static_cast<double>(std::clamp(decimals, -4L, 300L)));
  return std::min(half_unit + 1e-15, 1e-4);
}

std::optional<GiNaC::ex> snap_angle(const std::string& word) {
  char* end = nullptr;
  const double x = std::strtod(word.c_str(), &end);
  if (end == word.c_str() || *end != '\0' || !std::isfinite(x) || std::abs(x) > 1e6) return std::nullopt;
  const double quarter = std::numbers::pi / 4;
  const long k = std::lround(x / quarter);
  if (std::abs(x - static_cast<double>(k) * quarter) > snap_tolerance(word)) return std::nullopt;
  return GiNaC::ex(GiNaC::numeric(k, 4) * GiNaC::Pi);
}

std::string angle_name(const GiNaC::ex& exact) {
  const GiNaC::numeric k = GiNaC::ex_to<GiNaC::numeric>(exact / GiNaC::Pi) * 4;  // quarters
  const long quarters = k.to_long();
  if (quarters == 0) return "0";
  // reduce k/4
  long num = quarters, den = 4;
  while (num % 2 == 0 && den > 1) num /= 2, den /= 2;
  std::ostringstream s;
  if (num == -1) s << "-";
  else if (num != 1) s << num << "*";
  s << "pi";
  if (den != 1) s << "/" << den;
  return s.str();
}

}  // namespace eom

#include "eom/simulation/expression_program.hpp"

#include <cmath>
#include <stdexcept>

namespace eom {

void ExpressionProgram::evaluate(const double* inputs, double* out, double* work) const {
  for (int k = 0; k < num_inputs_; ++k) work[k] = inputs[k];
  double* slot = work + num_inputs_;
  for (const Instruction& in : code_) {
    const double a = in.a >= 0 ? work[in.a] : 0, b = in.b >= 0 ? work[in.b] : 0;
    double v = 0;
    switch (in.op) {
      case Op::kConstant: v = in.value; break;
      case Op::kAdd: v = a + b; break;
      case Op::kSub: v = a - b; break;
      case Op::kMul: v = a * b; break;
      case Op::kDiv: v = a / b; break;
      case Op::kNeg: v = -a; break;
      case Op::kSquare: v = a * a; break;
      case Op::kPowInt: {
        // repeated squaring: exact for small integer powers, no std::pow
        long n = static_cast<long>(in.value);
        const bool invert = n < 0;
        if (invert) n = -n;
        double base = a, r = 1;
        for (; n > 0; n >>= 1, base *= base) {
          if (n & 1) r *= base;
        }
        v = invert ? 1 / r : r;
        break;
      }
      case Op::kPow: v = std::pow(a, b); break;
      case Op::kSqrt: v = std::sqrt(a); break;
      case Op::kSin: v = std::sin(a); break;
      case Op::kCos: v = std::cos(a); break;
      case Op::kTan: v = std::tan(a); break;
      case Op::kExp: v = std::exp(a); break;
      case Op::kLog: v = std::log(a); break;
      case Op::kAsin: v = std::asin(a); break;
      case Op::kAcos: v = std::acos(a); break;
      case Op::kAtan: v = std::atan(a); break;
      case Op::kAtan2: v = std::atan2(a, b); break;
      case Op::kSinh: v = std::sinh(a); break;
      case Op::kCosh: v = std::cosh(a); break;
      case Op::kTanh: v = std::tanh(a); break;
      case Op::kAbs: v = std::abs(a); break;
      case Op::kSign: v = a > 0 ? 1.0 : (a < 0 ? -1.0 : 0.0); break;
    }
    *slot++ = v;
  }
  for (std::size_t k = 0; k < outputs_.size(); ++k) out[k] = work[outputs_[k]];
}

namespace {

using Op = ExpressionProgram::Op;

struct OpInfo {
  Op op;
  const char* name;
  int operands;
};

constexpr OpInfo kOps[] = {
    {Op::kConstant, "constant", 0}, {Op::kAdd, "add", 2},   {Op::kSub, "sub", 2},     {Op::kMul, "mul", 2},
    {Op::kDiv, "div", 2},           {Op::kNeg, "neg", 1},   {Op::kSquare, "square", 1}, {Op::kPowInt, "pow_int", 1},
    {Op::kPow, "pow", 2},           {Op::kSqrt, "sqrt", 1}, {Op::kSin, "sin", 1},     {Op::kCos, "cos", 1},
    {Op::kTan, "tan", 1},           {Op::kExp, "exp", 1},   {Op::kLog, "log", 1},     {Op::kAsin, "asin", 1},
    {Op::kAcos, "acos", 1},         {Op::kAtan, "atan", 1}, {Op::kAtan2, "atan2", 2}, {Op::kSinh, "sinh", 1},
    {Op::kCosh, "cosh", 1},         {Op::kTanh, "tanh", 1}, {Op::kAbs, "abs", 1},     {Op::kSign, "sign", 1},
};

const OpInfo& info(Op op) {
  for (const OpInfo& i : kOps) {
    if (i.op == op) return i;
  }
  throw std::invalid_argument("unknown instruction");
}

}  // namespace

const char* ExpressionProgram::op_name(Op op) { return info(op).name; }

bool ExpressionProgram::op_from_name(const std::string& name, Op& op) {
  for (const OpInfo& i : kOps) {
    if (name == i.name) {
      op = i.op;
      return true;
    }
  }
  return false;
}

ExpressionProgram ExpressionProgram::from_parts(int num_inputs, std::vector<Instruction> code, std::vector<int> outputs) {
  if (num_inputs < 0) throw std::invalid_argument("a negative number of inputs");
  const auto fail = [](std::size_t k, const std::string& what) {
    throw std::invalid_argument("instruction " + std::to_string(k) + ": " + what);
  };
  for (std::size_t k = 0; k < code.size(); ++k) {
    const Instruction& in = code[k];
    const int slot = num_inputs + static_cast<int>(k);  // the slot this instruction fills
    const int operands = info(in.op).operands;
    const auto check = [&](int operand, bool used) {
      if (!used) {
        if (operand != -1) fail(k, std::string(op_name(in.op)) + " takes " + std::to_string(operands) + " operand(s)");
        return;
      }
      if (operand < 0 || operand >= slot) fail(k, "operand slot " + std::to_string(operand) + " is not computed before it");
    };
    check(in.a, operands >= 1);
    check(in.b, operands >= 2);
    if (in.op == Op::kPowInt && !(std::abs(in.value) <= 1e6 && in.value == std::round(in.value))) {
      fail(k, "an integer power needs an integer exponent of at most 1e6");
    }
    if (in.op == Op::kConstant && std::isnan(in.value)) fail(k, "a constant that is not a number");
  }
  const int slots = num_inputs + static_cast<int>(code.size());
  for (std::size_t k = 0; k < outputs.size(); ++k) {
    if (outputs[k] < 0 || outputs[k] >= slots) {
      throw std::invalid_argument("output " + std::to_string(k) + " reads slot " + std::to_string(outputs[k]) +
                                  " of " + std::to_string(slots));
    }
  }
  ExpressionProgram p(num_inputs);
  p.code_ = std::move(code);
  p.outputs_ = std::move(outputs);
  return p;
}

}  // namespace eom

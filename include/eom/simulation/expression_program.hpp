// User expressions (guards, torques, virtual constraints) compiled for fast
// evaluation inside an integrator's right-hand side: a flat list of
// instructions with repeated subexpressions shared, evaluated into a caller's
// workspace without allocating. Plain data and no GiNaC here; the compiler
// from GiNaC expressions is compile_program (compile_program.hpp).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace eom {

class ExpressionProgram {
 public:
  enum class Op : std::uint8_t {
    kConstant, kAdd, kSub, kMul, kDiv, kNeg, kSquare, kPowInt, kPow, kSqrt,
    kSin, kCos, kTan, kExp, kLog, kAsin, kAcos, kAtan, kAtan2, kSinh, kCosh, kTanh, kAbs, kSign,
  };
  struct Instruction {
    Op op;
    int a = -1, b = -1;  // operand slots
    double value = 0;    // kConstant; the exponent of kPowInt
  };

  int num_inputs() const { return num_inputs_; }
  int num_outputs() const { return static_cast<int>(outputs_.size()); }
  /// Doubles of workspace evaluate() needs.
  int workspace_size() const { return num_inputs_ + static_cast<int>(code_.size()); }
  int num_instructions() const { return static_cast<int>(code_.size()); }
  bool empty() const { return outputs_.empty(); }

  /// out[k] = the k-th expression at the inputs; `work` holds workspace_size() doubles.
  void evaluate(const double* inputs, double* out, double* work) const;

  /// The instructions and output slots (for writing compiled systems).
  const std::vector<Instruction>& code() const { return code_; }
  const std::vector<int>& outputs() const { return outputs_; }
  /// An instruction's name ("add", "sin", ...) and back (nullptr / false when unknown).
  static const char* op_name(Op op);
  static bool op_from_name(const std::string& name, Op& op);
  /// A program from its parts (a compiled-system file), checked so that
  /// evaluate() stays inside its workspace: every operand a slot computed
  /// before its instruction, every output a slot, integer powers small
  /// integers. Throws std::invalid_argument naming the instruction.
  static ExpressionProgram from_parts(int num_inputs, std::vector<Instruction> code, std::vector<int> outputs);

  // for compile_program
  ExpressionProgram(int num_inputs = 0) : num_inputs_(num_inputs) {}
  int add(const Instruction& instruction) {
    code_.push_back(instruction);
    return num_inputs_ + static_cast<int>(code_.size()) - 1;
  }
  void add_output(int slot) { outputs_.push_back(slot); }

 private:
  int num_inputs_ = 0;
  std::vector<Instruction> code_;  // slot num_inputs + k holds code_[k]'s value
  std::vector<int> outputs_;       // slots
};

}  // namespace eom

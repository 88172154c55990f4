// A scalar that records arithmetic instead of doing it: running a templated
// algorithm with it yields the algorithm unrolled for one robot, as a graph of
// operations with constants folded, zeros dropped and repeated subexpressions
// shared (hash-consing). `eom codegen` prints that graph as C++.
#pragma once

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "eom/spatial/exact_scalar_traits.hpp"

namespace eom {

/// The operations a traced algorithm performs, in creation order (which is
/// also an evaluation order: operands always come first).
class ExpressionGraph {
 public:
  enum class Op : std::uint8_t { kConstant, kInput, kAdd, kSub, kMul, kDiv, kNeg, kSin, kCos, kSqrt };
  struct Node {
    Op op;
    int a = -1, b = -1;  // operands
    double value = 0;    // kConstant
    int input = -1;      // kInput: index into input_names
  };

  int constant(double value);
  int input(const std::string& name);
  int apply(Op op, int a, int b = -1);

  const std::vector<Node>& nodes() const { return nodes_; }
  const std::vector<std::string>& input_names() const { return input_names_; }
  bool is_constant(int id, double value) const {
    return nodes_[id].op == Op::kConstant && nodes_[id].value == value;
  }

 private:
  int add_node(const Node& node);
  std::vector<Node> nodes_;
  std::vector<std::string> input_names_;
  std::unordered_map<std::string, int> index_;  // node key -> id (hash-consing)
};

/// The graph that Traced arithmetic writes into, for the scope's lifetime.
class GraphScope {
 public:
  explicit GraphScope(ExpressionGraph& graph);
  ~GraphScope();
  GraphScope(const GraphScope&) = delete;
  GraphScope& operator=(const GraphScope&) = delete;
  static ExpressionGraph& current();

 private:
  ExpressionGraph* previous_;
};

/// A value in the current graph (a node id).
class Traced {
 public:
  Traced() : Traced(0.0) {}
  Traced(double value);  // NOLINT: constants mix into expressions like numbers
  Traced(int value) : Traced(static_cast<double>(value)) {}  // NOLINT
  static Traced input(const std::string& name);
  static Traced node(int id) {
    Traced t(0.0);
    t.id_ = id;
    return t;
  }
  int id() const { return id_; }

  Traced& operator+=(const Traced& o) { return *this = *this + o; }
  Traced& operator-=(const Traced& o) { return *this = *this - o; }
  Traced& operator*=(const Traced& o) { return *this = *this * o; }
  Traced& operator/=(const Traced& o) { return *this = *this / o; }
  friend Traced operator+(const Traced& a, const Traced& b);
  friend Traced operator-(const Traced& a, const Traced& b);
  friend Traced operator*(const Traced& a, const Traced& b);
  friend Traced operator/(const Traced& a, const Traced& b);
  friend Traced operator-(const Traced& a);
  friend Traced sin(const Traced& a);
  friend Traced cos(const Traced& a);
  friend Traced sqrt(const Traced& a);  // the contact-space Cholesky factor
  // The same expression (nodes are shared, so x == 0 is "the constant 0"), not
  // equal values: what Eigen's products ask of a scalar (is alpha real?).
  // Traced has no ordering: algorithms skip their value tests for it.
  friend bool operator==(const Traced& a, const Traced& b) { return a.id_ == b.id_; }
  friend bool operator!=(const Traced& a, const Traced& b) { return a.id_ != b.id_; }

 private:
  int id_ = -1;
};

}  // namespace eom

template <>
struct Eigen::NumTraits<eom::Traced> : eom::ExactScalarTraits<eom::Traced, 1, 1> {};

#include "eom/codegen/traced.hpp"

#include <cmath>
#include <cstring>
#include <stdexcept>

namespace eom {
namespace {

thread_local ExpressionGraph* g_current = nullptr;

std::string key_of(const ExpressionGraph::Node& n) {
  std::string key(1 + 2 * sizeof(int) + sizeof(double), '\0');
  key[0] = static_cast<char>(n.op);
  std::memcpy(&key[1], &n.a, sizeof(int));
  std::memcpy(&key[1 + sizeof(int)], &n.b, sizeof(int));
  std::memcpy(&key[1 + 2 * sizeof(int)], n.op == ExpressionGraph::Op::kInput ? reinterpret_cast<const char*>(&n.input)
                                                                             : reinterpret_cast<const char*>(&n.value),
              n.op == ExpressionGraph::Op::kInput ? sizeof(int) : sizeof(double));
  return key;
}

}  // namespace

int ExpressionGraph::add_node(const Node& node) {
  const auto [it, fresh] = index_.emplace(key_of(node), static_cast<int>(nodes_.size()));
  if (fresh) nodes_.push_back(node);
  return it->second;
}

int ExpressionGraph::constant(double value) {
  Node n{Op::kConstant};
  n.value = value == 0 ? 0.0 : value;  // one zero: -0 and 0 are the same constant
  return add_node(n);
}

int ExpressionGraph::input(const std::string& name) {
  for (std::size_t k = 0; k < input_names_.size(); ++k) {
    if (input_names_[k] == name) {
      Node n{Op::kInput};
      n.input = static_cast<int>(k);
      return add_node(n);
    }
  }
  input_names_.push_back(name);
  Node n{Op::kInput};
  n.input = static_cast<int>(input_names_.size() - 1);
  return add_node(n);
}

int ExpressionGraph::apply(Op op, int a, int b) {
  const Node& x = nodes_[a];
  const bool xc = x.op == Op::kConstant;
  const bool yc = b >= 0 && nodes_[b].op == Op::kConstant;
  const double xv = x.value, yv = b >= 0 ? nodes_[b].value : 0;
  // fold constants, drop zeros and ones, share what is computed twice
  switch (op) {
    case Op::kAdd:
      if (xc && yc) return constant(xv + yv);
      if (xc && xv == 0) return b;
      if (yc && yv == 0) return a;
      if (nodes_[b].op == Op::kNeg) return apply(Op::kSub, a, nodes_[b].a);
      if (x.op == Op::kNeg) return apply(Op::kSub, b, x.a);
      if (nodes_[b].op == Op::kSub && nodes_[b].b == a) return nodes_[b].a;  // x + (y - x)
      if (x.op == Op::kSub && x.b == b) return x.a;                         // (y - x) + x
      if (a > b) std::swap(a, b);  // commutative: one order
      break;
    case Op::kSub:
      if (xc && yc) return constant(xv - yv);
      if (yc && yv == 0) return a;
      if (xc && xv == 0) return apply(Op::kNeg, b);
      if (a == b) return constant(0);
      if (nodes_[b].op == Op::kNeg) return apply(Op::kAdd, a, nodes_[b].a);
      if (nodes_[b].op == Op::kSub && nodes_[b].a == a) return nodes_[b].b;  // x - (x - y)
      break;
    case Op::kMul:
      if (xc && yc) return constant(xv * yv);
      if ((xc && xv == 0) || (yc && yv == 0)) return constant(0);
      if (xc && xv == 1) return b;
      if (yc && yv == 1) return a;
      if (xc && xv == -1) return apply(Op::kNeg, b);
      if (yc && yv == -1) return apply(Op::kNeg, a);
      if (x.op == Op::kNeg) return apply(Op::kNeg, apply(Op::kMul, x.a, b));
      if (nodes_[b].op == Op::kNeg) return apply(Op::kNeg, apply(Op::kMul, a, nodes_[b].a));
      if (a > b) std::swap(a, b);
      break;
    case Op::kDiv:
      if (yc && yv == 0) throw std::domain_error("codegen: division by a zero constant");
      if (xc && yc) return constant(xv / yv);
      if (xc && xv == 0) return constant(0);
      if (yc && yv == 1) return a;
      if (yc) return apply(Op::kMul, a, constant(1 / yv));
      break;
    case Op::kNeg:
      if (xc) return constant(-xv);
      if (x.op == Op::kNeg) return x.a;
      break;
    case Op::kSin:
      if (xc) return constant(std::sin(xv));
      break;
    case Op::kCos:
      if (xc) return constant(std::cos(xv));
      break;
    case Op::kSqrt:
      if (xc && xv < 0) throw std::domain_error("codegen: square root of a negative constant");
      if (xc) return constant(std::sqrt(xv));
      break;
    case Op::kConstant:
    case Op::kInput: break;
  }
  Node n{op};
  n.a = a;
  n.b = b;
  return add_node(n);
}

GraphScope::GraphScope(ExpressionGraph& graph) : previous_(g_current) { g_current = &graph; }
GraphScope::~GraphScope() { g_current = previous_; }
ExpressionGraph& GraphScope::current() {
  if (g_current == nullptr) throw std::logic_error("Traced arithmetic outside a GraphScope");
  return *g_current;
}

Traced::Traced(double value) : id_(GraphScope::current().constant(value)) {}
Traced Traced::input(const std::string& name) { return node(GraphScope::current().input(name)); }

using Op = ExpressionGraph::Op;
Traced operator+(const Traced& a, const Traced& b) { return Traced::node(GraphScope::current().apply(Op::kAdd, a.id_, b.id_)); }
Traced operator-(const Traced& a, const Traced& b) { return Traced::node(GraphScope::current().apply(Op::kSub, a.id_, b.id_)); }
Traced operator*(const Traced& a, const Traced& b) { return Traced::node(GraphScope::current().apply(Op::kMul, a.id_, b.id_)); }
Traced operator/(const Traced& a, const Traced& b) { return Traced::node(GraphScope::current().apply(Op::kDiv, a.id_, b.id_)); }
Traced operator-(const Traced& a) { return Traced::node(GraphScope::current().apply(Op::kNeg, a.id_)); }
Traced sin(const Traced& a) { return Traced::node(GraphScope::current().apply(Op::kSin, a.id_)); }
Traced cos(const Traced& a) { return Traced::node(GraphScope::current().apply(Op::kCos, a.id_)); }
Traced sqrt(const Traced& a) { return Traced::node(GraphScope::current().apply(Op::kSqrt, a.id_)); }

}  // namespace eom

#include "eom/symbolic/recursive_form.hpp"

#include <map>
#include <stdexcept>

#include "eom/algorithm/detail/kinematics_impl.hpp"
#include "eom/algorithm/detail/regressor_impl.hpp"
#include "eom/algorithm/regressor.hpp"
#include "eom/symbolic/exact_numbers.hpp"
#include "eom/model/detail/data_impl.hpp"
#include "eom/model/detail/model_impl.hpp"
#include "eom/model/model.hpp"
#include "eom/spatial/body_inertia.hpp"
#include "eom/spatial/exact_scalar_traits.hpp"

namespace eom {
namespace {

// The sequence being recorded: each new non-trivial value is named once.
class Recording {
 public:
  explicit Recording(const std::map<GiNaC::ex, GiNaC::ex, GiNaC::ex_is_less>& named_functions)
      : named_(named_functions) {}
  GiNaC::ex record(const GiNaC::ex& value) {
    if (small(value)) return value;
    const auto it = index_.find(value);
    if (it != index_.end()) return it->second;
    const GiNaC::symbol name("t" + std::to_string(assignments_.size() + 1));
    assignments_.push_back({name, value});
    index_.emplace(value, name);
    return name;
  }
  GiNaC::ex function(const GiNaC::ex& f) {
    const auto it = named_.find(f);
    return it != named_.end() ? it->second : record(f);
  }
  const std::vector<Intermediate>& assignments() const { return assignments_; }

  // a number, a symbol, or one times a number: cheaper to repeat than to name
  static bool small(const GiNaC::ex& e) {
    if (GiNaC::is_a<GiNaC::numeric>(e) || GiNaC::is_a<GiNaC::symbol>(e) || GiNaC::is_a<GiNaC::constant>(e)) return true;
    return GiNaC::is_a<GiNaC::mul>(e) && e.nops() == 2 &&
           (GiNaC::is_a<GiNaC::numeric>(e.op(0)) || GiNaC::is_a<GiNaC::numeric>(e.op(1))) &&
           (GiNaC::is_a<GiNaC::symbol>(e.op(0)) || GiNaC::is_a<GiNaC::symbol>(e.op(1)));
  }

 private:
  const std::map<GiNaC::ex, GiNaC::ex, GiNaC::ex_is_less>& named_;  // sin(q1) -> S1
  std::vector<Intermediate> assignments_;
  std::map<GiNaC::ex, GiNaC::ex, GiNaC::ex_is_less> index_;  // value -> its name
};

thread_local Recording* g_recording = nullptr;

Recording& recording() {
  if (g_recording == nullptr) throw std::logic_error("Recorded arithmetic outside a recording");
  return *g_recording;
}

}  // namespace

// A value of the recording: a small expression of symbols and named
// intermediates. Arithmetic is exact (GiNaC folds numbers and drops zeros).
class Recorded {
 public:
  Recorded() = default;
  Recorded(double c) : e_(exact_decimal(c)) {}  // NOLINT: literals in the algorithms
  Recorded(int c) : e_(c) {}                    // NOLINT
  Recorded(const GiNaC::ex& e) : e_(e) {}       // NOLINT
  const GiNaC::ex& ex() const { return e_; }

  Recorded& operator+=(const Recorded& o) { return *this = *this + o; }
  Recorded& operator-=(const Recorded& o) { return *this = *this - o; }
  Recorded& operator*=(const Recorded& o) { return *this = *this * o; }
  Recorded& operator/=(const Recorded& o) { return *this = *this / o; }
  friend Recorded operator+(const Recorded& a, const Recorded& b) { return recording().record(a.e_ + b.e_); }
  friend Recorded operator-(const Recorded& a, const Recorded& b) { return recording().record(a.e_ - b.e_); }
  friend Recorded operator*(const Recorded& a, const Recorded& b) { return recording().record(a.e_ * b.e_); }
  friend Recorded operator/(const Recorded& a, const Recorded& b) { return recording().record(a.e_ / b.e_); }
  friend Recorded operator-(const Recorded& a) { return recording().record(-a.e_); }
  friend Recorded sin(const Recorded& a) { return recording().function(GiNaC::sin(a.e_)); }
  friend Recorded cos(const Recorded& a) { return recording().function(GiNaC::cos(a.e_)); }
  friend bool operator==(const Recorded& a, const Recorded& b) { return (a.e_ - b.e_).is_zero(); }
  friend bool operator!=(const Recorded& a, const Recorded& b) { return !(a == b); }

 private:
  GiNaC::ex e_ = 0;
};

inline const Recorded& conj(const Recorded& x) { return x; }
inline const Recorded& real(const Recorded& x) { return x; }
inline Recorded imag(const Recorded&) { return Recorded(0); }
inline Recorded abs2(const Recorded& x) { return x * x; }

}  // namespace eom

template <>
struct Eigen::NumTraits<eom::Recorded> : eom::ExactScalarTraits<eom::Recorded, 1, 1> {};

namespace eom {

namespace {
// the links' spatial inertias of the recording, exact (set by derive_recursive)
thread_local const std::vector<BodyInertia<Recorded>>* g_inertias = nullptr;
}  // namespace

// Found by argument-dependent lookup from the local-frame algorithms: the
// inertia as m, m c and I about the origin, computed once exactly (m c/m = c
// cancels there, not in the recording).
BodyInertia<Recorded> link_spatial_inertia(const ModelTpl<Recorded>& model, int i) {
  if (g_inertias != nullptr) return (*g_inertias)[static_cast<std::size_t>(i)];
  return BodyInertia<Recorded>::from_com(model.link_mass[static_cast<std::size_t>(i)], model.link_com[static_cast<std::size_t>(i)],
                                         model.link_inertia[static_cast<std::size_t>(i)]);
}

}  // namespace eom

#include "eom/algorithm/local_frame_algorithms.hpp"  // after link_spatial_inertia(Recorded)

namespace eom {
namespace {

GiNaC::ex constant_of(const TrigPoly& p) { return p.constant_part(); }

// the symbolic model's constants as recorded values (no angle appears in them)
ModelTpl<Recorded> recorded_model(const SymModel& m) {
  return m.cast<Recorded>([](const TrigPoly& p) { return Recorded(constant_of(p)); });
}

template <typename Matrix>
ExMatrix to_ex(const Matrix& m) {
  ExMatrix out(static_cast<int>(m.rows()), static_cast<int>(m.cols()));
  for (int r = 0; r < out.rows; ++r)
    for (int c = 0; c < out.cols; ++c) out(r, c) = m(r, c).ex();
  return out;
}

std::size_t leaves(const GiNaC::ex& e) {
  if (e.nops() == 0) return 1;
  std::size_t n = 0;
  for (std::size_t i = 0; i < e.nops(); ++i) n += leaves(e.op(i));
  return n;
}

void uses(const GiNaC::ex& e, std::map<GiNaC::ex, int, GiNaC::ex_is_less>& count,
          const std::map<GiNaC::ex, std::size_t, GiNaC::ex_is_less>& is_intermediate) {
  if (GiNaC::is_a<GiNaC::symbol>(e)) {
    if (is_intermediate.count(e) != 0) ++count[e];
    return;
  }
  for (std::size_t i = 0; i < e.nops(); ++i) uses(e.op(i), count, is_intermediate);
}

// Which of `all` the expressions `roots` need, directly or through others.
std::vector<char> needed_by(const std::vector<Intermediate>& all, const std::vector<const ExMatrix*>& roots) {
  std::map<GiNaC::ex, std::size_t, GiNaC::ex_is_less> index;
  for (std::size_t i = 0; i < all.size(); ++i) index.emplace(all[i].name, i);
  std::vector<char> needed(all.size(), 0);
  std::vector<std::size_t> stack;
  const auto reach = [&](const GiNaC::ex& e) {
    std::map<GiNaC::ex, int, GiNaC::ex_is_less> c;
    uses(e, c, index);
    for (const auto& [s, n] : c) stack.push_back(index.at(s));
  };
  for (const ExMatrix* m : roots)
    for (const GiNaC::ex& e : m->entries) reach(e);
  while (!stack.empty()) {
    const std::size_t i = stack.back();
    stack.pop_back();
    if (needed[i]) continue;
    needed[i] = 1;
    reach(all[i].value);
  }
  return needed;
}

// Drops what no output needs and folds each intermediate used once into its
// user (up to a readable size), so that lines read like t5 = C2*t3 - S2*t4.
void tidy(Equations& eq, std::vector<Intermediate> all) {
  constexpr std::size_t kMaxLeaves = 12;
  std::map<GiNaC::ex, std::size_t, GiNaC::ex_is_less> index;
  for (std::size_t i = 0; i < all.size(); ++i) index.emplace(all[i].name, i);
  std::vector<const ExMatrix*> outputs;
  for (const auto& [name, m] : eq.terms) outputs.push_back(&m);
  const std::vector<char> live = needed_by(all, outputs);
  std::map<GiNaC::ex, int, GiNaC::ex_is_less> count;
  for (std::size_t i = 0; i < all.size(); ++i)
    if (live[i]) uses(all[i].value, count, index);
  for (const auto& [name, m] : eq.terms)
    for (const GiNaC::ex& e : m.entries) uses(e, count, index);
  GiNaC::exmap folded;
  std::vector<Intermediate> kept;
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (!live[i]) continue;
    Intermediate a = all[i];
    if (!folded.empty()) a.value = a.value.subs(folded, GiNaC::subs_options::no_pattern);
    const std::string& n = a.name.get_name();
    const bool named_function = n[0] == 'S' || n[0] == 'C';
    if (!named_function && (Recording::small(a.value) || (count[a.name] == 1 && leaves(a.value) <= kMaxLeaves))) {
      folded[a.name] = a.value;
    } else {
      kept.push_back(a);
    }
  }
  for (auto& [name, m] : eq.terms)
    for (GiNaC::ex& e : m.entries)
      if (!folded.empty()) e = e.subs(folded, GiNaC::subs_options::no_pattern);
  // number what is left in order: t1, t2, ...
  GiNaC::exmap renamed;
  int n = 0;
  for (Intermediate& a : kept) {
    if (!renamed.empty()) a.value = a.value.subs(renamed, GiNaC::subs_options::no_pattern);
    const std::string& name = a.name.get_name();
    if (name[0] == 't') {
      const GiNaC::symbol fresh("t" + std::to_string(++n));
      renamed[a.name] = fresh;
      a.name = fresh;
    }
  }
  for (auto& [name, m] : eq.terms)
    for (GiNaC::ex& e : m.entries)
      if (!renamed.empty()) e = e.subs(renamed, GiNaC::subs_options::no_pattern);
  eq.intermediates = std::move(kept);
}

}  // namespace

OperationCount count_operations(const GiNaC::ex& e) {
  OperationCount c;
  if (GiNaC::is_a<GiNaC::add>(e)) {
    c.additions += static_cast<long>(e.nops()) - 1;
  } else if (GiNaC::is_a<GiNaC::mul>(e)) {
    long factors = 0;
    for (std::size_t i = 0; i < e.nops(); ++i) {
      const GiNaC::ex& f = e.op(i);
      if (GiNaC::is_a<GiNaC::numeric>(f) && (f.is_equal(1) || f.is_equal(-1))) continue;
      ++factors;
    }
    c.multiplications += std::max(0L, factors - 1);
  } else if (GiNaC::is_a<GiNaC::power>(e)) {
    const GiNaC::ex k = e.op(1);
    if (GiNaC::is_a<GiNaC::numeric>(k) && GiNaC::ex_to<GiNaC::numeric>(k).is_integer()) {
      const long p = GiNaC::ex_to<GiNaC::numeric>(k).to_long();
      c.multiplications += std::abs(p) - 1 + (p < 0 ? 1 : 0);
    } else {
      c.functions += 1;  // sqrt and other powers
    }
  } else if (GiNaC::is_a<GiNaC::function>(e)) {
    c.functions += 1;
  }
  for (std::size_t i = 0; i < e.nops(); ++i) {
    if (GiNaC::is_a<GiNaC::power>(e) && i == 1) break;
    c += count_operations(e.op(i));
  }
  return c;
}

OperationCount count_operations(const Equations& eq) {
  OperationCount c;
  for (const Intermediate& a : eq.intermediates) c += count_operations(a.value);
  for (const auto& [name, m] : eq.terms)
    for (const GiNaC::ex& e : m.entries) c += count_operations(e);
  return c;
}

Equations derive_recursive(const SymbolicModel& sm, const std::set<std::string>& only, bool regressor) {
  const SymModel& model = sm.model;
  Equations eq = equations_of(sm);

  // sin q_k and cos q_k are S<k>, C<k>: computed first, named as textbooks do
  std::map<GiNaC::ex, GiNaC::ex, GiNaC::ex_is_less> named;
  std::vector<Intermediate> trig;
  for (int i = 0; i < model.nlink; ++i) {
    if (model.joint_type[static_cast<std::size_t>(i)] != JointType::kRevolute) continue;
    const int k = model.joint_q_index[static_cast<std::size_t>(i)];
    const GiNaC::symbol& q = sm.q[static_cast<std::size_t>(k)];
    const GiNaC::symbol s("S" + std::to_string(k + 1)), c("C" + std::to_string(k + 1));
    named.emplace(GiNaC::sin(q), s);
    named.emplace(GiNaC::cos(q), c);
    trig.push_back({s, GiNaC::sin(q)});
    trig.push_back({c, GiNaC::cos(q)});
  }
  Recording rec(named);
  g_recording = &rec;
  struct Reset {
    ~Reset() {
      g_recording = nullptr;
      g_inertias = nullptr;
    }
  } reset;

  const ModelTpl<Recorded> m = recorded_model(model);
  // each link's m, m c and I about its origin, exactly (symbols stay symbols)
  std::vector<BodyInertia<Recorded>> inertias;
  for (int i = 0; i < model.nlink; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const GiNaC::ex mass = constant_of(model.link_mass[k]);
    GiNaC::ex c[3], I[3][3];
    for (int a = 0; a < 3; ++a) {
      c[a] = constant_of(model.link_com[k][a]);
      for (int b = 0; b < 3; ++b) I[a][b] = constant_of(model.link_inertia[k](a, b));
    }
    BodyInertia<Recorded> body;
    body.mass = Recorded(mass);
    const GiNaC::ex cc = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
    for (int a = 0; a < 3; ++a) {
      body.first_moment[a] = Recorded(GiNaC::normal((mass * c[a]).expand()));
      for (int b = 0; b < 3; ++b) {
        const GiNaC::ex parallel = mass * ((a == b ? cc : GiNaC::ex(0)) - c[a] * c[b]);
        body.rotational(a, b) = Recorded(GiNaC::normal((I[a][b] + parallel).expand()));
      }
    }
    inertias.push_back(body);
  }
  g_inertias = &inertias;
  VecX<Recorded> q(model.nq), qd(model.nv), qdd(model.nv), zero(model.nv);
  for (int k = 0; k < model.nq; ++k) q[k] = Recorded(sm.q[static_cast<std::size_t>(k)]);
  for (int k = 0; k < model.nv; ++k) {
    qd[k] = Recorded(sm.qd[static_cast<std::size_t>(k)]);
    zero[k] = Recorded(0);
  }
  const auto wanted = [&](const std::string& t) { return only.empty() ? t != "tau" : only.count(t) != 0; };
  const auto add = [&](const std::string& name, const std::string& description, ExMatrix value) {
    eq.order.push_back(name);
    eq.descriptions[name] = description;
    eq.terms[name] = std::move(value);
  };
  const auto accelerations = [&] {
    for (int k = 0; k < model.nv; ++k) {
      eq.qdd.push_back(GiNaC::symbol(model.coordinate_name[static_cast<std::size_t>(k)] + "ddot"));
      qdd[k] = Recorded(eq.qdd.back());
    }
  };
  if (regressor) {
    accelerations();
    DataTpl<Recorded> data(m);
    MatX<Recorded> Y;
    compute_regressor(m, data, q, qd, qdd, Y);
    add("Y", "regressor: tau = Y(q, qd, qdd) pi", to_ex(Y));
    add_inertial_parameters(sm, eq);
  } else {
    if (wanted("D")) add("D", "mass matrix", to_ex(local::mass_matrix(m, q)));
    if (wanted("Cqd")) add("Cqd", "C(q, qd) qd", to_ex(local::inverse_dynamics(m, q, qd, nullptr, false)));
    if (wanted("G")) add("G", "gravity vector dU/dq", to_ex(local::inverse_dynamics(m, q, zero, nullptr, true)));
    if (wanted("B")) add("B", "input matrix (d q_act / d q)^T", to_ex(m.input_matrix));
    if (wanted("tau")) {
      accelerations();
      const VecX<Recorded> a = qdd;
      add("tau", "inverse dynamics D(q) qdd + C(q, qd) qd + G(q), by Newton-Euler",
          to_ex(local::inverse_dynamics(m, q, qd, &a, true)));
    }
  }
  std::vector<Intermediate> all = trig;
  all.insert(all.end(), rec.assignments().begin(), rec.assignments().end());
  tidy(eq, std::move(all));
  eq.operations = count_operations(eq);
  return eq;
}

std::vector<std::size_t> Equations::intermediates_of(const std::string& term) const {
  const std::vector<char> needed = needed_by(intermediates, {&terms.at(term)});
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < intermediates.size(); ++i)
    if (needed[i]) out.push_back(i);
  return out;
}

}  // namespace eom

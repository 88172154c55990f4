// Contacts: points on links that a constraint can hold still (a foot on the
// ground), and the relabelling of coordinates when the stance leg changes.
// Plain data on the Model, like MuJoCo's sites; the algorithms that use them
// are in algorithm/contact.hpp, constrained_dynamics.hpp and impact.hpp.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace eom {

enum class ContactType {
  kPoint,        // the point's position in the world is held: 3 rows (x, y, z)
  kPlanarPoint,  // in the x-y plane of a planar model: 2 rows (x, y)
};

/// The number of constraint rows a contact of this type adds.
constexpr int contact_dim(ContactType type) { return type == ContactType::kPoint ? 3 : 2; }

/// The contact type's name as model files write it ("point", "planar_point").
const char* contact_type_name(ContactType type);

/// A set of the model's contacts (indices into Model::contact_name), as bits:
/// copying or testing it never allocates. A model has at most 64 contacts.
class ContactSet {
 public:
  static constexpr int kMaxContacts = 64;
  ContactSet() = default;
  ContactSet(std::initializer_list<int> contacts) {
    for (int c : contacts) insert(c);
  }
  void insert(int c) { bits_ |= bit(c); }
  void erase(int c) { bits_ &= ~bit(c); }
  bool contains(int c) const { return c >= 0 && c < kMaxContacts && (bits_ & bit(c)) != 0; }
  bool empty() const { return bits_ == 0; }
  int size() const { return __builtin_popcountll(bits_); }
  ContactSet operator|(ContactSet o) const { return from_bits(bits_ | o.bits_); }
  ContactSet operator&(ContactSet o) const { return from_bits(bits_ & o.bits_); }
  bool operator==(ContactSet o) const { return bits_ == o.bits_; }
  bool operator!=(ContactSet o) const { return bits_ != o.bits_; }
  std::uint64_t bits() const { return bits_; }
  static ContactSet from_bits(std::uint64_t b) {
    ContactSet s;
    s.bits_ = b;
    return s;
  }

 private:
  static std::uint64_t bit(int c) { return c >= 0 && c < kMaxContacts ? std::uint64_t{1} << c : 0; }
  std::uint64_t bits_ = 0;
};

/// An affine map of the coordinates, q+ = A q + b, with its action on the
/// velocities v+ = A_v v (the relabelling of a biped's legs at impact).
/// Empty when the model has none.
struct RelabelMap {
  Eigen::MatrixXd A;    // (nq x nq)
  Eigen::VectorXd b;    // (nq)
  Eigen::MatrixXd A_v;  // (nv x nv)
  bool empty() const { return A.size() == 0; }
};

}  // namespace eom

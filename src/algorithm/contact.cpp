#include "eom/algorithm/detail/contact_impl.hpp"

namespace eom {
EOM_INSTANTIATE_CONTACT(double)

namespace detail {
void check_contacts(const char* function, const Model& model, const Data& data, ContactSet set) {
  if (data.contact_J.rows() != model.ncontact_row) {
    throw ArgumentError(std::string(function) + ": data has " + std::to_string(data.contact_J.rows()) +
                        " contact rows, the model " + std::to_string(model.ncontact_row) +
                        ": make Data again after adding contacts");
  }
  if (model.ncontact < ContactSet::kMaxContacts && (set.bits() >> model.ncontact) != 0) {
    throw ArgumentError(std::string(function) + ": the contact set names a contact beyond model.ncontact = " +
                        std::to_string(model.ncontact));
  }
}
}  // namespace detail
}  // namespace eom

#include "eom/algorithm/detail/contact_impl.hpp"

namespace eom {
EOM_INSTANTIATE_CONTACT(double)
}  // namespace eom

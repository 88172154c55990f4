#include "eom/model/detail/data_impl.hpp"

namespace eom {
template struct DataTpl<double>;
}  // namespace eom

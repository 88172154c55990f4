#include "eom/model/detail/model_impl.hpp"

namespace eom {
template struct ModelTpl<double>;
}  // namespace eom

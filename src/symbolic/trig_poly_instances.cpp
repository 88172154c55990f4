// The model, its data and every algorithm, instantiated for the symbolic
// scalar TrigPoly. Here, not beside the double instantiations, so that the
// numeric library (eom::dynamics) needs neither GiNaC nor CLN.
#include "eom/algorithm/detail/contact_impl.hpp"
#include "eom/algorithm/detail/coriolis_impl.hpp"
#include "eom/algorithm/detail/energy_impl.hpp"
#include "eom/algorithm/detail/gravity_impl.hpp"
#include "eom/algorithm/detail/jacobian_impl.hpp"
#include "eom/algorithm/detail/kinematics_impl.hpp"
#include "eom/algorithm/detail/mass_matrix_impl.hpp"
#include "eom/algorithm/detail/regressor_impl.hpp"
#include "eom/algorithm/detail/rnea_impl.hpp"
#include "eom/model/detail/data_impl.hpp"
#include "eom/model/detail/model_impl.hpp"
#include "eom/symbolic/trig_poly.hpp"

namespace eom {
template struct ModelTpl<TrigPoly>;
template struct DataTpl<TrigPoly>;
EOM_INSTANTIATE_CONTACT(TrigPoly)
EOM_INSTANTIATE_CORIOLIS(TrigPoly)
EOM_INSTANTIATE_ENERGY(TrigPoly)
EOM_INSTANTIATE_GRAVITY(TrigPoly)
EOM_INSTANTIATE_JACOBIAN(TrigPoly)
EOM_INSTANTIATE_KINEMATICS(TrigPoly)
EOM_INSTANTIATE_MASS_MATRIX(TrigPoly)
EOM_INSTANTIATE_REGRESSOR(TrigPoly)
EOM_INSTANTIATE_RNEA(TrigPoly)
}  // namespace eom

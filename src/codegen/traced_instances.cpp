// The data and the world-frame algorithms `eom codegen` traces directly (the
// dynamics' partials, the contacts' dynamics and impacts), instantiated for
// the recording scalar Traced.
#include "eom/algorithm/detail/constrained_dynamics_derivatives_impl.hpp"
#include "eom/algorithm/detail/constrained_dynamics_impl.hpp"
#include "eom/algorithm/detail/derivatives_impl.hpp"
#include "eom/algorithm/detail/forward_dynamics_derivatives_impl.hpp"
#include "eom/algorithm/detail/impact_derivatives_impl.hpp"
#include "eom/algorithm/detail/impact_impl.hpp"
#include "eom/algorithm/detail/kinematics_impl.hpp"
#include "eom/codegen/traced.hpp"
#include "eom/model/detail/data_impl.hpp"

namespace eom {
template struct DataTpl<Traced>;
EOM_INSTANTIATE_KINEMATICS(Traced)
EOM_INSTANTIATE_DERIVATIVES(Traced)
EOM_INSTANTIATE_FORWARD_DYNAMICS_DERIVATIVES(Traced)
EOM_INSTANTIATE_CONTACT(Traced)
EOM_INSTANTIATE_CONSTRAINED_DYNAMICS(Traced)
EOM_INSTANTIATE_IMPACT(Traced)
EOM_INSTANTIATE_CONSTRAINED_DYNAMICS_DERIVATIVES(Traced)
EOM_INSTANTIATE_IMPACT_DERIVATIVES(Traced)
}  // namespace eom

// Loads a URDF with the numeric library alone, in C++17: floating base,
// lumped fixed links, warnings, a joint found by name; prints the total mass
// (D(0,0) with a floating base) and where joint "j2" sits in q and v.
#include <eom/eom.hpp>

#include <cstdio>

int main(int argc, char** argv) {
  if (argc < 2) return 1;
  eom::LoadOptions options;
  options.floating_base = true;
  std::vector<std::string> warnings;
  const eom::Model model = eom::load_urdf(argv[1], options, &warnings);
  eom::Data data(model);
  const Eigen::VectorXd q = eom::neutral_configuration(model);
  const eom::JointRef j2 = model.joint("j2");
  std::printf("%.4f %d %d %d %d %zu\n", eom::compute_mass_matrix(model, data, q)(0, 0), j2.q_index, j2.nq, j2.v_index,
              j2.nv, warnings.size());
  return 0;
}

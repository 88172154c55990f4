// Loads a model through the installed library and prints D(0,0) of the biped.
#include <eom/eom.hpp>
#include <eom/files/load_model.hpp>  // model files (YAML): eom::eom

#include <cstdio>

int main(int argc, char** argv) {
  if (argc < 2) return 1;
  const eom::Model model = eom::load_model(argv[1]);
  eom::Data data(model);
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nq);
  std::printf("%.4f\n", eom::compute_mass_matrix(model, data, q)(0, 0));
  return 0;
}

// Replays every input a fuzzer once crashed on (fuzz/regressions/<target>/):
// each must now end in a documented input error or succeed.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "eom/eom.hpp"
#include "eom/files/load_model.hpp"
#include "eom/symbolic/expression.hpp"
#include "eom/files/hybrid_file.hpp"
#include "../../fuzz/compiled_case.hpp"
#include "../../fuzz/hybrid_case.hpp"
#include "eom/io/urdf.hpp"
#include "eom/files/yaml.hpp"

namespace eom {
namespace {

void run_target(const std::string& target, const std::string& text) {
  try {
    if (target == "expression") {
      const GiNaC::symbol x("x");
      expression_value_at(parse_expression(text, {{"x", x}}), x == 2);
    } else if (target == "yaml") {
      build_model(read_model_yaml_string(text, "fuzz.yaml"));
    } else if (target == "hybrid") {
      // beside the example models it names, as the fuzz target writes it
      const std::filesystem::path dir = std::filesystem::temp_directory_path() / "eom_fuzz_regressions_hybrid";
      std::filesystem::create_directories(dir);
      for (const char* model : {"compass_biped.yaml", "three_link.yaml", "five_link_biped.yaml"}) {
        std::filesystem::copy_file(std::filesystem::path(EOM_SOURCE_DIR) / "examples" / model, dir / model,
                                   std::filesystem::copy_options::overwrite_existing);
      }
      const std::filesystem::path rabbit = std::filesystem::path(EOM_ROBOTS_DIR) / "rabbit.urdf";
      if (std::filesystem::exists(rabbit)) std::filesystem::copy_file(rabbit, dir / "rabbit.urdf", std::filesystem::copy_options::overwrite_existing);
      const std::string path = (dir / "fuzz_hybrid.yaml").string();
      std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
      fuzz::run_hybrid_case(path);
    } else if (target == "compiled") {
      fuzz::run_compiled_case(text);
    } else if (target == "urdf") {
      std::vector<std::string> warnings;
      build_model(read_model_urdf_string(text, "fuzz.urdf", &warnings), {}, &warnings);
    }
  } catch (const InputError&) {
  } catch (const ExpressionError&) {
  }
}

TEST(FuzzRegressions, EveryKeptInputIsHandled) {
  const std::filesystem::path root = std::filesystem::path(EOM_SOURCE_DIR) / "fuzz" / "regressions";
  int count = 0;
  for (const char* target : {"expression", "yaml", "urdf", "hybrid", "compiled"}) {
    if (!std::filesystem::exists(root / target)) continue;
    for (const auto& entry : std::filesystem::directory_iterator(root / target)) {
      std::ifstream in(entry.path(), std::ios::binary);
      std::stringstream s;
      s << in.rdbuf();
      SCOPED_TRACE(entry.path().string());
      EXPECT_NO_THROW(run_target(target, s.str()));
      ++count;
    }
  }
  EXPECT_GE(count, 1);
}

TEST(FuzzRegressions, HugeExponentIsAnErrorAtItsColumn) {
  try {
    parse_expression("2 + 1e88888888", {});
    FAIL();
  } catch (const ExpressionError& e) {
    EXPECT_EQ(e.column(), 5);
    EXPECT_NE(std::string(e.what()).find("out of range"), std::string::npos);
  }
}

TEST(FuzzRegressions, HugePowerIsAnError) {
  EXPECT_THROW(parse_expression("2^94734369833440", {}), ExpressionError);
  // an exact rational power GiNaC computes in full once x is 2: a cap error, not bad_alloc (fuzzer)
  const GiNaC::symbol x("x");
  EXPECT_THROW(expression_value_at(parse_expression("x^(-880.225580*38388888888888)", {{"x", x}}), x == 2), ExpressionError);
  // 0^-(2^45) once x is 2: GiNaC's pole_error becomes an ExpressionError
  EXPECT_THROW(expression_value_at(parse_expression("pi*0^-x^45", {{"x", x}}), x == 2), ExpressionError);
  EXPECT_DOUBLE_EQ(expression_value(parse_expression("2^10", {})), 1024);
}

}  // namespace
}  // namespace eom

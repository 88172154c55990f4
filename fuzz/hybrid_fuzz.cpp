// Fuzzes the hybrid system reader (domains, controllers with their compiled
// expressions, guards, resets, impact invariance, checks), a short
// simulation of what it read and a short gait search (hybrid_case.hpp). The input is written beside copies of three example models, so
// that `model: compass_biped.yaml`, `three_link.yaml` or `five_link_biped.yaml` resolve, and of
// RABBIT's URDF (`model: rabbit.urdf`: a base, contacts and a relabel map in the hybrid file) where
// ../shared/robots has it.
#include <filesystem>
#include <fstream>

#include "fuzz_target.hpp"
#include "hybrid_case.hpp"

namespace {

std::filesystem::path folder() {
  static const std::filesystem::path dir = [] {
    std::string pattern = (std::filesystem::temp_directory_path() / "eom_fuzz_hybrid_XXXXXX").string();
    const std::filesystem::path d(mkdtemp(pattern.data()));
    for (const char* model : {"compass_biped.yaml", "three_link.yaml", "five_link_biped.yaml"}) {
      std::filesystem::copy_file(std::filesystem::path(EOM_SOURCE_DIR) / "examples" / model, d / model);
    }
    const std::filesystem::path rabbit = std::filesystem::path(EOM_ROBOTS_DIR) / "rabbit.urdf";
    if (std::filesystem::exists(rabbit)) std::filesystem::copy_file(rabbit, d / "rabbit.urdf");
    return d;
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = (folder() / "fuzz_hybrid.yaml").string();
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  try {
    eom::fuzz::run_hybrid_case(path);
  }
  EOM_FUZZ_ALLOWED_ERRORS
  return 0;
}

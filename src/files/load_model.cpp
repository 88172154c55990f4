// A model file by its extension: YAML model files through their spec, URDF
// through the numeric reader (numbers as written) or its spec (closed forms).
#include "eom/files/load_model.hpp"

#include <sys/stat.h>

#include "eom/files/yaml.hpp"
#include "eom/io/text_file.hpp"

namespace eom {

ModelSpec read_model_spec(const std::string& path, std::vector<std::string>* warnings, const ExactOptions& exact) {
  struct stat info {};
  if (::stat(path.c_str(), &info) == 0 && S_ISDIR(info.st_mode)) {
    throw InputError({path, 0}, "is a directory, not a model file");
  }
  if (has_extension(path, ".yaml") || has_extension(path, ".yml")) return read_model_yaml(path);
  if (has_extension(path, ".urdf")) return read_model_urdf(path, warnings, exact);
  throw InputError({path, 0}, "unknown model file type (expected .yaml, .yml or .urdf)");
}

Model load_model(const std::string& path, const LoadOptions& options, std::vector<std::string>* warnings) {
  std::vector<std::string> local;
  std::vector<std::string>* w = warnings != nullptr ? warnings : &local;
  if (has_extension(path, ".urdf")) return load_urdf(path, options, w);
  const ModelSpec spec = read_model_spec(path, w);
  return load_description(describe_model(spec, options.parameters), options, w);
}

Model load_model(const std::string& path, const ParameterValues& overrides) {
  return build_model(read_model_spec(path), overrides);
}

}  // namespace eom

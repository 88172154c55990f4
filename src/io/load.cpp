#include "eom/io/load.hpp"

#include "eom/io/urdf.hpp"
#include "eom/model/lump_fixed_links.hpp"

namespace eom {

Model load_description(ModelDescription description, const LoadOptions& options, std::vector<std::string>* warnings) {
  if (options.strict) description.degenerate_inertia_is_warning = false;
  if (options.floating_base) add_floating_base(description);
  const Model model = build_model(description, warnings);
  return options.lump_fixed_links ? lump_fixed_links(model) : model;
}

Model load_urdf(const std::string& path, const LoadOptions& options, std::vector<std::string>* warnings) {
  if (!options.parameters.empty()) {
    throw InputError({path, 0}, "a URDF has no parameters to set ('" + options.parameters.begin()->first + "')");
  }
  return load_description(read_urdf(path, warnings), options, warnings);
}

}  // namespace eom

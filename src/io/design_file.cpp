#include "io/design_file.hpp"

#include <filesystem>

#include "io/files.hpp"
#include "model/errors.hpp"

namespace gts {

DesignFile parse_design_text(const std::string& text, const std::string& source,
                             const std::string& base_dir) {
  const YNode root = load_yaml_text(text, source);
  if (!root.is_map()) root.fail("a design file is a mapping with a controller: block");
  root.check_keys(
      {"name", "description", "plant", "controller", "initial_state", "reference", "tune"});
  DesignFile d;
  d.source = source;
  d.name = std::filesystem::path(source).stem().string();
  root.get("name", d.name);
  if (!root.has("controller")) root.fail("missing required block 'controller'");
  d.controller = parse_controller(root.child("controller"));
  if (root.has("plant")) d.plant = parse_plant(root.child("plant"));
  if (root.has("initial_state")) d.x0 = parse_initial_state(root.child("initial_state"));
  if (root.has("reference")) d.reference = parse_reference(root.child("reference"), base_dir);
  if (root.has("tune") && !root.child("tune").is_map())
    root.child("tune").fail("expected a mapping (free-form record of the tuning run)");
  return d;
}

DesignFile load_design(const std::string& path) {
  const std::string text = read_text_file(path, "design file");
  const std::string dir = std::filesystem::path(path).parent_path().string();
  return parse_design_text(text, path, dir.empty() ? "." : dir);
}

}  // namespace gts

#pragma once
// Strict YAML reading: every mapping's keys are checked against an allowed list, every
// value's type is checked, and each error names the file, the key path, the line and
// the offending value (InputError → CLI exit code 2).
#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

namespace gts {

// A YAML node with its key path and file, for messages.
struct YNode {
  YAML::Node node;
  std::string file;  // "problem.yaml" or "<embedded:name>"
  std::string path;  // "controller.poles[2]"

  YNode child(const std::string& key) const;  // may be undefined (check .defined())
  YNode at(size_t i) const;
  bool defined() const { return node.IsDefined() && !node.IsNull(); }
  bool has(const std::string& key) const;
  bool is_map() const { return node.IsMap(); }
  bool is_seq() const { return node.IsSequence(); }
  size_t size() const { return node.size(); }
  int line() const;  // 1-based line or 0

  [[noreturn]] void fail(const std::string& msg) const;  // "<file>:<line>: <path>: msg"

  // Rejects keys not in `allowed` (message lists the allowed keys). Node must be a map.
  void check_keys(std::initializer_list<const char*> allowed) const;
  void check_keys(const std::vector<std::string>& allowed) const;

  // The text of a mapping key of this node; fails (InputError) when it is not a scalar.
  std::string key_name(const YAML::Node& key) const;

  double as_double() const;  // finite number required
  long as_long() const;
  bool as_bool() const;
  std::string as_string() const;
  std::vector<double> as_double_list() const;

  // Optional fields: leave `out` unchanged when the key is absent.
  void get(const std::string& key, double& out) const;
  void get(const std::string& key, long& out) const;
  void get(const std::string& key, int& out) const;
  void get(const std::string& key, bool& out) const;
  void get(const std::string& key, std::string& out) const;
  double require_double(const std::string& key) const;
};

// Rejects (InputError naming file, line and key path) a tree with a non-scalar mapping key
// or nested deeper than 64 levels. load_yaml_text calls it; so must code that adds to a tree.
void check_yaml_tree(const YNode& root);

// The problem's name: its `name:` key, else `file_stem`. It names the default output folder
// (results/<command>/<name>), so it must be a plain folder name — letters, digits, '_', '-',
// '.', not "." or ".." — or InputError (no `name: ../../x` writing outside results/).
std::string problem_name(const YNode& root, const std::string& file_stem);

// Parses YAML text; syntax errors become InputError naming file, line and column.
YNode load_yaml_text(const std::string& text, const std::string& file);
YNode load_yaml_file(const std::string& path);

// Applies `--set key.path=value` overrides (value parsed as YAML, so lists work:
// controller.poles=[-2,-2,-3,-3]). Intermediate maps are created as needed.
void apply_override(YAML::Node& root, const std::string& assignment);

}  // namespace gts

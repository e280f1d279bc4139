#include "io/yaml_util.hpp"

#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>

#include "model/errors.hpp"

namespace gts {

namespace {
std::string join_path(const std::string& a, const std::string& b) {
  return a.empty() ? b : a + "." + b;
}
std::string scalar_text(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a mapping";
  return "nothing";
}
}  // namespace

YNode YNode::child(const std::string& key) const {
  YNode c{YAML::Node(), file, join_path(path, key)};
  if (node.IsMap()) {
    const YAML::Node v = node[key];
    if (v) c.node = v;
  }
  return c;
}

YNode YNode::at(size_t i) const {
  return YNode{node[i], file, path + "[" + std::to_string(i) + "]"};
}

bool YNode::has(const std::string& key) const {
  return node.IsMap() && node[key] && !node[key].IsNull();
}

int YNode::line() const {
  if (!node.IsDefined()) return 0;
  return node.Mark().line >= 0 ? node.Mark().line + 1 : 0;
}

void YNode::fail(const std::string& msg) const {
  std::ostringstream os;
  os << file;
  if (line() > 0) os << ":" << line();
  os << ": " << (path.empty() ? "(top level)" : path) << ": " << msg;
  throw InputError(os.str());
}

std::string YNode::key_name(const YAML::Node& key) const {
  if (!key.IsScalar())
    YNode{key, file, path}.fail("a key must be a plain name, not a list or mapping");
  return key.Scalar();
}

void YNode::check_keys(const std::vector<std::string>& allowed) const {
  if (!node.IsMap()) fail("expected a mapping of keys, got " + scalar_text(node));
  for (const auto& kv : node) {
    const std::string k = key_name(kv.first);
    bool ok = false;
    for (const auto& a : allowed) ok = ok || a == k;
    if (!ok) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      YNode bad{kv.first, file, join_path(path, k)};
      bad.fail("unknown key '" + k + "' (allowed here: " + list + ")");
    }
  }
}

void YNode::check_keys(std::initializer_list<const char*> allowed) const {
  std::vector<std::string> v;
  for (const char* a : allowed) v.emplace_back(a);
  check_keys(v);
}

double YNode::as_double() const {
  if (!node.IsScalar()) fail("expected a number, got " + scalar_text(node));
  const std::string s = node.Scalar();
  double v = 0;
  std::istringstream is(s);
  is >> v;
  const bool special = s == ".inf" || s == "inf" || s == ".nan" || s == "nan" || s == "-.inf";
  if (special) fail("expected a finite number, got '" + s + "'");
  if (is.fail() || !is.eof()) {
    // yaml-cpp also accepts forms like 1e-3; fall back to its converter.
    try {
      v = node.as<double>();
    } catch (const YAML::Exception&) {
      fail("expected a number, got '" + s + "'");
    }
  }
  if (!std::isfinite(v)) fail("expected a finite number, got '" + s + "'");
  return v;
}

long YNode::as_long() const {
  const double v = as_double();
  if (v != std::floor(v) || std::abs(v) > 9e15)
    fail("expected an integer, got " + scalar_text(node));
  return long(v);
}

bool YNode::as_bool() const {
  if (!node.IsScalar()) fail("expected true or false, got " + scalar_text(node));
  try {
    return node.as<bool>();
  } catch (const YAML::Exception&) {
    fail("expected true or false, got '" + node.Scalar() + "'");
  }
}

std::string YNode::as_string() const {
  if (!node.IsScalar()) fail("expected a string, got " + scalar_text(node));
  return node.Scalar();
}

std::vector<double> YNode::as_double_list() const {
  if (!node.IsSequence()) fail("expected a list of numbers, got " + scalar_text(node));
  std::vector<double> v;
  for (size_t i = 0; i < node.size(); ++i) v.push_back(at(i).as_double());
  return v;
}

void YNode::get(const std::string& key, double& out) const {
  if (has(key)) out = child(key).as_double();
}
void YNode::get(const std::string& key, long& out) const {
  if (has(key)) out = child(key).as_long();
}
void YNode::get(const std::string& key, int& out) const {
  if (has(key)) out = int(child(key).as_long());
}
void YNode::get(const std::string& key, bool& out) const {
  if (has(key)) out = child(key).as_bool();
}
void YNode::get(const std::string& key, std::string& out) const {
  if (has(key)) out = child(key).as_string();
}
double YNode::require_double(const std::string& key) const {
  if (!has(key)) fail("missing required key '" + key + "'");
  return child(key).as_double();
}

namespace {

// Every mapping key of the tree is a plain scalar (a problem file names its keys; `? [a, b]`
// would reach yaml-cpp's string conversion as an internal error), and the nesting is
// shallow enough for the recursive walks of the parsers.
void check_tree(const YAML::Node& n, const std::string& file, const std::string& path, int depth) {
  constexpr int kMaxDepth = 64;
  const YNode here{n, file, path};
  if (depth > kMaxDepth) here.fail("nested deeper than " + std::to_string(kMaxDepth) + " levels");
  if (n.IsMap()) {
    for (const auto& kv : n) {
      if (!kv.first.IsScalar())
        YNode{kv.first, file, path}.fail(std::string("a key must be a plain name, got a ") +
                                         (kv.first.IsSequence() ? "list"
                                          : kv.first.IsMap()    ? "mapping"
                                                                : "null") +
                                         " as key");
      check_tree(kv.second, file, join_path(path, kv.first.Scalar()), depth + 1);
    }
  } else if (n.IsSequence()) {
    for (size_t i = 0; i < n.size(); ++i)
      check_tree(n[i], file, path + "[" + std::to_string(i) + "]", depth + 1);
  }
}

}  // namespace

std::string problem_name(const YNode& root, const std::string& file_stem) {
  const std::string name = root.has("name") ? root.child("name").as_string() : file_stem;
  bool ok = !name.empty() && name != "." && name != "..";
  for (char c : name)
    ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.');
  if (!ok)
    (root.has("name") ? root.child("name") : root)
        .fail("problem name '" + name +
              "' is not usable as a folder name (letters, digits, '_', '-', '.' only)");
  return name;
}

void check_yaml_tree(const YNode& root) { check_tree(root.node, root.file, root.path, 0); }

YNode load_yaml_text(const std::string& text, const std::string& file) {
  YAML::Node n;
  try {
    n = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    std::ostringstream os;
    os << file << ":" << e.mark.line + 1 << ":" << e.mark.column + 1
       << ": YAML syntax error: " << e.msg;
    throw InputError(os.str());
  } catch (const YAML::Exception& e) {
    throw InputError(file + ": cannot read the YAML: " + e.msg);
  }
  YNode root{n, file, ""};
  check_yaml_tree(root);
  return root;
}

YNode load_yaml_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open problem file");
  std::stringstream ss;
  ss << in.rdbuf();
  return load_yaml_text(ss.str(), path);
}

void apply_override(YAML::Node& root, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set '" + assignment + "': expected key.path=value");
  const std::string path = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  YAML::Node value;
  try {
    value = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError("--set '" + assignment + "': value is not valid YAML: " + e.msg);
  }
  std::vector<std::string> keys;
  std::stringstream ss(path);
  for (std::string k; std::getline(ss, k, '.');) {
    if (k.empty()) throw InputError("--set '" + assignment + "': empty key in path");
    keys.push_back(k);
  }
  if (!root.IsMap()) root = YAML::Node(YAML::NodeType::Map);
  // yaml-cpp nodes are handles: walk with reset() to descend without copying.
  YAML::Node cur;
  cur.reset(root);
  for (size_t i = 0; i + 1 < keys.size(); ++i) {
    if (!cur[keys[i]] || !cur[keys[i]].IsMap()) {
      if (cur[keys[i]] && !cur[keys[i]].IsNull() && !cur[keys[i]].IsMap())
        throw InputError("--set '" + assignment + "': '" + keys[i] + "' is not a mapping");
      cur[keys[i]] = YAML::Node(YAML::NodeType::Map);
    }
    YAML::Node next = cur[keys[i]];
    cur.reset(next);
  }
  cur[keys.back()] = value;
}

}  // namespace gts

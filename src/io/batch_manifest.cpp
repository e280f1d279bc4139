#include "io/batch_manifest.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

#include "io/files.hpp"
#include "io/yaml_util.hpp"

namespace gts {

namespace fs = std::filesystem;

const std::vector<std::string>& batch_commands() {
  static const std::vector<std::string> c{"identify", "reproduce", "simulate", "tune", "verify"};
  return c;
}

namespace {

bool known_command(const std::string& c) {
  const auto& cs = batch_commands();
  return std::find(cs.begin(), cs.end(), c) != cs.end();
}

std::string command_list() {
  std::string s;
  for (const auto& c : batch_commands()) s += (s.empty() ? "" : ", ") + c;
  return s;
}

// A list of scalars as command-line words; --out (and --out=...) is the batch's to set.
std::vector<std::string> words(const YNode& n) {
  if (!n.is_seq()) n.fail("expected a list of command-line arguments, e.g. [--log, a.csv]");
  std::vector<std::string> w;
  for (size_t i = 0; i < n.size(); ++i) {
    const YNode a = n.at(i);
    if (!a.node.IsScalar()) a.fail("expected a scalar (one command-line argument)");
    const std::string s = a.node.Scalar();
    if (s == "--out" || s.rfind("--out=", 0) == 0)
      a.fail("'" + s + "': the batch sets each job's --out (<out>/<job name>)");
    w.push_back(s);
  }
  return w;
}

}  // namespace

BatchManifest parse_batch_manifest(const std::string& text, const std::string& source) {
  const YNode root = load_yaml_text(text, source);
  if (!root.is_map()) root.fail("a batch manifest is a mapping with a jobs: list");
  root.check_keys({"name", "out", "defaults", "jobs"});
  BatchManifest m;
  m.source = source;
  m.name = problem_name(root, fs::path(source).stem().string());
  const fs::path dir = fs::path(source).parent_path();
  m.folder = dir.empty() ? "." : dir.string();
  m.out = "results/batch/" + m.name;
  root.get("out", m.out);
  if (m.out.empty()) root.child("out").fail("must not be empty");
  std::map<std::string, std::vector<std::string>> defaults;
  if (root.has("defaults")) {
    const YNode d = root.child("defaults");
    if (!d.is_map()) d.fail("expected a mapping command: [args...]");
    for (const auto& kv : d.node) {
      const std::string c = d.key_name(kv.first);
      const YNode v = d.child(c);
      if (!known_command(c)) v.fail("unknown command (commands: " + command_list() + ")");
      defaults[c] = words(v);
    }
  }
  const YNode jobs = root.child("jobs");
  if (!jobs.defined()) root.fail("jobs: missing (a list of {name, command, args})");
  if (!jobs.is_seq() || jobs.size() == 0) jobs.fail("expected a non-empty list of jobs");
  std::set<std::string> names;
  for (size_t i = 0; i < jobs.size(); ++i) {
    const YNode j = jobs.at(i);
    if (!j.is_map()) j.fail("expected a mapping {name, command, args}");
    j.check_keys({"name", "command", "args"});
    BatchJob b;
    if (!j.has("name")) j.fail("name: missing (the job's folder)");
    b.name = problem_name(j, "");
    if (!names.insert(b.name).second) j.child("name").fail("'" + b.name + "' names two jobs");
    if (!j.has("command")) j.fail("command: missing (" + command_list() + ")");
    b.command = j.child("command").as_string();
    if (!known_command(b.command))
      j.child("command").fail("'" + b.command + "': unknown command (commands: " + command_list() +
                              ")");
    b.args = defaults[b.command];
    if (j.has("args")) {
      const std::vector<std::string> own = words(j.child("args"));
      b.args.insert(b.args.end(), own.begin(), own.end());
    }
    m.jobs.push_back(std::move(b));
  }
  return m;
}

BatchManifest load_batch_manifest(const std::string& path) {
  return parse_batch_manifest(read_text_file(path, "batch manifest"), path);
}

}  // namespace gts

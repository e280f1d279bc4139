#pragma once
// The manifest of `gts batch` (cli/cmd_batch.cpp): a list of gts jobs — logs of a fleet to
// identify against their plants, designs to verify, a large Monte Carlo — each run as the
// command line `gts <command> <args...> --out <out>/<name>` would, from the manifest's folder.
//
//   name: fleet                    # optional: the file's stem; names results/batch/<name>
//   out: results/batch/fleet       # optional (relative to the manifest's folder)
//   defaults:                      # optional: arguments every job of a command gets first
//     identify: [--plant, known.yaml, --free, "k_l,k_r,alpha_l,alpha_r", --no-plots]
//   jobs:
//     - {name: axis_01, command: identify, args: [--log, logs/axis_01.csv]}
//     - {name: design_a, command: verify, args: [--design, a.yaml, --scenarios, 100]}
//
// Strict like every gts file: unknown keys, a job name that is not a plain folder name or
// repeats, an unknown command (or batch itself), an --out among the args (the batch sets
// it) — InputError naming the file, line and key.
#include <string>
#include <vector>

namespace gts {

struct BatchJob {
  std::string name;               // the job's folder under the batch's out folder
  std::string command;            // simulate, reproduce, tune, identify or verify
  std::vector<std::string> args;  // the defaults of its command, then its own args
};

struct BatchManifest {
  std::string source;  // the manifest's path (messages)
  std::string name;
  std::string folder;  // the manifest's folder: jobs run there (relative paths in args)
  std::string out;     // the batch's folder, relative to `folder` or absolute
  std::vector<BatchJob> jobs;
};

// The commands a batch job may run.
const std::vector<std::string>& batch_commands();

BatchManifest parse_batch_manifest(const std::string& text, const std::string& source);
BatchManifest load_batch_manifest(const std::string& path);

}  // namespace gts

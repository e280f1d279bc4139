// io/output_folder.hpp: a folder holds one run's files; files of the previous run that a run
// did not write go, files gts did not write stay; an interrupted commit (journal left by a
// kill) is completed by the next OutputFolder; dead runs' staging and *.tmp.<pid> go.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "io/files.hpp"
#include "io/output_folder.hpp"
#include "model/errors.hpp"
#include "support/cli_run.hpp"

using namespace gts;
using gts::test::ScratchDir;
using gts::test::slurp;
namespace fs = std::filesystem;

namespace {
// A pid that is not running: the largest allowed plus one is never handed out.
constexpr long kDeadPid = 4194305;
}  // namespace

TEST_CASE("OutputFolder: commit replaces the previous run's files, leaves foreign ones",
          "[io][output_folder]") {
  ScratchDir s("outfolder");
  const fs::path dir = s.dir / "out";
  {
    OutputFolder f(dir.string(), "test");
    CHECK_FALSE(fs::exists(dir));  // nothing is created before writing
    write_file_atomic((fs::path(f.staging()) / "a.txt").string(), "1");
    make_dirs((fs::path(f.staging()) / "sub").string());
    write_file_atomic((fs::path(f.staging()) / "sub" / "b.txt").string(), "1");
    CHECK_FALSE(fs::exists(dir / "a.txt"));  // staged, not yet in place
    f.commit();
  }
  CHECK(slurp(dir / "a.txt") == "1");
  CHECK(slurp(dir / "sub" / "b.txt") == "1");
  std::ofstream(dir / "README.md") << "mine";
  {
    OutputFolder f(dir.string(), "test");
    write_file_atomic((fs::path(f.staging()) / "a.txt").string(), "2");
    f.commit();
  }
  CHECK(slurp(dir / "a.txt") == "2");
  CHECK_FALSE(fs::exists(dir / "sub"));  // the previous run's file (and its folder) went
  CHECK(slurp(dir / "README.md") == "mine");
  const std::string manifest = slurp(dir / ".gts-run");
  CHECK(manifest.rfind(run_id() + "\ntest\na.txt\n", 0) == 0);
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  CHECK(names.size() == 3);  // a.txt, README.md, .gts-run: no staging folder, no journal
}

TEST_CASE("OutputFolder: an uncommitted run (exception, exit 2) leaves nothing",
          "[io][output_folder]") {
  ScratchDir s("outfolder_abort");
  const fs::path dir = s.dir / "out";
  {
    OutputFolder f(dir.string(), "test");
    write_file_atomic((fs::path(f.staging()) / "a.txt").string(), "1");
  }
  CHECK(fs::is_empty(dir));  // the folder made for staging stays, empty
  std::ofstream(s.dir / "file") << "x";
  CHECK_THROWS_WITH(OutputFolder((s.dir / "file" / "x").string(), "t"),
                    Catch::Contains("is not a folder"));
  CHECK_THROWS_WITH(OutputFolder((s.dir / "file").string(), "t"),
                    Catch::Contains("exists and is not a folder"));
}

TEST_CASE("OutputFolder: a commit cut by a kill is completed, dead runs' leftovers removed",
          "[io][output_folder]") {
  ScratchDir s("outfolder_recover");
  const fs::path dir = s.dir / "out";
  fs::create_directories(dir);
  // The previous run: x.txt and old.txt.
  std::ofstream(dir / ".gts-run") << "20260101T000000Z-" << kDeadPid - 1
                                  << "-0\nsim\nx.txt\nold.txt\n";
  std::ofstream(dir / "x.txt") << "old";
  std::ofstream(dir / "old.txt") << "old";
  // A run killed mid-commit: journal written, y.txt moved, x.txt still staged.
  const std::string id = "20260101T000001Z-" + std::to_string(kDeadPid) + "-1";
  const fs::path staging = dir / (".gts-staging-" + id);
  fs::create_directories(staging);
  std::ofstream(staging / "x.txt") << "new";
  std::ofstream(dir / "y.txt") << "new";
  std::ofstream(dir / ".gts-commit") << id << "\nsim\nx.txt\ny.txt\n";
  // Leftovers of other dead runs: a staging folder and a temporary file.
  fs::create_directories(dir / ".gts-staging-20260101T000002Z-4194306-2");
  std::ofstream(dir / ("z.csv.tmp." + std::to_string(kDeadPid))) << "half";

  OutputFolder next(dir.string(), "sim");  // recovers before anything is computed
  CHECK(slurp(dir / "x.txt") == "new");
  CHECK(slurp(dir / "y.txt") == "new");
  CHECK_FALSE(fs::exists(dir / "old.txt"));  // the previous run's, not rewritten
  CHECK(slurp(dir / ".gts-run").rfind(id + "\n", 0) == 0);
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  CHECK(names == std::vector<std::string>{".gts-run", "x.txt", "y.txt"});
}

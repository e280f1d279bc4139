#pragma once
// The ranks of `mpirun -np N gts batch`: which share of the jobs this process runs and how
// the outcomes come together at rank 0. MPI lives only in cli/batch_ranks_mpi.cpp (built
// when CMake finds MPI); cli/batch_ranks_serial.cpp is the one-rank build, which refuses to
// run as one of several ranks rather than run every job N times.
#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

namespace gts::cli {

class BatchRanks {
 public:
  BatchRanks();   // MPI_Init when launched by mpirun (and built with MPI); else one rank
  ~BatchRanks();  // MPI_Finalize
  BatchRanks(const BatchRanks&) = delete;
  BatchRanks& operator=(const BatchRanks&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  // Every rank's `mine` at rank 0, in rank order (the other ranks get an empty list).
  // Collective: every rank calls it once.
  std::vector<std::string> gather(const std::string& mine) const;
  // The maximum over the ranks of `v`, at every rank (collective).
  double max(double v) const;
  // Whether this build can run as several ranks.
  static bool built_with_mpi();

 private:
  int rank_ = 0, size_ = 1;
  bool initialised_ = false;
};

// The number of ranks a launcher (mpirun: OMPI_COMM_WORLD_SIZE, PMI_SIZE) asked for, or 1.
inline int launcher_world_size() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
    if (const char* s = std::getenv(v)) return std::max(1, std::atoi(s));
  return 1;
}

}  // namespace gts::cli

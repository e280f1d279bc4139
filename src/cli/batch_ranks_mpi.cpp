// BatchRanks on MPI (cli/batch_ranks.hpp): the only file that includes mpi.h.
//
// Every call goes through MPI's profiling names (PMPI_*, which the standard requires of every
// implementation): Ipopt's sequential MUMPS (libdmumps_seq, libmumps_common_seq) carries
// stub MPI_Init, MPI_Comm_rank, MPI_Finalize and MPI_Wtime, and being linked first they win
// the dynamic lookup of the MPI_* names — MPI_Init would silently do nothing and the first
// real call abort ("MPI_Comm_size() called before MPI_INIT").
#include <mpi.h>

#include "cli/batch_ranks.hpp"

namespace gts::cli {

BatchRanks::BatchRanks() {
  if (launcher_world_size() <= 1) return;  // not under mpirun: one rank, no MPI_Init
  int done = 0;
  PMPI_Initialized(&done);
  if (!done) {
    PMPI_Init(nullptr, nullptr);
    initialised_ = true;
  }
  PMPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  PMPI_Comm_size(MPI_COMM_WORLD, &size_);
}

BatchRanks::~BatchRanks() {
  if (initialised_) PMPI_Finalize();
}

std::vector<std::string> BatchRanks::gather(const std::string& mine) const {
  if (size_ == 1) return {mine};
  int n = int(mine.size());
  const size_t ranks = static_cast<size_t>(size_);
  std::vector<int> sizes(ranks), offsets(ranks);
  PMPI_Gather(&n, 1, MPI_INT, sizes.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  int total = 0;
  for (int r = 0; r < size_; ++r) offsets[size_t(r)] = total, total += sizes[size_t(r)];
  std::string all(size_t(rank_ == 0 ? total : 0), '\0');
  PMPI_Gatherv(mine.data(), n, MPI_CHAR, all.data(), sizes.data(), offsets.data(), MPI_CHAR, 0,
               MPI_COMM_WORLD);
  if (rank_ != 0) return {};
  std::vector<std::string> out;
  for (int r = 0; r < size_; ++r)
    out.push_back(all.substr(size_t(offsets[size_t(r)]), size_t(sizes[size_t(r)])));
  return out;
}

double BatchRanks::max(double v) const {
  if (size_ == 1) return v;
  double m = v;
  PMPI_Allreduce(&v, &m, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  return m;
}

bool BatchRanks::built_with_mpi() { return true; }

}  // namespace gts::cli

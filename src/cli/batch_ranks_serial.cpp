// BatchRanks of a build without MPI (cli/batch_ranks.hpp): one rank.
#include "cli/batch_ranks.hpp"
#include "model/errors.hpp"

namespace gts::cli {

BatchRanks::BatchRanks() {
  if (launcher_world_size() > 1)
    throw InputError(
        "batch: started as one of " + std::to_string(launcher_world_size()) +
        " MPI ranks, but this gts was built without MPI (install libopenmpi-dev and rebuild); "
        "each rank would run every job: use --workers N instead");
}
BatchRanks::~BatchRanks() = default;
std::vector<std::string> BatchRanks::gather(const std::string& mine) const { return {mine}; }
double BatchRanks::max(double v) const { return v; }
bool BatchRanks::built_with_mpi() { return false; }

}  // namespace gts::cli

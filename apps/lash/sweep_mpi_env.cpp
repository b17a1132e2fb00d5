// The MPI launch environment (sweep_mpi.hpp), and the stand-in for run_sweep_mpi() when lash is built
// without MPI.
#include <cstdlib>
#include <stdexcept>

#include "sweep_mpi.hpp"

namespace {
/// The first of the launchers' variables that is set, as an integer; `fallback` when none is.
int env_int(std::initializer_list<const char*> names, int fallback) {
  for (const char* n : names)
    if (const char* v = std::getenv(n); v && *v) return std::atoi(v);
  return fallback;
}
}  // namespace

int lash::cli::mpi_world_size_from_env() {
  return env_int({"OMPI_COMM_WORLD_SIZE", "PMIX_SIZE", "PMI_SIZE", "MPI_LOCALNRANKS"}, 1);
}

int lash::cli::mpi_rank_from_env() { return env_int({"OMPI_COMM_WORLD_RANK", "PMIX_RANK", "PMI_RANK"}, 0); }

#ifndef LASH_HAVE_MPI
bool lash::cli::mpi_available() { return false; }

lash::cli::MpiSweepResult lash::cli::run_sweep_mpi(const sweep::SweepDefinition&,
                                                   const std::function<sweep::SweepDatabase()>&,
                                                   const sweep::RunOptions&) {
  throw std::logic_error("run_sweep_mpi: lash was built without MPI");
}
#endif

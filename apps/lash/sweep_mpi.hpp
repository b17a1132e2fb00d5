#pragma once
// `lash sweep` over MPI (apps/lash/mpi/sweep_mpi.cpp, built when CMake finds MPI: LASH_HAVE_MPI).
//
// Launched by mpirun with N ranks: rank 0 opens the database (the only writer), runs `threads` local
// worker threads and hands chunks of pending indices to the other ranks on request (dynamic
// distribution: a rank asks for more when it has delivered its last chunk, so a slow sample stalls
// nobody); every rank computes its samples with run_sample(), the same function the threaded run
// uses, so the database is identical to a threaded run's.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

#include "lash/sweep/definition.hpp"
#include "lash/sweep/runner.hpp"

namespace lash::cli {

/// Ranks of the MPI job this process was launched in (from the launcher's environment: Open MPI,
/// PMI, PMIx); 1 when not launched by mpirun.
int mpi_world_size_from_env();

/// This process's rank in that job (0 when not launched by mpirun).
int mpi_rank_from_env();

/// Whether this lash was built with MPI.
bool mpi_available();

struct MpiSweepResult {
  bool is_root = false;      ///< rank 0 (prints the summary, draws figures)
  sweep::Progress progress;  ///< rank 0's final progress
};

/// Run the sweep over MPI (see above). `open_db` is called on rank 0 only. Errors on rank 0 (bad
/// database) are rethrown there after the other ranks were told to stop. Only with mpi_available().
MpiSweepResult run_sweep_mpi(const sweep::SweepDefinition& def, const std::function<sweep::SweepDatabase()>& open_db,
                             const sweep::RunOptions& options);

}  // namespace lash::cli

// `lash sweep` over MPI (../sweep_mpi.hpp). Compiled only when CMake finds MPI (LASH_HAVE_MPI).
//
// Messages (all between rank 0 and one other rank):
//   worker -> 0, tag kResults: the CBOR of a JSON array of SampleResult::to_json() (empty array: the
//                first request); each such message also asks for the next chunk
//   0 -> worker, tag kWork:    an array of uint64 indices; empty: nothing is left, stop
// Rank 0 answers requests from its writer loop (run_sweep's poll hook, on the main thread, so MPI is
// used from one thread only: MPI_THREAD_FUNNELED), and runs its own local worker threads meanwhile.
#include <mpi.h>

#include <atomic>
#include <cstdint>
#include <exception>
#include <iostream>
#include <optional>
#include <thread>
#include <vector>

#include "../sweep_mpi.hpp"
#include "lash/sweep/sample.hpp"

namespace lash::cli {
namespace {

constexpr int kResults = 1;
constexpr int kWork = 2;
constexpr std::size_t kRemoteChunk = 16;  // samples per hand-out to another rank (~50 ms of work)

std::vector<std::uint8_t> encode(const std::vector<sweep::SampleResult>& results) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& r : results) a.push_back(r.to_json());
  return nlohmann::json::to_cbor(a);
}

std::vector<sweep::SampleResult> decode(const std::vector<std::uint8_t>& bytes) {
  std::vector<sweep::SampleResult> out;
  for (const auto& j : nlohmann::json::from_cbor(bytes)) out.push_back(sweep::SampleResult::from_json(j));
  return out;
}

/// The samples of `chunk` computed with `threads` threads, in chunk order.
std::vector<sweep::SampleResult> compute(const sweep::SweepDefinition& def, const std::vector<std::uint64_t>& chunk,
                                         unsigned threads) {
  std::vector<sweep::SampleResult> out(chunk.size());
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t k; (k = next++) < chunk.size();) out[k] = sweep::run_sample(def, chunk[k]);
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (auto& th : pool) th.join();
  return out;
}

void worker(const sweep::SweepDefinition& def, unsigned threads) {
  std::vector<sweep::SampleResult> results;
  for (;;) {
    const std::vector<std::uint8_t> msg = encode(results);
    MPI_Send(msg.data(), static_cast<int>(msg.size()), MPI_BYTE, 0, kResults, MPI_COMM_WORLD);
    MPI_Status st;
    MPI_Probe(0, kWork, MPI_COMM_WORLD, &st);
    int n = 0;
    MPI_Get_count(&st, MPI_UINT64_T, &n);
    std::vector<std::uint64_t> chunk(static_cast<std::size_t>(n));
    MPI_Recv(chunk.data(), n, MPI_UINT64_T, 0, kWork, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (chunk.empty()) return;
    results = compute(def, chunk, threads);
  }
}

}  // namespace

bool mpi_available() { return true; }

MpiSweepResult run_sweep_mpi(const sweep::SweepDefinition& def, const std::function<sweep::SweepDatabase()>& open_db,
                             const sweep::RunOptions& options) {
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  const unsigned threads = options.threads ? options.threads : 1;

  MpiSweepResult result;
  result.is_root = rank == 0;
  if (rank != 0) {
    int go = 0;
    MPI_Bcast(&go, 1, MPI_INT, 0, MPI_COMM_WORLD);
    try {
      if (go) worker(def, threads);
    } catch (const std::exception& e) {
      std::cerr << "lash: internal error on rank " << rank << ": " << e.what() << "\n";
      MPI_Abort(MPI_COMM_WORLD, 1);
    }
    MPI_Finalize();
    return result;
  }

  std::optional<sweep::SweepDatabase> db;
  std::exception_ptr setup_error;
  try {
    db.emplace(open_db());
  } catch (...) {
    setup_error = std::current_exception();
  }
  int go = setup_error ? 0 : 1;
  MPI_Bcast(&go, 1, MPI_INT, 0, MPI_COMM_WORLD);
  if (setup_error) {
    MPI_Finalize();
    std::rethrow_exception(setup_error);
  }

  const std::uint64_t stored = db->count();
  sweep::WorkQueue queue(db->missing(def.samples));
  int active = size - 1;  // ranks that have not been told to stop
  sweep::RunOptions ro = options;
  ro.threads = threads;
  ro.poll = [&]() {
    for (;;) {
      int flag = 0;
      MPI_Status st;
      MPI_Iprobe(MPI_ANY_SOURCE, kResults, MPI_COMM_WORLD, &flag, &st);
      if (!flag) break;
      int n = 0;
      MPI_Get_count(&st, MPI_BYTE, &n);
      std::vector<std::uint8_t> bytes(static_cast<std::size_t>(n));
      MPI_Recv(bytes.data(), n, MPI_BYTE, st.MPI_SOURCE, kResults, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      std::vector<std::uint64_t> chunk = queue.take(kRemoteChunk);
      MPI_Send(chunk.data(), static_cast<int>(chunk.size()), MPI_UINT64_T, st.MPI_SOURCE, kWork, MPI_COMM_WORLD);
      if (chunk.empty()) --active;
      queue.deliver(decode(bytes));
    }
    return active > 0;
  };
  try {
    result.progress = sweep::run_sweep(def, *db, queue, stored, ro);
  } catch (const std::exception& e) {
    // The other ranks wait for work that will not come: end the whole job.
    std::cerr << "lash: error: " << e.what() << "\n";
    MPI_Abort(MPI_COMM_WORLD, 3);
  }
  MPI_Finalize();
  return result;
}

}  // namespace lash::cli

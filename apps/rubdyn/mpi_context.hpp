// MPI for `rubdyn sweep` under mpirun. MPI is initialised only when the process was started by
// mpirun (OMPI_COMM_WORLD_SIZE or PMIX_RANK in the environment), so a plain run never touches it
// and is rank 0 of 1. Only the main thread calls MPI (MPI_THREAD_FUNNELED). A program built without
// MPI (RUBDYN_WITH_MPI=0) is always rank 0 of 1 and refuses to start under an mpirun of several
// ranks.
#pragma once

#include <optional>
#include <vector>

namespace rubdyn::cli {

class MpiContext {
 public:
  MpiContext();
  ~MpiContext();  ///< MPI_Finalize if it was initialised
  MpiContext(const MpiContext&) = delete;
  MpiContext& operator=(const MpiContext&) = delete;

  bool active() const { return active_; }
  int rank() const { return rank_; }
  int size() const { return size_; }

  void barrier() const;
  /// Rank 0's `values` on every rank (resized on the others).
  void broadcast(std::vector<long>& values) const;
  /// A small message from this rank to rank 0 (not to be called on rank 0).
  void send_to_root(int tag, long value) const;
  /// The largest of every rank's `value` (all ranks must call it): agreeing on a failure.
  int max_over_ranks(int value) const;
  /// Ends every rank at once (MPI_Abort), for an error that leaves the ranks out of step; without
  /// MPI, exits this process.
  [[noreturn]] void abort(int code) const;
  /// On rank 0: one pending message from another rank, if any, without waiting.
  struct Message {
    int source = 0, tag = 0;
    long value = 0;
  };
  std::optional<Message> poll() const;

  /// True if this process was started by mpirun (its environment says so).
  static bool launched_by_mpirun();

 private:
  bool active_ = false;
  int rank_ = 0, size_ = 1;
};

}  // namespace rubdyn::cli

#include "mpi_context.hpp"

#if RUBDYN_WITH_MPI
#include <mpi.h>
#endif

#include <cstdlib>
#include <stdexcept>
#include <string_view>

namespace rubdyn::cli {

bool MpiContext::launched_by_mpirun() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr || std::getenv("PMIX_RANK") != nullptr;
}

#if RUBDYN_WITH_MPI

MpiContext::MpiContext() {
  if (!launched_by_mpirun()) return;
  int provided = 0;
  if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
    throw std::runtime_error("MPI_Init_thread failed");
  active_ = true;
  // Only the main thread calls MPI (the workers compute cases): FUNNELED is all that is needed.
  if (provided < MPI_THREAD_FUNNELED) {
    MPI_Finalize();
    throw std::runtime_error("this MPI library does not support MPI_THREAD_FUNNELED");
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiContext::~MpiContext() {
  if (active_) MPI_Finalize();
}

void MpiContext::barrier() const {
  if (active_) MPI_Barrier(MPI_COMM_WORLD);
}

void MpiContext::broadcast(std::vector<long>& values) const {
  if (!active_) return;
  long count = static_cast<long>(values.size());
  MPI_Bcast(&count, 1, MPI_LONG, 0, MPI_COMM_WORLD);
  values.resize(static_cast<std::size_t>(count));
  if (count > 0) MPI_Bcast(values.data(), static_cast<int>(count), MPI_LONG, 0, MPI_COMM_WORLD);
}

int MpiContext::max_over_ranks(int value) const {
  if (!active_) return value;
  int out = value;
  MPI_Allreduce(&value, &out, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  return out;
}

void MpiContext::abort(int code) const {
  if (active_) MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);
}

void MpiContext::send_to_root(int tag, long value) const {
  if (active_) MPI_Send(&value, 1, MPI_LONG, 0, tag, MPI_COMM_WORLD);
}

std::optional<MpiContext::Message> MpiContext::poll() const {
  if (!active_) return std::nullopt;
  int flag = 0;
  MPI_Status status;
  MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
  if (!flag) return std::nullopt;
  Message m;
  MPI_Recv(&m.value, 1, MPI_LONG, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
           MPI_STATUS_IGNORE);
  m.source = status.MPI_SOURCE;
  m.tag = status.MPI_TAG;
  return m;
}

#else  // built without MPI: one process, rank 0 of 1, never active

MpiContext::MpiContext() {
  // Several ranks would each run every case into the same folder: refuse, unless mpirun says
  // it started this one process alone.
  const char* size = std::getenv("OMPI_COMM_WORLD_SIZE");
  if (launched_by_mpirun() && (size == nullptr || std::string_view(size) != "1"))
    throw std::runtime_error(
        "this rubdyn was built without MPI (RUBDYN_WITH_MPI=OFF): run it without mpirun "
        "(-j sets the threads)");
}

MpiContext::~MpiContext() = default;

void MpiContext::barrier() const {}

void MpiContext::broadcast(std::vector<long>&) const {}

int MpiContext::max_over_ranks(int value) const { return value; }

void MpiContext::abort(int code) const { std::exit(code); }

void MpiContext::send_to_root(int, long) const {}

std::optional<MpiContext::Message> MpiContext::poll() const { return std::nullopt; }

#endif

}  // namespace rubdyn::cli

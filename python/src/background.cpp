#include "background.hpp"

#include <chrono>
#include <exception>
#include <future>
#include <thread>

namespace rubdyn::python {
namespace py = pybind11;

BackgroundOutcome run_in_background(const std::function<void()>& work, std::atomic<bool>& cancel,
                                    const std::function<bool()>& poll) {
  BackgroundOutcome outcome;
  std::exception_ptr failure, poll_failure;
  {
    py::gil_scoped_release release;
    std::promise<void> done;
    std::future<void> finished = done.get_future();
    std::thread worker([&] {
      try {
        work();
      } catch (...) {
        failure = std::current_exception();
      }
      done.set_value();
    });
    while (finished.wait_for(std::chrono::milliseconds(100)) != std::future_status::ready) {
      if (cancel.load()) continue;
      py::gil_scoped_acquire acquire;
      try {
        if (PyErr_CheckSignals() != 0) throw py::error_already_set();
        if (poll && !poll()) cancel.store(true);
      } catch (py::error_already_set& e) {
        outcome.interrupted = e.matches(PyExc_KeyboardInterrupt);
        outcome.error.emplace(std::move(e));
        cancel.store(true);
      } catch (...) {  // e.g. a progress function returning what is not a bool
        poll_failure = std::current_exception();
        cancel.store(true);
      }
    }
    worker.join();  // never left running: every exception above is caught until here
  }
  if (poll_failure) std::rethrow_exception(poll_failure);
  if (failure) std::rethrow_exception(failure);
  return outcome;
}

}  // namespace rubdyn::python

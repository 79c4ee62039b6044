// Times rubdyn::run(study) of a study file through the C++ API, for the Python-overhead
// benchmark (bench/python_overhead.py): `rubdyn_bench_run_study STUDY REPEATS` reads the study
// once and prints the wall time (s) of each run, build included as rubdyn.run() builds too.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "rubdyn/io/study_reader.hpp"
#include "rubdyn/study/run.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s STUDY REPEATS\n", argv[0]);
    return 2;
  }
  try {
    const rubdyn::Study study = rubdyn::read_study_file(argv[1]);
    const int repeats = std::atoi(argv[2]);
    for (int i = 0; i < repeats; ++i) {
      const auto start = std::chrono::steady_clock::now();
      const rubdyn::TransientResult result = rubdyn::run(study);
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::printf("%.9f %ld %s\n", seconds, result.stats.steps,
                  std::string(rubdyn::to_string(result.status)).c_str());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}

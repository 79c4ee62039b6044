// libFuzzer harness: the study reader (docs/input.md §3) on arbitrary bytes, model inline (a
// model.file is read relative to the working folder, which holds no models).
#include "fuzz_input.hpp"
#include "rubdyn/io/study_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return rubdyn::fuzz::read_input(data, size, [](std::string_view text) {
    rubdyn::read_study_string(text, "fuzz-study.toml");
  });
}

// libFuzzer harness: the model reader (docs/input.md §2) on arbitrary bytes.
#include "fuzz_input.hpp"
#include "rubdyn/io/model_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return rubdyn::fuzz::read_input(data, size, [](std::string_view text) {
    rubdyn::read_model_string(text, "fuzz-model.toml");
  });
}

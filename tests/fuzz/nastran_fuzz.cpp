// libFuzzer harness: the NASTRAN bulk-data importer (docs/nastran.md) on arbitrary bytes. An
// INCLUDE is looked for in a folder that does not exist, so the inputs stay the fuzzer's own.
#include "fuzz_input.hpp"
#include "rubdyn/io/nastran_import.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return rubdyn::fuzz::read_input(data, size, [](std::string_view text) {
    rubdyn::import_nastran_string(text, "fuzz.bdf", rubdyn::UnitSystem::SI,
                                  "/nonexistent-rubdyn-fuzz");
  });
}

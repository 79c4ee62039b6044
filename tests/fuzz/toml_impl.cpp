// toml++'s implementation compiled into the harnesses, instrumented and with its assertions on:
// Debian's libtomlplusplus.so is a release build the fuzzer could neither see into nor trip.
// The executable's definitions take precedence over the shared library's.
#define TOML_IMPLEMENTATION
#include <toml++/toml.h>

// libFuzzer target: the OFF reader (see fuzz_readers.hpp).
#include "fuzz_readers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return pcsd::fuzz::read_one(pcsd::io::detail::read_off, data, size);
}

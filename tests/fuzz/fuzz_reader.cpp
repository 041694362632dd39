// libFuzzer entry point, compiled once per reader with FOOTMBS_FUZZ_READER set to one
// of Anatomy, Model, Loads, Mot, State (contract: tests/fuzz/Readers.h).
#include "tests/fuzz/Readers.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  footmbs::fuzz::runReaderOrAbort(footmbs::fuzz::Reader::FOOTMBS_FUZZ_READER, data, size);
  return 0;
}

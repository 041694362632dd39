#pragma once
// The fuzzing contract of every reader, shared by the libFuzzer targets (tests/fuzz/
// fuzz_*.cpp) and by test_hardening, which replays each crasher kept in
// tests/fuzz/regressions/<reader>/ in the normal and the sanitizer build.
//
// Contract: for any bytes, a reader either returns a valid result or throws InputError.
// Any other exception is a bug; so are a crash, a hang, a leak or a sanitizer report.
// Beyond the reader itself each entry exercises what a command does next with a result
// that passed (write it back, evaluate it, run an engine on it), because a value that
// passes the reader but breaks its first user is a reader bug too.
#include <cstddef>
#include <cstdint>
#include <string>

namespace footmbs::fuzz {

enum class Reader { Anatomy, Model, Loads, Mot, State };

// "anatomy", "model", "loads", "mot", "state" (the regression folder names).
const char* toString(Reader r);
bool readerFromString(const std::string& name, Reader& out);

// Runs one input through the reader. Returns normally when the reader accepted the input
// or threw InputError; lets every other exception escape.
void runReader(Reader r, const std::uint8_t* data, std::size_t size);

// Same, but turns an escaping exception into a message on stderr and abort(), so that
// libFuzzer reports it as a crash with the exception's text.
void runReaderOrAbort(Reader r, const std::uint8_t* data, std::size_t size);

}  // namespace footmbs::fuzz

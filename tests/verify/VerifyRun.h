#pragma once
// Runs `footmbs verify` on a scratch copy of an input and reads its results.json back.
#include <filesystem>
#include <map>
#include <string>

#include "generator/common/Json.h"
#include "tests/support/Cli.h"

namespace footmbs::test {

struct VerifyRun {
  CliRun cli;
  Json results;
  std::string dir;
};

// `extra` is appended to the command line; quick runs use fewer samples and states (the
// settings are recorded in results.json, so the test can check what ran).
inline VerifyRun runVerify(const std::string& input, const std::string& tag, const std::string& extra = "") {
  VerifyRun r;
  r.dir = scratchDir("verify-" + tag);
  r.cli = runCli("verify " + shellQuote(input) + " --out " + shellQuote(r.dir) + " " + extra, tag);
  const std::string text = slurp(r.dir + "/results.json");
  if (!text.empty()) r.results = Json::parse(text);
  return r;
}

inline const char* kQuick = "--samples 101 --random-states 300";

// Every file of a verify output directory, by name: a run's complete output.
inline std::map<std::string, std::string> outputFiles(const std::string& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(dir)) files[e.path().filename().string()] = slurp(e.path().string());
  return files;
}

// Findings of one code, as JSON objects.
inline std::vector<Json> findingsOf(const Json& results, const std::string& code) {
  std::vector<Json> out;
  for (const auto& f : results["findings"])
    if (f["code"] == code) out.push_back(f);
  return out;
}

}  // namespace footmbs::test

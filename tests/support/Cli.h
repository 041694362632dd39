#pragma once
// Runs the footmbs binary the way a user does, for end-to-end tests of exit status,
// messages and files.
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace footmbs::test {

struct CliRun {
  int status = -1;
  std::string out, err;
};

inline std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void spit(const std::string& path, const std::string& content) {
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  std::ofstream(path, std::ios::binary) << content;
}

// A fresh, empty directory under the temp area, removed and recreated per call. The
// process id keeps test executables that ctest runs in parallel out of each other's way.
inline std::string scratchDir(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() / ("footmbs-test-" + std::to_string(::getpid()) + "-" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

// Runs `ENV footmbs ARGS` from the folder `cwd` (args already shell-quoted where needed;
// env: "NAME=VALUE ..." put before the command, quoted likewise).
inline CliRun runCliIn(const std::string& cwd, const std::string& args, const std::string& tag = "run",
                       const std::string& env = "") {
  const std::string dir = scratchDir("cli-" + tag);
  const std::string outFile = dir + "/stdout", errFile = dir + "/stderr";
  const std::string cmd = "cd " + shellQuote(cwd) + " && " + env + " " + shellQuote(FOOTMBS_CLI) + " " + args + " >" +
                          shellQuote(outFile) + " 2>" + shellQuote(errFile) + " </dev/null";
  const int raw = std::system(cmd.c_str());
  CliRun r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = slurp(outFile);
  r.err = slurp(errFile);
  return r;
}

// Runs `footmbs ARGS` from the source root.
inline CliRun runCli(const std::string& args, const std::string& tag = "run") {
  return runCliIn(FOOTMBS_SOURCE_DIR, args, tag);
}

inline std::string sourcePath(const std::string& rel) { return std::string(FOOTMBS_SOURCE_DIR) + "/" + rel; }
inline std::string sharedPath(const std::string& rel) { return std::string(FOOTMBS_SHARED_DIR) + "/" + rel; }

// Number of lines in s (the error contract is exactly one line).
inline int lineCount(const std::string& s) {
  int n = 0;
  for (char c : s) n += (c == '\n');
  return n + ((!s.empty() && s.back() != '\n') ? 1 : 0);
}

}  // namespace footmbs::test

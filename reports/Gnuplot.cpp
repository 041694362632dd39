#include "reports/Gnuplot.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

extern char** environ;

namespace footmbs::report {

namespace fs = std::filesystem;

namespace {

// The temporary directory lives exactly as long as the run, whatever happens.
class TempDir {
public:
  TempDir() {
    std::string tmpl = (fs::temp_directory_path() / "footmbs-plot-XXXXXX").string();
    if (!mkdtemp(tmpl.data())) throw std::runtime_error("cannot create a temporary directory: " + std::string(std::strerror(errno)));
    path_ = tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const fs::path& path() const { return path_; }

private:
  fs::path path_;
};

void writeText(const fs::path& p, const std::string& content) {
  std::ofstream out(p, std::ios::binary);
  out << content;
  if (!out.flush()) throw std::runtime_error("cannot write " + p.string());
}

std::string readText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string firstLine(const std::string& s) {
  std::istringstream in(s);
  std::string line, last;
  // gnuplot echoes the failing script line before the message; the message is the last
  // non-empty line.
  while (std::getline(in, line))
    if (line.find_first_not_of(" \t^") != std::string::npos) last = line;
  return last;
}

// Runs `gnuplot -d script` with the temp dir as working directory (via posix_spawn, no
// shell, so no quoting of paths is involved) and returns its exit status.
int spawnGnuplot(const fs::path& dir) {
  const std::string errPath = (dir / "gnuplot.err").string();
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, errPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  const std::string script = (dir / "plot.gp").string();
  // gnuplot resolves `set output` relative to its working directory; `cd` as the first
  // command keeps the whole run inside the temp dir without changing ours.
  std::string a0 = "gnuplot", a1 = "-d", a2 = "-e", a3 = "cd " + gnuplotQuote(dir.string()), a4 = script;
  char* argv[] = {a0.data(), a1.data(), a2.data(), a3.data(), a4.data(), nullptr};
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, "gnuplot", &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw std::runtime_error("cannot run gnuplot (install Debian gnuplot-nox, see scripts/setup): " + std::string(std::strerror(rc)));
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw std::runtime_error("waiting for gnuplot: " + std::string(std::strerror(errno)));
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

std::string gnuplotQuote(const std::string& text) {
  std::string q = "'";
  for (char c : text) {
    if (c == '\'') q += "''";
    else if (c == '\n' || c == '\r') q += ' ';
    else q += c;
  }
  return q + "'";
}

std::string runGnuplot(const GnuplotJob& job) {
  TempDir tmp;
  for (const auto& [name, content] : job.files) {
    if (name.empty() || name.find('/') != std::string::npos) throw std::invalid_argument("gnuplot data file name: " + name);
    writeText(tmp.path() / name, content);
  }
  writeText(tmp.path() / "plot.gp", job.script);
  const int status = spawnGnuplot(tmp.path());
  const std::string err = readText(tmp.path() / "gnuplot.err");
  if (status != 0) throw std::runtime_error("gnuplot failed (status " + std::to_string(status) + "): " + firstLine(err));
  const std::string svg = readText(tmp.path() / "plot.svg");
  if (svg.rfind("<?xml", 0) != 0 || svg.find("</svg>") == std::string::npos)
    throw std::runtime_error("gnuplot wrote no complete SVG" + (err.empty() ? std::string() : ": " + firstLine(err)));
  return svg;
}

}  // namespace footmbs::report

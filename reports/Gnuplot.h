#pragma once
// Runs gnuplot (Debian gnuplot-nox) on a script in a private temporary directory and
// returns the SVG it wrote. gnuplot starts with -d (no ~/.gnuplot), so a user's init
// file cannot change the output; its SVG terminal embeds no time or path, so the same
// script gives the same bytes.
#include <string>
#include <utility>
#include <vector>

namespace footmbs::report {

struct GnuplotJob {
  std::string script;  // must `set output 'plot.svg'` (relative: gnuplot runs in the temp dir)
  std::vector<std::pair<std::string, std::string>> files;  // data files: name (no '/') -> content
};

// The SVG text. Throws std::runtime_error when gnuplot is missing, fails, or writes no
// SVG; the message carries gnuplot's first error line.
std::string runGnuplot(const GnuplotJob& job);

// A gnuplot single-quoted string literal (quotes doubled, line breaks flattened).
std::string gnuplotQuote(const std::string& text);

}  // namespace footmbs::report

#pragma once
// Where footmbs finds its own data (schemas, anatomy files, the default loads): the
// folder FOOTMBS_DATA_FROM_BIN (../share/footmbs) from the binary's own folder, in the
// build tree (cmake/Install.cmake stages it there) as wherever it is installed;
// FOOTMBS_DATA_DIR overrides it. Never the source tree the binary was built from: an
// installed copy must not depend on the machine that built it.
#include <stdexcept>
#include <string>

namespace footmbs::cli {

// A data file that is not where the installation should have put it: exit 3 with this
// one line (cli/ExitStatus.h), which names where it looked and the variable.
struct DataFileMissing : std::runtime_error {
  using std::runtime_error::runtime_error;
};

inline constexpr const char* kDataDirVariable = "FOOTMBS_DATA_DIR";

// The data file at `rel` (e.g. "loads/stance-synthetic.json"), as a canonical absolute
// path, so that the same file is named the same way however the binary was started and
// through whichever links the build tree's data folder has; DataFileMissing if absent.
std::string dataFile(const std::string& rel);

// "$schema" of a loads file written to `outFile`: the data folder's loads schema,
// relative to the output's folder so that editors find it; a pure function of the
// output path and the installation.
std::string loadsSchemaRefFor(const std::string& outFile);

}  // namespace footmbs::cli

// Every input the fuzzers ever crashed on stays a test: the files in
// tests/fuzz/regressions/<reader>/ run through the same contract as the fuzz targets
// (tests/fuzz/Readers.h: a result or an InputError, nothing else), in the normal build
// and under the sanitizers. The project's own inputs and the bad-input corpora go through
// it as well, so the contract is checked on every build, not only when fuzzing.
#include <catch2/catch.hpp>
#include <filesystem>

#include "tests/fuzz/Readers.h"
#include "tests/support/Cli.h"

using namespace footmbs;
namespace fs = std::filesystem;

namespace {

std::vector<fs::path> filesIn(const fs::path& dir, const std::string& skipExtension = "") {
  std::vector<fs::path> files;
  if (!fs::exists(dir)) return files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && (skipExtension.empty() || e.path().extension() != skipExtension)) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

void replay(fuzz::Reader reader, const fs::path& file) {
  const std::string bytes = test::slurp(file.string());
  INFO(fuzz::toString(reader) << " reader, input " << file.string());
  CHECK_NOTHROW(fuzz::runReader(reader, reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()));
}

}  // namespace

TEST_CASE("every kept fuzz crasher now gives a result or an InputError") {
  const fs::path root = test::sourcePath("tests/fuzz/regressions");
  std::size_t n = 0;
  // Only reader folders (and a README) belong in the root.
  CHECK(filesIn(root, ".md").empty());
  for (const auto& e : fs::directory_iterator(root)) {
    if (!e.is_directory()) continue;
    fuzz::Reader reader;
    INFO("regression folder " << e.path().string());
    REQUIRE(fuzz::readerFromString(e.path().filename().string(), reader));
    for (const fs::path& f : filesIn(e.path())) {
      replay(reader, f);
      ++n;
    }
  }
  SUCCEED(n << " regression inputs replayed");
}

TEST_CASE("the project's inputs and the bad-input corpora keep the reader contract") {
  const std::pair<fuzz::Reader, const char*> dirs[] = {
      {fuzz::Reader::Anatomy, "anatomy"},           {fuzz::Reader::Anatomy, "anatomy/variants"},
      {fuzz::Reader::Anatomy, "tests/generator/bad"}, {fuzz::Reader::Anatomy, "tests/bad-inputs/anatomy"},
      {fuzz::Reader::Model, "tests/bad-inputs/model"}, {fuzz::Reader::Loads, "loads"},
      {fuzz::Reader::Loads, "tests/bad-inputs/loads"}, {fuzz::Reader::Mot, "tests/bad-inputs/mot"},
      {fuzz::Reader::Mot, "tests/bad-inputs/good"},   {fuzz::Reader::State, "tests/bad-inputs/state"},
      {fuzz::Reader::Model, "tests/bad-inputs/good"}, {fuzz::Reader::State, "tests/bad-inputs/good"}};
  std::size_t n = 0;
  for (const auto& [reader, dir] : dirs)
    for (const fs::path& f : filesIn(test::sourcePath(dir), ".expect")) {
      if (f.extension() != ".json" && f.extension() != ".mot") continue;
      replay(reader, f);
      ++n;
    }
  CHECK(n >= 60);
}

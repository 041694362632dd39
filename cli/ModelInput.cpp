#include "cli/ModelInput.h"

#include <filesystem>

#include "generator/common/FileIO.h"
#include "generator/common/Json.h"
#include "generator/compile/Compiler.h"
#include "generator/model/ModelJson.h"

namespace footmbs::cli {

ModelInput readModelInput(const std::string& path) {
  ModelInput mi;
  mi.path = path;
  const std::string bytes = readInputFile(path);
  mi.hash = fnv1a64Hex(bytes);
  const Json doc = parseJsonText(path, bytes);
  if (isModelDocument(doc)) {
    mi.kind = "model";
    mi.model = modelFromJson(path, doc);
  } else {
    mi.kind = "anatomy";
    mi.model = compileAnatomy(path, doc);
    mi.has_helpers = doc.is_object() && doc.contains("helpers");
    if (doc.is_object() && doc.contains("published")) mi.published = doc["published"];
  }
  return mi;
}

namespace {
std::string projectFile(const std::string& rel) {
  if (std::filesystem::exists(rel)) return rel;
  return std::string(FOOTMBS_SOURCE_DIR) + "/" + rel;
}
}  // namespace

std::string defaultLoadsPath() { return projectFile("loads/stance-synthetic.json"); }
std::string defaultAnatomyPath() { return projectFile("anatomy/scott-winter-1993.json"); }

}  // namespace footmbs::cli

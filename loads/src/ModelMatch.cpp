#include "loads/src/ModelMatch.h"

#include "generator/common/InputError.h"

namespace footmbs::loads {

void checkAgainstModel(const StanceLoads& loads, const Model& model) {
  const std::string file = loads.file.empty() ? loads.name : loads.file;
  for (const auto* m : {&loads.angle, &loads.torque})
    for (const auto& [joint, c] : *m) {
      const int j = model.jointIndex(joint);
      if (j < 0)
        throw InputError(file, c.pointer, "\"" + joint + "\"", "model \"" + model.name + "\" has no joint of that name");
      if (model.joints[j].type != JointType::Revolute)
        throw InputError(file, c.pointer, "\"" + joint + "\"",
                         std::string("joint is ") + toString(model.joints[j].type) + ", not revolute: it has no angle");
    }
  for (const auto* m : {&loads.grf, &loads.penetration})
    for (const auto& [site, c] : *m)
      if (model.siteIndex(site) < 0)
        throw InputError(file, c.pointer, "\"" + site + "\"", "model \"" + model.name + "\" has no contact site of that name");
}

}  // namespace footmbs::loads

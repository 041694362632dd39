#pragma once
// STATE.json: the user's own instant for `footmbs dynamics`, SI, by joint name:
//   {"q": {"TC": 0.1, ...}, "qdot": {...}, "tau": {...},
//    "gravity": [0, 0, 9.81],
//    "station_forces": [{"body": "talus", "point": [x, y, z], "force": [x, y, z]}]}
// Every key is optional. A joint left out has 0 (a free joint: identity orientation at
// Go, at rest). A revolute joint takes one number; a free joint takes 7 in q
// ([qw qx qy qz, x y z]: the unit quaternion of R_GB and p_GoBo_G) and 6 in qdot and tau
// ([w_GB_G, v_GBo_G] and [moment about Bo, force], all in G). A weld has no coordinate.
// `point` is in the body's frame B (model documentation: origin at the body's parent
// joint point, axes parallel to G at q = 0); `force` is in G. Default gravity is the
// model's. Tissue contact is off; joint springs and dampers are on.
#include <string>

#include "generator/common/Json.h"
#include "generator/model/Model.h"
#include "targets/common/Loading.h"

namespace footmbs {

struct StateInput {
  State state;
  Loading loading;
};

// Any violation is an InputError: FILE:POINTER: VALUE: RULE.
StateInput stateFromJson(const std::string& file, const Json& doc, const Model& model);
StateInput readStateFile(const std::string& path, const Model& model);

}  // namespace footmbs

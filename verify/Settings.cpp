#include "verify/Settings.h"

namespace footmbs::verify {

Json Settings::toJson() const {
  return Json{{"samples", samples},
              {"random_states", random_states},
              {"seed", seed},
              {"accel_bound", accel_bound},
              {"tol_simbody", tol_simbody},
              {"tol_crba", tol_crba},
              {"tol_energy", tol_energy},
              {"hinge_rel", hinge_rel},
              {"massless_rel", massless_rel},
              {"triangle_rel", triangle_rel},
              {"cond_max", cond_max},
              {"axis_disagree_deg", axis_disagree_deg},
              {"site_distance", site_distance},
              {"min_size", min_size},
              {"max_size", max_size},
              {"sim_duration", sim_duration},
              {"sim_step", sim_step},
              {"energy_drift_rel", energy_drift_rel},
              {"power_step", power_step},
              {"power_rel", power_rel}};
}

}  // namespace footmbs::verify

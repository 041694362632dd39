#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>
#include <string>

#include "targets/aba/Aba.h"
#include "generator/model/TissueLaw.h"
#include "targets/aba/Passes.h"
#include "targets/aba/SinCos.h"

namespace footmbs::aba {

void checkInputs(const AbaModel& model, const State& state, const Loading* loading) {
  const Model& m = model.model();
  if (state.q.size() != m.nq || state.v.size() != m.nv)
    throw std::invalid_argument("state has " + std::to_string(state.q.size()) + " q and " +
                                std::to_string(state.v.size()) + " v; the model needs " + std::to_string(m.nq) +
                                " and " + std::to_string(m.nv));
  if (!loading) return;
  if (loading->tau.size() != 0 && loading->tau.size() != m.nv)
    throw std::invalid_argument("loading has " + std::to_string(loading->tau.size()) + " tau; the model needs 0 or " +
                                std::to_string(m.nv));
  for (const StationForce& f : loading->station_forces)
    if (f.body < 0 || f.body >= static_cast<int>(m.bodies.size()))
      throw std::invalid_argument("station force on body " + std::to_string(f.body) + ": no such body");
  const auto nsites = static_cast<std::size_t>(m.sites.size());
  if (loading->tissue.enabled && ((!loading->tissue.offset.empty() && loading->tissue.offset.size() != nsites) ||
                                  (!loading->tissue.offset_rate.empty() && loading->tissue.offset_rate.size() != nsites)))
    throw std::invalid_argument("tissue offsets must be empty or one per site");
  if (loading->base_motion.prescribed && !model.weldedBase())
    throw std::invalid_argument("a prescribed base motion needs body 0 welded to ground");
}

void qdotFromV(const AbaModel& model, const State& state, Eigen::VectorXd& qdot) {
  qdot.resize(model.model().nq);
  for (const EngineBody& eb : model.bodies()) {
    if (eb.type == Mobility::Revolute) {
      qdot[eb.qi] = state.v[eb.vi];
      continue;
    }
    const double qw = state.q[eb.qi];
    const Vec3 e = state.q.segment<3>(eb.qi + 1);
    const Vec3 w = state.v.segment<3>(eb.vi);
    qdot[eb.qi] = -0.5 * w.dot(e);
    qdot.segment<3>(eb.qi + 1) = 0.5 * (qw * w - e.cross(w));
    qdot.segment<3>(eb.qi + 4) = state.v.segment<3>(eb.vi + 3);
  }
}

}  // namespace footmbs::aba

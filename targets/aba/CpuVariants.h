#pragma once
// The ABA compiled once per instruction set (targets/aba/Aba.cpp), so that a test can run
// every build this CPU supports, not only the one forwardDynamics() picks.
#include <array>
#include <cstddef>

#include "targets/aba/AbaModel.h"
#include "targets/common/Loading.h"

namespace footmbs::aba {

struct CpuVariant {
  const char* name;  // "x86-64-v4", "x86-64-v3" or "baseline"
  // The algorithm after the input checks: q'' into qddot, and with a DynamicsResult
  // (whose qddot is that qddot) the rest of it. Use forwardDynamicsOn() or accelerationsOn().
  void (*run)(const AbaModel&, AbaData&, const State&, const Loading&, Eigen::VectorXd& qddot, DynamicsResult* full);
};

// A fixed array, so that choosing a build allocates nothing (tests/aba/test_aba_alloc.cpp
// counts the first call too).
struct CpuVariantList {
  std::array<CpuVariant, 3> item{};
  std::size_t count = 0;
  std::size_t size() const { return count; }
  const CpuVariant& operator[](std::size_t i) const { return item[i]; }
  const CpuVariant& front() const { return item[0]; }
  const CpuVariant& back() const { return item[count - 1]; }
};

// The builds this CPU can run, fastest first; forwardDynamics() uses the first. Only
// GCC on x86-64 builds more than the baseline.
const CpuVariantList& cpuVariants();

// forwardDynamics() through the given build.
void forwardDynamicsOn(const CpuVariant& variant, const AbaModel& model, AbaData& data, const State& state,
                       const Loading& loading, DynamicsResult& out);
// accelerations() through the given build.
void accelerationsOn(const CpuVariant& variant, const AbaModel& model, AbaData& data, const State& state,
                     const Loading& loading, Eigen::VectorXd& qddot);

}  // namespace footmbs::aba

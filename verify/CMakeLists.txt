# The verifier: static checks, cross-engine load cases, energy, fault isolation.
add_library(fmbs_verify STATIC
  Settings.cpp
  Finding.cpp
  Lint.cpp
  SitePull.cpp
  EngineSet.cpp
  Comparison.cpp
  TermScale.cpp
  StanceCases.cpp
  StanceRun.cpp
  JointSpace.cpp
  RandomStates.cpp
  Energy.cpp
  Plausibility.cpp
  DynamicFindings.cpp
  HelperModes.cpp
  RootCause.cpp
  Verdict.cpp
  Isolation.cpp
  Verify.cpp
  Baseline.cpp
  Balance.cpp
  Parallel.cpp
  JointMatch.cpp
  MassProperties.cpp
  GrfShares.cpp
  AbaTiming.cpp
  Compare.cpp
  MujocoColumn.cpp)
find_package(Threads REQUIRED)
# fmbs_generator for the rules that combine mass properties (derive/Inertia.h).
target_link_libraries(fmbs_verify PUBLIC fmbs_aba fmbs_crba fmbs_simbody fmbs_mujoco fmbs_loads fmbs_model fmbs_generator Threads::Threads)

# Sensitivity sweeps (footmbs sweep): designs, estimators, the per-variant evaluation.
add_library(fmbs_sweep STATIC
  sweep/Design.cpp
  sweep/Bootstrap.cpp
  sweep/Sobol.cpp
  sweep/Morris.cpp
  sweep/Correlation.cpp
  sweep/Variant.cpp
  sweep/SweepSpec.cpp
  sweep/SweepRun.cpp
  sweep/Summary.cpp)
target_link_libraries(fmbs_sweep PUBLIC fmbs_verify)

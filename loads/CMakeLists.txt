# Loads: curves, splines, loads files, OpenSim .mot import (added by the loads work).
add_library(fmbs_loads STATIC
  src/CubicSpline.cpp
  src/Curve.cpp
  src/StanceLoads.cpp
  src/LoadsJson.cpp
  src/MotFile.cpp
  src/MotImport.cpp
  src/ModelMatch.cpp
  src/SoleRegions.cpp)
target_link_libraries(fmbs_loads PUBLIC fmbs_model)

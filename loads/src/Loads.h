#pragma once
// The loads library in one include: splines, curves, stance loads, loads files, .mot import.
#include "loads/src/CubicSpline.h"
#include "loads/src/Curve.h"
#include "loads/src/LoadsJson.h"
#include "loads/src/ModelMatch.h"
#include "loads/src/MotFile.h"
#include "loads/src/MotImport.h"
#include "loads/src/StanceLoads.h"

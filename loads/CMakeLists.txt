# Loads: curves, splines, loads files, OpenSim .mot import (added by the loads work).

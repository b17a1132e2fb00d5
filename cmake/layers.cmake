# Which folder of include/lash/ belongs to which layer (target and install component, docs/packaging.md).
# Used by cmake/install.cmake (headers per component) and tests/layering (the include rules).
#   core  lash::core  C++17, standard library only; also the configured lash/version.hpp
#   lash  lash::lash  simulation, analysis, identification and the generic integrators (Eigen, Boost)
#   io    lash::io    scenario files and outputs (toml++, nlohmann-json), sweeps and their database (SQLite),
#                     method comparisons (lash compare)
set(LASH_LAYER_core_DIRS core model control compensators realtime)
set(LASH_LAYER_lash_DIRS integrators sim analysis identify tune)
set(LASH_LAYER_io_DIRS io sweep compare)

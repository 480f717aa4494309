# hal_measures: the paper's principles measured (issue 6): virtual camera
# rings, the external and internal representative functions, states per
# viewpoint, view-invariance and compactness (docs/measures.md); a walk's
# script as one gait cycle and its repetition (cycle_script: hal analyze --cycles).
add_library(hal_measures
  camera_ring.cpp
  compactness.cpp
  cycle_script.cpp
  gait_cycle.cpp
  opensim_mot.cpp
  representative.cpp
  reproducibility.cpp
  selectivity.cpp
  view_invariance.cpp)
target_link_libraries(hal_measures PUBLIC hal_analyzer hal_compose hal_runtime Eigen3::Eigen)

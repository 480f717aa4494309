# hal_measures: the paper's principles measured (issue 6): virtual camera
# rings, the external and internal representative functions, states per
# viewpoint, view-invariance and compactness (docs/measures.md).
add_library(hal_measures
  camera_ring.cpp
  compactness.cpp
  gait_cycle.cpp
  opensim_mot.cpp
  representative.cpp
  reproducibility.cpp
  selectivity.cpp
  view_invariance.cpp)
target_link_libraries(hal_measures PUBLIC hal_analyzer hal_runtime Eigen3::Eigen)

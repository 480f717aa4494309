# hal_runtime: the motion model (skeletons, clips), file formats (BVH,
# ASF/AMC), forward kinematics.
add_library(hal_runtime
  bvh_profile.cpp
  forward_kinematics.cpp
  rotation.cpp
  skeleton.cpp
  unwrap.cpp)
target_link_libraries(hal_runtime PUBLIC hal_diagnostics Eigen3::Eigen fmt::fmt)

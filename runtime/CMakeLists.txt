# hal_runtime: the motion model (skeletons, clips), file formats (BVH,
# ASF/AMC), forward kinematics.
add_library(hal_runtime
  amc_reader.cpp
  amc_writer.cpp
  asf_reader.cpp
  bvh_profile.cpp
  bvh_reader.cpp
  body_axes.cpp
  bvh_writer.cpp
  forward_kinematics.cpp
  huge_pages.cpp
  mirror.cpp
  rotation.cpp
  skeleton.cpp
  unwrap.cpp
  value_text.cpp)
target_link_libraries(hal_runtime PUBLIC hal_diagnostics Eigen3::Eigen fmt::fmt)

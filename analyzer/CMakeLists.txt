# hal_analyzer: motion capture -> curves -> segments -> script (issue 4).
add_library(hal_analyzer
  analyze.cpp
  curves.cpp
  cutoff.cpp
  glitches.cpp
  cyclic_word.cpp
  derivatives.cpp
  dof_selection.cpp
  lowpass.cpp
  segments.cpp
  track_builder.cpp)
# FFTW: the DST-I of any length in O(n log n) (Eigen's FFT takes O(n²) on
# prime lengths; README.md, docs/analyzer.md)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
# the paper's atom shapes: the fidelity bound of the artifact rules (segments.hpp)
target_link_libraries(hal_analyzer PUBLIC hal_runtime hal_grammar Eigen3::Eigen PRIVATE hal_atom_shape PkgConfig::FFTW3)

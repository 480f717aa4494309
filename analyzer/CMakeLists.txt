# hal_analyzer: motion capture -> curves -> segments -> script (issue 4).
add_library(hal_analyzer lowpass.cpp)
target_link_libraries(hal_analyzer PUBLIC Eigen3::Eigen)

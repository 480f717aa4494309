# hal_diagnostics: source files with line tables, diagnostics, their rendering.
add_library(hal_diagnostics closest_name.cpp source_file.cpp diagnostic.cpp error_budget.cpp render.cpp)
target_link_libraries(hal_diagnostics PUBLIC fmt::fmt nlohmann_json::nlohmann_json)

# The fuzz targets (fuzz/<name>.cpp, docs/fuzzing.md) and the libraries each
# links: shared by the libFuzzer build (fuzz/CMakeLists.txt, HAL_FUZZ=ON) and
# the replay runners every build makes (tests/fuzz/CMakeLists.txt).
set(HAL_FUZZ_TARGETS notation bvh asf amc mot halb synth)
set(HAL_FUZZ_LIBRARIES_notation hal_compose hal_grammar hal_runtime)
set(HAL_FUZZ_LIBRARIES_bvh hal_runtime)
set(HAL_FUZZ_LIBRARIES_asf hal_runtime)
set(HAL_FUZZ_LIBRARIES_amc hal_runtime)
set(HAL_FUZZ_LIBRARIES_mot hal_measures hal_runtime)
set(HAL_FUZZ_LIBRARIES_halb hal_codec hal_grammar)
set(HAL_FUZZ_LIBRARIES_synth hal_compiler hal_grammar hal_runtime fmt::fmt)

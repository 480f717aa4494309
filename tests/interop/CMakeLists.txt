# Interop tests (label `interop`, docs/interop.md): the BVH files we write
# load with no error or warning in Blender, three.js's BVHLoader and Assimp,
# and our forward kinematics agrees with Blender's on real corpus files.
# Added by tests/CMakeLists.txt when HAL_INTEROP is ON.
foreach(tool blender assimp node)
  string(TOUPPER ${tool} var)
  find_program(HAL_${var} ${tool})
  if(NOT HAL_${var})
    message(FATAL_ERROR "HAL_INTEROP is ON but '${tool}' was not found: install blender, assimp-utils, "
                        "nodejs and npm (bash .ci/install-deps), or configure with -DHAL_INTEROP=OFF")
  endif()
endforeach()
find_package(Python3 REQUIRED COMPONENTS Interpreter)

# three.js is installed by .ci/install-deps from the npm registry (like the
# Debian packages, never during the build, never committed) into
# HAL_NODE_MODULES; the version pinned there is the one the docs quote.
set(node_modules ${HAL_NODE_MODULES})
if(NOT EXISTS ${node_modules}/three/examples/jsm/loaders/BVHLoader.js)
  message(FATAL_ERROR "HAL_INTEROP is ON but three.js is not in ${node_modules}: run 'bash .ci/install-deps' "
                      "(or set -DHAL_NODE_MODULES=...), or configure with -DHAL_INTEROP=OFF")
endif()

add_executable(hal_fk_dump fk_dump.cpp)
target_link_libraries(hal_fk_dump PRIVATE hal_runtime)

set(here ${CMAKE_CURRENT_SOURCE_DIR})
set(work ${CMAKE_CURRENT_BINARY_DIR}/work)
set(written ${CMAKE_CURRENT_BINARY_DIR}/written)
set(driver ${Python3_EXECUTABLE} ${here}/interop_test.py)
file(MAKE_DIRECTORY ${work} ${written})
set(mocap ${HAL_MOCAP_DIR})

# The three loads of one file, each a test: interop.load.<tool>.<name>.
# SOURCE is the corpus file it was written from (the tests skip when it is
# absent), FIXTURE the fixture that writes it.
function(interop_load_tests name file)
  cmake_parse_arguments(L "" "SOURCE;FIXTURE" "" ${ARGN})
  set(blender ${HAL_BLENDER} -b --factory-startup --python-exit-code 1 -P ${here}/blender_positions.py
              -- ${file} ${work}/load.blender.${name}.csv)
  set(threejs ${HAL_NODE} ${here}/threejs_load.mjs ${file})
  set(assimp ${Python3_EXECUTABLE} ${here}/assimp_load.py ${HAL_ASSIMP} ${file})
  foreach(tool blender threejs assimp)
    set(test interop.load.${tool}.${name})
    if(L_SOURCE)
      add_test(NAME ${test} COMMAND ${driver} load ${L_SOURCE} -- ${${tool}})
    else()
      add_test(NAME ${test} COMMAND ${${tool}})
    endif()
    set_tests_properties(${test} PROPERTIES LABELS interop SKIP_RETURN_CODE 77 TIMEOUT 300
                         ENVIRONMENT "NODE_PATH=${node_modules}")
    if(L_FIXTURE)
      set_tests_properties(${test} PROPERTIES FIXTURES_REQUIRED ${L_FIXTURE})
    endif()
  endforeach()
endfunction()

# Our FK against Blender's on one BVH file: interop.fk_vs_blender.<name>.
# SOURCE and FIXTURE as above, for a written file.
function(interop_fk_test name file)
  cmake_parse_arguments(F "" "SOURCE;FIXTURE" "" ${ARGN})
  set(test interop.fk_vs_blender.${name})
  set(source)
  if(F_SOURCE)
    set(source --source ${F_SOURCE})
  endif()
  add_test(NAME ${test}
    COMMAND ${driver} fk-vs-blender ${HAL_BLENDER} $<TARGET_FILE:hal_fk_dump> ${file} ${work}/fk.${name} ${source})
  set_tests_properties(${test} PROPERTIES LABELS interop SKIP_RETURN_CODE 77 TIMEOUT 600)
  if(F_FIXTURE)
    set_tests_properties(${test} PROPERTIES FIXTURES_REQUIRED ${F_FIXTURE})
  endif()
endfunction()

# ---- 1. the corpus: our FK against Blender's, on every frame ----------------
set(corpus_bvh
  daz_08_01              cmu-bvh/daz-friendly/08/08_01.bvh
  daz_10_01              cmu-bvh/daz-friendly/10/10_01.bvh
  bandai_walk_normal_001 bandai-namco/dataset-1/dataset-1_walk_normal_001.bvh
  bandai_kick_normal_001 bandai-namco/dataset-1/dataset-1_kick_normal_001.bvh
  amc2bvh_16_01          cmu-bvh/amc2bvh-raw/16/16_01.bvh)
set(corpus_amc
  amc_16_01              cmu-amc/16/16_01.amc                           cmu-amc/16/16.asf
  hdm05_bd_squat         hdm05/bd/HDM_bd_squat1Reps_001_120.amc        hdm05/bd/HDM_bd.asf)

set(list ${corpus_bvh})
while(list)
  list(POP_FRONT list name path)
  interop_fk_test(${name} ${mocap}/${path})
endwhile()

# ---- 2. the files we write: `hal convert` of the corpus files above ---------
# One setup test per file, interop.convert.<name>, writes written/<name>.bvh
# (fixtures interop_files, all of them, and interop_files.<name>); the loads
# and our FK against Blender's on that file need interop_files.<name>.
# (The Bandai files lose their placeholder root joint_Root on the way: see
# to_bvh_profile in runtime/bvh.hpp. The FK comparison matches joints by name.)
set(list ${corpus_bvh})
while(list)
  list(POP_FRONT list name path)
  list(APPEND written_files ${name} ${mocap}/${path} NONE)
endwhile()
set(list ${corpus_amc})
while(list)
  list(POP_FRONT list name path asf)
  list(APPEND written_files ${name} ${mocap}/${path} ${mocap}/${asf})
endwhile()
while(written_files)
  list(POP_FRONT written_files name source asf)
  set(output ${written}/${name}.bvh)
  if(asf STREQUAL "NONE")
    set(asf)
  endif()
  add_test(NAME interop.convert.${name} COMMAND ${driver} convert $<TARGET_FILE:hal> ${source} ${output} ${asf})
  set_tests_properties(interop.convert.${name} PROPERTIES
    LABELS interop SKIP_RETURN_CODE 77 FIXTURES_SETUP "interop_files;interop_files.${name}")
  interop_load_tests(${name} ${output} SOURCE ${source} FIXTURE interop_files.${name})
  interop_fk_test(written.${name} ${output} SOURCE ${source} FIXTURE interop_files.${name})
endwhile()

# ---- 3. the hand-written skeleton in the repository -------------------------
interop_load_tests(humanoid ${CMAKE_SOURCE_DIR}/examples/skeletons/humanoid.bvh)
interop_fk_test(humanoid ${CMAKE_SOURCE_DIR}/examples/skeletons/humanoid.bvh)

# ---- 4. compiled motion: `hal compile` of the examples, `hal roundtrip` of corpus clips
# One setup test per file, interop.compiled.<name>, writes written/compiled_<name>.bvh
# (fixtures interop_compiled, all of them, and interop_compiled.<name>); the loads
# and our FK against Blender's on that file need interop_compiled.<name>. hal
# writes the file whole or not at all, and a failed setup test keeps the tests
# that need it from running, so no file of an earlier run can stand in.
set(compiled_examples walk wave jump squat sequence)
set(compiled_methods smooth paper)
set(compiled_corpus
  amc_16_15              cmu-amc/16/16_15.amc
  bandai_walk_normal_001 bandai-namco/dataset-1/dataset-1_walk_normal_001.bvh)

foreach(example ${compiled_examples})
  foreach(method ${compiled_methods})
    set(name ${example}_${method})
    set(output ${written}/compiled_${name}.bvh)
    add_test(NAME interop.compiled.${name}
      COMMAND $<TARGET_FILE:hal> compile ${CMAKE_SOURCE_DIR}/examples/${example}.hal -o ${output} --method ${method})
    set_tests_properties(interop.compiled.${name} PROPERTIES
      LABELS interop FIXTURES_SETUP "interop_compiled;interop_compiled.${name}")
    interop_load_tests(compiled_${name} ${output} FIXTURE interop_compiled.${name})
    interop_fk_test(compiled_${name} ${output} FIXTURE interop_compiled.${name})
  endforeach()
endforeach()

set(list ${compiled_corpus})
while(list)
  list(POP_FRONT list clip path)
  set(source ${mocap}/${path})
  foreach(method ${compiled_methods})
    set(name roundtrip_${clip}_${method})
    set(output ${written}/compiled_${name}.bvh)
    add_test(NAME interop.compiled.${name}
      COMMAND ${driver} load ${source} -- $<TARGET_FILE:hal> roundtrip ${source} -o ${output} --method ${method})
    set_tests_properties(interop.compiled.${name} PROPERTIES
      LABELS interop SKIP_RETURN_CODE 77 FIXTURES_SETUP "interop_compiled;interop_compiled.${name}")
    interop_load_tests(compiled_${name} ${output} SOURCE ${source} FIXTURE interop_compiled.${name})
    interop_fk_test(compiled_${name} ${output} SOURCE ${source} FIXTURE interop_compiled.${name})
  endforeach()
endwhile()

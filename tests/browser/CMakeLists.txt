# Browser tests of hal view (label browser, docs/view.md): pages made from an
# example script, a CMU AMC capture with --roundtrip and a Bandai BVH, opened
# in headless Chromium (Debian's) driven by playwright-core (npm, pinned, in
# HAL_NODE_MODULES; both installed by .ci/install-deps). Added by
# tests/CMakeLists.txt when HAL_BROWSER is ON.
if(NOT HAL_CHROMIUM OR NOT HAL_NODE)
  message(FATAL_ERROR "HAL_BROWSER is ON but chromium or node was not found: install chromium, nodejs and npm "
                      "(bash .ci/install-deps), or configure with -DHAL_BROWSER=OFF")
endif()
if(NOT EXISTS ${HAL_NODE_MODULES}/playwright-core/package.json)
  message(FATAL_ERROR "HAL_BROWSER is ON but playwright-core is not in ${HAL_NODE_MODULES}: run 'bash .ci/install-deps' "
                      "(or set -DHAL_NODE_MODULES=...), or configure with -DHAL_BROWSER=OFF")
endif()
if(NOT HAL_VIEW_HAS_THREE)
  message(FATAL_ERROR "HAL_BROWSER is ON but hal view was built without three.js (HAL_THREE_DIR): run "
                      "'bash .ci/install-deps', or configure with -DHAL_BROWSER=OFF")
endif()

add_executable(hal_view_fk_dump view_fk_dump.cpp)
target_link_libraries(hal_view_fk_dump PRIVATE hal_compiler hal_runtime)

set(here ${CMAKE_CURRENT_SOURCE_DIR})
set(output ${CMAKE_CURRENT_BINARY_DIR}/output)
set(mocap ${HAL_MOCAP_DIR})
function(browser_test name)
  add_test(NAME browser.view.${name}
    COMMAND ${HAL_NODE} ${here}/view_test.mjs --hal $<TARGET_FILE:hal> --dump $<TARGET_FILE:hal_view_fk_dump>
            --out ${output} --name ${name} ${ARGN})
  set_tests_properties(browser.view.${name} PROPERTIES LABELS browser SKIP_RETURN_CODE 77 TIMEOUT 300
                       ENVIRONMENT "NODE_PATH=${HAL_NODE_MODULES};HAL_CHROMIUM=${HAL_CHROMIUM}")
endfunction()

set(examples ${CMAKE_SOURCE_DIR}/examples)
browser_test(script_walk --ref compile:${examples}/walk.hal --track LeftKnee.Xrotation
             -- view ${examples}/walk.hal)
set(amc ${mocap}/cmu-amc/16/16_15.amc)
set(asf ${mocap}/cmu-amc/16/16.asf)
browser_test(amc_16_15_roundtrip --require ${amc} --require ${asf}
             --ref amc:${amc}:${asf} --ref amc-roundtrip:${amc}:${asf} --track rtibia.rx
             -- view ${amc} --asf ${asf} --roundtrip)
set(bandai ${mocap}/bandai-namco/dataset-1/dataset-1_walk_normal_001.bvh)
browser_test(bandai_walk_normal_001 --require ${bandai} --ref bvh:${bandai}
             -- view ${bandai})

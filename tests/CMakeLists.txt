include(GoogleTest)
# One test executable per library, from tests/<library>/*_test.cpp (tests mirror the tree).
function(tabv_test_suite folder library)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cpp)
  if(sources)
    add_executable(tabv_${folder}_tests ${sources})
    target_include_directories(tabv_${folder}_tests PRIVATE ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(tabv_${folder}_tests PRIVATE ${library} ${ARGN} GTest::gtest_main GTest::gmock)
    target_compile_definitions(tabv_${folder}_tests PRIVATE
      TABV_SOURCE_DIR="${CMAKE_SOURCE_DIR}" TABV_BINARY_DIR="${CMAKE_BINARY_DIR}")
    gtest_discover_tests(tabv_${folder}_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  endif()
endfunction()

tabv_test_suite(scenarios tabv_scenarios)
tabv_test_suite(vehicle tabv_vehicle)
tabv_test_suite(algorithms tabv_algorithms)
tabv_test_suite(harness tabv_harness PNG::PNG nlohmann_json::nlohmann_json)

# Google Benchmark programs: one per tests/bench/bench_*.cpp. Built, never run by ctest:
# speed is measured, not asserted (README, performance section).
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_*.cpp)
foreach(src ${bench_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE tabv_harness benchmark::benchmark TBB::tbb PkgConfig::BULLET)
  target_compile_definitions(${name} PRIVATE TABV_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endforeach()

# The CLI tests run the real executable.
if(TARGET tabv_harness_tests)
  add_dependencies(tabv_harness_tests tabvbench)
endif()

# The Slurm job-array test (issue 6): a real single-node Slurm started by the script itself.
add_test(NAME SlurmJobArraySweepEqualsLocalSweep
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_sweep_test.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR})
set_tests_properties(SlurmJobArraySweepEqualsLocalSweep PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900 RUN_SERIAL TRUE)

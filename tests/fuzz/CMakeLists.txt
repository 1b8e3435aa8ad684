# libFuzzer targets (issue 15), one per reader of user input: tests/fuzz/fuzz_<reader>.cpp ->
# fuzz_<reader>. Built only with -DTABV_FUZZ=ON by clang, the libraries instrumented with
# -fsanitize=fuzzer-no-link,address,undefined (scripts/fuzz.sh sets the flags).
file(GLOB fuzz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(src ${fuzz_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE tabv_harness nlohmann_json::nlohmann_json)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endforeach()

# tabv_harness: wires world and algorithms together; owns files, processes, the CLI.
file(GLOB TABV_HARNESS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM TABV_HARNESS_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(tabv_harness STATIC ${TABV_HARNESS_SOURCES})
target_include_directories(tabv_harness PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(tabv_harness
  PUBLIC tabv_algorithms tabv_vehicle tabv_scenarios
  PRIVATE PNG::PNG PkgConfig::OSMESA tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json spdlog::spdlog TBB::tbb CLI11::CLI11)
target_compile_definitions(tabv_harness PRIVATE TABV_GIT_COMMIT="${TABV_GIT_COMMIT}"
  TABV_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
tabv_warnings(tabv_harness)

add_executable(tabvbench main.cpp)
target_link_libraries(tabvbench PRIVATE tabv_harness CLI11::CLI11 spdlog::spdlog nlohmann_json::nlohmann_json)
target_compile_definitions(tabvbench PRIVATE TABV_GIT_COMMIT="${TABV_GIT_COMMIT}")
tabv_warnings(tabvbench)

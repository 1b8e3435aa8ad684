# tabv_scenarios: the world. Scene specs (TOML), building meshes (CGAL), ground truth,
# the Bullet static world and the OSMesa scene drawing. Never includes algorithms/.
# Sources are globbed so each module owner adds files without touching this list.
file(GLOB TABV_SCENARIOS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(tabv_scenarios STATIC ${TABV_SCENARIOS_SOURCES})
target_include_directories(tabv_scenarios PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(tabv_scenarios
  PUBLIC Eigen3::Eigen PkgConfig::BULLET
  PRIVATE CGAL::CGAL tomlplusplus::tomlplusplus PkgConfig::OSMESA nlohmann_json::nlohmann_json spdlog::spdlog)
target_compile_definitions(tabv_scenarios PRIVATE TABV_SPEC_DIR="${CMAKE_CURRENT_SOURCE_DIR}/specs")
tabv_warnings(tabv_scenarios)

# tabv_algorithms: what the robot thinks. Sees scans, poses and vehicle/model.hpp only:
# never Bullet, CGAL, OSMesa or the ground truth (ARCHITECTURE.md).
file(GLOB_RECURSE TABV_ALGORITHMS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(tabv_algorithms STATIC ${TABV_ALGORITHMS_SOURCES})
target_include_directories(tabv_algorithms PUBLIC ${CMAKE_SOURCE_DIR} ${OCTOMAP_INCLUDE_DIRS})
# vehicle/model.hpp only (tabv_vehicle_model): algorithms and its tests link without Bullet or GL.
target_link_libraries(tabv_algorithms PUBLIC tabv_vehicle_model Eigen3::Eigen ${OCTOMAP_LIBRARIES}
                      PRIVATE spdlog::spdlog)
tabv_warnings(tabv_algorithms)

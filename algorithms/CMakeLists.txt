# tabv_algorithms: what the robot thinks. Sees scans, poses and vehicle/model.hpp only:
# never Bullet, CGAL, OSMesa or the ground truth (ARCHITECTURE.md).
file(GLOB_RECURSE TABV_ALGORITHMS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# vehicle/model.hpp's functions (sensor_by_name, ray_directions, for_modality) are plain-data
# code without Bullet: compiled in here as well, so algorithms and its tests link without
# tabv_vehicle. (Both archives hold the same object; a linker pulls only one of them.)
list(APPEND TABV_ALGORITHMS_SOURCES ${CMAKE_SOURCE_DIR}/vehicle/model.cpp)
add_library(tabv_algorithms STATIC ${TABV_ALGORITHMS_SOURCES})
target_include_directories(tabv_algorithms PUBLIC ${CMAKE_SOURCE_DIR} ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(tabv_algorithms PUBLIC Eigen3::Eigen ${OCTOMAP_LIBRARIES} PRIVATE spdlog::spdlog)
tabv_warnings(tabv_algorithms)

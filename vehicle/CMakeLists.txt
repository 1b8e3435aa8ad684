# tabv_vehicle_model: vehicle/model.hpp's plain data and functions (sensor_by_name,
# ray_directions, for_modality, VehicleParams): no Bullet, no GL. The only part of vehicle/
# that algorithms/ may use (ARCHITECTURE.md), so it is its own library both link.
add_library(tabv_vehicle_model STATIC ${CMAKE_CURRENT_SOURCE_DIR}/model.cpp)
target_include_directories(tabv_vehicle_model PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(tabv_vehicle_model PUBLIC Eigen3::Eigen)
tabv_warnings(tabv_vehicle_model)

# tabv_vehicle: the TABV's body, controller, meter and sensors (Bullet ray casts or an
# OSMesa render).
file(GLOB TABV_VEHICLE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM TABV_VEHICLE_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/model.cpp)
add_library(tabv_vehicle STATIC ${TABV_VEHICLE_SOURCES})
target_include_directories(tabv_vehicle PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(tabv_vehicle
  PUBLIC tabv_vehicle_model tabv_scenarios Eigen3::Eigen PkgConfig::BULLET
  PRIVATE TBB::tbb PkgConfig::OSMESA spdlog::spdlog)
tabv_warnings(tabv_vehicle)

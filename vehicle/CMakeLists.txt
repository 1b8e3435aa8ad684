# tabv_vehicle: the TABV's body, controller, meter and sensors (Bullet ray casts or an
# OSMesa depth render). model.hpp is plain data and is the only header algorithms/ may include.
file(GLOB TABV_VEHICLE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(tabv_vehicle STATIC ${TABV_VEHICLE_SOURCES})
target_include_directories(tabv_vehicle PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(tabv_vehicle
  PUBLIC tabv_scenarios Eigen3::Eigen PkgConfig::BULLET
  PRIVATE TBB::tbb PkgConfig::OSMESA spdlog::spdlog)
tabv_warnings(tabv_vehicle)

find_package(fcl REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(assimp REQUIRED)  # Debian libassimp-dev: 3-D map meshes (OBJ, STL)

file(GLOB HB_ENVIRONMENTS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(hb_environments ${HB_ENVIRONMENTS_SOURCES})
target_link_libraries(hb_environments PUBLIC hb_geometry hb_plants hb_core yaml-cpp PRIVATE hb_warnings)
# FCL stays out of the public headers (ObstacleField uses a pimpl): link it privately.
target_link_libraries(hb_environments PRIVATE fcl)
target_link_libraries(hb_environments PRIVATE assimp::assimp)
hb_precompile(hb_environments)

find_package(fcl REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(assimp REQUIRED)  # Debian libassimp-dev: 3-D map meshes (OBJ, STL)

add_library(hb_environments
  blocking_blade.cpp
  environment_loader.cpp
  spatial_map_reader.cpp
  map_reader.cpp
  multi_target_environment.cpp
  obstacle_field.cpp
  planar_shape_table.cpp
  spatial_shape_table.cpp
  obstacle_widths.cpp
  fcl_broadphase_query.cpp
  triangle_mesh3d.cpp
  barrier_widths.cpp
  support_pairs.cpp
  vehicle_reader.cpp
  yaml_fields.cpp)
target_link_libraries(hb_environments PUBLIC hb_geometry hb_plants hb_core yaml-cpp PRIVATE hb_warnings)
# FCL stays out of the public headers (ObstacleField uses a pimpl): link it privately.
target_link_libraries(hb_environments PRIVATE fcl)
target_link_libraries(hb_environments PRIVATE assimp::assimp)
hb_precompile(hb_environments)

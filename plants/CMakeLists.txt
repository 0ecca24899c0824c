add_library(hb_plants
  double_integrator_plant.cpp
  plant_noise.cpp
  plant_registry.cpp
  realised_controller.cpp
  single_integrator_plant.cpp
  unicycle_plant.cpp
  vehicle_spec.cpp)
target_include_directories(hb_plants PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hb_plants PUBLIC hb_core PRIVATE hb_warnings)
hb_precompile(hb_plants)

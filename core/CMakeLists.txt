add_library(hb_core
  closed_loop.cpp
  small_qp.cpp
  hybrid_arc.cpp
  integrator.cpp
  limits.cpp
  input_file.cpp
  utf8.cpp
  noise_model.cpp
  polyline_boundary.cpp
  stable_manifold_adversary.cpp
  simulator.cpp)
target_include_directories(hb_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hb_core PUBLIC Eigen3::Eigen PRIVATE hb_warnings)
hb_precompile(hb_core)

add_library(hb_controllers
  barrier_lyapunov.cpp
  
  gradient_controller.cpp
  hybrid_lyapunov_controller.cpp
  blade_hybrid_controller.cpp
  avoidance_hybrid_controller.cpp
  cbf_qp_controller.cpp
  cbf_equilibria.cpp
  obstacle_piece.cpp
  avoidance_law.cpp
  navigation_function.cpp
  potential_field.cpp)
target_link_libraries(hb_controllers PUBLIC hb_core hb_environments PRIVATE hb_warnings)
hb_precompile(hb_controllers)

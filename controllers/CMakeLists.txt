add_library(hb_controllers
  hybrid_lyapunov_controller.cpp
  robustness_margins.cpp)
target_link_libraries(hb_controllers PUBLIC hb_core hb_environments PRIVATE hb_warnings)

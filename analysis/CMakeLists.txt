# hb_analysis: analysis of controllers and of trial batches - critical points of a Lyapunov
# function, contours (marching squares) and the distances between zero sets behind the robustness
# margins (of Example 5.1 and per saddle on maps), and the statistics of pass/fail batches (Wilson
# interval, the noise-tolerance search). Above hb_controllers, below hb_experiment.
add_library(hb_analysis
  contour_grid.cpp
  contours.cpp
  critical_points.cpp
  critical_points_nd.cpp
  equilibria.cpp
  map_margins.cpp
  newton_projector.cpp
  planar_newton.cpp
  robustness_margins.cpp
  segment_buckets.cpp
  stable_manifold_curve.cpp
  success_rate.cpp
  tolerance_search.cpp
  zero_set_distance.cpp)
target_link_libraries(hb_analysis PUBLIC hb_controllers hb_environments hb_geometry hb_core
                                  PRIVATE hb_warnings)
hb_precompile(hb_analysis)

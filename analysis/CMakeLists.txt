# hb_analysis: analysis of controllers and of trial batches - critical points of a Lyapunov
# function, contours (marching squares) and the distances between zero sets behind the robustness
# margins (of Example 5.1 and per saddle on maps), and the statistics of pass/fail batches (Wilson
# interval, the noise-tolerance search). Above hb_controllers, below hb_experiment.
file(GLOB HB_ANALYSIS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(hb_analysis ${HB_ANALYSIS_SOURCES})
target_link_libraries(hb_analysis PUBLIC hb_controllers hb_environments hb_geometry hb_core
                                  PRIVATE hb_warnings)
hb_precompile(hb_analysis)

# hb_experiment: the experiment layer - problems on maps and paper examples, trials, noise
# models by name, the tolerance sweep, the trap search, result writers and the environment
# report. No command-line parsing here (that is bench/cli); errors name the field.
file(GLOB HB_EXPERIMENT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(hb_experiment ${HB_EXPERIMENT_SOURCES})
target_link_libraries(hb_experiment PUBLIC hb_contenders hb_planners hb_analysis hb_controllers hb_environments hb_core
                                           nlohmann_json::nlohmann_json Threads::Threads
                                    PRIVATE hb_warnings)
hb_precompile(hb_experiment <nlohmann/json.hpp>)

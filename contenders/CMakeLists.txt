# hb_contenders: the contender registry - each contender's parameters, where it applies and how
# it builds its controller or planner on a map (the map fields they share: construction/).
file(GLOB HB_CONTENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(hb_contenders ${HB_CONTENDER_SOURCES})
target_link_libraries(hb_contenders PUBLIC hb_construction hb_planners hb_analysis hb_controllers hb_environments hb_core
                                    PRIVATE hb_warnings)
hb_precompile(hb_contenders)

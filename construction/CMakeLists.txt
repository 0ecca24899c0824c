# hb_construction: what the contenders are built from on a map - the map fields every contender
# shares (distance fields, barrier, critical points) and the two-region hybrid construction with
# its blades, walls and trap search. Above hb_analysis and hb_controllers, below hb_contenders.
file(GLOB HB_CONSTRUCTION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(hb_construction ${HB_CONSTRUCTION_SOURCES})
target_link_libraries(hb_construction PUBLIC hb_analysis hb_controllers hb_environments hb_core
                                      PRIVATE hb_warnings)
hb_precompile(hb_construction)

file(GLOB HB_CONTROLLERS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(hb_controllers ${HB_CONTROLLERS_SOURCES})
target_link_libraries(hb_controllers PUBLIC hb_core hb_environments PRIVATE hb_warnings)
hb_precompile(hb_controllers)

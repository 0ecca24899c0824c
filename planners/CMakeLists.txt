# hb_planners: OMPL geometric planning on environment maps and the path-tracking controller.
file(GLOB HB_PLANNERS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(HB_PLANNERS_SOURCES)
  find_package(ompl REQUIRED)
  add_library(hb_planners ${HB_PLANNERS_SOURCES})
  target_include_directories(hb_planners SYSTEM PUBLIC ${OMPL_INCLUDE_DIRS})
  target_link_libraries(hb_planners PUBLIC hb_controllers hb_environments hb_core ${OMPL_LIBRARIES}
                                    PRIVATE hb_warnings)
  hb_precompile(hb_planners <ompl/base/SpaceInformation.h> <ompl/base/ProblemDefinition.h>
                            <ompl/base/ScopedState.h> <ompl/geometric/PathGeometric.h>)
else()
  add_library(hb_planners INTERFACE)
endif()

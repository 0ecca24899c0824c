# hb_geometry: plane geometry of points, segments and polygons (orientation, point-to-segment
# distance, point location, simplicity, convexity, convex decomposition, clipping). Depends only
# on hb_core (the include root) and Eigen; everything above it uses this one implementation.
file(GLOB HB_GEOMETRY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(hb_geometry ${HB_GEOMETRY_SOURCES})
target_link_libraries(hb_geometry PUBLIC hb_core Eigen3::Eigen PRIVATE hb_warnings)
hb_precompile(hb_geometry)

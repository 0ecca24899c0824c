# hb_geometry: plane geometry of points, segments and polygons (orientation, point-to-segment
# distance, point location, simplicity, convexity, convex decomposition, clipping). Depends only
# on hb_core (the include root) and Eigen; everything above it uses this one implementation.
add_library(hb_geometry
  convex_decomposition.cpp
  length_tolerance.cpp
  orientation.cpp
  point_in_polygon.cpp
  polygon.cpp
  polygon_clipping.cpp
  segment.cpp)
target_link_libraries(hb_geometry PUBLIC hb_core Eigen3::Eigen PRIVATE hb_warnings)
hb_precompile(hb_geometry)

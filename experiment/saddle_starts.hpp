// Saddle starts: the points a saddle-start set (and `--start saddle<i>_s<k>`) puts next to each
// decision boundary of a Problem - the saddle itself (or its SaddleBoundary::startAt) and `count`
// offsets on each side along the stable-manifold tangent (`_s<k>`) and across it (`_u<k>`), spaced
// radius / count (metres). On 3-D maps the stable manifold is a curve and the unstable subspace a
// plane: `_s<k>` along the curve's tangent, `_u<k>` and `_v<k>` along the plane's two basis
// vectors.
#pragma once

#include <string>
#include <vector>

#include "experiment/problem.hpp"

namespace hb {

struct NamedPoint {
  std::string name;
  Vec x;
};

// The starts of `saddles`, named saddle<i>..., i counting from `first`, each name followed by
// `tag` (e.g. "@cbf-qp": whose saddle it is; empty for the map's own).
std::vector<NamedPoint> saddleStarts(const std::vector<Problem::SaddleBoundary>& saddles,
                                     double radius, int count, const std::string& tag = "");
// The starts of the map's saddles (Problem::saddles).
std::vector<NamedPoint> saddleStarts(const Problem& p, double radius = 0.01, int count = 2);

}  // namespace hb

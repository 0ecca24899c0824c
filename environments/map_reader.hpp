// MapReader: what the planar and the 3-D map loaders (environment_loader.cpp,
// spatial_map_reader.cpp) read alike, written once for a map of `dimension` 2 or 3: points
// with the coordinate bound, lengths and ranges, bounded lists, the workspace box, the
// `controller:` block (barrier width against the workspace diagonal, the paper's mu, lambda,
// gamma), named starts and unique names. The shape tables (circle, box, polygon; sphere, box,
// cylinder, capsule, mesh) stay with each loader. Every refusal is a FileError `FILE:LINE: FIELD:
// reason` (yaml_fields.hpp); ranges are map_limits.hpp's. Metres.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "core/vec.hpp"
#include "environments/environment_spec.hpp"  // MapControllerParameters
#include "environments/yaml_fields.hpp"

namespace hb {

class MapReader : public YamlReader {
 public:
  MapReader(std::string file, int dimension) : YamlReader(std::move(file)), n_(dimension) {}
  int dimension() const { return n_; }

  // A point of dimension() coordinates, each within the coordinate bound.
  Vec position(const Field& f) const;
  // A number in [lo, hi]; `what` follows the range in the message (" m").
  double inRange(const Field& f, double lo, double hi, const std::string& what) const;
  // A length in [kMinSize, kMaxSize] (the plain "must be > 0" first).
  double size(const Field& f) const;
  // A list of at most `max` items, refused by its length before any item is read.
  std::vector<Field> boundedList(const Field& f, std::size_t max, const std::string& what) const;
  // `bounds: {lo, hi}`: lo < hi and hi - lo >= kMinExtent in every coordinate.
  void bounds(const Field& f, Vec& lo, Vec& hi) const;
  // The `controller:` block `c` (null or absent: none) with the keys `allowed`: the barrier
  // width, given or the default, within the workspace-diagonal fractions of `diagonal` (a
  // missing one is blamed on `c`, else on `root`), mu > 1, lambda > 0, mu - lambda > 1,
  // gamma > 0, and the planar maps' wedge half angle in (0, 45] degrees when allowed.
  void controller(const Field* c, const Field& root, double diagonal,
                  const std::vector<std::string>& allowed, MapControllerParameters& out) const;
  // Refuses a point p, read from f, outside the map's bounds box. A loader whose maps have a
  // narrower workspace (the planar workspace disk) adds its own test.
  virtual void requireInBounds(const Field& f, const Vec& p, const EnvironmentSpec& spec) const;
  // `{name, position}`: a named start at a point requireInBounds admits.
  NamedStart start(const Field& f, const EnvironmentSpec& spec) const;

 private:
  void barrierWidth(const MapView& view, const Field& blame, double diagonal,
                    MapControllerParameters& out) const;
  int n_;
};

// Names must be unique within a list, so later messages and result rows can use them as keys.
template <typename Item>
void checkUniqueNames(const std::vector<Item>& items, const std::vector<Field>& fields,
                      const std::string& file) {
  std::map<std::string, int> seen;  // name -> line of its first use
  for (std::size_t i = 0; i < items.size(); ++i) {
    const int line = lineOf(fields[i].node["name"], fields[i].line);
    auto [it, fresh] = seen.emplace(items[i].name, line);
    if (fresh) continue;
    throw FileError(file, line, fields[i].path + ".name",
                    "duplicate name \"" + items[i].name + "\" (first at line " +
                        std::to_string(it->second) + ")");
  }
}

}  // namespace hb

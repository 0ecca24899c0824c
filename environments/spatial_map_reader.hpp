// The 3-D branch of the map loader (environments/environment_loader.hpp): reads the tree of a
// file with `dimension: 3` into an EnvironmentSpec whose shape table is `solids`, with the planar
// maps' conventions (map_reader.hpp). Every refusal is a FileError `FILE:LINE: FIELD: reason`.
#pragma once

#include <string>

#include <yaml-cpp/yaml.h>

#include "environments/environment_spec.hpp"

namespace hb {

// `root` is the parsed file, a YAML map; mesh files are resolved relative to the folder of
// `fileName`. Throws FileError.
EnvironmentSpec readSpatialMap(const YAML::Node& root, const std::string& fileName);

}  // namespace hb

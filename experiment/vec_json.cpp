#include "experiment/vec_json.hpp"

namespace hb {

nlohmann::json vecJson(const Vec& v) {
  nlohmann::json j = nlohmann::json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) j.push_back(v[i]);
  return j;
}

}  // namespace hb

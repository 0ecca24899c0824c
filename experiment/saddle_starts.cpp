#include "experiment/saddle_starts.hpp"

namespace hb {

std::vector<NamedPoint> saddleStarts(const Problem& p, double radius, int count) {
  std::vector<NamedPoint> out;
  for (std::size_t i = 0; i < p.saddles.size(); ++i) {
    const auto& s = p.saddles[i];
    const std::string base = "saddle" + std::to_string(i);
    out.push_back({base, s.saddle});
    if (s.unstable.cols() > 0) {  // 3-D: along the stable curve and across it, in its plane
      for (int k = -count; k <= count; ++k) {
        if (k == 0) continue;
        const double off = radius * k / count;
        out.push_back({base + "_s" + std::to_string(k), s.saddle + off * s.stable});
        for (Eigen::Index c = 0; c < s.unstable.cols(); ++c)
          out.push_back(
              {base + "_" + std::string(1, static_cast<char>('u' + c)) + std::to_string(k),
               s.saddle + off * Vec(s.unstable.col(c))});
      }
      continue;
    }
    const Vec n = s.boundary->normal(s.saddle);
    Vec t(2);
    t << -n[1], n[0];  // along the stable manifold's tangent
    for (int k = -count; k <= count; ++k) {
      if (k == 0) continue;
      const double off = radius * k / count;
      out.push_back({base + "_s" + std::to_string(k), s.saddle + off * t});
      out.push_back({base + "_u" + std::to_string(k), s.saddle + off * n});
    }
  }
  return out;
}

}  // namespace hb

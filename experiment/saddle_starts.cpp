#include "experiment/saddle_starts.hpp"

namespace hb {

std::vector<NamedPoint> saddleStarts(const Problem& p, double radius, int count) {
  return saddleStarts(p.saddles, radius, count);
}

std::vector<NamedPoint> saddleStarts(const std::vector<Problem::SaddleBoundary>& saddles,
                                     double radius, int count, const std::string& tag) {
  std::vector<NamedPoint> out;
  for (std::size_t i = 0; i < saddles.size(); ++i) {
    const auto& s = saddles[i];
    const std::string base = "saddle" + std::to_string(i);
    const Vec at = s.startAt.size() > 0 ? s.startAt : s.saddle;
    out.push_back({base + tag, at});
    if (s.unstable.cols() > 0) {  // 3-D: along the stable curve and across it, in its plane
      for (int k = -count; k <= count; ++k) {
        if (k == 0) continue;
        const double off = radius * k / count;
        out.push_back({base + "_s" + std::to_string(k) + tag, s.saddle + off * s.stable});
        for (Eigen::Index c = 0; c < s.unstable.cols(); ++c)
          out.push_back(
              {base + "_" + std::string(1, static_cast<char>('u' + c)) + std::to_string(k) + tag,
               s.saddle + off * Vec(s.unstable.col(c))});
      }
      continue;
    }
    const Vec n = s.boundary->normal(at);
    Vec t(2);
    t << -n[1], n[0];  // along the stable manifold's tangent
    for (int k = -count; k <= count; ++k) {
      if (k == 0) continue;
      const double off = radius * k / count;
      out.push_back({base + "_s" + std::to_string(k) + tag, at + off * t});
      out.push_back({base + "_u" + std::to_string(k) + tag, at + off * n});
    }
  }
  return out;
}

}  // namespace hb

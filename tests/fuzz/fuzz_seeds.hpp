// The coarse critical-point search of the fuzz harnesses (hb::setCriticalSearchSeeds): a 6 x 6
// grid plus 8 random seeds instead of 60 x 60 plus 200. It still finds the saddle behind the disk
// of paper_ex52 (so blades, region fields and the trap search run) at about 1% of the cost.
#pragma once

namespace hb {
constexpr int kFuzzGridPerAxis = 6;
constexpr int kFuzzRandomSeeds = 8;
}  // namespace hb

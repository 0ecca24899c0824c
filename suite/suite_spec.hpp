// SuiteSpec: a benchmark suite as read from its YAML file - the product of environments,
// contenders (a controller or a planner with parameter sets), start sets, noise models, an eps
// grid and repeats, with the simulation limits, the goal radius and the tolerance rule.
//
// File format (lengths in metres, times in seconds; paths relative to the suite file):
//
//   name: paper                 # required plain name
//   seed: 20261216              # required integer >= 0; every trial's seed derives from it
//   description: "..."          # optional
//   vehicle: {max_speed: 2}     # optional: the speed bound (m/s) of every contender's vehicle,
//                               # over each map's own `vehicle:`; absent everywhere: unbounded
//                               # plant: single_integrator | unicycle | double_integrator, with
//                               # its bounds and realiser (plants/vehicle_spec.hpp); max_speed is
//                               # required in suites
//   environments:               # required, >= 1
//     - {name: ex51, example: "5.1"}                       # a paper example, or
//     - {name: paper_ex52, file: ../../environments/maps/paper_ex52.yaml,
//        vehicle: {max_speed: 2}}                          # an entry's vehicle wins
//   inapplicable: skip          # optional: skip (and report) cells where a contender does not
//                               # apply; default `refuse`: such a cell is the file's error
//   contenders:                 # required, >= 1; `controller` names a registered contender
//                               # (`hybridbench contenders` lists them with their parameters)
//     - {name: hybrid, controller: hybrid, mu: [2, 3], lambda: 0.7}  # lists make a grid
//     - {name: single-barrier, controller: single-barrier, max_speed: 0}  # own limit <= vehicle
//     - {name: switching, controller: switching}          # Example 5.1 only
//     - {name: rrtc, controller: ompl:RRTConnect, plan_time: 1, plan_iterations: 5000,
//        objective: length, simplify: true, clearance_margin: 0.01, replan_period: 0,
//        lookahead: 0.15, max_speed: 1}
//     # every other key is one of the contender's parameters (type, range and default from the
//     # registry); a list is allowed where the parameter says so (grid) and makes one contender
//     # per value, named <name>_<key><value>
//     # optional on any contender or start set: environments: [names] (default: all);
//     # on a contender: inapplicable: skip | refuse (over the suite's)
//   start_sets:                 # required, >= 1
//     - {name: named, kind: named}                # the map's starts (or names: [a, b])
//     - {name: pts, kind: points, points: [[0, 1], [0.5, 0.5]]}   # [x, y, z] on 3-D maps
//     - {name: saddle, kind: saddle, radius: 0.01, count: 2}  # the saddles of the single-barrier
//                                                             # V (Example 5.1: points on M);
//                                                             # saddles: N keeps the first N
//     - {name: grid, kind: grid, size: [6, 4], margin: 0.1}   # free-space points of a grid
//                               # (3-D maps: size [nx, ny, nz]; [nx, ny] takes nz = ny)
//     - {name: random, kind: random, count: 10}               # free-space points, seeded
//   noise:                      # required, >= 1
//     - {kind: zero}            # run once, at eps = 0: the nominal starts every tolerance of
//                               # the cell is scored over (added first when not listed)
//     - {kind: uniform, tau: 0.01, threshold: 0.9}   # threshold: success rate for tolerance
//     - {kind: gaussian, tau: 0.01, sigma: 0.005}
//     - {kind: binary, tau: 0.1}
//     - {kind: separatrix}
//     - {kind: mode-aware, tau: 0.01}                # only for contenders with a jump set
//     - {kind: gaussian, tau: 0.01, heading_eps: 0.05, velocity_eps: 0.05}
//       # the plant's further noise channels (rad, m/s), applied in the cells whose plant has
//       # them; a channel no cell's plant has is refused
//   eps: [0.001, 0.01, 0.05]    # required: a list > 0, {start: a, stop: b, step: h}, or
//                               # {start: a, stop: b, per_decade: k} (log-spaced, 3 digits,
//                               # b always the top)
//   trials: 4                   # repeats per start for random noise and planners (default 1)
//   horizon: 20                 # default 20
//   step: 0.01                  # the RK4 integration step (s), default 0.01
//   goal_radius: 0.1            # required, > the largest eps
//   max_jumps: 100000
//   chattering: {jumps: 50, window: 0.001}
//   tolerance: {threshold: 1.0, random_threshold: 0.9, resolution: 0.001, max_steps: 6}
//     # max_steps defaults to the bisection steps that refine every grid gap to the resolution;
//     # a smaller max_steps is refused (the declared resolution is the delivered one)
//   arcs: {start_sets: [saddle], noise: [zero, separatrix], eps: [0.01, 0.05], every: 10}
//     # which arcs to keep (repeat 0 only): eps is max | all | a list of grid eps
//
// Names (of the suite, environments, contenders, start sets) become file names: they start with
// a letter or digit, hold only letters, digits, '_', '-', '.', and have at most 64 characters.
//
// Limits (core/limits.hpp; past one the file is refused, naming the field and the limit):
//   trials <= 10000; max_jumps <= 1e7; chattering.jumps <= 100000; tolerance.max_steps <= 60;
//   eps: at most 10000 values (list or range); sigma <= 1e100;
//   grid: nx x ny <= 100000 points; random: count <= 10000 (each point up to 1000 draws);
//   saddle: count <= 1000 offsets per side;
//   a contender's mu x lambda x gamma <= 1000 combinations, and at most 10000 contenders in all;
//   plan_time <= 3600 s, plan_iterations <= 1e6, resolution >= 1e-6,
//   path_spacing 0 or >= the map's extent / 1e6;
//   per trial: horizon / step <= 1e7 integration steps (horizon <= 1e5 s at the default step),
//   horizon / tau <= 1e7 noise switches, horizon / replan_period <= 1e5 plans, and a kept arc
//   at most 1e6 samples (horizon / 0.01 / every + 2 jumps + 2 noise switches);
//   the whole suite at most 1e6 planned trials: every group counts starts x repeats x (number
//   of eps + tolerance.max_steps), a zero-noise group starts x repeats.
//
// Every refusal is a FileError `FILE:LINE: FIELD: reason` (see environments/yaml_fields.hpp).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/simulator.hpp"
#include "experiment/noise_registry.hpp"
#include "experiment/problem.hpp"

namespace hb {

struct SuiteEnvironment {
  std::string name;
  std::string example;                 // "5.1", or empty for a map file
  std::string file;                    // resolved path of the map file
  std::optional<VehicleSpec> vehicle;  // this entry's `vehicle:`, over the suite's and the map's
  int line = 0;
};

struct SuiteContender {
  std::string name;  // unique; a grid point's name carries its parameters: "hybrid_mu3"
  ControllerSpec controller;
  std::vector<std::string> environments;  // empty = all
  // Cells where the contender does not apply (NotApplicable) are skipped and listed in the
  // report rather than refused: the entry's `inapplicable: skip`, else the suite's.
  bool skipInapplicable = false;
  int entry = 0;  // index of its entry in the file's `contenders` list (error fields)
  int line = 0;
};

enum class StartSetKind { kNamed, kPoints, kSaddle, kGrid, kRandom };

struct SuiteStartSet {
  std::string name;
  StartSetKind kind = StartSetKind::kNamed;
  std::vector<std::string> names;    // named: empty = all of the map's starts
  std::vector<Vec> points;           // points: [x, y] on 2-D maps, [x, y, z] on 3-D maps
  double radius = 0.01;              // saddle: offsets up to radius (m)
  int count = 2;                     // saddle: offsets per side; random: number of points
  int saddles = 0;                   // saddle: at most this many saddles (0 = all), in the
                                     // order `hybridbench saddles` lists them
  std::array<int, 3> size{5, 5, 0};  // grid: nx, ny and, on 3-D maps, nz (0: nz = ny)
  double margin = 0.0;               // grid: inset from the bounds (m)
  std::vector<std::string> environments;
  int line = 0;
};

struct SuiteNoise {
  NoiseSpec spec;          // eps is set per trial
  double threshold = 1.0;  // success rate at which a trial cell counts as surviving
  int line = 0;
  bool random() const;  // draws from an RNG (uniform, gaussian)
};

struct ArcSelection {
  std::vector<std::string> startSets;  // empty = none
  std::vector<std::string> noise;      // noise kinds; empty = all
  bool allEps = false;                 // every eps run, bisection probes included
  std::vector<double> eps;             // else these eps (empty: the largest grid eps); zero
                                       // noise is always kept
  int every = 1;                       // keep every k-th integration step (jumps always)
};

struct SuiteSpec {
  std::string file;  // as given
  std::string text;  // the file's bytes (hashed into the manifest, copied into DIR)
  std::string name, description;
  std::uint64_t seed = 0;
  std::vector<SuiteEnvironment> environments;
  std::optional<VehicleSpec> vehicle;  // the suite's `vehicle:`, over each map's own
  std::vector<SuiteContender> contenders;
  std::vector<SuiteStartSet> startSets;
  std::vector<SuiteNoise> noise;
  std::vector<double> eps;  // ascending, > 0
  int trials = 1;
  double goalRadius = 0.1;
  SimulationOptions simulation;
  double toleranceResolution = 1e-3;
  int toleranceMaxSteps = 6;  // the loader's default: what the resolution needs
  ArcSelection arcs;
};

// Reads and validates a suite file; map files are not opened here. Throws FileError.
SuiteSpec loadSuite(const std::string& path);
SuiteSpec parseSuite(const std::string& text, const std::string& file);

}  // namespace hb

// NoiseRegistry: the noise types a suite or the command line can name, in registration order.
// The built-in ones (builtin_noise_types.cpp) are registered on first use of global(); a test or
// an embedding program adds its own with add() before it loads a suite. Not thread-safe while
// being modified: register before running anything.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "experiment/noise_type.hpp"

namespace hb {

class NoiseRegistry {
 public:
  static NoiseRegistry& global();
  // Throws std::invalid_argument on an empty or duplicate name.
  void add(std::shared_ptr<const NoiseType> type);
  // Removes a type added by add() (tests that register their own clean up with it).
  void remove(const std::string& name);
  const NoiseType* find(const std::string& name) const;  // nullptr if unknown
  // The type named `name`; throws UsageError("--noise: unknown model ... (known: ...)").
  const NoiseType& get(const std::string& name) const;
  const std::vector<std::shared_ptr<const NoiseType>>& all() const { return types_; }
  std::string nameList() const;  // "zero, uniform, gaussian, ..."

 private:
  std::vector<std::shared_ptr<const NoiseType>> types_;
};

// Registers the noise types shipped with hybridbench (one line each).
void registerBuiltinNoiseTypes(NoiseRegistry& r);

// The global registry's type `spec.kind` for one trial: zero noise when spec.eps is 0, else the
// type's model (UsageError for an unknown kind or a context the type cannot aim in).
std::unique_ptr<NoiseModel> makeNoise(const NoiseSpec& spec, const NoiseContext& ctx);

}  // namespace hb

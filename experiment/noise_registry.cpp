#include "experiment/noise_registry.hpp"

#include <algorithm>
#include <stdexcept>

#include "core/errors.hpp"

namespace hb {

NoiseRegistry& NoiseRegistry::global() {
  static NoiseRegistry* r = [] {
    auto* reg = new NoiseRegistry;  // never destroyed: types may be looked up at exit
    registerBuiltinNoiseTypes(*reg);
    return reg;
  }();
  return *r;
}

void NoiseRegistry::add(std::shared_ptr<const NoiseType> type) {
  if (!type || type->name().empty())
    throw std::invalid_argument("NoiseRegistry: a noise type needs a name");
  if (find(type->name()))
    throw std::invalid_argument("NoiseRegistry: '" + type->name() + "' is registered twice");
  types_.push_back(std::move(type));
}

void NoiseRegistry::remove(const std::string& name) {
  std::erase_if(types_, [&](const auto& t) { return t->name() == name; });
}

const NoiseType* NoiseRegistry::find(const std::string& name) const {
  for (const auto& t : types_)
    if (t->name() == name) return t.get();
  return nullptr;
}

const NoiseType& NoiseRegistry::get(const std::string& name) const {
  if (const NoiseType* t = find(name)) return *t;
  throw UsageError("--noise: unknown model '" + name + "' (known: " + nameList() + ")");
}

std::string NoiseRegistry::nameList() const {
  std::string s;
  for (const auto& t : types_) s += (s.empty() ? "" : ", ") + t->name();
  return s;
}

std::unique_ptr<NoiseModel> makeNoise(const NoiseSpec& spec, const NoiseContext& ctx) {
  const NoiseType& type = NoiseRegistry::global().get(spec.kind);
  if (spec.eps == 0.0) return std::make_unique<ZeroNoise>();
  return type.make(spec, ctx);
}

}  // namespace hb

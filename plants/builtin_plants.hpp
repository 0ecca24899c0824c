// The registration functions of the built-in plants, one per file (plants/*_plant.cpp), called
// once by PlantRegistry::global().
#pragma once

namespace hb {

class PlantRegistry;
void registerSingleIntegrator(PlantRegistry& r);
void registerUnicycle(PlantRegistry& r);
void registerDoubleIntegrator(PlantRegistry& r);

}  // namespace hb

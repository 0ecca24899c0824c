#include "controllers/robustness_margins.hpp"
// Placeholder translation unit: implementation in progress.

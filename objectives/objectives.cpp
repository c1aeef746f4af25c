// Translation unit of the accumulators of the smctune_objectives library (they are
// header-only); the catalogue, penalties, reducers and cost live beside this file.
#include "objectives/closed_loop_metrics.hpp"

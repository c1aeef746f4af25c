// Translation unit of the smctune_objectives library (the accumulators are header-only;
// ensemble reducers with out-of-line code live beside this file).
#include "objectives/closed_loop_metrics.hpp"

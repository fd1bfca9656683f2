// The tick code: everything the executive runs on start and on each tick
// (the instance tree, conditions, selectors, implementations) is compiled
// here, so that this object's .text is the cost of the behavior graph.
#include "firmware.hpp"

void firmware_start() { firmware::exec.start({}); }

void firmware_tick(double now) { firmware::exec.tick(now); }

// What build_cost.py compiles: the scaling graph's executive and its tick,
// and nothing else, so that the compile time and the object's size are the
// cost of the graph. BORG_SCALING_* as for tick_scaling.cpp.
#include BORG_SCALING_HEADER
#define BORG_SCALING_NO_HAND_GRAPH  // the implementations only: the hand-written graph is not this program's
#include BORG_SCALING_GRAPH

#include <borg/executive.hpp>

using scaling_executive = borg::executive<BORG_SCALING_NAMESPACE::node_0>;

void scaling_start(scaling_executive& exec) { exec.start({}); }
void scaling_tick(scaling_executive& exec, double now) { exec.tick(now); }

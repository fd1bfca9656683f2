// A robot's control loop as its programmer writes it: start the graph,
// then perceive and tick at every cycle, then stop. Compiled optimized into
// an object file that the control_loop_placement test reads: the compiler
// must lay this function out as ordinary (hot) code, not in .text.unlikely,
// even though exec.start() and exec.stop() reach borg's cold rare paths
// (see borg/attributes.hpp, BORG_ENTRY).
#include <cstdint>

#include "scenario.hpp"

extern "C" std::uint64_t borg_control_loop(scenario::executive& exec, scenario::world& w, std::uint64_t cycles) {
    exec.start({});
    borg::seconds t = 0;
    for (std::uint64_t i = 0; i != cycles; ++i) {
        scenario::perceive(exec.memory(), w, t);
        exec.tick(t);
        t += 0.1;
    }
    const std::uint64_t ticks = exec.ticks();
    exec.stop();
    return ticks;
}

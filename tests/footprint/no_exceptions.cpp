// The runtime headers build with -fno-exceptions -fno-rtti, and the graph
// runs: walk_and_grab finishes in the simulated world.
#include "scenario.hpp"

int main() {
    scenario::world w;
    scenario::executive exec{w};
    borg::seconds t = 0;
    scenario::run_once(exec, w, t, 500);
    return exec.status() == borg::status::finished && w.at == robot::location::kitchen ? 0 : 1;
}

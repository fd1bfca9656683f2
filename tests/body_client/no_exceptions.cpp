// The client headers build for firmware-like targets (-fno-exceptions
// -fno-rtti) and run a short session against the in-process simulator:
// connect, drive, read the state, disconnect. Exit status 0 on success.
#include <cstdio>

#include "borg/body/body_controller.hpp"
#include "borg/body/in_process_link.hpp"
#include "borg/body/pioneer_commands.hpp"
#include "borg/body/pioneer_connection.hpp"
#include "borg/body/robot_memory.hpp"
#include "borg/body/serial_port.hpp"
#include "borg/body/tcp_client.hpp"
#include "borg/body/transport.hpp"
#include "borg/sim/link.hpp"
#include "borg/sim/robot.hpp"
#include "borg/sim/server.hpp"
#include "borg/sim/world.hpp"

int main() {
    static borg::sim::world world{};
    static borg::sim::robot bot{world};
    static borg::sim::arcos_server server{bot};
    static borg::sim::in_process sim{server};
    static double t = 0;
    static borg::body::pioneer_connection robot{borg::body::in_process_link{sim.client()}, borg::body::manual_clock{&t},
                                                {.enable_motors = true}};
    if (!robot.connect([&] { sim.step(0.01); t += 0.01; })) {
        std::printf("%s\n", robot.error().data());
        return 1;
    }
    static borg::body::body_controller body{robot};
    for (int i = 0; i != 200; ++i) {
        body.pioneer(0).act(borg::body::MOVEFORWARD, 0.3);
        sim.step(0.01);
        t += 0.01;
        body.update();
    }
    const double x = robot.state().pose.x;
    robot.disconnect();
    std::printf("x = %.3f m\n", x);
    return x > 0.2 ? 0 : 1;
}

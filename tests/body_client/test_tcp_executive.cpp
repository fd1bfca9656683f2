// A behavior program drives pioneer-sim over loopback TCP, in real time, with
// the code that drives a real robot over a serial port: the executive, the
// body controller and the connection are generic over the transport; only
// the line that opens the link differs.
#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

#include <doctest/doctest.h>

#include "behaviors.hpp"
#include "borg/body/body_controller.hpp"
#include "borg/body/tcp_client.hpp"
#include "borg/executive.hpp"
#include "borg/sim/robot.hpp"
#include "borg/sim/server.hpp"
#include "borg/sim/tcp_server.hpp"
#include "borg/sim/world.hpp"
#include "client_test_util.hpp"

using namespace client_test;
using namespace borg::body::actions;

struct bc::drive_to_one_meter_1 {
    void update(auto& ctx) { ctx.body().pioneer(0).act(MOVEFORWARD, 0.4); }
};
struct bc::turn_a_quarter_1 {};

namespace {

/// Runs `drive_to_one_meter` on whatever link `robot` has, ticking every
/// 100 ms of real time, at most `limit` s. Returns the seconds it took.
template <class Connection>
double drive_one_meter(Connection& robot, double limit) {
    borg::body::body_controller body{robot};
    borg::executive<bc::drive_to_one_meter, decltype(body)> exec{body};
    const double start = body.now();
    exec.start({});
    while (exec.status() == borg::status::running && body.now() - start < limit) {
        for (int i = 0; i != 10; ++i) {  // the body's I/O every 10 ms, the behaviors every 100 ms
            body.update(exec.memory());
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
        }
        exec.tick(body.now());
    }
    const double took = body.now() - start;
    body.pioneer(0).stop();
    for (int i = 0; i != 30; ++i) {
        body.update(exec.memory());
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    CHECK(exec.status() == borg::status::finished);
    CHECK_FALSE(exec.failed());
    const auto x = exec.memory().value(bc::mem::robot_x);
    REQUIRE(x.has_value());
    CHECK(*x >= 1.0);
    CHECK(*x < 1.3);
    return took;
}

}  // namespace

TEST_CASE("a behavior program drives pioneer-sim over TCP: MOVEFORWARD until m.isnow(robot.x >= 1.0)") {
    sim::world world{};
    sim::robot bot{world};
    sim::arcos_server server{bot};
    sim::tcp_server tcp{server, {.bind = "127.0.0.1", .port = 0}};
    std::string err;
    REQUIRE_MESSAGE(tcp.start(err), err);
    std::atomic<bool> stop{false};
    std::thread serving([&] { tcp.run(stop); });

    auto link = body::tcp_client::connect("127.0.0.1", tcp.port(), 2.0);  // serial: body::serial_port::open(path, 9600)
    REQUIRE_MESSAGE(link.ok(), link.error().c_str());
    body::pioneer_connection<body::tcp_client> robot{std::move(*link), {.connect_timeout = 5.0, .enable_motors = true}};
    REQUIRE_MESSAGE(robot.connect(), std::string{robot.error()});

    const double took = drive_one_meter(robot, 15.0);
    CHECK(took > 2.0);   // 1 m at 0.4 m/s, accelerating first
    CHECK(took < 6.0);
    CHECK(bot.odometry().x >= 1.0);

    robot.disconnect();
    stop = true;
    serving.join();
}

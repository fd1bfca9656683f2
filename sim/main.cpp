// pioneer-sim: a simulated Pioneer 3-DX (p3dx-sh) that serves ARCOS over TCP.
//
//   pioneer-sim [--port 8101] [--bind 127.0.0.1] [--world FILE] [--cycle-ms 100] [--seed N] [--verbose]
//
// ARIA connects to it as to a robot (`-remoteHost 127.0.0.1 -remoteRobotTcpPort 8101`), and so does
// borg's own client. One client at a time; the next may connect when it leaves. Prints what happens
// (client connected, handshake, session open, CLOSE, disconnected, watchdog) on stdout, one line
// each, with the seconds since start. SIGINT or SIGTERM stop it cleanly (exit status 0). Bad
// arguments, an unreadable or wrong world file, or an address that cannot be bound stop it with a
// message on stderr (exit status 2 for arguments, 1 otherwise).
#include <arpa/inet.h>
#include <netinet/in.h>
#include <signal.h>

#include <atomic>
#include <charconv>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <string_view>
#include <system_error>

#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include "borg/body/arcos/commands.hpp"
#include "borg/sim/robot.hpp"
#include "borg/sim/server.hpp"
#include "borg/sim/tcp_server.hpp"
#include "borg/sim/world.hpp"

namespace {

namespace arcos = borg::body::arcos;
namespace sim = borg::sim;

std::atomic<bool> stop_requested{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the signal handler needs a lock-free flag");

extern "C" void on_signal(int) { stop_requested.store(true); }

const auto start_time = std::chrono::steady_clock::now();

void say(std::string_view text) {
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count();
    fmt::print("[{:9.3f}] {}\n", t, text);
    std::fflush(stdout);
}

/// The name of a client command, for --verbose.
std::string_view command_name(std::uint8_t n, sim::server_state at) {
    const bool handshake = at == sim::server_state::sync0 || at == sim::server_state::sync1 ||
                           at == sim::server_state::sync2;
    switch (n) {
        case 0: return handshake ? "SYNC0" : "PULSE";
        case 1: return handshake ? "SYNC1" : "OPEN";
        case 2: return handshake ? "SYNC2" : "CLOSE";
        default: break;
    }
    using c = arcos::command;
    switch (static_cast<c>(n)) {
        case c::polling: return "POLLING";
        case c::enable: return "ENABLE";
        case c::seta: return "SETA";
        case c::setv: return "SETV";
        case c::seto: return "SETO";
        case c::move: return "MOVE";
        case c::rotate: return "ROTATE";
        case c::setrv: return "SETRV";
        case c::vel: return "VEL";
        case c::head: return "HEAD";
        case c::dhead: return "DHEAD";
        case c::say: return "SAY";
        case c::joyinfo: return "JOYINFO";
        case c::config: return "CONFIG";
        case c::encoder: return "ENCODER";
        case c::rvel: return "RVEL";
        case c::dchead: return "DCHEAD";
        case c::setra: return "SETRA";
        case c::sonar: return "SONAR";
        case c::stop: return "STOP";
        case c::digout: return "DIGOUT";
        case c::vel2: return "VEL2";
        case c::gripper: return "GRIPPER";
        case c::gripperval: return "GRIPPERVAL";
        case c::griprequest: return "GRIPREQUEST";
        case c::iorequest: return "IOREQUEST";
        case c::bumpstall: return "BUMPSTALL";
        case c::sonarcycle: return "SONARCYCLE";
        case c::e_stop: return "E_STOP";
        case c::batteryinfo: return "BATTERYINFO (ignored)";
        case c::sim_set_pose: return "SIM_SET_POSE";
        case c::sim_reset: return "SIM_RESET";
        case c::battest: return "BATTEST";
        default: return "";
    }
}

void log_command(void*, const arcos::client_command& c, sim::server_state at) {
    if (c.number == 0 && at == sim::server_state::open) return;  // PULSE: too many to print
    const std::string_view name = command_name(c.number, at);
    std::string text = name.empty() ? fmt::format("<- command {} (ignored)", c.number) : fmt::format("<- {}", name);
    if (c.has_int) text += fmt::format(" {}", c.value);
    if (c.has_string) text += fmt::format(" \"{}\"", c.text());
    say(text);
}

/// A validator for an integer option within lo..hi.
CLI::Validator integer_in(long lo, long hi) {
    return CLI::Validator(
        [lo, hi](std::string& s) -> std::string {
            long v = 0;
            const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
            if (ec != std::errc{} || end != s.data() + s.size()) return "'" + s + "' is not a whole number";
            if (v < lo || v > hi) return fmt::format("{} is not in the range {} to {}", v, lo, hi);
            return {};
        },
        fmt::format("INT in [{} - {}]", lo, hi));
}

std::string plural(std::size_t n, std::string_view word) {
    return fmt::format("{} {}{}", n, word, n == 1 ? "" : "s");
}

bool numeric_address(const std::string& s) {
    if (s == "localhost") return true;
    in_addr v4{};
    in6_addr v6{};
    return ::inet_pton(AF_INET, s.c_str(), &v4) == 1 || ::inet_pton(AF_INET6, s.c_str(), &v6) == 1;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"pioneer-sim: a simulated Pioneer 3-DX (p3dx-sh) that serves ARCOS over TCP.\n"
                 "One client at a time; SIGINT or SIGTERM stop it.",
                 "pioneer-sim"};
    int port = 8101;
    std::string bind = "127.0.0.1";
    std::string world_file;
    int cycle_ms = 100;
    std::uint64_t seed = 0;
    bool verbose = false;
    app.add_option("--port", port, "TCP port to listen on (0: any free port)")
        ->capture_default_str()
        ->check(integer_in(0, 65535));
    app.add_option("--bind", bind, "address to listen on: numeric IPv4 or IPv6, or localhost")
        ->capture_default_str()
        ->check(CLI::Validator(
            [](std::string& s) -> std::string {
                return numeric_address(s) ? std::string{}
                                          : "'" + s + "' is not a numeric IPv4 or IPv6 address (nor localhost)";
            },
            "ADDRESS"));
    app.add_option("--world", world_file, "world file (walls, locations, objects, start pose); default: an empty world")
        ->check(CLI::ExistingFile);
    app.add_option("--cycle-ms", cycle_ms, "SIP cycle in milliseconds (10 to 255)")
        ->capture_default_str()
        ->check(integer_in(10, 255));
    auto* seed_opt = app.add_option("--seed", seed, "turn on noise (wheel slip, sonar) with this seed");
    app.add_flag("--verbose,-v", verbose, "print every command received and every handshake step");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? 0 : 2;
    }

    // The world.
    static sim::world world;  // large: keep it off the stack
    if (!world_file.empty()) {
        if (const auto err = sim::load_world_file(world_file.c_str(), world)) {
            if (err.line == 0) {
                fmt::print(stderr, "pioneer-sim: {}: {}\n", world_file, err.message);
            } else {
                fmt::print(stderr, "pioneer-sim: {}:{}: {}\n", world_file, err.line, err.message);
            }
            return 1;
        }
    }

    // The robot: sub-steps of at most 10 ms that divide the cycle.
    sim::robot_options ro;
    const int substeps = (cycle_ms + 9) / 10;
    ro.substep = cycle_ms / 1000.0 / substeps;
    if (seed_opt->count() > 0) {
        ro.noise.enabled = true;
        ro.noise.seed = seed;
    }
    auto bot = std::make_unique<sim::robot>(world, ro);
    sim::server_options so;
    so.cycle = cycle_ms / 1000.0;
    auto server = std::make_unique<sim::arcos_server>(*bot, so);
    if (verbose) server->set_observer(&log_command, nullptr);

    sim::tcp_options to;
    to.bind = bind;
    to.port = static_cast<std::uint16_t>(port);
    to.verbose = verbose;
    sim::tcp_server tcp{*server, to};
    tcp.set_log([](std::string_view s) { say(s); });

    struct sigaction sa{};
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = 0;  // no SA_RESTART: a signal wakes the poll
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
    signal(SIGPIPE, SIG_IGN);

    std::string error;
    if (!tcp.start(error)) {
        fmt::print(stderr, "pioneer-sim: {}\n", error);
        return 1;
    }

    const auto& start = bot->true_pose();
    if (world_file.empty()) {
        say("world: empty (no --world given)");
    } else {
        const std::string name = world.name.empty() ? std::string{} : fmt::format(" '{}'", world.name.view());
        say(fmt::format("world{} from {}: {}, {}, {}", name, world_file, plural(world.walls().size(), "wall"),
                        plural(world.locations().size(), "location"), plural(world.objects().size(), "object")));
    }
    say(fmt::format("robot p3dx-sh at x {:.3f} m, y {:.3f} m, heading {:.1f} deg; noise {}", start.x, start.y,
                    start.th * sim::rad_to_deg, ro.noise.enabled ? fmt::format("on (seed {})", seed) : "off"));
    say(fmt::format("listening on {}:{} (SIP every {} ms)", tcp.bind_address(), tcp.port(), cycle_ms));

    tcp.run(stop_requested);
    say("stopped");
    return 0;
}

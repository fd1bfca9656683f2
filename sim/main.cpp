// pioneer-sim: a simulated Pioneer 3-DX (p3dx-sh) that serves ARCOS over TCP, or over a pseudo-terminal.
//
//   pioneer-sim [--port 8101] [--bind 127.0.0.1] [--pty PATH] [--world FILE] [--cycle-ms 100] [--seed N]
//               [--handshake-timeout 5] [--idle-timeout 10] [--output-timeout 3]
//               [--noise FRACTION] [--noise-in FRACTION] [--noise-seed 1]
//               [--log-commands] [--log-sips] [--verbose] [--report-on-exit]
//               [--cut-mid-sip K | --cut-after-command NAME[:N]]
//
// ARIA connects to it as to a robot (`-remoteHost 127.0.0.1 -remoteRobotTcpPort 8101`), and so does
// borg's own client. One client at a time; the next may connect when it leaves. No client can hold
// the slot: one that has not opened a session (OPEN) --handshake-timeout seconds after connecting,
// one that in a session sends no complete packet for --idle-timeout seconds, and one whose output
// has not drained for --output-timeout seconds (it does not read) is dropped, with one line saying
// why (0 turns a timeout off). The robot's watchdog, which only stops the motors when the client's
// packets stop for 2 s, is separate and shorter than the idle timeout. A flood from the client does
// not delay the SIPs (each turn reads a bounded amount). After the process was stopped (SIGSTOP,
// SIGCONT) it carries on: simulated time skips the pause (one line says so) instead of sending the
// SIPs it missed.
//
// --pty PATH serves the same session over a pseudo-terminal instead of TCP (not with --port or
// --bind): PATH becomes a symlink to the slave device (a file there that is not a symlink is never
// replaced; the symlink is removed at exit), and a client opens PATH as a serial port
// (borg::body::serial_port::open(PATH, 9600)). A session lasts while the client keeps it open;
// the next open starts a fresh one. The same timeouts apply: a dropped client's pty is closed and
// a new one served behind PATH.
//
// --noise and --noise-in (0 to 1) replace each byte sent, or received before decoding, by a random
// byte with that probability, the same for the same --noise-seed (each client starts the
// sequence again). --seed is the robot's own noise (wheel slip, sonar).
//
// A deterministic link cut, to see a client fail at the worst moment (the fault of
// borg::sim::server_options::fault): --cut-mid-sip K sends the K-th SIP of the session (from
// 1, as --log-sips numbers them) only in part, its first half of bytes, and then closes the
// connection (the client sees a packet cut short, then nothing); --cut-after-command NAME[:N]
// closes it right after the N-th (default 1st) receipt of command NAME in the session (the
// names --log-commands prints: SYNC0, SYNC1, SYNC2 in the handshake, OPEN, CLOSE, PULSE, VEL,
// RVEL, ENABLE, GRIPPER, ...; upper or lower case), before anything else is sent. One line
// says what was cut and when ("fault: cut the link mid-SIP 50: its first 41 of 82 bytes sent,
// then the connection closed, 5.012 s into the session, after 49 whole SIPs (...)", or "fault:
// cut the link right after GRIPPER 2 (its receipt 2 in the session): ..."); then pioneer-sim
// stops as on SIGTERM (the report of --report-on-exit, exit status 0) instead of waiting for
// the next client. An unknown name, N or K below 1 are bad arguments (exit status 2).
//
// Prints what happens (client connected, handshake, session open, CLOSE, disconnected, dropped,
// watchdog) on stdout, one line each, with the seconds since start, flushed at once.
// --log-commands adds a line for every command read, PULSE included ("[   t.ttt] <- NAME value");
// --verbose adds the handshake steps and the commands but PULSE; --log-sips a line for every SIP
// ("[   t.ttt] -> SIP <n>", n from 1 in each session); --report-on-exit, once stopped, a line for the
// robot's true pose ("report: robot at x X m, y Y m, heading H deg") and one for each object
// ("report: object cup at x X m, y Y m, held" or "not held"). SIGINT or SIGTERM stop it cleanly (exit
// status 0). Bad arguments, an unreadable or wrong world file, an address that cannot be bound or
// a pty path that cannot be used stop it with a message on stderr (exit status 2 for arguments,
// 1 otherwise).
#include <arpa/inet.h>
#include <netinet/in.h>
#include <signal.h>

#include <atomic>
#include <charconv>
#include <cmath>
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
#include "borg/sim/noise.hpp"
#include "borg/sim/pty_server.hpp"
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

/// The observer for --verbose (context null: PULSE left out) and --log-commands (every command).
void log_command(void* every, const arcos::client_command& c, sim::server_state at) {
    if (every == nullptr && c.number == 0 && at == sim::server_state::open) return;  // PULSE: too many for --verbose
    const std::string_view name = sim::command_name(c.number, at);
    std::string text = name.empty() ? fmt::format("<- command {} (ignored)", c.number) : fmt::format("<- {}", name);
    if (c.is(arcos::command::batteryinfo)) text += " (ignored)";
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

/// A validator for a number within lo..hi.
CLI::Validator number_in(double lo, double hi) {
    return CLI::Validator(
        [lo, hi](std::string& s) -> std::string {
            double v = 0;
            const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
            if (ec != std::errc{} || end != s.data() + s.size() || !std::isfinite(v)) return "'" + s + "' is not a number";
            if (v < lo || v > hi) return fmt::format("{} is not in the range {} to {}", s, lo, hi);
            return {};
        },
        fmt::format("NUMBER in [{} - {}]", lo, hi));
}

std::string plural(std::size_t n, std::string_view word) {
    return fmt::format("{} {}{}", n, word, n == 1 ? "" : "s");
}

/// Every name --cut-after-command accepts (sim::command_name's), for its error message.
std::string command_names() {
    std::string all;
    for (const sim::server_state at : {sim::server_state::sync0, sim::server_state::open}) {
        for (unsigned n = 0; n != 256; ++n) {
            const std::string_view name = sim::command_name(static_cast<std::uint8_t>(n), at);
            if (name.empty() || (at == sim::server_state::open && n > 2)) continue;
            all += all.empty() ? "" : ", ";
            all += name;
        }
    }
    return all;
}

/// --cut-after-command NAME[:N]: the name (upper-cased) and N (1 if not given); an error message if bad.
std::string parse_cut_command(std::string_view text, std::string& name, std::uint32_t& count) {
    const std::size_t colon = text.find(':');
    name.clear();
    for (const char ch : text.substr(0, colon)) name += ch >= 'a' && ch <= 'z' ? static_cast<char>(ch - 'a' + 'A') : ch;
    count = 1;
    if (name.empty()) return fmt::format("'{}' names no command (NAME or NAME:N, e.g. GRIPPER:2)", text);
    if (!sim::is_command_name(name)) {
        return fmt::format("'{}' is not a command name (as --log-commands prints them: {})", name, command_names());
    }
    if (colon != std::string_view::npos) {
        const std::string_view n = text.substr(colon + 1);
        unsigned long v = 0;
        const auto [end, ec] = std::from_chars(n.data(), n.data() + n.size(), v);
        if (n.empty() || ec != std::errc{} || end != n.data() + n.size() || v < 1 || v > 1'000'000'000) {
            return fmt::format("'{}' in '{}' is not a count from 1 (NAME:N cuts at the N-th {})", n, text, name);
        }
        count = static_cast<std::uint32_t>(v);
    }
    return {};
}

bool numeric_address(const std::string& s) {
    if (s == "localhost") return true;
    in_addr v4{};
    in6_addr v6{};
    return ::inet_pton(AF_INET, s.c_str(), &v4) == 1 || ::inet_pton(AF_INET6, s.c_str(), &v6) == 1;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"pioneer-sim: a simulated Pioneer 3-DX (p3dx-sh) that serves ARCOS over TCP or a pseudo-terminal.\n"
                 "One client at a time; a client that does not open a session, goes silent or does not read is dropped\n"
                 "by the timeouts. SIGINT or SIGTERM stop it.",
                 "pioneer-sim"};
    int port = 8101;
    std::string bind = "127.0.0.1";
    std::string pty_path;
    std::string world_file;
    int cycle_ms = 100;
    std::uint64_t seed = 0;
    bool verbose = false;
    bool log_commands = false;
    bool report_on_exit = false;
    std::uint32_t cut_mid_sip = 0;
    std::string cut_command;
    std::uint32_t cut_count = 1;
    sim::session_options session;
    auto* port_opt = app.add_option("--port", port, "TCP port to listen on (0: any free port)")
        ->capture_default_str()
        ->check(integer_in(0, 65535));
    auto* bind_opt = app.add_option("--bind", bind, "address to listen on: numeric IPv4 or IPv6, or localhost")
        ->capture_default_str()
        ->check(CLI::Validator(
            [](std::string& s) -> std::string {
                return numeric_address(s) ? std::string{}
                                          : "'" + s + "' is not a numeric IPv4 or IPv6 address (nor localhost)";
            },
            "ADDRESS"));
    app.add_option("--pty", pty_path,
                   "serve over a pseudo-terminal instead of TCP: PATH becomes a symlink to its slave device "
                   "(an existing file that is not a symlink is refused), removed at exit")
        ->excludes(port_opt)
        ->excludes(bind_opt)
        ->check(CLI::Validator(
            [](std::string& s) -> std::string { return s.empty() ? "the path is empty" : std::string{}; }, "PATH"));
    app.add_option("--world", world_file, "world file (walls, locations, objects, start pose); default: an empty world")
        ->check(CLI::ExistingFile);
    app.add_option("--cycle-ms", cycle_ms, "SIP cycle in milliseconds (10 to 255)")
        ->capture_default_str()
        ->check(integer_in(10, 255));
    auto* seed_opt = app.add_option("--seed", seed, "turn on the robot's noise (wheel slip, sonar) with this seed");
    app.add_option("--handshake-timeout", session.handshake_timeout,
                   "seconds a client may stay connected without opening a session (OPEN) before it is dropped "
                   "(0: never)")
        ->capture_default_str()
        ->check(number_in(0, 3600));
    app.add_option("--idle-timeout", session.idle_timeout,
                   "seconds without a complete packet in a session before the client is dropped (0: never); "
                   "the robot's watchdog, which stops the motors after 2 s, is separate")
        ->capture_default_str()
        ->check(number_in(0, 3600));
    app.add_option("--output-timeout", session.output_timeout,
                   "seconds the output to a client may stay undrained (it does not read) before it is dropped "
                   "(0: never)")
        ->capture_default_str()
        ->check(number_in(0, 3600));
    app.add_option("--noise", session.noise_out,
                   "probability (0 to 1) that each byte sent is replaced by a random byte")
        ->capture_default_str()
        ->check(number_in(0, 1));
    app.add_option("--noise-in", session.noise_in,
                   "probability (0 to 1) that each byte received is replaced by a random byte, before decoding")
        ->capture_default_str()
        ->check(number_in(0, 1));
    app.add_option("--noise-seed", session.noise_seed, "seed of --noise and --noise-in")->capture_default_str();
    app.add_flag("--log-commands", log_commands, "print every command received, PULSE included");
    app.add_flag("--log-sips", session.log_sips, "print a line for every SIP sent");
    app.add_flag("--report-on-exit", report_on_exit,
                 "at exit, print the robot's true pose and each object's position and whether it is held");
    app.add_flag("--verbose,-v", verbose, "print every handshake step and every command received but PULSE");
    auto* cut_sip_opt = app.add_option("--cut-mid-sip", cut_mid_sip,
                   "fault: send the K-th SIP of the session (from 1, as --log-sips numbers them) only in part, its "
                   "first half of bytes, then close the connection; one line says what was cut, and pioneer-sim "
                   "then stops as on SIGTERM (the report of --report-on-exit, exit status 0)")
        ->type_name("K")
        ->check(integer_in(1, 1'000'000'000));
    app.add_option("--cut-after-command", cut_command,
                   "fault: close the connection right after the N-th (default 1st) receipt of command NAME in the "
                   "session (names as --log-commands prints them: SYNC0, SYNC1, SYNC2, OPEN, CLOSE, PULSE, "
                   "ENABLE, VEL, RVEL, GRIPPER, ...), before anything else is sent; then as --cut-mid-sip")
        ->type_name("NAME[:N]")
        ->excludes(cut_sip_opt)
        ->check(CLI::Validator(
            [](std::string& s) -> std::string {
                std::string name;
                std::uint32_t n = 1;
                return parse_cut_command(s, name, n);
            },
            ""));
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
    std::string cut_name;
    if (!cut_command.empty()) (void)parse_cut_command(cut_command, cut_name, cut_count);  // checked by its validator
    so.fault.cut_mid_sip = cut_mid_sip;
    so.fault.cut_after_command = cut_name;
    so.fault.cut_after_count = cut_count;
    auto server = std::make_unique<sim::arcos_server>(*bot, so);
    static int every_command = 1;
    if (log_commands) {
        server->set_observer(&log_command, &every_command);
    } else if (verbose) {
        server->set_observer(&log_command, nullptr);
    }
    session.verbose = verbose;

    struct sigaction sa{};
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = 0;  // no SA_RESTART: a signal wakes the poll
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
    signal(SIGPIPE, SIG_IGN);

    std::unique_ptr<sim::tcp_server> tcp;
    std::unique_ptr<sim::pty_server> pty;
    std::string error;
    if (pty_path.empty()) {
        sim::tcp_options to;
        to.bind = bind;
        to.port = static_cast<std::uint16_t>(port);
        to.verbose = verbose;
        to.session = session;
        tcp = std::make_unique<sim::tcp_server>(*server, to);
        tcp->set_log([](std::string_view s) { say(s); });
        if (!tcp->start(error)) {
            fmt::print(stderr, "pioneer-sim: {}\n", error);
            return 1;
        }
    } else {
        sim::pty_options po;
        po.path = pty_path;
        po.verbose = verbose;
        po.session = session;
        pty = std::make_unique<sim::pty_server>(*server, po);
        pty->set_log([](std::string_view s) { say(s); });
        if (!pty->start(error)) {
            fmt::print(stderr, "pioneer-sim: --pty: {}\n", error);
            return 1;
        }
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
    const auto secs = [](double s) { return s > 0 ? fmt::format("{:g} s", s) : std::string{"off"}; };
    say(fmt::format("timeouts: handshake {}, idle {}, output {} (the watchdog stops the motors after {:g} s)",
                    secs(session.handshake_timeout), secs(session.idle_timeout), secs(session.output_timeout),
                    so.watchdog));
    if (cut_mid_sip != 0) {
        say(fmt::format("fault: the link will be cut mid-SIP {} of the session (its first half sent), then "
                        "pioneer-sim stops", cut_mid_sip));
    } else if (!cut_name.empty()) {
        say(fmt::format("fault: the link will be cut right after {} {} of the session, then pioneer-sim stops",
                        cut_count == 1 ? std::string{"the first"} : fmt::format("receipt {} of", cut_count), cut_name));
    }
    if (session.noise_out > 0 || session.noise_in > 0) {
        say(fmt::format("line noise: {:g} of the bytes sent, {:g} of the bytes received replaced (noise seed {})",
                        session.noise_out, session.noise_in, session.noise_seed));
    }
    int status = 0;
    if (tcp) {
        say(fmt::format("listening on {}:{} (SIP every {} ms)", tcp->bind_address(), tcp->port(), cycle_ms));
        tcp->run(stop_requested);
    } else {
        say(fmt::format("waiting for a client on {} (SIP every {} ms)", pty->path(), cycle_ms));
        pty->run(stop_requested);
        if (!pty->serving()) status = 1;
        pty->close();
    }
    say("stopped");
    if (report_on_exit) {
        const auto& p = bot->true_pose();
        say(fmt::format("report: robot at x {:.3f} m, y {:.3f} m, heading {:.1f} deg", p.x, p.y,
                        p.th * sim::rad_to_deg));
        const auto objects = world.objects();
        for (std::size_t i = 0; i != objects.size(); ++i) {
            const auto at = bot->object_position(i);
            say(fmt::format("report: object {} at x {:.3f} m, y {:.3f} m, {}", objects[i].name.view(), at.x, at.y,
                            bot->held_object() == static_cast<int>(i) ? "held" : "not held"));
        }
    }
    return status;
}

#!/usr/bin/env python3
"""pioneer-sim --log-commands --log-sips, read through a pipe as a test
harness reads it: a client on TCP does the handshake, OPEN, PULSE and
ENABLE 1; every command it sent is one '<- NAME value' line (PULSE
included), every SIP one '-> SIP <n>' line counting from 1, each line
arriving while the program still runs (flushed at once). SIGINT stops it
with status 0. Every wait is bounded; usage: cli_log_lines.py PIONEER_SIM
"""
import os
import re
import select
import signal
import socket
import subprocess
import sys
import time

LINE = re.compile(r"^\[ *\d+\.\d{3}\] (.*)$")


def packet(body):
    """An ARCOS packet around `body` (the type byte and the data)."""
    total = 0
    i = 0
    while i + 1 < len(body):
        total = (total + ((body[i] << 8) | body[i + 1])) & 0xFFFF
        i += 2
    if i < len(body):
        total ^= body[i]
    return bytes([0xFA, 0xFB, len(body) + 2]) + bytes(body) + bytes([total >> 8, total & 0xFF])


class Reader:
    def __init__(self, pipe):
        self.fd = pipe.fileno()
        self.buf = b""
        self.lines = []

    def until(self, pattern, timeout):
        """Reads lines until one matches `pattern` (a regex on the text after the time stamp)."""
        deadline = time.monotonic() + timeout
        rx = re.compile(pattern)
        seen = 0
        while True:
            while seen < len(self.lines):
                m = LINE.match(self.lines[seen])
                seen += 1
                found = rx.search(m.group(1)) if m else None
                if found:
                    return found
            left = deadline - time.monotonic()
            if left <= 0:
                sys.exit("no line matching %r within %.1f s; got:\n%s" % (pattern, timeout, "\n".join(self.lines)))
            ready, _, _ = select.select([self.fd], [], [], left)
            if ready:
                chunk = os.read(self.fd, 65536)
                if not chunk:
                    sys.exit("pioneer-sim closed its output; got:\n" + "\n".join(self.lines))
                self.buf += chunk
                *done, self.buf = self.buf.split(b"\n")
                self.lines += [d.decode() for d in done]


def main():
    sim = subprocess.Popen([sys.argv[1], "--port", "0", "--cycle-ms", "50", "--log-commands", "--log-sips"],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    try:
        out = Reader(sim.stdout)
        port = int(out.until(r"listening on 127\.0\.0\.1:(\d+)", 10).group(1))
        c = socket.create_connection(("127.0.0.1", port), timeout=5)
        for n, name in ((0, "SYNC0"), (1, "SYNC1"), (2, "SYNC2")):
            c.sendall(packet([n]))
            out.until("^<- %s$" % name, 5)
        c.sendall(packet([1, 0x3B, 1, 0]))           # OPEN 1
        out.until(r"^<- OPEN 1$", 5)
        out.until(r"^session open", 5)
        for want in (1, 2, 3):
            out.until(r"^-> SIP %d$" % want, 5)
        c.sendall(packet([0]))                       # PULSE
        out.until(r"^<- PULSE$", 5)
        c.sendall(packet([4, 0x3B, 1, 0]))           # ENABLE 1
        out.until(r"^<- ENABLE 1$", 5)
        out.until(r"^motors enabled$", 5)
        c.sendall(packet([11, 0x3B, 0x2C, 0x01]))    # VEL 300
        out.until(r"^<- VEL 300$", 5)
        c.sendall(packet([11, 0x1B, 0x2C, 0x01]))    # VEL -300
        out.until(r"^<- VEL -300$", 5)
        c.close()
        out.until(r"^client (disconnected|connection lost)", 5)
        sim.send_signal(signal.SIGINT)
        out.until(r"^stopped$", 5)
        status = sim.wait(timeout=5)
        if status != 0:
            sys.exit("pioneer-sim exited with status %d" % status)
        sips = [l for l in out.lines if LINE.match(l) and LINE.match(l).group(1).startswith("-> SIP ")]
        numbers = [int(l.split()[-1]) for l in sips]
        if numbers != list(range(1, len(numbers) + 1)):
            sys.exit("SIP lines do not count 1, 2, 3, ...: %s" % numbers)
        print("ok: %d lines, %d SIP lines" % (len(out.lines), len(sips)))
    finally:
        if sim.poll() is None:
            sim.kill()
            sim.wait()


if __name__ == "__main__":
    main()

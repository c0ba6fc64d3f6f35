#!/usr/bin/env python3
"""docker/nginx.conf in front of two `sketchlift serve` replicas, all on loopback.

Runs Debian's nginx as a non-daemon with a temporary prefix (no root paths) and checks:
  - two pipelined requests in one write are both answered;
  - 200 slow connections (trickling or silent partial headers) stop neither /livez nor a
    solve through nginx, and nginx closes the silent ones after client_header_timeout;
  - SIGTERM to one replica mid-load, then to the other after the first is back: zero failed
    requests across the rolling restart, and both replicas served solves;
  - prints the solve throughput through nginx with 1 and with 2 replicas (no timing assert).
Usage: nginx_front_test.py SKETCHLIFT_BINARY SOURCE_DIR [NGINX]
"""
import http.client
import json
import os
import re
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time

# A square at edge length 0.02: about 2,500 quads, a solve of some tens of milliseconds.
SOLVE = json.dumps({
    "curves": [{"id": "a", "points": [[0, 0, 0], [1, 0, 0]]},
               {"id": "b", "points": [[1, 0, 0], [1, 1, 0]]},
               {"id": "c", "points": [[1, 1, 0], [0, 1, 0]]},
               {"id": "d", "points": [[0, 1, 0], [0, 0, 0]]}],
    "cycles": [["a", "b", "c", "d"]],
    "options": {"edge_length": 0.02}}).encode()

HEADER_TIMEOUT_S = 5  # client_header_timeout in docker/nginx.conf


def fail(message):
    print("FAIL " + message, flush=True)
    sys.exit(1)


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def wait_until(predicate, timeout, what):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if predicate():
            return
        time.sleep(0.05)
    fail("timed out waiting for " + what)


def request(port, method, path, body=None, timeout=30):
    """(status, body) of one request on a new connection; raises on transport errors."""
    conn = http.client.HTTPConnection("127.0.0.1", port, timeout=timeout)
    try:
        headers = {"Content-Type": "application/json"} if body is not None else {}
        conn.request(method, path, body=body, headers=headers)
        response = conn.getresponse()
        return response.status, response.read()
    finally:
        conn.close()


def answers(port, path="/livez"):
    try:
        return request(port, "GET", path, timeout=1)[0] == 200
    except OSError:
        return False


class Replica:
    """One `sketchlift serve` on fixed loopback ports (kept across restarts)."""

    def __init__(self, binary, work, name):
        self.binary, self.name = binary, name
        self.port, self.probe_port = free_port(), free_port()
        self.log = open(os.path.join(work, name + ".log"), "ab")
        self.proc = None

    def start(self):
        self.proc = subprocess.Popen(
            [self.binary, "serve", "--host", "127.0.0.1", "--port", str(self.port),
             "--probe-port", str(self.probe_port), "--max-concurrent-solves", "1",
             "--queue-size", "16", "--drain-grace", "20", "--log-level", "warn"],
            stdout=self.log, stderr=self.log)
        wait_until(lambda: answers(self.probe_port), 20, self.name + " to listen")

    def stop(self):
        """SIGTERM and wait for the drain to end; the exit code must be 0."""
        self.proc.send_signal(signal.SIGTERM)
        code = self.proc.wait(timeout=60)
        if code != 0:
            fail("%s exited %d after SIGTERM" % (self.name, code))

    def solves_served(self):
        _, text = request(self.probe_port, "GET", "/metrics", timeout=5)
        match = re.search(
            rb'sketchlift_requests_total\{route="/v1/quadrangulate",status="200"\} (\d+)', text)
        return int(match.group(1)) if match else 0

    def kill(self):
        if self.proc and self.proc.poll() is None:
            self.proc.kill()
            self.proc.wait()


class Nginx:
    """docker/nginx.conf with its listen port, upstream servers and paths made local."""

    def __init__(self, nginx, source_dir, work, name, replicas):
        self.port = free_port()
        self.prefix = os.path.join(work, name)
        os.makedirs(self.prefix)
        os.chmod(self.prefix, 0o755)  # workers drop to an unprivileged user when run as root
        with open(os.path.join(source_dir, "docker", "nginx.conf")) as f:
            conf = f.read()
        servers = "".join("    server 127.0.0.1:%d max_fails=1 fail_timeout=2s;\n" % r.port
                          for r in replicas)
        conf, n_upstream = re.subn(r"^\s*server sketchlift:8080[^\n]*\n", servers, conf, flags=re.M)
        conf, n_listen = re.subn(r"^(\s*)listen 8080;", r"\g<1>listen 127.0.0.1:%d;" % self.port,
                                 conf, flags=re.M)
        conf = conf.replace("/var/lib/nginx/", self.prefix + "/")
        conf = conf.replace("access_log /dev/stdout;", "access_log %s/access.log;" % self.prefix)
        if n_upstream != 1 or n_listen != 1 or "/var/lib/nginx" in conf:
            fail("docker/nginx.conf no longer has the lines this test localises")
        self.conf = os.path.join(self.prefix, "nginx.conf")
        with open(self.conf, "w") as f:
            f.write(conf)
        self.log = open(os.path.join(self.prefix, "stderr.log"), "ab")
        self.proc = subprocess.Popen(
            [nginx, "-p", self.prefix, "-c", self.conf, "-e", os.path.join(self.prefix, "error.log"),
             "-g", "daemon off; pid %s/nginx.pid;" % self.prefix],
            stdout=self.log, stderr=self.log)
        wait_until(lambda: answers(self.port) or self.proc.poll() is not None, 20, name)
        if self.proc.poll() is not None:
            fail("nginx did not start: " + open(os.path.join(self.prefix, "error.log")).read())

    def kill(self):
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGQUIT)  # graceful
            try:
                self.proc.wait(timeout=10)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()


def check_pipelining(port):
    """A solve and a probe in one write on one connection: both are answered, in order."""
    head = ("POST /v1/quadrangulate HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
            "Content-Length: %d\r\n\r\n" % len(SOLVE)).encode()
    probe = b"GET /livez HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n"
    with socket.create_connection(("127.0.0.1", port), timeout=20) as s:
        s.sendall(head + SOLVE + probe)
        reply = b""
        while True:
            chunk = s.recv(65536)
            if not chunk:
                break
            reply += chunk
    statuses = re.findall(rb"HTTP/1\.1 (\d{3}) ", reply)
    if statuses != [b"200", b"200"]:
        fail("pipelined solve + /livez: statuses %r" % statuses)
    if b'"status":"alive"' not in reply or b'"quads"' not in reply:
        fail("pipelined answers are not a solve then /livez")
    print("pipelining: 2 requests in one write, 2 answers")


def open_slow(port, n):
    """n connections that sent a partial request; even ones trickle, odd ones stay silent."""
    conns = []
    for _ in range(n):
        s = socket.create_connection(("127.0.0.1", port), timeout=5)
        s.sendall(b"GET /livez HTTP/1.1\r\nHost: x\r\n")
        conns.append(s)
    return conns[0::2], conns[1::2]


def closed_by_peer(s):
    s.settimeout(0.01)
    try:
        return s.recv(1024) == b""
    except socket.timeout:
        return False
    except OSError:
        return True


def check_slow_clients(port):
    trickling, silent = open_slow(port, 200)
    stop = threading.Event()

    def trickle():
        n = 0
        while not stop.is_set():
            for s in trickling:
                try:
                    s.sendall(b"X-Slow-%d: 1\r\n" % n)
                except OSError:
                    pass
            n += 1
            stop.wait(0.5)

    thread = threading.Thread(target=trickle)
    thread.start()
    worst = {"livez": 0.0, "solve": 0.0}
    try:
        end = time.monotonic() + 3
        while time.monotonic() < end:
            for name, method, path, body in (("livez", "GET", "/livez", None),
                                             ("solve", "POST", "/v1/quadrangulate", SOLVE)):
                start = time.monotonic()
                status, _ = request(port, method, path, body)
                worst[name] = max(worst[name], time.monotonic() - start)
                if status != 200:
                    fail("%s through nginx under 200 slow clients: %d" % (path, status))
        print("200 slow clients: /livez worst %.0f ms, solve worst %.0f ms"
              % (worst["livez"] * 1e3, worst["solve"] * 1e3))
        # The header deadline: nginx drops the silent ones (generous slack for a busy machine).
        deadline = time.monotonic() + HEADER_TIMEOUT_S + 10
        while time.monotonic() < deadline and not all(closed_by_peer(s) for s in silent):
            time.sleep(0.25)
        still_open = sum(1 for s in silent if not closed_by_peer(s))
        if still_open:
            fail("%d silent connections still open %d s after client_header_timeout"
                 % (still_open, 10))
        print("header deadline: all 100 silent connections closed by nginx")
    finally:
        stop.set()
        thread.join()
        for s in trickling + silent:
            s.close()


class Load:
    """`clients` threads posting solves through nginx in a closed loop."""

    def __init__(self, port, clients):
        self.port, self.clients = port, clients
        self.ok = 0
        self.failures = []
        self.lock = threading.Lock()
        self.stop = threading.Event()
        self.threads = [threading.Thread(target=self.run) for _ in range(clients)]

    def run(self):
        while not self.stop.is_set():
            try:
                status, body = request(self.port, "POST", "/v1/quadrangulate", SOLVE, timeout=60)
                outcome = None if status == 200 else "%d %s" % (status, body[:200])
            except Exception as e:  # any transport or protocol failure counts
                outcome = repr(e)
            with self.lock:
                if outcome is None:
                    self.ok += 1
                else:
                    self.failures.append(outcome)

    def __enter__(self):
        for t in self.threads:
            t.start()
        return self

    def __exit__(self, *exc):
        self.stop.set()
        for t in self.threads:
            t.join()


def check_rolling_restart(port, replicas):
    before = [r.solves_served() for r in replicas]
    with Load(port, 4) as load:
        time.sleep(1.5)
        for r in replicas:
            r.stop()
            time.sleep(1.0)  # load runs on the other replica alone
            r.start()
            # As a rollout waits for readiness and more: longer than fail_timeout (2 s), so
            # nginx has taken the restarted replica back before the next one stops.
            time.sleep(3.0)
    if load.failures:
        fail("%d of %d requests failed across the rolling restart, first: %s"
             % (len(load.failures), load.ok + len(load.failures), load.failures[0]))
    if load.ok < 10:
        fail("only %d solves during the rolling restart" % load.ok)
    served = [r.solves_served() for r in replicas]
    if min(served) == 0:
        fail("a replica served no solve after its restart: %r" % served)
    print("rolling restart: %d solves, 0 failed (before restart replicas had served %r)"
          % (load.ok, before))


def throughput(port, seconds=4, clients=4):
    with Load(port, clients) as load:
        time.sleep(seconds)
    if load.failures:
        fail("throughput run: %d failures, first: %s" % (len(load.failures), load.failures[0]))
    return load.ok / seconds


def main():
    # ctest's timeout sends SIGTERM: leave through the finally below, which stops everything.
    signal.signal(signal.SIGTERM, lambda *_: sys.exit("terminated"))
    if len(sys.argv) < 3:
        fail("usage: nginx_front_test.py SKETCHLIFT_BINARY SOURCE_DIR [NGINX]")
    binary, source_dir = sys.argv[1], sys.argv[2]
    nginx = sys.argv[3] if len(sys.argv) > 3 else shutil.which("nginx") or "/usr/sbin/nginx"
    work = tempfile.mkdtemp(prefix="sketchlift_nginx_")
    os.chmod(work, 0o755)
    started = []
    try:
        replicas = [Replica(binary, work, "replica%d" % i) for i in (1, 2)]
        for r in replicas:
            r.start()
            started.append(r)
        front = Nginx(nginx, source_dir, work, "nginx2", replicas)
        started.append(front)
        single = Nginx(nginx, source_dir, work, "nginx1", replicas[:1])
        started.append(single)

        check_pipelining(front.port)
        check_slow_clients(front.port)
        check_rolling_restart(front.port, replicas)
        one, two = throughput(single.port), throughput(front.port)
        print("throughput through nginx, 4 clients, --max-concurrent-solves 1 per replica, "
              "%d cores: 1 replica %.1f solves/s, 2 replicas %.1f solves/s (x%.2f)"
              % (os.cpu_count(), one, two, two / one if one else float("nan")))
        print("nginx front: all checks passed")
    finally:
        for p in reversed(started):
            p.kill()
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()

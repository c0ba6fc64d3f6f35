#!/usr/bin/env python3
"""The runtime stage of docker/Dockerfile, checked without a container engine.

Usage: runtime_image_test.py SKETCHLIFT_BINARY RUNTIME_PACKAGES_TXT

1. Installs exactly the packages of docker/runtime-packages.txt (what the image's runtime
   stage installs) with apt-get; packages already installed are kept as they are
   (--no-upgrade), so the test never changes a shared machine's versions.
2. Proves the list complete: every library `ldd` resolves for the binary belongs to a package
   of the list, to a package those depend on (the image gets them the same way), or to a
   package of priority "required" (in every Debian base image, debian:12-slim included).
3. Runs `sketchlift serve` as user nobody (setpriv, no new privileges) from a read-only
   working directory; when this process may create a mount namespace, the whole root
   filesystem is read-only for the server too (the manifests' readOnlyRootFilesystem).
   GET /livez answers 200 and one small quadrangulation is solved (16 quads).

Exit 77 (ctest SKIP) with the reason when apt/dpkg are not there or we are not root.
"""
import http.client
import json
import os
import shutil
import socket
import subprocess
import sys
import tempfile
import time

SKIP = 77


def skip(why):
    print("SKIP:", why)
    sys.exit(SKIP)


def fail(why):
    print("FAIL:", why)
    sys.exit(1)


def package_list(path):
    names = []
    for line in open(path):
        line = line.split("#", 1)[0].strip()
        if line:
            names.extend(line.split())
    return names


def install(packages):
    cmd = ["apt-get", "install", "-y", "-q", "--no-install-recommends", "--no-upgrade",
           "-o", "DPkg::Lock::Timeout=300"] + packages
    env = dict(os.environ, DEBIAN_FRONTEND="noninteractive")
    r = subprocess.run(cmd, env=env, capture_output=True, text=True)
    print("$", " ".join(cmd))
    print("\n".join(r.stdout.strip().splitlines()[-3:]))
    if r.returncode != 0:
        fail("apt-get install of the runtime list failed:\n" + r.stderr)


def installed_packages():
    """name -> (priority, [alternative groups of dependency names], [provided names])."""
    fmt = "${Package}\t${Status}\t${Priority}\t${Pre-Depends}, ${Depends}\t${Provides}\n"
    out = subprocess.run(["dpkg-query", "-W", "-f", fmt], capture_output=True, text=True).stdout
    pkgs = {}
    for line in out.splitlines():
        name, status, priority, depends, provides = (line.split("\t") + [""] * 5)[:5]
        if not status.endswith(" installed"):
            continue
        groups = []
        for dep in depends.split(","):
            alts = [a.strip().split(" ")[0].split(":")[0] for a in dep.split("|") if a.strip()]
            if alts:
                groups.append(alts)
        provided = [p.strip().split(" ")[0] for p in provides.split(",") if p.strip()]
        pkgs[name] = (priority, groups, provided)
    return pkgs


def dependency_closure(roots, pkgs):
    """Every installed package that installing `roots` needs (each alternative group is met
    by whichever installed package satisfies it, by name or by Provides)."""
    providers = {}
    for name, (_, _, provided) in pkgs.items():
        providers.setdefault(name, set()).add(name)
        for p in provided:
            providers.setdefault(p, set()).add(name)
    seen, todo = set(), list(roots)
    while todo:
        name = todo.pop()
        if name in seen or name not in pkgs:
            continue
        seen.add(name)
        for group in pkgs[name][1]:
            for alt in group:
                todo.extend(providers.get(alt, ()))
    return seen


def package_of(path):
    real = os.path.realpath(path)
    for p in (path, real, "/usr" + path, real.replace("/usr/lib/", "/lib/", 1)):
        r = subprocess.run(["dpkg", "-S", p], capture_output=True, text=True)
        if r.returncode == 0:
            return r.stdout.split(":", 1)[0].split(",")[0].strip()
    return None


def check_libraries(binary, packages, quiet=False):
    """Raises ValueError naming the first library no package of the list accounts for."""
    out = subprocess.run(["ldd", binary], capture_output=True, text=True, check=True).stdout
    libs = []
    for line in out.splitlines():
        if "=> not found" in line:
            raise ValueError("ldd cannot resolve: " + line.strip())
        parts = line.split("=>")
        if len(parts) == 2 and parts[1].strip().startswith("/"):
            libs.append(parts[1].strip().split(" ")[0])
    pkgs = installed_packages()
    missing = [p for p in packages if p not in pkgs]
    if missing:
        raise ValueError("not installed after apt-get: " + ", ".join(missing))
    closure = dependency_closure(packages, pkgs)
    by_how = {"listed": set(), "dependency of the list": set(), "priority required": set()}
    for lib in libs:
        owner = package_of(lib)
        if owner is None:
            raise ValueError(f"{lib} belongs to no package")
        if owner in packages:
            by_how["listed"].add(owner)
        elif owner in closure:
            by_how["dependency of the list"].add(owner)
        elif pkgs.get(owner, ("",))[0] == "required":
            by_how["priority required"].add(owner)
        else:
            raise ValueError(f"{lib} comes from {owner}, which the runtime list does not install")
    if quiet:
        return
    print(f"ldd: {len(libs)} libraries, all from the runtime list:")
    for how, names in by_how.items():
        print(f"  {how}: {' '.join(sorted(names))}")
    unused = sorted(set(packages) - by_how["listed"] - {"ca-certificates"})
    if unused:
        print("  listed but not linked (kept for the image):", " ".join(unused))


def free_port():
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


def request(port, method, path, body=None):
    c = http.client.HTTPConnection("127.0.0.1", port, timeout=30)
    headers = {"Content-Type": "application/json"} if body is not None else {}
    c.request(method, path, body=body, headers=headers)
    r = c.getresponse()
    return r.status, r.read()


def run_server(binary):
    work = tempfile.mkdtemp(prefix="sketchlift_runtime_")
    try:
        # The binary where the image puts it, readable by nobody; a working directory that
        # nobody may write.
        bindir = os.path.join(work, "bin")
        os.makedirs(bindir)
        exe = os.path.join(bindir, "sketchlift")
        shutil.copy2(binary, exe)
        os.chmod(work, 0o755)
        os.chmod(bindir, 0o755)
        os.chmod(exe, 0o755)
        cwd = os.path.join(work, "ro")
        os.makedirs(cwd)
        os.chmod(cwd, 0o555)
        port = free_port()
        serve = [exe, "serve", "--host", "127.0.0.1", "--port", str(port), "--log-level", "warn"]
        as_nobody = ["setpriv", "--reuid=65534", "--regid=65534", "--clear-groups", "--no-new-privs"]
        # Whole root read-only in a private mount namespace when allowed, else the cwd only.
        ro_root = subprocess.run(["unshare", "--mount", "--propagation", "private", "sh", "-c",
                                  "mount -o remount,bind,ro / && ! touch /ro-probe 2>/dev/null"],
                                 capture_output=True).returncode == 0
        if ro_root:
            cmd = ["unshare", "--mount", "--propagation", "private", "sh", "-c",
                   'mount -o remount,bind,ro / && exec "$@"', "sh"] + as_nobody + serve
        else:
            cmd = as_nobody + serve
        print("read-only:", "the whole root filesystem" if ro_root else "the working directory",
              f"({cwd})")
        server = subprocess.Popen(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
        try:
            status = None
            for _ in range(200):
                try:
                    status, body = request(port, "GET", "/livez")
                    break
                except OSError:
                    if server.poll() is not None:
                        fail("the server exited: " + server.stdout.read().decode())
                    time.sleep(0.05)
            if status != 200:
                fail(f"/livez answered {status}")
            print("GET /livez:", status, body.decode())
            pid = server.pid  # unshare, sh and setpriv each exec the next: one process
            uid = [l for l in open(f"/proc/{pid}/status") if l.startswith("Uid:")][0].split()[1:]
            if any(u != "65534" for u in uid):
                fail(f"the server runs as uid {uid}, not nobody")
            if os.access(cwd, os.W_OK) and os.geteuid() != 0:
                fail("the working directory is writable")
            print("server uid:", uid[0], "cwd:", os.readlink(f"/proc/{pid}/cwd"))
            square = {"curves": [{"id": "b", "points": [[0, 0, 0], [1, 0, 0]]},
                                 {"id": "r", "points": [[1, 0, 0], [1, 1, 0]]},
                                 {"id": "t", "points": [[1, 1, 0], [0, 1, 0]]},
                                 {"id": "l", "points": [[0, 1, 0], [0, 0, 0]]}],
                      "cycles": [["b", "r", "t", "l"]], "options": {"edge_length": 0.25}}
            status, body = request(port, "POST", "/v1/quadrangulate", json.dumps(square))
            if status != 200:
                fail(f"quadrangulate answered {status}: {body[:300]!r}")
            stats = json.loads(body)["stats"]
            if stats["quads"] != 16:
                fail(f"unexpected stats {stats}")
            print("POST /v1/quadrangulate:", status, "quads", stats["quads"], "vertices", stats["vertices"])
        finally:
            server.terminate()
            try:
                server.wait(timeout=30)
            except subprocess.TimeoutExpired:
                server.kill()
    finally:
        os.chmod(os.path.join(work, "ro"), 0o755)
        shutil.rmtree(work, ignore_errors=True)


def main():
    if len(sys.argv) != 3:
        fail(__doc__)
    binary, list_path = sys.argv[1], sys.argv[2]
    for tool in ("apt-get", "dpkg", "dpkg-query", "ldd"):
        if shutil.which(tool) is None:
            skip(f"{tool} is not available: this is not a Debian-like system")
    if os.geteuid() != 0:
        skip("installing packages and switching to user nobody need root")
    packages = package_list(list_path)
    install(packages)
    try:
        check_libraries(binary, packages)
    except ValueError as e:
        fail(str(e))
    # The check has teeth: a list without a linked package that no other listed package
    # pulls in is reported incomplete.
    pkgs = installed_packages()
    for left_out in packages:
        rest = [p for p in packages if p != left_out]
        if left_out in dependency_closure(rest, pkgs) or left_out == "ca-certificates":
            continue
        try:
            check_libraries(binary, rest, quiet=True)
            fail(f"a list without {left_out} passed the ldd check")
        except ValueError as e:
            print(f"without {left_out}:", e)
        break
    if shutil.which("setpriv") is None:
        fail("setpriv (util-linux) is missing")
    run_server(binary)
    print("PASS")


if __name__ == "__main__":
    main()

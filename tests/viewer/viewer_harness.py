"""What the viewer tests share: prerequisites (skip or fail), running `holostep preview`, serving
a folder on 127.0.0.1 and driving Debian's chromium over it (drive_preview.mjs).

A missing prerequisite (chromium, playwright-core in tests/viewer/node_modules, three.js staged
by the build, shared data) skips the test (exit 77) with a message, and fails it (exit 1) when
HOLOSTEP_REQUIRE_SHARED_DATA=1, as in CI.
"""
import functools
import http.server
import json
import os
import shutil
import subprocess
import sys
import threading

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.dirname(os.path.dirname(HERE))
CHROMIUM = "/usr/bin/chromium"
SKIP = 77


class Failure(Exception):
    pass


def required():
    return os.environ.get("HOLOSTEP_REQUIRE_SHARED_DATA") == "1"


def missing(what, fix):
    """Skips (exit 77) or, when required, fails: `what` is absent."""
    if required():
        print(f"FAIL: {what} is missing (HOLOSTEP_REQUIRE_SHARED_DATA=1); {fix}")
        sys.exit(1)
    print(f"SKIP: {what} is missing; {fix}")
    sys.exit(SKIP)


def need_browser(viewer_dir):
    if not os.access(CHROMIUM, os.X_OK):
        missing(CHROMIUM, "install it with bash scripts/install-deps.sh (Debian package chromium)")
    if not os.path.isfile(os.path.join(HERE, "node_modules", "playwright-core", "package.json")):
        missing("tests/viewer/node_modules/playwright-core", "run bash scripts/install-node-deps.sh")
    need_three(viewer_dir)
    if shutil.which("node") is None:
        missing("node", "nodejs comes with the machine image")


def need_three(viewer_dir):
    if not os.path.isfile(os.path.join(viewer_dir, "three", "build", "three.module.js")):
        missing(f"three.js in the staged viewer {viewer_dir}",
                "run bash scripts/install-node-deps.sh, then build the holostep target")


def need_shared(path):
    if not os.path.exists(path):
        missing(f"shared data {path}", "place ../shared/data beside the project")
    return path


def run(cmd, expect=0, env=None):
    proc = subprocess.run(cmd, capture_output=True, text=True, env=env)
    if expect is not None and proc.returncode != expect:
        raise Failure(f"{' '.join(cmd)} exited {proc.returncode}, expected {expect}\n"
                      f"stdout: {proc.stdout}\nstderr: {proc.stderr}")
    return proc


def synthetic_take(holostep, scenario, work):
    """A holostep.take/1 made by HoloStep itself: synth a C3D, analyse it."""
    c3d = os.path.join(work, f"{scenario}.c3d")
    run([holostep, "synth", "--scenario", scenario, "--out", c3d])
    run([holostep, "analyze", c3d, "--out", work, "--quiet"])
    return os.path.join(work, f"{scenario}.take.json")


def figure_for(plan, work):
    """The test character for a plan (make_stepping_figure.py)."""
    out = os.path.join(work, os.path.basename(plan).replace(".plan.json", ".glb"))
    run(["/usr/bin/python3", os.path.join(HERE, "make_stepping_figure.py"), plan, out])
    return out


class Quiet(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


class Server:
    """http.server on a free loopback port (port 0: the kernel picks), in a thread."""

    def __init__(self, root):
        handler = functools.partial(Quiet, directory=root)
        self.httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
        self.url = f"http://127.0.0.1:{self.httpd.server_address[1]}/"
        self.thread = threading.Thread(target=self.httpd.serve_forever, daemon=True)

    def __enter__(self):
        self.thread.start()
        return self

    def __exit__(self, *exc):
        self.httpd.shutdown()
        self.httpd.server_close()


def drive(folder, shot, times, query="", shot_time=None):
    """Serves `folder`, opens it in chromium, returns drive_preview.mjs's JSON."""
    with Server(folder) as server:
        proc = subprocess.run(
            ["node", os.path.join(HERE, "drive_preview.mjs"), server.url + query, shot,
             ",".join(str(t) for t in times)] + ([] if shot_time is None else [str(shot_time)]),
            capture_output=True, text=True, timeout=180, cwd=HERE)
    if proc.returncode != 0 or not proc.stdout.strip():
        raise Failure(f"drive_preview.mjs exited {proc.returncode}\n{proc.stdout}\n{proc.stderr}")
    return json.loads(proc.stdout.strip().splitlines()[-1])


def main(body):
    """Runs `body()`; a Failure or an AssertionError prints its message and exits 1."""
    try:
        body()
    except (Failure, AssertionError) as e:
        print(f"FAIL: {e}")
        sys.exit(1)
    print("PASS")

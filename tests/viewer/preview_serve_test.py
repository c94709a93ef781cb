"""`holostep preview --serve`: the folder on 127.0.0.1 and nothing else.

A written preview is served on a port the kernel picks; raw HTTP requests (http.client sends the
target as given, no normalising) check that the page, the module and the assets come back byte
for byte with the MIME types a browser needs (text/html, text/javascript for ES modules,
application/wasm for streaming compilation, model/gltf-binary, application/json), HEAD without a
body; and that every way out of the folder is refused: "..", percent-encoded "..", "..%2f",
a symbolic link to a file outside, hidden files, an absolute-form target; POST is 405, a
malformed request 400. The secret file beside the folder never comes back. Serving alone needs
a preview folder (exit 2), a port in use is named (exit 1), SIGTERM stops it (exit 0).

usage: preview_serve_test.py --holostep BIN --viewer DIR
"""
import argparse
import http.client
import os
import random
import signal
import socket
import subprocess
import sys
import tempfile

import viewer_harness as vh

FIXTURE = os.path.join(vh.HERE, "fixtures", "turn_right_3_steps.plan.json")
SECRET = b"not for the browser\n"


def start(holostep, folder, port=0):
    proc = subprocess.Popen([holostep, "preview", "--serve", "--port", str(port), "--out", folder],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    line = proc.stdout.readline()
    if "http://127.0.0.1:" not in line:
        proc.kill()
        raise vh.Failure(f"--serve printed {line!r}; stderr {proc.stderr.read()!r}")
    return proc, int(line.split("http://127.0.0.1:")[1].split("/")[0])


def request(port, method, target):
    conn = http.client.HTTPConnection("127.0.0.1", port, timeout=10)
    conn.putrequest(method, target, skip_host=True, skip_accept_encoding=True)
    conn.putheader("Host", f"127.0.0.1:{port}")
    conn.endheaders()
    r = conn.getresponse()
    body = r.read()
    conn.close()
    return r.status, r.getheader("Content-Type"), body


def raw(port, data):
    with socket.create_connection(("127.0.0.1", port), timeout=10) as s:
        s.sendall(data)
        return s.recv(4096).decode(errors="replace")


def body(args, work):
    glb = vh.figure_for(FIXTURE, work)
    folder = os.path.join(work, "site", "preview")
    vh.run([args.holostep, "preview", "--plan", FIXTURE, "--glb", glb, "--out", folder])
    with open(os.path.join(work, "site", "secret.txt"), "wb") as f:
        f.write(SECRET)
    os.symlink(os.path.join(work, "site", "secret.txt"), os.path.join(folder, "link.txt"))
    os.makedirs(os.path.join(folder, "empty"))
    with open(os.path.join(folder, ".hidden"), "wb") as f:
        f.write(SECRET)

    proc, port = start(args.holostep, folder)
    try:
        wanted = {"/": ("index.html", "text/html; charset=utf-8"),
                  "/js/main.js?v=1": ("js/main.js", "text/javascript; charset=utf-8"),
                  "/preview.json": ("preview.json", "application/json"),
                  "/assets/turn_right_3_steps.glb": ("assets/turn_right_3_steps.glb", "model/gltf-binary"),
                  "/style.css": ("style.css", "text/css; charset=utf-8")}
        has_module = os.path.isfile(os.path.join(folder, "wasm", "holostep_wasm.wasm"))
        if has_module:
            wanted["/wasm/holostep_wasm.wasm"] = ("wasm/holostep_wasm.wasm", "application/wasm")
            wanted["/wasm/holostep_wasm.js"] = ("wasm/holostep_wasm.js", "text/javascript; charset=utf-8")
        # A build without emscripten (the sanitizer lane's) stages no module; whether the module
        # is built where emcc exists is the Wasm.* tests' to check, not this one's.
        for target, (rel, mime) in wanted.items():
            status, ctype, data = request(port, "GET", target)
            assert status == 200 and ctype == mime, f"GET {target}: {status} {ctype}, expected 200 {mime}"
            assert data == open(os.path.join(folder, rel), "rb").read(), f"GET {target}: other bytes"
            status, ctype, data = request(port, "HEAD", target)
            assert status == 200 and ctype == mime and data == b"", f"HEAD {target}: {status} {ctype} {len(data)}"
        print(f"{len(wanted)} files served byte for byte with their MIME types"
              f"{' (the module as application/wasm)' if has_module else ''}; HEAD without a body")
        refused = ["/../secret.txt", "/%2e%2e/secret.txt", "/assets/%2E%2E/%2e%2e/secret.txt",
                   "/..%2fsecret.txt", "/assets/..%2f..%2fsecret.txt", "/link.txt", "/.hidden",
                   "/empty/", "/missing.html", "/%zz", "http://127.0.0.1/index.html", "/%00index.html"]
        for target in refused:
            status, _, data = request(port, "GET", target)
            assert status == 404 and SECRET not in data, f"GET {target}: {status} {data[:60]!r}"
        print(f"{len(refused)} ways out of the folder (or to nothing) refused with 404")
        status, _, _ = request(port, "POST", "/index.html")
        assert status == 405, f"POST: {status}"
        assert raw(port, b"NONSENSE\r\n\r\n").startswith("HTTP/1.1 400"), "a malformed request is not 400"
        # Mutated requests (the request parser's fuzzing): every one answered or closed, and
        # the server still serves afterwards.
        rng = random.Random(1)
        seeds = [b"GET /index.html HTTP/1.1\r\nHost: x\r\n\r\n", b"HEAD /js/main.js HTTP/1.0\r\n\r\n",
                 b"GET /assets/%41 HTTP/1.1\r\n\r\n"]
        for i in range(200):
            data = bytearray(rng.choice(seeds))
            for _ in range(rng.randint(1, 4)):
                k = rng.randrange(4)
                at = rng.randrange(len(data) + 1)
                if k == 0:
                    data = data[:at]
                elif k == 1 and data:
                    data[min(at, len(data) - 1)] = rng.choice(b"% /.\x00\xff\r\n?#\\")
                elif k == 2:
                    data[at:at] = rng.choice([b"../", b"%2e%2e/", b"%", b"%0", b" ", b"\r\n\r\n", b"/" * 300])
                else:
                    data[at:at] = b"A" * rng.choice([10, 5000, 9000])
            try:
                with socket.create_connection(("127.0.0.1", port), timeout=10) as sock:
                    sock.sendall(bytes(data))
                    sock.shutdown(socket.SHUT_WR)
                    reply = sock.recv(65536)
            except OSError:  # closed early (a head over 8 KB, a reset): no answer is fine
                reply = b""
            assert SECRET not in reply, f"request {bytes(data)!r} got the secret"
            assert reply == b"" or reply.startswith(b"HTTP/1.1 "), f"{bytes(data)!r}: {reply[:80]!r}"
        status, _, _ = request(port, "GET", "/")
        assert status == 200, f"after 200 mutated requests GET / gives {status}"
        print("200 mutated requests answered or closed, none got the secret; still serving")
        # A second server on the same port: refused with the reason.
        second = subprocess.run([args.holostep, "preview", "--serve", "--port", str(port), "--out", folder],
                                capture_output=True, text=True, timeout=30)
        assert second.returncode == 1 and f"127.0.0.1:{port}" in second.stderr, (second.returncode, second.stderr)
    finally:
        proc.send_signal(signal.SIGTERM)
        code = proc.wait(timeout=30)
    assert code == 0, f"--serve exited {code} on SIGTERM"
    not_preview = subprocess.run([args.holostep, "preview", "--serve", "--out", os.path.join(work, "site")],
                                 capture_output=True, text=True, timeout=30)
    assert not_preview.returncode == 2 and "not a preview folder" in not_preview.stderr, not_preview.stderr
    print("POST 405, malformed 400, a busy port named (exit 1), a non-preview folder refused (exit 2), "
          "SIGTERM stops it (exit 0)")


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--holostep", required=True)
    p.add_argument("--viewer", required=True)
    args = p.parse_args()
    vh.need_three(args.viewer)
    with tempfile.TemporaryDirectory(prefix="holostep-serve-") as work:
        vh.main(lambda: body(args, work))


if __name__ == "__main__":
    sys.exit(main())

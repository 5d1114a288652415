#!/usr/bin/env python3
"""Watches satyrr_monitor's page in headless Chromium through the DevTools protocol (CDP).

Python standard library only (a WebSocket client over a plain socket): no network access and
no package installed at test time. One Chromium process, one page, kept open while the test
changes what the robot does: no --dump-dom, no --virtual-time-budget (virtual time does not
advance while a fetch is pending, and the page's event stream is a fetch that never ends).

  cdp_page_probe.py --chromium PATH --url URL --profile DIR --duration S --screenshot PNG
                    [--until-state STATE --until-velocity V]

Prints one JSON line per reading (every --period s): t_s, frames, state, reason, velocity,
velocity_des, lc_received, ls_received, command_mode, velocity_axis (the y-axis labels of the
velocity chart). Stops after --duration, or once the page shows --until-state with a velocity
above --until-velocity for 2 readings; then saves a PNG screenshot of the page and exits 0.
Exit 1: Chromium or the page did not come up (the reason on stderr).
"""
import argparse
import base64
import json
import os
import socket
import struct
import subprocess
import sys
import time
import urllib.request

READING_JS = r"""
(() => {
  const t = (id) => { const e = document.getElementById(id); return e ? e.textContent : null; };
  const axis = Array.from(document.querySelectorAll('#c_vel .dygraph-axis-label-y')).map(e => e.textContent);
  return JSON.stringify({
    frames: Number(document.body.getAttribute('data-frames') || 0),
    state: t('safety_state'), reason: t('safety_reason'),
    velocity: t('velocity_mps'), velocity_des: t('velocity_des_mps'),
    lc_received: t('lc_received'), ls_received: t('ls_received'),
    command_mode: t('command_mode'), conn: t('conn'), velocity_axis: axis,
  });
})()
"""


class WebSocket:
    """The client side of RFC 6455, text frames only (what CDP uses)."""

    def __init__(self, url, timeout_s):
        assert url.startswith("ws://")
        host_port, _, path = url[len("ws://"):].partition("/")
        host, _, port = host_port.partition(":")
        self.sock = socket.create_connection((host, int(port)), timeout=timeout_s)
        key = base64.b64encode(os.urandom(16)).decode()
        self.sock.sendall((f"GET /{path} HTTP/1.1\r\nHost: {host_port}\r\nUpgrade: websocket\r\n"
                           f"Connection: Upgrade\r\nSec-WebSocket-Key: {key}\r\n"
                           "Sec-WebSocket-Version: 13\r\n\r\n").encode())
        head = b""
        while b"\r\n\r\n" not in head:
            chunk = self.sock.recv(4096)
            if not chunk:
                raise RuntimeError("websocket handshake: connection closed")
            head += chunk
        status = head.split(b"\r\n", 1)[0]
        if b" 101 " not in status:
            raise RuntimeError(f"websocket handshake refused: {status!r}")
        self.buf = head.split(b"\r\n\r\n", 1)[1]

    def send(self, text):
        data = text.encode()
        header = bytes([0x81])
        n = len(data)
        if n < 126:
            header += bytes([0x80 | n])
        elif n < 65536:
            header += bytes([0x80 | 126]) + struct.pack(">H", n)
        else:
            header += bytes([0x80 | 127]) + struct.pack(">Q", n)
        mask = os.urandom(4)
        self.sock.sendall(header + mask + bytes(b ^ mask[i % 4] for i, b in enumerate(data)))

    def _read(self, n):
        while len(self.buf) < n:
            chunk = self.sock.recv(1 << 16)
            if not chunk:
                raise RuntimeError("websocket closed by Chromium")
            self.buf += chunk
        out, self.buf = self.buf[:n], self.buf[n:]
        return out

    def recv(self):
        message = b""
        while True:
            b0, b1 = self._read(2)
            n = b1 & 0x7F
            if n == 126:
                n = struct.unpack(">H", self._read(2))[0]
            elif n == 127:
                n = struct.unpack(">Q", self._read(8))[0]
            mask = self._read(4) if b1 & 0x80 else None
            payload = self._read(n)
            if mask:
                payload = bytes(b ^ mask[i % 4] for i, b in enumerate(payload))
            opcode = b0 & 0x0F
            if opcode == 0x8:
                raise RuntimeError("websocket closed by Chromium")
            if opcode == 0x9:  # ping: answer, keep reading
                continue
            message += payload
            if b0 & 0x80:
                return message.decode()


class Cdp:
    def __init__(self, ws):
        self.ws = ws
        self.next_id = 0

    def call(self, method, **params):
        self.next_id += 1
        mine = self.next_id
        self.ws.send(json.dumps({"id": mine, "method": method, "params": params}))
        while True:
            m = json.loads(self.ws.recv())
            if m.get("id") == mine:
                if "error" in m:
                    raise RuntimeError(f"{method}: {m['error']}")
                return m.get("result", {})


def devtools_port(profile, proc, timeout_s):
    """Chromium writes the port it chose (--remote-debugging-port=0) to DevToolsActivePort."""
    path = os.path.join(profile, "DevToolsActivePort")
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if proc.poll() is not None:
            raise RuntimeError(f"chromium exited with {proc.returncode} before DevTools came up")
        try:
            with open(path) as f:
                first = f.readline().strip()
            if first:
                return int(first)
        except (OSError, ValueError):
            pass
        time.sleep(0.1)
    raise RuntimeError(f"no {path} after {timeout_s} s")


def page_target(port, timeout_s):
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        try:
            with urllib.request.urlopen(f"http://127.0.0.1:{port}/json/list", timeout=5) as r:
                for t in json.load(r):
                    if t.get("type") == "page" and "webSocketDebuggerUrl" in t:
                        return t["webSocketDebuggerUrl"]
        except OSError:
            pass
        time.sleep(0.2)
    raise RuntimeError("chromium shows no page target")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--chromium", required=True)
    ap.add_argument("--url", required=True)
    ap.add_argument("--profile", required=True, help="a fresh Chromium user-data folder")
    ap.add_argument("--duration", type=float, default=60.0)
    ap.add_argument("--period", type=float, default=0.25)
    ap.add_argument("--screenshot", required=True)
    ap.add_argument("--until-state", default="")
    ap.add_argument("--until-velocity", type=float, default=0.0)
    ap.add_argument("--startup-timeout", type=float, default=90.0)
    a = ap.parse_args()

    os.makedirs(a.profile, exist_ok=True)
    log = open(os.path.join(a.profile, "..", os.path.basename(a.profile) + ".chromium.log"), "w")
    proc = subprocess.Popen([a.chromium, "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
                             "--no-default-browser-check", "--disable-extensions", "--disable-background-networking",
                             "--disable-component-update", "--disable-sync", "--metrics-recording-only",
                             f"--user-data-dir={a.profile}", "--window-size=1500,1000",
                             "--remote-debugging-address=127.0.0.1", "--remote-debugging-port=0", "about:blank"],
                            stdout=log, stderr=log)
    try:
        t0 = time.monotonic()
        port = devtools_port(a.profile, proc, a.startup_timeout)
        ws = WebSocket(page_target(port, a.startup_timeout), timeout_s=30)
        cdp = Cdp(ws)
        cdp.call("Page.enable")
        cdp.call("Page.navigate", url=a.url)
        print(json.dumps({"event": "navigated", "startup_s": round(time.monotonic() - t0, 2)}), flush=True)
        start = time.monotonic()
        hits = 0
        while time.monotonic() - start < a.duration:
            r = cdp.call("Runtime.evaluate", expression=READING_JS, returnByValue=True)
            value = r.get("result", {}).get("value")
            if isinstance(value, str):
                reading = json.loads(value)
                reading["t_s"] = round(time.monotonic() - start, 3)
                print(json.dumps(reading), flush=True)
                try:
                    v = float(reading.get("velocity") or "nan")
                except ValueError:
                    v = float("nan")
                if a.until_state and reading.get("state") == a.until_state and v > a.until_velocity:
                    hits += 1
                    if hits >= 2:
                        break
                else:
                    hits = 0
            time.sleep(a.period)
        shot = cdp.call("Page.captureScreenshot", format="png")
        with open(a.screenshot, "wb") as f:
            f.write(base64.b64decode(shot["data"]))
        print(json.dumps({"event": "screenshot", "file": a.screenshot}), flush=True)
        try:
            cdp.call("Browser.close")
        except RuntimeError:
            pass
        return 0
    except (RuntimeError, OSError) as e:
        print(f"cdp_page_probe: {e}", file=sys.stderr, flush=True)
        return 1
    finally:
        try:
            proc.wait(timeout=15)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
        log.close()


if __name__ == "__main__":
    sys.exit(main())

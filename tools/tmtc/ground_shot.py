#!/usr/bin/env python3
"""The Topspin display in the Yamcs web interface and a headless Chromium screenshot of it with
live values (issue 16, docs/ground.md).

  ground_shot.py [--url http://127.0.0.1:8090] [--out build/ground/topspin-display.png]
                 [--duration 60] [--pace 6]

Needs a running Yamcs (make ground). Creates (or re-creates) the parameter list of
ground/yamcs/displays/topspin.yaml in instance `topspin`, streams a paced INTERBALL run to it
(topspin-sim --downlink udp:127.0.0.1:10015), opens the list's page in headless Chromium over
the DevTools protocol, checks that the page shows every parameter with a value (not an error and
not empty) and writes the PNG and the page text (.txt beside it). Exit status 1 with the reason
when a check fails, 2 when Chromium or Yamcs is missing."""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
import urllib.request

import yaml

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
BUILD = os.environ.get("TOPSPIN_BUILD", os.path.join(ROOT, "build"))
DISPLAY = os.path.join(ROOT, "ground", "yamcs", "displays", "topspin.yaml")
INSTANCE = "topspin"
CDP_PORT = 9333


def http(method, url, body=None):
    data = json.dumps(body).encode() if body is not None else None
    req = urllib.request.Request(url, data=data, method=method,
                                 headers={"Content-Type": "application/json"})
    with urllib.request.urlopen(req, timeout=10) as r:
        txt = r.read().decode()
    return json.loads(txt) if txt.strip() else {}


def create_display(url, path=DISPLAY):
    """The display's parameter list in Yamcs (an older one of the same name is replaced)."""
    with open(path) as f:
        d = yaml.safe_load(f)
    base = f"{url}/api/parameter-lists/{INSTANCE}/lists"
    for old in http("GET", base).get("lists", []):
        if old.get("name") == d["name"]:
            http("DELETE", f"{base}/{old['id']}")
    made = http("POST", base, {"name": d["name"], "description": d.get("description", ""),
                               "patterns": d["parameters"]})
    missing = set(d["parameters"]) - {m["qualifiedName"] for m in made.get("match", [])}
    if missing:
        raise RuntimeError(f"{path}: not in the Yamcs MDB: {sorted(missing)}")
    return made["id"], d["parameters"]


class Chromium:
    """Headless Chromium driven over the DevTools protocol (plain --screenshot only captures the
    top bar: the Yamcs web app loads lazily over a websocket, feasibility.md)."""

    def __init__(self, width=1280, height=900):
        exe = shutil.which("chromium") or shutil.which("chromium-browser")
        if not exe:
            raise FileNotFoundError("chromium not installed (mk/ground.apt, make deps)")
        self.profile = tempfile.mkdtemp(prefix="topspin-chromium-")
        self.proc = subprocess.Popen(
            [exe, "--headless", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
             f"--remote-debugging-port={CDP_PORT}", "--remote-debugging-address=127.0.0.1",
             f"--user-data-dir={self.profile}", f"--window-size={width},{height}", "about:blank"],
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        import websocket  # noqa: PLC0415 (websocket-client, a yamcs-client dependency)
        end = time.monotonic() + 30
        ws_url = None
        while time.monotonic() < end and ws_url is None:
            try:
                pages = http("GET", f"http://127.0.0.1:{CDP_PORT}/json")
                ws_url = next(p["webSocketDebuggerUrl"] for p in pages if p["type"] == "page")
            except (OSError, StopIteration, ValueError):
                time.sleep(0.3)
        if ws_url is None:
            self.close()
            raise RuntimeError("chromium: no DevTools page within 30 s")
        self.ws = websocket.create_connection(ws_url, timeout=30, suppress_origin=True)
        self.n = 0

    def call(self, method, **params):
        self.n += 1
        self.ws.send(json.dumps({"id": self.n, "method": method, "params": params}))
        while True:
            m = json.loads(self.ws.recv())
            if m.get("id") == self.n:
                if "error" in m:
                    raise RuntimeError(f"chromium {method}: {m['error']}")
                return m.get("result", {})

    def text(self):
        r = self.call("Runtime.evaluate", expression="document.body.innerText", returnByValue=True)
        return r.get("result", {}).get("value", "")

    def close(self):
        if getattr(self, "ws", None):
            self.ws.close()
        self.proc.terminate()
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
        shutil.rmtree(self.profile, ignore_errors=True)


def page_values(text, params):
    """{qualified name: value text} of the list's table rows (name, type, source, value, ...)."""
    vals = {}
    for ln in text.splitlines():
        cols = [c.strip() for c in ln.split("\t")]
        if len(cols) >= 4 and cols[0] in params:
            vals[cols[0]] = cols[3]
    return vals


def check_page(text, params, first=None):
    """'' when every parameter is shown with a numeric value (and, given an earlier page's
    values, the frame counter moved: the values are live), else what is wrong."""
    low = text.lower()
    for bad in ("error", "not found", "no rows"):
        if bad in low:
            return f"the page says '{bad}'"
    vals = page_values(text, params)
    for p in params:
        if p not in vals:
            return f"parameter {p} not on the page"
        if not re.match(r"^-?[0-9]", vals[p]):
            return f"parameter {p}: no value ('{vals[p]}')"
    if first is not None and first.get("/topspin/frame") == vals.get("/topspin/frame"):
        return "the frame counter did not move: not live"
    return ""


def shoot(url, out_png, list_id, params, wait_s=40.0, on_loaded=None):
    """Screenshot of the list page once it shows every value, live; returns (why not, text).
    on_loaded() is called once the page lists every parameter (values or not): the caller starts
    its telemetry stream then, so a parameter reported once (the TS instants of the 600 s window
    report) cannot arrive before the page has subscribed to it (it did under load: '-' shown)."""
    page = f"{url}/telemetry/parameter-lists/{list_id}/realtime?c={INSTANCE}__realtime"
    c = Chromium()
    try:
        c.call("Page.enable")
        c.call("Page.navigate", url=page)
        end, why, text, first = time.monotonic() + wait_s, "not loaded", "", None
        while time.monotonic() < end:
            time.sleep(1.0)
            text = c.text()
            if on_loaded is not None and all(p in page_values(text, params) for p in params):
                on_loaded()
                on_loaded, end = None, time.monotonic() + wait_s  # the stream's time from now
                continue
            why = check_page(text, params, first)
            if not why:
                break
            if first is None and not check_page(text, params):
                first = page_values(text, params)  # all shown: now see them move
        import base64  # noqa: PLC0415
        shot = c.call("Page.captureScreenshot", format="png")
        os.makedirs(os.path.dirname(os.path.abspath(out_png)), exist_ok=True)
        with open(out_png, "wb") as f:
            f.write(base64.b64decode(shot["data"]))
        with open(os.path.splitext(out_png)[0] + ".txt", "w") as f:
            f.write(f"{page}\n\n{text}\n")
        return why, text
    finally:
        c.close()


def stream(duration, pace, out_dir):
    return subprocess.Popen([os.path.join(BUILD, "host", "bin", "topspin-sim"),
                             os.path.join(ROOT, "sim", "scenarios", "interball-auroral.ini"),
                             "--out", out_dir, "--duration", str(duration), "--quiet",
                             "--pace", str(pace), "--downlink", "udp:127.0.0.1:10015"],
                            stdout=subprocess.DEVNULL)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--url", default="http://127.0.0.1:8090")
    ap.add_argument("--out", default=os.path.join(BUILD, "ground", "topspin-display.png"))
    ap.add_argument("--duration", type=float, default=1200)
    ap.add_argument("--pace", type=float, default=40)
    a = ap.parse_args(argv)
    try:
        list_id, params = create_display(a.url)
    except OSError as e:
        print(f"ground_shot: Yamcs at {a.url} does not answer ({e}): make ground", file=sys.stderr)
        return 2
    with tempfile.TemporaryDirectory() as d:
        sims = []
        try:  # the TOS window report (TS instants) comes at 600 s: 15 s at pace 40
            why, _ = shoot(a.url, a.out, list_id, params, wait_s=a.duration / a.pace + 10,
                           on_loaded=lambda: sims.append(stream(a.duration, a.pace, d)))
        except FileNotFoundError as e:
            print(f"ground_shot: {e}", file=sys.stderr)
            return 2
        finally:
            for sim in sims:
                sim.kill()
                sim.wait()
    if why:
        print(f"ground_shot: {a.out}: {why}", file=sys.stderr)
        return 1
    print(f"ground_shot: {a.out}: {len(params)} parameters with live values")
    return 0


if __name__ == "__main__":
    sys.exit(main())

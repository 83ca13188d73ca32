#!/usr/bin/python3
"""Open a page in headless Chromium and drive it through the DevTools protocol.

  cdp_driver.py PAGE.html [--size 1280x800] STEP ...

Steps, in order:
  eval:JS        evaluate a JavaScript expression (awaited when it is a promise); prints its value
  click:JS       evaluate JS to [x, y] (page pixels) and click there with the mouse
  shot:FILE.png  a screenshot of the page

Prints one JSON line per step after a first line {"load_ms": ...}: the time from navigation to
the page's load event and its first frame (document.body.dataset.ready). Exit 0 on success,
1 when a step fails, 77 when Chromium is not installed. Uses only Debian's chromium and
python3-websocket; the flags keep Chromium off the network, which this machine does not have.
"""

import base64
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import urllib.request

import websocket


def fail(message, code=1):
    print(f"cdp_driver: {message}", file=sys.stderr)
    sys.exit(code)


class Page:
    def __init__(self, url):
        self.ws = websocket.create_connection(url, timeout=30, suppress_origin=True)
        self.next_id = 0
        self.events = []

    def call(self, method, **params):
        self.next_id += 1
        self.ws.send(json.dumps({"id": self.next_id, "method": method, "params": params}))
        while True:
            message = json.loads(self.ws.recv())
            if message.get("id") == self.next_id:
                if "error" in message:
                    raise RuntimeError(f"{method}: {message['error'].get('message')}")
                return message.get("result", {})
            if "method" in message:
                self.events.append(message)

    def wait_event(self, name, timeout):
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if any(e["method"] == name for e in self.events):
                return True
            self.ws.settimeout(max(0.1, deadline - time.monotonic()))
            try:
                self.events.append(json.loads(self.ws.recv()))
            except websocket.WebSocketTimeoutException:
                break
        return False

    def evaluate(self, expression):
        result = self.call("Runtime.evaluate", expression=expression, awaitPromise=True,
                           returnByValue=True)
        if "exceptionDetails" in result:
            details = result["exceptionDetails"]
            text = details.get("exception", {}).get("description") or details.get("text")
            raise RuntimeError(f"{expression[:60]}: {text}")
        return result["result"].get("value")


def main(argv):
    args = argv[1:]
    width, height = 1280, 800
    if len(args) >= 2 and args[0] == "--size":
        width, height = (int(v) for v in args[1].split("x"))
        args = args[2:]
    if not args:
        fail("usage: cdp_driver.py PAGE.html [--size WxH] STEP ...", 2)
    page_path = os.path.abspath(args[0])
    if not os.path.isfile(page_path):
        fail(f"{args[0]}: no such page", 2)
    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    if not chromium:
        fail("chromium is not installed (Debian package chromium)", 77)
    profile = tempfile.mkdtemp(prefix="wfsim-chromium-")
    flags = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
             "--disable-background-networking", "--disable-component-update", "--disable-sync",
             "--disable-extensions", "--mute-audio", "--remote-allow-origins=*",
             f"--user-data-dir={profile}", "--remote-debugging-port=0",
             f"--window-size={width},{height}", "about:blank"]
    browser = subprocess.Popen([chromium] + flags, stdout=subprocess.DEVNULL,
                               stderr=subprocess.DEVNULL, start_new_session=True)
    try:
        port_file = os.path.join(profile, "DevToolsActivePort")
        deadline = time.monotonic() + 30
        while not os.path.exists(port_file) or os.path.getsize(port_file) == 0:
            if browser.poll() is not None or time.monotonic() > deadline:
                fail("chromium did not start its DevTools server")
            time.sleep(0.05)
        with open(port_file) as f:
            port = int(f.readline())
        targets = []
        while not targets:
            with urllib.request.urlopen(f"http://127.0.0.1:{port}/json/list", timeout=10) as r:
                targets = [t for t in json.load(r) if t.get("type") == "page"]
            if not targets:
                time.sleep(0.05)
        page = Page(targets[0]["webSocketDebuggerUrl"])
        page.call("Page.enable")
        page.call("Emulation.setDeviceMetricsOverride", width=width, height=height,
                  deviceScaleFactor=1, mobile=False)
        start = time.monotonic()
        page.call("Page.navigate", url="file://" + page_path)
        if not page.wait_event("Page.loadEventFired", 30):
            fail("the page did not load within 30 s")
        while page.evaluate("document.body && document.body.dataset.ready") != "1":
            if time.monotonic() - start > 30:
                fail("the page did not draw its first frame within 30 s")
            time.sleep(0.01)
        print(json.dumps({"load_ms": round(1000 * (time.monotonic() - start), 1)}), flush=True)
        for step in args[1:]:
            kind, _, arg = step.partition(":")
            if kind == "eval":
                value = page.evaluate(arg)
            elif kind == "click":
                x, y = page.evaluate(arg)
                for event in ("mouseMoved", "mousePressed", "mouseReleased"):
                    page.call("Input.dispatchMouseEvent", type=event, x=x, y=y, button="left",
                              clickCount=0 if event == "mouseMoved" else 1)
                value = [x, y]
            elif kind == "shot":
                data = page.call("Page.captureScreenshot", format="png")["data"]
                with open(arg, "wb") as f:
                    f.write(base64.b64decode(data))
                value = arg
            else:
                fail(f"unknown step '{step}'", 2)
            print(json.dumps(value), flush=True)
        return 0
    except (RuntimeError, OSError, websocket.WebSocketException) as e:
        fail(str(e))
    finally:
        try:
            os.killpg(browser.pid, signal.SIGTERM)
            browser.wait(timeout=10)
        except (ProcessLookupError, subprocess.TimeoutExpired):
            os.killpg(browser.pid, signal.SIGKILL)
        shutil.rmtree(profile, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main(sys.argv))

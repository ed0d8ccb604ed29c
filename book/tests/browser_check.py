#!/usr/bin/env python3
"""Opens every page of a built book in headless Chromium and fails on anything a reader would hit.

    browser_check.py BOOK_DIR [--screenshot PAGE.html OUT.png]

For each BOOK_DIR/*.html, loaded from disk as a reader opens it:
  - every local href and src (links, images, style sheets, scripts) names a file that exists,
    and a link's #fragment an id of the page it points to;
  - every image has loaded and decoded (naturalWidth > 0);
  - nothing went to the console as an error: script errors, failed loads, console.error();
  - every <math> element is laid out as MathML: a fraction has its numerator above its
    denominator (a browser without MathML would set them side by side as plain text).
--screenshot writes that page as a PNG and fails if the picture is blank (one colour).

It speaks the DevTools protocol to Chromium over a websocket, with the standard library only
(Debian's chromium package; run as root it needs --no-sandbox). Exit code 0 when all is well,
1 with one line per fault otherwise, 2 on bad usage or when Chromium cannot be started.
"""
import base64
import json
import os
import re
import shutil
import socket
import struct
import subprocess
import sys
import tempfile
import time
import urllib.parse
import urllib.request

from png_rows import decode

LOAD_TIMEOUT_S = 20  # one page from disk loads in well under a second; this is for a loaded machine


class WebSocket:
    """The client half of RFC 6455, enough for DevTools: text frames, masked, unfragmented sends."""

    def __init__(self, url):
        parts = urllib.parse.urlparse(url)
        self.sock = socket.create_connection((parts.hostname, parts.port), timeout=LOAD_TIMEOUT_S)
        key = base64.b64encode(os.urandom(16)).decode()
        self.sock.sendall((f"GET {parts.path} HTTP/1.1\r\nHost: {parts.hostname}:{parts.port}\r\n"
                           f"Upgrade: websocket\r\nConnection: Upgrade\r\nSec-WebSocket-Key: {key}\r\n"
                           "Sec-WebSocket-Version: 13\r\n\r\n").encode())
        response = b""
        while b"\r\n\r\n" not in response:
            chunk = self.sock.recv(4096)
            if not chunk:
                raise RuntimeError("DevTools closed the connection during the handshake")
            response += chunk
        if b" 101 " not in response.split(b"\r\n", 1)[0]:
            raise RuntimeError("DevTools refused the websocket: " + response.split(b"\r\n", 1)[0].decode())
        self.buffer = response.split(b"\r\n\r\n", 1)[1]

    def _read(self, n):
        while len(self.buffer) < n:
            chunk = self.sock.recv(1 << 16)
            if not chunk:
                raise RuntimeError("DevTools closed the connection")
            self.buffer += chunk
        data, self.buffer = self.buffer[:n], self.buffer[n:]
        return data

    def send(self, text):
        payload = text.encode()
        header = bytes([0x81])  # FIN, text
        n = len(payload)
        if n < 126:
            header += bytes([0x80 | n])
        elif n < 1 << 16:
            header += bytes([0x80 | 126]) + struct.pack(">H", n)
        else:
            header += bytes([0x80 | 127]) + struct.pack(">Q", n)
        mask = os.urandom(4)
        self.sock.sendall(header + mask + bytes(b ^ mask[k % 4] for k, b in enumerate(payload)))

    def receive(self):
        message = b""
        while True:
            b0, b1 = self._read(2)
            n = b1 & 0x7F
            if n == 126:
                n = struct.unpack(">H", self._read(2))[0]
            elif n == 127:
                n = struct.unpack(">Q", self._read(8))[0]
            payload = self._read(n)  # the server never masks
            opcode = b0 & 0x0F
            if opcode == 0x8:
                raise RuntimeError("DevTools closed the websocket")
            if opcode in (0x9, 0xA):  # ping, pong: not part of a message
                continue
            message += payload
            if b0 & 0x80:
                return message.decode()


class Browser:
    def __init__(self, chromium):
        self.profile = tempfile.mkdtemp(prefix="book-chromium-")
        self.process = subprocess.Popen(
            [chromium, "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run", "--no-default-browser-check",
             "--disable-extensions", "--remote-debugging-port=0", f"--user-data-dir={self.profile}",
             "--window-size=1000,1400", "about:blank"],
            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        port = None
        deadline = time.time() + 30
        for line in self.process.stderr:  # "DevTools listening on ws://127.0.0.1:PORT/devtools/browser/..."
            match = re.search(r"ws://127\.0\.0\.1:(\d+)/", line)
            if match:
                port = match.group(1)
                break
            if time.time() > deadline:
                break
        if not port:
            self.close()
            raise RuntimeError("Chromium did not open its DevTools port")
        pages = json.load(urllib.request.urlopen(f"http://127.0.0.1:{port}/json/list", timeout=10))
        target = next(p for p in pages if p.get("type") == "page")
        self.ws = WebSocket(target["webSocketDebuggerUrl"])
        self.next_id = 0
        self.events = []
        for domain in ("Page", "Runtime", "Log"):
            self.call(domain + ".enable")

    def call(self, method, **params):
        self.next_id += 1
        self.ws.send(json.dumps({"id": self.next_id, "method": method, "params": params}))
        while True:
            message = json.loads(self.ws.receive())
            if message.get("id") == self.next_id:
                if "error" in message:
                    raise RuntimeError(f"{method}: {message['error'].get('message')}")
                return message.get("result", {})
            self.events.append(message)

    def wait_for(self, event):
        deadline = time.time() + LOAD_TIMEOUT_S
        while time.time() < deadline:
            for k, message in enumerate(self.events):
                if message.get("method") == event:
                    del self.events[k]
                    return
            self.events.append(json.loads(self.ws.receive()))
        raise RuntimeError(f"no {event} within {LOAD_TIMEOUT_S} s")

    def wait_until_complete(self):
        """The load event seen may be a stale one: wait until this document says it has loaded."""
        deadline = time.time() + LOAD_TIMEOUT_S
        while self.evaluate("document.readyState") != "complete":
            if time.time() > deadline:
                raise RuntimeError(f"the page did not finish loading within {LOAD_TIMEOUT_S} s")
            time.sleep(0.05)

    def evaluate(self, expression):
        result = self.call("Runtime.evaluate", expression=expression, returnByValue=True)
        if "exceptionDetails" in result:
            raise RuntimeError("the page check's script failed: " + json.dumps(result["exceptionDetails"])[:300])
        return result["result"].get("value")

    def console_errors(self):
        """The errors logged since the last call: console.error, uncaught exceptions, failed loads."""
        errors = []
        for message in self.events:
            method, params = message.get("method"), message.get("params", {})
            if method == "Runtime.consoleAPICalled" and params.get("type") in ("error", "assert"):
                errors.append(" ".join(str(a.get("value", a.get("description", ""))) for a in params.get("args", [])))
            elif method == "Runtime.exceptionThrown":
                details = params.get("exceptionDetails", {})
                errors.append(details.get("exception", {}).get("description") or details.get("text", "exception"))
            elif method == "Log.entryAdded" and params.get("entry", {}).get("level") == "error":
                entry = params["entry"]
                errors.append(entry.get("text", "") + (f" ({entry['url']})" if entry.get("url") else ""))
        self.events = [m for m in self.events if m.get("method") not in
                       ("Runtime.consoleAPICalled", "Runtime.exceptionThrown", "Log.entryAdded")]
        return errors

    def close(self):
        if self.process.poll() is None:
            self.process.terminate()
            try:
                self.process.wait(timeout=10)
            except subprocess.TimeoutExpired:
                self.process.kill()
        shutil.rmtree(self.profile, ignore_errors=True)


# What the page itself reports, run inside it after it has loaded.
PAGE_REPORT = r"""(() => {
  const urls = [];
  for (const e of document.querySelectorAll('[href], [src]')) {
    const attr = e.hasAttribute('src') ? 'src' : 'href';
    urls.push({tag: e.tagName.toLowerCase(), attr, raw: e.getAttribute(attr), url: e[attr] || e.getAttribute(attr)});
  }
  const images = [...document.images].map(i => ({src: i.getAttribute('src'), ok: i.complete && i.naturalWidth > 0}));
  const maths = document.querySelectorAll('math');
  let unrendered = 0;
  for (const m of maths) {
    const r = m.getBoundingClientRect();
    if (!(r.width > 0 && r.height > 0)) unrendered++;
  }
  // MathML layout, not text: in the first fraction the numerator sits above the denominator.
  let fraction = null;
  const f = document.querySelector('mfrac');
  if (f && f.children.length == 2) {
    const top = f.children[0].getBoundingClientRect(), bottom = f.children[1].getBoundingClientRect();
    fraction = {stacked: top.bottom <= bottom.top + 1, text: f.textContent.trim().slice(0, 40)};
  }
  const ids = [...document.querySelectorAll('[id]')].map(e => e.id);
  // And the formulas are boxes of MathML's own display type ("block math", "inline math").
  const notMath = [...maths].filter(m => !getComputedStyle(m).display.includes('math')).length;
  return {urls, images, maths: maths.length, unrendered, notMath, fraction, ids};
})()"""


def is_blank(png):
    """True when the PNG (as Chromium writes it) has one colour only, read every 8th row and every 4th pixel."""
    if png[:8] != b"\x89PNG\r\n\x1a\n":
        return True
    return len({pixel for row in decode(png)[2][::8] for pixel in row[::4]}) <= 1


def main():
    args = sys.argv[1:]
    if len(args) not in (1, 4) or (len(args) == 4 and args[1] != "--screenshot"):
        print(__doc__.split("\n\n")[1], file=sys.stderr)
        return 2
    book = os.path.abspath(args[0])
    pages = sorted(f for f in os.listdir(book) if f.endswith(".html")) if os.path.isdir(book) else []
    if not pages:
        print(f"browser_check: no .html pages in {book}", file=sys.stderr)
        return 2
    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    if not chromium:
        print("browser_check: chromium is not installed (./course setup installs it)", file=sys.stderr)
        return 2
    try:
        browser = Browser(chromium)
    except Exception as e:  # noqa: BLE001 - any start failure is reported the same way
        print(f"browser_check: could not start Chromium: {e}", file=sys.stderr)
        return 2

    faults = []
    ids_of = {}
    fragments = []  # (page, link, target file, id): checked once every page's ids are known
    try:
        for page in pages:
            path = os.path.join(book, page)
            browser.call("Page.navigate", url="file://" + urllib.parse.quote(path))
            browser.wait_for("Page.loadEventFired")
            browser.wait_until_complete()
            report = browser.evaluate(PAGE_REPORT)
            ids_of[path] = set(report["ids"])
            for u in report["urls"]:
                url = urllib.parse.urlparse(u["url"])
                if url.scheme != "file":
                    continue  # http(s), mailto: not this book's to check
                target = urllib.parse.unquote(url.path)
                if not os.path.exists(target):
                    faults.append(f"{page}: <{u['tag']} {u['attr']}=\"{u['raw']}\">: {os.path.relpath(target, book)} does not exist")
                elif url.fragment and target.endswith(".html"):
                    fragments.append((page, u["raw"], target, urllib.parse.unquote(url.fragment)))
            for image in report["images"]:
                if not image["ok"]:
                    faults.append(f"{page}: image {image['src']} did not load or decode")
            if report["unrendered"]:
                faults.append(f"{page}: {report['unrendered']} of {report['maths']} formulas have no size (MathML not rendered)")
            if report["notMath"]:
                faults.append(f"{page}: {report['notMath']} of {report['maths']} formulas are not displayed as MathML")
            if report["fraction"] and not report["fraction"]["stacked"]:
                faults.append(f"{page}: the fraction '{report['fraction']['text']}' is not laid out as MathML (numerator not above denominator)")
            for error in browser.console_errors():
                faults.append(f"{page}: console error: {error}")
            print(f"{page}: {len(report['urls'])} links and sources, {len(report['images'])} images, {report['maths']} formulas")
        for page, link, target, fragment in fragments:
            ids = ids_of.get(target)
            if ids is None:  # a page outside the list (not .html in BOOK_DIR): read its ids from the file
                with open(target, encoding="utf-8", errors="replace") as f:
                    ids = set(re.findall(r'\bid="([^"]*)"', f.read()))
            if fragment not in ids:
                faults.append(f"{page}: link {link}: no id '{fragment}' in {os.path.relpath(target, book)}")

        if len(args) == 4:
            shot_page, shot_file = args[2], args[3]
            browser.call("Emulation.setDeviceMetricsOverride", width=1000, height=1400, deviceScaleFactor=1, mobile=False)
            browser.call("Page.navigate", url="file://" + urllib.parse.quote(os.path.join(book, shot_page)))
            browser.wait_for("Page.loadEventFired")
            png = base64.b64decode(browser.call("Page.captureScreenshot", format="png")["data"])
            with open(shot_file, "wb") as f:
                f.write(png)
            if is_blank(png):
                faults.append(f"screenshot of {shot_page} ({shot_file}) is blank: one colour")
            else:
                print(f"screenshot of {shot_page}: {shot_file}")
    except Exception as e:  # noqa: BLE001 - a protocol failure is a failed check, said plainly
        faults.append(f"browser_check: {e}")
    finally:
        browser.close()

    for fault in faults:
        print("FAULT: " + fault)
    print(f"{len(pages)} pages, {len(faults)} faults")
    return 1 if faults else 0


if __name__ == "__main__":
    sys.exit(main())

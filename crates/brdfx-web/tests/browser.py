#!/usr/bin/env python3
"""The explorer's web site in a real browser: Debian's headless Chromium, driven over the
DevTools protocol (on a pipe, `--remote-debugging-pipe`; Python's standard library only).

    python3 crates/brdfx-web/tests/browser.py SITE --brdf FILE --merl FILE [--config NAME]...

For each configuration (CONFIGS: eframe's wgpu renderer on WebGPU, the default glow renderer
on WebGL2 with and without WebGPU beside it, wgpu on WebGL2) it serves SITE on 127.0.0.1 under
a sub-path (relative URLs must hold) and checks that:
  * the page starts (a first frame) with no console error, exception or error log entry;
  * every view renders (a screenshot per view, opened by a workspace link: none blank, all
    different), and a link's workspace is the one the app shows; the lit views render on
    the GPU where the browser has WebGPU and on the CPU where it has not;
  * the incident-θ slider dragged with real mouse events changes the polar plot and the
    workspace;
  * a `.brdf` file and a MERL file given to the page's file input join the BRDF list, the
    `.brdf` file evaluated on WebGPU (or, without it, a notice that it needs WebGPU);
  * (first configuration) the fit panel's "Fit" button fits GGX to the MERL file (expected
    to be `brdfx tabulate ggx --set alpha=0.2`): the fit joins the list, its errors shown,
    α within 2 %;
  * the address bar's link, opened in a new page, reopens the same workspace, lists the
    files it could not carry, and takes them back (with their values) when given;
  * an export becomes a download, "copy shader" fills the clipboard, and an OBJ file dropped
    on the page (a real drag of a file, `Input.dispatchDragEvent`) becomes the lit object.
It prints the time to the first frame and frame times, writes the screenshots and a JSON
report to --out, and exits 1 if a check fails.
"""

import argparse
import base64
import functools
import http.server
import json
import os
import queue
import struct
import subprocess
import sys
import tempfile
import threading
import time
import urllib.parse
import zlib

WIDTH, HEIGHT = 1280, 800
# Where the views draw: right of the list panel, below the tabs (left, top, right, bottom).
VIEW_AREA = (340, 90, WIDTH, HEIGHT - 10)

# WebGPU on SwiftShader: without every one of these the canvas stays blank, with no error.
WEBGPU_FLAGS = [
    "--enable-unsafe-webgpu",
    "--enable-features=Vulkan",
    "--use-vulkan=swiftshader",
    "--use-angle=swiftshader",
    "--enable-unsafe-swiftshader",
]
# WebGL2 on ANGLE/SwiftShader, WebGPU off.
WEBGL_FLAGS = ["--disable-features=WebGPU", "--use-angle=swiftshader", "--enable-unsafe-swiftshader"]

# name: (Chromium's flags, the page's query, what the page must report drawing with, where
# the lit views must render: the GPU renderer on WebGPU, the CPU where the browser has none)
CONFIGS = {
    # eframe's wgpu renderer on the browser's WebGPU.
    "webgpu": (WEBGPU_FLAGS, "?renderer=wgpu", "wgpu BrowserWebGpu", "GPU"),
    # The page's default renderer, glow, on WebGL2.
    "webgl": (WEBGL_FLAGS, "", "glow", "CPU"),
    # eframe's wgpu renderer where the browser has no WebGPU: wgpu's WebGL2 backend.
    "webgl-wgpu": (WEBGL_FLAGS, "?renderer=wgpu", "wgpu Gl", "CPU"),
    # The default renderer, glow, in a browser that has WebGPU too: the lit views and .brdf
    # files use WebGPU while egui draws with WebGL2.
    "webgl-webgpu": (WEBGPU_FLAGS, "", "glow", "GPU"),
}


class Failure(Exception):
    pass


# --- PNG ------------------------------------------------------------------------------------


def decode_png(data):
    """(width, height, channels, rows of bytes) of an 8-bit, non-interlaced PNG."""
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise Failure("not a PNG")
    pos, idat, header = 8, b"", None
    while pos < len(data):
        (length,) = struct.unpack(">I", data[pos : pos + 4])
        kind = data[pos + 4 : pos + 8]
        body = data[pos + 8 : pos + 8 + length]
        pos += 12 + length
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
    width, height, depth, colour, _, _, interlace = header
    channels = {2: 3, 6: 4, 0: 1, 4: 2}[colour]
    if depth != 8 or interlace:
        raise Failure("unsupported PNG")
    raw = zlib.decompress(idat)
    stride = width * channels
    rows, previous = [], bytearray(stride)
    for y in range(height):
        kind = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1 : (y + 1) * (stride + 1)])
        for x in range(stride):
            a = line[x - channels] if x >= channels else 0
            b = previous[x]
            c = previous[x - channels] if x >= channels else 0
            if kind == 1:
                line[x] = (line[x] + a) & 255
            elif kind == 2:
                line[x] = (line[x] + b) & 255
            elif kind == 3:
                line[x] = (line[x] + (a + b) // 2) & 255
            elif kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                predictor = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
                line[x] = (line[x] + predictor) & 255
        rows.append(bytes(line))
        previous = line
    return width, height, channels, rows


def region_stats(png):
    """The number of distinct colours of a picture."""
    _, _, channels, rows = png
    return len({row[x : x + 3] for row in rows for x in range(0, len(row), channels)})


def difference(png_a, png_b):
    """The share of pixels that differ between two pictures of the same size."""
    _, height, channels, rows_a = png_a
    rows_b = png_b[3]
    changed = total = 0
    for y in range(height):
        for x in range(0, len(rows_a[y]), channels):
            total += 1
            if rows_a[y][x : x + 3] != rows_b[y][x : x + 3]:
                changed += 1
    return changed / max(total, 1)


# --- DevTools protocol on a pipe ------------------------------------------------------------


class Browser:
    def __init__(self, flags, profile):
        to_browser_r, self.to_browser = os.pipe()
        self.from_browser, from_browser_w = os.pipe()

        def wire_pipes():
            os.dup2(to_browser_r, 3)
            os.dup2(from_browser_w, 4)

        command = [
            "chromium",
            "--headless",
            "--no-sandbox",
            "--remote-debugging-pipe",
            f"--user-data-dir={profile}",
            "--no-first-run",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            "--disable-quic",
            "--disable-default-apps",
            f"--window-size={WIDTH},{HEIGHT}",
            *flags,
            "about:blank",
        ]
        self.process = subprocess.Popen(
            command,
            preexec_fn=wire_pipes,
            close_fds=False,
            stdout=subprocess.DEVNULL,
            stderr=open(os.path.join(profile, "chromium.log"), "wb"),
        )
        os.close(to_browser_r)
        os.close(from_browser_w)
        self.next_id = 0
        self.replies = {}
        self.events = queue.Queue()
        self.lock = threading.Condition()
        threading.Thread(target=self._read, daemon=True).start()

    def _read(self):
        buffer = b""
        while True:
            chunk = os.read(self.from_browser, 1 << 20)
            if not chunk:
                with self.lock:
                    self.replies[None] = "closed"
                    self.lock.notify_all()
                return
            buffer += chunk
            while b"\0" in buffer:
                message, buffer = buffer.split(b"\0", 1)
                data = json.loads(message)
                if "id" in data:
                    with self.lock:
                        self.replies[data["id"]] = data
                        self.lock.notify_all()
                else:
                    self.events.put(data)

    def call(self, method, session=None, timeout=60, **params):
        with self.lock:
            self.next_id += 1
            ident = self.next_id
        message = {"id": ident, "method": method, "params": params}
        if session:
            message["sessionId"] = session
        os.write(self.to_browser, json.dumps(message).encode() + b"\0")
        deadline = time.monotonic() + timeout
        with self.lock:
            while ident not in self.replies:
                if None in self.replies:
                    raise Failure(f"the browser closed during {method}")
                left = deadline - time.monotonic()
                if left <= 0:
                    raise Failure(f"no answer to {method} in {timeout} s")
                self.lock.wait(left)
            reply = self.replies.pop(ident)
        if "error" in reply:
            raise Failure(f"{method}: {reply['error'].get('message')}")
        return reply.get("result", {})

    def close(self):
        try:
            self.call("Browser.close", timeout=10)
        except Failure:
            pass
        try:
            self.process.wait(10)
        except subprocess.TimeoutExpired:
            self.process.kill()


class Page:
    """One tab, its console collected."""

    def __init__(self, browser):
        self.browser = browser
        self.target = browser.call("Target.createTarget", url="about:blank")["targetId"]
        self.session = browser.call(
            "Target.attachToTarget", targetId=self.target, flatten=True
        )["sessionId"]
        self.problems = []
        for domain in ("Page", "Runtime", "Log"):
            self.call(f"{domain}.enable")
        self.call(
            "Emulation.setDeviceMetricsOverride",
            width=WIDTH,
            height=HEIGHT,
            deviceScaleFactor=1,
            mobile=False,
        )

    def call(self, method, timeout=60, **params):
        return self.browser.call(method, session=self.session, timeout=timeout, **params)

    def close(self):
        self.browser.call("Target.closeTarget", targetId=self.target)

    def bring_to_front(self):
        # A tab in the background draws no frames (no requestAnimationFrame).
        self.browser.call("Target.activateTarget", targetId=self.target)

    def collect(self):
        """Moves the console's errors and exceptions so far into `problems`."""
        while True:
            try:
                event = self.browser.events.get_nowait()
            except queue.Empty:
                return
            if event.get("sessionId") != self.session:
                continue
            method, params = event.get("method"), event.get("params", {})
            if method == "Runtime.consoleAPICalled" and params.get("type") in ("error", "assert"):
                text = " ".join(str(a.get("value", a.get("description", ""))) for a in params["args"])
                self.problems.append(f"console.{params['type']}: {text}")
            elif method == "Runtime.exceptionThrown":
                details = params["exceptionDetails"]
                text = details.get("exception", {}).get("description") or details.get("text")
                self.problems.append(f"exception: {text}")
            elif method == "Log.entryAdded" and params["entry"]["level"] == "error":
                self.problems.append(f"log: {params['entry']['text']}")

    def evaluate(self, expression, timeout=60):
        result = self.call(
            "Runtime.evaluate",
            expression=expression,
            returnByValue=True,
            awaitPromise=True,
            timeout=timeout * 1000,
        )
        if "exceptionDetails" in result:
            raise Failure(f"{expression}: {result['exceptionDetails'].get('text')}")
        return result["result"].get("value")

    def published(self, key):
        return self.evaluate(f"(window.brdfx || {{}})[{json.dumps(key)}] ?? null")

    def wait_for(self, what, predicate, timeout=60):
        deadline = time.monotonic() + timeout
        while True:
            value = predicate()
            if value:
                return value
            self.collect()
            error = self.published("error")
            if error:
                raise Failure(f"the page reports: {error}")
            if time.monotonic() > deadline:
                raise Failure(f"timed out after {timeout} s waiting for {what}")
            time.sleep(0.05)

    def frames(self):
        return int(self.published("frames") or 0)

    def settle(self, frames=3, timeout=60):
        """Waits until the app has drawn `frames` more frames (it draws on input and while
        work is pending), waking it with mouse moves, then lets it go quiet."""
        start = self.frames()

        def drawn():
            self.wake()
            return self.frames() >= start + frames or None

        self.wait_for(f"{frames} frames", drawn, timeout)
        time.sleep(0.3)

    def wake(self):
        # A mouse move in an empty corner (alternating between two points) makes egui draw.
        self.corner = not getattr(self, "corner", False)
        self.mouse("mouseMoved", WIDTH - 3 - self.corner, HEIGHT - 3)

    def navigate(self, url):
        self.call("Page.navigate", url=url)

    def screenshot(self, clip=None, scale=1):
        """A PNG of the page, or of `clip` (left, top, right, bottom) scaled by `scale` (a
        small picture is what the checks decode: Python decodes PNG slowly)."""
        params = {"format": "png"}
        if clip:
            left, top, right, bottom = clip
            params["clip"] = {
                "x": left,
                "y": top,
                "width": right - left,
                "height": bottom - top,
                "scale": scale,
            }
        data = self.call("Page.captureScreenshot", **params)["data"]
        return base64.b64decode(data)

    def view_picture(self):
        """The view's area (right of the list panel, below the tabs) at a quarter of its
        size, decoded."""
        return decode_png(self.screenshot(VIEW_AREA, 0.25))

    def mouse(self, kind, x, y, button="none"):
        self.call(
            "Input.dispatchMouseEvent",
            type=kind,
            x=x,
            y=y,
            button=button,
            buttons=1 if button == "left" and kind != "mouseReleased" else 0,
            clickCount=1 if kind in ("mousePressed", "mouseReleased") else 0,
        )

    def click(self, rect):
        """A left click in the middle of `rect`, as the app publishes it ("left,top,width,height")."""
        left, top, width, height = (float(v) for v in rect.split(","))
        x, y = left + width / 2, top + height / 2
        self.mouse("mouseMoved", x, y)
        self.mouse("mousePressed", x, y, "left")
        self.mouse("mouseReleased", x, y, "left")

    def set_files(self, selector, paths):
        root = self.call("DOM.getDocument")["root"]["nodeId"]
        node = self.call("DOM.querySelector", nodeId=root, selector=selector)["nodeId"]
        if not node:
            raise Failure(f"no {selector} in the page")
        self.call("DOM.setFileInputFiles", nodeId=node, files=paths)


# --- the checks ------------------------------------------------------------------------------


def serve(site):
    """Serves `site` at http://127.0.0.1:PORT/sub/path/brdfx/ (a sub-path, as a project page
    would be); returns the URL and the server."""
    root = tempfile.mkdtemp(prefix="brdfx-serve-")
    os.makedirs(os.path.join(root, "sub", "path"))
    os.symlink(os.path.abspath(site), os.path.join(root, "sub", "path", "brdfx"))

    class Quiet(http.server.SimpleHTTPRequestHandler):
        def log_message(self, *args):
            pass

    server = http.server.ThreadingHTTPServer(
        ("127.0.0.1", 0), functools.partial(Quiet, directory=root)
    )
    threading.Thread(target=server.serve_forever, daemon=True).start()
    return f"http://127.0.0.1:{server.server_address[1]}/sub/path/brdfx/", server


def workspace_link(base, view, extra=""):
    """A link whose workspace (written here, independently of the app's encoder) shows `view`
    with the two default models."""
    text = (
        f'[view]\nactive = "{view}"\n\n[[brdf]]\nsource = "f416"\n\n[[brdf]]\nsource = "blinn"\n'
        + extra
    )
    return base + "#workspace=" + urllib.parse.quote(text, safe="")


def run_backend(backend, site, args, report):
    flags, query, expected_renderer, lit_device = CONFIGS[backend]
    out = os.path.join(args.out, backend)
    os.makedirs(out, exist_ok=True)
    profile = tempfile.mkdtemp(prefix=f"brdfx-chromium-{backend}-")
    downloads = os.path.join(profile, "downloads")
    os.makedirs(downloads)
    base, server = serve(site)
    base += query
    browser = Browser(flags, profile)
    results = report.setdefault(backend, {})
    failures = []

    def check(name, condition, detail=""):
        results.setdefault("checks", {})[name] = bool(condition)
        status = "ok  " if condition else "FAIL"
        print(f"[{backend}] {status} {name}{': ' + detail if detail else ''}", flush=True)
        if not condition:
            failures.append(f"{name}: {detail}")

    try:
        browser.call(
            "Browser.setDownloadBehavior", behavior="allow", downloadPath=downloads
        )
        page = Page(browser)
        started = time.monotonic()
        page.navigate(base)
        page.wait_for("the first frame", lambda: page.frames() >= 1 or None, timeout=120)
        first_frame = time.monotonic() - started
        results["first_frame_s"] = round(first_frame, 2)
        page.settle()
        page.collect()
        check("starts without a console error", not page.problems, "; ".join(page.problems))
        check("first frame", True, f"{first_frame:.2f} s after navigation")
        renderer = page.published("renderer") or ""
        results["renderer"] = renderer
        check("draws with " + expected_renderer, renderer.startswith(expected_renderer), renderer)
        views = (page.published("views") or "").split(",")
        check("the app lists its views", len(views) >= 8, ",".join(views))

        # Every view, opened by a link.
        shots = {}
        for view in views:
            page.evaluate("window.brdfx && (window.brdfx.lit_device = null)")
            page.navigate(workspace_link(base, view))
            page.wait_for(f"view {view}", lambda: page.published("active_view") == view or None)
            if view.startswith("lit-"):
                # A GPU frame arrives frames after the one that asked for it.
                device = page.wait_for(
                    f"the first image of {view}",
                    lambda: (page.wake(), page.published("lit_device"))[1],
                    timeout=120,
                )
                check(f"{view} renders on the {lit_device}", device == lit_device, device)
            page.settle(frames=4)
            with open(os.path.join(out, f"{view}.png"), "wb") as f:
                f.write(page.screenshot())
            shots[view] = page.view_picture()
            colours = region_stats(shots[view])
            check(f"view {view} is drawn", colours > 12, f"{colours} colours")
        names = list(shots)
        same = [
            (a, b)
            for i, a in enumerate(names)
            for b in names[i + 1 :]
            if difference(shots[a], shots[b]) < 0.002
        ]
        check("every view differs from every other", not same, str(same))
        page.collect()
        check("no console error while showing the views", not page.problems, "; ".join(page.problems))

        # The slider, dragged with the mouse, changes the polar plot.
        page.navigate(workspace_link(base, "polar"))
        page.wait_for("the polar view", lambda: page.published("active_view") == "polar" or None)
        page.settle(frames=4)
        rect = page.wait_for("the incident θ slider", lambda: page.published("rect.incident θ"))
        left, top, width, height = (float(v) for v in rect.split(","))
        before_png = page.view_picture()
        before = page.published("workspace") or ""
        y = top + height / 2
        # From the rail's middle (45°, the handle) to near its left end.
        page.mouse("mouseMoved", left + 0.5 * width, y)
        page.mouse("mousePressed", left + 0.5 * width, y, "left")
        for k in range(1, 11):
            page.mouse("mouseMoved", left + (0.5 - 0.04 * k) * width, y, "left")
        page.mouse("mouseReleased", left + 0.1 * width, y, "left")
        page.settle(frames=2)
        time.sleep(0.6)  # the link is brought up to date every 0.5 s
        page.wake()
        page.settle(frames=2)
        after = page.published("workspace") or ""
        after_png = page.view_picture()
        changed = difference(before_png, after_png)
        theta = [line for line in after.splitlines() if line.startswith("theta_i_deg")]
        check(
            "dragging incident θ changes the plot",
            changed > 0.002 and before != after,
            f"{changed:.1%} of the plot changed; {theta}",
        )

        # Files through the page's file input.
        page.set_files("#brdfx-open", [os.path.abspath(args.brdf), os.path.abspath(args.merl)])
        brdf_name, merl_name = os.path.basename(args.brdf), os.path.basename(args.merl)
        entries = page.wait_for(
            "the files in the list",
            lambda: (lambda e: e if brdf_name in e and merl_name in e else None)(
                (page.published("entries") or "").split("\n")
            ),
            timeout=120,
        )
        check("a .brdf and a MERL file join the list", True, ", ".join(entries))
        page.settle(frames=6)
        errors = page.published("errors") or ""
        results["errors_after_files"] = errors
        if lit_device == "GPU":
            check("the .brdf file is evaluated on WebGPU", "needs the GPU" not in errors, errors)
        else:
            check(
                "the .brdf file says it needs WebGPU",
                "needs the GPU" in errors and "WebGPU" in errors,
                errors,
            )

        # The address bar's link reopens the same workspace in a new page.
        time.sleep(0.6)
        page.wake()
        page.settle(frames=2)
        address = page.evaluate("location.href")
        workspace = page.published("workspace") or ""
        other = Page(browser)
        other.navigate(address)
        other.wait_for("the reopened page", lambda: other.frames() >= 2 or None, timeout=120)
        other.settle(frames=2)
        reopened = other.published("workspace") or ""
        # The files themselves stay with the first page: the link names them and the new
        # page lists them as missing, and the rest is the same.
        reopened_entries = (other.published("entries") or "").split("\n")
        missing = other.published("errors") or ""
        check(
            "the link reopens the workspace",
            "theta_i_deg" in reopened
            and [l for l in reopened.splitlines() if l.startswith("theta_i_deg")]
            == [l for l in workspace.splitlines() if l.startswith("theta_i_deg")]
            and reopened_entries[:2] == entries[:2]
            and brdf_name in missing
            and merl_name in missing,
            f"entries {reopened_entries}; missing reported: {bool(missing)}",
        )
        # Given to the new page, the missing files join with the workspace's values.
        other.set_files("#brdfx-open", [os.path.abspath(args.brdf), os.path.abspath(args.merl)])
        restored = other.wait_for(
            "the missing files restored",
            lambda: (lambda e: e if len(e) == len(entries) else None)(
                (other.published("entries") or "").split("\n")
            ),
            timeout=120,
        )
        check("the missing files join when given", restored == entries, ", ".join(restored))
        other.collect()
        check("the reopened page has no console error", not other.problems, "; ".join(other.problems))
        other.close()
        page.bring_to_front()

        # An export becomes a download.
        listed_before = set(os.listdir(downloads))
        page.evaluate("window.brdfx.last_download = null")
        button = page.published("rect.save workspace")
        if button:
            page.click(button)
            page.wait_for("a download", lambda: page.published("last_download"))
            # Chromium writes NAME.crdownload first and renames it when the download is done.
            def finished():
                return {n for n in os.listdir(downloads) if not n.endswith(".crdownload")}

            deadline = time.monotonic() + 20
            while time.monotonic() < deadline and finished() == listed_before:
                time.sleep(0.1)
            got = sorted(finished() - listed_before)
            check("save workspace downloads workspace.toml", got == ["workspace.toml"], str(got))
        else:
            check("save workspace downloads workspace.toml", False, "no button rect published")

        # "copy shader" writes the shader to the clipboard.
        origin = urllib.parse.urlsplit(base)
        browser.call(
            "Browser.grantPermissions",
            permissions=["clipboardReadWrite", "clipboardSanitizedWrite"],
            origin=f"{origin.scheme}://{origin.netloc}",
        )
        page.call("Emulation.setFocusEmulationEnabled", enabled=True)
        page.evaluate("navigator.clipboard.writeText('')")
        button = page.wait_for("the copy button", lambda: page.published("rect.copy shader f416"))
        page.click(button)
        copied = page.wait_for(
            "the clipboard",
            lambda: (page.wake(), page.evaluate("navigator.clipboard.readText()"))[1],
            timeout=20,
        )
        check(
            "copy shader puts f416's shader on the clipboard",
            "f416" in copied and "float" in copied,
            f"{len(copied)} characters: {copied.splitlines()[0] if copied else ''}",
        )

        # A file dropped on the page: an OBJ becomes the lit object.
        obj = os.path.abspath(args.obj)
        drop_data = {"items": [], "files": [obj], "dragOperationsMask": 1}
        for kind in ("dragEnter", "dragOver", "drop"):
            page.call("Input.dispatchDragEvent", type=kind, x=WIDTH / 2, y=HEIGHT / 2, data=drop_data)
        obj_name = os.path.basename(obj)
        workspace = page.wait_for(
            "the dropped OBJ in the workspace",
            lambda: (page.wake(), (lambda w: w if obj_name in w else None)(page.published("workspace") or ""))[1],
            timeout=30,
        )
        mesh = [line for line in workspace.splitlines() if obj_name in line]
        check("a dropped OBJ file becomes the lit object", bool(mesh), str(mesh))

        # A fit of the MERL file in the page, through the fit panel's button (in the first
        # configuration only: the fit is the same single-threaded CPU work in each; after the
        # link checks, whose lists it would lengthen).
        if backend == args.backends[0]:
            button = page.wait_for("the Fit button", lambda: page.published("rect.fit"))
            page.click(button)
            started = time.monotonic()
            result = page.wait_for(
                "the fit's result",
                lambda: (page.wake(), page.published("fit_result"))[1],
                timeout=300,
            )
            results["fit_s"] = round(time.monotonic() - started, 1)
            fitted = dict(
                a.split("=", 1) for a in result.split() if "=" in a and not a.startswith("--")
            )
            alpha = float(fitted.get("alpha", "nan"))
            listed = (page.published("entries") or "").split("\n")
            check(
                "a GGX fit of the MERL file joins the list with its errors",
                any(f"fit of {merl_name}" in e for e in listed)
                and "ngan" in result
                and abs(alpha / 0.2 - 1) < 0.02,
                f"alpha {alpha} (tabulated 0.2) in {results['fit_s']} s; {result.splitlines()[-1]}",
            )

        # Frame times, the app repainting continuously.
        timings = {}
        for view in ("polar", "lit-sphere", "lit-object"):
            page.navigate(workspace_link(base, view))
            page.wait_for(f"view {view}", lambda: page.published("active_view") == view or None)
            page.settle(frames=3)
            page.evaluate("window.brdfx.bench = true")
            page.wake()
            page.wait_for(
                "frame times",
                lambda: len((page.published("frame_ms") or "").split(",")) >= 20 or None,
                timeout=180,
            )
            times = sorted(float(t) for t in page.published("frame_ms").split(","))
            ui_ms = page.published("ui_ms")
            page.evaluate("window.brdfx.bench = false")
            timings[view] = times[len(times) // 2]
            timings[view + " (app's code, last frame)"] = float(ui_ms or "nan")
            print(
                f"[{backend}] median frame {view}: {timings[view]:.1f} ms "
                f"(the app's own code: {ui_ms} ms)",
                flush=True,
            )
        results["median_frame_ms"] = timings
        page.collect()
        check("no console error at the end", not page.problems, "; ".join(page.problems))
    except Failure as e:
        failures.append(str(e))
        print(f"[{backend}] FAIL {e}", flush=True)
    finally:
        browser.close()
        server.shutdown()
    results["failures"] = failures
    return not failures


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("site", help="the folder build.sh made")
    parser.add_argument("--brdf", required=True, help="a .brdf file to load through the page")
    parser.add_argument("--merl", required=True, help="a MERL .binary file to load")
    parser.add_argument(
        "--obj",
        default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "../../../examples/torus.obj"),
        help="an OBJ file to drop on the page (default: the repository's examples/torus.obj)",
    )
    parser.add_argument(
        "--config",
        action="append",
        choices=list(CONFIGS),
        help="renderer and backend (repeatable; default: webgpu, webgl-webgpu and webgl)",
    )
    parser.add_argument("--out", default="target/web/browser-test")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    args.backends = args.config or ["webgpu", "webgl-webgpu", "webgl"]
    report = {}
    ok = all([run_backend(b, args.site, args, report) for b in args.backends])
    with open(os.path.join(args.out, "report.json"), "w") as f:
        json.dump(report, f, indent=2)
    print(json.dumps({b: {k: v for k, v in r.items() if k != "checks"} for b, r in report.items()}))
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()

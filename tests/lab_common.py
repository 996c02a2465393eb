"""Helpers of the lab tests (tests/lab/): a ``gnurbs lab`` subprocess, headless Chromium."""

from __future__ import annotations

import contextlib
import json
import os
import signal
import subprocess
import sys
import urllib.error
import urllib.request
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pytest

CHROMIUM = Path("/usr/bin/chromium")
_MAIN = "import sys; from gnurbs.cli import main; sys.exit(main(sys.argv[1:]))"
SRC = Path(__file__).resolve().parents[1] / "src"
JAX_CACHE = Path(__file__).resolve().parents[1] / ".pytest_cache" / "jax"


@dataclass
class LabProcess:
    """A running ``gnurbs lab`` and its URL parts."""

    proc: subprocess.Popen[str]
    url: str
    base: str
    token: str
    stderr_path: Path
    rest: str = ""

    def api(self, method: str, path: str, body: bytes | None = None) -> tuple[int, bytes]:
        """One request with the token header; returns (status, body)."""
        req = urllib.request.Request(
            self.base + path, data=body, method=method, headers={"X-Gnurbs-Token": self.token}
        )
        try:
            with urllib.request.urlopen(req, timeout=30) as r:
                return r.status, r.read()
        except urllib.error.HTTPError as e:
            return e.code, e.read()

    def document(self) -> dict:
        status, body = self.api("GET", "/api/document")
        assert status == 200, body
        return json.loads(body)

    def stderr(self) -> str:
        return self.stderr_path.read_text()

    def stop(self, sig: int = signal.SIGTERM) -> int:
        if self.proc.poll() is None:
            self.proc.send_signal(sig)
        rc = self.proc.wait(timeout=30)
        if self.proc.stdout and not self.proc.stdout.closed:
            self.rest = self.proc.stdout.read()
            self.proc.stdout.close()
        return rc


def start_lab(tmp: Path, *args: str) -> LabProcess:
    """Start ``gnurbs lab ARGS`` and wait for its one stdout line."""
    env = dict(os.environ, PYTHONPATH=str(SRC) + os.pathsep + os.environ.get("PYTHONPATH", ""))
    # the test run's compilation cache (tests/conftest.py), not the user's ~/.cache: the lab
    # processes of one run load what the workers and earlier labs compiled
    env.setdefault("GNURBS_CACHE_DIR", str(JAX_CACHE))
    err = tmp / f"lab-stderr-{len(list(tmp.glob('lab-stderr-*')))}.txt"
    with err.open("w") as err_file:
        proc = subprocess.Popen(
            [sys.executable, "-c", _MAIN, "lab", *args, "--port", "0"],
            stdout=subprocess.PIPE,
            stderr=err_file,
            text=True,
            env=env,
        )
    assert proc.stdout is not None
    line = proc.stdout.readline()
    if not line.startswith("gnurbs lab: http://127.0.0.1:"):
        proc.kill()
        proc.wait()
        proc.stdout.close()
        raise AssertionError(f"unexpected first line {line!r}; stderr: {err.read_text()}")
    url = line.removeprefix("gnurbs lab: ").strip()
    base, token = url.split("/?token=")
    return LabProcess(proc, url, base, token, err)


@contextlib.contextmanager
def chromium(*, webgl: bool = True) -> Iterator[Any]:
    """Headless Debian Chromium (never a downloaded browser), through Playwright.

    ``webgl``: software WebGL (SwiftShader) for the 3-D view; without it the page's 2-D views
    render as usual and the 3-D view is unavailable.
    """
    if not CHROMIUM.exists():
        pytest.fail("/usr/bin/chromium is missing: apt-get install -y chromium")
    from playwright.sync_api import sync_playwright

    with sync_playwright() as pw:
        b = pw.chromium.launch(
            executable_path=str(CHROMIUM),
            headless=True,
            args=["--no-sandbox"]
            + (["--enable-unsafe-swiftshader", "--use-angle=swiftshader"] if webgl else []),
        )
        yield b
        b.close()


@contextlib.contextmanager
def lab_page(tmp: Path, file: str, *, height: int = 1000) -> Iterator[dict[str, Any]]:
    """``gnurbs lab tmp/FILE`` and a Chromium page on it (WebGL, 1300 x ``height``), ready:
    ``{"lab": LabProcess, "page": Page, "errors": [console errors and page errors]}``."""
    lab = start_lab(tmp, str(tmp / file))
    try:
        with chromium() as browser:
            page = browser.new_page(viewport={"width": 1300, "height": height})
            errors: list[str] = []
            page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
            page.on("pageerror", lambda e: errors.append(str(e)))
            page.goto(lab.url)
            page.evaluate("window.gnurbsLab.ready")
            yield {"lab": lab, "page": page, "errors": errors}
    finally:
        lab.stop()


def until(page: Any, expr: str, timeout: float = 600.0) -> None:
    """Poll the JavaScript expression ``expr`` in the page until it is true (the page's CSP
    forbids wait_for_function's string predicates, which are evaluated with eval)."""
    import time

    t0 = time.monotonic()
    while not page.evaluate(f"() => Boolean({expr})"):
        assert time.monotonic() - t0 < timeout, f"{expr} not true in {timeout} s"
        page.wait_for_timeout(50)


def geometry(lab: LabProcess) -> Any:
    """The document (``GET /api/document``) read by gnurbs."""
    import gnurbs.io

    return gnurbs.io.loads(json.dumps(lab.document()))


def version(lab: LabProcess) -> int:
    """The document's version (``GET /api/scene``)."""
    status, body = lab.api("GET", "/api/scene")
    assert status == 200, body
    return json.loads(body)["version"]


def shown(page: Any, lab: LabProcess) -> None:
    """Wait until the page shows the server's current document version."""
    until(page, f"window.gnurbsLab.version() >= {version(lab)}")

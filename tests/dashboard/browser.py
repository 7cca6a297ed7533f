"""Harness of the browser tests: a real `truck-atc serve` (uvicorn, API keys on) and headless Chromium from
the distribution's packages (`chromium`, `chromium-driver`) driven by Selenium.

Without the browser the tests skip, unless TRUCK_ATC_REQUIRE_BROWSER=1 (which .ci/run sets after installing
the packages): then a missing browser is a failure, not a silent skip.
"""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import httpx
import pytest

from service.benchmark import free_port

REPO = Path(__file__).resolve().parents[2]
CHROMIUM = shutil.which("chromium") or "/usr/bin/chromium"
CHROMEDRIVER = shutil.which("chromedriver") or "/usr/bin/chromedriver"
API_KEY = "dashboard-test-key-0123456789"
OTHER_KEY = "other-tenant-key-0123456789"
# the flags the workplace's probe uses: no sandbox as root, and no background connections (the machines
# have no internet, and Chromium's refused connections slow it down)
CHROMIUM_FLAGS = (
    "--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage", "--disable-quic",
    "--no-first-run", "--disable-background-networking", "--disable-component-update", "--disable-sync",
    "--window-size=1280,1000",
)


def browser_missing() -> str | None:
    """Why the browser tests cannot run here (None: they can)."""
    try:
        import selenium  # noqa: F401
    except ImportError:
        return "selenium is not installed (pip install -e '.[dev]')"
    for path in (CHROMIUM, CHROMEDRIVER):
        if not os.access(path, os.X_OK):
            return f"{path} is missing (apt-get install chromium chromium-driver)"
    return None


def require_browser() -> None:
    reason = browser_missing()
    if reason is None:
        return
    if os.environ.get("TRUCK_ATC_REQUIRE_BROWSER") == "1":
        pytest.fail(f"TRUCK_ATC_REQUIRE_BROWSER=1 but {reason}")
    pytest.skip(reason)


class DashboardServer:
    """`python -m service.cli serve` with two tenants' keys, the truck kind and the fast test kind."""

    def __init__(self, data_dir: Path) -> None:
        self.port = free_port()
        self.url = f"http://127.0.0.1:{self.port}"
        env = {
            **os.environ,
            "PYTHONPATH": str(REPO),
            "TRUCK_ATC_API_KEYS": f"alice:{API_KEY},bob:{OTHER_KEY}",
            "TRUCK_ATC_JOB_KINDS": json.dumps(["service.kinds.truck:KIND", "tests.service.jobkinds:KIND"]),
            "TRUCK_ATC_DEFAULT_KIND": "truck",
            "TRUCK_ATC_POLL_INTERVAL_S": "0.1",
            "TRUCK_ATC_PROGRESS_INTERVAL_S": "0.1",
            "TRUCK_ATC_SSE_POLL_S": "0.1",
        }
        self.log_path = data_dir / "server.log"
        self._log = self.log_path.open("ab")
        self.process = subprocess.Popen(
            [sys.executable, "-m", "service.cli", "serve", "--port", str(self.port), "--data-dir",
             str(data_dir), "--workers", "2", "--log-level", "warning"],
            env=env, cwd=data_dir, stdout=self._log, stderr=self._log, start_new_session=True,
        )
        self.api = httpx.Client(base_url=self.url, headers={"Authorization": f"Bearer {API_KEY}"}, timeout=30)

    def wait_ready(self, timeout: float = 90) -> None:
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if self.process.poll() is not None:
                raise AssertionError(f"server exited during start-up:\n{self.log_path.read_text()[-3000:]}")
            try:
                if httpx.get(f"{self.url}/readyz", timeout=1).status_code == 200:
                    return
            except httpx.TransportError:
                pass
            time.sleep(0.1)
        raise AssertionError("server not ready")

    def wait_job(self, job_id: str, timeout: float = 300) -> dict:
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            job = self.api.get(f"/v1/jobs/{job_id}").json()
            if job["state"] in {"succeeded", "failed", "cancelled"}:
                return job
            time.sleep(0.2)
        raise AssertionError(f"job {job_id} did not finish in {timeout} s")

    def stop(self) -> None:
        self.api.close()
        if self.process.poll() is None:
            os.killpg(self.process.pid, signal.SIGINT)
            try:
                self.process.wait(timeout=20)
            except subprocess.TimeoutExpired:
                os.killpg(self.process.pid, signal.SIGKILL)
                self.process.wait()
        self._log.close()


def make_driver(javascript: bool = True):
    """Headless Chromium through the distribution's chromedriver (no Selenium Manager download)."""
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    options = webdriver.ChromeOptions()
    options.binary_location = CHROMIUM
    for flag in CHROMIUM_FLAGS:
        options.add_argument(flag)
    if not javascript:
        options.add_experimental_option("prefs", {"profile.managed_default_content_settings.javascript": 2})
    driver = webdriver.Chrome(service=Service(CHROMEDRIVER), options=options)
    driver.set_page_load_timeout(60)
    return driver


class Screenshots:
    """Saves a PNG of each page the tests visit, under a temporary folder (TRUCK_ATC_SCREENSHOT_DIR to
    choose it); the files are test artifacts, never committed."""

    def __init__(self, directory: Path) -> None:
        self.directory = directory
        directory.mkdir(parents=True, exist_ok=True)

    def save(self, driver, name: str) -> Path:
        path = self.directory / f"{name}.png"
        height = driver.execute_script("return document.documentElement.scrollHeight")
        driver.set_window_size(1280, max(800, min(int(height) + 40, 6000)))
        driver.save_screenshot(str(path))
        driver.set_window_size(1280, 1000)
        assert path.stat().st_size > 0
        return path

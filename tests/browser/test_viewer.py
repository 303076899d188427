# SPDX-License-Identifier: MIT
"""The HTML viewer and report in a real browser (headless Chromium through Selenium).

Pages are generated with the built `dgap` (DGAP_EXE) from one short episode of two planners; the
tests drive the page as a user would (click the timeline, press play, click a report row) and
compare what the page shows with the episode's own per-step trajectory CSV. Screenshots go to
DGAP_ARTIFACT_DIR (default: build/test-artifacts). Skipped, with the reason, only where Chromium
or its driver is not installed.
"""
import csv
import json
import math
import os
import shutil
import subprocess
import tempfile
from pathlib import Path

import pytest

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
DRIVER = shutil.which("chromedriver")
if CHROMIUM is None or DRIVER is None:
    pytest.skip("Chromium and chromium-driver are not installed (tools/install-deps.sh installs "
                "them with python3-selenium)", allow_module_level=True)

from selenium import webdriver  # noqa: E402  (only where Chromium is: installed together)
from selenium.webdriver.chrome.service import Service  # noqa: E402
from selenium.webdriver.common.by import By  # noqa: E402
from selenium.webdriver.support.ui import WebDriverWait  # noqa: E402

SOURCE = Path(__file__).resolve().parents[2]
SCENARIO = SOURCE / "scenarios" / "empty" / "empty_00.yaml"
ROBOT_COLOUR = (0x1E, 0x6E, 0xE6)
WAIT = 60  # [s] upper bound for page events; the tests never sleep for a fixed time


def dgap_exe():
    exe = os.environ.get("DGAP_EXE", str(SOURCE / "build" / "tools" / "dgap"))
    if not Path(exe).is_file():
        pytest.fail(f"no dgap binary at {exe} (set DGAP_EXE)")
    return exe


def artifact_dir():
    d = Path(os.environ.get("DGAP_ARTIFACT_DIR", SOURCE / "build" / "test-artifacts"))
    d.mkdir(parents=True, exist_ok=True)
    return d


def run_dgap(*args):
    done = subprocess.run([dgap_exe(), *map(str, args)], capture_output=True, text=True,
                          check=False)
    assert done.returncode == 0, done.stderr
    return done.stdout


@pytest.fixture(scope="module")
def pages():
    """One episode of dgap (with its trajectory CSV) and one of dwa, their pages and a report."""
    root = Path(tempfile.mkdtemp(prefix="dgap_browser_"))
    results = root / "results"
    records = []
    for planner in ("dgap", "dwa"):
        key = f"{planner}/empty/empty_00"
        data = results / "viewer" / f"{key}.viewer"
        args = [SCENARIO, "--planner", planner, "--viewer-data", data]
        if planner == "dgap":
            args += ["--html", root / "dgap.html", "--trajectory", root / "dgap.csv"]
        record = json.loads(run_dgap("run", *args))
        record["episode_key"] = key
        record["world"] = "empty"
        records.append(record)
    (results / "results.jsonl").write_text("".join(json.dumps(r) + "\n" for r in records))
    run_dgap("view", results / "viewer/dgap/empty/empty_00.viewer",
             results / "viewer/dwa/empty/empty_00.viewer", "--out", root / "side.html")
    run_dgap("report", results)
    with open(root / "dgap.csv", newline="") as f:
        rows = [{k: float(v) if k in ("t", "x", "y", "yaw") else v for k, v in r.items()}
                for r in csv.DictReader(f)]
    yield {"root": root, "records": records, "trajectory": rows,
           "viewer": root / "dgap.html", "side": root / "side.html",
           "report": results / "report" / "index.html"}
    shutil.rmtree(root, ignore_errors=True)


@pytest.fixture(scope="module")
def browser():
    profile = tempfile.mkdtemp(prefix="dgap_chromium_")
    options = webdriver.ChromeOptions()
    options.binary_location = CHROMIUM
    for flag in ("--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
                 "--no-first-run", "--disable-background-networking",
                 "--disable-component-update", "--disable-sync", "--disable-dev-shm-usage",
                 f"--user-data-dir={profile}", "--window-size=1400,1000"):
        options.add_argument(flag)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    driver = webdriver.Chrome(service=Service(DRIVER), options=options)
    yield driver
    driver.quit()
    shutil.rmtree(profile, ignore_errors=True)


def open_viewer(browser, path):
    browser.get(path.as_uri())
    WebDriverWait(browser, WAIT).until(
        lambda d: d.execute_script("return !!(window.dgapViewer && window.dgapViewer.ready)")
        or d.find_elements(By.CSS_SELECTOR, ".error"))
    errors = browser.find_elements(By.CSS_SELECTOR, ".error")
    assert not errors, errors[0].text
    return lambda: browser.execute_script("return window.dgapViewer.state()")


def severe_console_messages(browser):
    return [e["message"] for e in browser.get_log("browser") if e["level"] == "SEVERE"]


def pixel_at(browser, canvas_id, page_x, page_y):
    """The RGB of the scene canvas under a page position (CSS pixels)."""
    return tuple(browser.execute_script("""
        const c = document.getElementById(arguments[0]);
        const r = c.getBoundingClientRect();
        const k = c.width / r.width;
        const d = c.getContext('2d').getImageData(
            Math.floor((arguments[1] - r.left) * k), Math.floor((arguments[2] - r.top) * k), 1, 1);
        return [d.data[0], d.data[1], d.data[2]];""", canvas_id, page_x, page_y))


def test_viewer_loads_without_console_errors(browser, pages):
    browser.get_log("browser")  # drop messages of earlier pages
    state = open_viewer(browser, pages["viewer"])()
    assert severe_console_messages(browser) == []
    (pane,) = state["panes"]
    assert pane["planner"] == "dgap"
    assert pane["outcome"] == pages["records"][0]["outcome"]
    # Frames at 10 Hz over the whole episode, the first at t = 0.
    assert pane["frames"] == pytest.approx(10 * pages["records"][0]["duration"] + 1, abs=1)
    assert state["duration"] == pytest.approx(pages["records"][0]["duration"], abs=0.1)


def test_scrubbing_puts_the_robot_where_the_trajectory_says(browser, pages):
    state = open_viewer(browser, pages["viewer"])
    marks = browser.find_element(By.ID, "marks")
    # Click the timeline at 40 % of its width (relative to the element's centre).
    webdriver.ActionChains(browser).move_to_element_with_offset(
        marks, int(-0.1 * marks.size["width"]), 0).click().perform()
    s = state()
    assert s["time"] == pytest.approx(0.4 * s["duration"], abs=0.02 * s["duration"])
    pane = s["panes"][0]
    assert pane["frame_time"] <= s["time"] < pane["frame_time"] + 0.1 + 1e-9
    row = min(pages["trajectory"], key=lambda r: abs(r["t"] - pane["frame_time"]))
    assert row["t"] == pytest.approx(pane["frame_time"], abs=1e-6)
    # Positions are stored in whole centimetres.
    assert pane["robot"]["x"] == pytest.approx(row["x"], abs=0.0051)
    assert pane["robot"]["y"] == pytest.approx(row["y"], abs=0.0051)
    # And the canvas shows the robot's body there: its colour half a radius behind the centre
    # (the heading line runs forward from the centre).
    browser.save_screenshot(str(artifact_dir() / "viewer.png"))
    centre, radius = pane["robot_page"], pane["robot_radius_page"]
    behind = (centre["x"] - 0.5 * radius * math.cos(pane["robot"]["heading"]),
              centre["y"] + 0.5 * radius * math.sin(pane["robot"]["heading"]))
    assert pixel_at(browser, "scene-0", *behind) == ROBOT_COLOUR
    # Not a coincidence: two body widths beside it the pane shows something else.
    assert pixel_at(browser, "scene-0", centre["x"], centre["y"] + 4 * radius) != ROBOT_COLOUR
    assert severe_console_messages(browser) == []


def test_play_advances_time(browser, pages):
    state = open_viewer(browser, pages["viewer"])
    assert state()["time"] == 0
    browser.find_element(By.ID, "play").click()
    WebDriverWait(browser, WAIT).until(lambda d: state()["time"] > 0.5)
    s = state()
    assert s["playing"]
    assert s["panes"][0]["frame"] > 0
    browser.find_element(By.ID, "play").click()
    assert not state()["playing"]


def test_follow_and_layers_change_the_picture(browser, pages):
    state = open_viewer(browser, pages["viewer"])
    browser.execute_script("window.dgapViewer.seek(arguments[0])", 10.0)
    browser.find_element(By.ID, "follow").click()
    pane = state()["panes"][0]
    scene = browser.find_element(By.ID, "scene-0")
    rect = browser.execute_script("return arguments[0].getBoundingClientRect()", scene)
    # Following: the robot sits at the middle of its pane.
    assert pane["robot_page"]["x"] == pytest.approx(rect["left"] + rect["width"] / 2, abs=1)
    assert pane["robot_page"]["y"] == pytest.approx(rect["top"] + rect["height"] / 2, abs=1)
    browser.find_element(By.ID, "layer-map").click()
    assert state()["layers"]["map"] is False


def test_side_by_side_shows_both_planners_in_lockstep(browser, pages):
    state = open_viewer(browser, pages["side"])
    browser.get_log("browser")
    s = state()
    assert [p["planner"] for p in s["panes"]] == ["dgap", "dwa"]
    browser.execute_script("window.dgapViewer.seek(arguments[0])", 7.25)
    for pane in state()["panes"]:
        assert pane["frame_time"] == pytest.approx(7.2, abs=1e-6)
        assert pane["robot"] is not None
    assert len(browser.find_elements(By.CSS_SELECTOR, ".pane canvas.scene")) == 2
    browser.save_screenshot(str(artifact_dir() / "side_by_side.png"))
    assert severe_console_messages(browser) == []


def test_report_rows_open_their_viewers(browser, pages):
    browser.get(pages["report"].as_uri())
    WebDriverWait(browser, WAIT).until(
        lambda d: d.execute_script("return !!(window.dgapReport && window.dgapReport.ready)"))
    assert severe_console_messages(browser) == []
    rows = browser.find_elements(By.CSS_SELECTOR, "table.episodes tbody tr")
    assert sorted(r.get_attribute("data-key") for r in rows) == [
        "dgap/empty/empty_00", "dwa/empty/empty_00"]
    browser.save_screenshot(str(artifact_dir() / "report.png"))
    # Sorting by a header reorders the rows.
    header = browser.find_element(By.CSS_SELECTOR, "table.episodes th[data-key='outcome']")
    header.click()
    header.click()
    dwa = browser.find_element(By.CSS_SELECTOR, "tr[data-key='dwa/empty/empty_00']")
    dwa.find_elements(By.TAG_NAME, "td")[1].click()
    state = lambda: browser.execute_script(  # noqa: E731
        "return window.dgapViewer && window.dgapViewer.ready ? window.dgapViewer.state() : null")
    WebDriverWait(browser, WAIT).until(lambda d: state() is not None)
    assert [p["planner"] for p in state()["panes"]] == ["dwa"]
    assert severe_console_messages(browser) == []

"""viewer.html (issue 21) in a real headless browser: Debian's chromium.

A 3 s scenario run writes viewer.html; chromium loads it from file:// with the time set
in the URL's fragment (#t=, #slider=, #play=1; master/src/viewer/page.html reads them)
and takes screenshots under a virtual time budget, or dumps the DOM, where the page keeps
its time and frame in <body data-t data-frame>. From the decoded PNGs: the robot is drawn
(pixels of the links' blue and of the head's orange in the 3D view), it moves between
t = 0 and t = 2.5 s (the blue link pixels differ), and moving the slider to a frame
gives exactly the picture of that frame's time. Playing advances the time by the
virtual time that passed. No request leaves the page: the page's own Content-Security-
Policy (default-src 'none') forbids any, and chromium's net log of every load is checked
for a request the page made (a control page that does make one shows the check sees it).

Chromium is started with the background-networking flags off and every host name
mapped to nothing, so chromium's own requests (it still tries a few Google hosts) cannot
reach the network either; the net-log check tells them from the page's by their
initiator. Without chromium the test is skipped with a message, except under CI=true,
where .ci/run installs it and a missing chromium fails.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import tempfile
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import pytest
from PIL import Image, ImageChops

REPO_ROOT = Path(__file__).resolve().parents[2]
SIZE = (1000, 760)
FLAGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--hide-scrollbars",
    "--host-resolver-rules=MAP * ~NOTFOUND",
    f"--window-size={SIZE[0]},{SIZE[1]}",
]
#: the 3D view's background (page.html)
BACKGROUND = (223, 233, 240)


@pytest.fixture(scope="module")
def chromium() -> str:
    exe = shutil.which("chromium") or shutil.which("chromium-browser")
    if exe is None:
        if os.environ.get("CI") == "true":
            pytest.fail("chromium is missing under CI=true (.ci/run installs Debian's chromium)")
        pytest.skip("chromium is not installed (apt-get install chromium): the viewer's browser test is skipped")
    return exe


@pytest.fixture(scope="module")
def master(plant_fmu_path) -> Path:
    # plant_fmu_path (conftest) packages both FMUs and the .ssp; the master binary:
    p = subprocess.run(["cargo", "build", "--release", "--quiet", "-p", "aiauv-master", "--bin", "aiauv-master"],
                       cwd=REPO_ROOT, capture_output=True, text=True, timeout=1800)  # fmt: skip
    assert p.returncode == 0, p.stderr[-3000:]
    return plant_fmu_path.parent.parent / "release" / "aiauv-master"


@pytest.fixture(scope="module")
def run(master, plant_fmu_path, tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("viewer_run")
    ssp = plant_fmu_path.parent / "aiauv_tracking.ssp"
    cmd = [str(master), "scenario", "--system", str(ssp), "--stop", "3", "--out", str(out),
           "--no-plots", "--no-animation", "--quiet"]  # fmt: skip
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, p.stderr
    assert (out / "viewer.html").is_file() and (out / "settings.txt").is_file()
    assert "[viewer.html](viewer.html)" in (out / "report.md").read_text()
    return out


def load(exe: str, url: str, work: Path, name: str, budget: int = 300, screenshot: bool = True) -> tuple[str, Path]:
    """Loads url in a fresh profile; returns the dumped DOM (or "") and the net log."""
    netlog = work / f"{name}.netlog.json"
    with tempfile.TemporaryDirectory() as profile:
        cmd = [exe, *FLAGS, f"--user-data-dir={profile}", f"--virtual-time-budget={budget}",
               f"--log-net-log={netlog}"]  # fmt: skip
        cmd += [f"--screenshot={work / (name + '.png')}"] if screenshot else ["--dump-dom"]
        p = subprocess.run([*cmd, url], capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stderr[-3000:]
    return ("" if screenshot else p.stdout), netlog


def page_requests(netlog: Path) -> list[str]:
    """The URLs of the requests a page made (chromium's own have no origin as initiator)."""
    text = netlog.read_text()
    try:
        log = json.loads(text)
    except json.JSONDecodeError:  # a log cut short at exit: close it
        log = json.loads(text.rstrip().rstrip(",") + "]}")
    types = {v: k for k, v in log["constants"]["logEventTypes"].items()}
    urls = []
    for e in log["events"]:
        if types.get(e["type"]) != "URL_REQUEST_START_JOB":
            continue
        p = e.get("params", {})
        if "url" not in p:  # the end of a job
            continue
        if p.get("initiator") != "not an origin" or "file://" in p.get("network_isolation_key", ""):
            urls.append(p.get("url", "?"))
    return urls


def view_box(img: Image.Image) -> tuple[int, int, int, int]:
    """The 3D canvas: the rows whose right edge shows the view's background."""
    w, h = img.size
    rows = [y for y in range(h) if img.getpixel((w - 3, y))[:3] == BACKGROUND]
    assert rows, "no 3D view in the screenshot"
    # Below the caption lines and clear of the axes (bottom left).
    return (0, rows[0] + 45, w, rows[-1] - 90)


def masks(img: Image.Image) -> tuple[set, int]:
    """The link-blue pixels of the 3D view and the count of head-orange ones."""
    box = view_box(img)
    crop = img.convert("RGB").crop(box)
    blue, orange = set(), 0
    w = crop.size[0]
    for i, (r, g, b) in enumerate(crop.get_flattened_data()):
        if b > r + 60 and 0.299 * r + 0.587 * g + 0.114 * b < 140:
            blue.add((i % w, i // w))
        if r > 150 and 50 < g < 150 and b < 80:
            orange += 1
    return blue, orange


def body_data(dom: str) -> dict[str, float]:
    import re

    m = re.search(r"<body([^>]*)>", dom)
    assert m, dom[:500]
    return {k: float(v) for k, v in re.findall(r'data-(\w+)="([^"]*)"', m.group(1))}


def test_viewer_in_chromium(chromium, run, tmp_path):
    page = run / "viewer.html"
    url = page.resolve().as_uri()
    loads = {"t0": "t=0", "t25": "t=2.5", "t15": "t=1.5", "slider": "slider=150"}
    with ThreadPoolExecutor(max_workers=2) as pool:
        logs = list(pool.map(lambda n: load(chromium, f"{url}#{loads[n]}", tmp_path, n)[1], loads))
    shots = {n: Image.open(tmp_path / f"{n}.png").convert("RGB") for n in loads}
    assert all(s.size == SIZE for s in shots.values())

    # The robot is drawn: the links' blue and the head's orange in the 3D view.
    blue0, orange0 = masks(shots["t0"])
    blue25, orange25 = masks(shots["t25"])
    assert len(blue0) > 1500 and len(blue25) > 1500, (len(blue0), len(blue25))
    assert orange0 > 40 and orange25 > 40, (orange0, orange25)
    # It moves: the link pixels at 2.5 s are not those at 0 s.
    moved = len(blue0 ^ blue25)
    print(f"link pixels {len(blue0)}, {len(blue25)}; head {orange0}, {orange25}; moved {moved}")
    assert moved > 300, moved

    # The slider sets the time: frame 150 (rows 10 ms apart: t = 1.5 s) is the
    # picture of #t=1.5, pixel for pixel, and not that of t = 0.
    assert ImageChops.difference(shots["slider"], shots["t15"]).getbbox() is None
    assert ImageChops.difference(shots["slider"], shots["t0"]).getbbox() is not None

    # Playing from 0 for 2 s of virtual time at 1x reaches t = 2 s, give or take the ticks.
    dom, log = load(chromium, f"{url}#t=0&play=1", tmp_path, "play_dom", budget=2000, screenshot=False)
    logs.append(log)
    played = body_data(dom)
    assert 1.7 < played["t"] < 2.3 and played["frame"] > 150, played

    # No request leaves the page: none in any load's net log.
    for log in logs:
        assert page_requests(log) == [], log
    assert "default-src 'none'" in page.read_text()


def test_the_net_log_check_sees_a_page_request(chromium, tmp_path):
    """The control: a page that does request something (no CSP) shows in the check."""
    leak = tmp_path / "leak.html"
    leak.write_text('<!DOCTYPE html><html><body><img src="http://127.0.0.1:9/x.png"></body></html>')
    _, log = load(chromium, leak.as_uri(), tmp_path, "leak", screenshot=False)
    assert page_requests(log) == ["http://127.0.0.1:9/x.png"]


def test_view_of_the_run_folder_is_the_scenarios_page(master, run, tmp_path):
    out = tmp_path / "again.html"
    p = subprocess.run([str(master), "view", str(run), "--out", str(out)], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    assert out.read_bytes() == (run / "viewer.html").read_bytes()

"""`fcgrasp explore`: the server's answers (validated requests, loopback only, Ctrl-C) and the page in headless Chromium (drag until force closure flips, Solve, screenshot)."""

from __future__ import annotations

import base64
import json
import os
import shutil
import signal
import subprocess
import sys
import threading
import urllib.error
import urllib.request
from pathlib import Path

import numpy as np
import pytest

import fcgrasp
from fcgrasp.explore import make_server

SQUARE = [[0, 0], [1, 0], [1, 1], [0, 1]]


@pytest.fixture()
def server():
    srv = make_server("square")
    thread = threading.Thread(target=srv.serve_forever, kwargs=dict(poll_interval=0.05), daemon=True)
    thread.start()
    yield srv
    srv.shutdown()
    srv.server_close()


def _post(srv, path, body):
    data = body if isinstance(body, bytes) else json.dumps(body).encode()
    request = urllib.request.Request(srv.url.rstrip("/") + path, data=data, method="POST")
    try:
        with urllib.request.urlopen(request, timeout=30) as response:
            return response.status, json.loads(response.read())
    except urllib.error.HTTPError as err:
        return err.code, json.loads(err.read())


def test_listens_on_loopback_only(server):
    assert server.server_address[0] == "127.0.0.1"


def test_analyze_answers_what_fcgrasp_analyze_does(server):
    contacts = [[0.5, 0], [1, 0.5], [0.25, 1]]
    status, body = _post(server, "/api/analyze", {"vertices": SQUARE, "contacts": contacts, "mu": 0.3})
    assert status == 200
    expected = fcgrasp.analyze(SQUARE, contacts, mu=0.3)
    assert body["force_closure"] == expected.force_closure
    assert body["epsilon"] == pytest.approx(expected.epsilon)
    np.testing.assert_allclose(body["forces"], expected.forces)
    regions = fcgrasp.contact_regions(SQUARE, contacts, mu=0.3)
    assert body["regions"]["radius"] == pytest.approx(regions.radius)
    np.testing.assert_allclose(body["regions"]["ends"], regions.ends)


def test_analyze_of_a_grasp_without_closure_has_no_regions(server):
    status, body = _post(server, "/api/analyze", {"vertices": SQUARE, "contacts": [[0.5, 0], [1, 0.5]], "mu": 0.0})
    assert status == 200 and not body["force_closure"]
    assert body["regions"] == {"radius": 0.0, "ends": None}


@pytest.mark.parametrize(
    "path, body, status, message",
    [
        ("/api/analyze", b"{not json", 400, "not JSON"),
        ("/api/analyze", b"[1, 2]", 400, "JSON object"),
        ("/api/analyze", {"vertices": SQUARE, "contacts": [[0.5, 0]], "mu": "x"}, 400, "`mu` must be a number"),
        ("/api/analyze", {"vertices": SQUARE, "contacts": [[0.5, 0]], "mu": -1}, 422, "`mu` must lie in"),
        ("/api/analyze", {"vertices": [[0, 0], [1]], "contacts": [[0.5, 0]]}, 422, "`vertices` must hold 3"),
        ("/api/analyze", {"vertices": SQUARE, "contacts": [[0.5, "a"]]}, 400, "`contacts` entry 0"),
        ("/api/analyze", {"vertices": SQUARE, "contacts": [[0.5, 0.3]]}, 422, "from the boundary"),
        ("/api/analyze", {"vertices": [[0, 0], [1, 1], [1, 0], [0, 1]], "contacts": [[0.5, 0]]}, 422, "intersect"),
        ("/api/analyze", {"vertices": [[float(i), (i * 7919) % 13] for i in range(5000)], "contacts": [[0, 0]]},
         413, "3 to 2000 points, got 5000"),
        ("/api/solve", {"vertices": SQUARE, "objective": "best"}, 422, "`objective`"),
        ("/api/solve", {"vertices": SQUARE, "generations": 10**9}, 422, "`generations`"),
        ("/api/load", {"name": "no_such_shape"}, 422, "no gallery shape"),
        ("/api/load", {"filename": "a.json", "data": "%%%"}, 400, "base64"),
        ("/api/nothing", {}, 404, "no such request"),
    ],
)
def test_bad_requests_get_a_4xx_with_a_message_and_the_server_goes_on(server, path, body, status, message):
    got, answer = _post(server, path, body)
    assert got == status
    assert message in answer["error"]
    ok, _ = _post(server, "/api/analyze", {"vertices": SQUARE, "contacts": [[0.5, 0], [0.5, 1]]})
    assert ok == 200


def test_load_a_vertices_file_and_a_photo(server, tmp_path):
    text = base64.b64encode(b"0 0\n3 0\n3 1\n0 1\n").decode()
    status, part = _post(server, "/api/load", {"filename": "part.txt", "data": text})
    assert status == 200 and part["vertices"] == [[0, 0], [3, 0], [3, 1], [0, 1]]
    plt = pytest.importorskip("matplotlib.pyplot")
    image = np.full((60, 80), 255, dtype=np.uint8)
    image[10:40, 20:70] = 0  # a dark 50 x 30 rectangle, rows 10..39
    plt.imsave(tmp_path / "photo.png", image, cmap="gray", vmin=0, vmax=255)
    data = "data:image/png;base64," + base64.b64encode((tmp_path / "photo.png").read_bytes()).decode()
    status, part = _post(server, "/api/load", {"filename": "photo.png", "data": data, "invert": True})
    assert status == 200, part
    assert part["image"].startswith("data:image/png;base64,") and part["image_size"] == [80, 60]
    v = np.asarray(part["vertices"])
    assert abs(np.ptp(v[:, 0]) - 50) < 2 and abs(np.ptp(v[:, 1]) - 30) < 2


def _default_sigint() -> None:
    # A shell that starts the tests in the background without job control ignores
    # SIGINT for them, and an ignored signal stays ignored in a child: give the
    # command the disposition a terminal gives it.
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def test_ctrl_c_stops_the_command_cleanly():
    proc = subprocess.Popen([sys.executable, "-m", "fcgrasp", "explore", "square", "--no-browser"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            preexec_fn=_default_sigint)
    try:
        line = proc.stdout.readline()
        assert "http://127.0.0.1:" in line
        url = line.split(" at ")[1].split()[0]
        with urllib.request.urlopen(url, timeout=10) as page:
            assert b"fcgrasp explore" in page.read()
        proc.send_signal(signal.SIGINT)
        out, err = proc.communicate(timeout=15)
    finally:
        proc.kill()
    assert proc.returncode == 0, err
    assert "stopped" in out and "Traceback" not in err


def _chromium():
    for name in ("chromium", "chromium-browser", "google-chrome"):
        path = shutil.which(name)
        if path:
            return path
    return None


@pytest.fixture()
def page(server):
    sync_api = pytest.importorskip("playwright.sync_api", reason="the playwright package is not installed")
    executable = _chromium()
    if executable is None:
        pytest.skip("no chromium executable on PATH (Debian: apt-get install chromium)")
    with sync_api.sync_playwright() as pw:
        try:
            browser = pw.chromium.launch(executable_path=executable, headless=True,
                                         args=["--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage"])
        except Exception as err:  # a browser that truly cannot start here
            pytest.skip(f"chromium at {executable} does not start: {str(err).splitlines()[0]}")
        tab = browser.new_page(viewport={"width": 1200, "height": 760})
        tab.goto(server.url)
        tab.wait_for_function("window.fcgraspState && window.fcgraspState.analysis !== null")
        yield tab
        browser.close()


def _settle(page):
    page.wait_for_function("!window.fcgraspState.inFlight && !window.fcgraspState.pending")


def _shown(page):
    """The verdict on the page and the contacts it reports."""
    state = page.evaluate("[document.getElementById('fc').textContent, window.fcgraspState.analysis.contacts]")
    return state[0], np.asarray(state[1])


def _screen(page, x, y):
    return page.evaluate("""([x, y]) => { const m = document.querySelector('#view g').getScreenCTM();
                            return [m.a * x + m.c * y + m.e, m.b * x + m.d * y + m.f]; }""", [x, y])


def test_drag_a_finger_until_force_closure_flips_then_solve(page, tmp_path):
    page.fill("#fingers", "2")
    page.dispatch_event("#fingers", "change")
    _settle(page)
    verdict, contacts = _shown(page)
    assert len(contacts) == 2
    assert verdict == ("yes" if fcgrasp.is_force_closure(SQUARE, contacts, mu=0.3) else "no")
    start = verdict
    # Finger 1 starts near (0.99, 0), finger 2 near (0.01, 1): drag finger 1 left along the bottom.
    box = page.locator(".finger[data-index='0'] circle").bounding_box()
    page.mouse.move(box["x"] + box["width"] / 2, box["y"] + box["height"] / 2)
    page.mouse.down()
    flipped = False
    for x in np.linspace(0.95, 0.02, 32):
        page.mouse.move(*_screen(page, float(x), -0.01))
        _settle(page)
        verdict, contacts = _shown(page)
        assert verdict == ("yes" if fcgrasp.is_force_closure(SQUARE, contacts, mu=0.3) else "no"), contacts
        if verdict != start:
            flipped = True
            break
    page.mouse.up()
    assert flipped, "force closure never flipped while dragging"
    assert contacts[0][1] == pytest.approx(0) and 0 < contacts[0][0] < 1  # the finger stayed on the edge
    latencies = page.evaluate("window.fcgraspState.latencies")
    print(f"drag to redraw: median {np.median(latencies):.1f} ms over {len(latencies)} redraws")

    page.click("#solve")
    page.wait_for_selector("#convergence svg")
    page.wait_for_function("window.fcgraspState.solved !== null")
    _settle(page)
    solved = page.evaluate("window.fcgraspState.solved")
    verdict, contacts = _shown(page)
    np.testing.assert_allclose(contacts, solved["contacts"], atol=1e-9)
    assert verdict == ("yes" if fcgrasp.is_force_closure(SQUARE, contacts, mu=0.3) else "no")
    assert page.locator("#convergence polyline").count() >= 2

    page.fill("#mu", "-1")
    page.dispatch_event("#mu", "change")
    page.wait_for_selector("#error:not([hidden])")
    assert "`mu` must lie in" in page.text_content("#error")
    page.fill("#mu", "0.3")
    page.dispatch_event("#mu", "change")
    page.wait_for_selector("#error[hidden]", state="attached")
    _settle(page)
    shot = Path(os.environ.get("FCGRASP_EXPLORER_SCREENSHOT", tmp_path / "explorer.png"))
    page.screenshot(path=str(shot))
    assert shot.stat().st_size > 10_000

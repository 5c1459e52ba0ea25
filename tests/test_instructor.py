"""The instructor station: its HTTP API, and the page itself in a real browser (Debian's headless chromium).

The API tests use a fake session with the trainer session's interface
(``snapshot``, ``history``, ``flights``, ``command``) and the real
:class:`~pyjsb_highalpha.apps.trainer.session.TrainerSession`.  The browser
test flies the real session in the real-time loop, opens the page in
headless chromium, drives it through the DevTools protocol (websocket-client)
by clicking its buttons, and checks: the strip charts update (their data,
read from ``window.charts``, are the session's history), freeze stops
simulated time, a new Cn0 reaches the JSBSim property (an out-of-range one is
refused with one line), and reset returns the initial state.  Without
chromium or websocket-client the browser test skips with the reason;
``tools/test.sh`` installs both.
"""
from __future__ import annotations

import json
import os
import shutil
import signal
import socket
import subprocess
import threading
import time
import urllib.error
import urllib.request

import pytest

from pyjsb_highalpha.apps.trainer.instructor import STATIC_DIR, InstructorServer, json_safe
from pyjsb_highalpha.core.errors import InputError


# --------------------------------------------------------------------------- a fake session
class FakeSession:
    """The trainer session's instructor interface over a made-up flight: alpha = 10 + t deg."""

    COMMANDS = ("freeze", "resume", "reset", "load", "limiter", "manual-pitch-override", "auto-recovery", "cn0",
                "chute-deploy", "chute-jettison", "record-start", "record-stop")

    def __init__(self):
        self.lock = threading.Lock()
        self.calls = []
        self.t = 0.0
        self.cn0 = 0.0
        self.frozen = False
        self.hist = []
        self._sample()

    def _sample(self):
        self.hist.append({"t_s": self.t, "alpha_deg": 10.0 + self.t, "beta_deg": float("nan"), "p_deg_s": 0.0,
                          "q_deg_s": 0.0, "r_deg_s": 0.0, "h_ft": 10000.0, "vt_fps": 300.0, "sprs_mode": 0})

    def advance(self, n=1, dt=0.1):
        with self.lock:
            for _ in range(n):
                if not self.frozen:
                    self.t = round(self.t + dt, 10)
                    self._sample()

    def snapshot(self):
        with self.lock:
            return {"t_s": self.t, "alpha_deg": 10.0 + self.t, "frozen": self.frozen, "cn0": self.cn0,
                    "warnings": ["STALL"], "regime": "stall", "guidance": "stick forward", "flight": "fake"}

    def history(self, since_s=None):
        with self.lock:
            rows = [r for r in self.hist if since_s is None or r["t_s"] > since_s]
        return {k: [r[k] for r in rows] for k in self.hist[0]}

    def flights(self):
        return ["td01_spin_correct_recovery", "td02_spin_prospin_held"]

    def command(self, name, value=None):
        self.calls.append((name, value))
        if name not in self.COMMANDS:
            raise InputError(f"unknown instructor command {name!r}")
        if name == "cn0":
            v = float(value)
            if not 0.0 <= v <= 0.15:
                raise InputError(f"aero/asymmetry/cn0 = {value} is outside its valid range [0, 0.2]")
            self.cn0 = v
        if name == "freeze":
            self.frozen = True
        return {"ok": True, "command": name, "value": value, "queued": True}


def _get(url):
    try:
        with urllib.request.urlopen(url, timeout=30) as r:
            return r.status, r.headers.get("Content-Type", ""), r.read()
    except urllib.error.HTTPError as exc:
        return exc.code, exc.headers.get("Content-Type", ""), exc.read()


def _post(url, body: bytes, ctype="application/json", headers=None):
    req = urllib.request.Request(url, data=body, method="POST", headers={"Content-Type": ctype, **(headers or {})})
    try:
        with urllib.request.urlopen(req, timeout=30) as r:
            return r.status, json.loads(r.read())
    except urllib.error.HTTPError as exc:
        return exc.code, json.loads(exc.read())


@pytest.fixture
def fake():
    session = FakeSession()
    server = InstructorServer(session, 0).start()
    try:
        yield session, server
    finally:
        server.stop()


def test_state_returns_snapshot_history_since_and_flights(fake):
    session, server = fake
    session.advance(10)
    status, ctype, body = _get(server.url + "api/state")
    assert status == 200 and ctype == "application/json"
    state = json.loads(body)
    assert state["snapshot"]["t_s"] == pytest.approx(1.0) and state["snapshot"]["warnings"] == ["STALL"]
    assert state["history"]["t_s"] == pytest.approx([0.1 * k for k in range(11)])
    assert state["history"]["alpha_deg"] == pytest.approx([10 + 0.1 * k for k in range(11)])
    assert state["history"]["beta_deg"] == [None] * 11           # NaN is sent as null (strict JSON)
    assert state["flights"] == session.flights()
    since = json.loads(_get(server.url + "api/state?since=0.55")[2])
    assert since["history"]["t_s"] == pytest.approx([0.6, 0.7, 0.8, 0.9, 1.0])
    status, _, body = _get(server.url + "api/state?since=soon")
    assert status == 400 and json.loads(body) == {"ok": False, "error": "since='soon': expected a time in s"}


def test_commands_reach_the_session_and_bad_ones_are_one_line_400(fake):
    session, server = fake
    status, ack = _post(server.url + "api/command", json.dumps({"name": "cn0", "value": 0.02}).encode())
    assert status == 200 and ack["ok"] and session.cn0 == 0.02
    status, ack = _post(server.url + "api/command", json.dumps({"name": "freeze"}).encode())
    assert status == 200 and session.calls[-1] == ("freeze", None)
    for body, message in [
        ({"name": "warp-speed", "value": 9}, "unknown instructor command 'warp-speed'"),
        ({"name": "cn0", "value": 0.5}, "aero/asymmetry/cn0 = 0.5 is outside its valid range [0, 0.2]"),
    ]:
        status, err = _post(server.url + "api/command", json.dumps(body).encode())
        assert status == 400 and err == {"ok": False, "error": message}
    assert session.cn0 == 0.02                                     # refused: unchanged
    status, err = _post(server.url + "api/command", b"{not json")
    assert status == 400 and err["error"].startswith("command body is not JSON") and "\n" not in err["error"]
    status, err = _post(server.url + "api/command", b'["freeze"]')
    assert status == 400 and err["error"] == 'command body must be a JSON object {"name": NAME, "value": VALUE}'
    assert _get(server.url + "api/nothing")[0] == 404
    assert _post(server.url + "api/elsewhere", b"{}")[0] == 404


def test_page_and_its_files_are_served_without_external_resources(fake):
    _, server = fake
    status, ctype, html = _get(server.url)
    assert status == 200 and ctype.startswith("text/html")
    html = html.decode()
    for ref in ("/static/instructor.js", "/static/instructor.css"):
        assert ref in html
        status, _, body = _get(server.url + ref.lstrip("/"))
        assert status == 200 and len(body) > 500
    for ident in ("freeze", "resume", "reset", "flight-select", "load", "limiter", "manual-pitch-override",
                  "auto-recovery", "cn0-input", "cn0-set", "chute-deploy", "chute-jettison", "record-start",
                  "record-stop", "regime", "warnings", "guidance"):
        assert f'id="{ident}"' in html
    for f in STATIC_DIR.iterdir():                   # no CDN, no internet: nothing but this server
        text = f.read_text()
        assert "http://" not in text and "https://" not in text and "//cdn" not in text, f.name
    assert _get(server.url + "static/../instructor.py")[0] == 404


def test_port_in_use_is_one_clear_line():
    blocker = socket.socket()
    blocker.bind(("127.0.0.1", 0))
    blocker.listen(1)
    port = blocker.getsockname()[1]
    try:
        with pytest.raises(InputError) as exc:
            InstructorServer(FakeSession(), port)
        assert str(exc.value) == (f"instructor station: port {port} on 127.0.0.1 is already in use "
                                  f"(another trainer or server; choose another port)")
    finally:
        blocker.close()
    first = InstructorServer(FakeSession(), 0).start()      # a second trainer on a running one's port
    try:
        with pytest.raises(InputError, match=f"port {first.port} on 127.0.0.1 is already in use"):
            InstructorServer(FakeSession(), first.port)
    finally:
        first.stop()
    with pytest.raises(InputError, match="port 70000 is out of range"):
        InstructorServer(FakeSession(), 70000)


def test_stop_closes_the_port():
    server = InstructorServer(FakeSession(), 0).start()
    port = server.port
    assert _get(server.url + "api/state")[0] == 200
    server.stop()
    server.stop()                                   # idempotent
    InstructorServer(FakeSession(), port).stop()    # the port is free again


def test_json_safe_makes_strict_json():
    import numpy as np

    obj = json_safe({"a": np.float64("nan"), "b": np.arange(3), "c": [float("-inf"), True, None, "x"]})
    assert json.loads(json.dumps(obj, allow_nan=False)) == {"a": None, "b": [0, 1, 2], "c": [None, True, None, "x"]}


# --------------------------------------------------------------------------- security (issue 24 item 5)
def _request(url, method="GET", body=None, headers=None):
    """(status, JSON answer) of any request, with exactly the headers given (urllib adds Host)."""
    req = urllib.request.Request(url, data=body, method=method, headers=headers or {})
    try:
        with urllib.request.urlopen(req, timeout=30) as r:
            return r.status, json.loads(r.read())
    except urllib.error.HTTPError as exc:
        return exc.code, json.loads(exc.read())


def test_cross_origin_and_non_json_commands_are_refused_and_change_nothing(fake):
    """Issue 24: the station took cross-origin ``text/plain`` POSTs, so any page in the instructor's browser could
    freeze or reset the flight.  Now: another Origin -> 403, not JSON -> 415, a preflight -> 403 without CORS
    headers, a DNS-rebinding Host -> 403; none reaches the session; its own origin and programs still command."""
    session, server = fake
    cmd = server.url + "api/command"
    own = f"http://127.0.0.1:{server.port}"
    before = session.snapshot()
    freeze = json.dumps({"name": "freeze"}).encode()
    cases = [
        ("text/plain from another site", {"Content-Type": "text/plain;charset=UTF-8", "Origin": "http://evil.example"},
         403),
        ("JSON from another site", {"Content-Type": "application/json", "Origin": "http://evil.example"}, 403),
        ("JSON from another port of this machine", {"Content-Type": "application/json",
                                                    "Origin": f"http://127.0.0.1:{server.port + 1}"}, 403),
        ("JSON from a sandboxed frame", {"Content-Type": "application/json", "Origin": "null"}, 403),
        ("JSON by a rebound DNS name", {"Content-Type": "application/json", "Origin": f"http://evil.example:{server.port}",
                                        "Host": f"evil.example:{server.port}"}, 403),
        ("text/plain from the station's own origin", {"Content-Type": "text/plain", "Origin": own}, 415),
        ("a form post by a program", {"Content-Type": "application/x-www-form-urlencoded"}, 415),
        ("no Content-Type", {}, 415),
    ]
    for what, headers, code in cases:
        status, err = _request(cmd, "POST", freeze, headers)
        assert status == code and err["ok"] is False and "\n" not in err["error"], what
    assert session.calls == [] and session.snapshot() == before           # nothing reached the session
    status, err = _request(cmd, "OPTIONS", None, {"Origin": "http://evil.example",
                                                  "Access-Control-Request-Method": "POST"})
    assert status == 403
    req = urllib.request.Request(cmd, method="OPTIONS", headers={"Origin": "http://evil.example"})
    with pytest.raises(urllib.error.HTTPError) as exc:
        urllib.request.urlopen(req, timeout=30)
    assert not [h for h in exc.value.headers if h.lower().startswith("access-control-")]
    assert _request(server.url + "api/state", headers={"Origin": "http://evil.example"})[0] == 403
    assert server.refused == {403: 8, 415: 3}
    assert session.calls == []
    # the station's own page (same Origin) and programs (no Origin) command it
    assert _request(cmd, "POST", freeze, {"Content-Type": "application/json", "Origin": own})[0] == 200
    assert _request(cmd, "POST", json.dumps({"name": "resume"}).encode(),
                    {"Content-Type": "application/json; charset=utf-8"})[0] == 200
    assert session.calls == [("freeze", None), ("resume", None)]
    assert server.token is None and server.page_url == server.url                  # loopback: no token


def test_lan_station_needs_its_token():
    """``--instructor 0.0.0.0:PORT``: a random token, required (header or ?token=) for every /api/ request."""
    session = FakeSession()
    server = InstructorServer(session, 0, host="0.0.0.0").start()
    try:
        tok = server.token
        assert isinstance(tok, str) and len(tok) >= 20 and server.page_url == f"{server.url}?token={tok}"
        assert InstructorServer(FakeSession(), 0, host="0.0.0.0").token != tok          # random per station
        base = f"http://127.0.0.1:{server.port}/"
        body = json.dumps({"name": "freeze"}).encode()
        assert _post(base + "api/command", body)[0] == 401
        status, err = _post(base + "api/command", body, headers={"X-Instructor-Token": tok + "x"})
        assert status == 401 and err["error"].startswith("wrong station token")
        assert _get(base + "api/state")[0] == 401
        assert session.calls == [] and not session.frozen
        assert _post(base + "api/command", body, headers={"X-Instructor-Token": tok})[0] == 200
        assert _post(base + f"api/command?token={tok}", json.dumps({"name": "resume"}).encode())[0] == 200
        assert _get(base + f"api/state?token={tok}")[0] == 200
        assert _get(base)[0] == 200                                  # the page itself holds no secret
        assert session.calls == [("freeze", None), ("resume", None)]
        assert server.refused == {401: 3}
    finally:
        server.stop()
    with pytest.raises(InputError, match="a station on the network needs its token"):
        InstructorServer(FakeSession(), 0, host="0.0.0.0", token=False)
    local = InstructorServer(FakeSession(), 0, token=True)          # a token on loopback too, when asked
    try:
        assert local.token and local.start() and _get(local.url + "api/state")[0] == 401
    finally:
        local.stop()


def test_cli_lan_station_prints_its_token(capsys):
    from pyjsb_highalpha.cli import main

    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]
    assert main(["fly", "f16ha", "--duration", "0.1", "--instructor", f"0.0.0.0:{port}"]) == 0
    lines = capsys.readouterr().err.splitlines()
    assert lines[0].startswith(f"flying f16ha (0.1 s), controls none, instructor http://0.0.0.0:{port}/?token=")
    tok = lines[0].rsplit("=", 1)[1]
    assert lines[1] == (f"instructor station on 0.0.0.0:{port}: token {tok} (open http://0.0.0.0:{port}/?token={tok}; "
                        "programs send it in the X-Instructor-Token header)")
    assert main(["fly", "f16ha", "--duration", "0.1", "--instructor", "0.0.0.0:"]) == 2
    assert capsys.readouterr().err == ("pyjsb-highalpha fly: error: --instructor 0.0.0.0:: expected PORT or "
                                       "HOST:PORT (e.g. 8080 or 0.0.0.0:8080)\n")


# --------------------------------------------------------------------------- the real trainer session
def _real_session():
    pytest.importorskip("pyjsb_highalpha.apps.trainer.session", reason="the trainer session is not built yet")
    from pyjsb_highalpha.apps.trainer.session import TrainerSession

    return TrainerSession("cobra")


def test_api_with_the_real_trainer_session():
    session = _real_session()
    server = InstructorServer(session, 0).start()
    try:
        for _ in range(60):
            session.step()
        state = json.loads(_get(server.url + "api/state")[2])
        assert state["snapshot"]["flight"] == "cobra"
        assert state["snapshot"]["t_s"] == pytest.approx(0.5, abs=1e-9)
        assert "td01_spin_correct_recovery" in state["flights"]
        assert state["history"]["t_s"][-1] == pytest.approx(0.5, abs=1e-9)
        assert state["history"]["alpha_deg"][-1] == pytest.approx(state["snapshot"]["alpha_deg"])
        status, ack = _post(server.url + "api/command", json.dumps({"name": "cn0", "value": 0.03}).encode())
        assert status == 200 and ack["ok"]
        session.step()                              # commands apply before the next frame
        assert session.fdm["aero/asymmetry/cn0"] == pytest.approx(0.03)
        status, err = _post(server.url + "api/command", json.dumps({"name": "cn0", "value": 2}).encode())
        assert status == 400 and "cn0" in err["error"] and "[0, 0.2]" in err["error"]
        status, err = _post(server.url + "api/command", json.dumps({"name": "load", "value": "nope", "confirm": True}).encode())
        assert status == 400 and err["error"].startswith("load 'nope': not a training flight, script or aircraft")
    finally:
        server.stop()
        session.close()


# --------------------------------------------------------------------------- the page in a real browser
def _chromium():
    for name in ("chromium", "chromium-browser"):
        path = shutil.which(name)
        if path:
            return path
    return "/usr/bin/chromium" if os.path.exists("/usr/bin/chromium") else None


class DevTools:
    """A minimal Chrome DevTools Protocol client on one page (websocket-client)."""

    def __init__(self, ws_url):
        import websocket

        self.ws = websocket.create_connection(ws_url, timeout=30, suppress_origin=True)
        self.next_id = 0

    def call(self, method, **params):
        self.next_id += 1
        mid = self.next_id
        self.ws.send(json.dumps({"id": mid, "method": method, "params": params}))
        while True:
            msg = json.loads(self.ws.recv())
            if msg.get("id") == mid:
                if "error" in msg:
                    raise RuntimeError(f"{method}: {msg['error']}")
                return msg.get("result", {})

    def js(self, expression):
        res = self.call("Runtime.evaluate", expression=expression, returnByValue=True, awaitPromise=True)
        if "exceptionDetails" in res:
            raise RuntimeError(f"{expression}: {res['exceptionDetails']}")
        return res["result"].get("value")

    def wait(self, expression, timeout=30.0, what=""):
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            if self.js(expression):
                return
            time.sleep(0.05)
        raise AssertionError(f"timed out after {timeout} s waiting for {what or expression}")

    def close(self):
        self.ws.close()


@pytest.fixture
def browser(tmp_path):
    exe = _chromium()
    if exe is None:
        pytest.skip("Debian's chromium is not installed (apt-get install chromium; tools/test.sh installs it)")
    pytest.importorskip("websocket", reason="websocket-client is not installed (pip install websocket-client; "
                                            "it is in the test extras)")
    profile = tmp_path / "profile"
    log = open(tmp_path / "chromium.log", "wb")
    proc = subprocess.Popen([exe, "--headless", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                             "--no-first-run", "--no-default-browser-check", "--disable-extensions",
                             "--remote-debugging-address=127.0.0.1", "--remote-debugging-port=0",
                             "--remote-allow-origins=*", f"--user-data-dir={profile}", "about:blank"],
                            stdout=subprocess.DEVNULL, stderr=log, start_new_session=True)
    try:
        port_file = profile / "DevToolsActivePort"
        end = time.monotonic() + 30
        while not (port_file.is_file() and port_file.read_text().strip()) and time.monotonic() < end:
            if proc.poll() is not None:
                pytest.fail(f"chromium exited with {proc.returncode}: {(tmp_path / 'chromium.log').read_text()[-500:]}")
            time.sleep(0.05)
        port = int(port_file.read_text().split()[0])
        with urllib.request.urlopen(f"http://127.0.0.1:{port}/json/list", timeout=30) as r:
            pages = [t for t in json.loads(r.read()) if t.get("type") == "page"]
        dt = DevTools(pages[0]["webSocketDebuggerUrl"])
        try:
            yield dt
        finally:
            dt.close()
    finally:
        try:
            os.killpg(proc.pid, signal.SIGTERM)       # chromium and its own child processes (its session)
        except ProcessLookupError:
            pass
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait(timeout=10)
        log.close()


@pytest.mark.slow
def test_instructor_page_in_a_real_browser(browser, tmp_path):
    """Charts update with the session's data; freeze stops time; Cn0 reaches the model; reset restores the start."""
    from pyjsb_highalpha.apps.trainer.realtime import fly

    started = time.monotonic()
    session = _real_session()
    initial = session.snapshot()
    cn0_start = session.fdm["aero/asymmetry/cn0"]
    stop = threading.Event()
    loop = threading.Thread(target=fly, args=(session,), kwargs={"stop": stop}, daemon=True)
    server = InstructorServer(session, 0).start()
    loop.start()
    page = browser
    try:
        page.call("Page.navigate", url=server.url)
        page.wait("window.instructor && window.instructor.polls >= 3 && window.charts.alpha_deg.t.length > 5",
                  what="the page polling the server")
        # --- the charts update, with the session's history
        n1 = page.js("window.charts.alpha_deg.t.length")
        t1 = page.js("window.charts.alpha_deg.t[window.charts.alpha_deg.t.length - 1]")
        page.wait(f"window.charts.alpha_deg.t[window.charts.alpha_deg.t.length - 1] > {t1} + 0.5",
                  what="the charts to advance 0.5 s")
        charts = page.js("Object.fromEntries(Object.entries(window.charts).map(([k, c]) => [k, [c.t, c.y]]))")
        assert set(charts) == {"alpha_deg", "beta_deg", "p_deg_s", "q_deg_s", "r_deg_s", "h_ft", "vt_fps",
                               "sprs_mode"}
        assert len(charts["alpha_deg"][0]) > n1
        hist = session.history()
        by_t = {round(t, 9): i for i, t in enumerate(hist["t_s"])}
        for name, (ts, ys) in charts.items():
            assert ts == sorted(ts) and len(ts) == len(set(ts)), name          # no duplicates, in order
            common = [(t, y) for t, y in zip(ts, ys) if round(t, 9) in by_t]
            assert len(common) > 10, name
            for t, y in common:
                assert y == pytest.approx(hist[name][by_t[round(t, 9)]], rel=1e-12, abs=1e-12), (name, t)
        # the canvas shows it: the alpha chart has dark (line) pixels
        drawn = page.js("(() => { const c = window.charts.alpha_deg.canvas, d = c.getContext('2d')"
                        ".getImageData(0, 0, c.width, c.height).data; let n = 0;"
                        "for (let i = 0; i < d.length; i += 4) if (d[i + 2] > 100 && d[i] < 60) n++; return n; })()")
        assert drawn > 20

        # --- freeze stops simulated time
        page.js("document.getElementById('freeze').click()")
        page.wait("window.instructor.snapshot.frozen === true", what="the page to show the freeze")
        assert page.js("document.getElementById('frozen-badge').textContent") == "FROZEN"
        t_frozen = session.snapshot()["t_s"]
        time.sleep(0.8)
        assert session.snapshot()["t_s"] == t_frozen
        assert page.js("window.instructor.snapshot.t_s") == pytest.approx(t_frozen, abs=1e-12)
        assert page.js("window.charts.alpha_deg.t[window.charts.alpha_deg.t.length - 1]") <= t_frozen + 1e-9
        page.js("document.getElementById('resume').click()")
        page.wait(f"window.instructor.snapshot.t_s > {t_frozen} + 0.2", what="time to run again after resume")

        # --- Cn0: the new value reaches the JSBSim property; an out-of-range one is refused in one line
        page.js("document.getElementById('cn0-input').value = '0.04'; document.getElementById('cn0-set').click()")
        page.wait("Math.abs(window.instructor.snapshot.cn0 - 0.04) < 1e-12", what="cn0 = 0.04 on the page")
        assert session.fdm["aero/asymmetry/cn0"] == pytest.approx(0.04, abs=1e-15)
        page.js("document.getElementById('cn0-input').value = '0.5'; document.getElementById('cn0-set').click()")
        page.wait("window.instructor.lastResponse && window.instructor.lastResponse.status === 400",
                  what="the refusal of cn0 = 0.5")
        err = page.js("document.getElementById('error').textContent")
        assert "0.5" in err and "[0, 0.2]" in err and "\n" not in err
        assert session.fdm["aero/asymmetry/cn0"] == pytest.approx(0.04, abs=1e-15)

        # --- reset returns the initial state (frozen first, so the state is read before it flies on)
        page.js("document.getElementById('freeze').click()")
        page.wait("window.instructor.snapshot.frozen === true", what="the freeze before the reset")
        t_before = session.snapshot()["t_s"]
        assert t_before > 1.0
        page.js("document.getElementById('reset').click()")             # the confirm step: nothing yet
        time.sleep(0.3)
        assert session.snapshot()["t_s"] == t_before and not page.js("document.getElementById('ios-confirm').hidden")
        page.js("document.getElementById('ios-confirm-yes').click()")
        page.wait("window.instructor.resets >= 1 && window.instructor.snapshot.t_s < 0.05",
                  what="the page to see the reset")
        after = session.snapshot()
        for key in ("t_s", "alpha_deg", "beta_deg", "h_ft", "vt_fps", "p_deg_s", "q_deg_s", "r_deg_s"):
            assert after[key] == pytest.approx(initial[key], rel=1e-12, abs=1e-9), key
        assert session.fdm["aero/asymmetry/cn0"] == pytest.approx(cn0_start)
        assert after["frozen"]
        page.wait("window.charts.alpha_deg.t.length >= 1 && window.charts.alpha_deg.t[0] < 0.05",
                  what="the charts to start again")
        assert page.js("Math.max(...window.charts.alpha_deg.t)") < t_before
        # the regime, warnings and guidance panels show the snapshot
        assert page.js("document.getElementById('regime').textContent") == (after["regime"] or "–")
    finally:
        stop.set()
        loop.join(timeout=10)
        server.stop()
        session.close()
    elapsed = time.monotonic() - started
    print(f"browser test: {elapsed:.1f} s wall")


_ATTACK_PAGE = """<!doctype html><html><body><script>
// a page of another origin, open in the instructor's browser, tries to freeze and reset the flight
window.attack = {done: false, results: []};
(async () => {
  const cmd = "%(station)sapi/command";
  const tries = [
    ["text/plain no-cors freeze", {method: "POST", mode: "no-cors", body: JSON.stringify({name: "freeze"})}],
    ["text/plain no-cors reset", {method: "POST", mode: "no-cors", headers: {"Content-Type": "text/plain"},
                                  body: JSON.stringify({name: "reset"})}],
    ["JSON no-cors freeze", {method: "POST", mode: "no-cors", headers: {"Content-Type": "application/json"},
                             body: JSON.stringify({name: "freeze"})}],
    ["JSON cors reset", {method: "POST", mode: "cors", headers: {"Content-Type": "application/json"},
                         body: JSON.stringify({name: "reset"})}],
  ];
  for (const [what, init] of tries) {
    try { const r = await fetch(cmd, init); window.attack.results.push([what, r.type, r.status]); }
    catch (e) { window.attack.results.push([what, "error", String(e)]); }
  }
  window.attack.done = true;
})();
</script></body></html>"""


@pytest.mark.slow
def test_a_page_of_another_origin_cannot_command_the_station(browser):
    """Issue 24 item 5, in Chromium: a page served from a second origin posts freeze/reset to the station
    (``fetch`` no-cors ``text/plain``, no-cors "JSON", a CORS JSON POST with its preflight): every request is
    refused (403, counted by the server), the flight is neither frozen nor reset; then the station's own page,
    on a LAN station with its token, freezes it."""
    from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer

    from pyjsb_highalpha.apps.trainer.realtime import fly

    session = _real_session()
    stop = threading.Event()
    loop = threading.Thread(target=fly, args=(session,), kwargs={"stop": stop}, daemon=True)
    station = InstructorServer(session, 0).start()                  # loopback: only Origin and JSON defend it
    lan = InstructorServer(session, 0, host="0.0.0.0").start()      # a LAN station: and its token
    page_html = (_ATTACK_PAGE % {"station": station.url}).encode()

    class Attacker(BaseHTTPRequestHandler):
        def do_GET(self):  # noqa: N802
            self.send_response(200)
            self.send_header("Content-Type", "text/html")
            self.send_header("Content-Length", str(len(page_html)))
            self.end_headers()
            self.wfile.write(page_html)

        def log_message(self, *args):
            pass

    evil = ThreadingHTTPServer(("127.0.0.1", 0), Attacker)
    threading.Thread(target=evil.serve_forever, daemon=True).start()
    loop.start()
    page = browser
    try:
        while session.t_s < 0.3:
            time.sleep(0.02)
        page.call("Page.navigate", url=f"http://127.0.0.1:{evil.server_address[1]}/")
        page.wait("window.attack && window.attack.done", what="the attacking page's four requests")
        results = page.js("window.attack.results")
        t_attack = session.t_s
        time.sleep(0.5)                                           # a command would apply before the next frame
        assert not session.frozen and session.t_s > t_attack + 0.2, results     # neither frozen nor reset
        assert [r[0] for r in results] == ["text/plain no-cors freeze", "text/plain no-cors reset",
                                           "JSON no-cors freeze", "JSON cors reset"]
        assert [r[1] for r in results] == ["opaque", "opaque", "opaque", "error"]    # no-cors: opaque answers
        # three POSTs reached the server and were refused for their Origin, the CORS one stopped at its preflight
        assert station.refused == {403: 4}, station.refused
        assert not [n for n in session.notices if "reset" in n]
        # the station's own page (LAN station, its token in the address) still commands it
        page.call("Page.navigate", url=f"http://127.0.0.1:{lan.port}/?token={lan.token}")
        page.wait("window.instructor && window.instructor.polls >= 2", what="the station's page polling with its token")
        page.js("document.getElementById('freeze').click()")
        page.wait("window.instructor.snapshot.frozen === true", what="the station's own freeze")
        assert session.frozen and lan.refused == {}
        # the same page without the token polls in vain: one line
        page.call("Page.navigate", url=f"http://127.0.0.1:{lan.port}/")
        page.wait("!!document.getElementById('error') && document.getElementById('error').textContent.startsWith('no station token')",
                  what="the page to show the refused token")
        assert lan.refused.get(401, 0) >= 1
    finally:
        stop.set()
        loop.join(timeout=10)
        evil.shutdown()
        evil.server_close()
        station.stop()
        lan.stop()
        session.close()


# --------------------------------------------------------------------------- lessons (issue 24 item 7)
#: the grade of each shipped lesson as its scenario flies itself: (key, state) per criterion, and the result
LESSON_GRADES = {
    "deep_stall_rocking": ([("within_s", "passed"), ("max_altitude_loss_ft", "passed"), ("max_nz_g", "passed")],
                           "passed"),
    "flat_spin_recovery": ([("within_s", "passed"), ("min_altitude_ft", "passed"), ("max_nz_g", "passed")],
                           "passed"),
    "cobra": ([("reach_alpha_deg", "passed"), ("within_s", "passed"), ("max_altitude_loss_ft", "passed"),
               ("max_nz_g", "passed")], "passed"),       # 7.51 g at the cg (11.25 g, failed, before issue 23 item 4)
}
LESSON_SPEED = 40.0          # simulation seconds per wall second: the 195 s of the three lessons in ~5 s


@pytest.mark.slow
def test_the_three_lessons_fly_and_grade_in_the_browser(browser, tmp_path):
    """Issue 24 item 7, done-when: each shipped lesson is flown in the real-time loop (at 40 times real time,
    so that the page polls it ~5 times per simulated 10 s) with the station open in Chromium.  The #lesson
    panel shows the briefing, the tasks and every criterion pending while frozen; after the page's Resume the
    page sees the criteria change live (pending, then passed or failed, with the measured value), ends with
    the session's own grade, and the recording's .md lists the same grade."""
    from pyjsb_highalpha.apps.trainer.lessons import load_lesson
    from pyjsb_highalpha.apps.trainer.realtime import fly
    from pyjsb_highalpha.apps.trainer.session import TrainerSession

    page = browser
    figures = {}
    for name, (expected, result) in LESSON_GRADES.items():
        lesson = load_lesson(name)
        rec = tmp_path / name
        session = TrainerSession(lesson=name, record_dir=rec)
        session.command("freeze")
        session.step()
        stop = threading.Event()
        loop = threading.Thread(target=fly, args=(session,), daemon=True,
                                kwargs={"speed": LESSON_SPEED, "duration_s": lesson.end_s - session.t_s, "stop": stop})
        server = InstructorServer(session, 0).start()
        loop.start()
        started = time.monotonic()
        try:
            page.call("Page.navigate", url=server.url)
            page.wait("window.lesson && window.lesson.state !== null && !document.getElementById('lesson').hidden",
                      what=f"the {name} lesson panel")
            assert page.js("document.getElementById('lesson-title').textContent") == lesson.title
            assert page.js("document.getElementById('lesson-briefing').textContent") == lesson.briefing
            tasks = page.js("[...document.querySelectorAll('#lesson-tasks .lesson-task-text')].map(e => e.textContent)")
            assert tasks == [t.text for t in lesson.tasks]
            rows = page.js("[...document.querySelectorAll('#lesson-tasks .criterion')].map(e => "
                           "[e.id, e.className, e.querySelector('.criterion-text').textContent])")
            assert [r[2] for r in rows] == [c.text for c in lesson.criteria]
            assert all(r[1] == "criterion state-pending" for r in rows), rows          # frozen at the start
            assert page.js("document.getElementById('lesson-result').textContent") == "in progress"
            page.js("document.getElementById('resume').click()")
            page.wait("window.lesson.state.result !== 'in progress'", timeout=60, what=f"{name}: the final grade")
            loop.join(timeout=60)
            assert not loop.is_alive()
            page.wait(f"window.lesson.state.t_s >= {lesson.end_s - 0.01}", what=f"{name}: the lesson's end")
            final = session.snapshot()["lesson"]
            crits = [c for t in final["tasks"] for c in t["criteria"]]
            assert [(c["key"], c["state"]) for c in crits] == expected and final["result"] == result
            shown = page.js("[...document.querySelectorAll('#lesson-tasks .criterion')].map(e => [e.id, e.className, "
                            "e.querySelector('.criterion-state').textContent, "
                            "e.querySelector('.criterion-detail').textContent])")
            assert shown == [[f"lesson-{c['id']}", f"criterion state-{c['state']}", c["state"], c["detail"]]
                             for c in crits]
            assert page.js("document.getElementById('lesson-result').textContent") == result
            seen = page.js("window.lesson.seen")
            for c in crits:                                         # live: the page saw it pending, then decided
                assert seen[c["id"]][0] == "pending" and seen[c["id"]][-1] == c["state"], (name, c["id"], seen)
            assert sum(len(v) for v in seen.values()) == 2 * len(crits)       # each decided once, never undone
        finally:
            stop.set()
            loop.join(timeout=10)
            server.stop()
            session.close()
        md = session.last_recording.with_suffix(".md").read_text()
        n_pass = sum(s == "passed" for _, s in expected)
        n_fail = len(expected) - n_pass
        assert f"## Lesson: {lesson.title} (`{name}`)" in md
        assert f"Grade: **{result}** ({n_pass} of {len(expected)} criteria passed, {n_fail} failed)." in md
        for i, task in enumerate(final["tasks"], 1):
            for c in task["criteria"]:
                assert f"| {i}. {task['text']} | {c['text']} | {c['detail']} | {c['state']} at {c['at_s']:.2f} s |" \
                    in md, (name, c)
        figures[name] = (result, [(c["key"], c["detail"]) for c in crits], round(time.monotonic() - started, 1))
    print("lessons in the browser:", figures)


# --------------------------------------------------------------------------- the docs quote the program
def _program_guidance() -> set[str]:
    """Every guidance text the cue tracker prints, by driving it through every regime."""
    from pyjsb_highalpha.apps.trainer.cues import SPRS_MODES, CueTracker, Thresholds

    th = Thresholds()
    out = set()

    def held(c, t0, persist, **state):
        t, g = t0, None
        while t <= t0 + persist + 0.1:
            g = c.update(t_s=t, **state).guidance
            t += 0.05
        return g

    for r in (-1.2, 1.2):                                   # left and right spins
        c = CueTracker(th)
        out.add(c.update(t_s=0.0, alpha_deg=60.0, p=0.0, q=0.0, r=r, vt_fps=200.0).guidance)   # incipient
        out.add(held(c, 0.0, th.spin_persist_s, alpha_deg=60.0, p=0.0, q=0.0, r=r, vt_fps=200.0))
    for rocking in (0.0, 1.0):
        out.add(held(CueTracker(th), 0.0, th.deep_persist_s, alpha_deg=60.0, p=0.0, q=0.0, r=0.0, vt_fps=200.0,
                     rocking=rocking))
    c = CueTracker(th, hold_s=0.0)                          # no hysteresis: each milder regime's text at once
    out.add(c.update(t_s=0.0, alpha_deg=th.departure_alpha_deg + 1, p=0.0, q=0.0, r=0.0, vt_fps=500.0).guidance)
    out.add(c.update(t_s=0.1, alpha_deg=th.stall_alpha_deg + 1, p=0.0, q=0.0, r=0.0, vt_fps=500.0).guidance)
    out.add(c.update(t_s=0.2, alpha_deg=5.0, p=0.0, q=0.0, r=0.0, vt_fps=500.0, sprs_mode=4).guidance)
    for mode in (1, 2, 3, 4):
        out.add(CueTracker(th).update(t_s=0.0, alpha_deg=th.stall_alpha_deg + 1, p=0.0, q=0.0, r=0.0, vt_fps=500.0,
                                      sprs_mode=mode, sprs_enabled=1.0).guidance)
    assert all(f"({SPRS_MODES[m]})" in " ".join(out) for m in (1, 2, 3, 4))
    return out - {""}


def _doc_guidance_quotes():
    """(file, quote) of every guidance text quoted in docs/instructor.md and the cues part of docs/trainer.md."""
    import re

    from pyjsb_highalpha import ROOT

    ticks = re.compile(r"`([^`]+)`")
    quotes = []
    text = (ROOT / "docs" / "trainer.md").read_text()
    lines = text.splitlines()
    start = next(i for i, ln in enumerate(lines) if ln.startswith("| regime | when | warnings | guidance"))
    for ln in lines[start + 2:]:
        if not ln.startswith("|"):
            break
        quotes += [("docs/trainer.md", q) for q in ticks.findall(ln.rstrip(" |").rsplit("|", 1)[-1])]
    quotes += [("docs/trainer.md", q) for ln in lines for q in ticks.findall(ln) if q.endswith("hands off")]
    text = (ROOT / "docs" / "instructor.md").read_text()
    bullet = text[text.index("* **Regime**"):]
    bullet = bullet[:bullet.index("\n* ")]
    quotes += [("docs/instructor.md", q) for q in ticks.findall(bullet)]
    return quotes


def test_the_docs_quote_the_guidance_the_program_prints():
    """Review defect: docs/instructor.md showed "spin left: stick forward, full right rudder", which
    the program never prints.  Every guidance text the two pages quote is one the cue tracker gives."""
    from pyjsb_highalpha.apps.trainer.cues import SPRS_MODES

    printed = _program_guidance()
    assert len(printed) == 13, sorted(printed)          # 2 incipient, 2 spins, 2 deep stall, 3 others, 4 auto
    quotes = _doc_guidance_quotes()
    assert len(quotes) >= 12 and {f for f, _ in quotes} == {"docs/trainer.md", "docs/instructor.md"}
    for where, q in quotes:
        forms = {q.replace("(MODE)", f"({SPRS_MODES[m]})") for m in (1, 2, 3, 4)} if "(MODE)" in q else {q}
        assert forms <= printed, f"{where} quotes {q!r}, which the program never prints"


def test_instructor_tools_in_a_real_browser(browser):
    """Issue 24 item 6: load with its confirm step (the server refuses an unconfirmed one), reposition, a failure
    now and one armed, wind and turbulence, the SPRS mode by name: each clicked on the page, checked on the model."""
    from pyjsb_highalpha.apps.trainer.realtime import fly

    session = _real_session()
    stop = threading.Event()
    loop = threading.Thread(target=fly, args=(session,), kwargs={"stop": stop}, daemon=True)
    server = InstructorServer(session, 0).start()
    loop.start()
    page = browser
    try:
        page.call("Page.navigate", url=server.url)
        page.wait("window.instructor && window.instructor.polls >= 3 && window.instructor.ios"
                  " && document.querySelectorAll('#flight-select option').length > 15", what="the tools listed")
        # every training flight, script and aircraft is listed; the SPRS mode is a name
        opts = page.js("Array.from(document.querySelectorAll('#flight-select option')).map(o => o.value)")
        assert {"cobra", "f16ha", "molniya1", "td01_spin_correct_recovery"} <= set(opts)
        assert page.js("document.getElementById('ios-sprs-mode').textContent") == "normal"
        # an unconfirmed load is refused by the server
        status, err = _post(server.url + "api/command", json.dumps({"name": "load", "value": "td01_spin_correct_recovery"}).encode())
        assert status == 400 and "needs the instructor's confirmation" in err["error"]
        # load: the confirm step, cancel, then confirm
        page.js("document.getElementById('flight-select').value = 'td01_spin_correct_recovery'; document.getElementById('load').click()")
        assert "td01_spin_correct_recovery" in page.js("document.getElementById('ios-confirm-text').textContent")
        page.js("document.getElementById('ios-confirm-no').click()")
        time.sleep(0.3)
        assert session.snapshot()["flight"] == "cobra"
        page.js("document.getElementById('load').click()")
        page.js("document.getElementById('ios-confirm-yes').click()")
        page.wait("window.instructor.snapshot.flight === 'td01_spin_correct_recovery'", what="td01 loaded")
        # a failure now: the flameout reaches the model
        page.js("document.getElementById('ios-failure-select').value = 'engine-flameout';"
                "document.getElementById('ios-failure-trigger').value = 'now';"
                "document.getElementById('ios-failure-set').click()")
        page.wait("document.getElementById('ios-failures-active').textContent.includes('engine-flameout')",
                  what="the flameout shown")
        assert session.fdm["failures/engine/flameout"] == 1.0
        # an armed failure: rudder hard-over when alpha > 40 deg (the spin entry goes through it)
        page.js("document.getElementById('ios-failure-select').value = 'rudder-stuck';"
                "document.getElementById('ios-failure-trigger').value = 'when';"
                "document.getElementById('ios-failure-arg').value = 'alpha_deg > 40';"
                "document.getElementById('ios-failure-set').click()")
        page.wait("document.getElementById('ios-failures-armed').textContent.includes('rudder-stuck when alpha_deg > 40')"
                  " || document.getElementById('ios-failures-active').textContent.includes('rudder-stuck')",
                  what="the armed failure shown")
        # a failure at a time, with its bias: the AoA probe reads 5 deg high from t + 0.5 s
        t_fail = round(session.snapshot()["t_s"] + 0.5, 2)
        page.js("document.getElementById('ios-failure-select').value = 'aoa-probe-bias';"
                "document.getElementById('ios-failure-trigger').value = 'at';"
                f"document.getElementById('ios-failure-arg').value = '{t_fail}';"
                "document.getElementById('ios-failure-bias').value = '5';"
                "document.getElementById('ios-failure-set').click()")
        page.wait(f"document.getElementById('ios-failures-active').textContent.includes('aoa-probe-bias (at {t_fail:g} s)')",
                  what="the timed failure fired")
        assert session.fdm["failures/aoa-probe/bias-deg"] == 5.0 and session.fdm["failures/aoa-probe/mode"] == 2.0
        # repair all: every failure property back to 0, nothing armed
        page.js("document.getElementById('ios-failure-clear').click()")
        page.wait("document.getElementById('ios-failures-active').textContent === 'none'"
                  " && document.getElementById('ios-failures-armed').textContent === 'none'", what="repaired")
        assert session.fdm["failures/engine/flameout"] == 0.0 and session.fdm["failures/aoa-probe/mode"] == 0.0
        # wind and turbulence
        page.js("document.getElementById('ios-wind-from').value = '270'; document.getElementById('ios-wind-speed').value = '20';"
                "document.getElementById('ios-turb-severity').value = '3'; document.getElementById('ios-wind-set').click()")
        page.wait("document.getElementById('ios-wind-now').textContent.startsWith('270 deg at 20.0 kt')",
                  what="the wind shown")
        assert session.fdm["atmosphere/wind-east-fps"] == pytest.approx(20 * 1.6878, abs=0.01)
        assert session.fdm["atmosphere/turbulence/milspec/severity"] == 3.0
        # reposition through the confirm step
        page.js("document.getElementById('ios-ic-current').click();"
                "document.getElementById('ios-ic-h_ft').value = '25000'; document.getElementById('ios-reposition').click()")
        page.js("document.getElementById('ios-confirm-yes').click()")
        page.wait("window.instructor.snapshot.h_ft > 24000", what="the reposition")
        assert session.fdm["atmosphere/wind-east-fps"] == pytest.approx(20 * 1.6878, abs=0.01)   # the wind stays
        assert page.js("document.getElementById('error').textContent") == ""
    finally:
        stop.set()
        loop.join(timeout=10)
        server.stop()
        session.close()


@pytest.mark.slow
def test_rewind_repeaters_ground_track_and_the_800x600_layout_in_a_real_browser(browser):
    """Issue 24 item 6: at 800x600 nothing overflows sideways and the main controls are in view; the repeaters
    show the session's attitude, heading, Mach, g, throttle, stick and pedal; the ground track is the session's
    latitude and longitude; the rewind slider and button take the flight back to a moment and wait there."""
    from pyjsb_highalpha.apps.trainer.realtime import fly
    from pyjsb_highalpha.apps.trainer.session import TrainerSession

    session = TrainerSession("td01_spin_correct_recovery")
    stop = threading.Event()
    loop = threading.Thread(target=fly, args=(session,), kwargs={"stop": stop}, daemon=True)
    server = InstructorServer(session, 0).start()
    loop.start()
    page = browser
    try:
        page.call("Emulation.setDeviceMetricsOverride", width=800, height=600, deviceScaleFactor=1, mobile=False)
        page.call("Page.navigate", url=server.url)
        page.wait("window.instructor && window.instructor.polls >= 3 && window.groundTrack.t.length > 10",
                  what="the page polling the server")
        # --- the layout at 800x600: no horizontal overflow, the main controls in view
        width = page.js("[document.documentElement.scrollWidth, document.documentElement.clientWidth, "
                        "window.innerWidth, window.innerHeight]")
        assert width[2:] == [800, 600] and width[0] <= width[1] <= 800, width
        boxes = page.js("Object.fromEntries(['freeze', 'resume', 'reset', 'flight-select', 'load', 'rewind-time', "
                        "'rewind', 'regime', 'guidance'].map(id => { const r = document.getElementById(id)"
                        ".getBoundingClientRect(); return [id, [r.left, r.top, r.right, r.bottom]]; }))")
        for name, (left, top, right, bottom) in boxes.items():
            assert 0 <= left < right <= 800 and 0 <= top < bottom <= 600, (name, left, top, right, bottom)
        overflow = page.js("Array.from(document.querySelectorAll('body *')).filter(e => "
                           "e.getBoundingClientRect().right > 800.5).map(e => e.id || e.tagName)")
        assert overflow == []
        # --- the repeaters: the session's values, frozen so that they hold still
        page.wait("window.instructor.snapshot.t_s > 3.5", what="3.5 s of flight")
        page.js("document.getElementById('freeze').click()")
        page.wait("window.instructor.snapshot.frozen === true", what="the freeze")
        snap = session.snapshot()
        page.wait(f"window.instructor.snapshot.t_s === {snap['t_s']!r}", what="the page to show the frozen state")
        shown = page.js("window.repeaters")
        assert shown["rep-phi"] == f"{snap['phi_deg']:.1f}°" and shown["rep-theta"] == f"{snap['theta_deg']:.1f}°"
        assert shown["rep-heading"] == f"{snap['heading_deg']:.0f}°" and shown["rep-mach"] == f"{snap['mach']:.2f}"
        assert shown["rep-g"] == f"{snap['nz_g']:.2f}" and shown["rep-throttle"] == f"{100 * snap['throttle']:.0f} %"
        assert shown["rep-stick-pitch"] == f"{snap['stick_pitch_mm']:.0f} mm"
        assert shown["rep-pedal"] == f"{snap['pedal_mm']:.0f} mm"
        assert page.js("document.getElementById('rep-mach').textContent") == shown["rep-mach"]
        assert 0.2 < snap["mach"] < 0.6 and 0.0 <= snap["heading_deg"] < 360.0
        # --- the ground track: the session's latitude and longitude, drawn
        track = page.js("window.groundTrack")
        hist = session.history()
        by_t = {round(t, 9): i for i, t in enumerate(hist["t_s"])}
        common = [(t, la, lo) for t, la, lo in zip(track["t"], track["lat"], track["lon"]) if round(t, 9) in by_t]
        assert len(common) > 20 and track["t"] == sorted(track["t"])
        for t, la, lo in common:
            i = by_t[round(t, 9)]
            assert la == hist["lat_deg"][i] and lo == hist["lon_deg"][i]
        drawn = page.js("(() => { const c = document.getElementById('ground-track'), d = c.getContext('2d')"
                        ".getImageData(0, 0, c.width, c.height).data; let n = 0;"
                        "for (let i = 0; i < d.length; i += 4) if (d[i + 2] - d[i] > 50) n++; return n; })()")
        assert drawn > 10                                       # the track's (blue) line
        # --- rewind: the slider's window is the session's; the flight goes back to 2 s and waits there
        lo, hi = session.rewind_window()
        assert page.js("[Number(document.getElementById('rewind-time').min), "
                       "Number(document.getElementById('rewind-time').max)]") == pytest.approx([lo, hi])
        page.js("const r = document.getElementById('rewind-time'); r.value = '2'; r.dispatchEvent(new Event('input'))")
        assert page.js("document.getElementById('rewind-to').textContent") == "2.0"
        page.js("document.getElementById('rewind').click()")
        page.wait("window.instructor.snapshot.rewinds === 1 && window.instructor.snapshot.t_s < 2.01",
                  what="the page to see the rewind")
        assert session.t_s == pytest.approx(2.0, abs=1e-9) and session.frozen
        page.wait("window.charts.alpha_deg.t.length > 0 && Math.max(...window.charts.alpha_deg.t) <= 2.0 + 1e-9 "
                  "&& window.groundTrack.t.length > 0 && Math.max(...window.groundTrack.t) <= 2.0 + 1e-9",
                  what="the charts and the track to end at the rewound moment")
        page.js("document.getElementById('resume').click()")
        page.wait("window.instructor.snapshot.t_s > 2.6 && window.instructor.snapshot.frozen === false",
                  what="the flight to go on from there")
        # --- replay: from 2 s again to the moment asked for, then frozen there
        t_asked = session.t_s
        page.js("{ const r = document.getElementById('rewind-time'); r.value = '2'; r.dispatchEvent(new Event('input'));"
                "document.getElementById('replay').click(); }")
        page.wait("window.instructor.snapshot.replaying === true", what="the replay to start")
        assert page.js("document.getElementById('replay').disabled") is True
        page.wait("window.instructor.snapshot.replaying === false && window.instructor.snapshot.frozen === true",
                  what="the replay to end")
        assert session.replays == 1 and session.frozen
        assert t_asked - 0.05 <= session.t_s <= t_asked + 0.5     # back at (about) the moment it was asked for
    finally:
        stop.set()
        loop.join(timeout=10)
        server.stop()
        session.close()

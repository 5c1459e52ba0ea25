"""Paper-style figures: files written, panels and labels, coordinates, CLI errors."""
from __future__ import annotations

import math

import numpy as np
import pytest

from pyjsb_highalpha.cli import main
from pyjsb_highalpha.core.errors import InputError
from pyjsb_highalpha.io.plots._all import (LAYOUTS, geodetic_to_local_ft, plot_compare, plot_time_history,
                                      plot_trajectory_3d, required_columns)

CORE = ["simulation/sim-time-sec", "aero/alpha-deg", "aero/beta-deg", "velocities/p-rad_sec",
        "velocities/q-rad_sec", "velocities/r-rad_sec", "velocities/vt-fps", "position/h-sl-ft",
        "attitude/phi-deg", "attitude/theta-deg", "attitude/psi-deg", "position/lat-geod-deg",
        "position/long-gc-deg", "accelerations/n-pilot-z-norm", "fcs/elevator-pos-deg",
        "fcs/aileron-pos-deg", "fcs/rudder-pos-deg", "fcs/throttle-cmd-norm"]


def history(n=401, t_end=40.0, spin_rate=math.radians(60.0)):
    t = np.linspace(0.0, t_end, n)
    d = {c: np.zeros(n) for c in CORE}
    d["simulation/sim-time-sec"] = t
    d["aero/alpha-deg"] = 10 + 50 * np.clip(np.sin(np.pi * t / t_end), 0, None)
    d["velocities/r-rad_sec"] = np.full(n, spin_rate)
    d["velocities/q-rad_sec"] = 0.1 * np.sin(t)
    d["velocities/vt-fps"] = 300 - 2 * t
    d["position/h-sl-ft"] = 15000 - 150 * t
    d["attitude/psi-deg"] = np.mod(np.degrees(spin_rate) * t, 360.0)
    d["position/lat-geod-deg"] = 45.0 + 1e-4 * t
    d["position/long-gc-deg"] = 10.0 + 1e-4 * np.sin(t)
    d["accelerations/n-pilot-z-norm"] = -np.ones(n)
    d["fcs/elevator-pos-deg"] = 25 * np.sign(np.sin(t))
    return d


def write_csv(path, d):
    names = list(d)
    np.savetxt(path, np.column_stack([d[k] for k in names]), delimiter=",", header=",".join(names),
               comments="", fmt="%.10g")
    return path


@pytest.mark.parametrize("layout", ["paper", "compact", "compare"])
def test_time_history_layouts(tmp_path, layout):
    out = tmp_path / f"{layout}.png"
    fig = plot_time_history(history(), layout=layout, out=out, title="test")
    rows, cols, panels = LAYOUTS[layout]
    assert len(fig.axes) == len(panels) == rows * cols
    assert [ax.get_ylabel() for ax in fig.axes] == [p.ylabel for p in panels]
    assert all(ax.get_xlabel() == "t, s" for ax in fig.axes[-cols:])
    assert out.is_file() and out.stat().st_size > 20000
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_paper_panels_show_degrees_and_unwrapped_heading():
    d = history()
    fig = plot_time_history(d, layout="paper")
    by_label = {ax.get_ylabel(): ax for ax in fig.axes}
    assert set(by_label) >= {r"$\alpha$, deg", "r, deg/s", r"$\psi$, deg", "controls, deg", "load factor, g"}
    r_line = by_label["r, deg/s"].get_lines()[0]
    np.testing.assert_allclose(r_line.get_ydata(), 60.0)                     # rad/s -> deg/s
    psi = by_label[r"$\psi$, deg"].get_lines()[0].get_ydata()
    assert psi[-1] == pytest.approx(60.0 * 40.0, rel=1e-9)                   # 6.67 turns, unwrapped
    assert len(by_label["controls, deg"].get_lines()) == 3
    # optional nx, ny absent: only nz plotted
    assert [l.get_label() for l in by_label["load factor, g"].get_lines()] == ["$n_z$"]


def test_sprs_intervals_are_shaded_and_explained():
    d = history()
    mode = np.zeros_like(d["simulation/sim-time-sec"])
    mode[100:200] = 3
    d["systems/sprs/mode"] = mode
    fig = plot_time_history(d, layout="compact")
    assert len(fig.axes[0].patches) == 1                                    # one shaded interval
    assert [t.get_text() for t in fig.legends[0].get_texts()] == ["SPRS recovery (mode 1-4)"]


def test_compare_overlays_one_line_per_run(tmp_path):
    a, b = history(), history(spin_rate=math.radians(30.0))
    fig = plot_compare([a, b], tmp_path / "cmp.png", labels=["with rocking", "without"])
    assert all(len(ax.get_lines()) == 2 for ax in fig.axes)
    assert [t.get_text() for t in fig.axes[0].get_legend().get_texts()] == ["with rocking", "without"]
    with pytest.raises(InputError, match="1 labels for 2 runs"):
        plot_compare([a, b], labels=["one"])


def test_trajectory_3d(tmp_path):
    out = tmp_path / "traj.png"
    fig = plot_trajectory_3d(history(), out, markers_every_s=10.0)
    ax = fig.axes[0]
    assert ax.name == "3d"
    assert (ax.get_xlabel(), ax.get_ylabel(), ax.get_zlabel()) == ("east, ft", "north, ft", "altitude, ft")
    assert sorted(t.get_text().strip() for t in ax.texts) == ["0 s", "10 s", "20 s", "30 s", "40 s"]
    assert out.is_file() and out.stat().st_size > 20000
    with pytest.raises(InputError, match="markers_every_s"):
        plot_trajectory_3d(history(), markers_every_s=0.0)


def test_geodetic_to_local_ft():
    # equator: 1 deg of longitude is a * pi / 180 (WGS-84 a = 6378137 m)
    n, e, u = geodetic_to_local_ft([0.0, 0.0], [0.0, 1.0], [0.0, 0.0])
    assert e[1] == pytest.approx(6378137.0 / 0.3048 * math.pi / 180.0, rel=1e-12) and n[1] == 0.0
    # one minute of latitude at 45 deg: the meridian radius of curvature there (about 6076 ft)
    n, e, u = geodetic_to_local_ft([45.0, 45.0 + 1 / 60], [7.0, 7.0], [1000.0, 500.0])
    a, e2 = 6378137.0 / 0.3048, 6.69437999014e-3
    m = a * (1 - e2) / (1 - e2 * 0.5) ** 1.5
    assert n[1] == pytest.approx((m + 1000.0) * math.radians(1 / 60), rel=1e-12)
    assert 6070 < n[1] < 6080 and e[1] == 0.0 and list(u) == [1000.0, 500.0]
    # crossing the antimeridian stays local
    n, e, u = geodetic_to_local_ft([0.0, 0.0], [179.9999, -179.9999], [0.0, 0.0])
    assert 0 < e[1] < 100


def test_cli_writes_figures(tmp_path, capsys):
    csv = write_csv(tmp_path / "run.csv", history())
    csv2 = write_csv(tmp_path / "run2.csv", history(spin_rate=0.2))
    for layout in ("paper", "trajectory"):
        out = tmp_path / f"cli-{layout}.png"
        assert main(["plot", str(csv), "--layout", layout, "--out", str(out)]) == 0
        assert out.is_file() and out.stat().st_size > 20000
    assert main(["plot", str(csv), str(csv2), "--layout", "compare", "--labels", "a", "b"]) == 0
    assert (tmp_path / "run.compare.png").is_file()


def test_cli_error_for_csv_missing_columns(tmp_path, capsys):
    d = history()
    del d["aero/beta-deg"], d["fcs/rudder-pos-deg"]
    csv = write_csv(tmp_path / "short.csv", d)
    assert main(["plot", str(csv), "--layout", "paper", "--out", str(tmp_path / "x.png")]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1
    assert "short.csv: missing columns: aero/beta-deg, fcs/rudder-pos-deg" in err
    assert not (tmp_path / "x.png").exists()
    d = history()
    del d["position/lat-geod-deg"]
    csv = write_csv(tmp_path / "nolat.csv", d)
    assert main(["plot", str(csv), "--layout", "trajectory"]) == 2
    assert "missing columns: position/lat-geod-deg" in capsys.readouterr().err


def test_required_columns_and_unknown_layout():
    assert required_columns("trajectory")[1:] == ["position/lat-geod-deg", "position/long-gc-deg",
                                                  "position/h-sl-ft"]
    assert set(required_columns("paper")) <= set(CORE)
    with pytest.raises(InputError, match="unknown plot layout 'fancy'"):
        plot_time_history(history(), layout="fancy")

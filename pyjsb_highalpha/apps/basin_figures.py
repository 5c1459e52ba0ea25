"""Reproduce figures of the regions of attraction: the built-in basin maps of :mod:`pyjsb_highalpha.batch.basins`.

* ``basins-deep-stall`` -- :func:`basins_deep_stall`: the deep-stall lock-in
  region of f16ha at aft cg with the tail at full nose-down
  (``basins_deep_stall``: initial alpha x initial pitch rate);
* ``basins-spin`` -- :func:`basins_spin`: the flat-spin regions under full
  anti-spin controls with a strong yaw asymmetry (``basins_spin``: initial
  alpha x initial yaw rate).

Each writes ``<id>.png`` (the map, with the mean final state of each
attractor marked), ``<id>.md`` (caption with the measured numbers),
``<id>-cells.csv`` (one row per cell) and the batch results folder
``<id>-study/`` (regenerated), and returns a
:class:`~pyjsb_highalpha.apps.reproduce.FigureOutput`.  Registered in
:mod:`pyjsb_highalpha.apps.reproduce` (kind ``function``).
"""
from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np

from pyjsb_highalpha.apps._figures import figure_doc, finish
from pyjsb_highalpha.core.progress import STDERR

__all__ = ["basins_deep_stall", "basins_spin", "basin_figure"]


def _extent(m, label: str) -> str:
    """Range of the x axis values of the cells labelled ``label`` (text)."""
    sel = m.labels == label
    if not sel.any():
        return "none"
    xs = np.asarray(m.x.values)[sel.any(axis=0)]
    ys = np.asarray(m.y.values)[sel.any(axis=1)]
    return (f"{m.x.name}0 {xs.min():.3g} to {xs.max():.3g} {m.x.unit}, {m.y.name}0 {ys.min():.3g} to "
            f"{ys.max():.3g} {m.y.unit}")


def basin_figure(spec, out_dir, basin: str, *, runner=None, progress=STDERR, root=None, echo=None, executor=None):
    """Fly a built-in basin map and write its figure, caption and table.

    Parameters
    ----------
    spec : pyjsb_highalpha.apps.reproduce.FigureSpec
        The figure (id, title).
    out_dir : pathlib.Path
        Output folder.
    basin : str
        Built-in basin slice (:func:`pyjsb_highalpha.batch.basins.builtin_basins`) or a spec file.
    runner : callable, optional
        The reproduce runner of script figures; given (tests), the cases run serially in this process.
    progress : file or None
        Progress stream.
    root : path-like, optional
        JSBSim root (default: the package's, resolved by each worker).
    echo : file, optional
        Where to print the cells per attractor.
    executor : Executor, optional
        Where the cases run (:func:`pyjsb_highalpha.batch.executors.make_executor`; default: local
        processes, one per core; serial with ``runner``).

    Returns
    -------
    pyjsb_highalpha.apps.reproduce.FigureOutput
    """
    from pyjsb_highalpha.batch.basins import run_basin
    from pyjsb_highalpha.batch.executors import LocalExecutor, SerialExecutor

    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    work = out_dir / f"{spec.id}-study"
    if work.exists():
        shutil.rmtree(work)
    if executor is None:
        executor = SerialExecutor() if runner is not None else LocalExecutor()
    m = run_basin(basin, work, executor=executor, progress=progress, root=root)
    df = m.to_pandas()
    points = []
    for lab in ("deep stall", "left spin", "right spin"):
        sub = df[df["attractor"] == lab]
        if len(sub):
            col = {"alpha": "basin_alpha_deg", "q": "basin_q_rad_s", "r": "basin_r_rad_s",
                   "p": "basin_p_rad_s", "V": "basin_speed_fps"}
            cx, cy = col.get(m.x.name), col.get(m.y.name)
            if cx and cy:
                points.append((float(sub[cx].mean()), float(sub[cy].mean()), lab))
    image = out_dir / f"{spec.id}.png"            # stars: the mean final state of each departed attractor
    fig = m.plot(image, title=spec.title, points=points)
    csv = m.to_csv(out_dir / f"{spec.id}-cells.csv")
    counts = m.counts()
    sr = m.study_result
    n = m.labels.size
    parts = []
    for lab in ("deep stall", "left spin", "right spin", "cycle"):
        if lab in counts:
            sub = df[df["attractor"] == lab]
            parts.append(f"{lab}: {counts[lab]} of {n} cells ({_extent(m, lab)}; mean final alpha "
                         f"{sub['basin_alpha_deg'].mean():.1f} deg, mean r {sub['basin_r_rad_s'].mean():+.2f} rad/s, "
                         f"mean airspeed {sub['basin_speed_fps'].mean():.0f} ft/s)")
    rel = df["basin_release_s"].astype(float)
    s = m.spec
    caption = (f"Regions of attraction of {s.aircraft or s.script} ({s.name}): {len(m.x.values)} x "
               f"{len(m.y.values)} initial conditions ({m.x.label} x {m.y.label}), each flown {s.until:g} s with "
               f"the hooks on and classified over its last {s.window_s:g} s. Cells per attractor: "
               + ", ".join(f"{a} {c}" for a, c in counts.items()) + ". " + "; ".join(parts)
               + (f". Released (recovery protocol) in {int(np.isfinite(rel).sum())} cells." if s.release else ".")
               + (" Stars: the mean final state (window means of the axes' quantities) of the cells ending in each "
                  "departed attractor." if points else "")
               + f" Wall time {sr.wall_s:.1f} s on {sr.executor}.")
    table = "| attractor | cells |\n|---|---|\n" + "\n".join(f"| {a} | {c} |" for a, c in counts.items())
    if echo is not None:
        print(table, file=echo)
    details = f"{table}\n\nBasin spec: `{basin}` ({s.spec_hash()}); {sr.failed} case(s) failed; {sr.summary()}."
    return finish(spec, out_dir, image, caption, details=details, csv_files=[csv], figures=[fig])


_FIGURE_DOC = """Figure ``{fig_id}``: {what} (built-in slice ``{basin}``).

    %(figure_parameters)s
    executor : Executor or str, optional
        Where the cases run (:func:`~pyjsb_highalpha.batch.executors.make_executor`; default: local
        processes, one per core; serial with ``runner``).
    """


def _builtin_basin_figure(fig_id: str, basin: str, what: str):
    """The reproduce function of figure ``fig_id``: :func:`basin_figure` of the built-in slice ``basin``."""

    def make(spec, out_dir, *, runner=None, progress=STDERR, root=None, echo=None, executor=None):
        return basin_figure(spec, out_dir, basin, runner=runner, progress=progress, root=root, echo=echo,
                            executor=executor)

    make.__name__ = make.__qualname__ = basin
    make.__doc__ = _FIGURE_DOC.format(fig_id=fig_id, what=what, basin=basin)
    return figure_doc(runner="Given (tests): the cases run serially.", progress="Progress stream.",
                      echo="Where to print the cells per attractor.")(make)


basins_deep_stall = _builtin_basin_figure("basins-deep-stall", "basins_deep_stall", "the deep-stall lock-in region")
basins_spin = _builtin_basin_figure("basins-spin", "basins_spin", "flat-spin regions under anti-spin controls")

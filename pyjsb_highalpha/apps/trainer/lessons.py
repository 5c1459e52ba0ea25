"""Lesson plans: a TOML lesson (scenario, briefing, tasks, graded criteria) and its live grader.

A lesson file (``scripts/lessons/NAME.toml``, beside the scripts it flies,
found under the same JSBSim root) names a scenario (a script, a training
flight or an aircraft, as ``pyjsb-highalpha fly`` takes), a briefing, and
tasks, each with the criteria it is graded on::

    title = "Deep-stall recovery by rocking"
    scenario = "td10_deep_stall_rocking"
    end_s = 60.0                          # the grading ends here (default: the script's end)
    briefing = '''Aft cg, the limiter pushes too late: ...'''

    [[task]]
    text = "From 25 s, rock the aircraft out of the deep stall"

    [[task.criterion]]
    within_s = 30.0                       # recover within 30 s ...
    from_s = 25.0                         # ... of the recovery action at 25 s

    [[task.criterion]]
    max_altitude_loss_ft = 12000.0

Each criterion has exactly one *measure* key (its number carries the unit
in its name, :data:`CRITERIA`), an optional window ``from_s`` / ``until_s``
(simulation time of the scenario, s; default the whole lesson) and an
optional ``text`` (what the station shows; default made from the measure):

* ``within_s``: passes when the normal band
  (:class:`~pyjsb_highalpha.analysis.metrics.NormalBand`, held 2 s) is
  entered within ``within_s`` of ``from_s``; fails when it is not, at that moment;
* ``max_nz_g`` / ``min_nz_g``: the load factor at the cg (``accelerations/Nz``)
  never above / below the limit; fails the frame it is exceeded, passes at the window's end;
* ``max_alpha_deg``: alpha never above (as ``max_nz_g``);
* ``reach_alpha_deg``: passes the frame alpha reaches it; fails at the window's end;
* ``max_bank_deg``: abs(bank) never above;
* ``min_altitude_ft``: altitude never below;
* ``max_altitude_loss_ft``: altitude lost below the altitude at the window's start never above.

"Recovered" is the package's one definition (:mod:`pyjsb_highalpha.core.criteria`,
:func:`~pyjsb_highalpha.core.criteria.time_to_recover`): the first entry at or
after the reference time into the normal band that is then held; the grader
computes it sample by sample, so the station shows each criterion's state
(``pending``, ``passed``, ``failed``, with the measured value) while the
pilot flies.

:class:`LessonGrader` takes one sample per frame (:meth:`LessonGrader.update`)
of the quantities :data:`QUANTITIES` (declared properties: the session binds
their nodes once); :func:`grade_table` grades a recorded time history with
the same code.

>>> lesson = Lesson.from_dict({"title": "demo", "scenario": "cobra",
...                            "task": [{"text": "pull", "criterion": [{"reach_alpha_deg": 60.0}]}]})
>>> g = LessonGrader(lesson, end_s=10.0)
>>> g.update(0.0, [10.0, 0.0, 0.0, 0.0, 1500.0, 1.0, 0.0]).result
'in progress'
>>> g.update(3.0, [65.0, 0.0, 0.0, 0.0, 1500.0, 1.0, 0.0]).result
'passed'
"""
from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from pathlib import Path

from pyjsb_highalpha.analysis.metrics import NormalBand
from pyjsb_highalpha.core.errors import InputError
from pyjsb_highalpha.core.properties import CORE
from pyjsb_highalpha.core.tomlio import read_toml

__all__ = ["Lesson", "Task", "Criterion", "LessonGrader", "CRITERIA", "QUANTITIES", "LESSONS_DIR",
           "load_lesson", "lesson_names", "grade_table", "PENDING", "PASSED", "FAILED"]

#: folder of the shipped lessons, relative to the JSBSim root
LESSONS_DIR = Path("scripts") / "lessons"
#: the quantities a grader samples every frame, in this order (declared properties)
QUANTITIES = (CORE.ALPHA_DEG, CORE.P, CORE.Q, CORE.R, CORE.H, CORE.NZ_CG, CORE.PHI)
_ALPHA, _P, _Q, _R, _H, _NZ, _PHI = range(len(QUANTITIES))

#: a criterion not decided yet
PENDING = "pending"
#: a criterion met
PASSED = "passed"
#: a criterion missed
FAILED = "failed"

#: measure key -> (sense, quantity, unit, default text format).  Senses: ``max`` (the quantity never above
#: the limit), ``min`` (never below), ``reach`` (reaches the limit), ``recover`` (recovered within the limit)
CRITERIA: dict[str, tuple[str, str, str, str]] = {
    "within_s": ("recover", "time to recover", "s", "recover within {limit:g} s of {from_s:g} s"),
    "max_nz_g": ("max", "nz", "g", "no more than {limit:g} g"),
    "min_nz_g": ("min", "nz", "g", "no less than {limit:g} g"),
    "max_alpha_deg": ("max", "alpha", "deg", "alpha never above {limit:g} deg"),
    "reach_alpha_deg": ("reach", "alpha", "deg", "reach alpha {limit:g} deg"),
    "max_bank_deg": ("max", "bank", "deg", "bank never beyond {limit:g} deg"),
    "min_altitude_ft": ("min", "altitude", "ft", "stay above {limit:,.0f} ft"),
    "max_altitude_loss_ft": ("max", "altitude loss", "ft", "lose no more than {limit:,.0f} ft"),
}
_WINDOW_KEYS = ("from_s", "until_s", "text", "hold_s")
_EPS = 1e-9


@dataclass(frozen=True)
class Criterion:
    """One graded criterion of a task.

    Attributes
    ----------
    key : str
        Its measure, one of :data:`CRITERIA` (``"within_s"``, ``"max_nz_g"``...).
    limit : float
        The threshold, in the unit the key names (s, g, deg, ft).
    text : str
        What the station and the summary show.
    from_s : float
        Start of its window (and the reference time of ``within_s``), s of simulation time.
    until_s : float or None
        End of its window, s (``None``: the lesson's end).
    hold_s : float
        ``within_s`` only: how long the normal band must hold, s.
    """

    key: str
    limit: float
    text: str
    from_s: float = 0.0
    until_s: float | None = None
    hold_s: float = NormalBand.hold_s

    @property
    def sense(self) -> str:
        """``"max"``, ``"min"``, ``"reach"`` or ``"recover"``."""
        return CRITERIA[self.key][0]

    @property
    def unit(self) -> str:
        """Unit of the limit and the measured value (``"s"``, ``"g"``, ``"deg"``, ``"ft"``)."""
        return CRITERIA[self.key][2]


@dataclass(frozen=True)
class Task:
    """A task of the lesson: what the pilot is asked to do, and the criteria that grade it.

    Attributes
    ----------
    text : str
        The task as briefed.
    criteria : tuple of Criterion
        What grades it.
    """

    text: str
    criteria: tuple[Criterion, ...] = ()


@dataclass(frozen=True)
class Lesson:
    """A lesson plan (read from TOML by :func:`load_lesson`).

    Attributes
    ----------
    name : str
        The lesson's name (its file's stem).
    title : str
        What the station shows.
    scenario : str
        What it flies: a script, a training flight or an aircraft (as ``pyjsb-highalpha fly`` takes).
    briefing : str
        Paragraphs separated by a blank line (the lines of a paragraph are joined).
    tasks : tuple of Task
        The tasks, in order.
    end_s : float or None
        Simulation time at which grading ends, s (``None``: the scenario script's end).
    source : str
        The file it was read from ('' when made in Python).
    """

    name: str
    title: str
    scenario: str
    briefing: str = ""
    tasks: tuple[Task, ...] = ()
    end_s: float | None = None
    source: str = ""

    @property
    def criteria(self) -> list[Criterion]:
        """Every criterion, task by task."""
        return [c for t in self.tasks for c in t.criteria]

    @classmethod
    def from_dict(cls, data: dict, *, name: str = "lesson", source: str = "") -> "Lesson":
        """Check and build a lesson from its TOML tables.

        Parameters
        ----------
        data : dict
            The parsed file.
        name : str
            The lesson's name.
        source : str
            The file (named in the messages).

        Returns
        -------
        Lesson

        Raises
        ------
        InputError
            One line naming the file and the key: an unknown or missing key, a
            wrong type, a criterion without exactly one measure, a limit out of range.
        """
        where = source or name

        def bad(key, msg):
            return InputError(f"{where}: {key}: {msg}", parameter="lesson", value=source or name)

        known = {"title", "scenario", "briefing", "end_s", "task"}
        for k in data:
            if k not in known:
                raise bad(k, f"unknown key (known: {', '.join(sorted(known))})")
        for k in ("title", "scenario"):
            if not isinstance(data.get(k), str) or not data[k].strip():
                raise bad(k, "missing or not a non-empty string")
        briefing = data.get("briefing", "")
        if not isinstance(briefing, str):
            raise bad("briefing", "not a string")
        end_s = _number(data, "end_s", bad, positive=True)
        tasks_raw = data.get("task", [])
        if not isinstance(tasks_raw, list) or not tasks_raw or not all(isinstance(t, dict) for t in tasks_raw):
            raise bad("task", "expected at least one [[task]] table")
        tasks = []
        for i, traw in enumerate(tasks_raw, 1):
            tk = f"task[{i}]"
            for k in traw:
                if k not in ("text", "criterion"):
                    raise bad(f"{tk}.{k}", "unknown key (known: criterion, text)")
            if not isinstance(traw.get("text"), str) or not traw["text"].strip():
                raise bad(f"{tk}.text", "missing or not a non-empty string")
            craw = traw.get("criterion", [])
            if not isinstance(craw, list) or not all(isinstance(c, dict) for c in craw):
                raise bad(f"{tk}.criterion", "expected [[task.criterion]] tables")
            crits = []
            for j, c in enumerate(craw, 1):
                ck = f"{tk}.criterion[{j}]"
                for k in c:
                    if k not in CRITERIA and k not in _WINDOW_KEYS:
                        raise bad(f"{ck}.{k}", f"unknown key (measures: {', '.join(CRITERIA)}; "
                                               f"also {', '.join(_WINDOW_KEYS)})")
                measures = [k for k in c if k in CRITERIA]
                if len(measures) != 1:
                    raise bad(ck, f"expected exactly one measure key ({', '.join(CRITERIA)}), got "
                                  f"{', '.join(measures) or 'none'}")
                key = measures[0]
                limit = _number(c, key, bad, prefix=ck + ".")
                sense = CRITERIA[key][0]
                if key in ("within_s", "max_altitude_loss_ft") and limit <= 0:
                    raise bad(f"{ck}.{key}", f"{limit:g} must be > 0")
                from_s = _number(c, "from_s", bad, prefix=ck + ".", default=0.0)
                if from_s < 0:
                    raise bad(f"{ck}.from_s", f"{from_s:g} must be >= 0")
                until_s = _number(c, "until_s", bad, prefix=ck + ".")
                if until_s is not None and until_s <= from_s:
                    raise bad(f"{ck}.until_s", f"{until_s:g} must be after from_s = {from_s:g}")
                hold_s = _number(c, "hold_s", bad, prefix=ck + ".", default=NormalBand.hold_s)
                if "hold_s" in c and sense != "recover":
                    raise bad(f"{ck}.hold_s", "only a within_s criterion has a hold time")
                if hold_s < 0:
                    raise bad(f"{ck}.hold_s", f"{hold_s:g} must be >= 0")
                text = c.get("text", CRITERIA[key][3].format(limit=limit, from_s=from_s))
                if not isinstance(text, str) or not text.strip():
                    raise bad(f"{ck}.text", "not a non-empty string")
                crits.append(Criterion(key, limit, text.strip(), from_s, until_s, hold_s))
            if not crits:
                raise bad(f"{tk}.criterion", "a task needs at least one [[task.criterion]]")
            tasks.append(Task(" ".join(traw["text"].split()), tuple(crits)))
        paragraphs = [" ".join(par.split()) for par in re.split(r"\n\s*\n", briefing.strip())]
        return cls(name=name, title=data["title"].strip(), scenario=data["scenario"].strip(),
                   briefing="\n\n".join(par for par in paragraphs if par), tasks=tuple(tasks), end_s=end_s,
                   source=source)


def _number(table, key, bad, *, prefix="", default=None, positive=False):
    if key not in table:
        return default
    v = table[key]
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
        raise bad(prefix + key, f"{v!r} is not a finite number")
    if positive and v <= 0:
        raise bad(prefix + key, f"{v:g} must be > 0")
    return float(v)


def lesson_names(root=None) -> list[str]:
    """Names of the lessons shipped under the JSBSim root (``scripts/lessons/*.toml`` stems).

    Parameters
    ----------
    root : path-like, optional
        JSBSim root (default: the package's).

    Returns
    -------
    list of str
    """
    from pyjsb_highalpha.core.paths import resolve_root

    folder = resolve_root(root) / LESSONS_DIR
    return sorted(p.stem for p in folder.glob("*.toml")) if folder.is_dir() else []


def _scenario_exists(root: Path, scenario: str) -> bool:
    """The trainer's targets (:class:`~pyjsb_highalpha.apps.trainer.session.TrainerSession`): a script
    path or name, a training flight, an aircraft."""
    p = Path(scenario)
    if p.suffix == ".xml" and (p.is_file() or (root / p).is_file()):
        return True
    return any(c.is_file() for c in (root / "scripts" / "training" / f"{scenario}.xml",
                                     root / "scripts" / f"{scenario}.xml",
                                     root / "aircraft" / scenario / f"{scenario}.xml"))


def load_lesson(spec, root=None) -> Lesson:
    """Read and check a lesson: a ``.toml`` path, or the name of a shipped lesson (:func:`lesson_names`).

    Parameters
    ----------
    spec : str or path-like
        ``deep_stall_rocking``, or ``my_lessons/spin.toml``.
    root : path-like, optional
        JSBSim root the lesson's scenario is looked up in (default: the package's).

    Returns
    -------
    Lesson

    Raises
    ------
    InputError
        No such lesson, a file that is not TOML, a bad key (one line naming the
        file and the key), or a scenario that is neither a script, a training
        flight nor an aircraft under ``root``.
    """
    from pyjsb_highalpha.core.paths import resolve_root

    root = resolve_root(root)
    text = str(spec)
    path = Path(text)
    if path.suffix != ".toml":
        cand = root / LESSONS_DIR / f"{text}.toml"
        if not cand.is_file():
            raise InputError(f"lesson {text!r}: no such lesson under {root / LESSONS_DIR} "
                             f"(lessons: {', '.join(lesson_names(root)) or 'none'}; or give a .toml file)",
                             parameter="lesson", value=text)
        path = cand
    lesson = Lesson.from_dict(read_toml(path), name=path.stem, source=str(path))
    if not _scenario_exists(root, lesson.scenario):
        raise InputError(f"{path}: scenario: {lesson.scenario!r} is neither a script, a training flight nor an "
                         f"aircraft under {root}", parameter="lesson", value=str(path))
    return lesson


# --------------------------------------------------------------------------- the grader
@dataclass
class _Live:
    """The running state of one criterion."""

    crit: Criterion
    state: str = PENDING
    value: float = math.nan        # the measured value shown: peak, lowest, time to recover, time elapsed
    at_s: float = math.nan         # when it was decided, s
    run: float | None = None       # within_s: start of the current normal-band run, s
    h_start: float | None = None   # max_altitude_loss_ft: the altitude at the window's first sample, ft
    seen: bool = False             # a sample fell in the window


@dataclass
class LessonGrader:
    """Grade a lesson sample by sample (live on the station, or over a recording with :func:`grade_table`).

    Parameters
    ----------
    lesson : Lesson
        The lesson graded.
    end_s : float
        Simulation time at which the lesson ends, s (pending criteria are then decided).
    tol_s : float
        Time tolerance of the end, s (half a frame: the last frame's time is the grid's, not exact).

    Attributes
    ----------
    ended : str
        '' while grading; ``"end"`` once the lesson's end was reached, ``"stopped"`` when the flight ended earlier.
    t_s : float
        Time of the last sample, s.
    decided : list of tuple
        ``(time s, criterion text, state, measured)`` of each criterion decided, in order (the session
        prints them as notices and empties the list).
    """

    lesson: Lesson
    end_s: float
    tol_s: float = 1e-6
    ended: str = ""
    t_s: float = math.nan
    decided: list = field(default_factory=list, repr=False)
    _live: list = field(default_factory=list, repr=False)

    def __post_init__(self):
        if not (isinstance(self.end_s, (int, float)) and math.isfinite(self.end_s)):
            raise InputError(f"lesson {self.lesson.name}: end_s = {self.end_s!r}: give the lesson an end_s "
                             "(its scenario has no end)", parameter="lesson", value=self.lesson.name)
        self._live = [_Live(c) for c in self.lesson.criteria]
        self._told: set = set()
        self._band = NormalBand()

    # ------------------------------------------------------------------ per frame
    def update(self, t: float, values) -> "LessonGrader":
        """Take one sample.

        Parameters
        ----------
        t : float
            Simulation time, s (increasing).
        values : sequence of float
            The quantities of :data:`QUANTITIES` at ``t``, in their declared
            units (alpha deg, p q r rad/s, altitude ft, Nz g, bank deg).

        Returns
        -------
        LessonGrader
            ``self``.
        """
        if self.ended:
            return self
        self.t_s = t
        nb = self._band
        a, p, q, r = values[_ALPHA], values[_P], values[_Q], values[_R]
        in_band = (nb.alpha_min_deg <= a <= nb.alpha_max_deg and abs(p) <= nb.roll_rate_max_rad_s
                   and abs(q) <= nb.pitch_rate_max_rad_s and abs(r) <= nb.yaw_rate_max_rad_s)
        for lv in self._live:
            c = lv.crit
            if t < c.from_s - _EPS:
                continue
            if c.until_s is not None and t > c.until_s + self.tol_s:
                if lv.state == PENDING:
                    self._close(lv, c.until_s)
                continue
            lv.seen = True
            sense = c.sense
            if sense == "recover":
                if lv.state != PENDING:
                    continue
                if in_band:
                    if lv.run is None:
                        lv.run = t
                else:
                    lv.run = None
                if lv.run is not None and t - lv.run >= c.hold_s - _EPS:
                    lv.value, lv.at_s = lv.run - c.from_s, t
                    lv.state = PASSED if lv.value <= c.limit + _EPS else FAILED
                elif (lv.run if lv.run is not None else t) - c.from_s > c.limit + _EPS:
                    lv.value, lv.at_s, lv.state = t - c.from_s, t, FAILED
                else:
                    lv.value = t - c.from_s           # elapsed, while pending
                continue
            x = self._quantity(lv, values)          # the window's peak (lowest) is tracked after the decision
            pending = lv.state == PENDING
            if sense == "min":
                lv.value = x if not lv.value <= x else lv.value        # nan-safe running lowest
                if pending and x < c.limit:
                    lv.state, lv.at_s = FAILED, t
            else:
                lv.value = x if not lv.value >= x else lv.value        # nan-safe running peak
                if pending and sense == "max" and x > c.limit:
                    lv.state, lv.at_s = FAILED, t
                elif pending and sense == "reach" and x >= c.limit:
                    lv.state, lv.at_s = PASSED, t
        if t >= self.end_s - self.tol_s:
            self.finish()
        self._note()
        return self

    def _note(self):
        """Append the criteria decided since the last call to :attr:`decided`."""
        for k, lv in enumerate(self._live):
            if lv.state != PENDING and k not in self._told:
                self._told.add(k)
                self.decided.append((lv.at_s, lv.crit.text, lv.state, self._detail(lv)))

    @staticmethod
    def _quantity(lv, values) -> float:
        q = CRITERIA[lv.crit.key][1]
        if q == "nz":
            return values[_NZ]
        if q == "alpha":
            return values[_ALPHA]
        if q == "bank":
            return abs(values[_PHI])
        if q == "altitude":
            return values[_H]
        h = values[_H]                          # altitude loss: below the altitude at the window's first sample
        if lv.h_start is None:
            lv.h_start = h
        return lv.h_start - h

    def _close(self, lv, at_s):
        """The window ended with the criterion pending: decide it."""
        lv.at_s = at_s
        sense = lv.crit.sense
        if sense in ("max", "min"):
            lv.state = PASSED if lv.seen else FAILED
        else:                                       # reach not reached, recovery not achieved
            lv.state = FAILED

    def finish(self) -> None:
        """The lesson's end: every pending criterion is decided (a limit never exceeded passes; a goal not
        reached, a recovery not achieved, fails)."""
        if self.ended:
            return
        for lv in self._live:
            if lv.state == PENDING:
                self._close(lv, self.end_s)
        self.ended = "end"
        self._note()

    def stop(self, t_s: float | None = None) -> None:
        """The flight ended before the lesson's end (Ctrl-C, a reset, another flight): pending criteria stay
        pending (not graded) and the result is ``"incomplete"``; at or after the end it is :meth:`finish`.

        Parameters
        ----------
        t_s : float, optional
            When the flight ended, s (default: the last sample's time).
        """
        t = self.t_s if t_s is None else t_s
        if not self.ended and math.isfinite(t) and t >= self.end_s - self.tol_s:
            self.finish()
        elif not self.ended:
            self.ended = "stopped"

    # ------------------------------------------------------------------ what it shows
    @property
    def result(self) -> str:
        """``"passed"`` (every criterion), ``"failed"`` (any), ``"in progress"``, or ``"incomplete"``
        (the flight ended before the lesson's end with criteria not graded)."""
        states = [lv.state for lv in self._live]
        if FAILED in states:
            return FAILED
        if all(s == PASSED for s in states):
            return PASSED
        return "incomplete" if self.ended == "stopped" else "in progress"

    def _detail(self, lv) -> str:
        """The measured value of a criterion, as shown (``"recovered in 26.7 s"``, ``"peak 7.51 g"``)."""
        c, v = lv.crit, lv.value
        if not math.isfinite(v):
            return "not yet" if lv.state == PENDING else "no sample in its window"
        if c.sense == "recover":
            if lv.state == PASSED or (lv.state == FAILED and lv.run is not None and lv.at_s - lv.run >= c.hold_s):
                return f"recovered in {v:.1f} s"
            return f"{v:.1f} s, not recovered" if lv.state == FAILED else f"{v:.1f} s elapsed"
        fmt = "{:,.0f}" if c.unit == "ft" else ("{:.2f}" if c.unit == "g" else "{:.1f}")
        label = "lost" if c.key == "max_altitude_loss_ft" else {"max": "peak", "min": "lowest", "reach": "peak"}[c.sense]
        return f"{label} {fmt.format(v)} {c.unit}"

    def state(self) -> dict:
        """Everything the station shows (JSON-ready).

        Returns
        -------
        dict
            ``name``, ``title``, ``scenario``, ``briefing``, ``end_s`` (s),
            ``t_s`` (s), ``result``, ``counts`` (``passed``, ``failed``,
            ``pending``) and ``tasks``: a list of ``{"text", "criteria"}``,
            each criterion ``{"id", "key", "text", "limit", "unit", "from_s",
            "until_s", "state", "value", "detail", "at_s"}`` (``id``:
            ``"t1c2"``, task 1, criterion 2; ``value`` in ``unit``; ``at_s``:
            when it was decided, s, or ``None``).
        """
        lv_iter = iter(self._live)
        tasks = []
        for i, task in enumerate(self.lesson.tasks, 1):
            crits = []
            for j, _ in enumerate(task.criteria, 1):
                lv = next(lv_iter)
                c = lv.crit
                crits.append({"id": f"t{i}c{j}", "key": c.key, "text": c.text, "limit": c.limit, "unit": c.unit,
                              "from_s": c.from_s, "until_s": c.until_s, "state": lv.state,
                              "value": lv.value if math.isfinite(lv.value) else None, "detail": self._detail(lv),
                              "at_s": lv.at_s if math.isfinite(lv.at_s) else None})
            tasks.append({"text": task.text, "criteria": crits})
        states = [lv.state for lv in self._live]
        return {"name": self.lesson.name, "title": self.lesson.title, "scenario": self.lesson.scenario,
                "briefing": self.lesson.briefing, "end_s": self.end_s,
                "t_s": self.t_s if math.isfinite(self.t_s) else None, "result": self.result,
                "counts": {s: states.count(s) for s in (PASSED, FAILED, PENDING)}, "tasks": tasks}

    def report(self) -> list[str]:
        """The grade as Markdown lines (the recording's ``.md``).

        Returns
        -------
        list of str
        """
        s = self.state()
        n = len(self._live)
        lines = [f"## Lesson: {s['title']} (`{s['name']}`)", "",
                 f"Grade: **{s['result']}** ({s['counts'][PASSED]} of {n} criteria passed, "
                 f"{s['counts'][FAILED]} failed" + (f", {s['counts'][PENDING]} not graded: the flight ended at "
                                                    f"{self.t_s:.2f} s, before the lesson's end at {self.end_s:g} s"
                                                    if s["counts"][PENDING] else "") + ").", "",
                 "| task | criterion | measured | grade |", "|---|---|---|---|"]
        for i, task in enumerate(s["tasks"], 1):
            for c in task["criteria"]:
                at = f" at {c['at_s']:.2f} s" if c["at_s"] is not None and c["state"] != PENDING else ""
                lines.append(f"| {i}. {task['text']} | {c['text']} | {c['detail']} | {c['state']}{at} |")
        return lines + [""]


def grade_table(lesson: Lesson, table, *, end_s: float | None = None) -> LessonGrader:
    """Grade a recorded time history (a trainer recording, a ``run`` CSV) with the live grader's code.

    Parameters
    ----------
    lesson : Lesson
        The lesson graded.
    table : mapping of str to array_like, DataFrame, Result or path
        With ``simulation/sim-time-sec`` and the columns of :data:`QUANTITIES`
        (read by :func:`pyjsb_highalpha.core.tables.load_table`).
    end_s : float, optional
        The lesson's end, s (default: ``lesson.end_s``, else the record's last time).

    Returns
    -------
    LessonGrader
        Finished (:meth:`LessonGrader.finish`) when the record reaches the end, else stopped.

    Raises
    ------
    InputError
        A column missing.
    """
    import numpy as np

    from pyjsb_highalpha.core.tables import TIME, load_table, require_columns

    t = load_table(table)
    require_columns(t, [TIME] + [str(q) for q in QUANTITIES], f"lesson {lesson.name}")
    time = np.asarray(t[TIME], dtype=float)
    cols = [np.asarray(t[str(q)], dtype=float) for q in QUANTITIES]
    end = end_s if end_s is not None else (lesson.end_s if lesson.end_s is not None else float(time[-1]))
    g = LessonGrader(lesson, end_s=end)
    for i in range(time.size):
        g.update(float(time[i]), [c[i] for c in cols])
    g.stop()
    return g

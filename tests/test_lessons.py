"""Lesson plans (issue 24 item 7): the TOML lesson, its live grader, the shipped lessons, bad input.

The grader is checked on synthetic time series whose answer is known in closed
form (each criterion kind passes and fails, decided at the sample it must be),
against the package's one definition of "recovered"
(:func:`pyjsb_highalpha.core.criteria.time_to_recover`), and the session's live
grade against the grade of its own recording.  The three lessons flown in the
instructor page are in tests/test_instructor.py
(``test_the_three_lessons_fly_and_grade_in_the_browser``).
"""
from __future__ import annotations

import math
import re

import numpy as np
import pytest

from pyjsb_highalpha.apps.trainer.lessons import (FAILED, PASSED, PENDING, QUANTITIES, Lesson, LessonGrader,
                                                  grade_table, lesson_names, load_lesson)
from pyjsb_highalpha.core.criteria import time_to_recover
from pyjsb_highalpha.core.errors import InputError

DT = 0.01


def _lesson(**criterion) -> Lesson:
    return Lesson.from_dict({"title": "t", "scenario": "cobra",
                             "task": [{"text": "do it", "criterion": [criterion]}]}, name="synthetic")


def _series(t, alpha=None, p=None, q=None, r=None, h=None, nz=None, phi=None):
    """Columns of QUANTITIES (alpha deg, p q r rad/s, h ft, Nz g, phi deg) over t; defaults: level flight."""
    z = np.zeros_like(t)
    cols = [alpha if alpha is not None else z + 5.0, p if p is not None else z, q if q is not None else z,
            r if r is not None else z, h if h is not None else z + 10000.0, nz if nz is not None else z + 1.0,
            phi if phi is not None else z]
    return np.column_stack(cols)


def _fly(lesson, t, rows, end_s):
    """Feed the grader sample by sample; return it and, per criterion, the time its state changed."""
    g = LessonGrader(lesson, end_s=end_s, tol_s=0.5 * DT)
    decided = None
    for ti, row in zip(t, rows):
        g.update(float(ti), list(row))
        c = g.state()["tasks"][0]["criteria"][0]
        if decided is None and c["state"] != PENDING:
            decided = float(ti)
    return g, g.state()["tasks"][0]["criteria"][0], decided


T = np.round(np.arange(0.0, 20.0 + DT / 2, DT), 10)


# --------------------------------------------------------------------------- each kind, pass and fail
@pytest.mark.parametrize("limit, state, value, at", [
    (9.0, PASSED, 6.0, 20.0),          # nz = 1 + 0.25 t: peak 6 g at 20 s, never above 9: passed at the end
    (4.0, FAILED, 6.0, 12.01),         # above 4 g from t > 12 s: failed at the first sample above it
])
def test_max_nz_g(limit, state, value, at):
    g, c, decided = _fly(_lesson(max_nz_g=limit), T, _series(T, nz=1.0 + 0.25 * T), 20.0)
    assert (c["state"], c["unit"]) == (state, "g")
    assert c["value"] == pytest.approx(value) and c["at_s"] == pytest.approx(at) and decided == pytest.approx(at)
    assert g.result == state and g.ended == "end"


@pytest.mark.parametrize("limit, state, at", [(-5.0, PASSED, 20.0), (-1.0, FAILED, 8.01)])
def test_min_nz_g(limit, state, at):
    _, c, _ = _fly(_lesson(min_nz_g=limit), T, _series(T, nz=1.0 - 0.25 * T), 20.0)   # lowest -4 g at 20 s
    assert c["state"] == state and c["at_s"] == pytest.approx(at) and c["value"] == pytest.approx(-4.0)


@pytest.mark.parametrize("key, limit, state, at", [
    ("reach_alpha_deg", 70.0, PASSED, 7.0),      # alpha = 10 t reaches 70 deg at 7 s: passed at once
    ("reach_alpha_deg", 250.0, FAILED, 20.0),    # never reached: failed at the end
    ("max_alpha_deg", 150.0, FAILED, 15.01),
    ("max_alpha_deg", 250.0, PASSED, 20.0),
])
def test_alpha_criteria(key, limit, state, at):
    _, c, _ = _fly(_lesson(**{key: limit}), T, _series(T, alpha=10.0 * T), 20.0)
    assert c["state"] == state and c["at_s"] == pytest.approx(at) and c["value"] == pytest.approx(200.0)


@pytest.mark.parametrize("limit, state, at", [(90.0, PASSED, 20.0), (45.0, FAILED, 15.01)])
def test_max_bank_deg_is_either_way(limit, state, at):
    _, c, _ = _fly(_lesson(max_bank_deg=limit), T, _series(T, phi=-3.0 * T), 20.0)       # a left bank
    assert c["state"] == state and c["at_s"] == pytest.approx(at) and c["value"] == pytest.approx(60.0)


@pytest.mark.parametrize("key, limit, state, at, value", [
    ("min_altitude_ft", 7000.0, PASSED, 20.0, 8000.0),          # h = 10,000 - 100 t
    ("min_altitude_ft", 9500.0, FAILED, 5.01, 8000.0),
    ("max_altitude_loss_ft", 1900.0, PASSED, 20.0, 1800.0),     # from 2 s: lost below h(2 s) = 9,800 ft
    ("max_altitude_loss_ft", 1000.0, FAILED, 12.01, 1800.0),
])
def test_altitude_criteria(key, limit, state, at, value):
    _, c, _ = _fly(_lesson(**{key: limit, "from_s": 2.0}), T, _series(T, h=10000.0 - 100.0 * T), 20.0)
    assert c["state"] == state and c["at_s"] == pytest.approx(at) and c["value"] == pytest.approx(value)


def _recovery(entries):
    """alpha 60 deg (out of the normal band) except on the [t0, t1) intervals given, where it is 5 deg."""
    alpha = np.full_like(T, 60.0)
    for t0, t1 in entries:
        alpha[(T >= t0 - 1e-9) & (T < t1 - 1e-9)] = 5.0
    return alpha


@pytest.mark.parametrize("entries, state, value, at", [
    ([(13.0, 30.0)], PASSED, 3.0, 15.0),                 # in the band at 13 s, held 2 s: recovered in 3 s
    ([(16.0, 30.0)], FAILED, 5.01, 15.01),               # not in the band 5 s after the action: failed then
    ([(12.0, 13.0), (16.0, 30.0)], FAILED, 5.01, 15.01),  # an entry on time that does not hold does not count
    ([(11.0, 12.5), (14.0, 30.0)], PASSED, 4.0, 16.0),
    ([(14.9, 30.0)], PASSED, 4.9, 16.9),                 # entered before the limit, the hold ends after it
])
def test_within_s_is_the_package_time_to_recover(entries, state, value, at):
    alpha = _recovery(entries)
    _, c, decided = _fly(_lesson(within_s=5.0, from_s=10.0), T, _series(T, alpha=alpha), 20.0)
    assert c["state"] == state and c["value"] == pytest.approx(value) and c["at_s"] == pytest.approx(at)
    assert decided == pytest.approx(at)
    ttr = time_to_recover(T, (alpha >= -10) & (alpha <= 20), 10.0, 2.0)     # the package's definition
    if state == PASSED:
        assert ttr == pytest.approx(c["value"]) and c["detail"] == f"recovered in {value:.1f} s"
    else:
        assert not ttr <= 5.0 and c["detail"] == "5.0 s, not recovered"


def test_within_s_band_needs_the_rates_too():
    """The normal band is NormalBand's: alpha in [-10, 20] deg AND |p|, |q| <= 0.35, |r| <= 0.175 rad/s."""
    alpha = _recovery([(11.0, 30.0)])
    r = np.where(T < 14.0, 0.3, 0.0)                                     # still yawing until 14 s
    _, c, _ = _fly(_lesson(within_s=5.0, from_s=10.0), T, _series(T, alpha=alpha, r=r), 20.0)
    assert c["state"] == PASSED and c["value"] == pytest.approx(4.0)


def test_window_and_a_flight_ended_early():
    lesson = Lesson.from_dict({"title": "t", "scenario": "cobra", "task": [
        {"text": "a", "criterion": [{"reach_alpha_deg": 100.0, "until_s": 5.0}, {"max_nz_g": 9.0}]}]})
    g = LessonGrader(lesson, end_s=20.0, tol_s=0.5 * DT)
    rows = _series(T, alpha=10.0 * T)
    for ti, row in zip(T[T <= 8.0], rows[T <= 8.0]):
        g.update(float(ti), list(row))
    reach, nz = g.state()["tasks"][0]["criteria"]
    assert (reach["state"], reach["at_s"], reach["value"]) == (FAILED, 5.0, pytest.approx(50.0))   # window closed
    assert nz["state"] == PENDING and g.result == FAILED
    g.stop()                                             # the flight ends at 8 s: not graded, said so
    assert g.ended == "stopped" and g.state()["counts"] == {PASSED: 0, FAILED: 1, PENDING: 1}
    md = "\n".join(g.report())
    assert "1 not graded: the flight ended at 8.00 s, before the lesson's end at 20 s" in md
    assert "| 1. a | no more than 9 g | peak 1.00 g | pending |" in md
    ok = LessonGrader(_lesson(max_nz_g=9.0), end_s=20.0)
    ok.update(0.0, list(_series(T)[0]))
    ok.stop()
    assert ok.result == "incomplete"


def test_grade_table_grades_a_record_as_the_live_grader():
    lesson = Lesson.from_dict({"title": "t", "scenario": "cobra", "task": [{"text": "a", "criterion": [
        {"within_s": 5.0, "from_s": 10.0}, {"max_nz_g": 3.0}, {"max_altitude_loss_ft": 1500.0}]}]})
    rows = _series(T, alpha=_recovery([(13.0, 30.0)]), nz=1.0 + 0.1 * T, h=10000.0 - 100.0 * T)
    live = LessonGrader(lesson, end_s=20.0, tol_s=0.5 * DT)
    for ti, row in zip(T, rows):
        live.update(float(ti), list(row))
    table = {"simulation/sim-time-sec": T, **{str(q): rows[:, k] for k, q in enumerate(QUANTITIES)}}
    rec = grade_table(lesson, table, end_s=20.0)
    assert rec.state()["tasks"] == live.state()["tasks"]
    assert [c["state"] for c in live.state()["tasks"][0]["criteria"]] == [PASSED, PASSED, FAILED]
    with pytest.raises(InputError, match="lesson synthetic.*accelerations/Nz"):
        grade_table(_lesson(max_nz_g=9.0), {k: v for k, v in table.items() if k != "accelerations/Nz"})


# --------------------------------------------------------------------------- the shipped lessons
SHIPPED = ("cobra", "deep_stall_rocking", "flat_spin_recovery")


def test_the_shipped_lessons_load_and_their_scenarios_exist():
    from pyjsb_highalpha.apps.trainer.session import TrainerSession

    assert tuple(lesson_names()) == SHIPPED
    for name in SHIPPED:
        lesson = load_lesson(name)
        assert lesson.name == name and lesson.briefing and lesson.tasks and lesson.end_s > 0
        keys = {c.key for c in lesson.criteria}
        assert "within_s" in keys and "max_nz_g" in keys, name         # recover within, no more than 9 g
        session = TrainerSession(lesson=name)
        try:
            assert session.flight == {"cobra": "cobra", "deep_stall_rocking": "td10_deep_stall_rocking",
                                      "flat_spin_recovery": "flat_spin"}[name]
            assert session.grader.end_s == lesson.end_s <= session.sim.end_time       # graded within the script
            snap = session.snapshot()["lesson"]
            assert snap["result"] == "in progress" and snap["counts"][PENDING] == len(lesson.criteria)
        finally:
            session.close()


# --------------------------------------------------------------------------- bad input
GOOD = """title = "x"
scenario = "cobra"
[[task]]
text = "pull"
[[task.criterion]]
max_nz_g = 9.0
"""


@pytest.mark.parametrize("text, message", [
    (GOOD + "colour = 1\n", "task[1].criterion[1].colour: unknown key (measures: within_s, max_nz_g"),
    (GOOD.replace("max_nz_g = 9.0", "max_g = 9.0"), "task[1].criterion[1].max_g: unknown key"),
    (GOOD + "within_s = 3.0\n", "task[1].criterion[1]: expected exactly one measure key"),
    (GOOD.replace("max_nz_g = 9.0", 'text = "no measure"'), "task[1].criterion[1]: expected exactly one measure key"),
    (GOOD.replace("9.0", '"nine"'), "task[1].criterion[1].max_nz_g: 'nine' is not a finite number"),
    (GOOD.replace("9.0", "nan"), "task[1].criterion[1].max_nz_g: nan is not a finite number"),
    (GOOD.replace("max_nz_g = 9.0", "within_s = -1.0"), "task[1].criterion[1].within_s: -1 must be > 0"),
    (GOOD + "from_s = 5.0\nuntil_s = 4.0\n", "task[1].criterion[1].until_s: 4 must be after from_s = 5"),
    (GOOD + "hold_s = 1.0\n", "task[1].criterion[1].hold_s: only a within_s criterion has a hold time"),
    (GOOD.replace('title = "x"\n', ""), "title: missing or not a non-empty string"),
    (GOOD.replace('scenario = "cobra"', 'scenario = "nowhere"'), "scenario: 'nowhere' is neither a script"),
    ('title = "x"\nscenario = "cobra"\n', "task: expected at least one [[task]] table"),
    ('title = "x"\nscenario = "cobra"\nend_s = 0\n[[task]]\ntext = "a"\n[[task.criterion]]\nmax_nz_g = 9\n',
     "end_s: 0 must be > 0"),
    ('title = "x"\nscenario = "cobra"\n[[task]]\ntext = "a"\n', "task[1].criterion: a task needs at least one"),
    ('title = "x"\nscenrio = "cobra"\n', "scenrio: unknown key (known: briefing, end_s, scenario, task, title)"),
    ("title = [\n", "invalid TOML"),
])
def test_a_bad_lesson_is_one_line_naming_its_file_and_key(tmp_path, text, message):
    path = tmp_path / "bad.toml"
    path.write_text(text)
    with pytest.raises(InputError) as exc:
        load_lesson(path)
    msg = str(exc.value)
    assert msg.startswith(f"{path}: ") and message in msg and "\n" not in msg, msg


def test_no_such_lesson_lists_the_shipped_ones():
    with pytest.raises(InputError) as exc:
        load_lesson("deep_stall")
    assert str(exc.value).startswith("lesson 'deep_stall': no such lesson under ")
    assert "(lessons: cobra, deep_stall_rocking, flat_spin_recovery; or give a .toml file)" in str(exc.value)


def test_cli_bad_lesson_exits_2_before_flying(tmp_path, capsys):
    from pyjsb_highalpha.cli import main

    bad = tmp_path / "bad.toml"
    bad.write_text(GOOD.replace("max_nz_g", "max_g"))
    rec = tmp_path / "rec"
    for argv, message in [
        (["fly", "--lesson", str(bad), "--record", str(rec)], f"{bad}: task[1].criterion[1].max_g: unknown key"),
        (["fly", "--lesson", "nope"], "--lesson 'nope': no such lesson under"),
        (["fly", "cobra", "--lesson", "cobra"], "a lesson flies its own scenario; give the lesson or the target"),
        (["fly"], "nothing to fly: give a target"),
    ]:
        assert main(argv) == 2
        err = capsys.readouterr().err
        assert err.startswith("pyjsb-highalpha fly: error: ") and message in err and err.count("\n") == 1, err
        assert "flying" not in err
    assert not rec.exists()                                        # nothing half-written


def test_cli_flies_a_lesson_and_prints_its_grade(tmp_path, capsys):
    from pyjsb_highalpha.cli import main

    assert main(["fly", "--lesson", "cobra", "--duration", "0.3", "--record", str(tmp_path)]) == 0
    err = capsys.readouterr().err.splitlines()
    assert err[0] == "flying cobra (0.3 s), controls none" and err[1] == "lesson cobra: The Cobra"
    assert "  task 2: Bring the nose down and recover to normal flight (back in normal flight within 8 s of the " \
           "pull; lose no more than 300 ft; no more than 9 g)" in err
    assert "lesson cobra: incomplete (0 of 4 criteria passed): reach alpha 70 deg pending (peak " in "\n".join(err)
    md = next(tmp_path.glob("trainer_cobra_*.md")).read_text()
    assert "## Lesson: The Cobra (`cobra`)" in md and "Grade: **incomplete** (0 of 4 criteria passed, 0 failed, " \
           "4 not graded: the flight ended at 0.30 s, before the lesson's end at 15 s)." in md


# --------------------------------------------------------------------------- in the session
def test_reset_is_a_new_attempt_and_another_flight_ends_the_lesson(tmp_path):
    from pyjsb_highalpha.apps.trainer.session import TrainerSession

    session = TrainerSession(lesson="cobra", record_dir=tmp_path)
    try:
        for _ in range(120):
            session.step()
        assert session.snapshot()["lesson"]["t_s"] == pytest.approx(1.0, abs=1e-6)
        session.command("reset")
        session.step()
        assert session.snapshot()["lesson"]["t_s"] < 0.05 and session.grader.ended == ""
        session.wait_recordings(30)
        first = sorted(tmp_path.glob("trainer_cobra_*.md"))[0].read_text()
        assert "Grade: **incomplete**" in first and "the flight ended at 1.00 s" in first
        session.command("load", "td01_spin_correct_recovery")
        session.step()
        assert session.lesson is None and session.snapshot()["lesson"] is None
        assert "lesson cobra ended: td01_spin_correct_recovery loaded instead of its scenario cobra" in session.notices
    finally:
        session.close()


@pytest.mark.slow
def test_the_live_grade_is_the_grade_of_the_recording(tmp_path):
    """The Cobra lesson flown frame by frame (as the loop does): the station's live grade at the end, the
    .md's and the grade of the recorded CSV (:func:`grade_table`) are the same; the scripted Cobra passes
    all four criteria, "no more than 9 g" with 7.51 g at the cg (11.25 g and failed before issue 23 item 4,
    docs/scenarios.md)."""
    from pyjsb_highalpha.apps.trainer.session import TrainerSession

    session = TrainerSession(lesson="cobra", record_dir=tmp_path)
    try:
        while not session.grader.ended:
            session.step()
        live = session.snapshot()["lesson"]
    finally:
        session.close()
    crits = [c for t in live["tasks"] for c in t["criteria"]]
    assert [(c["key"], c["state"]) for c in crits] == [("reach_alpha_deg", PASSED), ("within_s", PASSED),
                                                       ("max_altitude_loss_ft", PASSED), ("max_nz_g", PASSED)]
    assert crits[3]["value"] == pytest.approx(7.51, abs=0.01) and crits[1]["value"] == pytest.approx(7.1, abs=0.05)
    assert live["result"] == PASSED
    rec = grade_table(session.lesson, session.last_recording, end_s=session.grader.end_s)
    assert [(c["state"], c["detail"]) for t in rec.state()["tasks"] for c in t["criteria"]] == \
        [(c["state"], c["detail"]) for c in crits]
    md = session.last_recording.with_suffix(".md").read_text()
    assert "Grade: **passed** (4 of 4 criteria passed, 0 failed)." in md
    assert (f"| 2. Bring the nose down and recover to normal flight | no more than 9 g | peak {crits[3]['value']:.2f} g "
            f"| passed at ") in md
    assert not math.isnan(crits[0]["value"])


def test_each_decision_is_one_notice():
    """A pilot without the station hears each criterion decided, once, at the frame it is decided."""
    import io

    from pyjsb_highalpha.apps.trainer.session import TrainerSession

    out = io.StringIO()
    # the Cobra at the paper's entry with the full -25 deg tail: over 9 g during the pull (issue 23)
    session = TrainerSession(lesson="cobra", stream=out, settings={"ic/mach": 0.49, "inertia/xcg-frac-cbar": 0.35,
                                                                   "fcs/elevator/min-deg": -25.0})
    try:
        while session.t_s < 3.5:
            session.step()
    finally:
        session.close()
    lines = [ln for ln in out.getvalue().splitlines() if " lesson cobra: " in ln]
    # the g limit fails at the first frame above 9 g, during the pull; alpha 70 deg is reached after it
    assert len(lines) == 2, lines
    g = re.fullmatch(r"\[\s*([\d.]+) s\] lesson cobra: no more than 9 g: FAILED \(peak ([\d.]+) g\)", lines[0])
    a = re.fullmatch(r"\[\s*([\d.]+) s\] lesson cobra: reach alpha 70 deg: PASSED \(peak ([\d.]+) deg\)", lines[1])
    assert g and a, lines
    assert 2.0 < float(g[1]) < float(a[1]) < 5.0
    assert 9.0 <= float(g[2]) < 9.0 + 0.5 and 70.0 <= float(a[2]) < 72.0          # one frame past each threshold

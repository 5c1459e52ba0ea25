"""Periodic orbits (pyjsb_highalpha.analysis.cycles): shooting, Floquet multipliers, continuation from Hopf.

Exact answers:
* supercritical Hopf normal form ``r' = p r - r^3, theta' = omega``: cycle
  ``r = sqrt(p)`` (amplitude of x and y), period ``2 pi / omega``, non-trivial
  Floquet multiplier ``exp(-2 p T)``;
* subcritical ``r' = p r + r^3 - r^5``: the unstable cycle born at p = 0 for
  p < 0 meets the stable one in a fold of cycles at ``p = -1/4``, ``r^2 = 1/2``
  (multipliers both 1 there); cycles ``r^2 = (1 +- sqrt(1 + 4p)) / 2``;
* a twisted (Moebius) cycle in R^3: the unit circle, period ``2 pi``, whose
  transverse plane turns by half a turn per revolution, multipliers
  ``-exp(2 pi p)`` and ``-exp(-2 pi)``: period doubling at p = 0 exactly.
"""
from __future__ import annotations

import numpy as np
import pytest

from pyjsb_highalpha.analysis.continuation import continue_equilibria
from pyjsb_highalpha.analysis.continuation_options import ContinuationOptions as Options
from pyjsb_highalpha.analysis.cycles import Cycle, CycleBranch, continue_cycles, find_cycle, integrate_variational
from pyjsb_highalpha.core.errors import InputError

W = 2.5


def supercritical(x, p):
    r2 = x[0] ** 2 + x[1] ** 2
    return np.array([p * x[0] - W * x[1] - x[0] * r2, W * x[0] + p * x[1] - x[1] * r2])


def subcritical(x, p):
    r2 = x[0] ** 2 + x[1] ** 2
    g = p + r2 - r2 * r2
    return np.array([x[0] * g - W * x[1], x[1] * g + W * x[0]])


def subcritical_jac(x, p):
    X, Y = x
    r2 = X * X + Y * Y
    g = p + r2 - r2 * r2
    dg = 1.0 - 2.0 * r2                      # d g / d(r2); d r2/dX = 2X
    return np.array([[g + X * dg * 2 * X, X * dg * 2 * Y - W, X],
                     [Y * dg * 2 * X + W, g + Y * dg * 2 * Y, Y]])


def moebius(x, p):
    X, Y, Z = x
    r = np.hypot(X, Y)
    c, s = X / r, Y / r
    a = r - 1.0
    mean, half = (p - 1.0) / 2, (p + 1.0) / 2          # lambda1 = p, lambda2 = -1
    ad = -Z / 2 + mean * a + half * (c * a + s * Z)
    zd = a / 2 + mean * Z + half * (s * a - c * Z)
    return np.array([ad * c - r * s, ad * s + r * c, zd])


@pytest.fixture(scope="module")
def hopf_point():
    br = continue_equilibria(supercritical, [0.0, 0.0], -0.5, (-0.5, 0.5), options=Options(step=0.05))
    return br.points_of("hopf")[0]


@pytest.mark.slow
def test_cycles_from_a_supercritical_hopf_point_are_exact(hopf_point):
    cb = continue_cycles(supercritical, hopf_point, (-0.5, 0.3), options=Options(max_points=30), state_names=["x", "y"])
    assert isinstance(cb, CycleBranch) and (cb.status, cb.message, cb.success) == ("completed", "reached p_max", True)
    assert cb.p[-1] == pytest.approx(0.3, abs=1e-9)
    assert np.all(cb.p > 0)                                   # supercritical: the cycles exist for p > 0
    np.testing.assert_allclose(cb.amplitude[:, 0], np.sqrt(cb.p), atol=1e-6)
    np.testing.assert_allclose(cb.amplitude[:, 1], np.sqrt(cb.p), atol=1e-6)
    np.testing.assert_allclose(cb.period, 2 * np.pi / W, atol=1e-8)
    np.testing.assert_allclose(cb.floquet[:, 0], 1.0, atol=1e-7)
    np.testing.assert_allclose(cb.floquet[:, 1].real, np.exp(-2 * cb.p * cb.period), atol=1e-7)
    assert np.all(cb.stable) and cb.special_points == []
    df = cb.to_pandas()
    assert list(df.columns) == ["p", "period", "amplitude_x", "amplitude_y", "stable", "max_floquet_modulus"]


@pytest.mark.slow
def test_fold_of_cycles_of_the_subcritical_hopf_normal_form():
    br = continue_equilibria(subcritical, [0.0, 0.0], -0.5, (-0.5, 0.5), options=Options(step=0.05))
    (hopf,) = br.points_of("hopf")
    assert hopf.p == pytest.approx(0.0, abs=1e-8) and hopf.omega == pytest.approx(W, abs=1e-8)
    cb = continue_cycles(subcritical, hopf, (-0.5, 0.2), options=Options(max_points=40), jacobian=subcritical_jac)
    folds = [sp for sp in cb.special_points if sp.kind == "fold_cycle"]
    assert len(folds) == 1 and len(cb.special_points) == 1
    fc = folds[0]
    assert fc.p == pytest.approx(-0.25, abs=1e-7)
    assert fc.x[0] ** 2 + fc.x[1] ** 2 == pytest.approx(0.5, abs=1e-7)      # r^2 = 1/2 on the whole orbit
    np.testing.assert_allclose(fc.eigenvalues, [1.0, 1.0], atol=1e-5)      # double multiplier 1 at the fold
    # before the fold the small (unstable) cycles, after it the large (stable) ones
    r2 = cb.amplitude[:, 0] ** 2
    k = fc.index
    np.testing.assert_allclose(r2[:k + 1], (1 - np.sqrt(1 + 4 * cb.p[:k + 1])) / 2, atol=1e-6)
    np.testing.assert_allclose(r2[k + 1:], (1 + np.sqrt(1 + 4 * cb.p[k + 1:])) / 2, atol=1e-6)
    assert not cb.stable[:k + 1].any() and cb.stable[k + 1:].all()


@pytest.mark.slow
@pytest.mark.parametrize("p_max", [0.3, 0.5, 0.7, 0.123])
def test_the_branch_lands_once_on_the_end_of_its_span(hopf_point, p_max):
    """The last step lands exactly on p_max, once (issue 20: a step shortened by the secant only
    approached the end, and five to seven nearly equal points -- p steps of 1e-3 down to 1e-14 --
    were emitted before the branch stopped)."""
    cb = continue_cycles(supercritical, hopf_point, (-0.5, p_max), options=Options(max_points=60))
    assert cb.message == "reached p_max"
    assert cb.p[-1] == p_max
    dp = np.diff(cb.p)
    assert np.all(dp > 1e-3 * p_max), dp                         # strictly increasing, no repeated point
    np.testing.assert_allclose(cb.amplitude[-1, 0], np.sqrt(p_max), atol=1e-6)


@pytest.mark.slow
def test_a_branch_through_a_fold_of_cycles_repeats_no_point():
    br = continue_equilibria(subcritical, [0.0, 0.0], -0.5, (-0.5, 0.5), options=Options(step=0.05))
    (hopf,) = br.points_of("hopf")
    cb = continue_cycles(subcritical, hopf, (-0.5, 0.5), options=Options(max_points=80))
    assert cb.message == "reached p_max" and cb.p[-1] == 0.5
    steps = np.hypot(np.diff(cb.p), np.diff(cb.amplitude[:, 0]))
    assert np.min(steps) > 1e-3, steps


@pytest.mark.slow
def test_period_doubling_of_the_moebius_cycle_at_p_zero():
    cy = find_cycle(moebius, [1.05, 0.0, 0.02], -0.5, 6.0, rtol=1e-9)
    assert isinstance(cy, Cycle)
    assert cy.period == pytest.approx(2 * np.pi, abs=1e-8)
    np.testing.assert_allclose(cy.amplitude, [1.0, 1.0, 0.0], atol=1e-7)
    np.testing.assert_allclose(cy.floquet.real, [1.0, -np.exp(-np.pi), -np.exp(-2 * np.pi)], atol=1e-7)
    assert cy.stable
    cb = continue_cycles(moebius, cy, (-0.5, 0.3), options=Options(max_points=20), rtol=1e-9)
    pd = [sp for sp in cb.special_points if sp.kind == "period_doubling"]
    assert len(pd) == 1 and len(cb.special_points) == 1
    assert pd[0].p == pytest.approx(0.0, abs=1e-7)
    assert np.min(np.abs(pd[0].eigenvalues + 1.0)) < 1e-6
    np.testing.assert_array_equal(cb.stable, cb.p < 0)


def test_variational_monodromy_of_a_linear_system_is_the_matrix_exponential():
    from scipy.linalg import expm

    A = np.array([[-0.3, 1.2], [-0.7, 0.1]])
    xT, M, dp = integrate_variational(lambda x, p: A @ x + p, [1.0, -1.0], 2.0, 0.5)
    np.testing.assert_allclose(M, expm(2.0 * A), atol=1e-8)
    np.testing.assert_allclose(xT, expm(2.0 * A) @ [1, -1] + np.linalg.solve(A, (expm(2 * A) - np.eye(2)) @ [.5, .5]),
                               atol=1e-8)
    xT4, M4, _ = integrate_variational(lambda x, p: A @ x, [1.0, -1.0], 2.0, 0.0, method="rk4", steps=400)
    np.testing.assert_allclose(M4, expm(2.0 * A), atol=1e-8)


def test_find_cycle_bad_input_is_a_one_line_input_error_and_no_orbit_a_status():
    with pytest.raises(InputError, match="equilibrium"):
        find_cycle(supercritical, [0.0, 0.0], 0.2, 2.5)
    cy = find_cycle(supercritical, [0.3, 0.0], -0.2, 2.5, options=Options(max_newton=4))   # no cycle for p < 0
    assert (cy.status, cy.success) == ("newton_failed", False) and "no periodic orbit found" in cy.message
    assert "\n" not in cy.message and cy.floquet.size == 0 and np.all(np.isnan(cy.amplitude))
    with pytest.raises(InputError, match="the start Cycle did not converge"):
        continue_cycles(supercritical, cy, (-0.5, 0.3))
    with pytest.raises(InputError, match="period_guess > 0"):
        find_cycle(supercritical, [0.3, 0.0], 0.2, -1.0)


@pytest.mark.slow
def test_continue_cycles_rejects_a_fold_point_and_a_bad_span(hopf_point):
    with pytest.raises(InputError, match="outside p_span"):
        continue_cycles(supercritical, hopf_point, (0.1, 0.3))
    br = continue_equilibria(lambda x, p: np.array([p - x[0] ** 2]), [1.0], 1.0, (-1.0, 2.0),
                             options=Options(direction=-1))
    with pytest.raises(InputError, match="not a 'fold' point"):
        continue_cycles(lambda x, p: np.array([p - x[0] ** 2]), br.special_points[0], (-1.0, 1.0))


def test_cheap_options_forward_differences_and_fixed_step_rk4():
    cy = find_cycle(supercritical, [0.5, 0.0], 0.2, 2.4, method="rk4", steps=400, options=Options(scheme="forward"))
    T = 2 * np.pi / W
    assert cy.period == pytest.approx(T, abs=1e-7)
    np.testing.assert_allclose(cy.amplitude, np.sqrt(0.2), atol=1e-6)
    assert abs(cy.floquet[1]) == pytest.approx(np.exp(-0.4 * T), abs=1e-6)
    with pytest.raises(InputError, match="scheme = .backward. must be"):
        find_cycle(supercritical, [0.5, 0.0], 0.2, 2.4, options=Options(scheme="backward"))


def brusselator(x, b, a=1.5):
    X, Y = x
    return np.array([a - (b + 1.0) * X + X * X * Y, b * X - X * X * Y])


@pytest.mark.slow
@pytest.mark.parametrize("mono", ["fd", "broyden"])
def test_flow_map_monodromy_gives_the_same_cycle_for_far_fewer_calls(mono):
    """The cheap paths agree with the variational one (same rk4 discretisation) to 1e-6."""
    T = 2 * np.pi / W
    ref = find_cycle(supercritical, [0.55, 0.0], 0.25, 2.4, method="rk4", steps=400)
    cy = find_cycle(supercritical, [0.55, 0.0], 0.25, 2.4, method="rk4", steps=400, monodromy=mono)
    assert cy.period == pytest.approx(ref.period, abs=1e-8) and cy.period == pytest.approx(T, abs=1e-7)
    np.testing.assert_allclose(cy.amplitude, ref.amplitude, atol=1e-8)
    np.testing.assert_allclose(cy.amplitude, 0.5, atol=1e-6)
    np.testing.assert_allclose(cy.floquet, ref.floquet, atol=1e-6)
    assert abs(cy.floquet[1]) == pytest.approx(np.exp(-0.5 * T), abs=1e-6)
    # calls: variational 7 per stage (2n + 3), 4 stages a step; the flow map 1 per stage
    m = 4 * 400 + 1
    if mono == "broyden":               # differences at the first iterate and at the solution, ~1 run an iteration
        assert cy.n_f_calls < (2 * 3 + 8) * m < 0.5 * ref.n_f_calls
    else:
        assert cy.n_f_calls < ref.n_f_calls


@pytest.mark.slow
def test_broyden_shooting_on_the_brusselator_matches_the_variational_cycle():
    b = 3.5                              # beyond the Hopf point b = 3.25: a stable limit cycle
    ref = find_cycle(brusselator, [1.5, 2.0], b, 4.2, method="rk4", steps=300)
    cy = find_cycle(brusselator, ref.x0, b, ref.period * 1.02, method="rk4", steps=300,   # same section
                    monodromy="broyden")
    assert cy.period == pytest.approx(ref.period, abs=1e-6)
    np.testing.assert_allclose(cy.amplitude, ref.amplitude, atol=1e-6)
    np.testing.assert_allclose(cy.floquet, ref.floquet, atol=1e-6)
    assert abs(cy.floquet[0] - 1.0) < 1e-6 and cy.stable
    assert cy.n_f_calls < 0.5 * ref.n_f_calls
    with pytest.raises(InputError, match="unknown monodromy 'secant'"):
        find_cycle(brusselator, [1.5, 2.0], b, 4.2, monodromy="secant")


@pytest.mark.slow
def test_f_raising_stops_the_cycle_branch_with_the_message(hopf_point):
    def f(x, p):
        if p > 0.1:
            raise ValueError("beta out of the table")
        return supercritical(x, p)

    br = continue_cycles(f, hopf_point, (-0.5, 0.3), options=Options(max_points=60))
    assert br.status == "f_failed" and not br.success
    assert br.message.startswith("f failed at p=") and br.message.endswith("ValueError: beta out of the table")
    assert len(br) >= 3 and np.all(br.p <= 0.1)
    np.testing.assert_allclose(br.amplitude[:, 0], np.sqrt(br.p), atol=1e-6)


@pytest.mark.slow
def test_branch_plots_draw_the_computed_data(hopf_point, tmp_path):
    eq = continue_equilibria(supercritical, [0.0, 0.0], -0.5, (-0.5, 0.5), options=Options(step=0.05),
                             state_names=["x", "y"], parameter_name="mu")
    fig = eq.plot(tmp_path / "eq.png")
    assert (tmp_path / "eq.png").stat().st_size > 0 and len(fig.axes) == 2
    ax = fig.axes[0]
    solid, dashed = ax.lines[0], ax.lines[1]             # stable run (mu < 0), then the unstable run
    assert solid.get_linestyle() == "-" and dashed.get_linestyle() == "--"
    np.testing.assert_allclose(np.concatenate([solid.get_xdata(), dashed.get_xdata()[1:]]), eq.p)
    marker = ax.lines[2]                                  # the Hopf point
    assert marker.get_marker() == "o" and marker.get_xdata()[0] == pytest.approx(0.0, abs=1e-8)
    assert fig.axes[-1].get_xlabel() == "mu"
    br = continue_cycles(supercritical, hopf_point, (-0.5, 0.3), options=Options(max_points=12), state_names=["x", "y"])
    fig = br.plot(quantities=["x"], equilibria=eq)
    lines = fig.axes[0].lines
    n_eq = 3                                              # two stability runs and the Hopf marker
    np.testing.assert_allclose(lines[n_eq].get_ydata(), br.x_min[:, 0])       # lower envelope
    np.testing.assert_allclose(lines[n_eq + 2].get_ydata(), br.x_max[:, 0])   # upper envelope
    np.testing.assert_allclose(lines[n_eq + 2].get_ydata(), np.sqrt(br.p), atol=1e-6)


def kinked(x, p):
    """The supercritical normal form with a corner: ``2 max(x - 0.2, 0)`` added to ``y'`` (a table's kink)."""
    r2 = x[0] ** 2 + x[1] ** 2
    return np.array([p * x[0] - W * x[1] - x[0] * r2, W * x[0] + p * x[1] - x[1] * r2 + 2.0 * max(x[0] - 0.2, 0.0)])


KINK = (lambda x: [x[0]], [[0.2]])


def test_rk4_steps_landing_on_the_corners_give_the_trivial_multiplier_one():
    """A fixed RK4 step across a corner of a piecewise-linear f makes the flow map's derivative O(dt) wrong
    (the trivial multiplier 3e-4..4e-3 off, not converging with the steps); steps that land on the corner
    (``corners``) restore the RK4 accuracy: within 2e-7 of 1 at 50 steps, converging with the steps."""
    plain = [find_cycle(kinked, [0.5, 0.0], 0.25, 2.4, method="rk4", steps=s, monodromy="fd", corners=None)
             for s in (50, 200)]
    landed = [find_cycle(kinked, [0.5, 0.0], 0.25, 2.4, method="rk4", steps=s, monodromy="fd", corners=KINK)
              for s in (50, 200)]
    assert all(c.success for c in plain + landed)
    assert all(abs(c.floquet[0] - 1.0) > 3e-4 for c in plain)
    e50, e200 = (abs(c.floquet[0] - 1.0) for c in landed)
    assert e50 < 2e-7 and e200 < 2e-8
    assert landed[1].period == pytest.approx(landed[0].period, abs=1e-5)
    np.testing.assert_allclose(landed[1].floquet[1].real, landed[0].floquet[1].real, atol=1e-5)
    with pytest.raises(InputError, match="corners"):
        find_cycle(kinked, [0.5, 0.0], 0.25, 2.4, method="rk4", steps=50, monodromy="fd", corners="table")


@pytest.mark.slow
def test_fd_continuation_with_corners_keeps_the_trivial_multiplier_along_the_branch():
    """continue_cycles(monodromy="fd") on the kinked normal form: chord corrector, corners landed on, the
    trivial multiplier within 5e-5 of 1 at every point; the branch agrees with single shooting."""
    cy = find_cycle(kinked, [0.5, 0.0], 0.25, 2.4, method="rk4", steps=60, monodromy="fd", corners=KINK)
    cb = continue_cycles(kinked, cy, (0.2, 0.3), method="rk4", steps=60, monodromy="fd", corners=KINK,
                         options=Options(max_points=12, direction=1))
    assert cb.success and len(cb) >= 4 and cb.p[-1] == pytest.approx(0.3)
    assert np.max(np.abs(cb.floquet[:, 0] - 1.0)) < 5e-5           # plain steps: 3e-4..4e-3
    end = find_cycle(kinked, cb.x0[-1], 0.3, cb.period[-1], method="rk4", steps=60, monodromy="fd", corners=KINK)
    assert end.period == pytest.approx(cb.period[-1], abs=1e-7)
    np.testing.assert_allclose(end.amplitude, cb.amplitude[-1], atol=1e-6)
    with pytest.raises(InputError, match="unknown monodromy"):
        continue_cycles(kinked, cy, (0.2, 0.3), monodromy="broyden")


def test_magnus_monodromy_along_the_landed_orbit_is_fourth_order_and_cheaper():
    """monodromy="magnus" (issue 22, item 3): the variational equations along the landed RK4 orbit, the
    fourth-order Magnus rule at the Gauss points of each sub-step.  On the kinked normal form the trivial
    multiplier converges to 1 like (T/steps)^4 (within 2e-5 at 50 steps, 1e-7 at 200), the other multiplier
    is the flow-map differences' to 1e-5, for fewer calls of f; on the smooth normal form the non-trivial
    multiplier is the exact exp(-2 p T)."""
    fd = find_cycle(kinked, [0.5, 0.0], 0.25, 2.4, method="rk4", steps=50, monodromy="fd", corners=KINK)
    mg = [find_cycle(kinked, [0.5, 0.0], 0.25, 2.4, method="rk4", steps=s, monodromy="magnus", corners=KINK)
          for s in (50, 200)]
    assert fd.success and all(c.success for c in mg)
    e50, e200 = (abs(c.floquet[0] - 1.0) for c in mg)
    assert e50 < 2e-5 and e200 < 1e-7 and e50 / e200 > 100          # fourth order: 4^4 = 256
    assert mg[0].period == pytest.approx(fd.period, abs=1e-12)      # the same discrete orbit
    assert abs(mg[0].floquet[1] - fd.floquet[1]) < 1e-5
    assert mg[0].n_f_calls < fd.n_f_calls
    plain = find_cycle(kinked, [0.5, 0.0], 0.25, 2.4, method="rk4", steps=50, monodromy="magnus", corners=None)
    assert abs(plain.floquet[0] - 1.0) > 1e-3                       # across the corner: the O(dt) error
    p = 0.25
    sm = find_cycle(supercritical, [0.45, 0.0], p, 2.4, method="rk4", steps=100, monodromy="magnus")
    T = 2 * np.pi / W
    assert sm.period == pytest.approx(T, abs=1e-6)                 # the RK4 orbit's O(dt^4)
    assert sm.floquet[1].real == pytest.approx(np.exp(-2 * p * T), abs=1e-7)
    assert abs(sm.floquet[0] - 1.0) < 1e-6
    with pytest.raises(InputError, match="magnus"):
        find_cycle(kinked, [0.5, 0.0], 0.25, 2.4, method="DOP853", monodromy="magnus")


@pytest.mark.slow
def test_magnus_continuation_keeps_the_trivial_multiplier_and_locates_the_fold():
    """continue_cycles(monodromy="magnus"): every point periodic (single shooting from it returns it), the
    trivial multiplier within 5e-5 of 1 along the kinked branch; on the subcritical normal form the fold of
    cycles at p = -1/4, r^2 = 1/2 is located as the extremum of p along the branch (no monodromy per
    evaluation) to 1e-6 in p."""
    cy = find_cycle(kinked, [0.5, 0.0], 0.25, 2.4, method="rk4", steps=60, monodromy="magnus", corners=KINK)
    cb = continue_cycles(kinked, cy, (0.2, 0.3), method="rk4", steps=60, monodromy="magnus", corners=KINK,
                         options=Options(max_points=12, direction=1))
    assert cb.success and len(cb) >= 4 and cb.p[-1] == pytest.approx(0.3)
    assert np.max(np.abs(cb.floquet[:, 0] - 1.0)) < 5e-5
    end = find_cycle(kinked, cb.x0[-1], 0.3, cb.period[-1], method="rk4", steps=60, monodromy="fd", corners=KINK)
    assert end.period == pytest.approx(cb.period[-1], abs=1e-7)
    np.testing.assert_allclose(end.amplitude, cb.amplitude[-1], atol=1e-6)
    st = find_cycle(subcritical, [np.sqrt(0.5 * (1 + np.sqrt(1 - 0.8))), 0.0], -0.2, 2 * np.pi / W, method="rk4",
                    steps=80, monodromy="magnus")
    assert st.success
    fb = continue_cycles(subcritical, st, (-0.3, -0.05), method="rk4", steps=80, monodromy="magnus",
                         options=Options(max_points=30, step=0.1, direction=-1))
    folds = [sp for sp in fb.special_points if sp.kind == "fold_cycle"]
    assert len(folds) == 1
    assert folds[0].p == pytest.approx(-0.25, abs=1e-6)
    assert np.hypot(*folds[0].x[:2]) ** 2 == pytest.approx(0.5, abs=2e-3)
    with pytest.raises(InputError, match="unknown monodromy"):
        continue_cycles(kinked, cy, (0.2, 0.3), monodromy="broyden")

"""The paper's figures flown from the project's scenario scripts: spins, deep stall, Cobra, studies.

:data:`FIGURES` registers them (:func:`pyjsb_highalpha.apps.reproduce.figures`),
each a figure kind of :mod:`~pyjsb_highalpha.apps.flight_figures` or
:mod:`~pyjsb_highalpha.apps.study_figures` with its script, settings and caption:

* ``fig13`` -- flat spin (``flat_spin``) at one yaw asymmetry, recovery attempted
  with conventional anti-spin controls only (rocking inhibited) and with pitch
  rocking from the recovery action: overlaid time histories.
* ``fig14`` -- Fig. 14 as a Monte-Carlo of a flight-test programme (study
  ``fig14_montecarlo``): Cn0 = 0 ... 0.15 (step 0.03) x {conventional, rocking,
  SPRS} x 32 flights drawing the entry (altitude, Mach, pro-spin stick time),
  the cg (+-0.01 cbar), the asymmetry (+-10 %), the turbulence seed and the
  recovery action; median and inter-quartile band of the time to recover on
  the paper's 0-50 s axis and the fraction recovered within 50 s (576 flights).
* ``fig14-single`` -- one flight per value: time to recover against
  ``aero/asymmetry/cn0`` = 0 ... 0.15, with and without pitch rocking; the
  caption lists, from the sweep's own rows, the values at which each variant fails.
* ``fig14-ensemble`` -- Fig. 14 as an ensemble (study ``fig14_ensemble``): Cn0 =
  0 ... 0.15 x {conventional, rocking} x 8 replicates whose recovery action is
  drawn in 28-32 s from each case's seed; median and inter-quartile band of the
  time to recover and the fraction recovered (256 flights, about 50 s on two cores).
* ``chute-map``, ``departure-map``, ``cobra-turbulence`` -- the chute-sizing map
  (study ``chute_map``: canopy area x line length -> recovered or not and time to
  recover), the departure map (study ``departure_map``: cg x entry elevator stick
  -> attractor reached) and the turbulence Monte-Carlo of the Cobra (study
  ``cobra_turbulence``: spread of peak alpha, heading change and speed loss over
  32 gust sequences).
* ``fig16`` -- 3-D tracks of departures and recoveries of the training database
  (``scripts/training/td10_deep_stall_rocking``: deep stall recovered by rocking;
  ``td03_spin_late_release``: spin recovered late; a marker every 5 s):
  ``fig16a.png``, ``fig16b.png``.
* ``fig17`` -- deep-stall departure entered in a rolling pull and recovery by
  rocking (``deep_stall_rolling``).
* ``fig18`` -- flat-spin departure, failed conventional recovery, recovery by
  rocking (``flat_spin``); the caption quotes the envelope over the named steady
  window 40-60 s, fig13's caption that of the conventional-only flight over
  40-60, 60-90 and 90-120 s.
* ``fig19`` -- the Cobra (``cobra``): time histories (``fig19.png``) and the
  3-D track with attitude glyphs (``fig19-track.png``).
"""
from __future__ import annotations

import numpy as np

from pyjsb_highalpha.apps.flight_figures import (AT_RECOVERY, CN0, ROCK_INHIBIT, ROCK_START, Compare, Sweep,
                                                 TimeHistory, Tracks)
from pyjsb_highalpha.apps.reproduce import Figure
from pyjsb_highalpha.apps.study_figures import AttractorMap, Distributions, Ensemble, RecoveryMap

__all__: list[str] = []

#: the load-factor sentence of the flight figures' captions (FlightMetrics fields; issue 23)
_NZ_SENTENCE = ("Peak normal load factor {peak_nz_cg_g:.1f} g at the cg at {time_of_peak_nz_cg_s:.2f} s, "
      "{peak_nz_pilot_g:.1f} g at the pilot (minimum {min_nz_cg_g:+.1f} g at the cg). ")

#: the two recoveries compared by Figs. 13-14: anti-spin controls alone, and with pitch rocking from the recovery action
_NO_ROCK = {ROCK_INHIBIT: 1.0}
_ROCK = {ROCK_START: AT_RECOVERY}
_RECOVERIES = (("conventional only", _NO_ROCK), ("with pitch rocking", _ROCK))


def _figure(fig_id: str, title: str, make) -> Figure:
    """The registry entry of a figure kind: its kind and scripts as the kind states them."""
    return Figure(fig_id, title, make.kind, make, make.scripts)


#: this module's figures, in registry order
FIGURES = (
    _figure("fig13", "Flat spin (Su-27-like asymmetry, Cn0 = 0.07): conventional recovery vs pitch rocking", Compare(
        "flat_spin",
        "Flat spin of f16ha with the Su-27-like yaw asymmetry at Cn0 = 0.07 (script flat_spin). From the recovery "
        "action at {recovery_start_s:.1f} s the anti-spin controls are applied alone (rocking inhibited) or with "
        "pitch rocking, the tail driven in phase with the pitch rate. Time to recover, from the recovery action: "
        "{ttr_by_variant}. Peak normal load factor (first variant) {peak_nz_cg_g:.1f} g at the cg, "
        "{peak_nz_pilot_g:.1f} g at the pilot. The flat spin under conventional controls is not steady: its "
        "envelope per named window (conventional only; anti-spin controls from the recovery action, stick "
        "neutral from 60 s) is {a_envelopes}.",
        _RECOVERIES,
        ("spin_rate_deg_s", "spin_turns", "time_to_recover_s", "altitude_loss_ft", "peak_nz_cg_g", "peak_nz_pilot_g",
         "final_state"),
        settings={CN0: 0.07, "aero/asymmetry/shape": 1.0}, windows=((40.0, 60.0), (60.0, 90.0), (90.0, 120.0)))),
    _figure("fig14", "Flat-spin recovery time against yaw asymmetry (Monte-Carlo)", Ensemble(
        "fig14_montecarlo",
        "Monte-Carlo of the flat-spin recovery against the yaw-asymmetry amplitude Cn0 (design points "
        "aero/asymmetry/cn0 = {values}; study {study}, {replicates} flights per point and technique, "
        "{n_cases} flights). Each flight draws from its own seed: {drawn}; moderate Dryden turbulence "
        "(severity 4) from 0.5 s with the gust sequence seeded per flight (atmosphere/randomseed). Techniques: "
        "conventional anti-spin controls (script flat_spin, rocking inhibited), pitch rocking from the recovery "
        "action (flat_spin) and the automatic spin prevention and recovery system "
        "switched on at the recovery action (flat_spin_auto). Time to recover: from each flight's recovery "
        "action to the entry into the normal band (then held {hold_s:g} s); a flight not recovered within "
        "{within_s:g} s counts as infinitely slow. Upper panel: median and inter-quartile band on the "
        "paper's 0-50 s axis; lower panel: fraction recovered within {within_s:g} s. Conventional: "
        "{conventional}. Rocking: {rocking}. SPRS: {sprs}. Where it differs from the paper (rocking below "
        "conventional, and rocking recovering, over Cn0 0-0.15): {versus}. Rocking and the SPRS fly the "
        "same rocking law, designed from the energy pumped per cycle (docs/spin-recovery.md, 'Designing the "
        "rocking law': bang-bang on the pitch rate anticipated 0.4 s, full nose-up tail on the nose-up half, "
        "the most nose-down tail of the data on the other, anti-spin rudder and aileron with the spin); where "
        "it stops (the flat spin's yaw balance, and the most energy any admissible law pumps per cycle) and the "
        "chute that recovers the rest (study fig14_chute) are in the same section.",
        script="", within_s=50.0, compare=("rocking", "conventional"))),
    _figure("fig14-single", "Time to recover from the flat spin against yaw asymmetry (one flight per value)", Sweep(
        "flat_spin",
        "Time from the recovery action at {recovery_start_s:.0f} s to the entry into the normal band (then "
        "held {hold_s:g} s) against the yaw-asymmetry amplitude Cn0 (aero/asymmetry/cn0 = {values}) on the "
        "flat_spin script, with conventional anti-spin controls only (rocking inhibited) and with pitch "
        "rocking from the recovery action. Conventional recovery: {fail_0}. With pitch rocking: {fail_1}.",
        _RECOVERIES, tuple(np.round(np.linspace(0.0, 0.15, 16), 4).tolist()))),
    _figure("fig14-ensemble", "Flat-spin recovery time against yaw asymmetry (ensemble)", Ensemble(
        "fig14_ensemble",
        "Time to recover from the flat spin (script flat_spin) against the yaw-asymmetry amplitude Cn0 "
        "(aero/asymmetry/cn0 = {values}), {replicates} replicates per point and variant whose recovery "
        "action (systems/pilot/recovery-start-s) is drawn uniformly in {perturb} from each case's own seed "
        "(study {study}, {n_cases} flights). Times are measured from each replicate's recovery action to the "
        "entry into the normal band (then held {hold_s:g} s); a replicate that does not recover within the "
        "record counts as infinitely slow. Upper panel: median and inter-quartile band; lower panel: "
        "fraction recovered. Conventional anti-spin controls only (rocking inhibited): {conventional}. With "
        "pitch rocking from the recovery action: {rocking}.",
        script="flat_spin")),
    _figure("chute-map", "Anti-spin chute sizing map: canopy area x line length", RecoveryMap(
        "chute_map",
        "Flat spin with the anti-spin chute deployed at {recovery_start_s:g} s (script flat_spin_chute, study "
        "{study}, {n_cases} flights): canopy area systems/chute/area-sqft = {x_values} ft2 against line length "
        "systems/chute/line-length-ft = {y_values} ft. Circles: recovered, coloured and labelled with the time "
        "to recover from the deployment (entry into the normal band, then held {hold_s:g} s); crosses: not "
        "recovered (final states: {not_recovered}). {n_recovered} of {n_cases} recover. Smallest recovering "
        "canopy per line length: {smallest}. Times to recover {t_range}.",
        script="flat_spin_chute")),
    _figure("departure-map", "Departure map of the deep-stall entry: cg x elevator", AttractorMap(
        "departure_map",
        "Attractor reached at the end of the deep_stall script (aft-stick entry at 2 s, full forward stick from "
        "12 s, pitch rocking from the recovery action at 40 s, 60 s record) over cg inertia/xcg-frac-cbar = "
        "{x_range} cbar and the entry's elevator stick systems/pilot/entry-stick-norm = {y_range} (-1 = full "
        "aft, full nose-up tail) (Latin hypercube of {n_cases} flights, study {study}, seed {seed}); "
        "the attractor is the final state of the flight metrics (normal: inside the normal band for the "
        "last {hold_s:g} s; otherwise spin, deep stall, high alpha or recovering at the last row). Cases per "
        "attractor: {counts}. By cg band: {bands}.",
        script="deep_stall")),
    _figure("cobra-turbulence", "Cobra in moderate Dryden turbulence: Monte-Carlo spread", Distributions(
        "cobra_turbulence",
        "The Cobra of Fig. 19 (script cobra_turbulence: same entry, Mach 0.40 at 1423 ft, cg 0.36, tail stopped at "
        "-20 deg, same trim and pilot events; issue 23) flown {n_cases} "
        "times in moderate low-altitude Dryden turbulence (Tustin, 30 ft/s at 20 ft AGL, severity 4, on from "
        "0.5 s), each with its own gust sequence (atmosphere/randomseed = the case's seed; study {study}, "
        "seed {seed}). Peak alpha: {peak_alpha_deg}. Heading change: {heading_change_deg}. Speed loss: "
        "{speed_loss_fps}. Peak normal load factor at the cg: {peak_nz_cg_g}; at the pilot: {peak_nz_pilot_g}. "
        "(Median, quartiles and range over the replicates.) Final states: {counts}.",
        script="cobra_turbulence")),
    _figure("fig16", "Training database: 3-D tracks of departures and recoveries", Tracks(
        (("deep stall recovered by rocking", "training/td10_deep_stall_rocking.xml", 5.0),
         ("spin recovered late", "training/td03_spin_late_release.xml", 5.0)),
        "3-D tracks of two flights of the training database (scripts/training/, with ground track and "
        "attitude glyphs), each a departure and its recovery, as the paper's test-pilot flights. (a) {a_name}: "
        "deep-stall departure at cg 0.40 cbar from H0 = {a.initial_altitude_ft:.0f} ft, full forward stick "
        "from 12 s; departure: the deep-stall criterion holds from {a.deep_stall_detection_time_s:.1f} s; "
        "recovery: pitch rocking from {a.recovery_start_s:.0f} s, normal band entered at "
        "{a.recovered_at_s:.1f} s and held (time to recover {a.time_to_recover_s:.1f} s); heading change "
        "{a.heading_change_deg:+.0f} deg, altitude lost {a.altitude_loss_ft:.0f} ft, peak normal load factor "
        "{a.peak_nz_cg_g:.1f} g at the cg and {a.peak_nz_pilot_g:.1f} g at the pilot, final state "
        "{a.final_state}; a marker every {a_markers:g} s. (b) {b_name}: spin departure (cg 0.35 cbar, Cn0 = "
        "0.05) from H0 = {b.initial_altitude_ft:.0f} ft, pro-spin controls held to 30 s; departure: "
        "{b.spin_direction} spin detected at {b.spin_detection_time_s:.1f} s, {b.spin_turns:.1f} turns at "
        "{b.spin_rate_deg_s:.0f} deg/s mean yaw rate; recovery: correct anti-spin controls from "
        "{b.recovery_start_s:.0f} s, normal band entered at {b.recovered_at_s:.1f} s and held (time to recover "
        "{b.time_to_recover_s:.1f} s, including the dive); altitude lost {b.altitude_loss_ft:.0f} ft, peak "
        "normal load factor {b.peak_nz_cg_g:.1f} g at the cg and {b.peak_nz_pilot_g:.1f} g at the pilot, "
        "final state {b.final_state}; a marker every {b_markers:g} s.",
        ("peak_alpha_deg", "time_above_alpha_s", "deep_stall_detection_time_s", "spin_detection_time_s",
         "spin_rate_deg_s", "spin_turns", "recovery_start_s", "recovered_at_s", "time_to_recover_s",
         "heading_change_deg", "altitude_loss_ft", "peak_nz_cg_g", "peak_nz_pilot_g", "final_state"))),
    _figure("fig17", "Deep stall entered in a rolling pull with aft cg and its recovery by pitch rocking", TimeHistory(
        "deep_stall_rolling",
        "Departure into a locked-in deep stall with the cg aft, entered in a spatial manoeuvre (script "
        "deep_stall_rolling): full right roll stick and pedal from 2 s, full aft stick through the roll from "
        "3.5 s; the roll rate peaks at {peak_roll_rate_rad_s:.2f} rad/s at {time_of_peak_roll_rate_s:.1f} s, "
        "alpha reaches {peak_alpha_deg:.1f} deg, the deep-stall criterion holds from "
        "{deep_stall_detection_time_s:.1f} s with the tail at full nose-down from 12 s; pitch rocking from the "
        "recovery action at {recovery_start_s:.1f} s recovers: time to recover {time_to_recover_s:.1f} s from "
        "the recovery action (normal band entered at {recovered_at_s:.1f} s and held), altitude loss "
        "{altitude_loss_ft:.0f} ft. " + _NZ_SENTENCE + "Final state: {final_state}.",
        ("peak_roll_rate_rad_s", "time_of_peak_roll_rate_s", "peak_alpha_deg", "deep_stall_detection_time_s",
         "spin_detection_time_s", "time_above_alpha_s", "time_to_recover_s", "altitude_loss_ft", "peak_nz_cg_g",
         "peak_nz_pilot_g", "final_state"))),
    _figure("fig18", "Flat spin with yaw asymmetry, failed conventional recovery, recovery by rocking", TimeHistory(
        "flat_spin",
        "Flat-spin departure with yaw asymmetry (script flat_spin): the spin criterion holds from "
        "{spin_detection_time_s:.1f} s, {spin_direction} spin at {spin_rate_deg_s:.0f} deg/s mean yaw rate, "
        "{spin_turns:.1f} turns; conventional anti-spin controls from the recovery action at "
        "{recovery_start_s:.1f} s fail, pitch rocking from {rocking_time_s:g} s follows: time to recover "
        "{time_to_recover_s:.1f} s from the recovery action (normal band entered at {recovered_at_s:.1f} s "
        "and held), altitude lost {altitude_loss_ft:.0f} ft. " + _NZ_SENTENCE + "Final state: {final_state}. "
        "Envelope of the steady phase under conventional controls, before the rocking (named window; the "
        "conventional-only flight's drift over 40-120 s is quoted under Fig. 13): {envelopes}.",
        ("spin_detection_time_s", "spin_rate_deg_s", "spin_turns", "time_to_recover_s", "altitude_loss_ft",
         "peak_nz_cg_g", "peak_nz_pilot_g", "final_state"), windows=((40.0, 60.0),))),
    _figure("fig19", "Cobra manoeuvre", TimeHistory(
        "cobra",
        "Cobra from H0 = {initial_altitude_ft:.0f} ft, V0 = {initial_speed_fps:.0f} ft/s (script cobra), "
        "inside the F-16's limits (issue 23): cg 0.36 cbar, AoA limiter overridden, full aft stick against the "
        "tail's -20 deg stop until the pitch rate reverses, then stick neutral (tail -0.3 deg) for the nose-down "
        "and the FCS for the pull-out; the tail stays within the paper's -20...0 deg axis until the FCS is back. "
        "Where it differs from the paper: the paper's entry (Mach 0.49, 544 ft/s, cg 0.35) pulls 10.9 g with "
        "this tail (81 deg alpha; 11.2 g and 89 deg with -25 deg), so the entry is Mach 0.40 and the cg 0.01 cbar "
        "aft (docs/scenarios.md, 'Load factor and the F-16's limits'). Alpha peaks at {peak_alpha_deg:.1f} deg at "
        "{time_of_peak_alpha_s:.2f} s and stays above 30 deg for {time_above_alpha_s:.2f} s; speed loss "
        "{speed_loss_fps:.0f} ft/s; heading change {heading_change_deg:+.1f} deg; altitude change "
        "{altitude_change_ft:+.0f} ft. " + _NZ_SENTENCE + "Final state: {final_state}. Time histories in {id}.png, the "
        "3-D track (a marker and attitude glyph every {markers_every_s:g} s) in {id}-track.png.",
        ("peak_alpha_deg", "time_above_alpha_s", "speed_loss_fps", "heading_change_deg", "altitude_change_ft",
         "peak_nz_cg_g", "time_of_peak_nz_cg_s", "peak_nz_pilot_g", "min_nz_cg_g", "final_state"),
        track=True, markers_every_s=1.0)),
)

"""
Identification from a flight record
===================================

The output-error method of ``docs/identification.md`` on a short flight: a Cobra
flown with two unsteady-aerodynamics constants changed (the "truth"), recorded with
measurement noise, then :func:`~pyjsb_highalpha.identify_flight`
recovers both from the record, with Cramér-Rao standard errors.  The recorded surface
positions drive the model, so the fit sees the aircraft, not the pilot.  On the command
line: ``pyjsb-highalpha identify-flight FLIGHT.csv --script cobra --params P1 P2``.
"""

# %%
# The "flight test"
# -----------------
# The first 5 s of the Cobra (the pull to 88 deg alpha and the push) with the pitch
# channel's time-constant scale and cubic gain changed, plus seeded noise on the
# longitudinal measurements.
import numpy as np

from pyjsb_highalpha import Simulation

TRUTH = {"aero/unsteady/cm/tau-scale": 1.5, "aero/unsteady/cm/k3": 3.0}     # model defaults 1 and 5
NOISE = {"aero/alpha-deg": 0.2, "velocities/q-rad_sec": 0.005, "attitude/theta-deg": 0.1,
         "velocities/vt-fps": 1.0}
flight = Simulation.from_script("cobra", settings=TRUTH).run(until=5.0).to_pandas()
rng = np.random.default_rng(1)
for column, sigma in NOISE.items():
    flight[column] += rng.normal(0.0, sigma, len(flight))
print(len(flight), "samples,", f"{flight['simulation/sim-time-sec'].iloc[-1]:.1f} s")

# %%
# The fit
# -------
# The script gives the aircraft and its run properties; its events are off (the record's
# controls replace the pilot), so the flight's configuration that the script's trim event
# set, the cg and the tail's -20 deg stop, is given as settings.  The initial state of each fitted output is
# estimated too (nuisance parameters ``ic/...``), and ``horizons=()`` fits the whole record
# at once (the Cobra is not chaotic; a spin needs the growing horizons).
from pyjsb_highalpha import identify_flight

fit = identify_flight(flight, script="cobra", params=list(TRUTH),
                      settings={"inertia/xcg-frac-cbar": 0.36, "fcs/elevator/min-deg": -20.0},
                      outputs=list(NOISE), horizons=(),
                      bounds={"aero/unsteady/cm/tau-scale": (0.2, 5.0), "aero/unsteady/cm/k3": (0.0, 20.0)})
for name, truth in TRUTH.items():
    est, se = fit.estimates[name], fit.stderr[name]
    print(f"{name:28s} truth {truth:5.2f}  estimate {est:7.4f} +- {se:.4f}  ({(est - truth) / se:+.1f} sigma)")
print("unidentifiable:", fit.unidentifiable or "none")

# %%
# The record against the identified model, output by output, with the residuals.
fit_figure = fit.plot()

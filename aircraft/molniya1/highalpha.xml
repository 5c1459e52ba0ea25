<?xml version="1.0"?>
<!--
  pyjsb-highalpha's view of molniya1: which JSBSim properties play which role for the Python
  side (pyjsb_highalpha.aircraft.AircraftSpec).  No number lives here that JSBSim also uses:
  the limits, lags and the default cg are named by property and read from the <property value>
  declarations of Systems/molniya1-fcs.xml and molniya1-aero.xml.  Stock JSBSim never reads it.
-->
<highalpha_spec aircraft="molniya1">
  <fileheader>
    <author>pyjsb-highalpha developers</author>
    <license licenseName="MIT" licenseURL="https://opensource.org/licenses/MIT"/>
    <description>Role map of molniya1 for pyjsb-highalpha: surfaces, throttle and thrust, cg, recorded extras.</description>
    <reference refID="TsAGI 2001" author="M. G. Goman, A. V. Khramtsovsky, N. B. Shapiro" title="Aerodynamics Modeling and Dynamics Simulation at High Angles of Attack" date="2001"/>
  </fileheader>

  <!-- reversible controls: positive elevator = trailing edge down = nose down; positive aileron = left
       roll; positive rudder = trailing edge left = nose left.  tau: the surface lag. -->
  <surface name="elevator" command="fcs/elevator-cmd-norm" position="fcs/elevator-pos-deg"
           override="aero/override/elevator-deg" min="fcs/elevator/min-deg" max="fcs/elevator/max-deg"
           rate="fcs/elevator/rate-max-deg_s" tau="fcs/actuator/tau-s"/>
  <surface name="aileron" command="fcs/aileron-cmd-norm" position="fcs/aileron-pos-deg"
           override="aero/override/aileron-deg" min="fcs/aileron/min-deg" max="fcs/aileron/max-deg"
           rate="fcs/aileron/rate-max-deg_s" tau="fcs/actuator/tau-s"/>
  <surface name="rudder" command="fcs/rudder-cmd-norm" position="fcs/rudder-pos-deg"
           override="aero/override/rudder-deg" min="fcs/rudder/min-deg" max="fcs/rudder/max-deg"
           rate="fcs/rudder/rate-max-deg_s" tau="fcs/actuator/tau-s"/>

  <!-- thrust: the propeller's plus, while the integration is suspended (trim), the steady-state balance -->
  <throttle command="fcs/throttle-cmd-norm" thrust="aero/m1/thrust-total-lbs"/>

  <!-- aerodynamic moment reference: per-run cg, fraction of cbar aft of the MAC leading edge
       (negative: the canard aircraft's cg lies ahead of the wing's MAC) -->
  <cg property="inertia/xcg-frac-cbar"/>

  <!-- where the build-up is founded on section data and stall estimates, deg; beyond it the
       tables continue with the flat-plate post-stall model (docs/molniya1.md) -->
  <data_range alpha-min="-20" alpha-max="40" beta-min="-30" beta-max="30"/>

  <record>position/h-agl-ft</record>
  <!-- the seat's specific force (n-pilot-z-norm is a standard column): motion cues (cues), replay accelerations -->
  <record>accelerations/n-pilot-x-norm</record>
  <record>accelerations/n-pilot-y-norm</record>
  <record>aero/m1/canard/alpha-deg</record>
  <record>aero/m1/canard/x</record>
  <record>aero/unsteady/canard/target</record>
  <record>propulsion/engine/thrust-lbs</record>
  <record>propulsion/engine/propeller-rpm</record>
  <record>propulsion/engine/power-hp</record>
</highalpha_spec>

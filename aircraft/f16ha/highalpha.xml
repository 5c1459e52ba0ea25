<?xml version="1.0"?>
<!--
  pyjsb-highalpha's view of f16ha: which JSBSim properties play which role for
  the Python side (pyjsb_highalpha.aircraft.AircraftSpec).  No number lives
  here that JSBSim also uses: limits, the flap schedule, the chute attachment
  and the default cg are named by property and read from the <property value>
  declarations of the aircraft's own files (Systems/fcs-f16ha-params.xml,
  Systems/f16ha-config.xml, the shared systems/antispin-chute.xml), reference
  lengths from <metrics>.  Stock JSBSim never reads this file.

  A second aircraft writes its own highalpha.xml beside its <name>.xml.
-->
<highalpha_spec aircraft="f16ha">
  <fileheader>
    <author>pyjsb-highalpha developers</author>
    <license licenseName="MIT" licenseURL="https://opensource.org/licenses/MIT"/>
    <description>Role map of f16ha for pyjsb-highalpha: surfaces, flap schedule, cg, chute, recorded extras.</description>
    <reference refID="NASA TP-1538" author="L. T. Nguyen, M. E. Ogburn, W. P. Gilbert, K. S. Kibler, P. W. Brown, P. L. Deal" title="Simulator Study of Stall/Post-Stall Characteristics of a Fighter Airplane With Relaxed Longitudinal Static Stability" date="1979"/>
  </fileheader>

  <!-- Actuated surfaces, NASA signs (positive tail = trailing edge down = nose down).
       command: pilot input, -1..1; position: actuator output read by the aerodynamics;
       override: surface position the aerodynamics use when aero/surface-override = 1
       (aero evaluation and trim bypass the actuators); min/max/rate/tau: properties. -->
  <surface name="elevator" command="fcs/elevator-cmd-norm" position="fcs/elevator-pos-deg"
           override="aero/override/elevator-deg" min="fcs/elevator/min-deg" max="fcs/elevator/max-deg"
           rate="fcs/elevator/rate-max-deg_s" tau="fcs/actuator/tau-s"/>
  <surface name="aileron" command="fcs/aileron-cmd-norm" position="fcs/aileron-pos-deg"
           override="aero/override/aileron-deg" min="fcs/aileron/min-deg" max="fcs/aileron/max-deg"
           rate="fcs/aileron/rate-max-deg_s" tau="fcs/actuator/tau-s"/>
  <surface name="rudder" command="fcs/rudder-cmd-norm" position="fcs/rudder-pos-deg"
           override="aero/override/rudder-deg" min="fcs/rudder/min-deg" max="fcs/rudder/max-deg"
           rate="fcs/rudder/rate-max-deg_s" tau="fcs/actuator/tau-s"/>
  <!-- the leading-edge flap has no pilot command: it follows its schedule
       delta = k_alpha * clamp(alpha, alpha_min, alpha_max) + k_qbar_ps * qbar/ps + bias, clipped to min..max -->
  <surface name="lef" position="fcs/lef-pos-deg" override="aero/override/lef-deg"
           min="fcs/lef/min-deg" max="fcs/lef/max-deg" rate="fcs/lef/rate-max-deg_s" tau="fcs/lef/tau-s">
    <schedule k-alpha="fcs/lef/k-alpha-deg_deg" k-qbar-ps="fcs/lef/k-qbar-ps-deg" bias="fcs/lef/bias-deg"
              alpha-min="fcs/lef/alpha-min-deg" alpha-max="fcs/lef/alpha-max-deg"/>
  </surface>

  <throttle command="fcs/throttle-cmd-norm" thrust="propulsion/engine/thrust-lbs"/>

  <!-- centre of gravity: per-run property, fraction of cbar; its value in the XML is the default -->
  <cg property="inertia/xcg-frac-cbar"/>

  <!-- anti-spin chute attachment (structural x aft, y right, z up, in) -->
  <chute attach-x="systems/chute/attach-x-in" attach-y="systems/chute/attach-y-in"
         attach-z="systems/chute/attach-z-in" xcg-ref="systems/chute/xcg-ref-frac-cbar"/>

  <!-- the range the source data cover (NASA TP-1538 wind-tunnel tables), deg; outside it the
       aerodynamics are the model's documented extension (docs/aero-extension.md) -->
  <data_range alpha-min="-20" alpha-max="90" beta-min="-30" beta-max="30"/>

  <!-- recorded by every run when present, after the standard columns -->
  <record>position/h-agl-ft</record>
  <record>accelerations/n-pilot-x-norm</record>
  <record>accelerations/n-pilot-y-norm</record>
  <record>fcs/lef-pos-deg</record>
  <record>propulsion/engine/thrust-lbs</record>
  <record>systems/sprs/mode</record>
  <record>systems/sprs/rocking-active</record>
  <record>systems/pilot/recovery-start-s</record>
</highalpha_spec>

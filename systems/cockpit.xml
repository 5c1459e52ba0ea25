<?xml version="1.0"?>
<!--
  cockpit: the pilot's inceptors (pitch and roll stick, pedals, throttle) in
  millimetres, their forces, and their mapping to the FCS commands
  (aircraft-agnostic; every travel, gradient and breakout is a property that
  the aircraft sets in its parameter system, e.g.
  aircraft/f16ha/Systems/cockpit-params.xml, loaded before this file).
  Load after systems/pilot-programs.xml and before the FCS.  Documentation:
  docs/trainer.md.

  Inceptor signs (the pilot's, as in the paper's control panels):
    cockpit/stick-pitch-mm  X_theta, + aft (pull)        <-> fcs/elevator-cmd-norm - (aft stick is negative)
    cockpit/stick-roll-mm   X_phi,   + right             <-> fcs/aileron-cmd-norm  - (+aileron = left roll)
    cockpit/pedal-mm        X_psi,   + right pedal       <-> fcs/rudder-cmd-norm   - (+rudder = nose left)
    cockpit/throttle-norm   0 idle .. 1 maximum          <-> fcs/throttle-cmd-norm
  A full command (+-1) is the full travel in that direction: aft and forward
  stick travels differ (cockpit/params/stick-pitch-aft-mm, -fwd-mm).

  Two modes:
    cockpit/piloted = 0 (default: every script, every batch run): the positions
      are COMPUTED FROM the commands - the pilot's fcs/A-cmd-norm plus the pilot
      programme systems/pilot/A-cmd-norm, limited to -1..1, i.e. the stick the
      FCS sees (JSBSim's trim input fcs/pitch-trim-cmd-norm is not the stick and
      is left out).  Nothing the FCS or the aerodynamics reads is written, so a
      scripted flight is the same to the last bit with or without this system.
    cockpit/piloted = 1 (the trainer, pyjsb-highalpha fly): the trainer writes
      the inceptor positions as fractions of their travel,
      cockpit/input/{stick-pitch,stick-roll,pedal,throttle}-norm (inceptor signs,
      -1..1, throttle 0..1), and this system writes the FCS commands from them
      every frame (after the script's events, so the pilot has the stick); the
      positions in mm then follow from those commands as above.
  Forces (lbf, same signs as the positions): breakout plus gradient times the
  deflection, sign(x) (F_breakout + k |x|), 0 at neutral: what a pilot must
  push to hold the position (a force-sensing stick reads the force; the model
  records both).
-->
<system name="cockpit">
  <fileheader>
    <author>pyjsb-highalpha developers</author>
    <license licenseName="MIT" licenseURL="https://opensource.org/licenses/MIT"/>
    <description>Cockpit inceptors: stick pitch/roll and pedal positions in mm with force gradient and breakout, throttle; mapping between inceptor positions and the FCS commands (piloted) or positions computed from the commands (scripted)</description>
    <reference refID="TsAGI 2001" author="M. G. Goman, A. V. Khramtsovsky, N. B. Shapiro" title="Aerodynamics Modeling and Dynamics Simulation at High Angles of Attack (cockpit control time histories in mm, Figs. 17-18)" date="2001"/>
  </fileheader>

  <property value="0" unit="1" min="0" max="1" meaning="1: the trainer's inceptor inputs write the FCS commands">cockpit/piloted</property>
  <property value="0" unit="1" min="-1" max="1" meaning="pitch stick input, fraction of travel, + aft">cockpit/input/stick-pitch-norm</property>
  <property value="0" unit="1" min="-1" max="1" meaning="roll stick input, fraction of travel, + right">cockpit/input/stick-roll-norm</property>
  <property value="0" unit="1" min="-1" max="1" meaning="pedal input, fraction of travel, + right pedal">cockpit/input/pedal-norm</property>
  <property value="0" unit="1" min="0" max="1" meaning="throttle lever input, 0 idle .. 1 maximum">cockpit/input/throttle-norm</property>

  <!-- Execution gate, evaluated when read (a named operation inside a template function, as in
       systems/pilot-programs.xml): 1 while piloted and the integration runs (simulation/dt > 0), so
       that JSBSim's trim (run_ic, a script's trim event: dt = 0) adjusts the throttle and pitch trim
       without the pilot's inputs overwriting them. -->
  <function type="template" name="cockpit-gate">
    <description>cockpit gate, evaluated on read</description>
    <product name="cockpit/piloted-active">
      <description>1 while cockpit/piloted = 1 and simulation/dt > 0</description>
      <gt><property>cockpit/piloted</property><value>0.5</value></gt>
      <gt><property>simulation/dt</property><value>0</value></gt>
    </product>
  </function>

  <!-- ===== piloted: inceptor positions -> FCS commands (runs only while cockpit/piloted-active = 1) ===== -->
  <channel name="cockpit inceptors to commands" execute="cockpit/piloted-active">
    <fcs_function name="cockpit/cmd/elevator-norm">
      <description>pitch stick (+ aft, fraction of travel) to fcs/elevator-cmd-norm (aft stick negative)</description>
      <function><max><value>-1</value><min><value>1</value>
        <product><value>-1</value><property>cockpit/input/stick-pitch-norm</property></product></min></max></function>
      <output>fcs/elevator-cmd-norm</output>
    </fcs_function>
    <fcs_function name="cockpit/cmd/aileron-norm">
      <description>roll stick (+ right) to fcs/aileron-cmd-norm (+ = left roll)</description>
      <function><max><value>-1</value><min><value>1</value>
        <product><value>-1</value><property>cockpit/input/stick-roll-norm</property></product></min></max></function>
      <output>fcs/aileron-cmd-norm</output>
    </fcs_function>
    <fcs_function name="cockpit/cmd/rudder-norm">
      <description>pedals (+ right pedal) to fcs/rudder-cmd-norm (+ = nose left)</description>
      <function><max><value>-1</value><min><value>1</value>
        <product><value>-1</value><property>cockpit/input/pedal-norm</property></product></min></max></function>
      <output>fcs/rudder-cmd-norm</output>
    </fcs_function>
    <fcs_function name="cockpit/cmd/throttle-norm">
      <description>throttle lever 0..1 to fcs/throttle-cmd-norm</description>
      <function><max><value>0</value><min><value>1</value>
        <property>cockpit/input/throttle-norm</property></min></max></function>
      <output>fcs/throttle-cmd-norm</output>
    </fcs_function>
  </channel>

  <!-- ===== positions (mm) and forces (lbf) from the commands the FCS sees, evaluated when read =====
       Named operations inside template functions (as the gates above): JSBSim binds each to its
       property and evaluates it when the property is read (the trainer, a recording, an <output>),
       never by itself.  Nothing the flight reads depends on them, so a frame that nobody reads them
       in costs nothing for them (3.8k instructions per frame less than a channel); read after a
       frame they hold the values of that frame's commands. -->
  <function type="template" name="cockpit-stick-pitch-mm">
    <description>pitch stick X_theta, mm, + aft: -(elevator command + programme) times the aft travel (aft) or the forward travel (forward) (evaluated on read)</description>
    <product name="cockpit/stick-pitch-mm" unit="mm" meaning="pitch stick position X_theta, + aft">
      <value>-1</value>
      <max><value>-1</value><min><value>1</value>
        <sum><property>fcs/elevator-cmd-norm</property><property>systems/pilot/elevator-cmd-norm</property></sum></min></max>
      <ifthen>
        <lt><sum><property>fcs/elevator-cmd-norm</property><property>systems/pilot/elevator-cmd-norm</property></sum><value>0</value></lt>
        <property>cockpit/params/stick-pitch-aft-mm</property>
        <property>cockpit/params/stick-pitch-fwd-mm</property>
      </ifthen>
    </product>
  </function>
  <function type="template" name="cockpit-stick-roll-mm">
    <description>roll stick X_phi, mm, + right: -(aileron command + programme) times the roll travel (evaluated on read)</description>
    <product name="cockpit/stick-roll-mm" unit="mm" meaning="roll stick position X_phi, + right">
      <value>-1</value>
      <max><value>-1</value><min><value>1</value>
        <sum><property>fcs/aileron-cmd-norm</property><property>systems/pilot/aileron-cmd-norm</property></sum></min></max>
      <property>cockpit/params/stick-roll-mm</property>
    </product>
  </function>
  <function type="template" name="cockpit-pedal-mm">
    <description>pedals X_psi, mm, + right pedal: -(rudder command + programme) times the pedal travel (evaluated on read)</description>
    <product name="cockpit/pedal-mm" unit="mm" meaning="pedal position X_psi, + right pedal">
      <value>-1</value>
      <max><value>-1</value><min><value>1</value>
        <sum><property>fcs/rudder-cmd-norm</property><property>systems/pilot/rudder-cmd-norm</property></sum></min></max>
      <property>cockpit/params/pedal-mm</property>
    </product>
  </function>
  <function type="template" name="cockpit-throttle-norm">
    <description>throttle lever position, 0 idle .. 1 maximum afterburner (fcs/throttle-cmd-norm) (evaluated on read)</description>
    <!-- times 1, the same double: JSBSim 1.3.3 reads a one-argument operation named inside a
         template function as 0 (tests/test_trainer.py checks the lever against the command) -->
    <product name="cockpit/throttle-norm" unit="1" meaning="throttle lever position, 0 idle .. 1 maximum"><property>fcs/throttle-cmd-norm</property><value>1</value></product>
  </function>
  <function type="template" name="cockpit-stick-pitch-force-lbf">
    <description>pitch stick force, lbf, + pull: sign(x) (breakout + gradient |x|), 0 at neutral (evaluated on read)</description>
    <product name="cockpit/stick-pitch-force-lbf" unit="lbf" meaning="pitch stick force, + pull">
      <sign><property>cockpit/stick-pitch-mm</property></sign>
      <nq><property>cockpit/stick-pitch-mm</property><value>0</value></nq>
      <sum>
        <property>cockpit/params/stick-pitch-breakout-lbf</property>
        <product>
          <abs><property>cockpit/stick-pitch-mm</property></abs>
          <ifthen>
            <gt><property>cockpit/stick-pitch-mm</property><value>0</value></gt>
            <property>cockpit/params/stick-pitch-aft-gradient-lbf_mm</property>
            <property>cockpit/params/stick-pitch-fwd-gradient-lbf_mm</property>
          </ifthen>
        </product>
      </sum>
    </product>
  </function>
  <function type="template" name="cockpit-stick-roll-force-lbf">
    <description>roll stick force, lbf, + right: sign(x) (breakout + gradient |x|) (evaluated on read)</description>
    <product name="cockpit/stick-roll-force-lbf" unit="lbf" meaning="roll stick force, + right">
      <sign><property>cockpit/stick-roll-mm</property></sign>
      <nq><property>cockpit/stick-roll-mm</property><value>0</value></nq>
      <sum>
        <property>cockpit/params/stick-roll-breakout-lbf</property>
        <product><abs><property>cockpit/stick-roll-mm</property></abs>
          <property>cockpit/params/stick-roll-gradient-lbf_mm</property></product>
      </sum>
    </product>
  </function>
  <function type="template" name="cockpit-pedal-force-lbf">
    <description>pedal force, lbf, + right pedal: sign(x) (breakout + gradient |x|) (evaluated on read)</description>
    <product name="cockpit/pedal-force-lbf" unit="lbf" meaning="pedal force, + right pedal">
      <sign><property>cockpit/pedal-mm</property></sign>
      <nq><property>cockpit/pedal-mm</property><value>0</value></nq>
      <sum>
        <property>cockpit/params/pedal-breakout-lbf</property>
        <product><abs><property>cockpit/pedal-mm</property></abs>
          <property>cockpit/params/pedal-gradient-lbf_mm</property></product>
      </sum>
    </product>
  </function>
</system>

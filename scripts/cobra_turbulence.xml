<?xml version="1.0"?>
<!--
  cobra_turbulence.xml - the Cobra of scripts/cobra.xml (the paper's Fig. 19)
  flown in moderate low-altitude Dryden turbulence, for the turbulence
  Monte-Carlo study (pyjsb_highalpha/batch/studies/cobra_turbulence.toml).

  Same initial state, trim and pilot events as cobra.xml.  The turbulence is
  switched on by an event at t = 0.5 s, after the t = 0 trim (the trim is
  flown in still air): JSBSim's Tustin-discretised Dryden model
  (atmosphere/turb-type 4, MIL-F-8785C) with 30 ft/s wind 20 ft above ground
  (the intensity below 1,000 ft AGL) and severity 4 (moderate, 10^-3).  The
  gust sequence is drawn from JSBSim's random generator, seeded by
  atmosphere/randomseed (declared here; the study overrides it per case, the
  command line with - -set atmosphere/randomseed=N).  See docs/turbulence.md.

  Entry (init_cobra_9g): H0 = 1423 ft as in the paper, Mach 0.40 (444 ft/s,
  487 km/h) instead of its Mach 0.49, flight-path angle 0, wings level, trimmed
  by JSBSim's own longitudinal trim with the augmented FCS.  The speed follows
  from Nz = qbar S C_N / W: at the g peak (alpha 40 deg, 1.1 s into the pull)
  the effective C_N is 2.77 and qbar 0.82 of the entry's, so Nz = 0.033 g per
  lbf/ft^2 of entry qbar and 8.8 g needs qbar <= 265 lbf/ft^2 (Mach 0.43 here);
  Mach 0.40 (225 lbf/ft^2) gives 7.5 g, leaving room for gusts (7.2-8.0 g in
  the turbulence ensemble).  The real Cobra is entered slower still, at about
  400-450 km/h (the figure quoted in issue 23, an assumption not checked
  against a primary source here).
  cg 0.36 cbar (0.35 in the paper's entry): with the tail stopped at -20 deg
  the pull peaks at 82-84 deg at cg 0.35 from any entry Mach 0.34-0.49 at this
  altitude (85 deg only above about 15,000 ft); 0.01 cbar aft gives 88 deg
  (docs/scenarios.md, "Load factor and the F-16's limits").
  The pilot:
    t = 0      tail's nose-up stop at the axis, fcs/elevator/min-deg = -20;
    t = 2.0 s  manual pitch override on (AoA limiter overridden), throttle
               0.25, full aft stick: the tail goes to its -20 deg stop;
    pitch rate reverses (nose stops rising): stick neutral, the tail back to
               its trim, -0.3 deg (within -20 ... 0 the nose-down moment above
               alpha ~62 deg is largest at 0);
    alpha < 15 deg on the way down: override off (augmented FCS back), full
               throttle, right aileron to level the wings (the measured yaw
               asymmetry of the NASA data rolls the aircraft left at alpha
               55-85 deg); stick neutral: the FCS flies the pull-out;
    wings level: aileron neutral.
  Expected (measured): 7.5 g at the cg, alpha 88 deg at 4.3 s, back below
  15 deg 4 s after the pull, about 55 % of the airspeed lost, altitude kept
  (never below the entry), heading within 10 deg.
  Runs in stock JSBSim: jsbsim - -root=. - -script=scripts/cobra_turbulence.xml
-->
<runscript name="cobra_turbulence">
  <description>Cobra manoeuvre from Mach 0.40 at 1423 ft, cg 0.36, tail stopped at -20 deg, in moderate Dryden turbulence from 0.5 s</description>
  <use aircraft="f16ha" initialize="init_cobra_9g"/>
  <run start="0.0" end="15.0" dt="0.0083333333333">
    <!-- airframe integration: third-order Adams-Bashforth for the rates, the velocity, the attitude and the
         position (JSBSim's default is rectangular Euler for the rates and the attitude: first order); the
         Python runner's default too (docs/numerics.md) -->
    <property value="4"> simulation/integrator/rate/rotational </property>
    <property value="4"> simulation/integrator/rate/translational </property>
    <property value="4"> simulation/integrator/position/rotational </property>
    <property value="4"> simulation/integrator/position/translational </property>
    <property value="7"> atmosphere/randomseed </property>
    <event name="trim">
      <description>cg 0.36 cbar, tail's nose-up stop at -20 deg (the paper's Fig. 19 axis), longitudinal trim</description>
      <condition> simulation/sim-time-sec ge 0.0 </condition>
      <set name="inertia/xcg-frac-cbar" value="0.36"/>
      <set name="fcs/elevator/min-deg" value="-20.0"/>
      <set name="simulation/do_simple_trim" value="0"/>
    </event>
    <event name="turbulence">
      <description>after the trim: moderate low-altitude Dryden turbulence (Tustin), 30 ft/s at 20 ft, severity 4</description>
      <condition> simulation/sim-time-sec ge 0.5 </condition>
      <set name="atmosphere/turb-type" value="4"/>
      <set name="atmosphere/turbulence/milspec/windspeed_at_20ft_AGL-fps" value="30"/>
      <set name="atmosphere/turbulence/milspec/severity" value="4"/>
      <notify/>
    </event>
    <event name="pull">
      <description>manual pitch override on, throttle 0.25, full aft stick (tail to its -20 deg stop)</description>
      <condition> simulation/sim-time-sec ge 2.0 </condition>
      <set name="fcs/pitch-override" value="1"/>
      <set name="fcs/throttle-cmd-norm" value="0.25"/>
      <set name="fcs/elevator-cmd-norm" value="-1.0" action="FG_RAMP" tc="0.3"/>
      <notify/>
    </event>
    <event name="push">
      <description>pitch rate reversed: stick neutral, the tail back to its trim (-0.3 deg) to bring the nose down</description>
      <condition>
        simulation/sim-time-sec ge 2.5
        velocities/q-rad_sec le 0.0
      </condition>
      <set name="fcs/elevator-cmd-norm" value="0.0" action="FG_RAMP" tc="0.3"/>
      <notify/>
    </event>
    <event name="recovered">
      <description>alpha below 15 deg: override off, full power, roll the wings level; the FCS flies the pull-out</description>
      <condition>
        simulation/sim-time-sec ge 4.2
        aero/alpha-deg le 15.0
      </condition>
      <set name="fcs/pitch-override" value="0"/>
      <set name="fcs/throttle-cmd-norm" value="1.0"/>
      <set name="fcs/aileron-cmd-norm" value="-0.6" action="FG_RAMP" tc="0.3"/>
      <notify/>
    </event>
    <event name="wings-level">
      <condition>
        simulation/sim-time-sec ge 5.0
        attitude/phi-deg ge -5.0
      </condition>
      <set name="fcs/aileron-cmd-norm" value="0.0" action="FG_RAMP" tc="0.3"/>
      <notify/>
    </event>
  </run>
</runscript>

<?xml version="1.0"?>
<!--
  Pilot programmes: stick and pedal inputs for scripts (holds, doublets,
  rocking by hand), as JSBSim components driven by properties, so that a
  script sets a few properties in one event instead of writing a chain of
  timed events.  Stock-JSBSim compatible.  Documentation and event snippets:
  docs/spin-recovery.md.

  For each axis A in {elevator, aileron, rudder} (normalised units, the sign
  convention of fcs/A-cmd-norm; aft stick is negative elevator):
    hold     systems/pilot/A-hold-norm        value held on [start, start + duration)
             systems/pilot/A-hold-start-s
             systems/pilot/A-hold-duration-s
    doublet  systems/pilot/A-doublet-amp-norm +amp on [start, start + width),
             systems/pilot/A-doublet-start-s  -amp on [start + width, start + 2 width)
             systems/pilot/A-doublet-width-s
    rocking  systems/pilot/A-rock-amp-norm    amp * sin(2 pi (t - start) / period)
             systems/pilot/A-rock-period-s    on [start, start + cycles * period);
             systems/pilot/A-rock-start-s     A-rock-square = 1 gives the square
             systems/pilot/A-rock-cycles      wave amp * sign(sin(...)) instead
             systems/pilot/A-rock-square
  Output: systems/pilot/A-cmd-norm = hold + doublet + rocking, limited to [-1, 1],
  which the FCS adds to the pilot's fcs/A-cmd-norm.
  Times are simulation times (simulation/sim-time-sec), s; all amplitudes default
  to 0 (no input).
-->
<system name="pilot-programs">
  <fileheader>
    <author>pyjsb-highalpha developers</author>
    <license licenseName="MIT" licenseURL="https://opensource.org/licenses/MIT"/>
    <description>Pilot programmes for scripts: stick and pedal holds, doublets and rocking by hand</description>
    <reference refID="TsAGI 2001" author="M. G. Goman, A. V. Khramtsovsky, N. B. Shapiro" title="Aerodynamics Modeling and Dynamics Simulation at High Angles of Attack (pilot-applied pitch rocking, Figs. 12-14)" date="2001"/>
  </fileheader>

  <!-- ===== elevator: pitch stick (aft stick negative, as fcs/elevator-cmd-norm) ===== -->
  <property value="0">systems/pilot/elevator-hold-norm</property>
  <property value="0">systems/pilot/elevator-hold-start-s</property>
  <property value="0">systems/pilot/elevator-hold-duration-s</property>
  <property value="0">systems/pilot/elevator-doublet-amp-norm</property>
  <property value="0">systems/pilot/elevator-doublet-start-s</property>
  <property value="1">systems/pilot/elevator-doublet-width-s</property>
  <property value="0">systems/pilot/elevator-rock-amp-norm</property>
  <property value="2">systems/pilot/elevator-rock-period-s</property>
  <property value="0">systems/pilot/elevator-rock-start-s</property>
  <property value="0">systems/pilot/elevator-rock-cycles</property>
  <property value="0">systems/pilot/elevator-rock-square</property>

  <!-- ===== aileron: roll stick (as fcs/aileron-cmd-norm) ===== -->
  <property value="0">systems/pilot/aileron-hold-norm</property>
  <property value="0">systems/pilot/aileron-hold-start-s</property>
  <property value="0">systems/pilot/aileron-hold-duration-s</property>
  <property value="0">systems/pilot/aileron-doublet-amp-norm</property>
  <property value="0">systems/pilot/aileron-doublet-start-s</property>
  <property value="1">systems/pilot/aileron-doublet-width-s</property>
  <property value="0">systems/pilot/aileron-rock-amp-norm</property>
  <property value="2">systems/pilot/aileron-rock-period-s</property>
  <property value="0">systems/pilot/aileron-rock-start-s</property>
  <property value="0">systems/pilot/aileron-rock-cycles</property>
  <property value="0">systems/pilot/aileron-rock-square</property>

  <!-- ===== rudder: pedals (as fcs/rudder-cmd-norm) ===== -->
  <property value="0">systems/pilot/rudder-hold-norm</property>
  <property value="0">systems/pilot/rudder-hold-start-s</property>
  <property value="0">systems/pilot/rudder-hold-duration-s</property>
  <property value="0">systems/pilot/rudder-doublet-amp-norm</property>
  <property value="0">systems/pilot/rudder-doublet-start-s</property>
  <property value="1">systems/pilot/rudder-doublet-width-s</property>
  <property value="0">systems/pilot/rudder-rock-amp-norm</property>
  <property value="2">systems/pilot/rudder-rock-period-s</property>
  <property value="0">systems/pilot/rudder-rock-start-s</property>
  <property value="0">systems/pilot/rudder-rock-cycles</property>
  <property value="0">systems/pilot/rudder-rock-square</property>

  <!-- Execution gate, evaluated when read (named operations inside a template function,
       which JSBSim binds to their properties but never runs by itself): 1 while any
       programme amplitude is non-zero.  Only then do the programmes run (one channel, all
       three axes; an axis without a programme computes 0); the frame after the last one
       ends, the idle channel (run only while systems/pilot/was-active = 1) sets the three
       outputs to 0 once.  With no programme, the system costs one gate read per frame. -->
  <property value="0">systems/pilot/was-active</property>
  <function type="template" name="pilot-programme-gate">
    <description>programme gates, evaluated on read</description>
    <max name="systems/pilot/active">
      <description>1 while any hold, doublet or rocking amplitude of any axis is non-zero</description>
      <max name="systems/pilot/elevator-active">
        <description>1 while an elevator hold, doublet or rocking amplitude is non-zero</description>
        <nq><property>systems/pilot/elevator-hold-norm</property><value>0</value></nq>
        <nq><property>systems/pilot/elevator-doublet-amp-norm</property><value>0</value></nq>
        <nq><property>systems/pilot/elevator-rock-amp-norm</property><value>0</value></nq>
      </max>
      <max name="systems/pilot/aileron-active">
        <description>1 while an aileron hold, doublet or rocking amplitude is non-zero</description>
        <nq><property>systems/pilot/aileron-hold-norm</property><value>0</value></nq>
        <nq><property>systems/pilot/aileron-doublet-amp-norm</property><value>0</value></nq>
        <nq><property>systems/pilot/aileron-rock-amp-norm</property><value>0</value></nq>
      </max>
      <max name="systems/pilot/rudder-active">
        <description>1 while a rudder hold, doublet or rocking amplitude is non-zero</description>
        <nq><property>systems/pilot/rudder-hold-norm</property><value>0</value></nq>
        <nq><property>systems/pilot/rudder-doublet-amp-norm</property><value>0</value></nq>
        <nq><property>systems/pilot/rudder-rock-amp-norm</property><value>0</value></nq>
      </max>
    </max>
  </function>

  <channel name="pilot programmes" execute="systems/pilot/active">
    <fcs_function name="systems/pilot/programme-ran">
      <description>1: a programme ran this frame (arms the idle channel)</description>
      <function><value>1</value></function>
      <output>systems/pilot/was-active</output>
    </fcs_function>
    <!-- elevator -->
    <fcs_function name="systems/pilot/elevator-hold-out-norm">
      <description>elevator hold: hold-norm on [start, start + duration)</description>
      <function><product><property>systems/pilot/elevator-hold-norm</property>
        <and><ge><property>simulation/sim-time-sec</property><property>systems/pilot/elevator-hold-start-s</property></ge><lt><property>simulation/sim-time-sec</property><sum><property>systems/pilot/elevator-hold-start-s</property><property>systems/pilot/elevator-hold-duration-s</property></sum></lt></and></product></function>
    </fcs_function>
    <fcs_function name="systems/pilot/elevator-doublet-out-norm">
      <description>elevator doublet: +amp then -amp, each half lasting width-s</description>
      <function><product><property>systems/pilot/elevator-doublet-amp-norm</property>
        <difference>
          <and><ge><property>simulation/sim-time-sec</property><property>systems/pilot/elevator-doublet-start-s</property></ge><lt><property>simulation/sim-time-sec</property><sum><property>systems/pilot/elevator-doublet-start-s</property><property>systems/pilot/elevator-doublet-width-s</property></sum></lt></and>
          <and><ge><property>simulation/sim-time-sec</property><sum><property>systems/pilot/elevator-doublet-start-s</property><property>systems/pilot/elevator-doublet-width-s</property></sum></ge><lt><property>simulation/sim-time-sec</property><sum><property>systems/pilot/elevator-doublet-start-s</property><property>systems/pilot/elevator-doublet-width-s</property><property>systems/pilot/elevator-doublet-width-s</property></sum></lt></and>
        </difference></product></function>
    </fcs_function>
    <fcs_function name="systems/pilot/elevator-rock-out-norm">
      <description>elevator rocking by hand: amp*sin(2 pi (t - start)/period) (or its sign) for cycles periods</description>
      <function><product><property>systems/pilot/elevator-rock-amp-norm</property>
        <and><ge><property>simulation/sim-time-sec</property><property>systems/pilot/elevator-rock-start-s</property></ge><lt><property>simulation/sim-time-sec</property><sum><property>systems/pilot/elevator-rock-start-s</property><product><property>systems/pilot/elevator-rock-cycles</property><max><property>systems/pilot/elevator-rock-period-s</property><value>0.001</value></max></product></sum></lt></and>
        <ifthen><property>systems/pilot/elevator-rock-square</property>
          <ifthen><ge><sin><product><value>6.283185307179586</value><quotient><difference><property>simulation/sim-time-sec</property><property>systems/pilot/elevator-rock-start-s</property></difference><max><property>systems/pilot/elevator-rock-period-s</property><value>0.001</value></max></quotient></product></sin><value>0</value></ge><value>1</value><value>-1</value></ifthen>
          <sin><product><value>6.283185307179586</value><quotient><difference><property>simulation/sim-time-sec</property><property>systems/pilot/elevator-rock-start-s</property></difference><max><property>systems/pilot/elevator-rock-period-s</property><value>0.001</value></max></quotient></product></sin></ifthen></product></function>
    </fcs_function>
    <summer name="systems/pilot/elevator-cmd-norm">
      <description>elevator programme total, normalised</description>
      <input>systems/pilot/elevator-hold-out-norm</input>
      <input>systems/pilot/elevator-doublet-out-norm</input>
      <input>systems/pilot/elevator-rock-out-norm</input>
      <clipto><min>-1</min><max>1</max></clipto>
    </summer>

    <!-- aileron -->
    <fcs_function name="systems/pilot/aileron-hold-out-norm">
      <description>aileron hold: hold-norm on [start, start + duration)</description>
      <function><product><property>systems/pilot/aileron-hold-norm</property>
        <and><ge><property>simulation/sim-time-sec</property><property>systems/pilot/aileron-hold-start-s</property></ge><lt><property>simulation/sim-time-sec</property><sum><property>systems/pilot/aileron-hold-start-s</property><property>systems/pilot/aileron-hold-duration-s</property></sum></lt></and></product></function>
    </fcs_function>
    <fcs_function name="systems/pilot/aileron-doublet-out-norm">
      <description>aileron doublet: +amp then -amp, each half lasting width-s</description>
      <function><product><property>systems/pilot/aileron-doublet-amp-norm</property>
        <difference>
          <and><ge><property>simulation/sim-time-sec</property><property>systems/pilot/aileron-doublet-start-s</property></ge><lt><property>simulation/sim-time-sec</property><sum><property>systems/pilot/aileron-doublet-start-s</property><property>systems/pilot/aileron-doublet-width-s</property></sum></lt></and>
          <and><ge><property>simulation/sim-time-sec</property><sum><property>systems/pilot/aileron-doublet-start-s</property><property>systems/pilot/aileron-doublet-width-s</property></sum></ge><lt><property>simulation/sim-time-sec</property><sum><property>systems/pilot/aileron-doublet-start-s</property><property>systems/pilot/aileron-doublet-width-s</property><property>systems/pilot/aileron-doublet-width-s</property></sum></lt></and>
        </difference></product></function>
    </fcs_function>
    <fcs_function name="systems/pilot/aileron-rock-out-norm">
      <description>aileron rocking by hand: amp*sin(2 pi (t - start)/period) (or its sign) for cycles periods</description>
      <function><product><property>systems/pilot/aileron-rock-amp-norm</property>
        <and><ge><property>simulation/sim-time-sec</property><property>systems/pilot/aileron-rock-start-s</property></ge><lt><property>simulation/sim-time-sec</property><sum><property>systems/pilot/aileron-rock-start-s</property><product><property>systems/pilot/aileron-rock-cycles</property><max><property>systems/pilot/aileron-rock-period-s</property><value>0.001</value></max></product></sum></lt></and>
        <ifthen><property>systems/pilot/aileron-rock-square</property>
          <ifthen><ge><sin><product><value>6.283185307179586</value><quotient><difference><property>simulation/sim-time-sec</property><property>systems/pilot/aileron-rock-start-s</property></difference><max><property>systems/pilot/aileron-rock-period-s</property><value>0.001</value></max></quotient></product></sin><value>0</value></ge><value>1</value><value>-1</value></ifthen>
          <sin><product><value>6.283185307179586</value><quotient><difference><property>simulation/sim-time-sec</property><property>systems/pilot/aileron-rock-start-s</property></difference><max><property>systems/pilot/aileron-rock-period-s</property><value>0.001</value></max></quotient></product></sin></ifthen></product></function>
    </fcs_function>
    <summer name="systems/pilot/aileron-cmd-norm">
      <description>aileron programme total, normalised</description>
      <input>systems/pilot/aileron-hold-out-norm</input>
      <input>systems/pilot/aileron-doublet-out-norm</input>
      <input>systems/pilot/aileron-rock-out-norm</input>
      <clipto><min>-1</min><max>1</max></clipto>
    </summer>

    <!-- rudder -->
    <fcs_function name="systems/pilot/rudder-hold-out-norm">
      <description>rudder hold: hold-norm on [start, start + duration)</description>
      <function><product><property>systems/pilot/rudder-hold-norm</property>
        <and><ge><property>simulation/sim-time-sec</property><property>systems/pilot/rudder-hold-start-s</property></ge><lt><property>simulation/sim-time-sec</property><sum><property>systems/pilot/rudder-hold-start-s</property><property>systems/pilot/rudder-hold-duration-s</property></sum></lt></and></product></function>
    </fcs_function>
    <fcs_function name="systems/pilot/rudder-doublet-out-norm">
      <description>rudder doublet: +amp then -amp, each half lasting width-s</description>
      <function><product><property>systems/pilot/rudder-doublet-amp-norm</property>
        <difference>
          <and><ge><property>simulation/sim-time-sec</property><property>systems/pilot/rudder-doublet-start-s</property></ge><lt><property>simulation/sim-time-sec</property><sum><property>systems/pilot/rudder-doublet-start-s</property><property>systems/pilot/rudder-doublet-width-s</property></sum></lt></and>
          <and><ge><property>simulation/sim-time-sec</property><sum><property>systems/pilot/rudder-doublet-start-s</property><property>systems/pilot/rudder-doublet-width-s</property></sum></ge><lt><property>simulation/sim-time-sec</property><sum><property>systems/pilot/rudder-doublet-start-s</property><property>systems/pilot/rudder-doublet-width-s</property><property>systems/pilot/rudder-doublet-width-s</property></sum></lt></and>
        </difference></product></function>
    </fcs_function>
    <fcs_function name="systems/pilot/rudder-rock-out-norm">
      <description>rudder rocking by hand: amp*sin(2 pi (t - start)/period) (or its sign) for cycles periods</description>
      <function><product><property>systems/pilot/rudder-rock-amp-norm</property>
        <and><ge><property>simulation/sim-time-sec</property><property>systems/pilot/rudder-rock-start-s</property></ge><lt><property>simulation/sim-time-sec</property><sum><property>systems/pilot/rudder-rock-start-s</property><product><property>systems/pilot/rudder-rock-cycles</property><max><property>systems/pilot/rudder-rock-period-s</property><value>0.001</value></max></product></sum></lt></and>
        <ifthen><property>systems/pilot/rudder-rock-square</property>
          <ifthen><ge><sin><product><value>6.283185307179586</value><quotient><difference><property>simulation/sim-time-sec</property><property>systems/pilot/rudder-rock-start-s</property></difference><max><property>systems/pilot/rudder-rock-period-s</property><value>0.001</value></max></quotient></product></sin><value>0</value></ge><value>1</value><value>-1</value></ifthen>
          <sin><product><value>6.283185307179586</value><quotient><difference><property>simulation/sim-time-sec</property><property>systems/pilot/rudder-rock-start-s</property></difference><max><property>systems/pilot/rudder-rock-period-s</property><value>0.001</value></max></quotient></product></sin></ifthen></product></function>
    </fcs_function>
    <summer name="systems/pilot/rudder-cmd-norm">
      <description>rudder programme total, normalised</description>
      <input>systems/pilot/rudder-hold-out-norm</input>
      <input>systems/pilot/rudder-doublet-out-norm</input>
      <input>systems/pilot/rudder-rock-out-norm</input>
      <clipto><min>-1</min><max>1</max></clipto>
    </summer>
  </channel>

  <channel name="pilot programme idle" execute="systems/pilot/was-active">
    <switch name="systems/pilot/idle/elevator">
      <default value="systems/pilot/elevator-cmd-norm"/>
      <test value="0"> systems/pilot/elevator-active lt 0.5 </test>
      <output>systems/pilot/elevator-cmd-norm</output>
    </switch>
    <switch name="systems/pilot/idle/aileron">
      <default value="systems/pilot/aileron-cmd-norm"/>
      <test value="0"> systems/pilot/aileron-active lt 0.5 </test>
      <output>systems/pilot/aileron-cmd-norm</output>
    </switch>
    <switch name="systems/pilot/idle/rudder">
      <default value="systems/pilot/rudder-cmd-norm"/>
      <test value="0"> systems/pilot/rudder-active lt 0.5 </test>
      <output>systems/pilot/rudder-cmd-norm</output>
    </switch>
    <fcs_function name="systems/pilot/idle/was-active">
      <description>keeps this channel running while a programme runs, stops it after the frame that zeroed the outputs</description>
      <function><property>systems/pilot/active</property></function>
      <output>systems/pilot/was-active</output>
    </fcs_function>
  </channel>
</system>

<?xml version="1.0"?>
<!--
  f16ha parameters of the shared flight-control system systems/fcs-highalpha.xml
  (load this system before fcs-highalpha).  All values are settable from scripts
  and from the command line (- -set PROP=VALUE); docs/fcs.md explains each one.
  Surface limits, rates and actuator lag: NASA TP-1538 / University of Minnesota
  F-16 model; leading-edge flap schedule and actuator: NASA TP-1538, Stevens &
  Lewis; limiter and damper gains: this project (docs/fcs.md, design at
  500 ft/s, 15,000 ft, xcg 0.30 and 0.35 cbar).
-->
<system name="fcs-f16ha-params">
 <fileheader>
  <author>pyjsb-highalpha developers</author>
  <license licenseName="MIT" licenseURL="https://opensource.org/licenses/MIT"/>
  <description>f16ha parameters of systems/fcs-highalpha.xml: actuator limits, rates and lags, leading-edge-flap schedule, limiter and damper gains, gear rate</description>
  <reference refID="NASA TP-1538" author="L. T. Nguyen, M. E. Ogburn, W. P. Gilbert, K. S. Kibler, P. W. Brown, P. L. Deal" title="Simulator Study of Stall/Post-Stall Characteristics of a Fighter Airplane With Relaxed Longitudinal Static Stability (surface limits, rates and actuator lag, leading-edge-flap schedule)" date="1979"/>
  <reference refID="UMN F-16" author="R. S. Russell" title="Non-linear F-16 Simulation using Simulink and Matlab, University of Minnesota (surface limits, rates and actuator lag)" date="2003"/>
  <reference refID="ISBN 0-471-37145-9" author="B. L. Stevens, F. L. Lewis" title="Aircraft Control and Simulation, 2nd ed., Wiley (leading-edge-flap schedule and actuator)" date="2003"/>
 </fileheader>

 <!-- actuators: first-order lag, rate and position limits -->
 <property value="0.0495" unit="s" min="0" max="1" meaning="time constant of the surface actuators' first-order lag">fcs/actuator/tau-s</property>
 <property value="25.0" unit="deg" min="0" max="90" meaning="horizontal tail travel, trailing edge down">fcs/elevator/max-deg</property>
 <property value="-25.0" unit="deg" min="-90" max="0" meaning="horizontal tail travel, trailing edge up">fcs/elevator/min-deg</property>
 <property value="60.0" unit="deg/s" min="0" max="1000" meaning="horizontal tail rate limit">fcs/elevator/rate-max-deg_s</property>
 <property value="21.5" unit="deg" min="0" max="90" meaning="aileron travel, positive (left roll)">fcs/aileron/max-deg</property>
 <property value="-21.5" unit="deg" min="-90" max="0" meaning="aileron travel, negative">fcs/aileron/min-deg</property>
 <property value="80.0" unit="deg/s" min="0" max="1000" meaning="aileron rate limit">fcs/aileron/rate-max-deg_s</property>
 <property value="30.0" unit="deg" min="0" max="90" meaning="rudder travel, positive (nose left)">fcs/rudder/max-deg</property>
 <property value="-30.0" unit="deg" min="-90" max="0" meaning="rudder travel, negative">fcs/rudder/min-deg</property>
 <property value="120.0" unit="deg/s" min="0" max="1000" meaning="rudder rate limit">fcs/rudder/rate-max-deg_s</property>

 <!-- leading-edge flap: schedule 1.38 alpha - 9.05 qbar/ps + 1.45 deg, 0..25 deg,
      actuator lag 0.136 s, 25 deg/s; scheduling alpha clamped to -20..45 deg
      (the range of the NASA flap tables) -->
 <property value="1.38" unit="deg/deg" meaning="leading-edge-flap schedule: gain on alpha">fcs/lef/k-alpha-deg_deg</property>
 <property value="-9.05" unit="deg" meaning="leading-edge-flap schedule: gain on qbar/ps">fcs/lef/k-qbar-ps-deg</property>
 <property value="1.45" unit="deg" meaning="leading-edge-flap schedule: bias">fcs/lef/bias-deg</property>
 <property value="-20.0" unit="deg" meaning="leading-edge-flap schedule: lowest scheduling alpha">fcs/lef/alpha-min-deg</property>
 <property value="45.0" unit="deg" meaning="leading-edge-flap schedule: highest scheduling alpha">fcs/lef/alpha-max-deg</property>
 <property value="0.0" unit="deg" meaning="leading-edge flap travel, up limit">fcs/lef/min-deg</property>
 <property value="25.0" unit="deg" meaning="leading-edge flap travel, down limit">fcs/lef/max-deg</property>
 <property value="0.136" unit="s" min="0" max="10" meaning="time constant of the leading-edge flap actuator">fcs/lef/tau-s</property>
 <property value="25.0" unit="deg/s" min="0" max="1000" meaning="leading-edge flap rate limit">fcs/lef/rate-max-deg_s</property>

 <!-- augmented pitch law and limiter -->
 <property value="25.0" unit="deg" min="0" max="90" meaning="AoA limiter upper limit (90 = limiter off)">fcs/limiter/alpha-limit-deg</property>
 <property value="-10.0">fcs/limiter/alpha-min-deg</property>
 <property value="2.0">fcs/limiter/alpha-gain-g_deg</property>
 <property value="0.3">fcs/limiter/alpha-lead-s</property>
 <property value="9.0" unit="g" min="1" max="15" meaning="g limiter positive limit">fcs/limiter/nz-limit-g</property>
 <property value="-3.0" unit="g" min="-10" max="1" meaning="g limiter negative limit">fcs/limiter/nz-min-g</property>
 <property value="9.0">fcs/pitch/stick-gain-g</property>
 <property value="0.5">fcs/pitch/k-alpha-deg_deg</property>
 <property value="0.3">fcs/pitch/kq-deg_deg_s</property>
 <property value="2.0">fcs/pitch/kp-deg_g</property>
 <property value="4.0" unit="deg/(g*s)" meaning="integral gain of the augmented pitch law">fcs/pitch/ki-deg_g_s</property>
 <property value="2.0" unit="g" meaning="magnitude limit of the pitch error fed to the integrator">fcs/pitch/error-int-limit-g</property>

 <!-- lateral-directional dampers -->
 <property value="0.08">fcs/roll/kp-deg_deg_s</property>
 <property value="0.5">fcs/yaw/kr-deg_deg_s</property>
 <property value="1.0">fcs/yaw/washout-tau-s</property>
 <property value="0.0">fcs/yaw/k-ari-deg_deg</property>

 <!-- landing gear extension/retraction rate (5 s cycle) -->
 <property value="0.2">gear/rate-norm_s</property>
</system>

<?xml version="1.0"?>
<!-- Cobra entry (the paper's Fig. 19): H0 = 1423 ft, Mach 0.49, flight-path angle 0, wings level. -->
<initialize name="init_cobra">
  <fileheader>
    <author>pyjsb-highalpha developers</author>
    <license licenseName="MIT" licenseURL="https://opensource.org/licenses/MIT"/>
    <description>f16ha initial condition: Cobra entry, 1423 ft, Mach 0.49, level</description>
    <reference refID="TsAGI 2001" author="M. G. Goman, A. V. Khramtsovsky, N. B. Shapiro" title="Aerodynamics Modeling and Dynamics Simulation at High Angles of Attack (Cobra entry condition of Fig. 19)" date="2001"/>
    <reference refID="UUBW" author="n/a" title="Zhukovsky airfield (ICAO UUBW), the TsAGI flight-test airfield: position of the runway and its heading" date="n/a"/>
  </fileheader>

  <latitude unit="DEG"> 55.57 </latitude>
  <longitude unit="DEG"> 38.15 </longitude>
  <altitude unit="FT"> 1423.0 </altitude>
  <mach> 0.49 </mach>
  <gamma unit="DEG"> 0.0 </gamma>
  <alpha unit="DEG"> 4.0 </alpha>
  <beta unit="DEG"> 0.0 </beta>
  <phi unit="DEG"> 0.0 </phi>
  <psi unit="DEG"> 90.0 </psi>
</initialize>

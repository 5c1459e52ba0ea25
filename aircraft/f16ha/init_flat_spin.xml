<?xml version="1.0"?>
<!-- Flat-spin entry (scripts/flat_spin.xml, flat_spin_auto.xml): 40,000 ft, Mach 0.45,
     flight-path angle 0, wings level, heading east.  Trimmed by the script. -->
<initialize name="init_flat_spin">
  <fileheader>
    <author>pyjsb-highalpha developers</author>
    <license licenseName="MIT" licenseURL="https://opensource.org/licenses/MIT"/>
    <description>f16ha initial condition: flat-spin entry, 40,000 ft, Mach 0.45, level</description>
    <reference refID="TsAGI 2001" author="M. G. Goman, A. V. Khramtsovsky, N. B. Shapiro" title="Aerodynamics Modeling and Dynamics Simulation at High Angles of Attack (flat-spin flights of Figs. 14 and 18; the entry condition is this project's choice)" date="2001"/>
    <reference refID="UUBW" author="n/a" title="Zhukovsky airfield (ICAO UUBW), the TsAGI flight-test airfield: position of the runway and its heading" date="n/a"/>
  </fileheader>

  <latitude unit="DEG"> 55.57 </latitude>
  <longitude unit="DEG"> 38.15 </longitude>
  <altitude unit="FT"> 40000.0 </altitude>
  <mach> 0.45 </mach>
  <gamma unit="DEG"> 0.0 </gamma>
  <alpha unit="DEG"> 7.0 </alpha>
  <beta unit="DEG"> 0.0 </beta>
  <phi unit="DEG"> 0.0 </phi>
  <psi unit="DEG"> 90.0 </psi>
</initialize>

<?xml version="1.0"?>
<!-- Cobra entry inside the F-16's +9 g (issue 23): the paper's Fig. 19 altitude and heading, H0 = 1423 ft,
     Mach 0.40 (444 ft/s true, 487 km/h) instead of the paper's Mach 0.49, flight-path angle 0, wings level.
     The speed is chosen from Nz = qbar S C_N / W: at the pull's g peak the effective C_N is 2.77 and qbar 0.82 of
     the entry's, so 8.8 g needs an entry qbar <= 265 lbf/ft^2 (Mach 0.43) (docs/scenarios.md, "Load factor and the
     F-16's limits"); Mach 0.40 (225 lbf/ft^2) gives 7.5 g, with room for gusts.  The real Cobra is entered slower
     still, at about 400-450 km/h (Mach 0.33-0.37 here; the figure quoted in issue 23). -->
<initialize name="init_cobra_9g">
  <fileheader>
    <author>pyjsb-highalpha developers</author>
    <license licenseName="MIT" licenseURL="https://opensource.org/licenses/MIT"/>
    <description>f16ha initial condition: Cobra entry within 9 g, 1423 ft, Mach 0.40, level</description>
    <reference refID="TsAGI 2001" author="M. G. Goman, A. V. Khramtsovsky, N. B. Shapiro" title="Aerodynamics Modeling and Dynamics Simulation at High Angles of Attack (Cobra entry altitude and heading of Fig. 19)" date="2001"/>
    <reference refID="UUBW" author="n/a" title="Zhukovsky airfield (ICAO UUBW), the TsAGI flight-test airfield: position of the runway and its heading" date="n/a"/>
  </fileheader>

  <latitude unit="DEG"> 55.57 </latitude>
  <longitude unit="DEG"> 38.15 </longitude>
  <altitude unit="FT"> 1423.0 </altitude>
  <mach> 0.40 </mach>
  <gamma unit="DEG"> 0.0 </gamma>
  <alpha unit="DEG"> 4.0 </alpha>
  <beta unit="DEG"> 0.0 </beta>
  <phi unit="DEG"> 0.0 </phi>
  <psi unit="DEG"> 90.0 </psi>
</initialize>

<?xml version="1.0"?>
<!-- 15,000 ft, 500 ft/s true airspeed, level, wings level, heading north. -->
<initialize name="init_15k_500fps">
  <fileheader>
    <author>pyjsb-highalpha developers</author>
    <license licenseName="MIT" licenseURL="https://opensource.org/licenses/MIT"/>
    <description>f16ha initial condition: 15,000 ft, 500 ft/s, level, wings level</description>
    <reference refID="docs/fcs.md" author="pyjsb-highalpha developers" title="design point of the flight-control laws" date="2026"/>
    <reference refID="UUBW" author="n/a" title="Zhukovsky airfield (ICAO UUBW), the TsAGI flight-test airfield: position of the runway and its heading" date="n/a"/>
  </fileheader>

  <latitude unit="DEG"> 55.57 </latitude>
  <longitude unit="DEG"> 38.15 </longitude>
  <altitude unit="FT"> 15000.0 </altitude>
  <vt unit="FT/SEC"> 500.0 </vt>
  <gamma unit="DEG"> 0.0 </gamma>
  <alpha unit="DEG"> 4.0 </alpha>
  <phi unit="DEG"> 0.0 </phi>
  <psi unit="DEG"> 0.0 </psi>
</initialize>

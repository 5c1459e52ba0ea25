<?xml version="1.0"?>
<!-- On the runway at Zhukovsky (UUBW), at rest on its three wheels, heading 120 deg. -->
<initialize name="init_runway">
  <fileheader>
    <author>pyjsb-highalpha developers</author>
    <license licenseName="MIT" licenseURL="https://opensource.org/licenses/MIT"/>
    <description>f16ha initial condition: at rest on the runway at Zhukovsky (UUBW)</description>
    <reference refID="UUBW" author="n/a" title="Zhukovsky airfield (ICAO UUBW), the TsAGI flight-test airfield: position of the runway and its heading" date="n/a"/>
  </fileheader>

  <latitude unit="DEG"> 55.5535 </latitude>
  <longitude unit="DEG"> 38.1550 </longitude>
  <altitudeAGL unit="FT"> 4.7 </altitudeAGL>
  <vt unit="FT/SEC"> 0.0 </vt>
  <theta unit="DEG"> 0.0 </theta>
  <phi unit="DEG"> 0.0 </phi>
  <psi unit="DEG"> 120.0 </psi>
</initialize>

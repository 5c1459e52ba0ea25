<?xml version="1.0"?>
<!-- Per-run configuration of f16ha, settable from scripts (<property value=...> or
     <set name=...>) and from the command line (- -set PROP=VALUE). -->
<system name="f16ha-config">
  <fileheader>
    <author>pyjsb-highalpha developers</author>
    <license licenseName="MIT" licenseURL="https://opensource.org/licenses/MIT"/>
    <description>Per-run configuration of f16ha: the centre of gravity inertia/xcg-frac-cbar</description>
    <reference refID="NASA TP-1538" author="L. T. Nguyen, M. E. Ogburn, W. P. Gilbert, K. S. Kibler, P. W. Brown, P. L. Deal" title="Simulator Study of Stall/Post-Stall Characteristics of a Fighter Airplane With Relaxed Longitudinal Static Stability (moment reference 0.35 cbar and nominal cg)" date="1979"/>
  </fileheader>

  <!-- Centre of gravity, fraction of the mean aerodynamic chord aft of its leading edge.
       The aerodynamic moments are transferred from the NASA reference 0.35 cbar to it
       (NASA TP-1538 build-up).  Nominal 0.30. -->
  <property value="0.30" unit="fraction of cbar" min="0" max="1" meaning="centre of gravity aft of the MAC leading edge (aero moment reference)">inertia/xcg-frac-cbar</property>
</system>

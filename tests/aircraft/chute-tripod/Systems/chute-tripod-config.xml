<?xml version="1.0"?>
<!-- Per-run cg of the chute test aircraft, the same convention as f16ha
     (aircraft/f16ha/Systems/f16ha-config.xml): effective cg = JSBSim's mass CG
     + (xcg - 0.30) * cbar. -->
<system name="chute-tripod-config">
  <fileheader>
    <author>pyjsb-highalpha developers</author>
    <license licenseName="MIT" licenseURL="https://opensource.org/licenses/MIT"/>
    <description>Per-run cg of the chute test aircraft (the f16ha convention)</description>
    <reference refID="NASA TP-1538" author="L. T. Nguyen, M. E. Ogburn, W. P. Gilbert, K. S. Kibler, P. W. Brown, P. L. Deal" title="Simulator Study of Stall/Post-Stall Characteristics of a Fighter Airplane With Relaxed Longitudinal Static Stability (moment reference convention of the f16ha build-up)" date="1979"/>
  </fileheader>

  <property value="0.30" unit="fraction of cbar" min="0" max="1" meaning="centre of gravity aft of the MAC leading edge">inertia/xcg-frac-cbar</property>
</system>

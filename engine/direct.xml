<?xml version="1.0"?>
<!--
  Direct thruster: the force along the thruster axis equals the engine's
  output (for the electric engine, 550 * power-hp lbf).  Same content as the
  file shipped with JSBSim; kept here because this JSBSim root does not see
  the wheel's engine folder.
-->
<direct name="Direct">
 <fileheader>
  <author>pyjsb-highalpha developers</author>
  <license licenseName="MIT" licenseURL="https://opensource.org/licenses/MIT"/>
  <description>Direct thruster: the thrust along the thruster axis equals the engine's output</description>
  <reference refID="JSBSim" author="JSBSim developers" title="engine/direct.xml of the JSBSim distribution (the direct thruster, an element without parameters)" date="n/a"/>
 </fileheader>

</direct>

<?xml version="1.0"?>
<!--
  turbulence: JSBSim's own atmospheric turbulence (FGWinds), documented in
  docs/turbulence.md.  Nothing is modelled here; the models are selected and
  scaled with JSBSim's properties, from a script or the command line:

    atmosphere/turb-type                                 0 none, 1 standard, 2 Culp,
                                                         3 Milspec (Dryden, MIL-F-8785C),
                                                         4 Tustin (Dryden, MIL-F-8785C, Tustin-discretised)
    atmosphere/turbulence/milspec/windspeed_at_20ft_AGL-fps   (types 3, 4: low-altitude intensity)
    atmosphere/turbulence/milspec/severity               (types 3, 4: probability-of-exceedance index
                                                          0 off, 3 light, 4 moderate, 6 severe, 7 max)
    atmosphere/turb-gain, atmosphere/turb-rate, atmosphere/turb-rhythmicity (types 1, 2)
    atmosphere/randomseed                                (repeatable gusts)

  JSBSim's defaults are type 3 with zero wind speed and severity 0, i.e. no
  turbulence; a system cannot re-initialise these tied properties (JSBSim keeps
  their values), so the safe default is JSBSim's own.  This system only
  publishes monitoring outputs (turbulent velocity and rate magnitudes),
  evaluated when read: they cost nothing per frame.
-->
<system name="turbulence">
 <fileheader>
  <author>pyjsb-highalpha developers</author>
  <license licenseName="MIT" licenseURL="https://opensource.org/licenses/MIT"/>
  <description>Monitoring outputs of JSBSim's own atmospheric turbulence models</description>
  <reference refID="MIL-F-8785C" author="U.S. Department of Defense" title="Military Specification: Flying Qualities of Piloted Airplanes (Dryden turbulence model, as implemented by JSBSim's FGWinds)" date="1980"/>
 </fileheader>

 <!-- The monitoring outputs are evaluated when read, not every frame: they are named
      operations inside a template function, which JSBSim binds to their properties
      (FGFunction::Load) but never runs by itself.  Reading one computes it from the
      turbulence of the last frame (FGWinds runs before the systems and not again
      until the next frame), i.e. the value a per-frame component would hold. -->
 <function type="template" name="turbulence-monitor">
  <description>monitoring outputs, evaluated on read: systems/turbulence/velocity-fps and systems/turbulence/rate-rad_sec</description>
  <sum>
   <pow name="systems/turbulence/velocity-fps">
    <description>magnitude of the turbulent air velocity |(turb-north, turb-east, turb-down)|, ft/s</description>
    <sum>
     <pow> <property>atmosphere/turb-north-fps</property> <value>2</value> </pow>
     <pow> <property>atmosphere/turb-east-fps</property> <value>2</value> </pow>
     <pow> <property>atmosphere/turb-down-fps</property> <value>2</value> </pow>
    </sum>
    <value>0.5</value>
   </pow>
   <pow name="systems/turbulence/rate-rad_sec">
    <description>magnitude of the turbulent rotation rates |(p-turb, q-turb, r-turb)|, rad/s</description>
    <sum>
     <pow> <property>atmosphere/p-turb-rad_sec</property> <value>2</value> </pow>
     <pow> <property>atmosphere/q-turb-rad_sec</property> <value>2</value> </pow>
     <pow> <property>atmosphere/r-turb-rad_sec</property> <value>2</value> </pow>
    </sum>
    <value>0.5</value>
   </pow>
  </sum>
 </function>
</system>

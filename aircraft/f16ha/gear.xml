<?xml version="1.0"?>
<!--
  f16ha ground reactions: tricycle landing gear and structural contact points.

  Geometry (JSBSim structural frame: x aft from the nose, y right, z up, inches;
  cg at x 330.75, z 0), derived from public F-16 dimensions:
    overall length 49.3 ft (15.0 m), span 31.0 ft over the wing-tip launchers,
    height 16.7 ft (5.09 m), horizontal-tail span 18.3 ft,
    wheelbase 4.00 m (157.5 in), main-gear track 2.36 m (93.0 in).
  * Nose gear x = 192.0 in, mains x = 349.5 in (wheelbase 157.5 in, 18.75 in
    = 0.14 cbar behind the cg), y = +/-46.5 in.  Static nose-wheel share
    18.75/157.5 = 11.9 % of the weight (2,440 lbf; 9,030 lbf per main wheel).
  * Springs chosen for the same static deflection (0.50 ft = 6 in) of all three
    struts, so the aircraft sits level: nose 4,900 lbf/ft, mains 18,000 lbf/ft;
    dampers about 0.6 of critical on compression, twice that on rebound.
    Uncompressed contact points 62 in below the cg: at rest the cg is about
    56 in (4.7 ft) above the ground.
  * Tail-strike: the nozzle lower lip (x 590 in, z -5 in) touches at a pitch
    attitude of about atan(51/240) = 12 deg on the main wheels.
  * Structure points: radome tip, nozzle lip, forward and aft belly (gear-up
    landing), wing tips, fin tip; stiff springs (50,000 lbf/ft) and damping so
    a crash or tail strike is resisted instead of passing through the ground.
    No horizontal-tail-tip points: the tail tips (x 575, y +-110, z -8 in) are
    shadowed by the wing tips in roll (a wing tip touches at 23 deg of bank on
    the main wheels, a tail tip would at 39 deg) and by the nozzle lip in
    pitch, and every contact point costs a ground query per frame (two fewer
    points make the whole model 3 % faster).
  The gear is retractable: JSBSim applies wheel forces only while
  gear/gear-pos-norm = 1; gear/gear-pos-norm follows gear/gear-cmd-norm at a
  rate of 0.2 /s (5 s cycle) through the landing-gear channel of
  systems/fcs-highalpha.xml.  Brakes on the main wheels: fcs/left-brake-cmd-norm,
  fcs/right-brake-cmd-norm (0..1; brake groups LEFT, RIGHT).  Nose-wheel steering
  +/-32 deg from fcs/steer-cmd-norm (JSBSim's default steering).
-->
<ground_reactions>
 <fileheader>
  <author>pyjsb-highalpha developers</author>
  <license licenseName="MIT" licenseURL="https://opensource.org/licenses/MIT"/>
  <description>f16ha ground reactions: tricycle landing gear (retractable, brakes, nose-wheel steering) and structural contact points</description>
  <reference refID="None" author="n/a" title="public F-16A dimensions: overall length 15.0 m, height 5.09 m, span over the wing-tip launchers 31.0 ft, wheelbase 4.00 m, main-gear track 2.36 m" date="n/a"/>
  <reference refID="NASA TP-1538" author="L. T. Nguyen, M. E. Ogburn, W. P. Gilbert, K. S. Kibler, P. W. Brown, P. L. Deal" title="Simulator Study of Stall/Post-Stall Characteristics of a Fighter Airplane With Relaxed Longitudinal Static Stability (weight and centre-of-gravity station)" date="1979"/>
 </fileheader>

 <contact type="BOGEY" name="NOSE">
  <location unit="IN"> <x> 192.0 </x> <y> 0.0 </y> <z> -62.0 </z> </location>
  <static_friction> 0.8 </static_friction>
  <dynamic_friction> 0.5 </dynamic_friction>
  <rolling_friction> 0.02 </rolling_friction>
  <spring_coeff unit="LBS/FT"> 4900.0 </spring_coeff>
  <damping_coeff unit="LBS/FT/SEC"> 800.0 </damping_coeff>
  <damping_coeff_rebound unit="LBS/FT/SEC"> 1600.0 </damping_coeff_rebound>
  <max_steer unit="DEG"> 32.0 </max_steer>
  <brake_group> NONE </brake_group>
  <retractable> 1 </retractable>
 </contact>

 <contact type="BOGEY" name="LEFT_MAIN">
  <location unit="IN"> <x> 349.5 </x> <y> -46.5 </y> <z> -62.0 </z> </location>
  <static_friction> 0.8 </static_friction>
  <dynamic_friction> 0.5 </dynamic_friction>
  <rolling_friction> 0.02 </rolling_friction>
  <spring_coeff unit="LBS/FT"> 18000.0 </spring_coeff>
  <damping_coeff unit="LBS/FT/SEC"> 2700.0 </damping_coeff>
  <damping_coeff_rebound unit="LBS/FT/SEC"> 5400.0 </damping_coeff_rebound>
  <max_steer unit="DEG"> 0.0 </max_steer>
  <brake_group> LEFT </brake_group>
  <retractable> 1 </retractable>
 </contact>

 <contact type="BOGEY" name="RIGHT_MAIN">
  <location unit="IN"> <x> 349.5 </x> <y> 46.5 </y> <z> -62.0 </z> </location>
  <static_friction> 0.8 </static_friction>
  <dynamic_friction> 0.5 </dynamic_friction>
  <rolling_friction> 0.02 </rolling_friction>
  <spring_coeff unit="LBS/FT"> 18000.0 </spring_coeff>
  <damping_coeff unit="LBS/FT/SEC"> 2700.0 </damping_coeff>
  <damping_coeff_rebound unit="LBS/FT/SEC"> 5400.0 </damping_coeff_rebound>
  <max_steer unit="DEG"> 0.0 </max_steer>
  <brake_group> RIGHT </brake_group>
  <retractable> 1 </retractable>
 </contact>

 <contact type="STRUCTURE" name="RADOME">
  <location unit="IN"> <x> 5.0 </x> <y> 0.0 </y> <z> -10.0 </z> </location>
  <static_friction> 0.8 </static_friction> <dynamic_friction> 0.5 </dynamic_friction>
  <spring_coeff unit="LBS/FT"> 50000.0 </spring_coeff>
  <damping_coeff unit="LBS/FT/SEC"> 2000.0 </damping_coeff>
 </contact>

 <contact type="STRUCTURE" name="NOZZLE">
  <location unit="IN"> <x> 590.0 </x> <y> 0.0 </y> <z> -5.0 </z> </location>
  <static_friction> 0.8 </static_friction> <dynamic_friction> 0.5 </dynamic_friction>
  <spring_coeff unit="LBS/FT"> 50000.0 </spring_coeff>
  <damping_coeff unit="LBS/FT/SEC"> 2000.0 </damping_coeff>
 </contact>

 <contact type="STRUCTURE" name="BELLY_FWD">
  <location unit="IN"> <x> 230.0 </x> <y> 0.0 </y> <z> -36.0 </z> </location>
  <static_friction> 0.8 </static_friction> <dynamic_friction> 0.5 </dynamic_friction>
  <spring_coeff unit="LBS/FT"> 50000.0 </spring_coeff>
  <damping_coeff unit="LBS/FT/SEC"> 2000.0 </damping_coeff>
 </contact>

 <contact type="STRUCTURE" name="BELLY_AFT">
  <location unit="IN"> <x> 470.0 </x> <y> 0.0 </y> <z> -30.0 </z> </location>
  <static_friction> 0.8 </static_friction> <dynamic_friction> 0.5 </dynamic_friction>
  <spring_coeff unit="LBS/FT"> 50000.0 </spring_coeff>
  <damping_coeff unit="LBS/FT/SEC"> 2000.0 </damping_coeff>
 </contact>

 <contact type="STRUCTURE" name="LEFT_WINGTIP">
  <location unit="IN"> <x> 400.0 </x> <y> -186.0 </y> <z> -2.0 </z> </location>
  <static_friction> 0.8 </static_friction> <dynamic_friction> 0.5 </dynamic_friction>
  <spring_coeff unit="LBS/FT"> 50000.0 </spring_coeff>
  <damping_coeff unit="LBS/FT/SEC"> 2000.0 </damping_coeff>
 </contact>

 <contact type="STRUCTURE" name="RIGHT_WINGTIP">
  <location unit="IN"> <x> 400.0 </x> <y> 186.0 </y> <z> -2.0 </z> </location>
  <static_friction> 0.8 </static_friction> <dynamic_friction> 0.5 </dynamic_friction>
  <spring_coeff unit="LBS/FT"> 50000.0 </spring_coeff>
  <damping_coeff unit="LBS/FT/SEC"> 2000.0 </damping_coeff>
 </contact>



 <contact type="STRUCTURE" name="FIN_TIP">
  <location unit="IN"> <x> 570.0 </x> <y> 0.0 </y> <z> 144.0 </z> </location>
  <static_friction> 0.8 </static_friction> <dynamic_friction> 0.5 </dynamic_friction>
  <spring_coeff unit="LBS/FT"> 50000.0 </spring_coeff>
  <damping_coeff unit="LBS/FT/SEC"> 2000.0 </damping_coeff>
 </contact>

</ground_reactions>

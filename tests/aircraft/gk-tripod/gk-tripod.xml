<?xml version="1.0"?>
<!--
  gk-tripod: a minimal test aircraft for the Goman-Khrabrov unsteady
  aerodynamics hook (pyjsb_highalpha.physics.unsteady).  No engine, no gear, no FCS:
  metrics, mass and three aerodynamic channels declared through properties
  exactly as a full aircraft declares them (docs/unsteady.md):

    lin  (paper form, eqs. 4-5, linear)   -> pitching moment  Cm
    lag  (lag form of the original model) -> rolling moment   Cl
    cz   (paper form, nonlinear GK lift, optional k2, k3)  -> normal force CZ

  Every parameter is a plain property (tripod/...) that a test may set.
  With the hook absent or aero/unsteady/enabled = 0 each coefficient is
  exactly its static value C_st(alpha).
  AERORP = CG so that JSBSim adds no moment transfer.
-->
<fdm_config name="gk-tripod" version="2.0" release="BETA">
 <fileheader>
  <author>pyjsb-highalpha developers</author>
  <license licenseName="MIT" licenseURL="https://opensource.org/licenses/MIT"/>
  <filecreationdate>2026-12-14</filecreationdate>
  <version>0.1</version>
  <description>Test aircraft for the unsteady-aerodynamics hook.</description>
  <reference refID="GK 1994" author="M. G. Goman, A. N. Khrabrov"
   title="State-space representation of aerodynamic characteristics of an aircraft at high angles of attack, J. Aircraft 31(5)" date="1994"/>
  <reference refID="TsAGI 2001" author="M. G. Goman, A. V. Khramtsovsky, N. B. Shapiro"
   title="Aerodynamics Modeling and Dynamics Simulation at High Angles of Attack" date="2001"/>
 </fileheader>

 <metrics>
  <wingarea unit="FT2"> 100.0 </wingarea>
  <wingspan unit="FT"> 10.0 </wingspan>
  <chord unit="FT"> 5.0 </chord>
  <htailarea unit="FT2"> 0.0 </htailarea>
  <htailarm unit="FT"> 0.0 </htailarm>
  <vtailarea unit="FT2"> 0.0 </vtailarea>
  <vtailarm unit="FT"> 0.0 </vtailarm>
  <location name="AERORP" unit="IN"> <x> 0.0 </x> <y> 0.0 </y> <z> 0.0 </z> </location>
  <location name="EYEPOINT" unit="IN"> <x> 0.0 </x> <y> 0.0 </y> <z> 0.0 </z> </location>
  <location name="VRP" unit="IN"> <x> 0.0 </x> <y> 0.0 </y> <z> 0.0 </z> </location>
 </metrics>

 <mass_balance>
  <ixx unit="SLUG*FT2"> 1000.0 </ixx>
  <iyy unit="SLUG*FT2"> 1000.0 </iyy>
  <izz unit="SLUG*FT2"> 1000.0 </izz>
  <emptywt unit="LBS"> 1000.0 </emptywt>
  <location name="CG" unit="IN"> <x> 0.0 </x> <y> 0.0 </y> <z> 0.0 </z> </location>
 </mass_balance>

 <ground_reactions>
  <!-- three frictionless contact points (the tripod), only so that JSBSim loads the model -->
  <contact type="BOGEY" name="NOSE">
   <location unit="IN"> <x> -60.0 </x> <y> 0.0 </y> <z> -40.0 </z> </location>
   <static_friction> 0.0 </static_friction> <dynamic_friction> 0.0 </dynamic_friction> <rolling_friction> 0.0 </rolling_friction>
   <spring_coeff unit="LBS/FT"> 10000.0 </spring_coeff> <damping_coeff unit="LBS/FT/SEC"> 1000.0 </damping_coeff>
   <max_steer unit="DEG"> 0.0 </max_steer> <brake_group> NONE </brake_group> <retractable>0</retractable>
  </contact>
  <contact type="BOGEY" name="LEFT">
   <location unit="IN"> <x> 30.0 </x> <y> -50.0 </y> <z> -40.0 </z> </location>
   <static_friction> 0.0 </static_friction> <dynamic_friction> 0.0 </dynamic_friction> <rolling_friction> 0.0 </rolling_friction>
   <spring_coeff unit="LBS/FT"> 10000.0 </spring_coeff> <damping_coeff unit="LBS/FT/SEC"> 1000.0 </damping_coeff>
   <max_steer unit="DEG"> 0.0 </max_steer> <brake_group> NONE </brake_group> <retractable>0</retractable>
  </contact>
  <contact type="BOGEY" name="RIGHT">
   <location unit="IN"> <x> 30.0 </x> <y> 50.0 </y> <z> -40.0 </z> </location>
   <static_friction> 0.0 </static_friction> <dynamic_friction> 0.0 </dynamic_friction> <rolling_friction> 0.0 </rolling_friction>
   <spring_coeff unit="LBS/FT"> 10000.0 </spring_coeff> <damping_coeff unit="LBS/FT/SEC"> 1000.0 </damping_coeff>
   <max_steer unit="DEG"> 0.0 </max_steer> <brake_group> NONE </brake_group> <retractable>0</retractable>
  </contact>
 </ground_reactions>

 <aerodynamics>
  <!-- ===== hook interface (pyjsb_highalpha.physics.unsteady) ===== -->
  <property value="1" unit="1" min="0" max="1" meaning="unsteady aerodynamics on (1) or exact static model (0)">aero/unsteady/enabled</property>
  <property value="0" unit="1" min="0" max="1" meaning="set to 1 by the unsteady hook when it binds; 0 in stock JSBSim">aero/unsteady/hook-active</property>
  <property value="0" unit="1" min="0" max="1" meaning="1: the unsteady terms use alphadot-cmd-rad_sec (virtual rig) instead of JSBSim's alphadot">aero/unsteady/alphadot-override</property>
  <property value="0" unit="rad/s" meaning="prescribed alphadot (virtual rig)">aero/unsteady/alphadot-cmd-rad_sec</property>
  <property value="-30" unit="deg" min="-180" max="180" meaning="lowest angle of attack of the unsteady tables">aero/unsteady/alpha-min-deg</property>
  <property value="90" unit="deg" min="-180" max="180" meaning="highest angle of attack of the unsteady tables">aero/unsteady/alpha-max-deg</property>
  <!-- channel states, written by the hook (0 without it) -->
  <property value="0" unit="1" meaning="channel lin: dynamic state, integrated by the unsteady hook">aero/unsteady/lin-dyn</property>
  <property value="0" unit="1" meaning="channel lag: dynamic state, integrated by the unsteady hook">aero/unsteady/lag-dyn</property>
  <property value="0" unit="1" meaning="channel cz: dynamic state, integrated by the unsteady hook">aero/unsteady/cz-dyn</property>
  <!-- channel parameters -->
  <property value="2.0">tripod/lin/p</property>      <!-- dC_pt/dalpha, 1/rad -->
  <property value="-1.0">tripod/lin/b</property>     <!-- dC_vb0/dalpha, 1/rad -->
  <property value="0.0">tripod/lin/cadot</property>  <!-- C_alphadot_pt, per unit alphadot*cbar/2V -->
  <property value="10.0" unit="cbar/2V" min="0" max="10000" meaning="channel lin: time constant tau = 1/k1">aero/unsteady/lin/tau</property>
  <property value="0.5">tripod/lag/p</property>
  <property value="-1.0">tripod/lag/a</property>
  <property value="4.0">tripod/lag/tau2</property>
  <property value="10.0" unit="cbar/2V" min="0" max="10000" meaning="channel lag: time constant tau1 of the lag form">aero/unsteady/lag/tau</property>
  <property value="8.0" unit="cbar/2V" min="0" max="10000" meaning="channel cz: time constant tau = 1/k1">aero/unsteady/cz/tau</property>
  <property value="0.0" unit="1" meaning="channel cz: quadratic gain k2 of eq. 5">aero/unsteady/cz/k2</property>
  <property value="0.0" unit="1" meaning="channel cz: cubic gain k3 of eq. 5">aero/unsteady/cz/k3</property>

  <function name="aero/unsteady/switch" unit="1" meaning="enabled * hook-active: multiplies every unsteady increment">
   <description>1 when the hook integrates the states and unsteady aerodynamics is enabled, else 0 (exact static model)</description>
   <product> <property>aero/unsteady/enabled</property> <property>aero/unsteady/hook-active</property> </product>
  </function>
  <function name="aero/unsteady/time-scale-sec" unit="s" meaning="aerodynamic time unit cbar/(2 max(V, V_min))">
   <description>Aerodynamic time unit cbar/(2 max(V, 10 ft/s)), s: dimensionless time constants are in these units</description>
   <quotient>
    <property>metrics/cbarw-ft</property>
    <product> <value>2.0</value> <max> <property>velocities/vt-fps</property> <value>10.0</value> </max> </product>
   </quotient>
  </function>
  <function name="aero/unsteady/alphadot-rad_sec" unit="rad/s" meaning="alphadot used by the unsteady terms">
   <description>alphadot used by the unsteady terms: the rig command when overridden, else JSBSim's</description>
   <ifthen>
    <property>aero/unsteady/alphadot-override</property>
    <property>aero/unsteady/alphadot-cmd-rad_sec</property>
    <property>aero/alphadot-rad_sec</property>
   </ifthen>
  </function>
  <function name="aero/unsteady/alphadot-hat" unit="1" meaning="dimensionless alphadot * cbar/(2V)">
   <description>Dimensionless alphadot * cbar/2V</description>
   <product> <property>aero/unsteady/alphadot-rad_sec</property> <property>aero/unsteady/time-scale-sec</property> </product>
  </function>

  <!-- ===== channel lin: paper form, linear ===== -->
  <function name="aero/unsteady/lin/target" unit="1" meaning="channel lin: target of the dynamic state">
   <description>C_vb0 = C_st - C_pt = b alpha</description>
   <product> <property>tripod/lin/b</property> <property>aero/alpha-rad</property> </product>
  </function>
  <function name="tripod/lin/c">
   <description>C = C_st + switch (C_pt + C_alphadot alphadot_hat + C_dyn - C_st), C_st = (p+b) alpha, C_pt = p alpha</description>
   <sum>
    <product> <sum> <property>tripod/lin/p</property> <property>tripod/lin/b</property> </sum> <property>aero/alpha-rad</property> </product>
    <product>
     <property>aero/unsteady/switch</property>
     <sum>
      <product> <property>tripod/lin/cadot</property> <property>aero/unsteady/alphadot-hat</property> </product>
      <property>aero/unsteady/lin-dyn</property>
      <product> <value>-1.0</value> <property>aero/unsteady/lin/target</property> </product>
     </sum>
    </product>
   </sum>
  </function>

  <!-- ===== channel lag: lag form tau1 dx/dt + x = x0(alpha - tau2 alphadot) ===== -->
  <function name="tripod/lag/alpha-lag-rad">
   <description>alpha - tau2 alphadot_hat, rad</description>
   <difference> <property>aero/alpha-rad</property>
    <product> <property>tripod/lag/tau2</property> <property>aero/unsteady/alphadot-hat</property> </product>
   </difference>
  </function>
  <function name="aero/unsteady/lag/target" unit="1" meaning="channel lag: target of the lag form">
   <description>x0(alpha - tau2 alphadot_hat) = a (alpha - tau2 alphadot_hat)</description>
   <product> <property>tripod/lag/a</property> <property>tripod/lag/alpha-lag-rad</property> </product>
  </function>
  <function name="tripod/lag/c">
   <description>C = C_st + switch (p alpha + x - C_st), C_st = (p + a) alpha</description>
   <sum>
    <product> <sum> <property>tripod/lag/p</property> <property>tripod/lag/a</property> </sum> <property>aero/alpha-rad</property> </product>
    <product>
     <property>aero/unsteady/switch</property>
     <difference>
      <property>aero/unsteady/lag-dyn</property>
      <product> <property>tripod/lag/a</property> <property>aero/alpha-rad</property> </product>
     </difference>
    </product>
   </sum>
  </function>

  <!-- ===== channel cz: nonlinear normal force, classic GK separation model ===== -->
  <function name="tripod/cz/pt">
   <description>Attached-flow CZ_pt = -2 pi sin(alpha) cos(alpha)</description>
   <table>
    <independentVar lookup="row">aero/alpha-deg</independentVar>
    <tableData>
          -30.0  2.720699
          -28.0  2.604498
          -26.0  2.475609
          -24.0  2.334658
          -22.0  2.182334
          -20.0  2.019377
          -18.0  1.846582
          -16.0  1.664790
          -14.0  1.474888
          -12.0  1.277801
          -10.0  1.074488
           -8.0  0.865940
           -6.0  0.653174
           -4.0  0.437225
           -2.0  0.219146
            0.0 -0.000000
            2.0 -0.219146
            4.0 -0.437225
            6.0 -0.653174
            8.0 -0.865940
           10.0 -1.074488
           12.0 -1.277801
           14.0 -1.474888
           16.0 -1.664790
           18.0 -1.846582
           20.0 -2.019377
           22.0 -2.182334
           24.0 -2.334658
           26.0 -2.475609
           28.0 -2.604498
           30.0 -2.720699
           32.0 -2.823645
           34.0 -2.912834
           36.0 -2.987832
           38.0 -3.048274
           40.0 -3.093865
           42.0 -3.124383
           44.0 -3.139679
           46.0 -3.139679
           48.0 -3.124383
           50.0 -3.093865
           52.0 -3.048274
           54.0 -2.987832
           56.0 -2.912834
           58.0 -2.823645
           60.0 -2.720699
           62.0 -2.604498
           64.0 -2.475609
           66.0 -2.334658
           68.0 -2.182334
           70.0 -2.019377
           72.0 -1.846582
           74.0 -1.664790
           76.0 -1.474888
           78.0 -1.277801
           80.0 -1.074488
           82.0 -0.865940
           84.0 -0.653174
           86.0 -0.437225
           88.0 -0.219146
           90.0 -0.000000
    </tableData>
   </table>
  </function>
  <function name="tripod/cz/st">
   <description>Static CZ_st = CZ_pt (1 + sqrt(x0))^2/4, x0 = 1/(1 + exp(0.25 (alpha - 20 deg)))</description>
   <table>
    <independentVar lookup="row">aero/alpha-deg</independentVar>
    <tableData>
          -30.0  2.720694
          -28.0  2.604490
          -26.0  2.475596
          -24.0  2.334639
          -22.0  2.182304
          -20.0  2.019331
          -18.0  1.846513
          -16.0  1.664688
          -14.0  1.474738
          -12.0  1.277587
          -10.0  1.074191
           -8.0  0.865546
           -6.0  0.652683
           -4.0  0.436684
           -2.0  0.218700
            0.0 -0.000000
            2.0 -0.217941
            4.0 -0.433284
            6.0 -0.643565
            8.0 -0.845282
           10.0 -1.033332
           12.0 -1.200434
           14.0 -1.336976
           16.0 -1.432177
           18.0 -1.477441
           20.0 -1.471224
           22.0 -1.422024
           24.0 -1.346008
           26.0 -1.260488
           28.0 -1.178352
           30.0 -1.106444
           32.0 -1.046849
           34.0 -0.998904
           36.0 -0.960746
           38.0 -0.930199
           40.0 -0.905197
           42.0 -0.883939
           44.0 -0.864922
           46.0 -0.846922
           48.0 -0.828960
           50.0 -0.810264
           52.0 -0.790235
           54.0 -0.768417
           56.0 -0.744477
           58.0 -0.718178
           60.0 -0.689371
           62.0 -0.657976
           64.0 -0.623971
           66.0 -0.587386
           68.0 -0.548291
           70.0 -0.506795
           72.0 -0.463035
           74.0 -0.417173
           76.0 -0.369395
           78.0 -0.319904
           80.0 -0.268919
           82.0 -0.216672
           84.0 -0.163403
           86.0 -0.109363
           88.0 -0.054809
           90.0 -0.000000
    </tableData>
   </table>
  </function>
  <function name="aero/unsteady/cz/target" unit="1" meaning="channel cz: target C_vb0(alpha) of the dynamic state">
   <description>C_vb0 = CZ_st - CZ_pt</description>
   <difference> <property>tripod/cz/st</property> <property>tripod/cz/pt</property> </difference>
  </function>
  <function name="tripod/cz/c">
   <description>CZ = CZ_st + switch (CZ_pt + C_dyn - CZ_st)</description>
   <sum>
    <property>tripod/cz/st</property>
    <product>
     <property>aero/unsteady/switch</property>
     <difference> <property>aero/unsteady/cz-dyn</property> <property>aero/unsteady/cz/target</property> </difference>
    </product>
   </sum>
  </function>

  <axis name="Z">
   <function name="aero/coefficient/CZ_tripod">
    <description>Normal force qbar S CZ (body z, positive down)</description>
    <product> <property>aero/qbar-psf</property> <property>metrics/Sw-sqft</property> <property>tripod/cz/c</property> </product>
   </function>
  </axis>
  <axis name="PITCH">
   <function name="aero/coefficient/Cm_tripod">
    <description>Pitching moment qbar S cbar Cm (channel lin)</description>
    <product> <property>aero/qbar-psf</property> <property>metrics/Sw-sqft</property> <property>metrics/cbarw-ft</property> <property>tripod/lin/c</property> </product>
   </function>
  </axis>
  <axis name="ROLL">
   <function name="aero/coefficient/Cl_tripod">
    <description>Rolling moment qbar S b Cl (channel lag)</description>
    <product> <property>aero/qbar-psf</property> <property>metrics/Sw-sqft</property> <property>metrics/bw-ft</property> <property>tripod/lag/c</property> </product>
   </function>
  </axis>
 </aerodynamics>
</fdm_config>

<?xml version="1.0"?>
<!-- Precision positioning hexapod: six SPS struts on semi-regular hexagons with flexure
     joints at both ends. Each strut is described as a datasheet describes it, by its
     axial stiffness alone, between two flexure joints, base end first:

       base flexure (axial, shear, bending, torsion) - strut (axial stiffness) - platform flexure

     The flexures sit at the S joints (three rotations, all elastic), so the leg is no
     longer a two-force member: it carries moments (six screws per leg) and the FE model
     of `parastiff validate` can check it (zeroLength springs at the joint centres).
     Where the numbers come from (docs/legs.md repeats this):
     - flexure joints, axial 94 N/um, shear 13 N/um, bending 5 N m/rad, torsion 260 N m/rad:
       the finite-element figures of the flexible joint designed for the ESRF nano-hexapod,
       T. Dehaeze, "Flexible Joints - Test Bench" (PhD work, table "test_joints_specs",
       FEM column; https://git.tdehaeze.xyz/tdehaeze/phd-test-bench-flexible-joints).
       That joint is a cardan-type flexure (two bending axes); it is modelled here as an
       axisymmetric S flexure with those figures (bending on both axes, torsion elastic);
     - strut 20 N/um: chosen, a round figure of the order of a compact positioning
       hexapod's strut; not from a particular datasheet. Replace it with yours (argument `strut`);
     - geometry (base radius 0.20 m, platform 0.14 m, beta0 100 deg, height 0.20 m, stroke
       +-70 mm about the home length 0.238 m) and the drawn diameter: chosen, of the size of a
       tabletop positioning hexapod.
     Lengths in m (or with their unit), angles in degrees. -->
<robot name="precision_hexapod" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:arg name="base_radius" default="0.20"/>
  <xacro:arg name="platform_radius" default="0.14"/>
  <xacro:arg name="base_beta0" default="100"/>
  <xacro:arg name="platform_beta0" default="100"/>
  <xacro:arg name="height" default="0.20"/>
  <xacro:arg name="min_length" default="0.168"/>
  <xacro:arg name="max_length" default="0.308"/>
  <xacro:arg name="diameter" default="0.020"/>
  <xacro:arg name="strut" default="20 N/um"/>
  <xacro:arg name="flexure_axial" default="94 N/um"/>
  <xacro:arg name="flexure_shear" default="13 N/um"/>
  <xacro:arg name="flexure_bending" default="5 Nm/rad"/>
  <xacro:arg name="flexure_torsion" default="260 Nm/rad"/>
  <!-- Joint ranges [deg], "" unlimited: joint_range the +- limits of each U joint's revolutes,
       base_cone and platform_cone the angular range of each base and platform joint about
       the leg's direction at home. -->
  <xacro:arg name="joint_range" default=""/>
  <xacro:arg name="base_cone" default=""/>
  <xacro:arg name="platform_cone" default=""/>

  <xacro:include filename="macros/bodies.xacro"/>
  <xacro:include filename="macros/limb.xacro"/>
  <xacro:include filename="macros/hexagon.xacro"/>

  <!-- The components of one strut (called by parastiff_limb for every limb). -->
  <xacro:macro name="precision_strut">
    <joint name="base_flexure" end="base" axial="$(arg flexure_axial)" shear="$(arg flexure_shear)"
           bending="$(arg flexure_bending)" torsion="$(arg flexure_torsion)"/>
    <spring name="strut" axial="$(arg strut)"/>
    <joint name="platform_flexure" end="platform" axial="$(arg flexure_axial)" shear="$(arg flexure_shear)"
           bending="$(arg flexure_bending)" torsion="$(arg flexure_torsion)"/>
  </xacro:macro>

  <xacro:property name="types" value="${'SPS,SPS,SPS,SPS,SPS,SPS'.split(',')}"/>
  <xacro:parastiff_base radius="$(arg base_radius)"/>
  <xacro:parastiff_platform radius="$(arg platform_radius)" height="$(arg height)" layout="floating"/>
  <xacro:parastiff_hexagon_limbs index="0" types="${types}"
      base_radius="$(arg base_radius)" platform_radius="$(arg platform_radius)"
      base_beta0="$(arg base_beta0)" platform_beta0="$(arg platform_beta0)" phase="0"
      height="$(arg height)" min_length="$(arg min_length)" max_length="$(arg max_length)"
      diameter="$(arg diameter)" young="2.1e11" shear="8.0e10" layout="floating" components="precision_strut"
      joint_range="$(arg joint_range)" base_cone="$(arg base_cone)" platform_cone="$(arg platform_cone)"/>
</robot>

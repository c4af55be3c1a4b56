<?xml version="1.0"?>
<!-- Machining hexapod: six UPS legs on semi-regular hexagons, each leg an electromechanical
     actuator built as components in series, base end first:

       base joint (axial stiffness) - cylinder tube (fixed length) - support bearings -
       ball screw (shaft and nut) - piston rod (variable: the rest of the leg) - platform joint

     (the order only matters for the tables; the compliances add). Where the numbers
     come from (docs/legs.md repeats this):
     - steel E = 210 GPa, G = 80 GPa: the reference paper's Table 1 (the paper_6sps model);
       yield strength 355 MPa: chosen, steel S355 (xacro/macros/bodies.xacro);
     - geometry, tube and rod sections, lengths: chosen, of the size of a machining
       hexapod with legs of about 1 m; not taken from a particular machine;
     - ball screw 400 N/um, bearings 750 N/um, joints 1000 N/um (axial): chosen, of the
       order of magnitude catalogues give for preloaded ball-screw nuts, angular-contact
       support bearing pairs and cardan/ball joints of a 40 mm screw size class; not
       figures from one catalogue. Change them to your datasheet's.
     Lengths in m (or with their unit), angles in degrees. -->
<robot name="machining_hexapod" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:arg name="base_radius" default="0.55"/>
  <xacro:arg name="platform_radius" default="0.30"/>
  <xacro:arg name="base_beta0" default="100"/>
  <xacro:arg name="platform_beta0" default="100"/>
  <xacro:arg name="height" default="0.95"/>
  <xacro:arg name="min_length" default="0.85"/>
  <xacro:arg name="max_length" default="1.35"/>
  <xacro:arg name="young" default="210 GPa"/>
  <xacro:arg name="shear" default="80 GPa"/>
  <xacro:arg name="tube_length" default="0.55"/>
  <xacro:arg name="tube_outer" default="0.110"/>
  <xacro:arg name="tube_inner" default="0.090"/>
  <xacro:arg name="rod_outer" default="0.060"/>
  <xacro:arg name="rod_inner" default="0.040"/>
  <xacro:arg name="screw" default="400 N/um"/>
  <xacro:arg name="bearings" default="750 N/um"/>
  <xacro:arg name="joint" default="1000 N/um"/>
  <!-- Joint ranges [deg], "" unlimited: joint_range the +- limits of each U joint's revolutes,
       base_cone and platform_cone the angular range of each base and platform joint about
       the leg's direction at home. -->
  <xacro:arg name="joint_range" default=""/>
  <xacro:arg name="base_cone" default=""/>
  <xacro:arg name="platform_cone" default=""/>

  <xacro:include filename="macros/bodies.xacro"/>
  <xacro:include filename="macros/limb.xacro"/>
  <xacro:include filename="macros/hexagon.xacro"/>

  <!-- The components of one leg (called by parastiff_limb for every limb). -->
  <xacro:macro name="machining_leg">
    <joint name="base_joint" end="base" axial="$(arg joint)"/>
    <segment name="cylinder_tube" length="$(arg tube_length)" young="$(arg young)" shear="$(arg shear)"
             outer_diameter="$(arg tube_outer)" inner_diameter="$(arg tube_inner)" yield_strength="${parastiff_yield_strength}"/>
    <spring name="bearings" axial="$(arg bearings)"/>
    <spring name="ball_screw" axial="$(arg screw)"/>
    <segment name="piston_rod" variable="true" young="$(arg young)" shear="$(arg shear)"
             outer_diameter="$(arg rod_outer)" inner_diameter="$(arg rod_inner)" yield_strength="${parastiff_yield_strength}"/>
    <joint name="platform_joint" end="platform" axial="$(arg joint)"/>
  </xacro:macro>

  <xacro:property name="types" value="${'UPS,UPS,UPS,UPS,UPS,UPS'.split(',')}"/>
  <xacro:parastiff_base radius="$(arg base_radius)"/>
  <xacro:parastiff_platform radius="$(arg platform_radius)" height="$(arg height)" layout="floating"/>
  <xacro:parastiff_hexagon_limbs index="0" types="${types}"
      base_radius="$(arg base_radius)" platform_radius="$(arg platform_radius)"
      base_beta0="$(arg base_beta0)" platform_beta0="$(arg platform_beta0)" phase="0"
      height="$(arg height)" min_length="$(arg min_length)" max_length="$(arg max_length)"
      diameter="$(arg rod_outer)" young="2.1e11" shear="8.0e10" layout="floating" components="machining_leg"
      joint_range="$(arg joint_range)" base_cone="$(arg base_cone)" platform_cone="$(arg platform_cone)"/>
</robot>

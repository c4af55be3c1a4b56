<?xml version="1.0"?>
<!-- Stewart-Gough platform with six US/UPS/SPS limbs on semi-regular hexagons.
     platform_beta0:=0 gives the 6-3 variant, base_beta0:=0 platform_beta0:=0 the 3-3.
     Lengths in m, angles in degrees, moduli in Pa. -->
<robot name="stewart_gough" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:arg name="limb_types" default="UPS,UPS,UPS,UPS,UPS,UPS"/>
  <xacro:arg name="base_radius" default="0.2"/>
  <xacro:arg name="platform_radius" default="0.15"/>
  <xacro:arg name="base_beta0" default="100"/>
  <xacro:arg name="platform_beta0" default="100"/>
  <xacro:arg name="phase" default="0"/>
  <xacro:arg name="height" default="0.43"/>
  <xacro:arg name="min_length" default="0.30"/>
  <xacro:arg name="max_length" default="0.60"/>
  <xacro:arg name="diameter" default="0.06"/>
  <xacro:arg name="young" default="2.1e11"/>
  <xacro:arg name="shear" default="8.0e10"/>
  <xacro:arg name="layout" default="floating"/>
  <!-- Joint ranges [deg], "" unlimited: joint_range the +- limits of each U joint's revolutes,
       base_cone and platform_cone the angular range of each base and platform joint about
       the leg's direction at home. -->
  <xacro:arg name="joint_range" default=""/>
  <xacro:arg name="base_cone" default=""/>
  <xacro:arg name="platform_cone" default=""/>
  <!-- The distance [m] along each leg between its U joint's two axes: 0 an ideal U, else an offset Cardan. -->
  <xacro:arg name="cardan_offset" default="0"/>

  <xacro:include filename="macros/bodies.xacro"/>
  <xacro:include filename="macros/limb.xacro"/>
  <xacro:include filename="macros/hexagon.xacro"/>

  <xacro:property name="types" value="${'$(arg limb_types)'.split(',')}"/>
  <xacro:if value="${len(types) != 6}">
    ${xacro.fatal('limb_types must list six limbs, got ' + str(len(types)))}
  </xacro:if>

  <xacro:parastiff_base radius="$(arg base_radius)"/>
  <xacro:parastiff_platform radius="$(arg platform_radius)" height="$(arg height)" layout="$(arg layout)"/>
  <xacro:parastiff_hexagon_limbs index="0" types="${types}"
      base_radius="$(arg base_radius)" platform_radius="$(arg platform_radius)"
      base_beta0="$(arg base_beta0)" platform_beta0="$(arg platform_beta0)" phase="$(arg phase)"
      height="$(arg height)" min_length="$(arg min_length)" max_length="$(arg max_length)"
      diameter="$(arg diameter)" young="$(arg young)" shear="$(arg shear)" layout="$(arg layout)"
      joint_range="$(arg joint_range)" base_cone="$(arg base_cone)" platform_cone="$(arg platform_cone)"
      cardan_offset="$(arg cardan_offset)"/>
</robot>

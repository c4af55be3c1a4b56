<?xml version="1.0"?>
<!-- 3-DOF spherical US/UPS mechanism: three US limbs of constant length whose
     platform joints meet at the platform's centre of rotation C (the platform
     reference point), and three actuated UPS limbs that turn the platform about C.
     Base joints of the US limbs at angles 0, 120, 240 deg on us_base_radius; base
     joints of the UPS limbs at 60, 180, 300 deg on ups_base_radius, their platform
     joints twist_deg further round on platform_radius (a twist of 0 would leave the
     rotation about the vertical unresisted). Lengths in m, angles in degrees. -->
<robot name="spherical_3ups_3us" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:arg name="us_base_radius" default="0.2"/>
  <xacro:arg name="ups_base_radius" default="0.25"/>
  <xacro:arg name="platform_radius" default="0.15"/>
  <xacro:arg name="twist_deg" default="40"/>
  <xacro:arg name="height" default="0.35"/>
  <xacro:arg name="min_length" default="0.25"/>
  <xacro:arg name="max_length" default="0.55"/>
  <xacro:arg name="diameter" default="0.04"/>
  <xacro:arg name="young" default="2.1e11"/>
  <xacro:arg name="shear" default="8.0e10"/>
  <!-- Joint ranges [deg], "" unlimited: joint_range the +- limits of each U joint's revolutes,
       base_cone and platform_cone the angular range of each base and platform joint about
       the leg's direction at home. -->
  <xacro:arg name="joint_range" default=""/>
  <xacro:arg name="base_cone" default=""/>
  <xacro:arg name="platform_cone" default=""/>

  <xacro:include filename="macros/bodies.xacro"/>
  <xacro:include filename="macros/limb.xacro"/>

  <xacro:property name="h" value="$(arg height)"/>
  <xacro:property name="rus" value="$(arg us_base_radius)"/>
  <xacro:property name="rups" value="$(arg ups_base_radius)"/>
  <xacro:property name="rp" value="$(arg platform_radius)"/>
  <xacro:property name="tw" value="$(arg twist_deg)"/>

  <xacro:parastiff_base radius="${max(rus, rups)}"/>
  <xacro:parastiff_platform radius="${rp}" height="${h}" layout="floating"/>

  <xacro:macro name="spherical_pair" params="k">
    <xacro:property name="a_us" value="${radians(120 * k)}"/>
    <xacro:property name="a_ups" value="${radians(120 * k + 60)}"/>
    <xacro:property name="b_ups" value="${radians(120 * k + 60 + tw)}"/>
    <xacro:parastiff_limb name="us${k + 1}" type="US"
        ax="${rus * cos(a_us)}" ay="${rus * sin(a_us)}" az="0" bx="0" by="0" bz="0"
        px="0" py="0" pz="${h}" min_length="$(arg min_length)" max_length="$(arg max_length)"
        diameter="$(arg diameter)" young="$(arg young)" shear="$(arg shear)"
        joint_range="$(arg joint_range)" base_cone="$(arg base_cone)" platform_cone="$(arg platform_cone)"/>
    <xacro:parastiff_limb name="ups${k + 1}" type="UPS"
        ax="${rups * cos(a_ups)}" ay="${rups * sin(a_ups)}" az="0"
        bx="${rp * cos(b_ups)}" by="${rp * sin(b_ups)}" bz="0"
        px="0" py="0" pz="${h}" min_length="$(arg min_length)" max_length="$(arg max_length)"
        diameter="$(arg diameter)" young="$(arg young)" shear="$(arg shear)"
        joint_range="$(arg joint_range)" base_cone="$(arg base_cone)" platform_cone="$(arg platform_cone)"/>
  </xacro:macro>
  <xacro:spherical_pair k="0"/>
  <xacro:spherical_pair k="1"/>
  <xacro:spherical_pair k="2"/>
</robot>

<?xml version="1.0"?>
<!-- Base and platform bodies (lengths in m). -->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="parastiff_base" params="radius">
    <link name="base">
      <visual>
        <origin xyz="0 0 -0.01" rpy="0 0 0"/>
        <geometry><cylinder radius="${1.15 * radius}" length="0.02"/></geometry>
        <material name="parastiff_base"><color rgba="0.25 0.27 0.30 1"/></material>
      </visual>
    </link>
  </xacro:macro>

  <!-- The platform; layout "floating" hangs it from the base on a floating joint,
       layout "hanging" leaves it to the carrier limb. -->
  <xacro:macro name="parastiff_platform" params="radius height layout">
    <link name="platform">
      <visual>
        <origin xyz="0 0 0.008" rpy="0 0 0"/>
        <geometry><cylinder radius="${1.1 * radius}" length="0.016"/></geometry>
        <material name="parastiff_platform"><color rgba="0.36 0.52 0.72 1"/></material>
      </visual>
    </link>
    <xacro:if value="${layout == 'floating'}">
      <joint name="platform_free" type="floating">
        <parent link="base"/>
        <child link="platform"/>
        <origin xyz="0 0 ${height}" rpy="0 0 0"/>
      </joint>
    </xacro:if>
    <xacro:if value="${layout not in ('floating', 'hanging')}">
      ${xacro.fatal('layout must be floating or hanging, got ' + layout)}
    </xacro:if>
    <platform link="platform" xyz="0 0 0"/>
  </xacro:macro>
</robot>

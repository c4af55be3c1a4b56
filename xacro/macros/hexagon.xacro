<?xml version="1.0"?>
<!-- Semi-regular hexagon joint layouts (angles in degrees in the arguments,
     lengths in m).

     Base joint A_i (i = 1..6) lies on a circle of radius base_radius at angle
       phase + 120 * ((i - 1) // 2) -/+ base_beta0 / 2      (minus for odd i),
     so that A1A2, A3A4 and A5A6 are the long sides, each seen from the centre
     under base_beta0.
     Platform joint B_i lies on a circle of radius platform_radius at angle
       phase - 60 + 120 * (i // 2) +/- platform_beta0 / 2   (plus for odd i),
     so that B2B3, B4B5 and B6B1 are the long sides, seen under platform_beta0.
     A platform_beta0 (or base_beta0) of 0 makes the joints meet in pairs. -->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">

  <xacro:macro name="parastiff_hexagon_limbs"
               params="index types base_radius platform_radius base_beta0 platform_beta0
                       phase height min_length max_length diameter young shear layout components:=''
                       joint_range:='' base_cone:='' platform_cone:='' cardan_offset:=0">
    <xacro:property name="i" value="${index + 1}"/>
    <xacro:property name="a_deg" value="${phase + 120 * (index // 2) + (-0.5 if index % 2 == 0 else 0.5) * base_beta0}"/>
    <xacro:property name="b_deg" value="${phase - 60 + 120 * ((index + 1) // 2) + (0.5 if index % 2 == 0 else -0.5) * platform_beta0}"/>
    <xacro:parastiff_limb name="leg${i}" type="${types[index].strip()}"
        ax="${base_radius * cos(radians(a_deg))}" ay="${base_radius * sin(radians(a_deg))}" az="0"
        bx="${platform_radius * cos(radians(b_deg))}" by="${platform_radius * sin(radians(b_deg))}" bz="0"
        px="0" py="0" pz="${height}"
        min_length="${min_length}" max_length="${max_length}"
        diameter="${diameter}" young="${young}" shear="${shear}"
        carrier="${layout == 'hanging' and index == 0}" components="${components}"
        joint_range="${joint_range}" base_cone="${base_cone}" platform_cone="${platform_cone}" cardan_offset="${cardan_offset}"/>
    <xacro:if value="${index + 1 &lt; 6}">
      <xacro:parastiff_hexagon_limbs index="${index + 1}" types="${types}"
          base_radius="${base_radius}" platform_radius="${platform_radius}"
          base_beta0="${base_beta0}" platform_beta0="${platform_beta0}" phase="${phase}"
          height="${height}" min_length="${min_length}" max_length="${max_length}"
          diameter="${diameter}" young="${young}" shear="${shear}" layout="${layout}" components="${components}"
          joint_range="${joint_range}" base_cone="${base_cone}" platform_cone="${platform_cone}" cardan_offset="${cardan_offset}"/>
    </xacro:if>
  </xacro:macro>
</robot>

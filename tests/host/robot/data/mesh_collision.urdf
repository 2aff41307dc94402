<?xml version="1.0"?>
<robot name="meshy">
  <link name="base"/>
  <joint name="j1" type="revolute">
    <parent link="base"/>
    <child link="forearm"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" velocity="1" effort="1"/>
    <hri_limits acceleration="1" jerk="10"/>
  </joint>
  <link name="forearm">
    <collision><geometry><mesh filename="package://x/forearm.stl"/></geometry></collision>
  </link>
</robot>

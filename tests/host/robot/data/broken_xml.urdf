<?xml version="1.0"?>
<robot name="broken">
  <link name="base"/>
  <joint name="j1" type="revolute">
    <parent link="base"/>
    <child link="l1"/>
  <!-- the </joint> end tag is missing -->
  <link name="l1"/>
</robot>

<mujoco model="conveyor_100x400_pool73">
  <compiler angle="radian" inertiafromgeom="false"/>

  <option integrator="implicitfast" cone="elliptic">
    <flag sleep="enable"/>
  </option>

  <default>
    <default class="p0smain"/>
    <default class="p1smain"/>
  </default>

  <worldbody>
    <geom name="surface" size="20 5 0.002" pos="0 0 -0.002" type="box" contype="0" conaffinity="0" rgba="0.2 0.22 0.25 1"/>
    <light name="sun" pos="0 0 3" type="directional"/>
    <body name="p0s0_steer" pos="21 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s0_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s0_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s0_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s0" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p0s1_steer" pos="21.1 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s1_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s1_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s1_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s1" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p0s2_steer" pos="21.2 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s2_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s2_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s2_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s2" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p0s3_steer" pos="21.3 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s3_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s3_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s3_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s3" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p0s4_steer" pos="21.4 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s4_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s4_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s4_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s4" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p0s5_steer" pos="21.5 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s5_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s5_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s5_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s5" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p0s6_steer" pos="21.6 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s6_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s6_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s6_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s6" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p0s7_steer" pos="21.7 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s7_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s7_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s7_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s7" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p0s8_steer" pos="21.8 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s8_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s8_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s8_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s8" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p0s9_steer" pos="21.9 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s9_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s9_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s9_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s9" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p0s10_steer" pos="22 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s10_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s10_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s10_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s10" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p0s11_steer" pos="22.1 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s11_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s11_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s11_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s11" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p0s12_steer" pos="22.2 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s12_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s12_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s12_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s12" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p0s13_steer" pos="22.3 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s13_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s13_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s13_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s13" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p0s14_steer" pos="22.4 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s14_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s14_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s14_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s14" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p0s15_steer" pos="22.5 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s15_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s15_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s15_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s15" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p0s16_steer" pos="22.6 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s16_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s16_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s16_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s16" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p0s17_steer" pos="22.7 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s17_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s17_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s17_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s17" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p0s18_steer" pos="22.8 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s18_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s18_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s18_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s18" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p0s19_steer" pos="22.9 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s19_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s19_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s19_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s19" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p0s20_steer" pos="23 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s20_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s20_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s20_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s20" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p0s21_steer" pos="23.1 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s21_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s21_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s21_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s21" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p0s22_steer" pos="23.2 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s22_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s22_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s22_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s22" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p0s23_steer" pos="23.3 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s23_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s23_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s23_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s23" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p0s24_steer" pos="23.4 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s24_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s24_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s24_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s24" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p0s25_steer" pos="23.5 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s25_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s25_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s25_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s25" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p0s26_steer" pos="23.6 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s26_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s26_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s26_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s26" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p0s27_steer" pos="23.7 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s27_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s27_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s27_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s27" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p0s28_steer" pos="23.8 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s28_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s28_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s28_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s28" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p0s29_steer" pos="23.9 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s29_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s29_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s29_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s29" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p0s30_steer" pos="24 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s30_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s30_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s30_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s30" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p0s31_steer" pos="24.1 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s31_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s31_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s31_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s31" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p0s32_steer" pos="24.2 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s32_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s32_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s32_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s32" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p0s33_steer" pos="24.3 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s33_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s33_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s33_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s33" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p0s34_steer" pos="24.4 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s34_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s34_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s34_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s34" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p0s35_steer" pos="24.5 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s35_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s35_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s35_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s35" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p0s36_steer" pos="24.6 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s36_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s36_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s36_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s36" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p0s37_steer" pos="24.7 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s37_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s37_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s37_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s37" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p0s38_steer" pos="24.8 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s38_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s38_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s38_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s38" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p0s39_steer" pos="24.9 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s39_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s39_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s39_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s39" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p0s40_steer" pos="25 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s40_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s40_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s40_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s40" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p0s41_steer" pos="25.1 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s41_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s41_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s41_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s41" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p0s42_steer" pos="25.2 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s42_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s42_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s42_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s42" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p0s43_steer" pos="25.3 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s43_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s43_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s43_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s43" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p0s44_steer" pos="25.4 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s44_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s44_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s44_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s44" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p0s45_steer" pos="25.5 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s45_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s45_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s45_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s45" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p0s46_steer" pos="25.6 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s46_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s46_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s46_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s46" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p0s47_steer" pos="25.7 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s47_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s47_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s47_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s47" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p0s48_steer" pos="25.8 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s48_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s48_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s48_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s48" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p0s49_steer" pos="25.9 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s49_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s49_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s49_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s49" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p0s50_steer" pos="26 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s50_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s50_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s50_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s50" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p0s51_steer" pos="26.1 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s51_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s51_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s51_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s51" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p0s52_steer" pos="26.2 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s52_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s52_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s52_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s52" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p0s53_steer" pos="26.3 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s53_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s53_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s53_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s53" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p0s54_steer" pos="26.4 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s54_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s54_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s54_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s54" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p0s55_steer" pos="26.5 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s55_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s55_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s55_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s55" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p0s56_steer" pos="26.6 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s56_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s56_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s56_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s56" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p0s57_steer" pos="26.7 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s57_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s57_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s57_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s57" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p0s58_steer" pos="26.8 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s58_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s58_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s58_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s58" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p0s59_steer" pos="26.9 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s59_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s59_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s59_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s59" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p0s60_steer" pos="27 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s60_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s60_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s60_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s60" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p0s61_steer" pos="27.1 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s61_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s61_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s61_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s61" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p0s62_steer" pos="27.2 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s62_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s62_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s62_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s62" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p0s63_steer" pos="27.3 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p0s63_steer" armature="0.001" damping="0.0001"/>
      <body name="p0s63_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p0s63_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p0s63" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p1s64_steer" pos="27.4 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p1s64_steer" armature="0.001" damping="0.0001"/>
      <body name="p1s64_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p1s64_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p1s64" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p1s65_steer" pos="27.5 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p1s65_steer" armature="0.001" damping="0.0001"/>
      <body name="p1s65_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p1s65_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p1s65" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p1s66_steer" pos="27.6 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p1s66_steer" armature="0.001" damping="0.0001"/>
      <body name="p1s66_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p1s66_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p1s66" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p1s67_steer" pos="27.7 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p1s67_steer" armature="0.001" damping="0.0001"/>
      <body name="p1s67_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p1s67_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p1s67" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p1s68_steer" pos="27.8 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p1s68_steer" armature="0.001" damping="0.0001"/>
      <body name="p1s68_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p1s68_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p1s68" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p1s69_steer" pos="27.9 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p1s69_steer" armature="0.001" damping="0.0001"/>
      <body name="p1s69_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p1s69_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p1s69" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p1s70_steer" pos="28 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p1s70_steer" armature="0.001" damping="0.0001"/>
      <body name="p1s70_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p1s70_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p1s70" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p1s71_steer" pos="28.1 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p1s71_steer" armature="0.001" damping="0.0001"/>
      <body name="p1s71_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p1s71_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p1s71" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="p1s72_steer" pos="28.2 0 -5" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="p1s72_steer" armature="0.001" damping="0.0001"/>
      <body name="p1s72_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="p1s72_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="p1s72" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="parcel0" pos="0 0 0.125" quat="0.894401 0 0 0.447267">
      <inertial pos="0 0 0" quat="0 0.707107 0 0.707107" mass="5" diaginertia="0.0541667 0.046875 0.0260417"/>
      <joint name="parcel0" type="free"/>
      <geom name="parcel0" size="0.15 0.1 0.075" type="box" contype="0" conaffinity="0" rgba="0.78 0.6 0.38 1" mass="0"/>
    </body>
  </worldbody>

  <contact>
    <pair geom1="p0s0" geom2="parcel0"/>
    <pair geom1="p0s1" geom2="parcel0"/>
    <pair geom1="p0s2" geom2="parcel0"/>
    <pair geom1="p0s3" geom2="parcel0"/>
    <pair geom1="p0s4" geom2="parcel0"/>
    <pair geom1="p0s5" geom2="parcel0"/>
    <pair geom1="p0s6" geom2="parcel0"/>
    <pair geom1="p0s7" geom2="parcel0"/>
    <pair geom1="p0s8" geom2="parcel0"/>
    <pair geom1="p0s9" geom2="parcel0"/>
    <pair geom1="p0s10" geom2="parcel0"/>
    <pair geom1="p0s11" geom2="parcel0"/>
    <pair geom1="p0s12" geom2="parcel0"/>
    <pair geom1="p0s13" geom2="parcel0"/>
    <pair geom1="p0s14" geom2="parcel0"/>
    <pair geom1="p0s15" geom2="parcel0"/>
    <pair geom1="p0s16" geom2="parcel0"/>
    <pair geom1="p0s17" geom2="parcel0"/>
    <pair geom1="p0s18" geom2="parcel0"/>
    <pair geom1="p0s19" geom2="parcel0"/>
    <pair geom1="p0s20" geom2="parcel0"/>
    <pair geom1="p0s21" geom2="parcel0"/>
    <pair geom1="p0s22" geom2="parcel0"/>
    <pair geom1="p0s23" geom2="parcel0"/>
    <pair geom1="p0s24" geom2="parcel0"/>
    <pair geom1="p0s25" geom2="parcel0"/>
    <pair geom1="p0s26" geom2="parcel0"/>
    <pair geom1="p0s27" geom2="parcel0"/>
    <pair geom1="p0s28" geom2="parcel0"/>
    <pair geom1="p0s29" geom2="parcel0"/>
    <pair geom1="p0s30" geom2="parcel0"/>
    <pair geom1="p0s31" geom2="parcel0"/>
    <pair geom1="p0s32" geom2="parcel0"/>
    <pair geom1="p0s33" geom2="parcel0"/>
    <pair geom1="p0s34" geom2="parcel0"/>
    <pair geom1="p0s35" geom2="parcel0"/>
    <pair geom1="p0s36" geom2="parcel0"/>
    <pair geom1="p0s37" geom2="parcel0"/>
    <pair geom1="p0s38" geom2="parcel0"/>
    <pair geom1="p0s39" geom2="parcel0"/>
    <pair geom1="p0s40" geom2="parcel0"/>
    <pair geom1="p0s41" geom2="parcel0"/>
    <pair geom1="p0s42" geom2="parcel0"/>
    <pair geom1="p0s43" geom2="parcel0"/>
    <pair geom1="p0s44" geom2="parcel0"/>
    <pair geom1="p0s45" geom2="parcel0"/>
    <pair geom1="p0s46" geom2="parcel0"/>
    <pair geom1="p0s47" geom2="parcel0"/>
    <pair geom1="p0s48" geom2="parcel0"/>
    <pair geom1="p0s49" geom2="parcel0"/>
    <pair geom1="p0s50" geom2="parcel0"/>
    <pair geom1="p0s51" geom2="parcel0"/>
    <pair geom1="p0s52" geom2="parcel0"/>
    <pair geom1="p0s53" geom2="parcel0"/>
    <pair geom1="p0s54" geom2="parcel0"/>
    <pair geom1="p0s55" geom2="parcel0"/>
    <pair geom1="p0s56" geom2="parcel0"/>
    <pair geom1="p0s57" geom2="parcel0"/>
    <pair geom1="p0s58" geom2="parcel0"/>
    <pair geom1="p0s59" geom2="parcel0"/>
    <pair geom1="p0s60" geom2="parcel0"/>
    <pair geom1="p0s61" geom2="parcel0"/>
    <pair geom1="p0s62" geom2="parcel0"/>
    <pair geom1="p0s63" geom2="parcel0"/>
    <pair geom1="p1s64" geom2="parcel0"/>
    <pair geom1="p1s65" geom2="parcel0"/>
    <pair geom1="p1s66" geom2="parcel0"/>
    <pair geom1="p1s67" geom2="parcel0"/>
    <pair geom1="p1s68" geom2="parcel0"/>
    <pair geom1="p1s69" geom2="parcel0"/>
    <pair geom1="p1s70" geom2="parcel0"/>
    <pair geom1="p1s71" geom2="parcel0"/>
    <pair geom1="p1s72" geom2="parcel0"/>
  </contact>

  <actuator>
    <general name="p0s0_steer" joint="p0s0_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s0_spin" joint="p0s0_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p0s1_steer" joint="p0s1_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s1_spin" joint="p0s1_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p0s2_steer" joint="p0s2_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s2_spin" joint="p0s2_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p0s3_steer" joint="p0s3_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s3_spin" joint="p0s3_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p0s4_steer" joint="p0s4_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s4_spin" joint="p0s4_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p0s5_steer" joint="p0s5_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s5_spin" joint="p0s5_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p0s6_steer" joint="p0s6_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s6_spin" joint="p0s6_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p0s7_steer" joint="p0s7_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s7_spin" joint="p0s7_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p0s8_steer" joint="p0s8_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s8_spin" joint="p0s8_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p0s9_steer" joint="p0s9_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s9_spin" joint="p0s9_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p0s10_steer" joint="p0s10_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s10_spin" joint="p0s10_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p0s11_steer" joint="p0s11_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s11_spin" joint="p0s11_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p0s12_steer" joint="p0s12_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s12_spin" joint="p0s12_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p0s13_steer" joint="p0s13_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s13_spin" joint="p0s13_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p0s14_steer" joint="p0s14_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s14_spin" joint="p0s14_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p0s15_steer" joint="p0s15_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s15_spin" joint="p0s15_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p0s16_steer" joint="p0s16_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s16_spin" joint="p0s16_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p0s17_steer" joint="p0s17_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s17_spin" joint="p0s17_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p0s18_steer" joint="p0s18_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s18_spin" joint="p0s18_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p0s19_steer" joint="p0s19_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s19_spin" joint="p0s19_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p0s20_steer" joint="p0s20_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s20_spin" joint="p0s20_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p0s21_steer" joint="p0s21_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s21_spin" joint="p0s21_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p0s22_steer" joint="p0s22_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s22_spin" joint="p0s22_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p0s23_steer" joint="p0s23_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s23_spin" joint="p0s23_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p0s24_steer" joint="p0s24_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s24_spin" joint="p0s24_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p0s25_steer" joint="p0s25_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s25_spin" joint="p0s25_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p0s26_steer" joint="p0s26_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s26_spin" joint="p0s26_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p0s27_steer" joint="p0s27_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s27_spin" joint="p0s27_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p0s28_steer" joint="p0s28_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s28_spin" joint="p0s28_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p0s29_steer" joint="p0s29_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s29_spin" joint="p0s29_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p0s30_steer" joint="p0s30_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s30_spin" joint="p0s30_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p0s31_steer" joint="p0s31_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s31_spin" joint="p0s31_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p0s32_steer" joint="p0s32_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s32_spin" joint="p0s32_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p0s33_steer" joint="p0s33_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s33_spin" joint="p0s33_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p0s34_steer" joint="p0s34_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s34_spin" joint="p0s34_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p0s35_steer" joint="p0s35_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s35_spin" joint="p0s35_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p0s36_steer" joint="p0s36_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s36_spin" joint="p0s36_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p0s37_steer" joint="p0s37_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s37_spin" joint="p0s37_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p0s38_steer" joint="p0s38_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s38_spin" joint="p0s38_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p0s39_steer" joint="p0s39_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s39_spin" joint="p0s39_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p0s40_steer" joint="p0s40_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s40_spin" joint="p0s40_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p0s41_steer" joint="p0s41_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s41_spin" joint="p0s41_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p0s42_steer" joint="p0s42_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s42_spin" joint="p0s42_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p0s43_steer" joint="p0s43_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s43_spin" joint="p0s43_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p0s44_steer" joint="p0s44_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s44_spin" joint="p0s44_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p0s45_steer" joint="p0s45_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s45_spin" joint="p0s45_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p0s46_steer" joint="p0s46_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s46_spin" joint="p0s46_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p0s47_steer" joint="p0s47_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s47_spin" joint="p0s47_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p0s48_steer" joint="p0s48_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s48_spin" joint="p0s48_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p0s49_steer" joint="p0s49_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s49_spin" joint="p0s49_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p0s50_steer" joint="p0s50_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s50_spin" joint="p0s50_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p0s51_steer" joint="p0s51_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s51_spin" joint="p0s51_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p0s52_steer" joint="p0s52_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s52_spin" joint="p0s52_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p0s53_steer" joint="p0s53_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s53_spin" joint="p0s53_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p0s54_steer" joint="p0s54_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s54_spin" joint="p0s54_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p0s55_steer" joint="p0s55_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s55_spin" joint="p0s55_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p0s56_steer" joint="p0s56_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s56_spin" joint="p0s56_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p0s57_steer" joint="p0s57_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s57_spin" joint="p0s57_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p0s58_steer" joint="p0s58_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s58_spin" joint="p0s58_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p0s59_steer" joint="p0s59_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s59_spin" joint="p0s59_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p0s60_steer" joint="p0s60_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s60_spin" joint="p0s60_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p0s61_steer" joint="p0s61_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s61_spin" joint="p0s61_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p0s62_steer" joint="p0s62_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s62_spin" joint="p0s62_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p0s63_steer" joint="p0s63_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p0s63_spin" joint="p0s63_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p1s64_steer" joint="p1s64_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p1s64_spin" joint="p1s64_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p1s65_steer" joint="p1s65_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p1s65_spin" joint="p1s65_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p1s66_steer" joint="p1s66_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p1s66_spin" joint="p1s66_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p1s67_steer" joint="p1s67_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p1s67_spin" joint="p1s67_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p1s68_steer" joint="p1s68_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p1s68_spin" joint="p1s68_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p1s69_steer" joint="p1s69_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p1s69_spin" joint="p1s69_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p1s70_steer" joint="p1s70_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p1s70_spin" joint="p1s70_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p1s71_steer" joint="p1s71_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p1s71_spin" joint="p1s71_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="p1s72_steer" joint="p1s72_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="p1s72_spin" joint="p1s72_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
  </actuator>
</mujoco>

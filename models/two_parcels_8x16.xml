<mujoco model="conveyor_8x16_all">
  <compiler angle="radian" inertiafromgeom="false"/>

  <option integrator="implicitfast" cone="elliptic">
    <flag sleep="enable"/>
  </option>

  <default>
    <default class="r0main"/>
    <default class="r1main"/>
    <default class="r2main"/>
    <default class="r3main"/>
    <default class="r4main"/>
    <default class="r5main"/>
    <default class="r6main"/>
    <default class="r7main"/>
  </default>

  <worldbody>
    <geom name="surface" size="0.8 0.4 0.002" pos="0 0 -0.002" type="box" contype="0" conaffinity="0" rgba="0.2 0.22 0.25 1"/>
    <light name="sun" pos="0 0 3" type="directional"/>
    <body name="r0c0_steer" pos="-0.75 -0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r0c0_steer" armature="0.001" damping="0.0001"/>
      <body name="r0c0_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r0c0_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c0" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c1_steer" pos="-0.65 -0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r0c1_steer" armature="0.001" damping="0.0001"/>
      <body name="r0c1_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r0c1_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c1" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c2_steer" pos="-0.55 -0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r0c2_steer" armature="0.001" damping="0.0001"/>
      <body name="r0c2_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r0c2_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c2" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c3_steer" pos="-0.45 -0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r0c3_steer" armature="0.001" damping="0.0001"/>
      <body name="r0c3_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r0c3_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c3" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c4_steer" pos="-0.35 -0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r0c4_steer" armature="0.001" damping="0.0001"/>
      <body name="r0c4_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r0c4_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c4" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c5_steer" pos="-0.25 -0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r0c5_steer" armature="0.001" damping="0.0001"/>
      <body name="r0c5_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r0c5_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c5" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c6_steer" pos="-0.15 -0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r0c6_steer" armature="0.001" damping="0.0001"/>
      <body name="r0c6_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r0c6_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c6" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c7_steer" pos="-0.05 -0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r0c7_steer" armature="0.001" damping="0.0001"/>
      <body name="r0c7_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r0c7_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c7" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c8_steer" pos="0.05 -0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r0c8_steer" armature="0.001" damping="0.0001"/>
      <body name="r0c8_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r0c8_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c8" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c9_steer" pos="0.15 -0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r0c9_steer" armature="0.001" damping="0.0001"/>
      <body name="r0c9_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r0c9_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c9" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c10_steer" pos="0.25 -0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r0c10_steer" armature="0.001" damping="0.0001"/>
      <body name="r0c10_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r0c10_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c10" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c11_steer" pos="0.35 -0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r0c11_steer" armature="0.001" damping="0.0001"/>
      <body name="r0c11_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r0c11_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c11" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c12_steer" pos="0.45 -0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r0c12_steer" armature="0.001" damping="0.0001"/>
      <body name="r0c12_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r0c12_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c12" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c13_steer" pos="0.55 -0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r0c13_steer" armature="0.001" damping="0.0001"/>
      <body name="r0c13_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r0c13_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c13" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c14_steer" pos="0.65 -0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r0c14_steer" armature="0.001" damping="0.0001"/>
      <body name="r0c14_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r0c14_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c14" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c15_steer" pos="0.75 -0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r0c15_steer" armature="0.001" damping="0.0001"/>
      <body name="r0c15_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r0c15_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c15" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c0_steer" pos="-0.75 -0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r1c0_steer" armature="0.001" damping="0.0001"/>
      <body name="r1c0_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r1c0_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c0" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c1_steer" pos="-0.65 -0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r1c1_steer" armature="0.001" damping="0.0001"/>
      <body name="r1c1_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r1c1_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c1" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c2_steer" pos="-0.55 -0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r1c2_steer" armature="0.001" damping="0.0001"/>
      <body name="r1c2_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r1c2_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c2" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c3_steer" pos="-0.45 -0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r1c3_steer" armature="0.001" damping="0.0001"/>
      <body name="r1c3_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r1c3_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c3" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c4_steer" pos="-0.35 -0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r1c4_steer" armature="0.001" damping="0.0001"/>
      <body name="r1c4_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r1c4_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c4" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c5_steer" pos="-0.25 -0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r1c5_steer" armature="0.001" damping="0.0001"/>
      <body name="r1c5_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r1c5_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c5" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c6_steer" pos="-0.15 -0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r1c6_steer" armature="0.001" damping="0.0001"/>
      <body name="r1c6_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r1c6_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c6" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c7_steer" pos="-0.05 -0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r1c7_steer" armature="0.001" damping="0.0001"/>
      <body name="r1c7_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r1c7_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c7" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c8_steer" pos="0.05 -0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r1c8_steer" armature="0.001" damping="0.0001"/>
      <body name="r1c8_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r1c8_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c8" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c9_steer" pos="0.15 -0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r1c9_steer" armature="0.001" damping="0.0001"/>
      <body name="r1c9_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r1c9_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c9" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c10_steer" pos="0.25 -0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r1c10_steer" armature="0.001" damping="0.0001"/>
      <body name="r1c10_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r1c10_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c10" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c11_steer" pos="0.35 -0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r1c11_steer" armature="0.001" damping="0.0001"/>
      <body name="r1c11_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r1c11_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c11" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c12_steer" pos="0.45 -0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r1c12_steer" armature="0.001" damping="0.0001"/>
      <body name="r1c12_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r1c12_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c12" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c13_steer" pos="0.55 -0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r1c13_steer" armature="0.001" damping="0.0001"/>
      <body name="r1c13_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r1c13_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c13" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c14_steer" pos="0.65 -0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r1c14_steer" armature="0.001" damping="0.0001"/>
      <body name="r1c14_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r1c14_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c14" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c15_steer" pos="0.75 -0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r1c15_steer" armature="0.001" damping="0.0001"/>
      <body name="r1c15_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r1c15_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c15" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c0_steer" pos="-0.75 -0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r2c0_steer" armature="0.001" damping="0.0001"/>
      <body name="r2c0_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r2c0_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c0" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c1_steer" pos="-0.65 -0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r2c1_steer" armature="0.001" damping="0.0001"/>
      <body name="r2c1_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r2c1_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c1" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c2_steer" pos="-0.55 -0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r2c2_steer" armature="0.001" damping="0.0001"/>
      <body name="r2c2_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r2c2_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c2" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c3_steer" pos="-0.45 -0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r2c3_steer" armature="0.001" damping="0.0001"/>
      <body name="r2c3_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r2c3_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c3" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c4_steer" pos="-0.35 -0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r2c4_steer" armature="0.001" damping="0.0001"/>
      <body name="r2c4_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r2c4_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c4" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c5_steer" pos="-0.25 -0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r2c5_steer" armature="0.001" damping="0.0001"/>
      <body name="r2c5_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r2c5_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c5" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c6_steer" pos="-0.15 -0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r2c6_steer" armature="0.001" damping="0.0001"/>
      <body name="r2c6_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r2c6_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c6" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c7_steer" pos="-0.05 -0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r2c7_steer" armature="0.001" damping="0.0001"/>
      <body name="r2c7_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r2c7_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c7" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c8_steer" pos="0.05 -0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r2c8_steer" armature="0.001" damping="0.0001"/>
      <body name="r2c8_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r2c8_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c8" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c9_steer" pos="0.15 -0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r2c9_steer" armature="0.001" damping="0.0001"/>
      <body name="r2c9_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r2c9_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c9" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c10_steer" pos="0.25 -0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r2c10_steer" armature="0.001" damping="0.0001"/>
      <body name="r2c10_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r2c10_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c10" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c11_steer" pos="0.35 -0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r2c11_steer" armature="0.001" damping="0.0001"/>
      <body name="r2c11_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r2c11_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c11" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c12_steer" pos="0.45 -0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r2c12_steer" armature="0.001" damping="0.0001"/>
      <body name="r2c12_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r2c12_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c12" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c13_steer" pos="0.55 -0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r2c13_steer" armature="0.001" damping="0.0001"/>
      <body name="r2c13_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r2c13_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c13" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c14_steer" pos="0.65 -0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r2c14_steer" armature="0.001" damping="0.0001"/>
      <body name="r2c14_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r2c14_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c14" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c15_steer" pos="0.75 -0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r2c15_steer" armature="0.001" damping="0.0001"/>
      <body name="r2c15_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r2c15_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c15" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c0_steer" pos="-0.75 -0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r3c0_steer" armature="0.001" damping="0.0001"/>
      <body name="r3c0_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r3c0_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c0" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c1_steer" pos="-0.65 -0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r3c1_steer" armature="0.001" damping="0.0001"/>
      <body name="r3c1_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r3c1_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c1" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c2_steer" pos="-0.55 -0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r3c2_steer" armature="0.001" damping="0.0001"/>
      <body name="r3c2_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r3c2_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c2" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c3_steer" pos="-0.45 -0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r3c3_steer" armature="0.001" damping="0.0001"/>
      <body name="r3c3_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r3c3_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c3" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c4_steer" pos="-0.35 -0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r3c4_steer" armature="0.001" damping="0.0001"/>
      <body name="r3c4_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r3c4_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c4" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c5_steer" pos="-0.25 -0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r3c5_steer" armature="0.001" damping="0.0001"/>
      <body name="r3c5_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r3c5_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c5" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c6_steer" pos="-0.15 -0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r3c6_steer" armature="0.001" damping="0.0001"/>
      <body name="r3c6_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r3c6_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c6" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c7_steer" pos="-0.05 -0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r3c7_steer" armature="0.001" damping="0.0001"/>
      <body name="r3c7_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r3c7_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c7" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c8_steer" pos="0.05 -0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r3c8_steer" armature="0.001" damping="0.0001"/>
      <body name="r3c8_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r3c8_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c8" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c9_steer" pos="0.15 -0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r3c9_steer" armature="0.001" damping="0.0001"/>
      <body name="r3c9_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r3c9_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c9" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c10_steer" pos="0.25 -0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r3c10_steer" armature="0.001" damping="0.0001"/>
      <body name="r3c10_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r3c10_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c10" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c11_steer" pos="0.35 -0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r3c11_steer" armature="0.001" damping="0.0001"/>
      <body name="r3c11_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r3c11_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c11" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c12_steer" pos="0.45 -0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r3c12_steer" armature="0.001" damping="0.0001"/>
      <body name="r3c12_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r3c12_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c12" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c13_steer" pos="0.55 -0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r3c13_steer" armature="0.001" damping="0.0001"/>
      <body name="r3c13_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r3c13_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c13" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c14_steer" pos="0.65 -0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r3c14_steer" armature="0.001" damping="0.0001"/>
      <body name="r3c14_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r3c14_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c14" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c15_steer" pos="0.75 -0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r3c15_steer" armature="0.001" damping="0.0001"/>
      <body name="r3c15_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r3c15_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c15" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c0_steer" pos="-0.75 0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r4c0_steer" armature="0.001" damping="0.0001"/>
      <body name="r4c0_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r4c0_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c0" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c1_steer" pos="-0.65 0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r4c1_steer" armature="0.001" damping="0.0001"/>
      <body name="r4c1_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r4c1_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c1" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c2_steer" pos="-0.55 0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r4c2_steer" armature="0.001" damping="0.0001"/>
      <body name="r4c2_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r4c2_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c2" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c3_steer" pos="-0.45 0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r4c3_steer" armature="0.001" damping="0.0001"/>
      <body name="r4c3_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r4c3_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c3" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c4_steer" pos="-0.35 0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r4c4_steer" armature="0.001" damping="0.0001"/>
      <body name="r4c4_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r4c4_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c4" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c5_steer" pos="-0.25 0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r4c5_steer" armature="0.001" damping="0.0001"/>
      <body name="r4c5_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r4c5_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c5" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c6_steer" pos="-0.15 0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r4c6_steer" armature="0.001" damping="0.0001"/>
      <body name="r4c6_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r4c6_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c6" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c7_steer" pos="-0.05 0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r4c7_steer" armature="0.001" damping="0.0001"/>
      <body name="r4c7_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r4c7_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c7" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c8_steer" pos="0.05 0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r4c8_steer" armature="0.001" damping="0.0001"/>
      <body name="r4c8_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r4c8_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c8" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c9_steer" pos="0.15 0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r4c9_steer" armature="0.001" damping="0.0001"/>
      <body name="r4c9_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r4c9_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c9" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c10_steer" pos="0.25 0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r4c10_steer" armature="0.001" damping="0.0001"/>
      <body name="r4c10_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r4c10_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c10" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c11_steer" pos="0.35 0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r4c11_steer" armature="0.001" damping="0.0001"/>
      <body name="r4c11_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r4c11_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c11" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c12_steer" pos="0.45 0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r4c12_steer" armature="0.001" damping="0.0001"/>
      <body name="r4c12_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r4c12_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c12" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c13_steer" pos="0.55 0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r4c13_steer" armature="0.001" damping="0.0001"/>
      <body name="r4c13_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r4c13_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c13" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c14_steer" pos="0.65 0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r4c14_steer" armature="0.001" damping="0.0001"/>
      <body name="r4c14_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r4c14_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c14" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c15_steer" pos="0.75 0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r4c15_steer" armature="0.001" damping="0.0001"/>
      <body name="r4c15_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r4c15_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c15" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c0_steer" pos="-0.75 0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r5c0_steer" armature="0.001" damping="0.0001"/>
      <body name="r5c0_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r5c0_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c0" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c1_steer" pos="-0.65 0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r5c1_steer" armature="0.001" damping="0.0001"/>
      <body name="r5c1_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r5c1_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c1" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c2_steer" pos="-0.55 0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r5c2_steer" armature="0.001" damping="0.0001"/>
      <body name="r5c2_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r5c2_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c2" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c3_steer" pos="-0.45 0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r5c3_steer" armature="0.001" damping="0.0001"/>
      <body name="r5c3_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r5c3_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c3" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c4_steer" pos="-0.35 0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r5c4_steer" armature="0.001" damping="0.0001"/>
      <body name="r5c4_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r5c4_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c4" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c5_steer" pos="-0.25 0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r5c5_steer" armature="0.001" damping="0.0001"/>
      <body name="r5c5_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r5c5_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c5" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c6_steer" pos="-0.15 0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r5c6_steer" armature="0.001" damping="0.0001"/>
      <body name="r5c6_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r5c6_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c6" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c7_steer" pos="-0.05 0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r5c7_steer" armature="0.001" damping="0.0001"/>
      <body name="r5c7_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r5c7_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c7" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c8_steer" pos="0.05 0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r5c8_steer" armature="0.001" damping="0.0001"/>
      <body name="r5c8_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r5c8_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c8" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c9_steer" pos="0.15 0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r5c9_steer" armature="0.001" damping="0.0001"/>
      <body name="r5c9_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r5c9_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c9" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c10_steer" pos="0.25 0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r5c10_steer" armature="0.001" damping="0.0001"/>
      <body name="r5c10_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r5c10_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c10" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c11_steer" pos="0.35 0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r5c11_steer" armature="0.001" damping="0.0001"/>
      <body name="r5c11_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r5c11_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c11" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c12_steer" pos="0.45 0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r5c12_steer" armature="0.001" damping="0.0001"/>
      <body name="r5c12_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r5c12_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c12" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c13_steer" pos="0.55 0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r5c13_steer" armature="0.001" damping="0.0001"/>
      <body name="r5c13_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r5c13_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c13" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c14_steer" pos="0.65 0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r5c14_steer" armature="0.001" damping="0.0001"/>
      <body name="r5c14_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r5c14_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c14" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c15_steer" pos="0.75 0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r5c15_steer" armature="0.001" damping="0.0001"/>
      <body name="r5c15_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r5c15_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c15" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c0_steer" pos="-0.75 0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r6c0_steer" armature="0.001" damping="0.0001"/>
      <body name="r6c0_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r6c0_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c0" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c1_steer" pos="-0.65 0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r6c1_steer" armature="0.001" damping="0.0001"/>
      <body name="r6c1_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r6c1_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c1" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c2_steer" pos="-0.55 0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r6c2_steer" armature="0.001" damping="0.0001"/>
      <body name="r6c2_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r6c2_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c2" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c3_steer" pos="-0.45 0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r6c3_steer" armature="0.001" damping="0.0001"/>
      <body name="r6c3_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r6c3_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c3" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c4_steer" pos="-0.35 0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r6c4_steer" armature="0.001" damping="0.0001"/>
      <body name="r6c4_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r6c4_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c4" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c5_steer" pos="-0.25 0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r6c5_steer" armature="0.001" damping="0.0001"/>
      <body name="r6c5_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r6c5_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c5" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c6_steer" pos="-0.15 0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r6c6_steer" armature="0.001" damping="0.0001"/>
      <body name="r6c6_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r6c6_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c6" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c7_steer" pos="-0.05 0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r6c7_steer" armature="0.001" damping="0.0001"/>
      <body name="r6c7_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r6c7_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c7" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c8_steer" pos="0.05 0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r6c8_steer" armature="0.001" damping="0.0001"/>
      <body name="r6c8_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r6c8_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c8" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c9_steer" pos="0.15 0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r6c9_steer" armature="0.001" damping="0.0001"/>
      <body name="r6c9_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r6c9_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c9" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c10_steer" pos="0.25 0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r6c10_steer" armature="0.001" damping="0.0001"/>
      <body name="r6c10_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r6c10_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c10" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c11_steer" pos="0.35 0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r6c11_steer" armature="0.001" damping="0.0001"/>
      <body name="r6c11_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r6c11_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c11" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c12_steer" pos="0.45 0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r6c12_steer" armature="0.001" damping="0.0001"/>
      <body name="r6c12_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r6c12_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c12" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c13_steer" pos="0.55 0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r6c13_steer" armature="0.001" damping="0.0001"/>
      <body name="r6c13_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r6c13_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c13" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c14_steer" pos="0.65 0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r6c14_steer" armature="0.001" damping="0.0001"/>
      <body name="r6c14_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r6c14_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c14" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c15_steer" pos="0.75 0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r6c15_steer" armature="0.001" damping="0.0001"/>
      <body name="r6c15_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r6c15_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c15" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c0_steer" pos="-0.75 0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r7c0_steer" armature="0.001" damping="0.0001"/>
      <body name="r7c0_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r7c0_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c0" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c1_steer" pos="-0.65 0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r7c1_steer" armature="0.001" damping="0.0001"/>
      <body name="r7c1_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r7c1_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c1" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c2_steer" pos="-0.55 0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r7c2_steer" armature="0.001" damping="0.0001"/>
      <body name="r7c2_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r7c2_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c2" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c3_steer" pos="-0.45 0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r7c3_steer" armature="0.001" damping="0.0001"/>
      <body name="r7c3_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r7c3_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c3" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c4_steer" pos="-0.35 0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r7c4_steer" armature="0.001" damping="0.0001"/>
      <body name="r7c4_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r7c4_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c4" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c5_steer" pos="-0.25 0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r7c5_steer" armature="0.001" damping="0.0001"/>
      <body name="r7c5_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r7c5_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c5" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c6_steer" pos="-0.15 0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r7c6_steer" armature="0.001" damping="0.0001"/>
      <body name="r7c6_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r7c6_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c6" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c7_steer" pos="-0.05 0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r7c7_steer" armature="0.001" damping="0.0001"/>
      <body name="r7c7_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r7c7_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c7" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c8_steer" pos="0.05 0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r7c8_steer" armature="0.001" damping="0.0001"/>
      <body name="r7c8_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r7c8_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c8" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c9_steer" pos="0.15 0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r7c9_steer" armature="0.001" damping="0.0001"/>
      <body name="r7c9_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r7c9_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c9" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c10_steer" pos="0.25 0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r7c10_steer" armature="0.001" damping="0.0001"/>
      <body name="r7c10_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r7c10_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c10" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c11_steer" pos="0.35 0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r7c11_steer" armature="0.001" damping="0.0001"/>
      <body name="r7c11_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r7c11_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c11" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c12_steer" pos="0.45 0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r7c12_steer" armature="0.001" damping="0.0001"/>
      <body name="r7c12_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r7c12_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c12" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c13_steer" pos="0.55 0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r7c13_steer" armature="0.001" damping="0.0001"/>
      <body name="r7c13_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r7c13_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c13" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c14_steer" pos="0.65 0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r7c14_steer" armature="0.001" damping="0.0001"/>
      <body name="r7c14_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r7c14_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c14" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c15_steer" pos="0.75 0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r7c15_steer" armature="0.001" damping="0.0001"/>
      <body name="r7c15_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r7c15_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c15" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="parcel0" pos="-0.4 -0.2 0.1" quat="1 0 0 1.15969e-06">
      <inertial pos="0 0 0" quat="0 0.707107 0 0.707107" mass="2" diaginertia="0.0104167 0.00833333 0.00541667"/>
      <joint name="parcel0" type="free"/>
      <geom name="parcel0" size="0.1 0.075 0.05" type="box" contype="0" conaffinity="0" rgba="0.78 0.6 0.38 1" mass="0"/>
    </body>
    <body name="parcel1" pos="0.4 -0.2 0.1" quat="1 0 0 1.15969e-06">
      <inertial pos="0 0 0" quat="0 0.707107 0 0.707107" mass="2" diaginertia="0.0104167 0.00833333 0.00541667"/>
      <joint name="parcel1" type="free"/>
      <geom name="parcel1" size="0.1 0.075 0.05" type="box" contype="0" conaffinity="0" rgba="0.35 0.55 0.8 1" mass="0"/>
    </body>
  </worldbody>

  <contact>
    <pair geom1="r0c0" geom2="parcel0"/>
    <pair geom1="r0c1" geom2="parcel0"/>
    <pair geom1="r0c2" geom2="parcel0"/>
    <pair geom1="r0c3" geom2="parcel0"/>
    <pair geom1="r0c4" geom2="parcel0"/>
    <pair geom1="r0c5" geom2="parcel0"/>
    <pair geom1="r0c6" geom2="parcel0"/>
    <pair geom1="r0c7" geom2="parcel0"/>
    <pair geom1="r0c8" geom2="parcel0"/>
    <pair geom1="r0c9" geom2="parcel0"/>
    <pair geom1="r0c10" geom2="parcel0"/>
    <pair geom1="r0c11" geom2="parcel0"/>
    <pair geom1="r0c12" geom2="parcel0"/>
    <pair geom1="r0c13" geom2="parcel0"/>
    <pair geom1="r0c14" geom2="parcel0"/>
    <pair geom1="r0c15" geom2="parcel0"/>
    <pair geom1="r1c0" geom2="parcel0"/>
    <pair geom1="r1c1" geom2="parcel0"/>
    <pair geom1="r1c2" geom2="parcel0"/>
    <pair geom1="r1c3" geom2="parcel0"/>
    <pair geom1="r1c4" geom2="parcel0"/>
    <pair geom1="r1c5" geom2="parcel0"/>
    <pair geom1="r1c6" geom2="parcel0"/>
    <pair geom1="r1c7" geom2="parcel0"/>
    <pair geom1="r1c8" geom2="parcel0"/>
    <pair geom1="r1c9" geom2="parcel0"/>
    <pair geom1="r1c10" geom2="parcel0"/>
    <pair geom1="r1c11" geom2="parcel0"/>
    <pair geom1="r1c12" geom2="parcel0"/>
    <pair geom1="r1c13" geom2="parcel0"/>
    <pair geom1="r1c14" geom2="parcel0"/>
    <pair geom1="r1c15" geom2="parcel0"/>
    <pair geom1="r2c0" geom2="parcel0"/>
    <pair geom1="r2c1" geom2="parcel0"/>
    <pair geom1="r2c2" geom2="parcel0"/>
    <pair geom1="r2c3" geom2="parcel0"/>
    <pair geom1="r2c4" geom2="parcel0"/>
    <pair geom1="r2c5" geom2="parcel0"/>
    <pair geom1="r2c6" geom2="parcel0"/>
    <pair geom1="r2c7" geom2="parcel0"/>
    <pair geom1="r2c8" geom2="parcel0"/>
    <pair geom1="r2c9" geom2="parcel0"/>
    <pair geom1="r2c10" geom2="parcel0"/>
    <pair geom1="r2c11" geom2="parcel0"/>
    <pair geom1="r2c12" geom2="parcel0"/>
    <pair geom1="r2c13" geom2="parcel0"/>
    <pair geom1="r2c14" geom2="parcel0"/>
    <pair geom1="r2c15" geom2="parcel0"/>
    <pair geom1="r3c0" geom2="parcel0"/>
    <pair geom1="r3c1" geom2="parcel0"/>
    <pair geom1="r3c2" geom2="parcel0"/>
    <pair geom1="r3c3" geom2="parcel0"/>
    <pair geom1="r3c4" geom2="parcel0"/>
    <pair geom1="r3c5" geom2="parcel0"/>
    <pair geom1="r3c6" geom2="parcel0"/>
    <pair geom1="r3c7" geom2="parcel0"/>
    <pair geom1="r3c8" geom2="parcel0"/>
    <pair geom1="r3c9" geom2="parcel0"/>
    <pair geom1="r3c10" geom2="parcel0"/>
    <pair geom1="r3c11" geom2="parcel0"/>
    <pair geom1="r3c12" geom2="parcel0"/>
    <pair geom1="r3c13" geom2="parcel0"/>
    <pair geom1="r3c14" geom2="parcel0"/>
    <pair geom1="r3c15" geom2="parcel0"/>
    <pair geom1="r4c0" geom2="parcel0"/>
    <pair geom1="r4c1" geom2="parcel0"/>
    <pair geom1="r4c2" geom2="parcel0"/>
    <pair geom1="r4c3" geom2="parcel0"/>
    <pair geom1="r4c4" geom2="parcel0"/>
    <pair geom1="r4c5" geom2="parcel0"/>
    <pair geom1="r4c6" geom2="parcel0"/>
    <pair geom1="r4c7" geom2="parcel0"/>
    <pair geom1="r4c8" geom2="parcel0"/>
    <pair geom1="r4c9" geom2="parcel0"/>
    <pair geom1="r4c10" geom2="parcel0"/>
    <pair geom1="r4c11" geom2="parcel0"/>
    <pair geom1="r4c12" geom2="parcel0"/>
    <pair geom1="r4c13" geom2="parcel0"/>
    <pair geom1="r4c14" geom2="parcel0"/>
    <pair geom1="r4c15" geom2="parcel0"/>
    <pair geom1="r5c0" geom2="parcel0"/>
    <pair geom1="r5c1" geom2="parcel0"/>
    <pair geom1="r5c2" geom2="parcel0"/>
    <pair geom1="r5c3" geom2="parcel0"/>
    <pair geom1="r5c4" geom2="parcel0"/>
    <pair geom1="r5c5" geom2="parcel0"/>
    <pair geom1="r5c6" geom2="parcel0"/>
    <pair geom1="r5c7" geom2="parcel0"/>
    <pair geom1="r5c8" geom2="parcel0"/>
    <pair geom1="r5c9" geom2="parcel0"/>
    <pair geom1="r5c10" geom2="parcel0"/>
    <pair geom1="r5c11" geom2="parcel0"/>
    <pair geom1="r5c12" geom2="parcel0"/>
    <pair geom1="r5c13" geom2="parcel0"/>
    <pair geom1="r5c14" geom2="parcel0"/>
    <pair geom1="r5c15" geom2="parcel0"/>
    <pair geom1="r6c0" geom2="parcel0"/>
    <pair geom1="r6c1" geom2="parcel0"/>
    <pair geom1="r6c2" geom2="parcel0"/>
    <pair geom1="r6c3" geom2="parcel0"/>
    <pair geom1="r6c4" geom2="parcel0"/>
    <pair geom1="r6c5" geom2="parcel0"/>
    <pair geom1="r6c6" geom2="parcel0"/>
    <pair geom1="r6c7" geom2="parcel0"/>
    <pair geom1="r6c8" geom2="parcel0"/>
    <pair geom1="r6c9" geom2="parcel0"/>
    <pair geom1="r6c10" geom2="parcel0"/>
    <pair geom1="r6c11" geom2="parcel0"/>
    <pair geom1="r6c12" geom2="parcel0"/>
    <pair geom1="r6c13" geom2="parcel0"/>
    <pair geom1="r6c14" geom2="parcel0"/>
    <pair geom1="r6c15" geom2="parcel0"/>
    <pair geom1="r7c0" geom2="parcel0"/>
    <pair geom1="r7c1" geom2="parcel0"/>
    <pair geom1="r7c2" geom2="parcel0"/>
    <pair geom1="r7c3" geom2="parcel0"/>
    <pair geom1="r7c4" geom2="parcel0"/>
    <pair geom1="r7c5" geom2="parcel0"/>
    <pair geom1="r7c6" geom2="parcel0"/>
    <pair geom1="r7c7" geom2="parcel0"/>
    <pair geom1="r7c8" geom2="parcel0"/>
    <pair geom1="r7c9" geom2="parcel0"/>
    <pair geom1="r7c10" geom2="parcel0"/>
    <pair geom1="r7c11" geom2="parcel0"/>
    <pair geom1="r7c12" geom2="parcel0"/>
    <pair geom1="r7c13" geom2="parcel0"/>
    <pair geom1="r7c14" geom2="parcel0"/>
    <pair geom1="r7c15" geom2="parcel0"/>
    <pair geom1="r0c0" geom2="parcel1"/>
    <pair geom1="r0c1" geom2="parcel1"/>
    <pair geom1="r0c2" geom2="parcel1"/>
    <pair geom1="r0c3" geom2="parcel1"/>
    <pair geom1="r0c4" geom2="parcel1"/>
    <pair geom1="r0c5" geom2="parcel1"/>
    <pair geom1="r0c6" geom2="parcel1"/>
    <pair geom1="r0c7" geom2="parcel1"/>
    <pair geom1="r0c8" geom2="parcel1"/>
    <pair geom1="r0c9" geom2="parcel1"/>
    <pair geom1="r0c10" geom2="parcel1"/>
    <pair geom1="r0c11" geom2="parcel1"/>
    <pair geom1="r0c12" geom2="parcel1"/>
    <pair geom1="r0c13" geom2="parcel1"/>
    <pair geom1="r0c14" geom2="parcel1"/>
    <pair geom1="r0c15" geom2="parcel1"/>
    <pair geom1="r1c0" geom2="parcel1"/>
    <pair geom1="r1c1" geom2="parcel1"/>
    <pair geom1="r1c2" geom2="parcel1"/>
    <pair geom1="r1c3" geom2="parcel1"/>
    <pair geom1="r1c4" geom2="parcel1"/>
    <pair geom1="r1c5" geom2="parcel1"/>
    <pair geom1="r1c6" geom2="parcel1"/>
    <pair geom1="r1c7" geom2="parcel1"/>
    <pair geom1="r1c8" geom2="parcel1"/>
    <pair geom1="r1c9" geom2="parcel1"/>
    <pair geom1="r1c10" geom2="parcel1"/>
    <pair geom1="r1c11" geom2="parcel1"/>
    <pair geom1="r1c12" geom2="parcel1"/>
    <pair geom1="r1c13" geom2="parcel1"/>
    <pair geom1="r1c14" geom2="parcel1"/>
    <pair geom1="r1c15" geom2="parcel1"/>
    <pair geom1="r2c0" geom2="parcel1"/>
    <pair geom1="r2c1" geom2="parcel1"/>
    <pair geom1="r2c2" geom2="parcel1"/>
    <pair geom1="r2c3" geom2="parcel1"/>
    <pair geom1="r2c4" geom2="parcel1"/>
    <pair geom1="r2c5" geom2="parcel1"/>
    <pair geom1="r2c6" geom2="parcel1"/>
    <pair geom1="r2c7" geom2="parcel1"/>
    <pair geom1="r2c8" geom2="parcel1"/>
    <pair geom1="r2c9" geom2="parcel1"/>
    <pair geom1="r2c10" geom2="parcel1"/>
    <pair geom1="r2c11" geom2="parcel1"/>
    <pair geom1="r2c12" geom2="parcel1"/>
    <pair geom1="r2c13" geom2="parcel1"/>
    <pair geom1="r2c14" geom2="parcel1"/>
    <pair geom1="r2c15" geom2="parcel1"/>
    <pair geom1="r3c0" geom2="parcel1"/>
    <pair geom1="r3c1" geom2="parcel1"/>
    <pair geom1="r3c2" geom2="parcel1"/>
    <pair geom1="r3c3" geom2="parcel1"/>
    <pair geom1="r3c4" geom2="parcel1"/>
    <pair geom1="r3c5" geom2="parcel1"/>
    <pair geom1="r3c6" geom2="parcel1"/>
    <pair geom1="r3c7" geom2="parcel1"/>
    <pair geom1="r3c8" geom2="parcel1"/>
    <pair geom1="r3c9" geom2="parcel1"/>
    <pair geom1="r3c10" geom2="parcel1"/>
    <pair geom1="r3c11" geom2="parcel1"/>
    <pair geom1="r3c12" geom2="parcel1"/>
    <pair geom1="r3c13" geom2="parcel1"/>
    <pair geom1="r3c14" geom2="parcel1"/>
    <pair geom1="r3c15" geom2="parcel1"/>
    <pair geom1="r4c0" geom2="parcel1"/>
    <pair geom1="r4c1" geom2="parcel1"/>
    <pair geom1="r4c2" geom2="parcel1"/>
    <pair geom1="r4c3" geom2="parcel1"/>
    <pair geom1="r4c4" geom2="parcel1"/>
    <pair geom1="r4c5" geom2="parcel1"/>
    <pair geom1="r4c6" geom2="parcel1"/>
    <pair geom1="r4c7" geom2="parcel1"/>
    <pair geom1="r4c8" geom2="parcel1"/>
    <pair geom1="r4c9" geom2="parcel1"/>
    <pair geom1="r4c10" geom2="parcel1"/>
    <pair geom1="r4c11" geom2="parcel1"/>
    <pair geom1="r4c12" geom2="parcel1"/>
    <pair geom1="r4c13" geom2="parcel1"/>
    <pair geom1="r4c14" geom2="parcel1"/>
    <pair geom1="r4c15" geom2="parcel1"/>
    <pair geom1="r5c0" geom2="parcel1"/>
    <pair geom1="r5c1" geom2="parcel1"/>
    <pair geom1="r5c2" geom2="parcel1"/>
    <pair geom1="r5c3" geom2="parcel1"/>
    <pair geom1="r5c4" geom2="parcel1"/>
    <pair geom1="r5c5" geom2="parcel1"/>
    <pair geom1="r5c6" geom2="parcel1"/>
    <pair geom1="r5c7" geom2="parcel1"/>
    <pair geom1="r5c8" geom2="parcel1"/>
    <pair geom1="r5c9" geom2="parcel1"/>
    <pair geom1="r5c10" geom2="parcel1"/>
    <pair geom1="r5c11" geom2="parcel1"/>
    <pair geom1="r5c12" geom2="parcel1"/>
    <pair geom1="r5c13" geom2="parcel1"/>
    <pair geom1="r5c14" geom2="parcel1"/>
    <pair geom1="r5c15" geom2="parcel1"/>
    <pair geom1="r6c0" geom2="parcel1"/>
    <pair geom1="r6c1" geom2="parcel1"/>
    <pair geom1="r6c2" geom2="parcel1"/>
    <pair geom1="r6c3" geom2="parcel1"/>
    <pair geom1="r6c4" geom2="parcel1"/>
    <pair geom1="r6c5" geom2="parcel1"/>
    <pair geom1="r6c6" geom2="parcel1"/>
    <pair geom1="r6c7" geom2="parcel1"/>
    <pair geom1="r6c8" geom2="parcel1"/>
    <pair geom1="r6c9" geom2="parcel1"/>
    <pair geom1="r6c10" geom2="parcel1"/>
    <pair geom1="r6c11" geom2="parcel1"/>
    <pair geom1="r6c12" geom2="parcel1"/>
    <pair geom1="r6c13" geom2="parcel1"/>
    <pair geom1="r6c14" geom2="parcel1"/>
    <pair geom1="r6c15" geom2="parcel1"/>
    <pair geom1="r7c0" geom2="parcel1"/>
    <pair geom1="r7c1" geom2="parcel1"/>
    <pair geom1="r7c2" geom2="parcel1"/>
    <pair geom1="r7c3" geom2="parcel1"/>
    <pair geom1="r7c4" geom2="parcel1"/>
    <pair geom1="r7c5" geom2="parcel1"/>
    <pair geom1="r7c6" geom2="parcel1"/>
    <pair geom1="r7c7" geom2="parcel1"/>
    <pair geom1="r7c8" geom2="parcel1"/>
    <pair geom1="r7c9" geom2="parcel1"/>
    <pair geom1="r7c10" geom2="parcel1"/>
    <pair geom1="r7c11" geom2="parcel1"/>
    <pair geom1="r7c12" geom2="parcel1"/>
    <pair geom1="r7c13" geom2="parcel1"/>
    <pair geom1="r7c14" geom2="parcel1"/>
    <pair geom1="r7c15" geom2="parcel1"/>
    <pair geom1="parcel0" geom2="parcel1"/>
  </contact>

  <actuator>
    <general name="r0c0_steer" joint="r0c0_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r0c0_spin" joint="r0c0_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r0c1_steer" joint="r0c1_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r0c1_spin" joint="r0c1_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r0c2_steer" joint="r0c2_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r0c2_spin" joint="r0c2_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r0c3_steer" joint="r0c3_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r0c3_spin" joint="r0c3_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r0c4_steer" joint="r0c4_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r0c4_spin" joint="r0c4_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r0c5_steer" joint="r0c5_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r0c5_spin" joint="r0c5_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r0c6_steer" joint="r0c6_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r0c6_spin" joint="r0c6_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r0c7_steer" joint="r0c7_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r0c7_spin" joint="r0c7_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r0c8_steer" joint="r0c8_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r0c8_spin" joint="r0c8_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r0c9_steer" joint="r0c9_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r0c9_spin" joint="r0c9_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r0c10_steer" joint="r0c10_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r0c10_spin" joint="r0c10_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r0c11_steer" joint="r0c11_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r0c11_spin" joint="r0c11_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r0c12_steer" joint="r0c12_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r0c12_spin" joint="r0c12_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r0c13_steer" joint="r0c13_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r0c13_spin" joint="r0c13_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r0c14_steer" joint="r0c14_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r0c14_spin" joint="r0c14_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r0c15_steer" joint="r0c15_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r0c15_spin" joint="r0c15_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r1c0_steer" joint="r1c0_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r1c0_spin" joint="r1c0_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r1c1_steer" joint="r1c1_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r1c1_spin" joint="r1c1_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r1c2_steer" joint="r1c2_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r1c2_spin" joint="r1c2_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r1c3_steer" joint="r1c3_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r1c3_spin" joint="r1c3_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r1c4_steer" joint="r1c4_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r1c4_spin" joint="r1c4_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r1c5_steer" joint="r1c5_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r1c5_spin" joint="r1c5_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r1c6_steer" joint="r1c6_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r1c6_spin" joint="r1c6_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r1c7_steer" joint="r1c7_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r1c7_spin" joint="r1c7_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r1c8_steer" joint="r1c8_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r1c8_spin" joint="r1c8_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r1c9_steer" joint="r1c9_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r1c9_spin" joint="r1c9_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r1c10_steer" joint="r1c10_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r1c10_spin" joint="r1c10_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r1c11_steer" joint="r1c11_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r1c11_spin" joint="r1c11_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r1c12_steer" joint="r1c12_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r1c12_spin" joint="r1c12_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r1c13_steer" joint="r1c13_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r1c13_spin" joint="r1c13_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r1c14_steer" joint="r1c14_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r1c14_spin" joint="r1c14_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r1c15_steer" joint="r1c15_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r1c15_spin" joint="r1c15_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r2c0_steer" joint="r2c0_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r2c0_spin" joint="r2c0_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r2c1_steer" joint="r2c1_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r2c1_spin" joint="r2c1_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r2c2_steer" joint="r2c2_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r2c2_spin" joint="r2c2_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r2c3_steer" joint="r2c3_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r2c3_spin" joint="r2c3_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r2c4_steer" joint="r2c4_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r2c4_spin" joint="r2c4_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r2c5_steer" joint="r2c5_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r2c5_spin" joint="r2c5_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r2c6_steer" joint="r2c6_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r2c6_spin" joint="r2c6_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r2c7_steer" joint="r2c7_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r2c7_spin" joint="r2c7_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r2c8_steer" joint="r2c8_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r2c8_spin" joint="r2c8_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r2c9_steer" joint="r2c9_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r2c9_spin" joint="r2c9_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r2c10_steer" joint="r2c10_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r2c10_spin" joint="r2c10_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r2c11_steer" joint="r2c11_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r2c11_spin" joint="r2c11_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r2c12_steer" joint="r2c12_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r2c12_spin" joint="r2c12_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r2c13_steer" joint="r2c13_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r2c13_spin" joint="r2c13_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r2c14_steer" joint="r2c14_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r2c14_spin" joint="r2c14_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r2c15_steer" joint="r2c15_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r2c15_spin" joint="r2c15_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r3c0_steer" joint="r3c0_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r3c0_spin" joint="r3c0_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r3c1_steer" joint="r3c1_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r3c1_spin" joint="r3c1_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r3c2_steer" joint="r3c2_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r3c2_spin" joint="r3c2_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r3c3_steer" joint="r3c3_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r3c3_spin" joint="r3c3_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r3c4_steer" joint="r3c4_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r3c4_spin" joint="r3c4_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r3c5_steer" joint="r3c5_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r3c5_spin" joint="r3c5_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r3c6_steer" joint="r3c6_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r3c6_spin" joint="r3c6_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r3c7_steer" joint="r3c7_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r3c7_spin" joint="r3c7_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r3c8_steer" joint="r3c8_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r3c8_spin" joint="r3c8_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r3c9_steer" joint="r3c9_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r3c9_spin" joint="r3c9_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r3c10_steer" joint="r3c10_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r3c10_spin" joint="r3c10_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r3c11_steer" joint="r3c11_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r3c11_spin" joint="r3c11_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r3c12_steer" joint="r3c12_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r3c12_spin" joint="r3c12_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r3c13_steer" joint="r3c13_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r3c13_spin" joint="r3c13_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r3c14_steer" joint="r3c14_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r3c14_spin" joint="r3c14_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r3c15_steer" joint="r3c15_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r3c15_spin" joint="r3c15_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r4c0_steer" joint="r4c0_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r4c0_spin" joint="r4c0_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r4c1_steer" joint="r4c1_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r4c1_spin" joint="r4c1_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r4c2_steer" joint="r4c2_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r4c2_spin" joint="r4c2_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r4c3_steer" joint="r4c3_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r4c3_spin" joint="r4c3_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r4c4_steer" joint="r4c4_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r4c4_spin" joint="r4c4_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r4c5_steer" joint="r4c5_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r4c5_spin" joint="r4c5_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r4c6_steer" joint="r4c6_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r4c6_spin" joint="r4c6_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r4c7_steer" joint="r4c7_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r4c7_spin" joint="r4c7_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r4c8_steer" joint="r4c8_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r4c8_spin" joint="r4c8_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r4c9_steer" joint="r4c9_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r4c9_spin" joint="r4c9_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r4c10_steer" joint="r4c10_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r4c10_spin" joint="r4c10_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r4c11_steer" joint="r4c11_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r4c11_spin" joint="r4c11_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r4c12_steer" joint="r4c12_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r4c12_spin" joint="r4c12_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r4c13_steer" joint="r4c13_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r4c13_spin" joint="r4c13_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r4c14_steer" joint="r4c14_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r4c14_spin" joint="r4c14_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r4c15_steer" joint="r4c15_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r4c15_spin" joint="r4c15_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r5c0_steer" joint="r5c0_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r5c0_spin" joint="r5c0_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r5c1_steer" joint="r5c1_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r5c1_spin" joint="r5c1_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r5c2_steer" joint="r5c2_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r5c2_spin" joint="r5c2_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r5c3_steer" joint="r5c3_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r5c3_spin" joint="r5c3_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r5c4_steer" joint="r5c4_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r5c4_spin" joint="r5c4_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r5c5_steer" joint="r5c5_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r5c5_spin" joint="r5c5_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r5c6_steer" joint="r5c6_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r5c6_spin" joint="r5c6_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r5c7_steer" joint="r5c7_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r5c7_spin" joint="r5c7_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r5c8_steer" joint="r5c8_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r5c8_spin" joint="r5c8_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r5c9_steer" joint="r5c9_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r5c9_spin" joint="r5c9_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r5c10_steer" joint="r5c10_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r5c10_spin" joint="r5c10_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r5c11_steer" joint="r5c11_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r5c11_spin" joint="r5c11_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r5c12_steer" joint="r5c12_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r5c12_spin" joint="r5c12_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r5c13_steer" joint="r5c13_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r5c13_spin" joint="r5c13_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r5c14_steer" joint="r5c14_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r5c14_spin" joint="r5c14_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r5c15_steer" joint="r5c15_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r5c15_spin" joint="r5c15_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r6c0_steer" joint="r6c0_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r6c0_spin" joint="r6c0_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r6c1_steer" joint="r6c1_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r6c1_spin" joint="r6c1_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r6c2_steer" joint="r6c2_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r6c2_spin" joint="r6c2_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r6c3_steer" joint="r6c3_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r6c3_spin" joint="r6c3_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r6c4_steer" joint="r6c4_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r6c4_spin" joint="r6c4_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r6c5_steer" joint="r6c5_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r6c5_spin" joint="r6c5_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r6c6_steer" joint="r6c6_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r6c6_spin" joint="r6c6_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r6c7_steer" joint="r6c7_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r6c7_spin" joint="r6c7_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r6c8_steer" joint="r6c8_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r6c8_spin" joint="r6c8_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r6c9_steer" joint="r6c9_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r6c9_spin" joint="r6c9_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r6c10_steer" joint="r6c10_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r6c10_spin" joint="r6c10_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r6c11_steer" joint="r6c11_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r6c11_spin" joint="r6c11_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r6c12_steer" joint="r6c12_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r6c12_spin" joint="r6c12_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r6c13_steer" joint="r6c13_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r6c13_spin" joint="r6c13_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r6c14_steer" joint="r6c14_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r6c14_spin" joint="r6c14_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r6c15_steer" joint="r6c15_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r6c15_spin" joint="r6c15_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r7c0_steer" joint="r7c0_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r7c0_spin" joint="r7c0_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r7c1_steer" joint="r7c1_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r7c1_spin" joint="r7c1_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r7c2_steer" joint="r7c2_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r7c2_spin" joint="r7c2_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r7c3_steer" joint="r7c3_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r7c3_spin" joint="r7c3_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r7c4_steer" joint="r7c4_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r7c4_spin" joint="r7c4_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r7c5_steer" joint="r7c5_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r7c5_spin" joint="r7c5_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r7c6_steer" joint="r7c6_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r7c6_spin" joint="r7c6_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r7c7_steer" joint="r7c7_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r7c7_spin" joint="r7c7_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r7c8_steer" joint="r7c8_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r7c8_spin" joint="r7c8_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r7c9_steer" joint="r7c9_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r7c9_spin" joint="r7c9_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r7c10_steer" joint="r7c10_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r7c10_spin" joint="r7c10_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r7c11_steer" joint="r7c11_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r7c11_spin" joint="r7c11_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r7c12_steer" joint="r7c12_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r7c12_spin" joint="r7c12_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r7c13_steer" joint="r7c13_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r7c13_spin" joint="r7c13_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r7c14_steer" joint="r7c14_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r7c14_spin" joint="r7c14_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r7c15_steer" joint="r7c15_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r7c15_spin" joint="r7c15_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
  </actuator>
</mujoco>

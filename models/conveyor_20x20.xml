<mujoco model="conveyor_20x20_all">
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
    <default class="r8main"/>
    <default class="r9main"/>
    <default class="r10main"/>
    <default class="r11main"/>
    <default class="r12main"/>
    <default class="r13main"/>
    <default class="r14main"/>
    <default class="r15main"/>
    <default class="r16main"/>
    <default class="r17main"/>
    <default class="r18main"/>
    <default class="r19main"/>
  </default>

  <worldbody>
    <geom name="surface" size="1 1 0.002" pos="0 0 -0.002" type="box" contype="0" conaffinity="0" rgba="0.2 0.22 0.25 1"/>
    <light name="sun" pos="0 0 3" type="directional"/>
    <body name="r0c0_steer" pos="-0.95 -0.95 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r0c0_steer" armature="0.001" damping="0.0001"/>
      <body name="r0c0_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r0c0_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c0" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c1_steer" pos="-0.85 -0.95 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r0c1_steer" armature="0.001" damping="0.0001"/>
      <body name="r0c1_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r0c1_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c1" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c2_steer" pos="-0.75 -0.95 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r0c2_steer" armature="0.001" damping="0.0001"/>
      <body name="r0c2_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r0c2_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c2" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c3_steer" pos="-0.65 -0.95 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r0c3_steer" armature="0.001" damping="0.0001"/>
      <body name="r0c3_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r0c3_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c3" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c4_steer" pos="-0.55 -0.95 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r0c4_steer" armature="0.001" damping="0.0001"/>
      <body name="r0c4_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r0c4_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c4" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c5_steer" pos="-0.45 -0.95 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r0c5_steer" armature="0.001" damping="0.0001"/>
      <body name="r0c5_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r0c5_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c5" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c6_steer" pos="-0.35 -0.95 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r0c6_steer" armature="0.001" damping="0.0001"/>
      <body name="r0c6_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r0c6_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c6" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c7_steer" pos="-0.25 -0.95 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r0c7_steer" armature="0.001" damping="0.0001"/>
      <body name="r0c7_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r0c7_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c7" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c8_steer" pos="-0.15 -0.95 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r0c8_steer" armature="0.001" damping="0.0001"/>
      <body name="r0c8_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r0c8_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c8" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c9_steer" pos="-0.05 -0.95 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r0c9_steer" armature="0.001" damping="0.0001"/>
      <body name="r0c9_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r0c9_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c9" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c10_steer" pos="0.05 -0.95 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r0c10_steer" armature="0.001" damping="0.0001"/>
      <body name="r0c10_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r0c10_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c10" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c11_steer" pos="0.15 -0.95 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r0c11_steer" armature="0.001" damping="0.0001"/>
      <body name="r0c11_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r0c11_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c11" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c12_steer" pos="0.25 -0.95 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r0c12_steer" armature="0.001" damping="0.0001"/>
      <body name="r0c12_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r0c12_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c12" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c13_steer" pos="0.35 -0.95 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r0c13_steer" armature="0.001" damping="0.0001"/>
      <body name="r0c13_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r0c13_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c13" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c14_steer" pos="0.45 -0.95 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r0c14_steer" armature="0.001" damping="0.0001"/>
      <body name="r0c14_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r0c14_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c14" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c15_steer" pos="0.55 -0.95 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r0c15_steer" armature="0.001" damping="0.0001"/>
      <body name="r0c15_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r0c15_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c15" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c16_steer" pos="0.65 -0.95 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r0c16_steer" armature="0.001" damping="0.0001"/>
      <body name="r0c16_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r0c16_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c16" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c17_steer" pos="0.75 -0.95 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r0c17_steer" armature="0.001" damping="0.0001"/>
      <body name="r0c17_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r0c17_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c17" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c18_steer" pos="0.85 -0.95 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r0c18_steer" armature="0.001" damping="0.0001"/>
      <body name="r0c18_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r0c18_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c18" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c19_steer" pos="0.95 -0.95 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r0c19_steer" armature="0.001" damping="0.0001"/>
      <body name="r0c19_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r0c19_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c19" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c0_steer" pos="-0.95 -0.85 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r1c0_steer" armature="0.001" damping="0.0001"/>
      <body name="r1c0_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r1c0_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c0" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c1_steer" pos="-0.85 -0.85 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r1c1_steer" armature="0.001" damping="0.0001"/>
      <body name="r1c1_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r1c1_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c1" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c2_steer" pos="-0.75 -0.85 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r1c2_steer" armature="0.001" damping="0.0001"/>
      <body name="r1c2_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r1c2_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c2" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c3_steer" pos="-0.65 -0.85 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r1c3_steer" armature="0.001" damping="0.0001"/>
      <body name="r1c3_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r1c3_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c3" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c4_steer" pos="-0.55 -0.85 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r1c4_steer" armature="0.001" damping="0.0001"/>
      <body name="r1c4_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r1c4_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c4" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c5_steer" pos="-0.45 -0.85 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r1c5_steer" armature="0.001" damping="0.0001"/>
      <body name="r1c5_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r1c5_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c5" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c6_steer" pos="-0.35 -0.85 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r1c6_steer" armature="0.001" damping="0.0001"/>
      <body name="r1c6_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r1c6_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c6" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c7_steer" pos="-0.25 -0.85 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r1c7_steer" armature="0.001" damping="0.0001"/>
      <body name="r1c7_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r1c7_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c7" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c8_steer" pos="-0.15 -0.85 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r1c8_steer" armature="0.001" damping="0.0001"/>
      <body name="r1c8_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r1c8_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c8" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c9_steer" pos="-0.05 -0.85 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r1c9_steer" armature="0.001" damping="0.0001"/>
      <body name="r1c9_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r1c9_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c9" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c10_steer" pos="0.05 -0.85 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r1c10_steer" armature="0.001" damping="0.0001"/>
      <body name="r1c10_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r1c10_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c10" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c11_steer" pos="0.15 -0.85 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r1c11_steer" armature="0.001" damping="0.0001"/>
      <body name="r1c11_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r1c11_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c11" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c12_steer" pos="0.25 -0.85 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r1c12_steer" armature="0.001" damping="0.0001"/>
      <body name="r1c12_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r1c12_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c12" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c13_steer" pos="0.35 -0.85 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r1c13_steer" armature="0.001" damping="0.0001"/>
      <body name="r1c13_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r1c13_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c13" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c14_steer" pos="0.45 -0.85 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r1c14_steer" armature="0.001" damping="0.0001"/>
      <body name="r1c14_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r1c14_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c14" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c15_steer" pos="0.55 -0.85 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r1c15_steer" armature="0.001" damping="0.0001"/>
      <body name="r1c15_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r1c15_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c15" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c16_steer" pos="0.65 -0.85 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r1c16_steer" armature="0.001" damping="0.0001"/>
      <body name="r1c16_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r1c16_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c16" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c17_steer" pos="0.75 -0.85 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r1c17_steer" armature="0.001" damping="0.0001"/>
      <body name="r1c17_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r1c17_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c17" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c18_steer" pos="0.85 -0.85 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r1c18_steer" armature="0.001" damping="0.0001"/>
      <body name="r1c18_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r1c18_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c18" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c19_steer" pos="0.95 -0.85 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r1c19_steer" armature="0.001" damping="0.0001"/>
      <body name="r1c19_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r1c19_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c19" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c0_steer" pos="-0.95 -0.75 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r2c0_steer" armature="0.001" damping="0.0001"/>
      <body name="r2c0_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r2c0_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c0" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c1_steer" pos="-0.85 -0.75 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r2c1_steer" armature="0.001" damping="0.0001"/>
      <body name="r2c1_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r2c1_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c1" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c2_steer" pos="-0.75 -0.75 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r2c2_steer" armature="0.001" damping="0.0001"/>
      <body name="r2c2_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r2c2_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c2" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c3_steer" pos="-0.65 -0.75 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r2c3_steer" armature="0.001" damping="0.0001"/>
      <body name="r2c3_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r2c3_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c3" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c4_steer" pos="-0.55 -0.75 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r2c4_steer" armature="0.001" damping="0.0001"/>
      <body name="r2c4_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r2c4_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c4" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c5_steer" pos="-0.45 -0.75 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r2c5_steer" armature="0.001" damping="0.0001"/>
      <body name="r2c5_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r2c5_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c5" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c6_steer" pos="-0.35 -0.75 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r2c6_steer" armature="0.001" damping="0.0001"/>
      <body name="r2c6_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r2c6_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c6" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c7_steer" pos="-0.25 -0.75 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r2c7_steer" armature="0.001" damping="0.0001"/>
      <body name="r2c7_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r2c7_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c7" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c8_steer" pos="-0.15 -0.75 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r2c8_steer" armature="0.001" damping="0.0001"/>
      <body name="r2c8_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r2c8_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c8" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c9_steer" pos="-0.05 -0.75 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r2c9_steer" armature="0.001" damping="0.0001"/>
      <body name="r2c9_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r2c9_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c9" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c10_steer" pos="0.05 -0.75 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r2c10_steer" armature="0.001" damping="0.0001"/>
      <body name="r2c10_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r2c10_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c10" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c11_steer" pos="0.15 -0.75 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r2c11_steer" armature="0.001" damping="0.0001"/>
      <body name="r2c11_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r2c11_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c11" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c12_steer" pos="0.25 -0.75 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r2c12_steer" armature="0.001" damping="0.0001"/>
      <body name="r2c12_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r2c12_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c12" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c13_steer" pos="0.35 -0.75 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r2c13_steer" armature="0.001" damping="0.0001"/>
      <body name="r2c13_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r2c13_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c13" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c14_steer" pos="0.45 -0.75 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r2c14_steer" armature="0.001" damping="0.0001"/>
      <body name="r2c14_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r2c14_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c14" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c15_steer" pos="0.55 -0.75 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r2c15_steer" armature="0.001" damping="0.0001"/>
      <body name="r2c15_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r2c15_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c15" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c16_steer" pos="0.65 -0.75 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r2c16_steer" armature="0.001" damping="0.0001"/>
      <body name="r2c16_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r2c16_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c16" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c17_steer" pos="0.75 -0.75 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r2c17_steer" armature="0.001" damping="0.0001"/>
      <body name="r2c17_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r2c17_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c17" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c18_steer" pos="0.85 -0.75 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r2c18_steer" armature="0.001" damping="0.0001"/>
      <body name="r2c18_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r2c18_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c18" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c19_steer" pos="0.95 -0.75 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r2c19_steer" armature="0.001" damping="0.0001"/>
      <body name="r2c19_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r2c19_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c19" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c0_steer" pos="-0.95 -0.65 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r3c0_steer" armature="0.001" damping="0.0001"/>
      <body name="r3c0_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r3c0_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c0" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c1_steer" pos="-0.85 -0.65 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r3c1_steer" armature="0.001" damping="0.0001"/>
      <body name="r3c1_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r3c1_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c1" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c2_steer" pos="-0.75 -0.65 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r3c2_steer" armature="0.001" damping="0.0001"/>
      <body name="r3c2_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r3c2_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c2" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c3_steer" pos="-0.65 -0.65 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r3c3_steer" armature="0.001" damping="0.0001"/>
      <body name="r3c3_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r3c3_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c3" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c4_steer" pos="-0.55 -0.65 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r3c4_steer" armature="0.001" damping="0.0001"/>
      <body name="r3c4_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r3c4_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c4" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c5_steer" pos="-0.45 -0.65 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r3c5_steer" armature="0.001" damping="0.0001"/>
      <body name="r3c5_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r3c5_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c5" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c6_steer" pos="-0.35 -0.65 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r3c6_steer" armature="0.001" damping="0.0001"/>
      <body name="r3c6_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r3c6_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c6" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c7_steer" pos="-0.25 -0.65 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r3c7_steer" armature="0.001" damping="0.0001"/>
      <body name="r3c7_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r3c7_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c7" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c8_steer" pos="-0.15 -0.65 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r3c8_steer" armature="0.001" damping="0.0001"/>
      <body name="r3c8_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r3c8_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c8" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c9_steer" pos="-0.05 -0.65 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r3c9_steer" armature="0.001" damping="0.0001"/>
      <body name="r3c9_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r3c9_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c9" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c10_steer" pos="0.05 -0.65 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r3c10_steer" armature="0.001" damping="0.0001"/>
      <body name="r3c10_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r3c10_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c10" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c11_steer" pos="0.15 -0.65 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r3c11_steer" armature="0.001" damping="0.0001"/>
      <body name="r3c11_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r3c11_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c11" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c12_steer" pos="0.25 -0.65 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r3c12_steer" armature="0.001" damping="0.0001"/>
      <body name="r3c12_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r3c12_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c12" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c13_steer" pos="0.35 -0.65 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r3c13_steer" armature="0.001" damping="0.0001"/>
      <body name="r3c13_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r3c13_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c13" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c14_steer" pos="0.45 -0.65 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r3c14_steer" armature="0.001" damping="0.0001"/>
      <body name="r3c14_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r3c14_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c14" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c15_steer" pos="0.55 -0.65 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r3c15_steer" armature="0.001" damping="0.0001"/>
      <body name="r3c15_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r3c15_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c15" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c16_steer" pos="0.65 -0.65 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r3c16_steer" armature="0.001" damping="0.0001"/>
      <body name="r3c16_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r3c16_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c16" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c17_steer" pos="0.75 -0.65 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r3c17_steer" armature="0.001" damping="0.0001"/>
      <body name="r3c17_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r3c17_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c17" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c18_steer" pos="0.85 -0.65 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r3c18_steer" armature="0.001" damping="0.0001"/>
      <body name="r3c18_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r3c18_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c18" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c19_steer" pos="0.95 -0.65 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r3c19_steer" armature="0.001" damping="0.0001"/>
      <body name="r3c19_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r3c19_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c19" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c0_steer" pos="-0.95 -0.55 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r4c0_steer" armature="0.001" damping="0.0001"/>
      <body name="r4c0_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r4c0_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c0" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c1_steer" pos="-0.85 -0.55 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r4c1_steer" armature="0.001" damping="0.0001"/>
      <body name="r4c1_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r4c1_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c1" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c2_steer" pos="-0.75 -0.55 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r4c2_steer" armature="0.001" damping="0.0001"/>
      <body name="r4c2_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r4c2_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c2" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c3_steer" pos="-0.65 -0.55 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r4c3_steer" armature="0.001" damping="0.0001"/>
      <body name="r4c3_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r4c3_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c3" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c4_steer" pos="-0.55 -0.55 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r4c4_steer" armature="0.001" damping="0.0001"/>
      <body name="r4c4_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r4c4_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c4" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c5_steer" pos="-0.45 -0.55 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r4c5_steer" armature="0.001" damping="0.0001"/>
      <body name="r4c5_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r4c5_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c5" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c6_steer" pos="-0.35 -0.55 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r4c6_steer" armature="0.001" damping="0.0001"/>
      <body name="r4c6_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r4c6_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c6" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c7_steer" pos="-0.25 -0.55 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r4c7_steer" armature="0.001" damping="0.0001"/>
      <body name="r4c7_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r4c7_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c7" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c8_steer" pos="-0.15 -0.55 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r4c8_steer" armature="0.001" damping="0.0001"/>
      <body name="r4c8_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r4c8_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c8" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c9_steer" pos="-0.05 -0.55 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r4c9_steer" armature="0.001" damping="0.0001"/>
      <body name="r4c9_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r4c9_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c9" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c10_steer" pos="0.05 -0.55 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r4c10_steer" armature="0.001" damping="0.0001"/>
      <body name="r4c10_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r4c10_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c10" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c11_steer" pos="0.15 -0.55 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r4c11_steer" armature="0.001" damping="0.0001"/>
      <body name="r4c11_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r4c11_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c11" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c12_steer" pos="0.25 -0.55 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r4c12_steer" armature="0.001" damping="0.0001"/>
      <body name="r4c12_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r4c12_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c12" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c13_steer" pos="0.35 -0.55 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r4c13_steer" armature="0.001" damping="0.0001"/>
      <body name="r4c13_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r4c13_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c13" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c14_steer" pos="0.45 -0.55 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r4c14_steer" armature="0.001" damping="0.0001"/>
      <body name="r4c14_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r4c14_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c14" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c15_steer" pos="0.55 -0.55 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r4c15_steer" armature="0.001" damping="0.0001"/>
      <body name="r4c15_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r4c15_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c15" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c16_steer" pos="0.65 -0.55 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r4c16_steer" armature="0.001" damping="0.0001"/>
      <body name="r4c16_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r4c16_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c16" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c17_steer" pos="0.75 -0.55 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r4c17_steer" armature="0.001" damping="0.0001"/>
      <body name="r4c17_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r4c17_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c17" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c18_steer" pos="0.85 -0.55 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r4c18_steer" armature="0.001" damping="0.0001"/>
      <body name="r4c18_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r4c18_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c18" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c19_steer" pos="0.95 -0.55 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r4c19_steer" armature="0.001" damping="0.0001"/>
      <body name="r4c19_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r4c19_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c19" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c0_steer" pos="-0.95 -0.45 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r5c0_steer" armature="0.001" damping="0.0001"/>
      <body name="r5c0_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r5c0_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c0" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c1_steer" pos="-0.85 -0.45 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r5c1_steer" armature="0.001" damping="0.0001"/>
      <body name="r5c1_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r5c1_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c1" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c2_steer" pos="-0.75 -0.45 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r5c2_steer" armature="0.001" damping="0.0001"/>
      <body name="r5c2_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r5c2_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c2" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c3_steer" pos="-0.65 -0.45 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r5c3_steer" armature="0.001" damping="0.0001"/>
      <body name="r5c3_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r5c3_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c3" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c4_steer" pos="-0.55 -0.45 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r5c4_steer" armature="0.001" damping="0.0001"/>
      <body name="r5c4_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r5c4_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c4" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c5_steer" pos="-0.45 -0.45 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r5c5_steer" armature="0.001" damping="0.0001"/>
      <body name="r5c5_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r5c5_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c5" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c6_steer" pos="-0.35 -0.45 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r5c6_steer" armature="0.001" damping="0.0001"/>
      <body name="r5c6_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r5c6_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c6" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c7_steer" pos="-0.25 -0.45 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r5c7_steer" armature="0.001" damping="0.0001"/>
      <body name="r5c7_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r5c7_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c7" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c8_steer" pos="-0.15 -0.45 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r5c8_steer" armature="0.001" damping="0.0001"/>
      <body name="r5c8_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r5c8_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c8" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c9_steer" pos="-0.05 -0.45 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r5c9_steer" armature="0.001" damping="0.0001"/>
      <body name="r5c9_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r5c9_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c9" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c10_steer" pos="0.05 -0.45 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r5c10_steer" armature="0.001" damping="0.0001"/>
      <body name="r5c10_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r5c10_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c10" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c11_steer" pos="0.15 -0.45 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r5c11_steer" armature="0.001" damping="0.0001"/>
      <body name="r5c11_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r5c11_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c11" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c12_steer" pos="0.25 -0.45 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r5c12_steer" armature="0.001" damping="0.0001"/>
      <body name="r5c12_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r5c12_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c12" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c13_steer" pos="0.35 -0.45 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r5c13_steer" armature="0.001" damping="0.0001"/>
      <body name="r5c13_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r5c13_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c13" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c14_steer" pos="0.45 -0.45 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r5c14_steer" armature="0.001" damping="0.0001"/>
      <body name="r5c14_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r5c14_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c14" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c15_steer" pos="0.55 -0.45 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r5c15_steer" armature="0.001" damping="0.0001"/>
      <body name="r5c15_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r5c15_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c15" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c16_steer" pos="0.65 -0.45 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r5c16_steer" armature="0.001" damping="0.0001"/>
      <body name="r5c16_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r5c16_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c16" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c17_steer" pos="0.75 -0.45 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r5c17_steer" armature="0.001" damping="0.0001"/>
      <body name="r5c17_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r5c17_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c17" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c18_steer" pos="0.85 -0.45 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r5c18_steer" armature="0.001" damping="0.0001"/>
      <body name="r5c18_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r5c18_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c18" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c19_steer" pos="0.95 -0.45 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r5c19_steer" armature="0.001" damping="0.0001"/>
      <body name="r5c19_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r5c19_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c19" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c0_steer" pos="-0.95 -0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r6c0_steer" armature="0.001" damping="0.0001"/>
      <body name="r6c0_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r6c0_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c0" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c1_steer" pos="-0.85 -0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r6c1_steer" armature="0.001" damping="0.0001"/>
      <body name="r6c1_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r6c1_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c1" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c2_steer" pos="-0.75 -0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r6c2_steer" armature="0.001" damping="0.0001"/>
      <body name="r6c2_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r6c2_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c2" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c3_steer" pos="-0.65 -0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r6c3_steer" armature="0.001" damping="0.0001"/>
      <body name="r6c3_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r6c3_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c3" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c4_steer" pos="-0.55 -0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r6c4_steer" armature="0.001" damping="0.0001"/>
      <body name="r6c4_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r6c4_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c4" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c5_steer" pos="-0.45 -0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r6c5_steer" armature="0.001" damping="0.0001"/>
      <body name="r6c5_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r6c5_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c5" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c6_steer" pos="-0.35 -0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r6c6_steer" armature="0.001" damping="0.0001"/>
      <body name="r6c6_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r6c6_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c6" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c7_steer" pos="-0.25 -0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r6c7_steer" armature="0.001" damping="0.0001"/>
      <body name="r6c7_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r6c7_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c7" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c8_steer" pos="-0.15 -0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r6c8_steer" armature="0.001" damping="0.0001"/>
      <body name="r6c8_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r6c8_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c8" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c9_steer" pos="-0.05 -0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r6c9_steer" armature="0.001" damping="0.0001"/>
      <body name="r6c9_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r6c9_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c9" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c10_steer" pos="0.05 -0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r6c10_steer" armature="0.001" damping="0.0001"/>
      <body name="r6c10_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r6c10_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c10" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c11_steer" pos="0.15 -0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r6c11_steer" armature="0.001" damping="0.0001"/>
      <body name="r6c11_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r6c11_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c11" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c12_steer" pos="0.25 -0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r6c12_steer" armature="0.001" damping="0.0001"/>
      <body name="r6c12_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r6c12_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c12" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c13_steer" pos="0.35 -0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r6c13_steer" armature="0.001" damping="0.0001"/>
      <body name="r6c13_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r6c13_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c13" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c14_steer" pos="0.45 -0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r6c14_steer" armature="0.001" damping="0.0001"/>
      <body name="r6c14_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r6c14_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c14" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c15_steer" pos="0.55 -0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r6c15_steer" armature="0.001" damping="0.0001"/>
      <body name="r6c15_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r6c15_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c15" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c16_steer" pos="0.65 -0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r6c16_steer" armature="0.001" damping="0.0001"/>
      <body name="r6c16_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r6c16_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c16" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c17_steer" pos="0.75 -0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r6c17_steer" armature="0.001" damping="0.0001"/>
      <body name="r6c17_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r6c17_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c17" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c18_steer" pos="0.85 -0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r6c18_steer" armature="0.001" damping="0.0001"/>
      <body name="r6c18_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r6c18_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c18" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c19_steer" pos="0.95 -0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r6c19_steer" armature="0.001" damping="0.0001"/>
      <body name="r6c19_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r6c19_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c19" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c0_steer" pos="-0.95 -0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r7c0_steer" armature="0.001" damping="0.0001"/>
      <body name="r7c0_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r7c0_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c0" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c1_steer" pos="-0.85 -0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r7c1_steer" armature="0.001" damping="0.0001"/>
      <body name="r7c1_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r7c1_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c1" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c2_steer" pos="-0.75 -0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r7c2_steer" armature="0.001" damping="0.0001"/>
      <body name="r7c2_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r7c2_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c2" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c3_steer" pos="-0.65 -0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r7c3_steer" armature="0.001" damping="0.0001"/>
      <body name="r7c3_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r7c3_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c3" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c4_steer" pos="-0.55 -0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r7c4_steer" armature="0.001" damping="0.0001"/>
      <body name="r7c4_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r7c4_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c4" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c5_steer" pos="-0.45 -0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r7c5_steer" armature="0.001" damping="0.0001"/>
      <body name="r7c5_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r7c5_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c5" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c6_steer" pos="-0.35 -0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r7c6_steer" armature="0.001" damping="0.0001"/>
      <body name="r7c6_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r7c6_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c6" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c7_steer" pos="-0.25 -0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r7c7_steer" armature="0.001" damping="0.0001"/>
      <body name="r7c7_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r7c7_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c7" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c8_steer" pos="-0.15 -0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r7c8_steer" armature="0.001" damping="0.0001"/>
      <body name="r7c8_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r7c8_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c8" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c9_steer" pos="-0.05 -0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r7c9_steer" armature="0.001" damping="0.0001"/>
      <body name="r7c9_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r7c9_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c9" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c10_steer" pos="0.05 -0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r7c10_steer" armature="0.001" damping="0.0001"/>
      <body name="r7c10_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r7c10_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c10" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c11_steer" pos="0.15 -0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r7c11_steer" armature="0.001" damping="0.0001"/>
      <body name="r7c11_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r7c11_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c11" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c12_steer" pos="0.25 -0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r7c12_steer" armature="0.001" damping="0.0001"/>
      <body name="r7c12_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r7c12_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c12" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c13_steer" pos="0.35 -0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r7c13_steer" armature="0.001" damping="0.0001"/>
      <body name="r7c13_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r7c13_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c13" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c14_steer" pos="0.45 -0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r7c14_steer" armature="0.001" damping="0.0001"/>
      <body name="r7c14_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r7c14_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c14" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c15_steer" pos="0.55 -0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r7c15_steer" armature="0.001" damping="0.0001"/>
      <body name="r7c15_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r7c15_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c15" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c16_steer" pos="0.65 -0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r7c16_steer" armature="0.001" damping="0.0001"/>
      <body name="r7c16_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r7c16_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c16" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c17_steer" pos="0.75 -0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r7c17_steer" armature="0.001" damping="0.0001"/>
      <body name="r7c17_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r7c17_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c17" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c18_steer" pos="0.85 -0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r7c18_steer" armature="0.001" damping="0.0001"/>
      <body name="r7c18_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r7c18_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c18" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c19_steer" pos="0.95 -0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r7c19_steer" armature="0.001" damping="0.0001"/>
      <body name="r7c19_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r7c19_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c19" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r8c0_steer" pos="-0.95 -0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r8c0_steer" armature="0.001" damping="0.0001"/>
      <body name="r8c0_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r8c0_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r8c0" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r8c1_steer" pos="-0.85 -0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r8c1_steer" armature="0.001" damping="0.0001"/>
      <body name="r8c1_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r8c1_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r8c1" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r8c2_steer" pos="-0.75 -0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r8c2_steer" armature="0.001" damping="0.0001"/>
      <body name="r8c2_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r8c2_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r8c2" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r8c3_steer" pos="-0.65 -0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r8c3_steer" armature="0.001" damping="0.0001"/>
      <body name="r8c3_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r8c3_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r8c3" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r8c4_steer" pos="-0.55 -0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r8c4_steer" armature="0.001" damping="0.0001"/>
      <body name="r8c4_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r8c4_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r8c4" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r8c5_steer" pos="-0.45 -0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r8c5_steer" armature="0.001" damping="0.0001"/>
      <body name="r8c5_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r8c5_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r8c5" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r8c6_steer" pos="-0.35 -0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r8c6_steer" armature="0.001" damping="0.0001"/>
      <body name="r8c6_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r8c6_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r8c6" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r8c7_steer" pos="-0.25 -0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r8c7_steer" armature="0.001" damping="0.0001"/>
      <body name="r8c7_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r8c7_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r8c7" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r8c8_steer" pos="-0.15 -0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r8c8_steer" armature="0.001" damping="0.0001"/>
      <body name="r8c8_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r8c8_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r8c8" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r8c9_steer" pos="-0.05 -0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r8c9_steer" armature="0.001" damping="0.0001"/>
      <body name="r8c9_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r8c9_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r8c9" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r8c10_steer" pos="0.05 -0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r8c10_steer" armature="0.001" damping="0.0001"/>
      <body name="r8c10_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r8c10_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r8c10" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r8c11_steer" pos="0.15 -0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r8c11_steer" armature="0.001" damping="0.0001"/>
      <body name="r8c11_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r8c11_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r8c11" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r8c12_steer" pos="0.25 -0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r8c12_steer" armature="0.001" damping="0.0001"/>
      <body name="r8c12_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r8c12_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r8c12" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r8c13_steer" pos="0.35 -0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r8c13_steer" armature="0.001" damping="0.0001"/>
      <body name="r8c13_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r8c13_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r8c13" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r8c14_steer" pos="0.45 -0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r8c14_steer" armature="0.001" damping="0.0001"/>
      <body name="r8c14_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r8c14_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r8c14" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r8c15_steer" pos="0.55 -0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r8c15_steer" armature="0.001" damping="0.0001"/>
      <body name="r8c15_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r8c15_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r8c15" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r8c16_steer" pos="0.65 -0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r8c16_steer" armature="0.001" damping="0.0001"/>
      <body name="r8c16_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r8c16_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r8c16" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r8c17_steer" pos="0.75 -0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r8c17_steer" armature="0.001" damping="0.0001"/>
      <body name="r8c17_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r8c17_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r8c17" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r8c18_steer" pos="0.85 -0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r8c18_steer" armature="0.001" damping="0.0001"/>
      <body name="r8c18_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r8c18_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r8c18" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r8c19_steer" pos="0.95 -0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r8c19_steer" armature="0.001" damping="0.0001"/>
      <body name="r8c19_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r8c19_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r8c19" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r9c0_steer" pos="-0.95 -0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r9c0_steer" armature="0.001" damping="0.0001"/>
      <body name="r9c0_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r9c0_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r9c0" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r9c1_steer" pos="-0.85 -0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r9c1_steer" armature="0.001" damping="0.0001"/>
      <body name="r9c1_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r9c1_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r9c1" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r9c2_steer" pos="-0.75 -0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r9c2_steer" armature="0.001" damping="0.0001"/>
      <body name="r9c2_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r9c2_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r9c2" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r9c3_steer" pos="-0.65 -0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r9c3_steer" armature="0.001" damping="0.0001"/>
      <body name="r9c3_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r9c3_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r9c3" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r9c4_steer" pos="-0.55 -0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r9c4_steer" armature="0.001" damping="0.0001"/>
      <body name="r9c4_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r9c4_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r9c4" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r9c5_steer" pos="-0.45 -0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r9c5_steer" armature="0.001" damping="0.0001"/>
      <body name="r9c5_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r9c5_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r9c5" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r9c6_steer" pos="-0.35 -0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r9c6_steer" armature="0.001" damping="0.0001"/>
      <body name="r9c6_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r9c6_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r9c6" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r9c7_steer" pos="-0.25 -0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r9c7_steer" armature="0.001" damping="0.0001"/>
      <body name="r9c7_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r9c7_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r9c7" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r9c8_steer" pos="-0.15 -0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r9c8_steer" armature="0.001" damping="0.0001"/>
      <body name="r9c8_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r9c8_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r9c8" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r9c9_steer" pos="-0.05 -0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r9c9_steer" armature="0.001" damping="0.0001"/>
      <body name="r9c9_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r9c9_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r9c9" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r9c10_steer" pos="0.05 -0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r9c10_steer" armature="0.001" damping="0.0001"/>
      <body name="r9c10_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r9c10_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r9c10" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r9c11_steer" pos="0.15 -0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r9c11_steer" armature="0.001" damping="0.0001"/>
      <body name="r9c11_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r9c11_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r9c11" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r9c12_steer" pos="0.25 -0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r9c12_steer" armature="0.001" damping="0.0001"/>
      <body name="r9c12_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r9c12_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r9c12" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r9c13_steer" pos="0.35 -0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r9c13_steer" armature="0.001" damping="0.0001"/>
      <body name="r9c13_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r9c13_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r9c13" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r9c14_steer" pos="0.45 -0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r9c14_steer" armature="0.001" damping="0.0001"/>
      <body name="r9c14_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r9c14_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r9c14" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r9c15_steer" pos="0.55 -0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r9c15_steer" armature="0.001" damping="0.0001"/>
      <body name="r9c15_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r9c15_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r9c15" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r9c16_steer" pos="0.65 -0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r9c16_steer" armature="0.001" damping="0.0001"/>
      <body name="r9c16_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r9c16_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r9c16" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r9c17_steer" pos="0.75 -0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r9c17_steer" armature="0.001" damping="0.0001"/>
      <body name="r9c17_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r9c17_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r9c17" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r9c18_steer" pos="0.85 -0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r9c18_steer" armature="0.001" damping="0.0001"/>
      <body name="r9c18_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r9c18_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r9c18" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r9c19_steer" pos="0.95 -0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r9c19_steer" armature="0.001" damping="0.0001"/>
      <body name="r9c19_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r9c19_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r9c19" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r10c0_steer" pos="-0.95 0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r10c0_steer" armature="0.001" damping="0.0001"/>
      <body name="r10c0_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r10c0_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r10c0" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r10c1_steer" pos="-0.85 0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r10c1_steer" armature="0.001" damping="0.0001"/>
      <body name="r10c1_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r10c1_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r10c1" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r10c2_steer" pos="-0.75 0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r10c2_steer" armature="0.001" damping="0.0001"/>
      <body name="r10c2_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r10c2_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r10c2" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r10c3_steer" pos="-0.65 0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r10c3_steer" armature="0.001" damping="0.0001"/>
      <body name="r10c3_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r10c3_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r10c3" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r10c4_steer" pos="-0.55 0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r10c4_steer" armature="0.001" damping="0.0001"/>
      <body name="r10c4_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r10c4_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r10c4" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r10c5_steer" pos="-0.45 0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r10c5_steer" armature="0.001" damping="0.0001"/>
      <body name="r10c5_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r10c5_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r10c5" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r10c6_steer" pos="-0.35 0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r10c6_steer" armature="0.001" damping="0.0001"/>
      <body name="r10c6_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r10c6_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r10c6" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r10c7_steer" pos="-0.25 0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r10c7_steer" armature="0.001" damping="0.0001"/>
      <body name="r10c7_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r10c7_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r10c7" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r10c8_steer" pos="-0.15 0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r10c8_steer" armature="0.001" damping="0.0001"/>
      <body name="r10c8_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r10c8_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r10c8" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r10c9_steer" pos="-0.05 0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r10c9_steer" armature="0.001" damping="0.0001"/>
      <body name="r10c9_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r10c9_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r10c9" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r10c10_steer" pos="0.05 0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r10c10_steer" armature="0.001" damping="0.0001"/>
      <body name="r10c10_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r10c10_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r10c10" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r10c11_steer" pos="0.15 0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r10c11_steer" armature="0.001" damping="0.0001"/>
      <body name="r10c11_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r10c11_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r10c11" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r10c12_steer" pos="0.25 0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r10c12_steer" armature="0.001" damping="0.0001"/>
      <body name="r10c12_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r10c12_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r10c12" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r10c13_steer" pos="0.35 0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r10c13_steer" armature="0.001" damping="0.0001"/>
      <body name="r10c13_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r10c13_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r10c13" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r10c14_steer" pos="0.45 0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r10c14_steer" armature="0.001" damping="0.0001"/>
      <body name="r10c14_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r10c14_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r10c14" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r10c15_steer" pos="0.55 0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r10c15_steer" armature="0.001" damping="0.0001"/>
      <body name="r10c15_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r10c15_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r10c15" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r10c16_steer" pos="0.65 0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r10c16_steer" armature="0.001" damping="0.0001"/>
      <body name="r10c16_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r10c16_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r10c16" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r10c17_steer" pos="0.75 0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r10c17_steer" armature="0.001" damping="0.0001"/>
      <body name="r10c17_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r10c17_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r10c17" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r10c18_steer" pos="0.85 0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r10c18_steer" armature="0.001" damping="0.0001"/>
      <body name="r10c18_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r10c18_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r10c18" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r10c19_steer" pos="0.95 0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r10c19_steer" armature="0.001" damping="0.0001"/>
      <body name="r10c19_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r10c19_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r10c19" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r11c0_steer" pos="-0.95 0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r11c0_steer" armature="0.001" damping="0.0001"/>
      <body name="r11c0_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r11c0_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r11c0" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r11c1_steer" pos="-0.85 0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r11c1_steer" armature="0.001" damping="0.0001"/>
      <body name="r11c1_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r11c1_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r11c1" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r11c2_steer" pos="-0.75 0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r11c2_steer" armature="0.001" damping="0.0001"/>
      <body name="r11c2_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r11c2_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r11c2" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r11c3_steer" pos="-0.65 0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r11c3_steer" armature="0.001" damping="0.0001"/>
      <body name="r11c3_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r11c3_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r11c3" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r11c4_steer" pos="-0.55 0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r11c4_steer" armature="0.001" damping="0.0001"/>
      <body name="r11c4_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r11c4_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r11c4" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r11c5_steer" pos="-0.45 0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r11c5_steer" armature="0.001" damping="0.0001"/>
      <body name="r11c5_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r11c5_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r11c5" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r11c6_steer" pos="-0.35 0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r11c6_steer" armature="0.001" damping="0.0001"/>
      <body name="r11c6_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r11c6_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r11c6" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r11c7_steer" pos="-0.25 0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r11c7_steer" armature="0.001" damping="0.0001"/>
      <body name="r11c7_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r11c7_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r11c7" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r11c8_steer" pos="-0.15 0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r11c8_steer" armature="0.001" damping="0.0001"/>
      <body name="r11c8_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r11c8_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r11c8" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r11c9_steer" pos="-0.05 0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r11c9_steer" armature="0.001" damping="0.0001"/>
      <body name="r11c9_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r11c9_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r11c9" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r11c10_steer" pos="0.05 0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r11c10_steer" armature="0.001" damping="0.0001"/>
      <body name="r11c10_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r11c10_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r11c10" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r11c11_steer" pos="0.15 0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r11c11_steer" armature="0.001" damping="0.0001"/>
      <body name="r11c11_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r11c11_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r11c11" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r11c12_steer" pos="0.25 0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r11c12_steer" armature="0.001" damping="0.0001"/>
      <body name="r11c12_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r11c12_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r11c12" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r11c13_steer" pos="0.35 0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r11c13_steer" armature="0.001" damping="0.0001"/>
      <body name="r11c13_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r11c13_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r11c13" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r11c14_steer" pos="0.45 0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r11c14_steer" armature="0.001" damping="0.0001"/>
      <body name="r11c14_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r11c14_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r11c14" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r11c15_steer" pos="0.55 0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r11c15_steer" armature="0.001" damping="0.0001"/>
      <body name="r11c15_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r11c15_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r11c15" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r11c16_steer" pos="0.65 0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r11c16_steer" armature="0.001" damping="0.0001"/>
      <body name="r11c16_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r11c16_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r11c16" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r11c17_steer" pos="0.75 0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r11c17_steer" armature="0.001" damping="0.0001"/>
      <body name="r11c17_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r11c17_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r11c17" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r11c18_steer" pos="0.85 0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r11c18_steer" armature="0.001" damping="0.0001"/>
      <body name="r11c18_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r11c18_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r11c18" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r11c19_steer" pos="0.95 0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r11c19_steer" armature="0.001" damping="0.0001"/>
      <body name="r11c19_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r11c19_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r11c19" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r12c0_steer" pos="-0.95 0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r12c0_steer" armature="0.001" damping="0.0001"/>
      <body name="r12c0_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r12c0_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r12c0" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r12c1_steer" pos="-0.85 0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r12c1_steer" armature="0.001" damping="0.0001"/>
      <body name="r12c1_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r12c1_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r12c1" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r12c2_steer" pos="-0.75 0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r12c2_steer" armature="0.001" damping="0.0001"/>
      <body name="r12c2_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r12c2_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r12c2" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r12c3_steer" pos="-0.65 0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r12c3_steer" armature="0.001" damping="0.0001"/>
      <body name="r12c3_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r12c3_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r12c3" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r12c4_steer" pos="-0.55 0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r12c4_steer" armature="0.001" damping="0.0001"/>
      <body name="r12c4_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r12c4_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r12c4" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r12c5_steer" pos="-0.45 0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r12c5_steer" armature="0.001" damping="0.0001"/>
      <body name="r12c5_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r12c5_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r12c5" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r12c6_steer" pos="-0.35 0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r12c6_steer" armature="0.001" damping="0.0001"/>
      <body name="r12c6_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r12c6_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r12c6" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r12c7_steer" pos="-0.25 0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r12c7_steer" armature="0.001" damping="0.0001"/>
      <body name="r12c7_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r12c7_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r12c7" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r12c8_steer" pos="-0.15 0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r12c8_steer" armature="0.001" damping="0.0001"/>
      <body name="r12c8_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r12c8_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r12c8" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r12c9_steer" pos="-0.05 0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r12c9_steer" armature="0.001" damping="0.0001"/>
      <body name="r12c9_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r12c9_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r12c9" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r12c10_steer" pos="0.05 0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r12c10_steer" armature="0.001" damping="0.0001"/>
      <body name="r12c10_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r12c10_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r12c10" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r12c11_steer" pos="0.15 0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r12c11_steer" armature="0.001" damping="0.0001"/>
      <body name="r12c11_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r12c11_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r12c11" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r12c12_steer" pos="0.25 0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r12c12_steer" armature="0.001" damping="0.0001"/>
      <body name="r12c12_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r12c12_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r12c12" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r12c13_steer" pos="0.35 0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r12c13_steer" armature="0.001" damping="0.0001"/>
      <body name="r12c13_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r12c13_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r12c13" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r12c14_steer" pos="0.45 0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r12c14_steer" armature="0.001" damping="0.0001"/>
      <body name="r12c14_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r12c14_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r12c14" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r12c15_steer" pos="0.55 0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r12c15_steer" armature="0.001" damping="0.0001"/>
      <body name="r12c15_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r12c15_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r12c15" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r12c16_steer" pos="0.65 0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r12c16_steer" armature="0.001" damping="0.0001"/>
      <body name="r12c16_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r12c16_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r12c16" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r12c17_steer" pos="0.75 0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r12c17_steer" armature="0.001" damping="0.0001"/>
      <body name="r12c17_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r12c17_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r12c17" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r12c18_steer" pos="0.85 0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r12c18_steer" armature="0.001" damping="0.0001"/>
      <body name="r12c18_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r12c18_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r12c18" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r12c19_steer" pos="0.95 0.25 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r12c19_steer" armature="0.001" damping="0.0001"/>
      <body name="r12c19_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r12c19_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r12c19" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r13c0_steer" pos="-0.95 0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r13c0_steer" armature="0.001" damping="0.0001"/>
      <body name="r13c0_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r13c0_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r13c0" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r13c1_steer" pos="-0.85 0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r13c1_steer" armature="0.001" damping="0.0001"/>
      <body name="r13c1_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r13c1_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r13c1" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r13c2_steer" pos="-0.75 0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r13c2_steer" armature="0.001" damping="0.0001"/>
      <body name="r13c2_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r13c2_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r13c2" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r13c3_steer" pos="-0.65 0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r13c3_steer" armature="0.001" damping="0.0001"/>
      <body name="r13c3_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r13c3_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r13c3" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r13c4_steer" pos="-0.55 0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r13c4_steer" armature="0.001" damping="0.0001"/>
      <body name="r13c4_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r13c4_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r13c4" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r13c5_steer" pos="-0.45 0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r13c5_steer" armature="0.001" damping="0.0001"/>
      <body name="r13c5_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r13c5_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r13c5" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r13c6_steer" pos="-0.35 0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r13c6_steer" armature="0.001" damping="0.0001"/>
      <body name="r13c6_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r13c6_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r13c6" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r13c7_steer" pos="-0.25 0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r13c7_steer" armature="0.001" damping="0.0001"/>
      <body name="r13c7_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r13c7_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r13c7" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r13c8_steer" pos="-0.15 0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r13c8_steer" armature="0.001" damping="0.0001"/>
      <body name="r13c8_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r13c8_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r13c8" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r13c9_steer" pos="-0.05 0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r13c9_steer" armature="0.001" damping="0.0001"/>
      <body name="r13c9_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r13c9_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r13c9" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r13c10_steer" pos="0.05 0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r13c10_steer" armature="0.001" damping="0.0001"/>
      <body name="r13c10_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r13c10_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r13c10" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r13c11_steer" pos="0.15 0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r13c11_steer" armature="0.001" damping="0.0001"/>
      <body name="r13c11_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r13c11_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r13c11" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r13c12_steer" pos="0.25 0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r13c12_steer" armature="0.001" damping="0.0001"/>
      <body name="r13c12_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r13c12_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r13c12" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r13c13_steer" pos="0.35 0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r13c13_steer" armature="0.001" damping="0.0001"/>
      <body name="r13c13_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r13c13_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r13c13" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r13c14_steer" pos="0.45 0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r13c14_steer" armature="0.001" damping="0.0001"/>
      <body name="r13c14_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r13c14_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r13c14" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r13c15_steer" pos="0.55 0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r13c15_steer" armature="0.001" damping="0.0001"/>
      <body name="r13c15_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r13c15_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r13c15" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r13c16_steer" pos="0.65 0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r13c16_steer" armature="0.001" damping="0.0001"/>
      <body name="r13c16_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r13c16_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r13c16" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r13c17_steer" pos="0.75 0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r13c17_steer" armature="0.001" damping="0.0001"/>
      <body name="r13c17_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r13c17_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r13c17" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r13c18_steer" pos="0.85 0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r13c18_steer" armature="0.001" damping="0.0001"/>
      <body name="r13c18_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r13c18_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r13c18" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r13c19_steer" pos="0.95 0.35 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r13c19_steer" armature="0.001" damping="0.0001"/>
      <body name="r13c19_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r13c19_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r13c19" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r14c0_steer" pos="-0.95 0.45 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r14c0_steer" armature="0.001" damping="0.0001"/>
      <body name="r14c0_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r14c0_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r14c0" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r14c1_steer" pos="-0.85 0.45 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r14c1_steer" armature="0.001" damping="0.0001"/>
      <body name="r14c1_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r14c1_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r14c1" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r14c2_steer" pos="-0.75 0.45 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r14c2_steer" armature="0.001" damping="0.0001"/>
      <body name="r14c2_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r14c2_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r14c2" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r14c3_steer" pos="-0.65 0.45 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r14c3_steer" armature="0.001" damping="0.0001"/>
      <body name="r14c3_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r14c3_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r14c3" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r14c4_steer" pos="-0.55 0.45 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r14c4_steer" armature="0.001" damping="0.0001"/>
      <body name="r14c4_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r14c4_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r14c4" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r14c5_steer" pos="-0.45 0.45 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r14c5_steer" armature="0.001" damping="0.0001"/>
      <body name="r14c5_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r14c5_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r14c5" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r14c6_steer" pos="-0.35 0.45 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r14c6_steer" armature="0.001" damping="0.0001"/>
      <body name="r14c6_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r14c6_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r14c6" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r14c7_steer" pos="-0.25 0.45 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r14c7_steer" armature="0.001" damping="0.0001"/>
      <body name="r14c7_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r14c7_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r14c7" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r14c8_steer" pos="-0.15 0.45 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r14c8_steer" armature="0.001" damping="0.0001"/>
      <body name="r14c8_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r14c8_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r14c8" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r14c9_steer" pos="-0.05 0.45 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r14c9_steer" armature="0.001" damping="0.0001"/>
      <body name="r14c9_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r14c9_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r14c9" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r14c10_steer" pos="0.05 0.45 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r14c10_steer" armature="0.001" damping="0.0001"/>
      <body name="r14c10_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r14c10_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r14c10" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r14c11_steer" pos="0.15 0.45 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r14c11_steer" armature="0.001" damping="0.0001"/>
      <body name="r14c11_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r14c11_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r14c11" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r14c12_steer" pos="0.25 0.45 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r14c12_steer" armature="0.001" damping="0.0001"/>
      <body name="r14c12_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r14c12_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r14c12" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r14c13_steer" pos="0.35 0.45 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r14c13_steer" armature="0.001" damping="0.0001"/>
      <body name="r14c13_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r14c13_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r14c13" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r14c14_steer" pos="0.45 0.45 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r14c14_steer" armature="0.001" damping="0.0001"/>
      <body name="r14c14_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r14c14_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r14c14" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r14c15_steer" pos="0.55 0.45 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r14c15_steer" armature="0.001" damping="0.0001"/>
      <body name="r14c15_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r14c15_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r14c15" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r14c16_steer" pos="0.65 0.45 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r14c16_steer" armature="0.001" damping="0.0001"/>
      <body name="r14c16_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r14c16_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r14c16" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r14c17_steer" pos="0.75 0.45 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r14c17_steer" armature="0.001" damping="0.0001"/>
      <body name="r14c17_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r14c17_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r14c17" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r14c18_steer" pos="0.85 0.45 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r14c18_steer" armature="0.001" damping="0.0001"/>
      <body name="r14c18_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r14c18_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r14c18" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r14c19_steer" pos="0.95 0.45 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r14c19_steer" armature="0.001" damping="0.0001"/>
      <body name="r14c19_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r14c19_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r14c19" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r15c0_steer" pos="-0.95 0.55 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r15c0_steer" armature="0.001" damping="0.0001"/>
      <body name="r15c0_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r15c0_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r15c0" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r15c1_steer" pos="-0.85 0.55 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r15c1_steer" armature="0.001" damping="0.0001"/>
      <body name="r15c1_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r15c1_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r15c1" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r15c2_steer" pos="-0.75 0.55 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r15c2_steer" armature="0.001" damping="0.0001"/>
      <body name="r15c2_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r15c2_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r15c2" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r15c3_steer" pos="-0.65 0.55 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r15c3_steer" armature="0.001" damping="0.0001"/>
      <body name="r15c3_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r15c3_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r15c3" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r15c4_steer" pos="-0.55 0.55 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r15c4_steer" armature="0.001" damping="0.0001"/>
      <body name="r15c4_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r15c4_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r15c4" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r15c5_steer" pos="-0.45 0.55 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r15c5_steer" armature="0.001" damping="0.0001"/>
      <body name="r15c5_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r15c5_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r15c5" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r15c6_steer" pos="-0.35 0.55 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r15c6_steer" armature="0.001" damping="0.0001"/>
      <body name="r15c6_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r15c6_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r15c6" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r15c7_steer" pos="-0.25 0.55 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r15c7_steer" armature="0.001" damping="0.0001"/>
      <body name="r15c7_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r15c7_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r15c7" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r15c8_steer" pos="-0.15 0.55 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r15c8_steer" armature="0.001" damping="0.0001"/>
      <body name="r15c8_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r15c8_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r15c8" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r15c9_steer" pos="-0.05 0.55 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r15c9_steer" armature="0.001" damping="0.0001"/>
      <body name="r15c9_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r15c9_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r15c9" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r15c10_steer" pos="0.05 0.55 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r15c10_steer" armature="0.001" damping="0.0001"/>
      <body name="r15c10_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r15c10_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r15c10" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r15c11_steer" pos="0.15 0.55 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r15c11_steer" armature="0.001" damping="0.0001"/>
      <body name="r15c11_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r15c11_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r15c11" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r15c12_steer" pos="0.25 0.55 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r15c12_steer" armature="0.001" damping="0.0001"/>
      <body name="r15c12_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r15c12_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r15c12" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r15c13_steer" pos="0.35 0.55 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r15c13_steer" armature="0.001" damping="0.0001"/>
      <body name="r15c13_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r15c13_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r15c13" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r15c14_steer" pos="0.45 0.55 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r15c14_steer" armature="0.001" damping="0.0001"/>
      <body name="r15c14_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r15c14_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r15c14" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r15c15_steer" pos="0.55 0.55 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r15c15_steer" armature="0.001" damping="0.0001"/>
      <body name="r15c15_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r15c15_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r15c15" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r15c16_steer" pos="0.65 0.55 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r15c16_steer" armature="0.001" damping="0.0001"/>
      <body name="r15c16_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r15c16_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r15c16" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r15c17_steer" pos="0.75 0.55 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r15c17_steer" armature="0.001" damping="0.0001"/>
      <body name="r15c17_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r15c17_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r15c17" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r15c18_steer" pos="0.85 0.55 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r15c18_steer" armature="0.001" damping="0.0001"/>
      <body name="r15c18_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r15c18_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r15c18" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r15c19_steer" pos="0.95 0.55 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r15c19_steer" armature="0.001" damping="0.0001"/>
      <body name="r15c19_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r15c19_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r15c19" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r16c0_steer" pos="-0.95 0.65 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r16c0_steer" armature="0.001" damping="0.0001"/>
      <body name="r16c0_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r16c0_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r16c0" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r16c1_steer" pos="-0.85 0.65 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r16c1_steer" armature="0.001" damping="0.0001"/>
      <body name="r16c1_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r16c1_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r16c1" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r16c2_steer" pos="-0.75 0.65 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r16c2_steer" armature="0.001" damping="0.0001"/>
      <body name="r16c2_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r16c2_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r16c2" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r16c3_steer" pos="-0.65 0.65 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r16c3_steer" armature="0.001" damping="0.0001"/>
      <body name="r16c3_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r16c3_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r16c3" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r16c4_steer" pos="-0.55 0.65 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r16c4_steer" armature="0.001" damping="0.0001"/>
      <body name="r16c4_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r16c4_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r16c4" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r16c5_steer" pos="-0.45 0.65 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r16c5_steer" armature="0.001" damping="0.0001"/>
      <body name="r16c5_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r16c5_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r16c5" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r16c6_steer" pos="-0.35 0.65 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r16c6_steer" armature="0.001" damping="0.0001"/>
      <body name="r16c6_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r16c6_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r16c6" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r16c7_steer" pos="-0.25 0.65 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r16c7_steer" armature="0.001" damping="0.0001"/>
      <body name="r16c7_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r16c7_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r16c7" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r16c8_steer" pos="-0.15 0.65 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r16c8_steer" armature="0.001" damping="0.0001"/>
      <body name="r16c8_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r16c8_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r16c8" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r16c9_steer" pos="-0.05 0.65 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r16c9_steer" armature="0.001" damping="0.0001"/>
      <body name="r16c9_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r16c9_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r16c9" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r16c10_steer" pos="0.05 0.65 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r16c10_steer" armature="0.001" damping="0.0001"/>
      <body name="r16c10_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r16c10_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r16c10" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r16c11_steer" pos="0.15 0.65 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r16c11_steer" armature="0.001" damping="0.0001"/>
      <body name="r16c11_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r16c11_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r16c11" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r16c12_steer" pos="0.25 0.65 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r16c12_steer" armature="0.001" damping="0.0001"/>
      <body name="r16c12_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r16c12_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r16c12" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r16c13_steer" pos="0.35 0.65 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r16c13_steer" armature="0.001" damping="0.0001"/>
      <body name="r16c13_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r16c13_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r16c13" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r16c14_steer" pos="0.45 0.65 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r16c14_steer" armature="0.001" damping="0.0001"/>
      <body name="r16c14_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r16c14_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r16c14" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r16c15_steer" pos="0.55 0.65 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r16c15_steer" armature="0.001" damping="0.0001"/>
      <body name="r16c15_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r16c15_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r16c15" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r16c16_steer" pos="0.65 0.65 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r16c16_steer" armature="0.001" damping="0.0001"/>
      <body name="r16c16_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r16c16_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r16c16" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r16c17_steer" pos="0.75 0.65 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r16c17_steer" armature="0.001" damping="0.0001"/>
      <body name="r16c17_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r16c17_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r16c17" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r16c18_steer" pos="0.85 0.65 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r16c18_steer" armature="0.001" damping="0.0001"/>
      <body name="r16c18_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r16c18_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r16c18" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r16c19_steer" pos="0.95 0.65 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r16c19_steer" armature="0.001" damping="0.0001"/>
      <body name="r16c19_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r16c19_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r16c19" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r17c0_steer" pos="-0.95 0.75 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r17c0_steer" armature="0.001" damping="0.0001"/>
      <body name="r17c0_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r17c0_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r17c0" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r17c1_steer" pos="-0.85 0.75 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r17c1_steer" armature="0.001" damping="0.0001"/>
      <body name="r17c1_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r17c1_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r17c1" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r17c2_steer" pos="-0.75 0.75 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r17c2_steer" armature="0.001" damping="0.0001"/>
      <body name="r17c2_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r17c2_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r17c2" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r17c3_steer" pos="-0.65 0.75 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r17c3_steer" armature="0.001" damping="0.0001"/>
      <body name="r17c3_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r17c3_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r17c3" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r17c4_steer" pos="-0.55 0.75 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r17c4_steer" armature="0.001" damping="0.0001"/>
      <body name="r17c4_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r17c4_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r17c4" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r17c5_steer" pos="-0.45 0.75 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r17c5_steer" armature="0.001" damping="0.0001"/>
      <body name="r17c5_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r17c5_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r17c5" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r17c6_steer" pos="-0.35 0.75 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r17c6_steer" armature="0.001" damping="0.0001"/>
      <body name="r17c6_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r17c6_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r17c6" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r17c7_steer" pos="-0.25 0.75 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r17c7_steer" armature="0.001" damping="0.0001"/>
      <body name="r17c7_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r17c7_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r17c7" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r17c8_steer" pos="-0.15 0.75 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r17c8_steer" armature="0.001" damping="0.0001"/>
      <body name="r17c8_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r17c8_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r17c8" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r17c9_steer" pos="-0.05 0.75 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r17c9_steer" armature="0.001" damping="0.0001"/>
      <body name="r17c9_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r17c9_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r17c9" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r17c10_steer" pos="0.05 0.75 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r17c10_steer" armature="0.001" damping="0.0001"/>
      <body name="r17c10_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r17c10_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r17c10" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r17c11_steer" pos="0.15 0.75 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r17c11_steer" armature="0.001" damping="0.0001"/>
      <body name="r17c11_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r17c11_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r17c11" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r17c12_steer" pos="0.25 0.75 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r17c12_steer" armature="0.001" damping="0.0001"/>
      <body name="r17c12_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r17c12_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r17c12" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r17c13_steer" pos="0.35 0.75 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r17c13_steer" armature="0.001" damping="0.0001"/>
      <body name="r17c13_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r17c13_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r17c13" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r17c14_steer" pos="0.45 0.75 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r17c14_steer" armature="0.001" damping="0.0001"/>
      <body name="r17c14_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r17c14_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r17c14" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r17c15_steer" pos="0.55 0.75 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r17c15_steer" armature="0.001" damping="0.0001"/>
      <body name="r17c15_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r17c15_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r17c15" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r17c16_steer" pos="0.65 0.75 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r17c16_steer" armature="0.001" damping="0.0001"/>
      <body name="r17c16_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r17c16_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r17c16" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r17c17_steer" pos="0.75 0.75 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r17c17_steer" armature="0.001" damping="0.0001"/>
      <body name="r17c17_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r17c17_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r17c17" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r17c18_steer" pos="0.85 0.75 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r17c18_steer" armature="0.001" damping="0.0001"/>
      <body name="r17c18_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r17c18_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r17c18" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r17c19_steer" pos="0.95 0.75 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r17c19_steer" armature="0.001" damping="0.0001"/>
      <body name="r17c19_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r17c19_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r17c19" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r18c0_steer" pos="-0.95 0.85 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r18c0_steer" armature="0.001" damping="0.0001"/>
      <body name="r18c0_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r18c0_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r18c0" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r18c1_steer" pos="-0.85 0.85 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r18c1_steer" armature="0.001" damping="0.0001"/>
      <body name="r18c1_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r18c1_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r18c1" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r18c2_steer" pos="-0.75 0.85 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r18c2_steer" armature="0.001" damping="0.0001"/>
      <body name="r18c2_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r18c2_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r18c2" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r18c3_steer" pos="-0.65 0.85 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r18c3_steer" armature="0.001" damping="0.0001"/>
      <body name="r18c3_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r18c3_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r18c3" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r18c4_steer" pos="-0.55 0.85 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r18c4_steer" armature="0.001" damping="0.0001"/>
      <body name="r18c4_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r18c4_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r18c4" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r18c5_steer" pos="-0.45 0.85 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r18c5_steer" armature="0.001" damping="0.0001"/>
      <body name="r18c5_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r18c5_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r18c5" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r18c6_steer" pos="-0.35 0.85 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r18c6_steer" armature="0.001" damping="0.0001"/>
      <body name="r18c6_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r18c6_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r18c6" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r18c7_steer" pos="-0.25 0.85 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r18c7_steer" armature="0.001" damping="0.0001"/>
      <body name="r18c7_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r18c7_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r18c7" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r18c8_steer" pos="-0.15 0.85 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r18c8_steer" armature="0.001" damping="0.0001"/>
      <body name="r18c8_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r18c8_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r18c8" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r18c9_steer" pos="-0.05 0.85 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r18c9_steer" armature="0.001" damping="0.0001"/>
      <body name="r18c9_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r18c9_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r18c9" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r18c10_steer" pos="0.05 0.85 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r18c10_steer" armature="0.001" damping="0.0001"/>
      <body name="r18c10_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r18c10_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r18c10" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r18c11_steer" pos="0.15 0.85 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r18c11_steer" armature="0.001" damping="0.0001"/>
      <body name="r18c11_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r18c11_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r18c11" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r18c12_steer" pos="0.25 0.85 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r18c12_steer" armature="0.001" damping="0.0001"/>
      <body name="r18c12_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r18c12_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r18c12" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r18c13_steer" pos="0.35 0.85 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r18c13_steer" armature="0.001" damping="0.0001"/>
      <body name="r18c13_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r18c13_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r18c13" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r18c14_steer" pos="0.45 0.85 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r18c14_steer" armature="0.001" damping="0.0001"/>
      <body name="r18c14_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r18c14_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r18c14" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r18c15_steer" pos="0.55 0.85 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r18c15_steer" armature="0.001" damping="0.0001"/>
      <body name="r18c15_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r18c15_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r18c15" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r18c16_steer" pos="0.65 0.85 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r18c16_steer" armature="0.001" damping="0.0001"/>
      <body name="r18c16_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r18c16_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r18c16" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r18c17_steer" pos="0.75 0.85 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r18c17_steer" armature="0.001" damping="0.0001"/>
      <body name="r18c17_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r18c17_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r18c17" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r18c18_steer" pos="0.85 0.85 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r18c18_steer" armature="0.001" damping="0.0001"/>
      <body name="r18c18_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r18c18_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r18c18" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r18c19_steer" pos="0.95 0.85 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r18c19_steer" armature="0.001" damping="0.0001"/>
      <body name="r18c19_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r18c19_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r18c19" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r19c0_steer" pos="-0.95 0.95 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r19c0_steer" armature="0.001" damping="0.0001"/>
      <body name="r19c0_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r19c0_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r19c0" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r19c1_steer" pos="-0.85 0.95 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r19c1_steer" armature="0.001" damping="0.0001"/>
      <body name="r19c1_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r19c1_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r19c1" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r19c2_steer" pos="-0.75 0.95 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r19c2_steer" armature="0.001" damping="0.0001"/>
      <body name="r19c2_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r19c2_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r19c2" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r19c3_steer" pos="-0.65 0.95 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r19c3_steer" armature="0.001" damping="0.0001"/>
      <body name="r19c3_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r19c3_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r19c3" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r19c4_steer" pos="-0.55 0.95 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r19c4_steer" armature="0.001" damping="0.0001"/>
      <body name="r19c4_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r19c4_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r19c4" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r19c5_steer" pos="-0.45 0.95 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r19c5_steer" armature="0.001" damping="0.0001"/>
      <body name="r19c5_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r19c5_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r19c5" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r19c6_steer" pos="-0.35 0.95 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r19c6_steer" armature="0.001" damping="0.0001"/>
      <body name="r19c6_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r19c6_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r19c6" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r19c7_steer" pos="-0.25 0.95 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r19c7_steer" armature="0.001" damping="0.0001"/>
      <body name="r19c7_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r19c7_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r19c7" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r19c8_steer" pos="-0.15 0.95 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r19c8_steer" armature="0.001" damping="0.0001"/>
      <body name="r19c8_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r19c8_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r19c8" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r19c9_steer" pos="-0.05 0.95 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r19c9_steer" armature="0.001" damping="0.0001"/>
      <body name="r19c9_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r19c9_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r19c9" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r19c10_steer" pos="0.05 0.95 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r19c10_steer" armature="0.001" damping="0.0001"/>
      <body name="r19c10_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r19c10_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r19c10" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r19c11_steer" pos="0.15 0.95 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r19c11_steer" armature="0.001" damping="0.0001"/>
      <body name="r19c11_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r19c11_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r19c11" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r19c12_steer" pos="0.25 0.95 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r19c12_steer" armature="0.001" damping="0.0001"/>
      <body name="r19c12_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r19c12_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r19c12" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r19c13_steer" pos="0.35 0.95 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r19c13_steer" armature="0.001" damping="0.0001"/>
      <body name="r19c13_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r19c13_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r19c13" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r19c14_steer" pos="0.45 0.95 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r19c14_steer" armature="0.001" damping="0.0001"/>
      <body name="r19c14_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r19c14_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r19c14" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r19c15_steer" pos="0.55 0.95 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r19c15_steer" armature="0.001" damping="0.0001"/>
      <body name="r19c15_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r19c15_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r19c15" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r19c16_steer" pos="0.65 0.95 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r19c16_steer" armature="0.001" damping="0.0001"/>
      <body name="r19c16_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r19c16_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r19c16" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r19c17_steer" pos="0.75 0.95 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r19c17_steer" armature="0.001" damping="0.0001"/>
      <body name="r19c17_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r19c17_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r19c17" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r19c18_steer" pos="0.85 0.95 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r19c18_steer" armature="0.001" damping="0.0001"/>
      <body name="r19c18_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r19c18_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r19c18" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r19c19_steer" pos="0.95 0.95 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r19c19_steer" armature="0.001" damping="0.0001"/>
      <body name="r19c19_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r19c19_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r19c19" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="parcel0" pos="0 0 0.125" quat="0.894401 0 0 0.447267">
      <inertial pos="0 0 0" quat="0 0.707107 0 0.707107" mass="5" diaginertia="0.0541667 0.046875 0.0260417"/>
      <joint name="parcel0" type="free"/>
      <geom name="parcel0" size="0.15 0.1 0.075" type="box" contype="0" conaffinity="0" rgba="0.78 0.6 0.38 1" mass="0"/>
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
    <pair geom1="r0c16" geom2="parcel0"/>
    <pair geom1="r0c17" geom2="parcel0"/>
    <pair geom1="r0c18" geom2="parcel0"/>
    <pair geom1="r0c19" geom2="parcel0"/>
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
    <pair geom1="r1c16" geom2="parcel0"/>
    <pair geom1="r1c17" geom2="parcel0"/>
    <pair geom1="r1c18" geom2="parcel0"/>
    <pair geom1="r1c19" geom2="parcel0"/>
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
    <pair geom1="r2c16" geom2="parcel0"/>
    <pair geom1="r2c17" geom2="parcel0"/>
    <pair geom1="r2c18" geom2="parcel0"/>
    <pair geom1="r2c19" geom2="parcel0"/>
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
    <pair geom1="r3c16" geom2="parcel0"/>
    <pair geom1="r3c17" geom2="parcel0"/>
    <pair geom1="r3c18" geom2="parcel0"/>
    <pair geom1="r3c19" geom2="parcel0"/>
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
    <pair geom1="r4c16" geom2="parcel0"/>
    <pair geom1="r4c17" geom2="parcel0"/>
    <pair geom1="r4c18" geom2="parcel0"/>
    <pair geom1="r4c19" geom2="parcel0"/>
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
    <pair geom1="r5c16" geom2="parcel0"/>
    <pair geom1="r5c17" geom2="parcel0"/>
    <pair geom1="r5c18" geom2="parcel0"/>
    <pair geom1="r5c19" geom2="parcel0"/>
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
    <pair geom1="r6c16" geom2="parcel0"/>
    <pair geom1="r6c17" geom2="parcel0"/>
    <pair geom1="r6c18" geom2="parcel0"/>
    <pair geom1="r6c19" geom2="parcel0"/>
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
    <pair geom1="r7c16" geom2="parcel0"/>
    <pair geom1="r7c17" geom2="parcel0"/>
    <pair geom1="r7c18" geom2="parcel0"/>
    <pair geom1="r7c19" geom2="parcel0"/>
    <pair geom1="r8c0" geom2="parcel0"/>
    <pair geom1="r8c1" geom2="parcel0"/>
    <pair geom1="r8c2" geom2="parcel0"/>
    <pair geom1="r8c3" geom2="parcel0"/>
    <pair geom1="r8c4" geom2="parcel0"/>
    <pair geom1="r8c5" geom2="parcel0"/>
    <pair geom1="r8c6" geom2="parcel0"/>
    <pair geom1="r8c7" geom2="parcel0"/>
    <pair geom1="r8c8" geom2="parcel0"/>
    <pair geom1="r8c9" geom2="parcel0"/>
    <pair geom1="r8c10" geom2="parcel0"/>
    <pair geom1="r8c11" geom2="parcel0"/>
    <pair geom1="r8c12" geom2="parcel0"/>
    <pair geom1="r8c13" geom2="parcel0"/>
    <pair geom1="r8c14" geom2="parcel0"/>
    <pair geom1="r8c15" geom2="parcel0"/>
    <pair geom1="r8c16" geom2="parcel0"/>
    <pair geom1="r8c17" geom2="parcel0"/>
    <pair geom1="r8c18" geom2="parcel0"/>
    <pair geom1="r8c19" geom2="parcel0"/>
    <pair geom1="r9c0" geom2="parcel0"/>
    <pair geom1="r9c1" geom2="parcel0"/>
    <pair geom1="r9c2" geom2="parcel0"/>
    <pair geom1="r9c3" geom2="parcel0"/>
    <pair geom1="r9c4" geom2="parcel0"/>
    <pair geom1="r9c5" geom2="parcel0"/>
    <pair geom1="r9c6" geom2="parcel0"/>
    <pair geom1="r9c7" geom2="parcel0"/>
    <pair geom1="r9c8" geom2="parcel0"/>
    <pair geom1="r9c9" geom2="parcel0"/>
    <pair geom1="r9c10" geom2="parcel0"/>
    <pair geom1="r9c11" geom2="parcel0"/>
    <pair geom1="r9c12" geom2="parcel0"/>
    <pair geom1="r9c13" geom2="parcel0"/>
    <pair geom1="r9c14" geom2="parcel0"/>
    <pair geom1="r9c15" geom2="parcel0"/>
    <pair geom1="r9c16" geom2="parcel0"/>
    <pair geom1="r9c17" geom2="parcel0"/>
    <pair geom1="r9c18" geom2="parcel0"/>
    <pair geom1="r9c19" geom2="parcel0"/>
    <pair geom1="r10c0" geom2="parcel0"/>
    <pair geom1="r10c1" geom2="parcel0"/>
    <pair geom1="r10c2" geom2="parcel0"/>
    <pair geom1="r10c3" geom2="parcel0"/>
    <pair geom1="r10c4" geom2="parcel0"/>
    <pair geom1="r10c5" geom2="parcel0"/>
    <pair geom1="r10c6" geom2="parcel0"/>
    <pair geom1="r10c7" geom2="parcel0"/>
    <pair geom1="r10c8" geom2="parcel0"/>
    <pair geom1="r10c9" geom2="parcel0"/>
    <pair geom1="r10c10" geom2="parcel0"/>
    <pair geom1="r10c11" geom2="parcel0"/>
    <pair geom1="r10c12" geom2="parcel0"/>
    <pair geom1="r10c13" geom2="parcel0"/>
    <pair geom1="r10c14" geom2="parcel0"/>
    <pair geom1="r10c15" geom2="parcel0"/>
    <pair geom1="r10c16" geom2="parcel0"/>
    <pair geom1="r10c17" geom2="parcel0"/>
    <pair geom1="r10c18" geom2="parcel0"/>
    <pair geom1="r10c19" geom2="parcel0"/>
    <pair geom1="r11c0" geom2="parcel0"/>
    <pair geom1="r11c1" geom2="parcel0"/>
    <pair geom1="r11c2" geom2="parcel0"/>
    <pair geom1="r11c3" geom2="parcel0"/>
    <pair geom1="r11c4" geom2="parcel0"/>
    <pair geom1="r11c5" geom2="parcel0"/>
    <pair geom1="r11c6" geom2="parcel0"/>
    <pair geom1="r11c7" geom2="parcel0"/>
    <pair geom1="r11c8" geom2="parcel0"/>
    <pair geom1="r11c9" geom2="parcel0"/>
    <pair geom1="r11c10" geom2="parcel0"/>
    <pair geom1="r11c11" geom2="parcel0"/>
    <pair geom1="r11c12" geom2="parcel0"/>
    <pair geom1="r11c13" geom2="parcel0"/>
    <pair geom1="r11c14" geom2="parcel0"/>
    <pair geom1="r11c15" geom2="parcel0"/>
    <pair geom1="r11c16" geom2="parcel0"/>
    <pair geom1="r11c17" geom2="parcel0"/>
    <pair geom1="r11c18" geom2="parcel0"/>
    <pair geom1="r11c19" geom2="parcel0"/>
    <pair geom1="r12c0" geom2="parcel0"/>
    <pair geom1="r12c1" geom2="parcel0"/>
    <pair geom1="r12c2" geom2="parcel0"/>
    <pair geom1="r12c3" geom2="parcel0"/>
    <pair geom1="r12c4" geom2="parcel0"/>
    <pair geom1="r12c5" geom2="parcel0"/>
    <pair geom1="r12c6" geom2="parcel0"/>
    <pair geom1="r12c7" geom2="parcel0"/>
    <pair geom1="r12c8" geom2="parcel0"/>
    <pair geom1="r12c9" geom2="parcel0"/>
    <pair geom1="r12c10" geom2="parcel0"/>
    <pair geom1="r12c11" geom2="parcel0"/>
    <pair geom1="r12c12" geom2="parcel0"/>
    <pair geom1="r12c13" geom2="parcel0"/>
    <pair geom1="r12c14" geom2="parcel0"/>
    <pair geom1="r12c15" geom2="parcel0"/>
    <pair geom1="r12c16" geom2="parcel0"/>
    <pair geom1="r12c17" geom2="parcel0"/>
    <pair geom1="r12c18" geom2="parcel0"/>
    <pair geom1="r12c19" geom2="parcel0"/>
    <pair geom1="r13c0" geom2="parcel0"/>
    <pair geom1="r13c1" geom2="parcel0"/>
    <pair geom1="r13c2" geom2="parcel0"/>
    <pair geom1="r13c3" geom2="parcel0"/>
    <pair geom1="r13c4" geom2="parcel0"/>
    <pair geom1="r13c5" geom2="parcel0"/>
    <pair geom1="r13c6" geom2="parcel0"/>
    <pair geom1="r13c7" geom2="parcel0"/>
    <pair geom1="r13c8" geom2="parcel0"/>
    <pair geom1="r13c9" geom2="parcel0"/>
    <pair geom1="r13c10" geom2="parcel0"/>
    <pair geom1="r13c11" geom2="parcel0"/>
    <pair geom1="r13c12" geom2="parcel0"/>
    <pair geom1="r13c13" geom2="parcel0"/>
    <pair geom1="r13c14" geom2="parcel0"/>
    <pair geom1="r13c15" geom2="parcel0"/>
    <pair geom1="r13c16" geom2="parcel0"/>
    <pair geom1="r13c17" geom2="parcel0"/>
    <pair geom1="r13c18" geom2="parcel0"/>
    <pair geom1="r13c19" geom2="parcel0"/>
    <pair geom1="r14c0" geom2="parcel0"/>
    <pair geom1="r14c1" geom2="parcel0"/>
    <pair geom1="r14c2" geom2="parcel0"/>
    <pair geom1="r14c3" geom2="parcel0"/>
    <pair geom1="r14c4" geom2="parcel0"/>
    <pair geom1="r14c5" geom2="parcel0"/>
    <pair geom1="r14c6" geom2="parcel0"/>
    <pair geom1="r14c7" geom2="parcel0"/>
    <pair geom1="r14c8" geom2="parcel0"/>
    <pair geom1="r14c9" geom2="parcel0"/>
    <pair geom1="r14c10" geom2="parcel0"/>
    <pair geom1="r14c11" geom2="parcel0"/>
    <pair geom1="r14c12" geom2="parcel0"/>
    <pair geom1="r14c13" geom2="parcel0"/>
    <pair geom1="r14c14" geom2="parcel0"/>
    <pair geom1="r14c15" geom2="parcel0"/>
    <pair geom1="r14c16" geom2="parcel0"/>
    <pair geom1="r14c17" geom2="parcel0"/>
    <pair geom1="r14c18" geom2="parcel0"/>
    <pair geom1="r14c19" geom2="parcel0"/>
    <pair geom1="r15c0" geom2="parcel0"/>
    <pair geom1="r15c1" geom2="parcel0"/>
    <pair geom1="r15c2" geom2="parcel0"/>
    <pair geom1="r15c3" geom2="parcel0"/>
    <pair geom1="r15c4" geom2="parcel0"/>
    <pair geom1="r15c5" geom2="parcel0"/>
    <pair geom1="r15c6" geom2="parcel0"/>
    <pair geom1="r15c7" geom2="parcel0"/>
    <pair geom1="r15c8" geom2="parcel0"/>
    <pair geom1="r15c9" geom2="parcel0"/>
    <pair geom1="r15c10" geom2="parcel0"/>
    <pair geom1="r15c11" geom2="parcel0"/>
    <pair geom1="r15c12" geom2="parcel0"/>
    <pair geom1="r15c13" geom2="parcel0"/>
    <pair geom1="r15c14" geom2="parcel0"/>
    <pair geom1="r15c15" geom2="parcel0"/>
    <pair geom1="r15c16" geom2="parcel0"/>
    <pair geom1="r15c17" geom2="parcel0"/>
    <pair geom1="r15c18" geom2="parcel0"/>
    <pair geom1="r15c19" geom2="parcel0"/>
    <pair geom1="r16c0" geom2="parcel0"/>
    <pair geom1="r16c1" geom2="parcel0"/>
    <pair geom1="r16c2" geom2="parcel0"/>
    <pair geom1="r16c3" geom2="parcel0"/>
    <pair geom1="r16c4" geom2="parcel0"/>
    <pair geom1="r16c5" geom2="parcel0"/>
    <pair geom1="r16c6" geom2="parcel0"/>
    <pair geom1="r16c7" geom2="parcel0"/>
    <pair geom1="r16c8" geom2="parcel0"/>
    <pair geom1="r16c9" geom2="parcel0"/>
    <pair geom1="r16c10" geom2="parcel0"/>
    <pair geom1="r16c11" geom2="parcel0"/>
    <pair geom1="r16c12" geom2="parcel0"/>
    <pair geom1="r16c13" geom2="parcel0"/>
    <pair geom1="r16c14" geom2="parcel0"/>
    <pair geom1="r16c15" geom2="parcel0"/>
    <pair geom1="r16c16" geom2="parcel0"/>
    <pair geom1="r16c17" geom2="parcel0"/>
    <pair geom1="r16c18" geom2="parcel0"/>
    <pair geom1="r16c19" geom2="parcel0"/>
    <pair geom1="r17c0" geom2="parcel0"/>
    <pair geom1="r17c1" geom2="parcel0"/>
    <pair geom1="r17c2" geom2="parcel0"/>
    <pair geom1="r17c3" geom2="parcel0"/>
    <pair geom1="r17c4" geom2="parcel0"/>
    <pair geom1="r17c5" geom2="parcel0"/>
    <pair geom1="r17c6" geom2="parcel0"/>
    <pair geom1="r17c7" geom2="parcel0"/>
    <pair geom1="r17c8" geom2="parcel0"/>
    <pair geom1="r17c9" geom2="parcel0"/>
    <pair geom1="r17c10" geom2="parcel0"/>
    <pair geom1="r17c11" geom2="parcel0"/>
    <pair geom1="r17c12" geom2="parcel0"/>
    <pair geom1="r17c13" geom2="parcel0"/>
    <pair geom1="r17c14" geom2="parcel0"/>
    <pair geom1="r17c15" geom2="parcel0"/>
    <pair geom1="r17c16" geom2="parcel0"/>
    <pair geom1="r17c17" geom2="parcel0"/>
    <pair geom1="r17c18" geom2="parcel0"/>
    <pair geom1="r17c19" geom2="parcel0"/>
    <pair geom1="r18c0" geom2="parcel0"/>
    <pair geom1="r18c1" geom2="parcel0"/>
    <pair geom1="r18c2" geom2="parcel0"/>
    <pair geom1="r18c3" geom2="parcel0"/>
    <pair geom1="r18c4" geom2="parcel0"/>
    <pair geom1="r18c5" geom2="parcel0"/>
    <pair geom1="r18c6" geom2="parcel0"/>
    <pair geom1="r18c7" geom2="parcel0"/>
    <pair geom1="r18c8" geom2="parcel0"/>
    <pair geom1="r18c9" geom2="parcel0"/>
    <pair geom1="r18c10" geom2="parcel0"/>
    <pair geom1="r18c11" geom2="parcel0"/>
    <pair geom1="r18c12" geom2="parcel0"/>
    <pair geom1="r18c13" geom2="parcel0"/>
    <pair geom1="r18c14" geom2="parcel0"/>
    <pair geom1="r18c15" geom2="parcel0"/>
    <pair geom1="r18c16" geom2="parcel0"/>
    <pair geom1="r18c17" geom2="parcel0"/>
    <pair geom1="r18c18" geom2="parcel0"/>
    <pair geom1="r18c19" geom2="parcel0"/>
    <pair geom1="r19c0" geom2="parcel0"/>
    <pair geom1="r19c1" geom2="parcel0"/>
    <pair geom1="r19c2" geom2="parcel0"/>
    <pair geom1="r19c3" geom2="parcel0"/>
    <pair geom1="r19c4" geom2="parcel0"/>
    <pair geom1="r19c5" geom2="parcel0"/>
    <pair geom1="r19c6" geom2="parcel0"/>
    <pair geom1="r19c7" geom2="parcel0"/>
    <pair geom1="r19c8" geom2="parcel0"/>
    <pair geom1="r19c9" geom2="parcel0"/>
    <pair geom1="r19c10" geom2="parcel0"/>
    <pair geom1="r19c11" geom2="parcel0"/>
    <pair geom1="r19c12" geom2="parcel0"/>
    <pair geom1="r19c13" geom2="parcel0"/>
    <pair geom1="r19c14" geom2="parcel0"/>
    <pair geom1="r19c15" geom2="parcel0"/>
    <pair geom1="r19c16" geom2="parcel0"/>
    <pair geom1="r19c17" geom2="parcel0"/>
    <pair geom1="r19c18" geom2="parcel0"/>
    <pair geom1="r19c19" geom2="parcel0"/>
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
    <general name="r0c16_steer" joint="r0c16_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r0c16_spin" joint="r0c16_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r0c17_steer" joint="r0c17_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r0c17_spin" joint="r0c17_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r0c18_steer" joint="r0c18_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r0c18_spin" joint="r0c18_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r0c19_steer" joint="r0c19_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r0c19_spin" joint="r0c19_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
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
    <general name="r1c16_steer" joint="r1c16_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r1c16_spin" joint="r1c16_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r1c17_steer" joint="r1c17_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r1c17_spin" joint="r1c17_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r1c18_steer" joint="r1c18_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r1c18_spin" joint="r1c18_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r1c19_steer" joint="r1c19_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r1c19_spin" joint="r1c19_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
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
    <general name="r2c16_steer" joint="r2c16_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r2c16_spin" joint="r2c16_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r2c17_steer" joint="r2c17_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r2c17_spin" joint="r2c17_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r2c18_steer" joint="r2c18_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r2c18_spin" joint="r2c18_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r2c19_steer" joint="r2c19_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r2c19_spin" joint="r2c19_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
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
    <general name="r3c16_steer" joint="r3c16_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r3c16_spin" joint="r3c16_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r3c17_steer" joint="r3c17_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r3c17_spin" joint="r3c17_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r3c18_steer" joint="r3c18_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r3c18_spin" joint="r3c18_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r3c19_steer" joint="r3c19_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r3c19_spin" joint="r3c19_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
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
    <general name="r4c16_steer" joint="r4c16_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r4c16_spin" joint="r4c16_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r4c17_steer" joint="r4c17_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r4c17_spin" joint="r4c17_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r4c18_steer" joint="r4c18_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r4c18_spin" joint="r4c18_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r4c19_steer" joint="r4c19_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r4c19_spin" joint="r4c19_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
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
    <general name="r5c16_steer" joint="r5c16_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r5c16_spin" joint="r5c16_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r5c17_steer" joint="r5c17_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r5c17_spin" joint="r5c17_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r5c18_steer" joint="r5c18_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r5c18_spin" joint="r5c18_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r5c19_steer" joint="r5c19_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r5c19_spin" joint="r5c19_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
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
    <general name="r6c16_steer" joint="r6c16_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r6c16_spin" joint="r6c16_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r6c17_steer" joint="r6c17_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r6c17_spin" joint="r6c17_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r6c18_steer" joint="r6c18_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r6c18_spin" joint="r6c18_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r6c19_steer" joint="r6c19_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r6c19_spin" joint="r6c19_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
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
    <general name="r7c16_steer" joint="r7c16_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r7c16_spin" joint="r7c16_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r7c17_steer" joint="r7c17_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r7c17_spin" joint="r7c17_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r7c18_steer" joint="r7c18_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r7c18_spin" joint="r7c18_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r7c19_steer" joint="r7c19_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r7c19_spin" joint="r7c19_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r8c0_steer" joint="r8c0_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r8c0_spin" joint="r8c0_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r8c1_steer" joint="r8c1_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r8c1_spin" joint="r8c1_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r8c2_steer" joint="r8c2_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r8c2_spin" joint="r8c2_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r8c3_steer" joint="r8c3_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r8c3_spin" joint="r8c3_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r8c4_steer" joint="r8c4_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r8c4_spin" joint="r8c4_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r8c5_steer" joint="r8c5_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r8c5_spin" joint="r8c5_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r8c6_steer" joint="r8c6_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r8c6_spin" joint="r8c6_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r8c7_steer" joint="r8c7_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r8c7_spin" joint="r8c7_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r8c8_steer" joint="r8c8_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r8c8_spin" joint="r8c8_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r8c9_steer" joint="r8c9_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r8c9_spin" joint="r8c9_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r8c10_steer" joint="r8c10_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r8c10_spin" joint="r8c10_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r8c11_steer" joint="r8c11_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r8c11_spin" joint="r8c11_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r8c12_steer" joint="r8c12_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r8c12_spin" joint="r8c12_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r8c13_steer" joint="r8c13_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r8c13_spin" joint="r8c13_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r8c14_steer" joint="r8c14_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r8c14_spin" joint="r8c14_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r8c15_steer" joint="r8c15_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r8c15_spin" joint="r8c15_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r8c16_steer" joint="r8c16_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r8c16_spin" joint="r8c16_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r8c17_steer" joint="r8c17_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r8c17_spin" joint="r8c17_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r8c18_steer" joint="r8c18_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r8c18_spin" joint="r8c18_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r8c19_steer" joint="r8c19_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r8c19_spin" joint="r8c19_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r9c0_steer" joint="r9c0_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r9c0_spin" joint="r9c0_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r9c1_steer" joint="r9c1_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r9c1_spin" joint="r9c1_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r9c2_steer" joint="r9c2_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r9c2_spin" joint="r9c2_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r9c3_steer" joint="r9c3_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r9c3_spin" joint="r9c3_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r9c4_steer" joint="r9c4_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r9c4_spin" joint="r9c4_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r9c5_steer" joint="r9c5_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r9c5_spin" joint="r9c5_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r9c6_steer" joint="r9c6_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r9c6_spin" joint="r9c6_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r9c7_steer" joint="r9c7_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r9c7_spin" joint="r9c7_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r9c8_steer" joint="r9c8_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r9c8_spin" joint="r9c8_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r9c9_steer" joint="r9c9_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r9c9_spin" joint="r9c9_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r9c10_steer" joint="r9c10_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r9c10_spin" joint="r9c10_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r9c11_steer" joint="r9c11_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r9c11_spin" joint="r9c11_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r9c12_steer" joint="r9c12_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r9c12_spin" joint="r9c12_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r9c13_steer" joint="r9c13_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r9c13_spin" joint="r9c13_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r9c14_steer" joint="r9c14_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r9c14_spin" joint="r9c14_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r9c15_steer" joint="r9c15_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r9c15_spin" joint="r9c15_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r9c16_steer" joint="r9c16_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r9c16_spin" joint="r9c16_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r9c17_steer" joint="r9c17_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r9c17_spin" joint="r9c17_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r9c18_steer" joint="r9c18_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r9c18_spin" joint="r9c18_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r9c19_steer" joint="r9c19_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r9c19_spin" joint="r9c19_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r10c0_steer" joint="r10c0_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r10c0_spin" joint="r10c0_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r10c1_steer" joint="r10c1_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r10c1_spin" joint="r10c1_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r10c2_steer" joint="r10c2_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r10c2_spin" joint="r10c2_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r10c3_steer" joint="r10c3_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r10c3_spin" joint="r10c3_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r10c4_steer" joint="r10c4_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r10c4_spin" joint="r10c4_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r10c5_steer" joint="r10c5_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r10c5_spin" joint="r10c5_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r10c6_steer" joint="r10c6_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r10c6_spin" joint="r10c6_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r10c7_steer" joint="r10c7_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r10c7_spin" joint="r10c7_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r10c8_steer" joint="r10c8_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r10c8_spin" joint="r10c8_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r10c9_steer" joint="r10c9_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r10c9_spin" joint="r10c9_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r10c10_steer" joint="r10c10_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r10c10_spin" joint="r10c10_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r10c11_steer" joint="r10c11_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r10c11_spin" joint="r10c11_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r10c12_steer" joint="r10c12_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r10c12_spin" joint="r10c12_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r10c13_steer" joint="r10c13_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r10c13_spin" joint="r10c13_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r10c14_steer" joint="r10c14_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r10c14_spin" joint="r10c14_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r10c15_steer" joint="r10c15_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r10c15_spin" joint="r10c15_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r10c16_steer" joint="r10c16_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r10c16_spin" joint="r10c16_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r10c17_steer" joint="r10c17_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r10c17_spin" joint="r10c17_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r10c18_steer" joint="r10c18_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r10c18_spin" joint="r10c18_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r10c19_steer" joint="r10c19_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r10c19_spin" joint="r10c19_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r11c0_steer" joint="r11c0_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r11c0_spin" joint="r11c0_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r11c1_steer" joint="r11c1_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r11c1_spin" joint="r11c1_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r11c2_steer" joint="r11c2_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r11c2_spin" joint="r11c2_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r11c3_steer" joint="r11c3_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r11c3_spin" joint="r11c3_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r11c4_steer" joint="r11c4_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r11c4_spin" joint="r11c4_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r11c5_steer" joint="r11c5_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r11c5_spin" joint="r11c5_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r11c6_steer" joint="r11c6_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r11c6_spin" joint="r11c6_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r11c7_steer" joint="r11c7_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r11c7_spin" joint="r11c7_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r11c8_steer" joint="r11c8_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r11c8_spin" joint="r11c8_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r11c9_steer" joint="r11c9_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r11c9_spin" joint="r11c9_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r11c10_steer" joint="r11c10_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r11c10_spin" joint="r11c10_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r11c11_steer" joint="r11c11_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r11c11_spin" joint="r11c11_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r11c12_steer" joint="r11c12_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r11c12_spin" joint="r11c12_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r11c13_steer" joint="r11c13_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r11c13_spin" joint="r11c13_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r11c14_steer" joint="r11c14_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r11c14_spin" joint="r11c14_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r11c15_steer" joint="r11c15_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r11c15_spin" joint="r11c15_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r11c16_steer" joint="r11c16_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r11c16_spin" joint="r11c16_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r11c17_steer" joint="r11c17_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r11c17_spin" joint="r11c17_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r11c18_steer" joint="r11c18_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r11c18_spin" joint="r11c18_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r11c19_steer" joint="r11c19_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r11c19_spin" joint="r11c19_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r12c0_steer" joint="r12c0_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r12c0_spin" joint="r12c0_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r12c1_steer" joint="r12c1_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r12c1_spin" joint="r12c1_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r12c2_steer" joint="r12c2_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r12c2_spin" joint="r12c2_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r12c3_steer" joint="r12c3_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r12c3_spin" joint="r12c3_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r12c4_steer" joint="r12c4_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r12c4_spin" joint="r12c4_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r12c5_steer" joint="r12c5_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r12c5_spin" joint="r12c5_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r12c6_steer" joint="r12c6_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r12c6_spin" joint="r12c6_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r12c7_steer" joint="r12c7_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r12c7_spin" joint="r12c7_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r12c8_steer" joint="r12c8_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r12c8_spin" joint="r12c8_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r12c9_steer" joint="r12c9_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r12c9_spin" joint="r12c9_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r12c10_steer" joint="r12c10_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r12c10_spin" joint="r12c10_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r12c11_steer" joint="r12c11_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r12c11_spin" joint="r12c11_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r12c12_steer" joint="r12c12_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r12c12_spin" joint="r12c12_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r12c13_steer" joint="r12c13_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r12c13_spin" joint="r12c13_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r12c14_steer" joint="r12c14_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r12c14_spin" joint="r12c14_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r12c15_steer" joint="r12c15_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r12c15_spin" joint="r12c15_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r12c16_steer" joint="r12c16_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r12c16_spin" joint="r12c16_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r12c17_steer" joint="r12c17_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r12c17_spin" joint="r12c17_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r12c18_steer" joint="r12c18_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r12c18_spin" joint="r12c18_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r12c19_steer" joint="r12c19_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r12c19_spin" joint="r12c19_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r13c0_steer" joint="r13c0_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r13c0_spin" joint="r13c0_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r13c1_steer" joint="r13c1_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r13c1_spin" joint="r13c1_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r13c2_steer" joint="r13c2_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r13c2_spin" joint="r13c2_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r13c3_steer" joint="r13c3_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r13c3_spin" joint="r13c3_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r13c4_steer" joint="r13c4_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r13c4_spin" joint="r13c4_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r13c5_steer" joint="r13c5_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r13c5_spin" joint="r13c5_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r13c6_steer" joint="r13c6_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r13c6_spin" joint="r13c6_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r13c7_steer" joint="r13c7_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r13c7_spin" joint="r13c7_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r13c8_steer" joint="r13c8_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r13c8_spin" joint="r13c8_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r13c9_steer" joint="r13c9_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r13c9_spin" joint="r13c9_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r13c10_steer" joint="r13c10_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r13c10_spin" joint="r13c10_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r13c11_steer" joint="r13c11_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r13c11_spin" joint="r13c11_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r13c12_steer" joint="r13c12_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r13c12_spin" joint="r13c12_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r13c13_steer" joint="r13c13_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r13c13_spin" joint="r13c13_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r13c14_steer" joint="r13c14_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r13c14_spin" joint="r13c14_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r13c15_steer" joint="r13c15_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r13c15_spin" joint="r13c15_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r13c16_steer" joint="r13c16_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r13c16_spin" joint="r13c16_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r13c17_steer" joint="r13c17_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r13c17_spin" joint="r13c17_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r13c18_steer" joint="r13c18_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r13c18_spin" joint="r13c18_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r13c19_steer" joint="r13c19_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r13c19_spin" joint="r13c19_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r14c0_steer" joint="r14c0_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r14c0_spin" joint="r14c0_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r14c1_steer" joint="r14c1_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r14c1_spin" joint="r14c1_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r14c2_steer" joint="r14c2_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r14c2_spin" joint="r14c2_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r14c3_steer" joint="r14c3_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r14c3_spin" joint="r14c3_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r14c4_steer" joint="r14c4_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r14c4_spin" joint="r14c4_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r14c5_steer" joint="r14c5_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r14c5_spin" joint="r14c5_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r14c6_steer" joint="r14c6_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r14c6_spin" joint="r14c6_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r14c7_steer" joint="r14c7_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r14c7_spin" joint="r14c7_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r14c8_steer" joint="r14c8_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r14c8_spin" joint="r14c8_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r14c9_steer" joint="r14c9_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r14c9_spin" joint="r14c9_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r14c10_steer" joint="r14c10_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r14c10_spin" joint="r14c10_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r14c11_steer" joint="r14c11_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r14c11_spin" joint="r14c11_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r14c12_steer" joint="r14c12_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r14c12_spin" joint="r14c12_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r14c13_steer" joint="r14c13_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r14c13_spin" joint="r14c13_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r14c14_steer" joint="r14c14_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r14c14_spin" joint="r14c14_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r14c15_steer" joint="r14c15_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r14c15_spin" joint="r14c15_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r14c16_steer" joint="r14c16_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r14c16_spin" joint="r14c16_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r14c17_steer" joint="r14c17_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r14c17_spin" joint="r14c17_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r14c18_steer" joint="r14c18_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r14c18_spin" joint="r14c18_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r14c19_steer" joint="r14c19_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r14c19_spin" joint="r14c19_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r15c0_steer" joint="r15c0_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r15c0_spin" joint="r15c0_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r15c1_steer" joint="r15c1_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r15c1_spin" joint="r15c1_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r15c2_steer" joint="r15c2_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r15c2_spin" joint="r15c2_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r15c3_steer" joint="r15c3_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r15c3_spin" joint="r15c3_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r15c4_steer" joint="r15c4_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r15c4_spin" joint="r15c4_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r15c5_steer" joint="r15c5_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r15c5_spin" joint="r15c5_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r15c6_steer" joint="r15c6_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r15c6_spin" joint="r15c6_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r15c7_steer" joint="r15c7_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r15c7_spin" joint="r15c7_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r15c8_steer" joint="r15c8_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r15c8_spin" joint="r15c8_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r15c9_steer" joint="r15c9_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r15c9_spin" joint="r15c9_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r15c10_steer" joint="r15c10_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r15c10_spin" joint="r15c10_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r15c11_steer" joint="r15c11_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r15c11_spin" joint="r15c11_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r15c12_steer" joint="r15c12_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r15c12_spin" joint="r15c12_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r15c13_steer" joint="r15c13_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r15c13_spin" joint="r15c13_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r15c14_steer" joint="r15c14_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r15c14_spin" joint="r15c14_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r15c15_steer" joint="r15c15_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r15c15_spin" joint="r15c15_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r15c16_steer" joint="r15c16_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r15c16_spin" joint="r15c16_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r15c17_steer" joint="r15c17_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r15c17_spin" joint="r15c17_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r15c18_steer" joint="r15c18_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r15c18_spin" joint="r15c18_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r15c19_steer" joint="r15c19_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r15c19_spin" joint="r15c19_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r16c0_steer" joint="r16c0_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r16c0_spin" joint="r16c0_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r16c1_steer" joint="r16c1_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r16c1_spin" joint="r16c1_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r16c2_steer" joint="r16c2_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r16c2_spin" joint="r16c2_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r16c3_steer" joint="r16c3_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r16c3_spin" joint="r16c3_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r16c4_steer" joint="r16c4_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r16c4_spin" joint="r16c4_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r16c5_steer" joint="r16c5_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r16c5_spin" joint="r16c5_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r16c6_steer" joint="r16c6_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r16c6_spin" joint="r16c6_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r16c7_steer" joint="r16c7_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r16c7_spin" joint="r16c7_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r16c8_steer" joint="r16c8_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r16c8_spin" joint="r16c8_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r16c9_steer" joint="r16c9_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r16c9_spin" joint="r16c9_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r16c10_steer" joint="r16c10_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r16c10_spin" joint="r16c10_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r16c11_steer" joint="r16c11_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r16c11_spin" joint="r16c11_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r16c12_steer" joint="r16c12_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r16c12_spin" joint="r16c12_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r16c13_steer" joint="r16c13_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r16c13_spin" joint="r16c13_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r16c14_steer" joint="r16c14_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r16c14_spin" joint="r16c14_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r16c15_steer" joint="r16c15_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r16c15_spin" joint="r16c15_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r16c16_steer" joint="r16c16_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r16c16_spin" joint="r16c16_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r16c17_steer" joint="r16c17_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r16c17_spin" joint="r16c17_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r16c18_steer" joint="r16c18_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r16c18_spin" joint="r16c18_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r16c19_steer" joint="r16c19_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r16c19_spin" joint="r16c19_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r17c0_steer" joint="r17c0_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r17c0_spin" joint="r17c0_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r17c1_steer" joint="r17c1_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r17c1_spin" joint="r17c1_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r17c2_steer" joint="r17c2_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r17c2_spin" joint="r17c2_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r17c3_steer" joint="r17c3_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r17c3_spin" joint="r17c3_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r17c4_steer" joint="r17c4_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r17c4_spin" joint="r17c4_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r17c5_steer" joint="r17c5_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r17c5_spin" joint="r17c5_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r17c6_steer" joint="r17c6_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r17c6_spin" joint="r17c6_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r17c7_steer" joint="r17c7_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r17c7_spin" joint="r17c7_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r17c8_steer" joint="r17c8_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r17c8_spin" joint="r17c8_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r17c9_steer" joint="r17c9_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r17c9_spin" joint="r17c9_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r17c10_steer" joint="r17c10_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r17c10_spin" joint="r17c10_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r17c11_steer" joint="r17c11_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r17c11_spin" joint="r17c11_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r17c12_steer" joint="r17c12_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r17c12_spin" joint="r17c12_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r17c13_steer" joint="r17c13_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r17c13_spin" joint="r17c13_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r17c14_steer" joint="r17c14_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r17c14_spin" joint="r17c14_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r17c15_steer" joint="r17c15_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r17c15_spin" joint="r17c15_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r17c16_steer" joint="r17c16_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r17c16_spin" joint="r17c16_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r17c17_steer" joint="r17c17_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r17c17_spin" joint="r17c17_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r17c18_steer" joint="r17c18_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r17c18_spin" joint="r17c18_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r17c19_steer" joint="r17c19_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r17c19_spin" joint="r17c19_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r18c0_steer" joint="r18c0_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r18c0_spin" joint="r18c0_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r18c1_steer" joint="r18c1_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r18c1_spin" joint="r18c1_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r18c2_steer" joint="r18c2_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r18c2_spin" joint="r18c2_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r18c3_steer" joint="r18c3_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r18c3_spin" joint="r18c3_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r18c4_steer" joint="r18c4_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r18c4_spin" joint="r18c4_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r18c5_steer" joint="r18c5_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r18c5_spin" joint="r18c5_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r18c6_steer" joint="r18c6_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r18c6_spin" joint="r18c6_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r18c7_steer" joint="r18c7_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r18c7_spin" joint="r18c7_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r18c8_steer" joint="r18c8_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r18c8_spin" joint="r18c8_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r18c9_steer" joint="r18c9_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r18c9_spin" joint="r18c9_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r18c10_steer" joint="r18c10_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r18c10_spin" joint="r18c10_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r18c11_steer" joint="r18c11_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r18c11_spin" joint="r18c11_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r18c12_steer" joint="r18c12_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r18c12_spin" joint="r18c12_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r18c13_steer" joint="r18c13_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r18c13_spin" joint="r18c13_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r18c14_steer" joint="r18c14_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r18c14_spin" joint="r18c14_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r18c15_steer" joint="r18c15_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r18c15_spin" joint="r18c15_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r18c16_steer" joint="r18c16_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r18c16_spin" joint="r18c16_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r18c17_steer" joint="r18c17_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r18c17_spin" joint="r18c17_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r18c18_steer" joint="r18c18_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r18c18_spin" joint="r18c18_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r18c19_steer" joint="r18c19_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r18c19_spin" joint="r18c19_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r19c0_steer" joint="r19c0_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r19c0_spin" joint="r19c0_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r19c1_steer" joint="r19c1_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r19c1_spin" joint="r19c1_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r19c2_steer" joint="r19c2_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r19c2_spin" joint="r19c2_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r19c3_steer" joint="r19c3_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r19c3_spin" joint="r19c3_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r19c4_steer" joint="r19c4_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r19c4_spin" joint="r19c4_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r19c5_steer" joint="r19c5_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r19c5_spin" joint="r19c5_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r19c6_steer" joint="r19c6_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r19c6_spin" joint="r19c6_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r19c7_steer" joint="r19c7_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r19c7_spin" joint="r19c7_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r19c8_steer" joint="r19c8_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r19c8_spin" joint="r19c8_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r19c9_steer" joint="r19c9_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r19c9_spin" joint="r19c9_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r19c10_steer" joint="r19c10_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r19c10_spin" joint="r19c10_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r19c11_steer" joint="r19c11_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r19c11_spin" joint="r19c11_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r19c12_steer" joint="r19c12_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r19c12_spin" joint="r19c12_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r19c13_steer" joint="r19c13_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r19c13_spin" joint="r19c13_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r19c14_steer" joint="r19c14_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r19c14_spin" joint="r19c14_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r19c15_steer" joint="r19c15_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r19c15_spin" joint="r19c15_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r19c16_steer" joint="r19c16_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r19c16_spin" joint="r19c16_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r19c17_steer" joint="r19c17_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r19c17_spin" joint="r19c17_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r19c18_steer" joint="r19c18_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r19c18_spin" joint="r19c18_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r19c19_steer" joint="r19c19_steer" forcelimited="true" forcerange="-0.5 0.5" dyntype="pid" dynprm="0 20" gaintype="pid" input="pos" biastype="affine" gainprm="0" biasprm="0 -10 -0.2"/>
    <general name="r19c19_spin" joint="r19c19_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
  </actuator>
</mujoco>

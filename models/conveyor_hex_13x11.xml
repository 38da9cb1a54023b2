<mujoco model="conveyor_omniwheel_hex_13x11_all">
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
  </default>

  <worldbody>
    <geom name="surface" size="0.995929 1 0.002" pos="0 0 -0.002" type="box" contype="0" conaffinity="0" rgba="0.2 0.22 0.25 1"/>
    <light name="sun" pos="0 0 3" type="directional"/>
    <body name="r0c0_roll" pos="-0.859327 -0.9 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r0c0_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r0c0_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r0c0_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c0" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c1_roll" pos="-0.934327 -0.856699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r0c1_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r0c1_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r0c1_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c1" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c2_roll" pos="-0.934327 -0.943301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r0c2_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r0c2_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r0c2_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c2" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c3_roll" pos="-0.686122 -0.9 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r0c3_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r0c3_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r0c3_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c3" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c4_roll" pos="-0.761122 -0.856699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r0c4_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r0c4_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r0c4_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c4" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c5_roll" pos="-0.761122 -0.943301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r0c5_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r0c5_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r0c5_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c5" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c6_roll" pos="-0.512917 -0.9 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r0c6_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r0c6_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r0c6_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c6" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c7_roll" pos="-0.587917 -0.856699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r0c7_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r0c7_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r0c7_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c7" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c8_roll" pos="-0.587917 -0.943301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r0c8_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r0c8_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r0c8_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c8" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c9_roll" pos="-0.339711 -0.9 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r0c9_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r0c9_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r0c9_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c9" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c10_roll" pos="-0.414711 -0.856699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r0c10_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r0c10_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r0c10_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c10" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c11_roll" pos="-0.414711 -0.943301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r0c11_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r0c11_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r0c11_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c11" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c12_roll" pos="-0.166506 -0.9 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r0c12_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r0c12_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r0c12_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c12" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c13_roll" pos="-0.241506 -0.856699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r0c13_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r0c13_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r0c13_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c13" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c14_roll" pos="-0.241506 -0.943301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r0c14_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r0c14_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r0c14_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c14" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c15_roll" pos="0.00669873 -0.9 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r0c15_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r0c15_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r0c15_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c15" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c16_roll" pos="-0.0683013 -0.856699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r0c16_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r0c16_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r0c16_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c16" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c17_roll" pos="-0.0683013 -0.943301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r0c17_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r0c17_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r0c17_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c17" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c18_roll" pos="0.179904 -0.9 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r0c18_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r0c18_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r0c18_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c18" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c19_roll" pos="0.104904 -0.856699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r0c19_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r0c19_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r0c19_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c19" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c20_roll" pos="0.104904 -0.943301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r0c20_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r0c20_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r0c20_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c20" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c21_roll" pos="0.353109 -0.9 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r0c21_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r0c21_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r0c21_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c21" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c22_roll" pos="0.278109 -0.856699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r0c22_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r0c22_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r0c22_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c22" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c23_roll" pos="0.278109 -0.943301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r0c23_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r0c23_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r0c23_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c23" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c24_roll" pos="0.526314 -0.9 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r0c24_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r0c24_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r0c24_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c24" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c25_roll" pos="0.451314 -0.856699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r0c25_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r0c25_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r0c25_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c25" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c26_roll" pos="0.451314 -0.943301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r0c26_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r0c26_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r0c26_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c26" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c27_roll" pos="0.699519 -0.9 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r0c27_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r0c27_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r0c27_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c27" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c28_roll" pos="0.624519 -0.856699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r0c28_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r0c28_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r0c28_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c28" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c29_roll" pos="0.624519 -0.943301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r0c29_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r0c29_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r0c29_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c29" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c30_roll" pos="0.872724 -0.9 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r0c30_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r0c30_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r0c30_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c30" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c31_roll" pos="0.797724 -0.856699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r0c31_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r0c31_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r0c31_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c31" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c32_roll" pos="0.797724 -0.943301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r0c32_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r0c32_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r0c32_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c32" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c0_roll" pos="-0.772724 -0.75 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r1c0_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r1c0_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r1c0_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c0" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c1_roll" pos="-0.847724 -0.706699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r1c1_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r1c1_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r1c1_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c1" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c2_roll" pos="-0.847724 -0.793301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r1c2_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r1c2_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r1c2_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c2" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c3_roll" pos="-0.599519 -0.75 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r1c3_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r1c3_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r1c3_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c3" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c4_roll" pos="-0.674519 -0.706699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r1c4_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r1c4_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r1c4_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c4" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c5_roll" pos="-0.674519 -0.793301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r1c5_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r1c5_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r1c5_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c5" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c6_roll" pos="-0.426314 -0.75 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r1c6_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r1c6_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r1c6_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c6" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c7_roll" pos="-0.501314 -0.706699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r1c7_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r1c7_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r1c7_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c7" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c8_roll" pos="-0.501314 -0.793301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r1c8_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r1c8_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r1c8_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c8" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c9_roll" pos="-0.253109 -0.75 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r1c9_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r1c9_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r1c9_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c9" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c10_roll" pos="-0.328109 -0.706699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r1c10_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r1c10_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r1c10_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c10" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c11_roll" pos="-0.328109 -0.793301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r1c11_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r1c11_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r1c11_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c11" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c12_roll" pos="-0.0799038 -0.75 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r1c12_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r1c12_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r1c12_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c12" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c13_roll" pos="-0.154904 -0.706699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r1c13_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r1c13_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r1c13_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c13" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c14_roll" pos="-0.154904 -0.793301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r1c14_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r1c14_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r1c14_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c14" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c15_roll" pos="0.0933013 -0.75 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r1c15_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r1c15_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r1c15_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c15" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c16_roll" pos="0.0183013 -0.706699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r1c16_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r1c16_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r1c16_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c16" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c17_roll" pos="0.0183013 -0.793301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r1c17_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r1c17_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r1c17_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c17" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c18_roll" pos="0.266506 -0.75 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r1c18_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r1c18_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r1c18_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c18" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c19_roll" pos="0.191506 -0.706699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r1c19_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r1c19_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r1c19_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c19" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c20_roll" pos="0.191506 -0.793301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r1c20_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r1c20_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r1c20_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c20" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c21_roll" pos="0.439711 -0.75 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r1c21_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r1c21_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r1c21_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c21" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c22_roll" pos="0.364711 -0.706699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r1c22_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r1c22_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r1c22_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c22" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c23_roll" pos="0.364711 -0.793301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r1c23_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r1c23_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r1c23_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c23" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c24_roll" pos="0.612917 -0.75 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r1c24_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r1c24_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r1c24_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c24" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c25_roll" pos="0.537917 -0.706699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r1c25_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r1c25_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r1c25_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c25" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c26_roll" pos="0.537917 -0.793301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r1c26_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r1c26_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r1c26_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c26" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c27_roll" pos="0.786122 -0.75 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r1c27_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r1c27_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r1c27_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c27" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c28_roll" pos="0.711122 -0.706699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r1c28_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r1c28_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r1c28_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c28" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c29_roll" pos="0.711122 -0.793301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r1c29_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r1c29_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r1c29_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c29" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c30_roll" pos="0.959327 -0.75 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r1c30_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r1c30_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r1c30_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c30" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c31_roll" pos="0.884327 -0.706699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r1c31_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r1c31_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r1c31_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c31" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c32_roll" pos="0.884327 -0.793301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r1c32_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r1c32_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r1c32_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c32" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c0_roll" pos="-0.859327 -0.6 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r2c0_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r2c0_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r2c0_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c0" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c1_roll" pos="-0.934327 -0.556699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r2c1_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r2c1_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r2c1_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c1" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c2_roll" pos="-0.934327 -0.643301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r2c2_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r2c2_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r2c2_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c2" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c3_roll" pos="-0.686122 -0.6 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r2c3_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r2c3_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r2c3_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c3" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c4_roll" pos="-0.761122 -0.556699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r2c4_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r2c4_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r2c4_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c4" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c5_roll" pos="-0.761122 -0.643301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r2c5_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r2c5_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r2c5_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c5" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c6_roll" pos="-0.512917 -0.6 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r2c6_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r2c6_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r2c6_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c6" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c7_roll" pos="-0.587917 -0.556699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r2c7_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r2c7_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r2c7_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c7" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c8_roll" pos="-0.587917 -0.643301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r2c8_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r2c8_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r2c8_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c8" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c9_roll" pos="-0.339711 -0.6 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r2c9_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r2c9_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r2c9_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c9" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c10_roll" pos="-0.414711 -0.556699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r2c10_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r2c10_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r2c10_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c10" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c11_roll" pos="-0.414711 -0.643301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r2c11_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r2c11_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r2c11_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c11" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c12_roll" pos="-0.166506 -0.6 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r2c12_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r2c12_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r2c12_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c12" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c13_roll" pos="-0.241506 -0.556699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r2c13_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r2c13_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r2c13_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c13" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c14_roll" pos="-0.241506 -0.643301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r2c14_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r2c14_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r2c14_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c14" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c15_roll" pos="0.00669873 -0.6 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r2c15_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r2c15_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r2c15_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c15" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c16_roll" pos="-0.0683013 -0.556699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r2c16_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r2c16_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r2c16_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c16" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c17_roll" pos="-0.0683013 -0.643301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r2c17_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r2c17_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r2c17_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c17" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c18_roll" pos="0.179904 -0.6 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r2c18_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r2c18_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r2c18_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c18" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c19_roll" pos="0.104904 -0.556699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r2c19_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r2c19_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r2c19_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c19" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c20_roll" pos="0.104904 -0.643301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r2c20_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r2c20_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r2c20_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c20" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c21_roll" pos="0.353109 -0.6 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r2c21_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r2c21_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r2c21_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c21" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c22_roll" pos="0.278109 -0.556699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r2c22_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r2c22_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r2c22_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c22" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c23_roll" pos="0.278109 -0.643301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r2c23_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r2c23_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r2c23_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c23" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c24_roll" pos="0.526314 -0.6 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r2c24_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r2c24_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r2c24_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c24" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c25_roll" pos="0.451314 -0.556699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r2c25_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r2c25_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r2c25_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c25" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c26_roll" pos="0.451314 -0.643301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r2c26_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r2c26_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r2c26_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c26" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c27_roll" pos="0.699519 -0.6 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r2c27_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r2c27_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r2c27_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c27" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c28_roll" pos="0.624519 -0.556699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r2c28_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r2c28_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r2c28_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c28" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c29_roll" pos="0.624519 -0.643301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r2c29_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r2c29_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r2c29_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c29" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c30_roll" pos="0.872724 -0.6 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r2c30_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r2c30_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r2c30_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c30" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c31_roll" pos="0.797724 -0.556699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r2c31_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r2c31_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r2c31_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c31" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c32_roll" pos="0.797724 -0.643301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r2c32_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r2c32_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r2c32_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c32" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c0_roll" pos="-0.772724 -0.45 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r3c0_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r3c0_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r3c0_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c0" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c1_roll" pos="-0.847724 -0.406699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r3c1_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r3c1_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r3c1_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c1" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c2_roll" pos="-0.847724 -0.493301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r3c2_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r3c2_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r3c2_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c2" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c3_roll" pos="-0.599519 -0.45 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r3c3_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r3c3_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r3c3_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c3" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c4_roll" pos="-0.674519 -0.406699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r3c4_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r3c4_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r3c4_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c4" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c5_roll" pos="-0.674519 -0.493301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r3c5_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r3c5_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r3c5_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c5" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c6_roll" pos="-0.426314 -0.45 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r3c6_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r3c6_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r3c6_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c6" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c7_roll" pos="-0.501314 -0.406699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r3c7_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r3c7_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r3c7_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c7" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c8_roll" pos="-0.501314 -0.493301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r3c8_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r3c8_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r3c8_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c8" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c9_roll" pos="-0.253109 -0.45 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r3c9_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r3c9_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r3c9_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c9" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c10_roll" pos="-0.328109 -0.406699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r3c10_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r3c10_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r3c10_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c10" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c11_roll" pos="-0.328109 -0.493301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r3c11_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r3c11_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r3c11_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c11" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c12_roll" pos="-0.0799038 -0.45 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r3c12_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r3c12_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r3c12_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c12" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c13_roll" pos="-0.154904 -0.406699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r3c13_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r3c13_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r3c13_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c13" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c14_roll" pos="-0.154904 -0.493301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r3c14_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r3c14_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r3c14_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c14" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c15_roll" pos="0.0933013 -0.45 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r3c15_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r3c15_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r3c15_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c15" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c16_roll" pos="0.0183013 -0.406699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r3c16_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r3c16_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r3c16_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c16" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c17_roll" pos="0.0183013 -0.493301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r3c17_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r3c17_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r3c17_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c17" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c18_roll" pos="0.266506 -0.45 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r3c18_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r3c18_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r3c18_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c18" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c19_roll" pos="0.191506 -0.406699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r3c19_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r3c19_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r3c19_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c19" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c20_roll" pos="0.191506 -0.493301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r3c20_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r3c20_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r3c20_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c20" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c21_roll" pos="0.439711 -0.45 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r3c21_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r3c21_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r3c21_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c21" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c22_roll" pos="0.364711 -0.406699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r3c22_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r3c22_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r3c22_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c22" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c23_roll" pos="0.364711 -0.493301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r3c23_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r3c23_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r3c23_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c23" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c24_roll" pos="0.612917 -0.45 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r3c24_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r3c24_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r3c24_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c24" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c25_roll" pos="0.537917 -0.406699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r3c25_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r3c25_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r3c25_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c25" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c26_roll" pos="0.537917 -0.493301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r3c26_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r3c26_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r3c26_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c26" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c27_roll" pos="0.786122 -0.45 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r3c27_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r3c27_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r3c27_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c27" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c28_roll" pos="0.711122 -0.406699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r3c28_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r3c28_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r3c28_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c28" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c29_roll" pos="0.711122 -0.493301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r3c29_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r3c29_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r3c29_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c29" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c30_roll" pos="0.959327 -0.45 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r3c30_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r3c30_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r3c30_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c30" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c31_roll" pos="0.884327 -0.406699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r3c31_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r3c31_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r3c31_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c31" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c32_roll" pos="0.884327 -0.493301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r3c32_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r3c32_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r3c32_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c32" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c0_roll" pos="-0.859327 -0.3 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r4c0_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r4c0_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r4c0_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c0" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c1_roll" pos="-0.934327 -0.256699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r4c1_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r4c1_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r4c1_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c1" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c2_roll" pos="-0.934327 -0.343301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r4c2_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r4c2_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r4c2_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c2" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c3_roll" pos="-0.686122 -0.3 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r4c3_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r4c3_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r4c3_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c3" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c4_roll" pos="-0.761122 -0.256699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r4c4_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r4c4_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r4c4_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c4" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c5_roll" pos="-0.761122 -0.343301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r4c5_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r4c5_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r4c5_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c5" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c6_roll" pos="-0.512917 -0.3 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r4c6_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r4c6_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r4c6_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c6" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c7_roll" pos="-0.587917 -0.256699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r4c7_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r4c7_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r4c7_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c7" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c8_roll" pos="-0.587917 -0.343301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r4c8_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r4c8_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r4c8_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c8" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c9_roll" pos="-0.339711 -0.3 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r4c9_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r4c9_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r4c9_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c9" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c10_roll" pos="-0.414711 -0.256699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r4c10_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r4c10_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r4c10_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c10" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c11_roll" pos="-0.414711 -0.343301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r4c11_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r4c11_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r4c11_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c11" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c12_roll" pos="-0.166506 -0.3 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r4c12_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r4c12_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r4c12_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c12" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c13_roll" pos="-0.241506 -0.256699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r4c13_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r4c13_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r4c13_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c13" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c14_roll" pos="-0.241506 -0.343301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r4c14_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r4c14_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r4c14_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c14" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c15_roll" pos="0.00669873 -0.3 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r4c15_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r4c15_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r4c15_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c15" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c16_roll" pos="-0.0683013 -0.256699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r4c16_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r4c16_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r4c16_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c16" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c17_roll" pos="-0.0683013 -0.343301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r4c17_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r4c17_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r4c17_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c17" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c18_roll" pos="0.179904 -0.3 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r4c18_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r4c18_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r4c18_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c18" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c19_roll" pos="0.104904 -0.256699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r4c19_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r4c19_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r4c19_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c19" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c20_roll" pos="0.104904 -0.343301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r4c20_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r4c20_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r4c20_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c20" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c21_roll" pos="0.353109 -0.3 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r4c21_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r4c21_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r4c21_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c21" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c22_roll" pos="0.278109 -0.256699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r4c22_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r4c22_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r4c22_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c22" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c23_roll" pos="0.278109 -0.343301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r4c23_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r4c23_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r4c23_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c23" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c24_roll" pos="0.526314 -0.3 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r4c24_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r4c24_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r4c24_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c24" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c25_roll" pos="0.451314 -0.256699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r4c25_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r4c25_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r4c25_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c25" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c26_roll" pos="0.451314 -0.343301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r4c26_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r4c26_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r4c26_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c26" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c27_roll" pos="0.699519 -0.3 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r4c27_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r4c27_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r4c27_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c27" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c28_roll" pos="0.624519 -0.256699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r4c28_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r4c28_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r4c28_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c28" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c29_roll" pos="0.624519 -0.343301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r4c29_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r4c29_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r4c29_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c29" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c30_roll" pos="0.872724 -0.3 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r4c30_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r4c30_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r4c30_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c30" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c31_roll" pos="0.797724 -0.256699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r4c31_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r4c31_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r4c31_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c31" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r4c32_roll" pos="0.797724 -0.343301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r4c32_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r4c32_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r4c32_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r4c32" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c0_roll" pos="-0.772724 -0.15 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r5c0_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r5c0_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r5c0_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c0" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c1_roll" pos="-0.847724 -0.106699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r5c1_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r5c1_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r5c1_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c1" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c2_roll" pos="-0.847724 -0.193301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r5c2_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r5c2_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r5c2_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c2" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c3_roll" pos="-0.599519 -0.15 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r5c3_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r5c3_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r5c3_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c3" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c4_roll" pos="-0.674519 -0.106699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r5c4_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r5c4_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r5c4_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c4" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c5_roll" pos="-0.674519 -0.193301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r5c5_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r5c5_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r5c5_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c5" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c6_roll" pos="-0.426314 -0.15 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r5c6_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r5c6_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r5c6_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c6" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c7_roll" pos="-0.501314 -0.106699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r5c7_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r5c7_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r5c7_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c7" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c8_roll" pos="-0.501314 -0.193301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r5c8_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r5c8_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r5c8_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c8" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c9_roll" pos="-0.253109 -0.15 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r5c9_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r5c9_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r5c9_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c9" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c10_roll" pos="-0.328109 -0.106699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r5c10_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r5c10_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r5c10_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c10" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c11_roll" pos="-0.328109 -0.193301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r5c11_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r5c11_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r5c11_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c11" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c12_roll" pos="-0.0799038 -0.15 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r5c12_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r5c12_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r5c12_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c12" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c13_roll" pos="-0.154904 -0.106699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r5c13_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r5c13_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r5c13_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c13" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c14_roll" pos="-0.154904 -0.193301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r5c14_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r5c14_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r5c14_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c14" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c15_roll" pos="0.0933013 -0.15 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r5c15_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r5c15_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r5c15_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c15" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c16_roll" pos="0.0183013 -0.106699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r5c16_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r5c16_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r5c16_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c16" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c17_roll" pos="0.0183013 -0.193301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r5c17_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r5c17_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r5c17_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c17" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c18_roll" pos="0.266506 -0.15 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r5c18_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r5c18_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r5c18_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c18" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c19_roll" pos="0.191506 -0.106699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r5c19_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r5c19_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r5c19_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c19" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c20_roll" pos="0.191506 -0.193301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r5c20_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r5c20_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r5c20_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c20" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c21_roll" pos="0.439711 -0.15 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r5c21_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r5c21_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r5c21_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c21" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c22_roll" pos="0.364711 -0.106699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r5c22_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r5c22_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r5c22_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c22" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c23_roll" pos="0.364711 -0.193301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r5c23_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r5c23_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r5c23_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c23" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c24_roll" pos="0.612917 -0.15 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r5c24_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r5c24_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r5c24_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c24" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c25_roll" pos="0.537917 -0.106699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r5c25_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r5c25_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r5c25_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c25" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c26_roll" pos="0.537917 -0.193301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r5c26_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r5c26_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r5c26_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c26" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c27_roll" pos="0.786122 -0.15 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r5c27_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r5c27_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r5c27_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c27" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c28_roll" pos="0.711122 -0.106699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r5c28_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r5c28_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r5c28_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c28" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c29_roll" pos="0.711122 -0.193301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r5c29_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r5c29_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r5c29_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c29" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c30_roll" pos="0.959327 -0.15 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r5c30_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r5c30_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r5c30_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c30" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c31_roll" pos="0.884327 -0.106699 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r5c31_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r5c31_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r5c31_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c31" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r5c32_roll" pos="0.884327 -0.193301 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r5c32_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r5c32_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r5c32_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r5c32" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c0_roll" pos="-0.859327 0 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r6c0_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r6c0_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r6c0_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c0" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c1_roll" pos="-0.934327 0.0433013 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r6c1_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r6c1_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r6c1_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c1" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c2_roll" pos="-0.934327 -0.0433013 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r6c2_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r6c2_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r6c2_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c2" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c3_roll" pos="-0.686122 0 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r6c3_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r6c3_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r6c3_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c3" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c4_roll" pos="-0.761122 0.0433013 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r6c4_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r6c4_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r6c4_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c4" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c5_roll" pos="-0.761122 -0.0433013 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r6c5_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r6c5_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r6c5_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c5" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c6_roll" pos="-0.512917 0 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r6c6_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r6c6_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r6c6_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c6" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c7_roll" pos="-0.587917 0.0433013 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r6c7_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r6c7_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r6c7_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c7" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c8_roll" pos="-0.587917 -0.0433013 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r6c8_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r6c8_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r6c8_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c8" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c9_roll" pos="-0.339711 0 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r6c9_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r6c9_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r6c9_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c9" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c10_roll" pos="-0.414711 0.0433013 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r6c10_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r6c10_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r6c10_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c10" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c11_roll" pos="-0.414711 -0.0433013 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r6c11_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r6c11_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r6c11_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c11" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c12_roll" pos="-0.166506 0 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r6c12_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r6c12_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r6c12_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c12" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c13_roll" pos="-0.241506 0.0433013 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r6c13_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r6c13_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r6c13_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c13" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c14_roll" pos="-0.241506 -0.0433013 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r6c14_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r6c14_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r6c14_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c14" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c15_roll" pos="0.00669873 0 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r6c15_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r6c15_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r6c15_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c15" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c16_roll" pos="-0.0683013 0.0433013 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r6c16_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r6c16_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r6c16_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c16" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c17_roll" pos="-0.0683013 -0.0433013 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r6c17_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r6c17_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r6c17_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c17" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c18_roll" pos="0.179904 0 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r6c18_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r6c18_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r6c18_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c18" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c19_roll" pos="0.104904 0.0433013 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r6c19_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r6c19_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r6c19_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c19" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c20_roll" pos="0.104904 -0.0433013 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r6c20_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r6c20_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r6c20_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c20" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c21_roll" pos="0.353109 0 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r6c21_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r6c21_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r6c21_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c21" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c22_roll" pos="0.278109 0.0433013 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r6c22_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r6c22_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r6c22_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c22" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c23_roll" pos="0.278109 -0.0433013 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r6c23_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r6c23_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r6c23_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c23" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c24_roll" pos="0.526314 0 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r6c24_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r6c24_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r6c24_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c24" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c25_roll" pos="0.451314 0.0433013 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r6c25_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r6c25_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r6c25_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c25" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c26_roll" pos="0.451314 -0.0433013 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r6c26_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r6c26_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r6c26_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c26" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c27_roll" pos="0.699519 0 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r6c27_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r6c27_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r6c27_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c27" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c28_roll" pos="0.624519 0.0433013 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r6c28_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r6c28_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r6c28_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c28" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c29_roll" pos="0.624519 -0.0433013 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r6c29_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r6c29_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r6c29_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c29" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c30_roll" pos="0.872724 0 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r6c30_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r6c30_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r6c30_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c30" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c31_roll" pos="0.797724 0.0433013 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r6c31_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r6c31_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r6c31_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c31" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r6c32_roll" pos="0.797724 -0.0433013 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r6c32_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r6c32_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r6c32_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r6c32" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c0_roll" pos="-0.772724 0.15 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r7c0_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r7c0_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r7c0_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c0" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c1_roll" pos="-0.847724 0.193301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r7c1_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r7c1_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r7c1_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c1" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c2_roll" pos="-0.847724 0.106699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r7c2_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r7c2_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r7c2_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c2" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c3_roll" pos="-0.599519 0.15 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r7c3_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r7c3_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r7c3_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c3" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c4_roll" pos="-0.674519 0.193301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r7c4_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r7c4_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r7c4_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c4" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c5_roll" pos="-0.674519 0.106699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r7c5_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r7c5_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r7c5_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c5" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c6_roll" pos="-0.426314 0.15 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r7c6_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r7c6_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r7c6_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c6" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c7_roll" pos="-0.501314 0.193301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r7c7_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r7c7_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r7c7_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c7" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c8_roll" pos="-0.501314 0.106699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r7c8_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r7c8_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r7c8_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c8" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c9_roll" pos="-0.253109 0.15 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r7c9_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r7c9_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r7c9_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c9" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c10_roll" pos="-0.328109 0.193301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r7c10_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r7c10_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r7c10_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c10" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c11_roll" pos="-0.328109 0.106699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r7c11_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r7c11_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r7c11_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c11" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c12_roll" pos="-0.0799038 0.15 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r7c12_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r7c12_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r7c12_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c12" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c13_roll" pos="-0.154904 0.193301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r7c13_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r7c13_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r7c13_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c13" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c14_roll" pos="-0.154904 0.106699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r7c14_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r7c14_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r7c14_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c14" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c15_roll" pos="0.0933013 0.15 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r7c15_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r7c15_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r7c15_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c15" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c16_roll" pos="0.0183013 0.193301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r7c16_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r7c16_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r7c16_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c16" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c17_roll" pos="0.0183013 0.106699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r7c17_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r7c17_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r7c17_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c17" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c18_roll" pos="0.266506 0.15 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r7c18_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r7c18_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r7c18_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c18" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c19_roll" pos="0.191506 0.193301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r7c19_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r7c19_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r7c19_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c19" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c20_roll" pos="0.191506 0.106699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r7c20_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r7c20_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r7c20_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c20" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c21_roll" pos="0.439711 0.15 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r7c21_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r7c21_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r7c21_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c21" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c22_roll" pos="0.364711 0.193301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r7c22_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r7c22_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r7c22_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c22" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c23_roll" pos="0.364711 0.106699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r7c23_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r7c23_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r7c23_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c23" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c24_roll" pos="0.612917 0.15 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r7c24_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r7c24_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r7c24_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c24" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c25_roll" pos="0.537917 0.193301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r7c25_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r7c25_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r7c25_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c25" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c26_roll" pos="0.537917 0.106699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r7c26_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r7c26_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r7c26_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c26" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c27_roll" pos="0.786122 0.15 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r7c27_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r7c27_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r7c27_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c27" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c28_roll" pos="0.711122 0.193301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r7c28_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r7c28_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r7c28_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c28" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c29_roll" pos="0.711122 0.106699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r7c29_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r7c29_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r7c29_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c29" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c30_roll" pos="0.959327 0.15 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r7c30_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r7c30_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r7c30_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c30" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c31_roll" pos="0.884327 0.193301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r7c31_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r7c31_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r7c31_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c31" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r7c32_roll" pos="0.884327 0.106699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r7c32_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r7c32_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r7c32_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r7c32" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r8c0_roll" pos="-0.859327 0.3 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r8c0_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r8c0_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r8c0_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r8c0" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r8c1_roll" pos="-0.934327 0.343301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r8c1_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r8c1_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r8c1_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r8c1" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r8c2_roll" pos="-0.934327 0.256699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r8c2_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r8c2_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r8c2_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r8c2" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r8c3_roll" pos="-0.686122 0.3 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r8c3_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r8c3_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r8c3_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r8c3" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r8c4_roll" pos="-0.761122 0.343301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r8c4_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r8c4_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r8c4_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r8c4" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r8c5_roll" pos="-0.761122 0.256699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r8c5_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r8c5_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r8c5_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r8c5" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r8c6_roll" pos="-0.512917 0.3 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r8c6_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r8c6_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r8c6_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r8c6" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r8c7_roll" pos="-0.587917 0.343301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r8c7_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r8c7_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r8c7_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r8c7" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r8c8_roll" pos="-0.587917 0.256699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r8c8_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r8c8_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r8c8_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r8c8" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r8c9_roll" pos="-0.339711 0.3 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r8c9_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r8c9_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r8c9_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r8c9" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r8c10_roll" pos="-0.414711 0.343301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r8c10_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r8c10_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r8c10_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r8c10" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r8c11_roll" pos="-0.414711 0.256699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r8c11_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r8c11_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r8c11_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r8c11" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r8c12_roll" pos="-0.166506 0.3 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r8c12_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r8c12_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r8c12_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r8c12" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r8c13_roll" pos="-0.241506 0.343301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r8c13_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r8c13_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r8c13_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r8c13" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r8c14_roll" pos="-0.241506 0.256699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r8c14_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r8c14_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r8c14_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r8c14" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r8c15_roll" pos="0.00669873 0.3 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r8c15_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r8c15_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r8c15_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r8c15" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r8c16_roll" pos="-0.0683013 0.343301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r8c16_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r8c16_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r8c16_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r8c16" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r8c17_roll" pos="-0.0683013 0.256699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r8c17_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r8c17_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r8c17_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r8c17" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r8c18_roll" pos="0.179904 0.3 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r8c18_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r8c18_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r8c18_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r8c18" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r8c19_roll" pos="0.104904 0.343301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r8c19_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r8c19_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r8c19_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r8c19" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r8c20_roll" pos="0.104904 0.256699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r8c20_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r8c20_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r8c20_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r8c20" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r8c21_roll" pos="0.353109 0.3 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r8c21_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r8c21_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r8c21_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r8c21" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r8c22_roll" pos="0.278109 0.343301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r8c22_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r8c22_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r8c22_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r8c22" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r8c23_roll" pos="0.278109 0.256699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r8c23_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r8c23_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r8c23_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r8c23" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r8c24_roll" pos="0.526314 0.3 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r8c24_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r8c24_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r8c24_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r8c24" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r8c25_roll" pos="0.451314 0.343301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r8c25_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r8c25_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r8c25_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r8c25" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r8c26_roll" pos="0.451314 0.256699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r8c26_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r8c26_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r8c26_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r8c26" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r8c27_roll" pos="0.699519 0.3 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r8c27_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r8c27_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r8c27_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r8c27" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r8c28_roll" pos="0.624519 0.343301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r8c28_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r8c28_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r8c28_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r8c28" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r8c29_roll" pos="0.624519 0.256699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r8c29_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r8c29_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r8c29_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r8c29" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r8c30_roll" pos="0.872724 0.3 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r8c30_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r8c30_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r8c30_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r8c30" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r8c31_roll" pos="0.797724 0.343301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r8c31_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r8c31_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r8c31_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r8c31" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r8c32_roll" pos="0.797724 0.256699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r8c32_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r8c32_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r8c32_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r8c32" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r9c0_roll" pos="-0.772724 0.45 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r9c0_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r9c0_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r9c0_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r9c0" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r9c1_roll" pos="-0.847724 0.493301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r9c1_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r9c1_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r9c1_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r9c1" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r9c2_roll" pos="-0.847724 0.406699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r9c2_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r9c2_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r9c2_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r9c2" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r9c3_roll" pos="-0.599519 0.45 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r9c3_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r9c3_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r9c3_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r9c3" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r9c4_roll" pos="-0.674519 0.493301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r9c4_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r9c4_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r9c4_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r9c4" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r9c5_roll" pos="-0.674519 0.406699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r9c5_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r9c5_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r9c5_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r9c5" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r9c6_roll" pos="-0.426314 0.45 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r9c6_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r9c6_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r9c6_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r9c6" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r9c7_roll" pos="-0.501314 0.493301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r9c7_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r9c7_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r9c7_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r9c7" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r9c8_roll" pos="-0.501314 0.406699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r9c8_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r9c8_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r9c8_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r9c8" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r9c9_roll" pos="-0.253109 0.45 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r9c9_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r9c9_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r9c9_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r9c9" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r9c10_roll" pos="-0.328109 0.493301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r9c10_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r9c10_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r9c10_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r9c10" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r9c11_roll" pos="-0.328109 0.406699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r9c11_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r9c11_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r9c11_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r9c11" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r9c12_roll" pos="-0.0799038 0.45 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r9c12_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r9c12_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r9c12_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r9c12" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r9c13_roll" pos="-0.154904 0.493301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r9c13_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r9c13_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r9c13_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r9c13" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r9c14_roll" pos="-0.154904 0.406699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r9c14_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r9c14_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r9c14_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r9c14" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r9c15_roll" pos="0.0933013 0.45 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r9c15_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r9c15_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r9c15_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r9c15" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r9c16_roll" pos="0.0183013 0.493301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r9c16_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r9c16_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r9c16_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r9c16" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r9c17_roll" pos="0.0183013 0.406699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r9c17_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r9c17_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r9c17_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r9c17" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r9c18_roll" pos="0.266506 0.45 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r9c18_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r9c18_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r9c18_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r9c18" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r9c19_roll" pos="0.191506 0.493301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r9c19_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r9c19_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r9c19_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r9c19" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r9c20_roll" pos="0.191506 0.406699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r9c20_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r9c20_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r9c20_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r9c20" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r9c21_roll" pos="0.439711 0.45 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r9c21_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r9c21_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r9c21_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r9c21" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r9c22_roll" pos="0.364711 0.493301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r9c22_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r9c22_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r9c22_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r9c22" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r9c23_roll" pos="0.364711 0.406699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r9c23_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r9c23_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r9c23_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r9c23" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r9c24_roll" pos="0.612917 0.45 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r9c24_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r9c24_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r9c24_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r9c24" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r9c25_roll" pos="0.537917 0.493301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r9c25_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r9c25_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r9c25_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r9c25" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r9c26_roll" pos="0.537917 0.406699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r9c26_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r9c26_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r9c26_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r9c26" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r9c27_roll" pos="0.786122 0.45 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r9c27_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r9c27_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r9c27_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r9c27" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r9c28_roll" pos="0.711122 0.493301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r9c28_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r9c28_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r9c28_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r9c28" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r9c29_roll" pos="0.711122 0.406699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r9c29_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r9c29_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r9c29_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r9c29" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r9c30_roll" pos="0.959327 0.45 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r9c30_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r9c30_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r9c30_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r9c30" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r9c31_roll" pos="0.884327 0.493301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r9c31_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r9c31_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r9c31_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r9c31" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r9c32_roll" pos="0.884327 0.406699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r9c32_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r9c32_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r9c32_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r9c32" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r10c0_roll" pos="-0.859327 0.6 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r10c0_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r10c0_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r10c0_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r10c0" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r10c1_roll" pos="-0.934327 0.643301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r10c1_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r10c1_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r10c1_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r10c1" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r10c2_roll" pos="-0.934327 0.556699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r10c2_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r10c2_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r10c2_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r10c2" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r10c3_roll" pos="-0.686122 0.6 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r10c3_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r10c3_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r10c3_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r10c3" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r10c4_roll" pos="-0.761122 0.643301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r10c4_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r10c4_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r10c4_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r10c4" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r10c5_roll" pos="-0.761122 0.556699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r10c5_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r10c5_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r10c5_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r10c5" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r10c6_roll" pos="-0.512917 0.6 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r10c6_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r10c6_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r10c6_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r10c6" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r10c7_roll" pos="-0.587917 0.643301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r10c7_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r10c7_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r10c7_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r10c7" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r10c8_roll" pos="-0.587917 0.556699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r10c8_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r10c8_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r10c8_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r10c8" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r10c9_roll" pos="-0.339711 0.6 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r10c9_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r10c9_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r10c9_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r10c9" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r10c10_roll" pos="-0.414711 0.643301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r10c10_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r10c10_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r10c10_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r10c10" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r10c11_roll" pos="-0.414711 0.556699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r10c11_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r10c11_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r10c11_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r10c11" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r10c12_roll" pos="-0.166506 0.6 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r10c12_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r10c12_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r10c12_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r10c12" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r10c13_roll" pos="-0.241506 0.643301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r10c13_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r10c13_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r10c13_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r10c13" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r10c14_roll" pos="-0.241506 0.556699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r10c14_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r10c14_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r10c14_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r10c14" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r10c15_roll" pos="0.00669873 0.6 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r10c15_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r10c15_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r10c15_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r10c15" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r10c16_roll" pos="-0.0683013 0.643301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r10c16_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r10c16_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r10c16_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r10c16" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r10c17_roll" pos="-0.0683013 0.556699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r10c17_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r10c17_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r10c17_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r10c17" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r10c18_roll" pos="0.179904 0.6 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r10c18_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r10c18_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r10c18_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r10c18" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r10c19_roll" pos="0.104904 0.643301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r10c19_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r10c19_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r10c19_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r10c19" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r10c20_roll" pos="0.104904 0.556699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r10c20_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r10c20_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r10c20_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r10c20" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r10c21_roll" pos="0.353109 0.6 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r10c21_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r10c21_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r10c21_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r10c21" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r10c22_roll" pos="0.278109 0.643301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r10c22_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r10c22_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r10c22_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r10c22" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r10c23_roll" pos="0.278109 0.556699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r10c23_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r10c23_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r10c23_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r10c23" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r10c24_roll" pos="0.526314 0.6 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r10c24_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r10c24_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r10c24_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r10c24" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r10c25_roll" pos="0.451314 0.643301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r10c25_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r10c25_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r10c25_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r10c25" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r10c26_roll" pos="0.451314 0.556699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r10c26_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r10c26_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r10c26_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r10c26" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r10c27_roll" pos="0.699519 0.6 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r10c27_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r10c27_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r10c27_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r10c27" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r10c28_roll" pos="0.624519 0.643301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r10c28_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r10c28_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r10c28_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r10c28" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r10c29_roll" pos="0.624519 0.556699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r10c29_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r10c29_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r10c29_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r10c29" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r10c30_roll" pos="0.872724 0.6 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r10c30_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r10c30_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r10c30_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r10c30" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r10c31_roll" pos="0.797724 0.643301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r10c31_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r10c31_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r10c31_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r10c31" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r10c32_roll" pos="0.797724 0.556699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r10c32_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r10c32_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r10c32_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r10c32" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r11c0_roll" pos="-0.772724 0.75 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r11c0_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r11c0_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r11c0_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r11c0" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r11c1_roll" pos="-0.847724 0.793301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r11c1_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r11c1_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r11c1_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r11c1" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r11c2_roll" pos="-0.847724 0.706699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r11c2_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r11c2_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r11c2_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r11c2" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r11c3_roll" pos="-0.599519 0.75 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r11c3_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r11c3_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r11c3_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r11c3" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r11c4_roll" pos="-0.674519 0.793301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r11c4_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r11c4_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r11c4_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r11c4" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r11c5_roll" pos="-0.674519 0.706699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r11c5_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r11c5_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r11c5_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r11c5" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r11c6_roll" pos="-0.426314 0.75 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r11c6_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r11c6_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r11c6_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r11c6" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r11c7_roll" pos="-0.501314 0.793301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r11c7_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r11c7_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r11c7_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r11c7" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r11c8_roll" pos="-0.501314 0.706699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r11c8_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r11c8_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r11c8_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r11c8" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r11c9_roll" pos="-0.253109 0.75 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r11c9_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r11c9_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r11c9_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r11c9" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r11c10_roll" pos="-0.328109 0.793301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r11c10_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r11c10_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r11c10_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r11c10" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r11c11_roll" pos="-0.328109 0.706699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r11c11_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r11c11_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r11c11_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r11c11" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r11c12_roll" pos="-0.0799038 0.75 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r11c12_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r11c12_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r11c12_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r11c12" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r11c13_roll" pos="-0.154904 0.793301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r11c13_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r11c13_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r11c13_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r11c13" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r11c14_roll" pos="-0.154904 0.706699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r11c14_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r11c14_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r11c14_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r11c14" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r11c15_roll" pos="0.0933013 0.75 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r11c15_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r11c15_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r11c15_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r11c15" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r11c16_roll" pos="0.0183013 0.793301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r11c16_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r11c16_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r11c16_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r11c16" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r11c17_roll" pos="0.0183013 0.706699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r11c17_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r11c17_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r11c17_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r11c17" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r11c18_roll" pos="0.266506 0.75 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r11c18_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r11c18_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r11c18_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r11c18" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r11c19_roll" pos="0.191506 0.793301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r11c19_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r11c19_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r11c19_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r11c19" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r11c20_roll" pos="0.191506 0.706699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r11c20_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r11c20_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r11c20_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r11c20" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r11c21_roll" pos="0.439711 0.75 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r11c21_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r11c21_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r11c21_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r11c21" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r11c22_roll" pos="0.364711 0.793301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r11c22_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r11c22_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r11c22_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r11c22" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r11c23_roll" pos="0.364711 0.706699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r11c23_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r11c23_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r11c23_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r11c23" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r11c24_roll" pos="0.612917 0.75 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r11c24_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r11c24_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r11c24_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r11c24" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r11c25_roll" pos="0.537917 0.793301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r11c25_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r11c25_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r11c25_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r11c25" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r11c26_roll" pos="0.537917 0.706699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r11c26_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r11c26_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r11c26_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r11c26" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r11c27_roll" pos="0.786122 0.75 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r11c27_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r11c27_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r11c27_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r11c27" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r11c28_roll" pos="0.711122 0.793301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r11c28_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r11c28_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r11c28_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r11c28" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r11c29_roll" pos="0.711122 0.706699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r11c29_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r11c29_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r11c29_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r11c29" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r11c30_roll" pos="0.959327 0.75 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r11c30_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r11c30_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r11c30_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r11c30" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r11c31_roll" pos="0.884327 0.793301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r11c31_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r11c31_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r11c31_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r11c31" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r11c32_roll" pos="0.884327 0.706699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r11c32_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r11c32_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r11c32_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r11c32" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r12c0_roll" pos="-0.859327 0.9 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r12c0_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r12c0_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r12c0_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r12c0" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r12c1_roll" pos="-0.934327 0.943301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r12c1_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r12c1_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r12c1_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r12c1" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r12c2_roll" pos="-0.934327 0.856699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r12c2_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r12c2_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r12c2_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r12c2" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r12c3_roll" pos="-0.686122 0.9 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r12c3_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r12c3_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r12c3_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r12c3" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r12c4_roll" pos="-0.761122 0.943301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r12c4_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r12c4_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r12c4_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r12c4" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r12c5_roll" pos="-0.761122 0.856699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r12c5_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r12c5_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r12c5_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r12c5" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r12c6_roll" pos="-0.512917 0.9 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r12c6_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r12c6_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r12c6_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r12c6" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r12c7_roll" pos="-0.587917 0.943301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r12c7_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r12c7_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r12c7_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r12c7" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r12c8_roll" pos="-0.587917 0.856699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r12c8_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r12c8_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r12c8_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r12c8" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r12c9_roll" pos="-0.339711 0.9 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r12c9_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r12c9_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r12c9_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r12c9" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r12c10_roll" pos="-0.414711 0.943301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r12c10_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r12c10_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r12c10_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r12c10" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r12c11_roll" pos="-0.414711 0.856699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r12c11_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r12c11_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r12c11_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r12c11" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r12c12_roll" pos="-0.166506 0.9 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r12c12_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r12c12_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r12c12_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r12c12" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r12c13_roll" pos="-0.241506 0.943301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r12c13_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r12c13_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r12c13_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r12c13" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r12c14_roll" pos="-0.241506 0.856699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r12c14_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r12c14_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r12c14_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r12c14" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r12c15_roll" pos="0.00669873 0.9 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r12c15_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r12c15_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r12c15_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r12c15" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r12c16_roll" pos="-0.0683013 0.943301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r12c16_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r12c16_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r12c16_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r12c16" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r12c17_roll" pos="-0.0683013 0.856699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r12c17_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r12c17_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r12c17_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r12c17" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r12c18_roll" pos="0.179904 0.9 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r12c18_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r12c18_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r12c18_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r12c18" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r12c19_roll" pos="0.104904 0.943301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r12c19_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r12c19_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r12c19_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r12c19" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r12c20_roll" pos="0.104904 0.856699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r12c20_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r12c20_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r12c20_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r12c20" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r12c21_roll" pos="0.353109 0.9 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r12c21_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r12c21_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r12c21_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r12c21" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r12c22_roll" pos="0.278109 0.943301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r12c22_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r12c22_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r12c22_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r12c22" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r12c23_roll" pos="0.278109 0.856699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r12c23_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r12c23_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r12c23_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r12c23" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r12c24_roll" pos="0.526314 0.9 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r12c24_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r12c24_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r12c24_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r12c24" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r12c25_roll" pos="0.451314 0.943301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r12c25_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r12c25_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r12c25_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r12c25" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r12c26_roll" pos="0.451314 0.856699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r12c26_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r12c26_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r12c26_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r12c26" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r12c27_roll" pos="0.699519 0.9 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r12c27_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r12c27_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r12c27_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r12c27" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r12c28_roll" pos="0.624519 0.943301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r12c28_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r12c28_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r12c28_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r12c28" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r12c29_roll" pos="0.624519 0.856699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r12c29_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r12c29_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r12c29_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r12c29" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r12c30_roll" pos="0.872724 0.9 0.026" quat="0.707107 0 0 0.707107" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r12c30_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r12c30_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r12c30_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r12c30" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r12c31_roll" pos="0.797724 0.943301 0.026" quat="-0.258819 0 0 0.965926" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r12c31_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r12c31_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r12c31_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r12c31" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r12c32_roll" pos="0.797724 0.856699 0.026" quat="0.965926 0 0 -0.258819" sleep="allowed">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
      <joint name="r12c32_free" armature="1e-05" damping="1e-05" axis="1 0 0"/>
      <body name="r12c32_wheel">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-07 1e-07 1e-07"/>
        <joint name="r12c32_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r12c32" size="0.026" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="parcel0" pos="0 0 0.127" quat="0.894401 0 0 0.447267">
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
    <pair geom1="r0c20" geom2="parcel0"/>
    <pair geom1="r0c21" geom2="parcel0"/>
    <pair geom1="r0c22" geom2="parcel0"/>
    <pair geom1="r0c23" geom2="parcel0"/>
    <pair geom1="r0c24" geom2="parcel0"/>
    <pair geom1="r0c25" geom2="parcel0"/>
    <pair geom1="r0c26" geom2="parcel0"/>
    <pair geom1="r0c27" geom2="parcel0"/>
    <pair geom1="r0c28" geom2="parcel0"/>
    <pair geom1="r0c29" geom2="parcel0"/>
    <pair geom1="r0c30" geom2="parcel0"/>
    <pair geom1="r0c31" geom2="parcel0"/>
    <pair geom1="r0c32" geom2="parcel0"/>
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
    <pair geom1="r1c20" geom2="parcel0"/>
    <pair geom1="r1c21" geom2="parcel0"/>
    <pair geom1="r1c22" geom2="parcel0"/>
    <pair geom1="r1c23" geom2="parcel0"/>
    <pair geom1="r1c24" geom2="parcel0"/>
    <pair geom1="r1c25" geom2="parcel0"/>
    <pair geom1="r1c26" geom2="parcel0"/>
    <pair geom1="r1c27" geom2="parcel0"/>
    <pair geom1="r1c28" geom2="parcel0"/>
    <pair geom1="r1c29" geom2="parcel0"/>
    <pair geom1="r1c30" geom2="parcel0"/>
    <pair geom1="r1c31" geom2="parcel0"/>
    <pair geom1="r1c32" geom2="parcel0"/>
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
    <pair geom1="r2c20" geom2="parcel0"/>
    <pair geom1="r2c21" geom2="parcel0"/>
    <pair geom1="r2c22" geom2="parcel0"/>
    <pair geom1="r2c23" geom2="parcel0"/>
    <pair geom1="r2c24" geom2="parcel0"/>
    <pair geom1="r2c25" geom2="parcel0"/>
    <pair geom1="r2c26" geom2="parcel0"/>
    <pair geom1="r2c27" geom2="parcel0"/>
    <pair geom1="r2c28" geom2="parcel0"/>
    <pair geom1="r2c29" geom2="parcel0"/>
    <pair geom1="r2c30" geom2="parcel0"/>
    <pair geom1="r2c31" geom2="parcel0"/>
    <pair geom1="r2c32" geom2="parcel0"/>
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
    <pair geom1="r3c20" geom2="parcel0"/>
    <pair geom1="r3c21" geom2="parcel0"/>
    <pair geom1="r3c22" geom2="parcel0"/>
    <pair geom1="r3c23" geom2="parcel0"/>
    <pair geom1="r3c24" geom2="parcel0"/>
    <pair geom1="r3c25" geom2="parcel0"/>
    <pair geom1="r3c26" geom2="parcel0"/>
    <pair geom1="r3c27" geom2="parcel0"/>
    <pair geom1="r3c28" geom2="parcel0"/>
    <pair geom1="r3c29" geom2="parcel0"/>
    <pair geom1="r3c30" geom2="parcel0"/>
    <pair geom1="r3c31" geom2="parcel0"/>
    <pair geom1="r3c32" geom2="parcel0"/>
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
    <pair geom1="r4c20" geom2="parcel0"/>
    <pair geom1="r4c21" geom2="parcel0"/>
    <pair geom1="r4c22" geom2="parcel0"/>
    <pair geom1="r4c23" geom2="parcel0"/>
    <pair geom1="r4c24" geom2="parcel0"/>
    <pair geom1="r4c25" geom2="parcel0"/>
    <pair geom1="r4c26" geom2="parcel0"/>
    <pair geom1="r4c27" geom2="parcel0"/>
    <pair geom1="r4c28" geom2="parcel0"/>
    <pair geom1="r4c29" geom2="parcel0"/>
    <pair geom1="r4c30" geom2="parcel0"/>
    <pair geom1="r4c31" geom2="parcel0"/>
    <pair geom1="r4c32" geom2="parcel0"/>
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
    <pair geom1="r5c20" geom2="parcel0"/>
    <pair geom1="r5c21" geom2="parcel0"/>
    <pair geom1="r5c22" geom2="parcel0"/>
    <pair geom1="r5c23" geom2="parcel0"/>
    <pair geom1="r5c24" geom2="parcel0"/>
    <pair geom1="r5c25" geom2="parcel0"/>
    <pair geom1="r5c26" geom2="parcel0"/>
    <pair geom1="r5c27" geom2="parcel0"/>
    <pair geom1="r5c28" geom2="parcel0"/>
    <pair geom1="r5c29" geom2="parcel0"/>
    <pair geom1="r5c30" geom2="parcel0"/>
    <pair geom1="r5c31" geom2="parcel0"/>
    <pair geom1="r5c32" geom2="parcel0"/>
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
    <pair geom1="r6c20" geom2="parcel0"/>
    <pair geom1="r6c21" geom2="parcel0"/>
    <pair geom1="r6c22" geom2="parcel0"/>
    <pair geom1="r6c23" geom2="parcel0"/>
    <pair geom1="r6c24" geom2="parcel0"/>
    <pair geom1="r6c25" geom2="parcel0"/>
    <pair geom1="r6c26" geom2="parcel0"/>
    <pair geom1="r6c27" geom2="parcel0"/>
    <pair geom1="r6c28" geom2="parcel0"/>
    <pair geom1="r6c29" geom2="parcel0"/>
    <pair geom1="r6c30" geom2="parcel0"/>
    <pair geom1="r6c31" geom2="parcel0"/>
    <pair geom1="r6c32" geom2="parcel0"/>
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
    <pair geom1="r7c20" geom2="parcel0"/>
    <pair geom1="r7c21" geom2="parcel0"/>
    <pair geom1="r7c22" geom2="parcel0"/>
    <pair geom1="r7c23" geom2="parcel0"/>
    <pair geom1="r7c24" geom2="parcel0"/>
    <pair geom1="r7c25" geom2="parcel0"/>
    <pair geom1="r7c26" geom2="parcel0"/>
    <pair geom1="r7c27" geom2="parcel0"/>
    <pair geom1="r7c28" geom2="parcel0"/>
    <pair geom1="r7c29" geom2="parcel0"/>
    <pair geom1="r7c30" geom2="parcel0"/>
    <pair geom1="r7c31" geom2="parcel0"/>
    <pair geom1="r7c32" geom2="parcel0"/>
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
    <pair geom1="r8c20" geom2="parcel0"/>
    <pair geom1="r8c21" geom2="parcel0"/>
    <pair geom1="r8c22" geom2="parcel0"/>
    <pair geom1="r8c23" geom2="parcel0"/>
    <pair geom1="r8c24" geom2="parcel0"/>
    <pair geom1="r8c25" geom2="parcel0"/>
    <pair geom1="r8c26" geom2="parcel0"/>
    <pair geom1="r8c27" geom2="parcel0"/>
    <pair geom1="r8c28" geom2="parcel0"/>
    <pair geom1="r8c29" geom2="parcel0"/>
    <pair geom1="r8c30" geom2="parcel0"/>
    <pair geom1="r8c31" geom2="parcel0"/>
    <pair geom1="r8c32" geom2="parcel0"/>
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
    <pair geom1="r9c20" geom2="parcel0"/>
    <pair geom1="r9c21" geom2="parcel0"/>
    <pair geom1="r9c22" geom2="parcel0"/>
    <pair geom1="r9c23" geom2="parcel0"/>
    <pair geom1="r9c24" geom2="parcel0"/>
    <pair geom1="r9c25" geom2="parcel0"/>
    <pair geom1="r9c26" geom2="parcel0"/>
    <pair geom1="r9c27" geom2="parcel0"/>
    <pair geom1="r9c28" geom2="parcel0"/>
    <pair geom1="r9c29" geom2="parcel0"/>
    <pair geom1="r9c30" geom2="parcel0"/>
    <pair geom1="r9c31" geom2="parcel0"/>
    <pair geom1="r9c32" geom2="parcel0"/>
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
    <pair geom1="r10c20" geom2="parcel0"/>
    <pair geom1="r10c21" geom2="parcel0"/>
    <pair geom1="r10c22" geom2="parcel0"/>
    <pair geom1="r10c23" geom2="parcel0"/>
    <pair geom1="r10c24" geom2="parcel0"/>
    <pair geom1="r10c25" geom2="parcel0"/>
    <pair geom1="r10c26" geom2="parcel0"/>
    <pair geom1="r10c27" geom2="parcel0"/>
    <pair geom1="r10c28" geom2="parcel0"/>
    <pair geom1="r10c29" geom2="parcel0"/>
    <pair geom1="r10c30" geom2="parcel0"/>
    <pair geom1="r10c31" geom2="parcel0"/>
    <pair geom1="r10c32" geom2="parcel0"/>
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
    <pair geom1="r11c20" geom2="parcel0"/>
    <pair geom1="r11c21" geom2="parcel0"/>
    <pair geom1="r11c22" geom2="parcel0"/>
    <pair geom1="r11c23" geom2="parcel0"/>
    <pair geom1="r11c24" geom2="parcel0"/>
    <pair geom1="r11c25" geom2="parcel0"/>
    <pair geom1="r11c26" geom2="parcel0"/>
    <pair geom1="r11c27" geom2="parcel0"/>
    <pair geom1="r11c28" geom2="parcel0"/>
    <pair geom1="r11c29" geom2="parcel0"/>
    <pair geom1="r11c30" geom2="parcel0"/>
    <pair geom1="r11c31" geom2="parcel0"/>
    <pair geom1="r11c32" geom2="parcel0"/>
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
    <pair geom1="r12c20" geom2="parcel0"/>
    <pair geom1="r12c21" geom2="parcel0"/>
    <pair geom1="r12c22" geom2="parcel0"/>
    <pair geom1="r12c23" geom2="parcel0"/>
    <pair geom1="r12c24" geom2="parcel0"/>
    <pair geom1="r12c25" geom2="parcel0"/>
    <pair geom1="r12c26" geom2="parcel0"/>
    <pair geom1="r12c27" geom2="parcel0"/>
    <pair geom1="r12c28" geom2="parcel0"/>
    <pair geom1="r12c29" geom2="parcel0"/>
    <pair geom1="r12c30" geom2="parcel0"/>
    <pair geom1="r12c31" geom2="parcel0"/>
    <pair geom1="r12c32" geom2="parcel0"/>
  </contact>

  <actuator>
    <general name="r0c0_spin" joint="r0c0_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r0c1_spin" joint="r0c1_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r0c2_spin" joint="r0c2_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r0c3_spin" joint="r0c3_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r0c4_spin" joint="r0c4_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r0c5_spin" joint="r0c5_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r0c6_spin" joint="r0c6_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r0c7_spin" joint="r0c7_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r0c8_spin" joint="r0c8_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r0c9_spin" joint="r0c9_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r0c10_spin" joint="r0c10_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r0c11_spin" joint="r0c11_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r0c12_spin" joint="r0c12_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r0c13_spin" joint="r0c13_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r0c14_spin" joint="r0c14_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r0c15_spin" joint="r0c15_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r0c16_spin" joint="r0c16_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r0c17_spin" joint="r0c17_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r0c18_spin" joint="r0c18_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r0c19_spin" joint="r0c19_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r0c20_spin" joint="r0c20_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r0c21_spin" joint="r0c21_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r0c22_spin" joint="r0c22_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r0c23_spin" joint="r0c23_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r0c24_spin" joint="r0c24_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r0c25_spin" joint="r0c25_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r0c26_spin" joint="r0c26_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r0c27_spin" joint="r0c27_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r0c28_spin" joint="r0c28_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r0c29_spin" joint="r0c29_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r0c30_spin" joint="r0c30_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r0c31_spin" joint="r0c31_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r0c32_spin" joint="r0c32_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r1c0_spin" joint="r1c0_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r1c1_spin" joint="r1c1_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r1c2_spin" joint="r1c2_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r1c3_spin" joint="r1c3_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r1c4_spin" joint="r1c4_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r1c5_spin" joint="r1c5_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r1c6_spin" joint="r1c6_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r1c7_spin" joint="r1c7_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r1c8_spin" joint="r1c8_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r1c9_spin" joint="r1c9_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r1c10_spin" joint="r1c10_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r1c11_spin" joint="r1c11_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r1c12_spin" joint="r1c12_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r1c13_spin" joint="r1c13_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r1c14_spin" joint="r1c14_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r1c15_spin" joint="r1c15_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r1c16_spin" joint="r1c16_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r1c17_spin" joint="r1c17_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r1c18_spin" joint="r1c18_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r1c19_spin" joint="r1c19_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r1c20_spin" joint="r1c20_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r1c21_spin" joint="r1c21_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r1c22_spin" joint="r1c22_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r1c23_spin" joint="r1c23_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r1c24_spin" joint="r1c24_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r1c25_spin" joint="r1c25_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r1c26_spin" joint="r1c26_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r1c27_spin" joint="r1c27_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r1c28_spin" joint="r1c28_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r1c29_spin" joint="r1c29_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r1c30_spin" joint="r1c30_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r1c31_spin" joint="r1c31_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r1c32_spin" joint="r1c32_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r2c0_spin" joint="r2c0_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r2c1_spin" joint="r2c1_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r2c2_spin" joint="r2c2_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r2c3_spin" joint="r2c3_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r2c4_spin" joint="r2c4_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r2c5_spin" joint="r2c5_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r2c6_spin" joint="r2c6_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r2c7_spin" joint="r2c7_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r2c8_spin" joint="r2c8_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r2c9_spin" joint="r2c9_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r2c10_spin" joint="r2c10_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r2c11_spin" joint="r2c11_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r2c12_spin" joint="r2c12_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r2c13_spin" joint="r2c13_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r2c14_spin" joint="r2c14_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r2c15_spin" joint="r2c15_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r2c16_spin" joint="r2c16_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r2c17_spin" joint="r2c17_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r2c18_spin" joint="r2c18_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r2c19_spin" joint="r2c19_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r2c20_spin" joint="r2c20_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r2c21_spin" joint="r2c21_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r2c22_spin" joint="r2c22_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r2c23_spin" joint="r2c23_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r2c24_spin" joint="r2c24_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r2c25_spin" joint="r2c25_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r2c26_spin" joint="r2c26_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r2c27_spin" joint="r2c27_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r2c28_spin" joint="r2c28_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r2c29_spin" joint="r2c29_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r2c30_spin" joint="r2c30_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r2c31_spin" joint="r2c31_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r2c32_spin" joint="r2c32_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r3c0_spin" joint="r3c0_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r3c1_spin" joint="r3c1_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r3c2_spin" joint="r3c2_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r3c3_spin" joint="r3c3_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r3c4_spin" joint="r3c4_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r3c5_spin" joint="r3c5_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r3c6_spin" joint="r3c6_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r3c7_spin" joint="r3c7_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r3c8_spin" joint="r3c8_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r3c9_spin" joint="r3c9_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r3c10_spin" joint="r3c10_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r3c11_spin" joint="r3c11_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r3c12_spin" joint="r3c12_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r3c13_spin" joint="r3c13_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r3c14_spin" joint="r3c14_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r3c15_spin" joint="r3c15_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r3c16_spin" joint="r3c16_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r3c17_spin" joint="r3c17_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r3c18_spin" joint="r3c18_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r3c19_spin" joint="r3c19_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r3c20_spin" joint="r3c20_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r3c21_spin" joint="r3c21_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r3c22_spin" joint="r3c22_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r3c23_spin" joint="r3c23_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r3c24_spin" joint="r3c24_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r3c25_spin" joint="r3c25_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r3c26_spin" joint="r3c26_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r3c27_spin" joint="r3c27_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r3c28_spin" joint="r3c28_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r3c29_spin" joint="r3c29_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r3c30_spin" joint="r3c30_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r3c31_spin" joint="r3c31_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r3c32_spin" joint="r3c32_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r4c0_spin" joint="r4c0_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r4c1_spin" joint="r4c1_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r4c2_spin" joint="r4c2_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r4c3_spin" joint="r4c3_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r4c4_spin" joint="r4c4_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r4c5_spin" joint="r4c5_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r4c6_spin" joint="r4c6_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r4c7_spin" joint="r4c7_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r4c8_spin" joint="r4c8_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r4c9_spin" joint="r4c9_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r4c10_spin" joint="r4c10_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r4c11_spin" joint="r4c11_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r4c12_spin" joint="r4c12_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r4c13_spin" joint="r4c13_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r4c14_spin" joint="r4c14_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r4c15_spin" joint="r4c15_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r4c16_spin" joint="r4c16_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r4c17_spin" joint="r4c17_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r4c18_spin" joint="r4c18_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r4c19_spin" joint="r4c19_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r4c20_spin" joint="r4c20_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r4c21_spin" joint="r4c21_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r4c22_spin" joint="r4c22_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r4c23_spin" joint="r4c23_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r4c24_spin" joint="r4c24_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r4c25_spin" joint="r4c25_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r4c26_spin" joint="r4c26_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r4c27_spin" joint="r4c27_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r4c28_spin" joint="r4c28_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r4c29_spin" joint="r4c29_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r4c30_spin" joint="r4c30_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r4c31_spin" joint="r4c31_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r4c32_spin" joint="r4c32_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r5c0_spin" joint="r5c0_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r5c1_spin" joint="r5c1_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r5c2_spin" joint="r5c2_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r5c3_spin" joint="r5c3_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r5c4_spin" joint="r5c4_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r5c5_spin" joint="r5c5_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r5c6_spin" joint="r5c6_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r5c7_spin" joint="r5c7_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r5c8_spin" joint="r5c8_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r5c9_spin" joint="r5c9_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r5c10_spin" joint="r5c10_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r5c11_spin" joint="r5c11_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r5c12_spin" joint="r5c12_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r5c13_spin" joint="r5c13_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r5c14_spin" joint="r5c14_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r5c15_spin" joint="r5c15_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r5c16_spin" joint="r5c16_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r5c17_spin" joint="r5c17_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r5c18_spin" joint="r5c18_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r5c19_spin" joint="r5c19_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r5c20_spin" joint="r5c20_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r5c21_spin" joint="r5c21_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r5c22_spin" joint="r5c22_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r5c23_spin" joint="r5c23_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r5c24_spin" joint="r5c24_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r5c25_spin" joint="r5c25_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r5c26_spin" joint="r5c26_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r5c27_spin" joint="r5c27_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r5c28_spin" joint="r5c28_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r5c29_spin" joint="r5c29_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r5c30_spin" joint="r5c30_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r5c31_spin" joint="r5c31_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r5c32_spin" joint="r5c32_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r6c0_spin" joint="r6c0_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r6c1_spin" joint="r6c1_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r6c2_spin" joint="r6c2_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r6c3_spin" joint="r6c3_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r6c4_spin" joint="r6c4_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r6c5_spin" joint="r6c5_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r6c6_spin" joint="r6c6_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r6c7_spin" joint="r6c7_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r6c8_spin" joint="r6c8_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r6c9_spin" joint="r6c9_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r6c10_spin" joint="r6c10_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r6c11_spin" joint="r6c11_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r6c12_spin" joint="r6c12_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r6c13_spin" joint="r6c13_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r6c14_spin" joint="r6c14_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r6c15_spin" joint="r6c15_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r6c16_spin" joint="r6c16_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r6c17_spin" joint="r6c17_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r6c18_spin" joint="r6c18_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r6c19_spin" joint="r6c19_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r6c20_spin" joint="r6c20_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r6c21_spin" joint="r6c21_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r6c22_spin" joint="r6c22_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r6c23_spin" joint="r6c23_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r6c24_spin" joint="r6c24_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r6c25_spin" joint="r6c25_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r6c26_spin" joint="r6c26_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r6c27_spin" joint="r6c27_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r6c28_spin" joint="r6c28_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r6c29_spin" joint="r6c29_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r6c30_spin" joint="r6c30_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r6c31_spin" joint="r6c31_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r6c32_spin" joint="r6c32_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r7c0_spin" joint="r7c0_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r7c1_spin" joint="r7c1_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r7c2_spin" joint="r7c2_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r7c3_spin" joint="r7c3_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r7c4_spin" joint="r7c4_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r7c5_spin" joint="r7c5_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r7c6_spin" joint="r7c6_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r7c7_spin" joint="r7c7_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r7c8_spin" joint="r7c8_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r7c9_spin" joint="r7c9_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r7c10_spin" joint="r7c10_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r7c11_spin" joint="r7c11_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r7c12_spin" joint="r7c12_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r7c13_spin" joint="r7c13_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r7c14_spin" joint="r7c14_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r7c15_spin" joint="r7c15_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r7c16_spin" joint="r7c16_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r7c17_spin" joint="r7c17_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r7c18_spin" joint="r7c18_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r7c19_spin" joint="r7c19_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r7c20_spin" joint="r7c20_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r7c21_spin" joint="r7c21_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r7c22_spin" joint="r7c22_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r7c23_spin" joint="r7c23_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r7c24_spin" joint="r7c24_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r7c25_spin" joint="r7c25_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r7c26_spin" joint="r7c26_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r7c27_spin" joint="r7c27_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r7c28_spin" joint="r7c28_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r7c29_spin" joint="r7c29_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r7c30_spin" joint="r7c30_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r7c31_spin" joint="r7c31_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r7c32_spin" joint="r7c32_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r8c0_spin" joint="r8c0_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r8c1_spin" joint="r8c1_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r8c2_spin" joint="r8c2_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r8c3_spin" joint="r8c3_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r8c4_spin" joint="r8c4_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r8c5_spin" joint="r8c5_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r8c6_spin" joint="r8c6_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r8c7_spin" joint="r8c7_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r8c8_spin" joint="r8c8_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r8c9_spin" joint="r8c9_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r8c10_spin" joint="r8c10_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r8c11_spin" joint="r8c11_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r8c12_spin" joint="r8c12_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r8c13_spin" joint="r8c13_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r8c14_spin" joint="r8c14_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r8c15_spin" joint="r8c15_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r8c16_spin" joint="r8c16_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r8c17_spin" joint="r8c17_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r8c18_spin" joint="r8c18_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r8c19_spin" joint="r8c19_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r8c20_spin" joint="r8c20_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r8c21_spin" joint="r8c21_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r8c22_spin" joint="r8c22_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r8c23_spin" joint="r8c23_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r8c24_spin" joint="r8c24_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r8c25_spin" joint="r8c25_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r8c26_spin" joint="r8c26_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r8c27_spin" joint="r8c27_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r8c28_spin" joint="r8c28_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r8c29_spin" joint="r8c29_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r8c30_spin" joint="r8c30_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r8c31_spin" joint="r8c31_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r8c32_spin" joint="r8c32_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r9c0_spin" joint="r9c0_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r9c1_spin" joint="r9c1_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r9c2_spin" joint="r9c2_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r9c3_spin" joint="r9c3_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r9c4_spin" joint="r9c4_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r9c5_spin" joint="r9c5_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r9c6_spin" joint="r9c6_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r9c7_spin" joint="r9c7_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r9c8_spin" joint="r9c8_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r9c9_spin" joint="r9c9_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r9c10_spin" joint="r9c10_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r9c11_spin" joint="r9c11_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r9c12_spin" joint="r9c12_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r9c13_spin" joint="r9c13_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r9c14_spin" joint="r9c14_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r9c15_spin" joint="r9c15_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r9c16_spin" joint="r9c16_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r9c17_spin" joint="r9c17_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r9c18_spin" joint="r9c18_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r9c19_spin" joint="r9c19_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r9c20_spin" joint="r9c20_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r9c21_spin" joint="r9c21_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r9c22_spin" joint="r9c22_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r9c23_spin" joint="r9c23_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r9c24_spin" joint="r9c24_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r9c25_spin" joint="r9c25_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r9c26_spin" joint="r9c26_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r9c27_spin" joint="r9c27_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r9c28_spin" joint="r9c28_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r9c29_spin" joint="r9c29_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r9c30_spin" joint="r9c30_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r9c31_spin" joint="r9c31_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r9c32_spin" joint="r9c32_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r10c0_spin" joint="r10c0_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r10c1_spin" joint="r10c1_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r10c2_spin" joint="r10c2_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r10c3_spin" joint="r10c3_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r10c4_spin" joint="r10c4_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r10c5_spin" joint="r10c5_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r10c6_spin" joint="r10c6_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r10c7_spin" joint="r10c7_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r10c8_spin" joint="r10c8_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r10c9_spin" joint="r10c9_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r10c10_spin" joint="r10c10_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r10c11_spin" joint="r10c11_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r10c12_spin" joint="r10c12_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r10c13_spin" joint="r10c13_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r10c14_spin" joint="r10c14_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r10c15_spin" joint="r10c15_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r10c16_spin" joint="r10c16_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r10c17_spin" joint="r10c17_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r10c18_spin" joint="r10c18_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r10c19_spin" joint="r10c19_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r10c20_spin" joint="r10c20_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r10c21_spin" joint="r10c21_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r10c22_spin" joint="r10c22_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r10c23_spin" joint="r10c23_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r10c24_spin" joint="r10c24_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r10c25_spin" joint="r10c25_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r10c26_spin" joint="r10c26_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r10c27_spin" joint="r10c27_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r10c28_spin" joint="r10c28_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r10c29_spin" joint="r10c29_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r10c30_spin" joint="r10c30_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r10c31_spin" joint="r10c31_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r10c32_spin" joint="r10c32_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r11c0_spin" joint="r11c0_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r11c1_spin" joint="r11c1_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r11c2_spin" joint="r11c2_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r11c3_spin" joint="r11c3_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r11c4_spin" joint="r11c4_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r11c5_spin" joint="r11c5_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r11c6_spin" joint="r11c6_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r11c7_spin" joint="r11c7_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r11c8_spin" joint="r11c8_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r11c9_spin" joint="r11c9_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r11c10_spin" joint="r11c10_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r11c11_spin" joint="r11c11_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r11c12_spin" joint="r11c12_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r11c13_spin" joint="r11c13_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r11c14_spin" joint="r11c14_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r11c15_spin" joint="r11c15_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r11c16_spin" joint="r11c16_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r11c17_spin" joint="r11c17_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r11c18_spin" joint="r11c18_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r11c19_spin" joint="r11c19_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r11c20_spin" joint="r11c20_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r11c21_spin" joint="r11c21_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r11c22_spin" joint="r11c22_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r11c23_spin" joint="r11c23_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r11c24_spin" joint="r11c24_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r11c25_spin" joint="r11c25_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r11c26_spin" joint="r11c26_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r11c27_spin" joint="r11c27_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r11c28_spin" joint="r11c28_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r11c29_spin" joint="r11c29_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r11c30_spin" joint="r11c30_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r11c31_spin" joint="r11c31_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r11c32_spin" joint="r11c32_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r12c0_spin" joint="r12c0_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r12c1_spin" joint="r12c1_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r12c2_spin" joint="r12c2_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r12c3_spin" joint="r12c3_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r12c4_spin" joint="r12c4_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r12c5_spin" joint="r12c5_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r12c6_spin" joint="r12c6_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r12c7_spin" joint="r12c7_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r12c8_spin" joint="r12c8_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r12c9_spin" joint="r12c9_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r12c10_spin" joint="r12c10_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r12c11_spin" joint="r12c11_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r12c12_spin" joint="r12c12_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r12c13_spin" joint="r12c13_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r12c14_spin" joint="r12c14_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r12c15_spin" joint="r12c15_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r12c16_spin" joint="r12c16_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r12c17_spin" joint="r12c17_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r12c18_spin" joint="r12c18_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r12c19_spin" joint="r12c19_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r12c20_spin" joint="r12c20_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r12c21_spin" joint="r12c21_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r12c22_spin" joint="r12c22_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r12c23_spin" joint="r12c23_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r12c24_spin" joint="r12c24_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r12c25_spin" joint="r12c25_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r12c26_spin" joint="r12c26_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r12c27_spin" joint="r12c27_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r12c28_spin" joint="r12c28_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r12c29_spin" joint="r12c29_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r12c30_spin" joint="r12c30_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r12c31_spin" joint="r12c31_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
    <general name="r12c32_spin" joint="r12c32_spin" forcelimited="true" forcerange="-1 1" dynprm="0" gaintype="pid" input="vel" biastype="affine" gainprm="0" biasprm="0 0 -1"/>
  </actuator>
</mujoco>

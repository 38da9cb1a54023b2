<mujoco model="conveyor_4x6_all">
  <compiler angle="radian" inertiafromgeom="false"/>

  <option integrator="implicitfast" cone="elliptic">
    <flag sleep="enable"/>
  </option>

  <default>
    <default class="r0main"/>
    <default class="r1main"/>
    <default class="r2main"/>
    <default class="r3main"/>
  </default>

  <worldbody>
    <geom name="surface" size="0.3 0.2 0.002" pos="0 0 -0.002" type="box" contype="0" conaffinity="0" rgba="0.2 0.22 0.25 1"/>
    <light name="sun" pos="0 0 3" type="directional"/>
    <body name="r0c0_steer" pos="-0.25 -0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r0c0_steer" armature="0.001" damping="0.0001"/>
      <body name="r0c0_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r0c0_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c0" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c1_steer" pos="-0.15 -0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r0c1_steer" armature="0.001" damping="0.0001"/>
      <body name="r0c1_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r0c1_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c1" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c2_steer" pos="-0.05 -0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r0c2_steer" armature="0.001" damping="0.0001"/>
      <body name="r0c2_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r0c2_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c2" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c3_steer" pos="0.05 -0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r0c3_steer" armature="0.001" damping="0.0001"/>
      <body name="r0c3_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r0c3_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c3" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c4_steer" pos="0.15 -0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r0c4_steer" armature="0.001" damping="0.0001"/>
      <body name="r0c4_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r0c4_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c4" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r0c5_steer" pos="0.25 -0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r0c5_steer" armature="0.001" damping="0.0001"/>
      <body name="r0c5_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r0c5_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r0c5" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c0_steer" pos="-0.25 -0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r1c0_steer" armature="0.001" damping="0.0001"/>
      <body name="r1c0_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r1c0_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c0" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c1_steer" pos="-0.15 -0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r1c1_steer" armature="0.001" damping="0.0001"/>
      <body name="r1c1_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r1c1_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c1" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c2_steer" pos="-0.05 -0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r1c2_steer" armature="0.001" damping="0.0001"/>
      <body name="r1c2_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r1c2_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c2" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c3_steer" pos="0.05 -0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r1c3_steer" armature="0.001" damping="0.0001"/>
      <body name="r1c3_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r1c3_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c3" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c4_steer" pos="0.15 -0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r1c4_steer" armature="0.001" damping="0.0001"/>
      <body name="r1c4_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r1c4_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c4" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r1c5_steer" pos="0.25 -0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r1c5_steer" armature="0.001" damping="0.0001"/>
      <body name="r1c5_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r1c5_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r1c5" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c0_steer" pos="-0.25 0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r2c0_steer" armature="0.001" damping="0.0001"/>
      <body name="r2c0_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r2c0_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c0" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c1_steer" pos="-0.15 0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r2c1_steer" armature="0.001" damping="0.0001"/>
      <body name="r2c1_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r2c1_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c1" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c2_steer" pos="-0.05 0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r2c2_steer" armature="0.001" damping="0.0001"/>
      <body name="r2c2_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r2c2_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c2" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c3_steer" pos="0.05 0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r2c3_steer" armature="0.001" damping="0.0001"/>
      <body name="r2c3_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r2c3_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c3" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c4_steer" pos="0.15 0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r2c4_steer" armature="0.001" damping="0.0001"/>
      <body name="r2c4_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r2c4_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c4" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r2c5_steer" pos="0.25 0.05 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r2c5_steer" armature="0.001" damping="0.0001"/>
      <body name="r2c5_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r2c5_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r2c5" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c0_steer" pos="-0.25 0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r3c0_steer" armature="0.001" damping="0.0001"/>
      <body name="r3c0_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r3c0_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c0" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c1_steer" pos="-0.15 0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r3c1_steer" armature="0.001" damping="0.0001"/>
      <body name="r3c1_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r3c1_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c1" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c2_steer" pos="-0.05 0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r3c2_steer" armature="0.001" damping="0.0001"/>
      <body name="r3c2_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r3c2_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c2" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c3_steer" pos="0.05 0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r3c3_steer" armature="0.001" damping="0.0001"/>
      <body name="r3c3_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r3c3_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c3" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c4_steer" pos="0.15 0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r3c4_steer" armature="0.001" damping="0.0001"/>
      <body name="r3c4_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r3c4_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c4" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="r3c5_steer" pos="0.25 0.15 0.025" sleep="allowed">
      <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="r3c5_steer" armature="0.001" damping="0.0001"/>
      <body name="r3c5_roll">
        <inertial pos="0 0 0" mass="0.3" diaginertia="0.000136875 9.375e-05 0.000136875"/>
        <joint name="r3c5_spin" armature="0.001" damping="0.0001" axis="0 1 0"/>
        <geom name="r3c5" size="0.025 0.005" quat="0.707107 -0.707107 0 0" type="capsule" contype="0" conaffinity="0" rgba="0.55 0.57 0.6 1" mass="0"/>
      </body>
    </body>
    <body name="parcel0" pos="0 0 0.1" quat="0.850625 0 0 0.525773">
      <inertial pos="0 0 0" mass="5" diaginertia="0.00833333 0.00833333 0.00833333"/>
      <joint name="parcel0" type="free"/>
      <geom name="parcel0" size="0.05 0.05 0.05" type="box" contype="0" conaffinity="0" rgba="0.78 0.6 0.38 1" mass="0"/>
    </body>
  </worldbody>

  <contact>
    <pair geom1="r0c0" geom2="parcel0"/>
    <pair geom1="r0c1" geom2="parcel0"/>
    <pair geom1="r0c2" geom2="parcel0"/>
    <pair geom1="r0c3" geom2="parcel0"/>
    <pair geom1="r0c4" geom2="parcel0"/>
    <pair geom1="r0c5" geom2="parcel0"/>
    <pair geom1="r1c0" geom2="parcel0"/>
    <pair geom1="r1c1" geom2="parcel0"/>
    <pair geom1="r1c2" geom2="parcel0"/>
    <pair geom1="r1c3" geom2="parcel0"/>
    <pair geom1="r1c4" geom2="parcel0"/>
    <pair geom1="r1c5" geom2="parcel0"/>
    <pair geom1="r2c0" geom2="parcel0"/>
    <pair geom1="r2c1" geom2="parcel0"/>
    <pair geom1="r2c2" geom2="parcel0"/>
    <pair geom1="r2c3" geom2="parcel0"/>
    <pair geom1="r2c4" geom2="parcel0"/>
    <pair geom1="r2c5" geom2="parcel0"/>
    <pair geom1="r3c0" geom2="parcel0"/>
    <pair geom1="r3c1" geom2="parcel0"/>
    <pair geom1="r3c2" geom2="parcel0"/>
    <pair geom1="r3c3" geom2="parcel0"/>
    <pair geom1="r3c4" geom2="parcel0"/>
    <pair geom1="r3c5" geom2="parcel0"/>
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
  </actuator>
</mujoco>

"""The roller conveyor: grid layout, generated MJCF, parcels, inverse kinematics."""

"""The conveyor: grid layout, parcels, faults, the inverse kinematics, and the generated MuJoCo model."""

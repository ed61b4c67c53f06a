"""Robot layer: the UF850 description, its pinocchio + coal model and inverse kinematics."""

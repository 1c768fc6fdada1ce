"""Chapter 6: the five-link planar biped (model, dynamics, swing trajectory, inverse kinematics, control).

``FiveLinkBiped`` (model.py) evaluates the dynamics derived symbolically in derivation.py; control.py holds
the computed-torque joint tracker; printed.py compares the printed §6.2 entries with the derivation;
mujoco_model.py is the independent MuJoCo twin.
"""

from thesis_lib.robots.biped.control import ComputedTorque, JointReference
from thesis_lib.robots.biped.model import FiveLinkBiped, Obstacle, SimulationError, Touchdown, Trajectory
from thesis_lib.robots.biped.params import BipedParams

__all__ = ["BipedParams", "ComputedTorque", "FiveLinkBiped", "JointReference", "Obstacle", "SimulationError",
           "Touchdown", "Trajectory"]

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

# §6.3.1 swing-foot spline, swing-leg IK and plan -> joint references (helper H2)
from thesis_lib.robots.biped import gait, ik, spline  # noqa: E402
from thesis_lib.robots.biped.gait import PlanReference, StepReference, plan_reference, step_reference  # noqa: E402
from thesis_lib.robots.biped.ik import swing_leg_ik  # noqa: E402
from thesis_lib.robots.biped.spline import SwingPath, natural_cubic_spline_thesis, swing_spline  # noqa: E402

__all__ += ["gait", "ik", "spline", "PlanReference", "StepReference", "plan_reference", "step_reference",
            "swing_leg_ik", "SwingPath", "natural_cubic_spline_thesis", "swing_spline"]

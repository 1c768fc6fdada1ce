"""Chapter 6: the five-link planar biped (model, dynamics, swing trajectory, inverse kinematics, control)."""

from thesis_lib.robots.biped.params import BipedParams

__all__ = ["BipedParams"]

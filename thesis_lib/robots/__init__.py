"""Robot models used in the thesis.

- :mod:`thesis_lib.robots.arm` — the 5-link planar arm of §4.6 (forward kinematics eq 4.48, Jacobian
  eqs 4.50–4.52, Denavit–Hartenberg table 4.2, resolved-rate inverse kinematics eq 4.44 and the circular
  reference trajectory eq 4.53).
- :mod:`thesis_lib.robots.arm_control` — the learned inverse-kinematics controller of Fig 4.11
  (eqs 4.45–4.47) wrapping :class:`thesis_lib.cmac.AlbusCMAC` or :class:`thesis_lib.cmac.HCFCMAC`.

Sub-modules are imported explicitly (``from thesis_lib.robots import arm``) so that importing the
package stays cheap and independent of the other robot models.
"""

# Physical parameters of the five-link planar biped used for Chapter 6. The thesis gives none (inventory C16);
# we use the RABBIT prototype: Chevallereau et al., "RABBIT: a testbed for advanced control theory",
# IEEE Control Systems Magazine 23(5), 2003, as tabulated in Westervelt, Grizzle, Chevallereau, Choi & Morris,
# "Feedback Control of Dynamic Bipedal Robot Locomotion", CRC Press 2007 (Table of RABBIT's parameters).
# Symbols follow the thesis (Fig 6.2, eqs 6.4-6.8): m0 torso, m1 thigh, m2 shank; r0 torso COM above the hip,
# r1 thigh COM below the hip, r2 shank COM below the knee; l1 thigh, l2 shank; I_* about the link COM.
source: "RABBIT (Chevallereau et al. 2003; Westervelt et al. 2007)"
m0: 12.0     # kg, torso
m1: 6.8      # kg, thigh (femur)
m2: 3.2      # kg, shank (tibia)
l0: 0.625    # m, torso length (drawing only; the dynamics need r0)
l1: 0.4      # m, thigh
l2: 0.4      # m, shank
r0: 0.24     # m, torso COM above the hip
r1: 0.11     # m, thigh COM below the hip
r2: 0.24     # m, shank COM below the knee
I0: 1.33     # kg m^2, torso about its COM
I1: 0.47     # kg m^2, thigh about its COM
I2: 0.20     # kg m^2, shank about its COM
g: 9.81      # m/s^2

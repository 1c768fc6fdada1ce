# Chapter 6 errata (schema: docs/CONTRACT.md). Transcribed from the inventory §2 "Chapter 6" and §0 (C17-C19),
# with the printed fragment checked against the thesis text. Entries for eqs 6.1-6.79 and Figs 6.1-6.4 are settled
# by code: "confirmed" / "rejected" / "not checkable" with `checked_in` naming the test (tests/test_biped_*.py);
# the printed entries are in data/equations/ch06_printed.yaml. "proposed:" marks a reading not yet checked by code.
- where: eq 6.2
  printed: y_e = y0 − r0 cosθ3 + l1 cosθ4 + l2 cosθ5
  problem: '''+cos'' places the swing foot above the hip (with the leg hanging straight it is l1 + l2 above it); the
    velocity 6.3, the link-E centre 6.8 and the energy 6.34 all use the ''−cos'' chain (inventory C18)'
  choice: 'confirmed: y_e = y0 − r0 cosθ3 − l1 cosθ4 − l2 cosθ5; the library''s swing-foot position comes from the derived
    chain (derivation.points)'
  checked_in: tests/test_biped_printed.py::test_eq6_2_swing_foot
- where: eq 6.3
  printed: v_e = [−r0 cosθ3; r0 sinθ3]θ̇3 + [l1 cosθ4; l1 sinθ4]θ̇4 + [l2 cosθ5; l2 sinθ5]θ̇5
  problem: the y-part is the derivative of the '−cos' form, not of 6.2 as printed; with no θ̇1, θ̇2 (or ẋ0, ẏ0) terms
    it is the swing-foot velocity of the fixed-trunk model, not of the pinned-foot one (C19)
  choice: 'confirmed: 6.3 equals the time derivative of the corrected 6.2 in the fixed-trunk model; the library differentiates
    positions symbolically (pinned model)'
  checked_in: tests/test_biped_printed.py::test_eq6_3_swing_foot_velocity
- where: eq 6.7
  printed: y_D = y0 − r0 cosθ3 + r1 cosθ4
  problem: with '+r1 cosθ4' the point (x_D, y_D) is not on the swing thigh (it lies above the hip for θ4 = 0); it contradicts
    the velocity 6.13 and the potential energy 6.32 ('−r1 cosθ4') and the pattern of link E (6.8)
  choice: 'confirmed: y_D = y0 − r0 cosθ3 − r1 cosθ4 (on the thigh, r1 below the hip); the misprint is kept as a third
    derivation (''fixed_trunk_printed_6_7'') to trace the entries that follow it (see eq 6.31)'
  checked_in: tests/test_biped_printed.py::test_eq6_7_thigh_com
- where: eq 6.9
  printed: cm_y = (−0.02)/(m0 + 2m1 + 2m2)
  problem: 'garbled fraction: the numerator m0 y_C + m1 y_B + m1 y_D + m2 y_A + m2 y_E is printed on the line above and
    ''−0.02'' stands where the fraction bar should be'
  choice: 'confirmed: cm_y = (m0 y_C + m1 y_B + m1 y_D + m2 y_A + m2 y_E)/(m0 + 2m1 + 2m2), mirroring cm_x; with this
    reading the total potential energy equals (m0 + 2m1 + 2m2) g cm_y'
  checked_in: tests/test_biped_printed.py::test_eq6_9_centre_of_mass
- where: eqs 6.12 and 6.15
  printed: V_C = [0; 0] and ẋ_a = ẏ_a = 0
  problem: fixing both the trunk centre (6.12) and the stance foot (6.15) over-constrains the chain; the link velocities
    6.10-6.14 omit ẋ0, ẏ0 and K_C is purely rotational (inventory C19)
  choice: 'confirmed by derivation: of the 77 nonzero printed entries of 6.36-6.79, 58 equal the fixed-trunk derivation
    (torso COM fixed, torso rotating about it) and 65 the fixed-trunk one with y_D as printed in 6.7, but only 13 the
    pinned-stance-foot derivation (e.g. a33 = I_C + 2(m1 + m2) r0² only holds with the trunk fixed; pinned: I_C + m0
    r0²). The printed equations describe the fixed-trunk model; the library simulates the pinned-foot model 6.15 claims
    and keeps the fixed-trunk one for the comparison'
  checked_in: tests/test_biped_printed.py::test_eqs6_12_6_15_model
- where: eq 6.13
  printed: 'V_D y-part: + r1 sinθ4 θ̇4'
  problem: differentiating y_D as printed in 6.7 gives −r1 sinθ4 θ̇4; the printed +r1 sinθ4 belongs to the '−r1 cosθ4'
    position used by 6.32 and by link E (6.8/6.14)
  choice: 'confirmed: 6.13 is the derivative of the corrected 6.7 (not of the printed one); kept as printed'
  checked_in: tests/test_biped_printed.py::test_eq6_13_thigh_velocity
- where: eqs 6.21-6.22
  printed: T_i = ∂/∂t(∂L/∂θ̇_i) − ∂L/∂θ_i; 'θt' in a denominator of 6.22
  problem: the Euler-Lagrange equation needs the total derivative d/dt, not a partial one (∂L/∂θ̇ has no explicit time
    dependence, so the partial derivative would vanish); 6.22 carries a stray 'θt' (typesetting)
  choice: 'confirmed: d/dt(∂L/∂θ̇_i) − ∂L/∂θ_i = T_i; with the total derivative the Lagrangian reproduces M θ̈ + C θ̇
    + G of the derivation'
  checked_in: tests/test_biped_printed.py::test_eq6_21_euler_lagrange_total_derivative
- where: eq 6.31
  printed: K_D = … − m1 r0 r1 cos(θ3 − θ4) θ̇3 θ̇4
  problem: 'the cross term follows the printed 6.7; with the corrected link-D position it is −m1 r0 r1 cos(θ3 + θ4)θ̇3θ̇4.
    The same m1 term propagates: a34, a43 (6.39), b34, b43 (6.44), D_q(3, 3), D_q(3, 4), D_q(4, 3) (6.66-6.67, 6.72)
    and h_q(3, 3), h_q(4, 3) (6.76-6.77) all equal the derivation with 6.7 as printed, whereas the gravity entry c4 (6.46)
    follows the corrected 6.7'
  choice: 'confirmed: −m1 r0 r1 cos(θ3 + θ4) in K_D, so a34 = a43 = −r0 (m1 r1 + m2 l1) cos(θ3 + θ4) and b34 = b43 =
    r0 (m1 r1 + m2 l1) sin(θ3 + θ4); the comparison table marks the printed entries ''belongs to a different model: fixed
    trunk with y_D as printed in 6.7'''
  checked_in: tests/test_biped_printed.py::test_eq6_31_kd_cross_term
- where: eq 6.32
  printed: P_D = m1 g (y0 − r0 cosθ3 − r1 cosθ4)
  problem: uses '−r1 cosθ4', disagreeing with the printed position 6.7 ('+r1 cosθ4') but agreeing with 6.13 and the link-E
    pattern
  choice: 'confirmed: 6.32 equals m1 g y_D with the corrected 6.7; kept as printed'
  checked_in: tests/test_biped_printed.py::test_eq6_32_pd
- where: eq 6.36
  printed: a13 = m2 r0 r1 cos(θ1 − θ3)
  problem: link A (shank) has its centre at r2 from the knee; no derivation gives r1 here. b13, b31 (6.41, 6.43) and
    D_q(1, 3) (6.64) use r2. Integrating the printed system with this a13 loses energy conservation (the kinetic term
    no longer matches B); with r2 it conserves energy
  choice: 'confirmed: a13 = a31 = m2 r0 r2 cos(θ1 − θ3) (fixed-trunk model; in the pinned model the entry is l2 m0 r0
    cos(θ1 − θ3))'
  checked_in: tests/test_biped_printed.py::test_a13
- where: eq 6.37
  printed: equation number printed twice
  problem: duplicate equation number (typesetting only)
  choice: 'not checkable: numbering only; the entries a21-a25 themselves equal the fixed-trunk derivation'
  checked_in: tests/test_biped_printed.py::test_block_verdicts
- where: eq 6.38
  printed: a33 = 2m2 r0² + 2m1 r0² + I_C (number printed three times; a31, a35 absent)
  problem: a31 and a35 are missing
  choice: 'confirmed: a33 equals the fixed-trunk derivation; a31 = a13 (with r2, see eq 6.36) and a35 = a53 = −m2 r0
    r2 cos(θ3 + θ5) by the derivation; the printed-system run fills them by symmetry'
  checked_in: tests/test_biped_printed.py::test_eq6_38
- where: eq 6.39
  printed: a44 = m2 r1² + m2 l1² + I_D (a41, a42, a45 absent)
  problem: the swing thigh (link D) has mass m1, so the r1² term carries m1; no derivation gives m2 r1². a41, a42, a45
    are missing
  choice: 'confirmed: a44 = I_D + m1 r1² + m2 l1² (the same in the fixed-trunk and pinned models; 6.67 prints it right);
    a41 = a42 = 0, a45 = m2 l1 r2 cos(θ4 − θ5) by the derivation. a34 is treated under eq 6.31'
  checked_in: tests/test_biped_printed.py::test_a44
- where: eq 6.41
  printed: block b11…b15 without an equation number
  problem: the number 6.41 is missing from the text (gap in the numbering)
  choice: 'not checkable: numbering only; refer to it as 6.41. Its entries b11-b15 equal the fixed-trunk derivation'
  checked_in: tests/test_biped_printed.py::test_block_verdicts
- where: eq 6.43
  printed: b33 line printed twice; b35 absent
  problem: duplicated b33 and missing b35
  choice: 'confirmed: b35 = ∂a35/∂θ5 = m2 r0 r2 sin(θ3 + θ5) by the derivation (b_ij = ∂M_ij/∂θ_j for absolute angles)'
  checked_in: tests/test_biped_printed.py::test_eq6_43_6_45
- where: eq 6.45
  printed: b51, b52, b53 only
  problem: b54 and b55 are missing (and b41, b42, b45 of 6.44)
  choice: 'confirmed: b54 = −m2 r2 l1 sin(θ4 − θ5), b55 = 0, b41 = b42 = 0, b45 = m2 r2 l1 sin(θ4 − θ5) by the derivation'
  checked_in: tests/test_biped_printed.py::test_eq6_43_6_45
- where: eq 6.55
  printed: A_2j = −a_1j − a_2j, but h_q2 = b1, G_q2 = c1
  problem: the same row combination must apply to all three terms (row 2 of Tᵀ is (−1, −1, 0, 0, 0)); 6.79 itself uses
    −c1 − c2 for G_q(2)
  choice: 'confirmed: h_q2 = −b1 − b2, G_q2 = −c1 − c2'
  checked_in: tests/test_biped_printed.py::test_eq6_55_row_two
- where: eq 6.68
  printed: D_q(5, 5) = −m2 r2² − I_E
  problem: D_q(5, 5) = e5ᵀ Tᵀ M T e5 = M55 = m2 r2² + I_E > 0; with the printed sign the inertia matrix has a negative
    diagonal entry and is indefinite at every sampled state. The prose also cites '(6.68)' for the angle relation, which
    is 6.48
  choice: 'confirmed: D_q(5, 5) = +(m2 r2² + I_E)'
  checked_in: tests/test_biped_printed.py::test_Dq55
- where: eq 6.70
  printed: D_q(2, 2) in relative angles
  problem: compared with 6.65 (which is right), the 2 m2 r2 l1 cosγ_L term is lost and the sign of (m2 r2² + I_A) is
    flipped
  choice: 'confirmed: D_q(2, 2) = m2 r2² + I_A + 2 m2 r2 l1 cosγ_L + m2 l1² + m1 r1² + I_B (fixed trunk)'
  checked_in: tests/test_biped_printed.py::test_eq6_70
- where: eq 6.71
  printed: D_q(3, 3) … (no 'D_q(3, 4) =' label)
  problem: the label of D_q(3, 4) is missing, so its terms run into D_q(3, 3) and part of both is lost
  choice: 'confirmed: D_q(3, 3) as printed in 6.71 matches no derivation and D_q(3, 4) is missing; use D_q = Tᵀ M T (the
    θ forms 6.66 differ from it only by the 6.7 term of eq 6.31)'
  checked_in: tests/test_biped_printed.py::test_eq6_71
- where: eq 6.73
  printed: D_q(5, 5) = −m2 r2² − l_E
  problem: same sign error as 6.68 ('l_E' stands for I_E)
  choice: 'confirmed: D_q(5, 5) = +(m2 r2² + I_E)'
  checked_in: tests/test_biped_printed.py::test_Dq55
- where: eqs 6.74-6.78
  printed: h_q rows obtained by the same linear column map as D_q (e.g. h_q(1, 2) = −b12)
  problem: 'the velocity term is quadratic in the velocities: Tᵀ B (T q̇)² is not (Tᵀ B T) q̇² (cross products q̇_i q̇_j
    appear; the relative error reaches 3 at random states), so the form h_q q̇² of 6.62 is wrong; even as entries of
    Tᵀ B T, h_q(3, 1), h_q(3, 2), h_q(3, 4), h_q(3, 5) are wrong and h_q(3, 3), h_q(4, 3) follow the misprinted 6.7'
  choice: 'confirmed: the library computes h_q = Tᵀ C(θ, θ̇) θ̇ with θ = T q, θ̇ = T q̇ (FiveLinkBiped.bias_relative)
    instead of transcribing 6.74-6.78'
  checked_in: tests/test_biped_printed.py::test_eqs6_74_6_78
- where: eq 6.79
  printed: G_q(5) = m2 g r2 sin(β_R − φ − γ_R)
  problem: since G_q5 = −c5 (6.61), the sign is wrong; G_q(1…4) agree with the derivation
  choice: 'confirmed: G_q(5) = −m2 g r2 sin(β_R − φ − γ_R)'
  checked_in: tests/test_biped_printed.py::test_eq6_79
- where: eq 6.81 vs 6.82
  printed: S_i(x) = a_i x³ + b_i x² + c_i x + d_i
  problem: 6.82 uses the local form S_i(x) = a_i + b_i(x − x_i) + c_i(x − x_i)² + d_i(x − x_i)³ (a_i = y_i, d_i
    the cubic coefficient), which contradicts 6.81
  choice: 'proposed: use the local form implied by 6.82; check against scipy.interpolate.CubicSpline(bc_type=''natural'')
    (pending: chapter 6 not yet reproduced)'
  checked_in: ch06_biped_control.ipynb
- where: eq 6.82
  printed: b_i = −(h_i/6)[…] − (h_i/3) z_i + (y_{i+1} − y_i)/h_i
  problem: 'the first term has lost its factor: it should be −(h_i/6) z_{i+1}'
  choice: 'proposed: b_i = −(h_i/6) z_{i+1} − (h_i/3) z_i + (y_{i+1} − y_i)/h_i (pending: chapter 6 not yet reproduced)'
  checked_in: ch06_biped_control.ipynb
- where: eq 6.84
  printed: u_1 = 2(h_0 − h_1)
  problem: the natural-spline tridiagonal diagonal is 2(h_0 + h_1); here b_i also means the slope (y_{i+1} − y_i)/h_i,
    clashing with the b_i of 6.82
  choice: 'proposed: u_1 = 2(h_0 + h_1), v_1 = 6(s_1 − s_0) with s_i the secant slopes (pending: chapter 6 not yet
    reproduced)'
  checked_in: ch06_biped_control.ipynb
- where: eq 6.90
  printed: a² + b² = 1
  problem: a and b are the components of the knee-to-foot vector, so the right side must be the squared shank length
    l2²; with l2², eq 6.92 follows exactly
  choice: 'proposed: a² + b² = l2² (pending: chapter 6 not yet reproduced)'
  checked_in: ch06_biped_control.ipynb
- where: eq 6.91
  printed: θ2 = atg(√(A² + B² − C²)/C) ∓ atg(A/B)
  problem: the solutions of A sinθ2 + B cosθ2 = C are θ2 = atg(A/B) ± atg(√(A² + B² − C²)/C); the printed '−' branch
    is the negative of a true solution, so 6.91 disagrees with the branch table 6.101/6.102
  choice: 'proposed: solve with atan2 and select the branch of 6.102; verify by forward kinematics (pending: chapter
    6 not yet reproduced)'
  checked_in: ch06_biped_control.ipynb
- where: eq 6.93
  printed: θ1 = atg(√(A1² + B1² + C1²)/C1) ∓ atg(A1/B1)  (case 'C = 0')
  problem: '''+C1²'' under the root should be ''−C1²'', and why C = 0 yields an equation for θ1 is not explained'
  choice: 'pending: chapter 6 not yet reproduced'
  checked_in: ch06_biped_control.ipynb
- where: eq 6.94
  printed: C1 = 2l1² + 2l1 l2 + P3x² + P3y² (unbalanced parenthesis)
  problem: 'typesetting: unbalanced parenthesis; the derivation of A1, B1, C1 is not shown'
  choice: 'pending: chapter 6 not yet reproduced'
  checked_in: ch06_biped_control.ipynb
- where: eq 6.96
  printed: l2 sin(θ2 + θ3) = b
  problem: treats θ3 as the knee angle relative to the thigh, whereas the text defines θ3 as the shank angle (inventory
    C17)
  choice: 'proposed: state one convention (relative knee angle) and use it in 6.96-6.102 (pending: chapter 6 not
    yet reproduced)'
  checked_in: ch06_biped_control.ipynb
- where: eq 6.98
  printed: θ3 = atg(√(F² + G² − H²)/H) ∓ atg(F/G)
  problem: same branch/sign problem as 6.91; correct form atg(F/G) ± atg(√(F² + G² − H²)/H)
  choice: 'proposed: atan2 with the 6.102 branch (pending: chapter 6 not yet reproduced)'
  checked_in: ch06_biped_control.ipynb
- where: eq 6.101
  printed: numbered only in the prose ('this equation number is 6.101')
  problem: 'gap in the equation numbering: the table of the four (θ2, θ3) sign combinations carries no printed number'
  choice: no change needed
  checked_in: ch06_biped_control.ipynb
- where: Fig 6.4 / eq 6.49
  printed: M = [M_L1, M_R1, M_φ, M_R2, M_L2] vs q = [γ_L, β_L, φ, β_R, γ_R]
  problem: the left/right order of the torque vector does not match the order of the coordinates
  choice: 'not checkable (naming only): the labels M_L1 … M_L2 do not say which joint each is; we index the torques like
    q (M_qj conjugate to q_j, M_q = Tᵀ T_θ as 6.50-6.51 state): M_q1 stance knee (γ_L), M_q2 stance hip (β_L), M_q3 the
    whole body about the stance foot (φ), M_q4 swing hip (β_R), M_q5 swing knee (γ_R); drawn so in Fig 6.4'
  checked_in: tests/test_biped_printed.py::test_eq6_51_torque_map
- where: symbols θ1…θ5 (Figs 6.1, 6.2, §6.3.1.2.1)
  printed: θ1 = ankle, θ2 = knee, θ3 = hip (Fig 6.1); θ_i absolute link angles with θ3 = trunk (Fig 6.2); θ1 stance
    leg, θ2 swing thigh, θ3 swing shank (§6.3.1.2.1)
  problem: the same symbols carry three different meanings in one chapter (inventory C17)
  choice: 'pending: chapter 6 not yet reproduced'
  checked_in: ch06_biped_control.ipynb
- where: link labels A-E (§6.2.1)
  printed: A = shank, B = thigh, C = upper body, D/E = 'thigh and shank of stance leg'
  problem: eqs 6.4/6.5 build A and B from θ1, θ2 (the stance chain of 6.1) and D/E from θ4, θ5 (the swing chain of 6.2),
    so D/E are the swing leg (inventory C18)
  choice: 'confirmed: A, B are the stance shank and thigh (θ1, θ2), C the torso, D, E the swing thigh and shank (θ4,
    θ5); used so in the derivation and Fig 6.2'
  checked_in: tests/test_biped_printed.py::test_link_labels

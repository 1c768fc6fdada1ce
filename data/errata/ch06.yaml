# Chapter 6 errata (schema: docs/CONTRACT.md). Transcribed from the inventory §2 "Chapter 6" and §0 (C17-C19),
# with the printed fragment checked against the thesis text. `choice` says "pending" until the chapter-6 notebook
# has re-derived the equation; "proposed:" gives the reading we expect to adopt (to be confirmed by the SymPy check).
- where: eq 6.2
  printed: y_e = y0 − r0 cosθ3 + l1 cosθ4 + l2 cosθ5
  problem: '''+cos'' places the swing foot above the hip; the velocity 6.3, the link-E centre 6.8 and the energy
    6.34 all use the ''−cos'' chain (inventory C18)'
  choice: 'proposed: y_e = y0 − r0 cosθ3 − l1 cosθ4 − l2 cosθ5, consistent with 6.3/6.8/6.34 (pending: chapter 6
    not yet reproduced)'
  checked_in: ch06_biped_model.ipynb
- where: eq 6.3
  printed: v_e = [−r0 cosθ3; r0 sinθ3]θ̇3 + [l1 cosθ4; l1 sinθ4]θ̇4 + [l2 cosθ5; l2 sinθ5]θ̇5
  problem: the y-part is the derivative of the '−cos' form, not of 6.2 as printed; the trunk velocity (ẋ0, ẏ0) is
    omitted (C19)
  choice: 'proposed: obtain the swing-foot velocity by differentiating the corrected 6.2 symbolically (pending:
    chapter 6 not yet reproduced)'
  checked_in: ch06_biped_model.ipynb
- where: eq 6.7
  printed: y_D = y0 − r0 cosθ3 + r1 cosθ4
  problem: '''+r1 cosθ4'' contradicts the velocity 6.13 and the potential energy 6.32 (''−r1 cosθ4''); the link-D
    centre of mass should lie below the hip like link E (6.8)'
  choice: 'proposed: y_D = y0 − r0 cosθ3 − r1 cosθ4 (pending: chapter 6 not yet reproduced)'
  checked_in: ch06_biped_model.ipynb
- where: eq 6.9
  printed: cm_y = (−0.02)/(m0 + 2m1 + 2m2)
  problem: 'garbled fraction: the numerator m0 y_C + m1 y_B + m1 y_D + m2 y_A + m2 y_E is printed on the line above
    and ''−0.02'' stands where the fraction bar should be'
  choice: 'proposed: cm_y = (m0 y_C + m1 y_B + m1 y_D + m2 y_A + m2 y_E)/(m0 + 2m1 + 2m2), mirroring cm_x (pending:
    chapter 6 not yet reproduced)'
  checked_in: ch06_biped_model.ipynb
- where: eqs 6.12 and 6.15
  printed: V_C = [0; 0] and ẋ_a = ẏ_a = 0
  problem: fixing both the trunk centre (6.12) and the stance foot (6.15) over-constrains the chain; the link velocities
    6.10-6.14 omit ẋ0, ẏ0 and K_C is purely rotational, so the derived model is a hip-anchored (fixed-trunk) model
    (inventory C19)
  choice: 'pending: chapter 6 not yet reproduced'
  checked_in: ch06_biped_model.ipynb
- where: eq 6.13
  printed: 'V_D y-part: + r1 sinθ4 θ̇4'
  problem: differentiating y_D as printed in 6.7 gives −r1 sinθ4 θ̇4; the printed +r1 sinθ4 belongs to the '−r1
    cosθ4' position used by 6.32 and by link E (6.8/6.14), so 6.13 agrees with the corrected 6.7, not the printed
    one
  choice: 'proposed: keep 6.13 (consistent with the corrected 6.7); derive all link velocities from positions with
    SymPy (pending: chapter 6 not yet reproduced)'
  checked_in: ch06_biped_model.ipynb
- where: eqs 6.21-6.22
  printed: T_i = ∂/∂t(∂L/∂θ̇_i) − ∂L/∂θ_i; 'θt' in a denominator of 6.22
  problem: the Euler-Lagrange equation needs the total derivative d/dt, not a partial one; 6.22 carries a stray
    'θt' (minor typesetting)
  choice: 'proposed: read as d/dt(∂L/∂θ̇_i) − ∂L/∂θ_i = T_i (pending: chapter 6 not yet reproduced)'
  checked_in: ch06_biped_model.ipynb
- where: eq 6.31
  printed: K_D = … − m1 r0 r1 cos(θ3 − θ4) θ̇3 θ̇4
  problem: the cross term follows the printed 6.7; with the corrected link-D position ('−r1 cosθ4', as 6.13/6.32
    and link E) it becomes −m1 r0 r1 cos(θ3 + θ4)θ̇3θ̇4; the same m1 term propagates into a34 (6.39) and b34 (6.44)
  choice: 'proposed: −m1 r0 r1 cos(θ3 + θ4) in K_D, a34 and b34, confirmed by deriving the energies symbolically
    (pending: chapter 6 not yet reproduced)'
  checked_in: ch06_biped_model.ipynb
- where: eq 6.32
  printed: P_D = m1 g (y0 − r0 cosθ3 − r1 cosθ4)
  problem: uses '−r1 cosθ4', disagreeing with the printed position 6.7 ('+r1 cosθ4') but agreeing with 6.13 and
    the link-E pattern
  choice: 'proposed: keep 6.32 (consistent with the corrected 6.7) (pending: chapter 6 not yet reproduced)'
  checked_in: ch06_biped_model.ipynb
- where: eq 6.36
  printed: a13 = m2 r0 r1 cos(θ1 − θ3)
  problem: link A (shank) has its centre at distance r2 from the ankle; the term should be m2 r0 r2 cos(θ1 − θ3),
    as 6.64 uses; our SymPy derivation of the inertia matrix from the kinetic energy (corrected 6.7, fixed trunk)
    gives a13 = m2 r0 r2 cos(θ1 − θ3).
  choice: 'proposed: a13 = m2 r0 r2 cos(θ1 − θ3); build the inertia matrix symbolically from the energies and compare
    (pending: chapter 6 not yet reproduced)'
  checked_in: ch06_biped_model.ipynb
- where: eq 6.37
  printed: equation number printed twice
  problem: duplicate equation number (typesetting only)
  choice: no change needed
  checked_in: ch06_biped_model.ipynb
- where: eq 6.38
  printed: a33 = 2m2 r0² + 2m1 r0² + I_C (number printed three times; a31, a35 absent)
  problem: a31 and a35 are missing; by symmetry a31 = a13 and a35 = a53 = −m2 r0 r2 cos(θ3 + θ5); our SymPy derivation
    gives a33 = I_C + 2(m1 + m2) r0², as printed, and a35 = −m2 r0 r2 cos(θ3 + θ5).
  choice: 'pending: chapter 6 not yet reproduced'
  checked_in: ch06_biped_model.ipynb
- where: eq 6.39
  printed: a44 = m2 r1² + m2 l1² + I_D (a41, a42, a45 absent)
  problem: the thigh of link D has mass m1, so a44 should be m1 r1² + m2 l1² + I_D (6.67 confirms); a41, a42, a45
    are missing; our SymPy derivation gives a44 = I_D + m1 r1² + m2 l1² and a34 = −r0 (m1 r1 + m2 l1) cos(θ3 + θ4).
  choice: 'proposed: a44 = m1 r1² + m2 l1² + I_D; fill missing entries from the symmetric matrix derived symbolically
    (pending: chapter 6 not yet reproduced)'
  checked_in: ch06_biped_model.ipynb
- where: eq 6.41
  printed: block b11…b15 without an equation number
  problem: the number 6.41 is missing from the text (gap in the numbering)
  choice: no change needed; refer to it as 6.41
  checked_in: ch06_biped_model.ipynb
- where: eq 6.43
  printed: b33 line printed twice; b35 absent
  problem: duplicated b33 and missing b35 (= m2 r0 r2 sin(θ3 + θ5) by the pattern of 6.45)
  choice: 'pending: chapter 6 not yet reproduced'
  checked_in: ch06_biped_model.ipynb
- where: eq 6.45
  printed: b51, b52, b53 only
  problem: b54 (= −m2 r2 l1 sin(θ4 − θ5)) and b55 are missing
  choice: 'pending: chapter 6 not yet reproduced'
  checked_in: ch06_biped_model.ipynb
- where: eq 6.55
  printed: A_2j = −a_1j − a_2j, but h_q2 = b1, G_q2 = c1
  problem: 'the same row combination must apply to all three terms: h_q2 = −b1 − b2 and G_q2 = −c1 − c2 (6.79 itself
    uses −c1 − c2 for G_q(2))'
  choice: 'proposed: h_q2 = −b1 − b2, G_q2 = −c1 − c2 (pending: chapter 6 not yet reproduced)'
  checked_in: ch06_biped_model.ipynb
- where: eq 6.68
  printed: D_q(5, 5) = −m2 r2² − I_E
  problem: 'a diagonal entry of an inertia matrix must be positive: D_q(5, 5) = m2 r2² + I_E; the prose also cites
    ''(6.68)'' for the angle relation, which is 6.48'
  choice: 'proposed: D_q(5, 5) = +(m2 r2² + I_E); check positive-definiteness numerically (pending: chapter 6 not
    yet reproduced)'
  checked_in: ch06_biped_model.ipynb
- where: eq 6.70
  printed: D_q(2, 2) in relative angles
  problem: compared with 6.65, the 2 m2 r2 l1 cosγ_L term is lost and the sign of (m2 r2² + I_A) is flipped
  choice: 'pending: chapter 6 not yet reproduced'
  checked_in: ch06_biped_model.ipynb
- where: eq 6.71
  printed: D_q(3, 3) … (no 'D_q(3, 4) =' label)
  problem: the label of D_q(3, 4) is missing, so its terms run into D_q(3, 3) and part of them is lost
  choice: 'pending: chapter 6 not yet reproduced'
  checked_in: ch06_biped_model.ipynb
- where: eq 6.73
  printed: D_q(5, 5) = −m2 r2² − l_E
  problem: same sign error as 6.68 ('l_E' stands for I_E)
  choice: 'proposed: D_q(5, 5) = +(m2 r2² + I_E) (pending: chapter 6 not yet reproduced)'
  checked_in: ch06_biped_model.ipynb
- where: eqs 6.74-6.78
  printed: h_q rows obtained by the same linear column map as D_q (e.g. h_q(1, 2) = −b12)
  problem: 'the velocity term B(θ)θ̇² is quadratic in the velocities: mapping it column-wise like the inertia term
    is wrong (cross products q̇_i q̇_j appear and the squared factors do not change sign), and h_q(3, 3) lacks left-leg
    terms'
  choice: 'proposed: rederive the Coriolis/centrifugal term in relative coordinates symbolically instead of transcribing
    6.74-6.78 (pending: chapter 6 not yet reproduced)'
  checked_in: ch06_biped_model.ipynb
- where: eq 6.79
  printed: G_q(5) in relative angles
  problem: since G_q5 = −c5 (6.61), G_q(5) should be −m2 g r2 sin(β_R − φ − γ_R); G_q(1…4) are consistent
  choice: 'proposed: G_q(5) = −m2 g r2 sin(β_R − φ − γ_R) (pending: chapter 6 not yet reproduced)'
  checked_in: ch06_biped_model.ipynb
- where: eq 6.81 vs 6.82
  printed: S_i(x) = a_i x³ + b_i x² + c_i x + d_i
  problem: 6.82 uses the local form S_i(x) = a_i + b_i(x − x_i) + c_i(x − x_i)² + d_i(x − x_i)³ (a_i = y_i, d_i
    the cubic coefficient), which contradicts 6.81
  choice: 'proposed: use the local form implied by 6.82; check against scipy.interpolate.CubicSpline(bc_type=''natural'')
    (pending: chapter 6 not yet reproduced)'
  checked_in: ch06_biped_model.ipynb
- where: eq 6.82
  printed: b_i = −(h_i/6)[…] − (h_i/3) z_i + (y_{i+1} − y_i)/h_i
  problem: 'the first term has lost its factor: it should be −(h_i/6) z_{i+1}'
  choice: 'proposed: b_i = −(h_i/6) z_{i+1} − (h_i/3) z_i + (y_{i+1} − y_i)/h_i (pending: chapter 6 not yet reproduced)'
  checked_in: ch06_biped_model.ipynb
- where: eq 6.84
  printed: u_1 = 2(h_0 − h_1)
  problem: the natural-spline tridiagonal diagonal is 2(h_0 + h_1); here b_i also means the slope (y_{i+1} − y_i)/h_i,
    clashing with the b_i of 6.82
  choice: 'proposed: u_1 = 2(h_0 + h_1), v_1 = 6(s_1 − s_0) with s_i the secant slopes (pending: chapter 6 not yet
    reproduced)'
  checked_in: ch06_biped_model.ipynb
- where: eq 6.90
  printed: a² + b² = 1
  problem: a and b are the components of the knee-to-foot vector, so the right side must be the squared shank length
    l2²; with l2², eq 6.92 follows exactly
  choice: 'proposed: a² + b² = l2² (pending: chapter 6 not yet reproduced)'
  checked_in: ch06_biped_model.ipynb
- where: eq 6.91
  printed: θ2 = atg(√(A² + B² − C²)/C) ∓ atg(A/B)
  problem: the solutions of A sinθ2 + B cosθ2 = C are θ2 = atg(A/B) ± atg(√(A² + B² − C²)/C); the printed '−' branch
    is the negative of a true solution, so 6.91 disagrees with the branch table 6.101/6.102
  choice: 'proposed: solve with atan2 and select the branch of 6.102; verify by forward kinematics (pending: chapter
    6 not yet reproduced)'
  checked_in: ch06_biped_model.ipynb
- where: eq 6.93
  printed: θ1 = atg(√(A1² + B1² + C1²)/C1) ∓ atg(A1/B1)  (case 'C = 0')
  problem: '''+C1²'' under the root should be ''−C1²'', and why C = 0 yields an equation for θ1 is not explained'
  choice: 'pending: chapter 6 not yet reproduced'
  checked_in: ch06_biped_model.ipynb
- where: eq 6.94
  printed: C1 = 2l1² + 2l1 l2 + P3x² + P3y² (unbalanced parenthesis)
  problem: 'typesetting: unbalanced parenthesis; the derivation of A1, B1, C1 is not shown'
  choice: 'pending: chapter 6 not yet reproduced'
  checked_in: ch06_biped_model.ipynb
- where: eq 6.96
  printed: l2 sin(θ2 + θ3) = b
  problem: treats θ3 as the knee angle relative to the thigh, whereas the text defines θ3 as the shank angle (inventory
    C17)
  choice: 'proposed: state one convention (relative knee angle) and use it in 6.96-6.102 (pending: chapter 6 not
    yet reproduced)'
  checked_in: ch06_biped_model.ipynb
- where: eq 6.98
  printed: θ3 = atg(√(F² + G² − H²)/H) ∓ atg(F/G)
  problem: same branch/sign problem as 6.91; correct form atg(F/G) ± atg(√(F² + G² − H²)/H)
  choice: 'proposed: atan2 with the 6.102 branch (pending: chapter 6 not yet reproduced)'
  checked_in: ch06_biped_model.ipynb
- where: eq 6.101
  printed: numbered only in the prose ('this equation number is 6.101')
  problem: 'gap in the equation numbering: the table of the four (θ2, θ3) sign combinations carries no printed number'
  choice: no change needed
  checked_in: ch06_biped_model.ipynb
- where: Fig 6.4 / eq 6.49
  printed: M = [M_L1, M_R1, M_φ, M_R2, M_L2] vs q = [γ_L, β_L, φ, β_R, γ_R]
  problem: the left/right order of the torque vector does not match the order of the coordinates
  choice: 'pending: chapter 6 not yet reproduced'
  checked_in: ch06_biped_model.ipynb
- where: symbols θ1…θ5 (Figs 6.1, 6.2, §6.3.1.2.1)
  printed: θ1 = ankle, θ2 = knee, θ3 = hip (Fig 6.1); θ_i absolute link angles with θ3 = trunk (Fig 6.2); θ1 stance
    leg, θ2 swing thigh, θ3 swing shank (§6.3.1.2.1)
  problem: the same symbols carry three different meanings in one chapter (inventory C17)
  choice: 'pending: chapter 6 not yet reproduced'
  checked_in: ch06_biped_model.ipynb
- where: link labels A-E (§6.2.1)
  printed: A = shank, B = thigh, C = upper body, D/E = 'thigh and shank of stance leg'
  problem: eqs 6.4/6.5 build A and B from θ1, θ2 (the stance chain of 6.1) and D/E from θ4, θ5 (the swing chain
    of 6.2), so D/E are the swing leg (inventory C18)
  choice: 'pending: chapter 6 not yet reproduced'
  checked_in: ch06_biped_model.ipynb
- where: §6.4 obstacle length (L2361 vs L2363)
  printed: "'The length of obstacle is equal 0.2m' and, two sentences later, 'The obstacle length is equal 0.1m'"
  problem: two different obstacle lengths for the same example (inventory C12)
  choice: both are run for the learner (Table 6.3 agreement and Fig 6.22 shown for each); the registry rows are
    recorded for 0.1 m, the length printed beside the training settings; the step-over study also sweeps the length
    (ch06_stepover.tab6_3, fig6_22, fig6_x_success)
  checked_in: ch06_stepover.ipynb
- where: §6.4 membership functions of v_o and d_o
  printed: 3 (v_o) and 5 (d_o) triangular MFs, 15 rules; no centres or ranges
  problem: with training speeds N(0.2, 0.02²) m/s, MFs spread from 0 m/s would leave the 'small' column almost
    untrained
  choice: 'two readings, both shown: ''train'' (v_o centres at μ − 3σ, μ, μ + 3σ; used for the registry) and ''zero''
    (0 … 0.4 m/s, the §6.3.1.3 range); d_o uniform on [0, 1.5] m (ch06_stepover.v_partition, tab6_3)'
  checked_in: ch06_stepover.ipynb
- where: §6.4 learner parameters
  printed: "'designed according the algorithm which proposed in chapter 5'"
  problem: γ, β, exploration and the SOFQL database density are not restated, nor the reward
  choice: the Chapter 5 planner unchanged (rl.planner.FootstepPlanner, SOFQL, γ = 0.8, β = 0.1, ε = 0.1, density
    0.05, rewards of eqs 5.14–5.15 on the kinematic step-over task of rl.stepover) with the Table 6.2 gaits as whole
    actions
  checked_in: ch06_stepover.ipynb
- where: Fig 6.22 ('converges toward 0 quickly within 100 episodes')
  printed: no convergence criterion
  problem: single ε-greedy episodes keep non-zero ΔQ, so 'converges' needs a definition; the verdict depends on it
  choice: rolling mean (20 episodes) of ΣΔQ within ±0.25 × its peak, tested over seeds with a binomial test, plus a
    sensitivity table of six criteria; the row is inconclusive when the criteria disagree
    (ch06_stepover.convergence_episode, convergence_sensitivity; tests/test_biped_walk.py)
  checked_in: ch06_stepover.ipynb
- where: Table 6.2 maximum heights vs the leg length
  printed: h_m = 0.32 … 0.62 m with step lengths 0.48 … 0.61 m; the robot's leg length is never given
  problem: on RABBIT's 0.8 m leg the swing-leg IK is reachable for all five gaits, but Gaits 3–5 need a swing-knee
    flexion above 135° (computed table)
  choice: the gaits are simulated as printed (not rescaled); the feasibility table reports the knee and hip
    excursions, the leg scale that would bring each gait under 135° and the height scale that would do so with
    RABBIT's leg (ch06_stepover.tab6_x_gait_feasibility)
  checked_in: ch06_stepover.ipynb
- where: §6.4 support exchange
  printed: instantaneous double support, no impact model
  problem: a dynamic walk needs the velocity change at touchdown
  choice: rigid impact map in extended coordinates (Westervelt et al. 2007) followed by the leg relabelling;
    angular momentum about the new stance foot is conserved (walk.impact_map; tests/test_biped_walk.py)
  checked_in: ch06_stepover.ipynb
- where: eq 6.86 straight stance leg, across steps
  printed: the stance leg is straight (hip at (l1 + l2)(sin θ1, cos θ1))
  problem: with 0.5 m strides on a 0.8 m leg the landing leg arrives bent, so the next stance leg cannot start
    straight without a jump of the hip
  choice: the hip moves on a straight line at constant speed from where it is to 0.6 L ahead of the stance foot, at
    the straight-leg height minus 2 cm (at most 0.73 m); the stance knee bends accordingly (walk.step_samples)
  checked_in: ch06_stepover.ipynb
- where: §6.4 normal walking and the short gait after the obstacle
  printed: "several gaits before the obstacle is detected; after it, the legs side by side and 'a short gait'"
  problem: neither the normal gait nor the short gait is given
  choice: normal gait = Gait 1's L_s and T_s with the 0.085 m foot lift of Table 6.1's normal steps; after the
    crossing step the trailing leg swings over the obstacle with the crossing gait's height and duration and lands
    0.1 m ahead of the front foot; then normal walking (walk.step_over_episode, ch06_stepover.SETTINGS)
  checked_in: ch06_stepover.ipynb
- where: Fig 6.28 'ankle'
  printed: phase planes of ankle, knee and hip
  problem: the robot has no feet (inventory C17)
  choice: the 'ankle' is the stance shank angle θ1 from the vertical; knee and hip are the relative stance-leg joint
    angles (ch06_stepover.fig6_28)
  checked_in: ch06_stepover.ipynb
- where: Fig 6.30(a) crash at t = 6.4 s
  printed: the crash time, without the gait, speed or distance of that run
  problem: the time depends on the start distance and the gait
  choice: normal gait throughout, obstacle 0.1 × 0.3 m, placed so that the gap is 1.5 m after three normal steps;
    our crash time is reported as it comes out (ch06_stepover.fig6_30)
  checked_in: ch06_stepover.ipynb
- where: §6.4 obstacle height of the demonstration (Figs 6.23–6.29)
  printed: obstacle height 0.3 m
  problem: on RABBIT's leg the learned gaits collide with a 0.3 m obstacle (swing or trailing shank), so the stick
    plots would only show crashes
  choice: stick plots, phase planes and joint trajectories use a 0.2 m high obstacle (stated on every figure); the
    0.3 m case is in Fig 6.30 and in the success study
  checked_in: ch06_stepover.ipynb

# Equation ledger, Chapter 4 (FCMAC and HCFCMAC §4.1-4.5, arm §4.6). Schema and rules: thesis_lib/ledger.py,
# docs/CONTRACT.md. One row per numbered equation plus 4.25b (the unnumbered Δσ_ij rule after 4.25).
- eq: "4.1"
  printed: "σ = Σ_i x_i (σ̇ its rate)"
  verdict: "definition"
  evidence: []
- eq: "4.2"
  printed: "φ_{i1i2}(s) = Π μ / Σ Σ Π μ"
  verdict: "re-derived: correct"
  evidence:
    - tests/test_equations_ch03_05.py::test_eq4_2_4_3_fcmac_output_with_constant_consequents
  implemented_in: thesis_lib.cmac.FuzzyCMAC.normalised_activations
- eq: "4.3"
  printed: "y = Σ Σ a_{i1i2} w Π μ / Σ Σ Π μ = φ(s) A w"
  verdict: "re-derived: correct"
  evidence:
    - tests/test_equations_ch03_05.py::test_eq4_2_4_3_fcmac_output_with_constant_consequents
  implemented_in: thesis_lib.cmac.FuzzyCMAC.predict
- eq: "4.4"
  printed: "μ(x) = exp(-(x - m/σ)^2)"
  verdict: "erratum: corrected"
  correction: "μ(x) = exp(-((x - m)/σ)^2); σ is a width, not a variance"
  evidence:
    - tests/test_equations_ch03_05.py::test_eq4_4_4_5_receptive_field_bracket
  implemented_in: thesis_lib.cmac.FuzzyCMAC.normalised_activations
  erratum: "eq 4.4 and eq 4.5"
- eq: "4.5"
  printed: "α_j = Π_{i=1}^{N_D} exp(-(x_i - m_ij/σ_ij)^2)"
  verdict: "erratum: corrected"
  correction: "α_j = Π_i exp(-((x_i - m_ij)/σ_ij)^2), the product over the input dimensions"
  evidence:
    - tests/test_equations_ch03_05.py::test_eq4_4_4_5_receptive_field_bracket
    - tests/test_equations_ch03_05.py::test_eq4_6_4_7_tsk_output_by_hand
  implemented_in: thesis_lib.cmac.FuzzyCMAC.normalised_activations
  erratum: "eq 4.4 and eq 4.5"
- eq: "4.6"
  printed: "y = Σ_j α_j (a_0j + Σ_i a_ij x_i) / Σ_j α_j"
  verdict: "re-derived: correct"
  evidence:
    - tests/test_equations_ch03_05.py::test_eq4_6_4_7_tsk_output_by_hand
    - tests/test_cmac_hcfcmac.py::test_fuzzy_gradients_equal_finite_differences
  implemented_in: thesis_lib.cmac.FuzzyCMAC.predict
  erratum: "inventory C6 (eqs 4.6, 4.20-4.25, 4.26-4.28, 4.31)"
- eq: "4.7"
  printed: "a_0j + Σ_i a_ij x_i"
  verdict: "definition"
  evidence:
    - tests/test_equations_ch03_05.py::test_eq4_6_4_7_tsk_output_by_hand
  implemented_in: thesis_lib.cmac.FuzzyCMAC
- eq: "4.8"
  printed: "L = {(X_1, Ŷ_1) ... (X_S, Ŷ_S)} (transpose printed as ^P)"
  verdict: "definition"
  evidence: []
- eq: "4.9"
  printed: "C^0_{j,m}: the sample pairs sharing one input value"
  verdict: "definition"
  evidence:
    - tests/test_cmac_hcfcmac.py::test_partition_replay
  implemented_in: thesis_lib.cmac.cluster_1d
- eq: "4.10"
  printed: "V = Σ_k y / d_C"
  verdict: "definition"
  evidence:
    - tests/test_cmac_hcfcmac.py::test_exactly_m_hat_contiguous_clusters_covering_domain
  implemented_in: thesis_lib.cmac.cluster_1d
- eq: "4.11"
  printed: "R = (max(x) - min(x))/2"
  verdict: "erratum: corrected"
  correction: "R = (max(x) + min(x))/2, the midpoint (so that R^0 = x^0 as stated)"
  evidence:
    - tests/test_cmac_hcfcmac.py::test_exactly_m_hat_contiguous_clusters_covering_domain
  implemented_in: thesis_lib.cmac.cluster_1d
  erratum: "eq 4.11"
- eq: "4.12"
  printed: "F = φ1 abs(ΔV) + φ2 abs(ΔR)"
  verdict: "erratum: corrected"
  correction: "ΔV scaled by the output range and ΔR by the domain width before weighting; iteration index i, not j"
  evidence:
    - tests/test_cmac_hcfcmac.py::test_merge_order_equals_brute_force
  implemented_in: thesis_lib.cmac.cluster_1d
  erratum: "eq 4.12 and eq 4.13"
- eq: "4.13"
  printed: "φ1 + φ2 = 1"
  verdict: "definition"
  evidence: []
  implemented_in: thesis_lib.cmac.HCFCMAC
  erratum: "eq 4.12 and eq 4.13"
- eq: "4.14"
  printed: "C^{i+1} = C_{m̃1} ∪ C_{m̃2} for the adjacent pair of least F"
  verdict: "re-derived: correct"
  evidence:
    - tests/test_cmac_hcfcmac.py::test_merge_order_equals_brute_force
  implemented_in: thesis_lib.cmac.cluster_1d
- eq: "4.15"
  printed: "C_j[.] → {R^I_{j,1} ... R^I_{j,M̂}}"
  verdict: "definition"
  evidence:
    - tests/test_cmac_hcfcmac.py::test_exactly_m_hat_contiguous_clusters_covering_domain
  implemented_in: thesis_lib.cmac.Clustering1D
- eq: "4.16"
  printed: "X̄ = C[X] = [C_1[x_1] ... C_J[x_J]]"
  verdict: "definition"
  evidence:
    - tests/test_equations_ch03_05.py::test_eq4_29_4_30_active_cells_are_the_centroids_in_the_box
  implemented_in: thesis_lib.cmac.HCFCMAC.quantize
- eq: "4.17"
  printed: "E = ½ (y^d - y)^2"
  verdict: "definition"
  evidence: []
- eq: "4.18"
  printed: "w^m(t + 1) = w^m(t) + Δw^m"
  verdict: "definition"
  evidence:
    - tests/test_equations_ch03_05.py::test_eq4_22_and_4_20_online_step_is_lr_times_error_times_q
  implemented_in: thesis_lib.cmac.HCFCMAC.partial_fit
- eq: "4.19"
  printed: "w^σ(t + 1) = w^σ(t) + Δw^σ"
  verdict: "definition"
  evidence:
    - tests/test_cmac_hcfcmac.py::test_online_step_equals_negative_gradient
  implemented_in: thesis_lib.cmac.HCFCMAC.partial_fit
- eq: "4.20"
  printed: "Δw^m_j = L_r E_r α_j w^σ_j / Σ α w^σ"
  verdict: "re-derived: correct"
  evidence:
    - tests/test_equations_ch03_05.py::test_eq4_20_4_25_hcfcmac_gradients_equal_sympy
    - tests/test_equations_ch03_05.py::test_eq4_22_and_4_20_online_step_is_lr_times_error_times_q
    - book/ch04_fuzzy_cmac_hcfcmac.ipynb#re-deriving-the-learning-rules-4-204-25
  implemented_in: thesis_lib.cmac.HCFCMAC.gradients
  erratum: "inventory C6 (eqs 4.6, 4.20-4.25, 4.26-4.28, 4.31)"
- eq: "4.21"
  printed: "Δw^σ_j = L_r E_r (α_j w^m_j Σαw^σ - α_j Σαw^σw^m) / (Σαw^σ)"
  verdict: "erratum: corrected"
  correction: "denominator (Σαw^σ)^2, i.e. Δw^σ_j = L_r E_r q_j (w^m_j - y)/w^σ_j with q_j = α_j w^σ_j/Σαw^σ"
  evidence:
    - tests/test_equations_ch03_05.py::test_eq4_20_4_25_hcfcmac_gradients_equal_sympy
    - tests/test_cmac_hcfcmac.py::test_hcfcmac_gradients_equal_finite_differences
    - book/ch04_fuzzy_cmac_hcfcmac.ipynb#re-deriving-the-learning-rules-4-204-25
  implemented_in: thesis_lib.cmac.HCFCMAC.gradients
  erratum: "eq 4.21"
- eq: "4.22"
  printed: "E_r = y^d - y (introduced as the learning rate)"
  verdict: "definition"
  evidence:
    - tests/test_equations_ch03_05.py::test_eq4_22_and_4_20_online_step_is_lr_times_error_times_q
  implemented_in: thesis_lib.cmac.HCFCMAC.partial_fit
  erratum: "eq 4.22"
- eq: "4.23"
  printed: "m_ij(t + 1) = m_ij(t) + Δm_ij"
  verdict: "definition"
  evidence:
    - tests/test_cmac_hcfcmac.py::test_online_step_equals_negative_gradient
  implemented_in: thesis_lib.cmac.HCFCMAC.partial_fit
- eq: "4.24"
  printed: "σ_ij(t + 1) = σ_ij(t) + Δσ_ij"
  verdict: "definition"
  evidence:
    - tests/test_cmac_hcfcmac.py::test_online_step_equals_negative_gradient
  implemented_in: thesis_lib.cmac.HCFCMAC.partial_fit
- eq: "4.25"
  printed: "Δm_ij = L_r E_r (∂y/∂α_j) α_j 2(x_i - m_ij)/σ_ij^2, ∂y/∂α_j = (w^σ w^m Σαw^σ - w^σ Σαw^σw^m)/(Σαw^σ)"
  verdict: "erratum: corrected"
  correction: "∂y/∂α_j needs the denominator (Σαw^σ)^2; the receptive-field factor 2(x_i - m_ij)/σ_ij^2 is right"
  evidence:
    - tests/test_equations_ch03_05.py::test_eq4_20_4_25_hcfcmac_gradients_equal_sympy
    - book/ch04_fuzzy_cmac_hcfcmac.ipynb#re-deriving-the-learning-rules-4-204-25
  implemented_in: thesis_lib.cmac.HCFCMAC.gradients
  erratum: "eq 4.25 (Δm_ij)"
- eq: "4.25b"
  printed: "Δσ_ij = L_r E_r (∂y/∂α_j) α_j 2(x_i - m_ij)^2/σ_ij^3 (unnumbered, with the square)"
  verdict: "re-derived: correct"
  evidence:
    - tests/test_equations_ch03_05.py::test_eq4_20_4_25_hcfcmac_gradients_equal_sympy
    - book/ch04_fuzzy_cmac_hcfcmac.ipynb#re-deriving-the-learning-rules-4-204-25
  implemented_in: thesis_lib.cmac.HCFCMAC.gradients
  erratum: "eq 4.25 (Δm_ij)"
- eq: "4.26"
  printed: "Y = Z_X̄"
  verdict: "definition"
  evidence:
    - tests/test_equations_ch03_05.py::test_eq4_26_4_28_winner_only_lookup_and_4_31_neighbourhood_mean
  implemented_in: thesis_lib.cmac.HCFCMAC.predict
  erratum: "inventory C6 (eqs 4.6, 4.20-4.25, 4.26-4.28, 4.31)"
- eq: "4.27"
  printed: "Z^{i+1} = Z^i + ΔZ^i"
  verdict: "definition"
  evidence:
    - tests/test_equations_ch03_05.py::test_eq4_26_4_28_winner_only_lookup_and_4_31_neighbourhood_mean
  implemented_in: thesis_lib.cmac.HCFCMAC.partial_fit
- eq: "4.28"
  printed: "ΔZ = τ E_r"
  verdict: "re-derived: correct"
  evidence:
    - tests/test_equations_ch03_05.py::test_eq4_26_4_28_winner_only_lookup_and_4_31_neighbourhood_mean
  implemented_in: thesis_lib.cmac.HCFCMAC.partial_fit
  erratum: "inventory C6 (eqs 4.6, 4.20-4.25, 4.26-4.28, 4.31)"
- eq: "4.29"
  printed: "LB = x - 0.5 N D (printed \"(4.29))\")"
  verdict: "definition"
  evidence:
    - tests/test_equations_ch03_05.py::test_eq4_29_4_30_active_cells_are_the_centroids_in_the_box
  implemented_in: thesis_lib.cmac.HCFCMAC.active
- eq: "4.30"
  printed: "RB = x + 0.5 N D"
  verdict: "definition"
  evidence:
    - tests/test_equations_ch03_05.py::test_eq4_29_4_30_active_cells_are_the_centroids_in_the_box
  implemented_in: thesis_lib.cmac.HCFCMAC.active
- eq: "4.31"
  printed: "Y_s = Σ_{a ∈ A_s} M_a / n_{A_s}"
  verdict: "re-derived: correct"
  evidence:
    - tests/test_equations_ch03_05.py::test_eq4_26_4_28_winner_only_lookup_and_4_31_neighbourhood_mean
  implemented_in: thesis_lib.cmac.HCFCMAC.predict
  erratum: "inventory C6 (eqs 4.6, 4.20-4.25, 4.26-4.28, 4.31)"
- eq: "4.32"
  printed: "S_c = Δq N_l"
  verdict: "definition"
  evidence:
    - tests/test_equations_ch03_05.py::test_eq4_32_4_34_memory_size_equals_a_brute_force_count
  implemented_in: thesis_lib.cmac.cell_geometry
- eq: "4.33"
  printed: "N_c0 = S_min - S_max/S_c"
  verdict: "erratum: corrected"
  correction: "N_c0 = round((S_max - S_min)/S_c), round half up"
  evidence:
    - tests/test_equations_ch03_05.py::test_eq4_33_round_to_nearest_is_the_rule_that_reproduces_table_4_1
    - tests/test_equations_ch03_05.py::test_eq4_32_4_34_memory_size_equals_a_brute_force_count
    - tests/test_cmac_albus.py::test_memory_size_table_4_1
  implemented_in: thesis_lib.cmac.cell_geometry
  erratum: "eq 4.33"
- eq: "4.34"
  printed: "N_c = (N_c0)^2 + (N_c0 + 1)^2 (N_l - 1)"
  verdict: "erratum: corrected"
  correction: "N_c = N_c0^d + (N_c0 + 1)^d (N_l - 1) for d inputs (the printed form is the d = 2 case)"
  evidence:
    - tests/test_equations_ch03_05.py::test_eq4_32_4_34_memory_size_equals_a_brute_force_count
    - tests/test_cmac_albus.py::test_memory_size_formula_general_dims
    - tests/test_cmac_albus.py::test_memory_size_table_4_1
  implemented_in: thesis_lib.cmac.memory_size
  erratum: "eq 4.34"
- eq: "4.35"
  printed: "y = sin x, [0, 1] → [-1, 1]"
  verdict: "erratum: corrected"
  correction: "domain [0, 2π] (the only one consistent with N_c = 434 of Table 4.1 and the range [-1, 1])"
  evidence:
    - tests/test_equations_ch03_05.py::test_eq4_35_4_36_4_38_targets_and_the_sin_domain
    - tests/test_cmac_albus.py::test_memory_size_table_4_1
  erratum: "eq 4.35"
- eq: "4.36"
  printed: "FSIN = sin^2(2πx1 + 1) sin^2(2πx2 - 1), [0, 1]^2 → [0, 1]"
  verdict: "definition"
  evidence:
    - tests/test_equations_ch03_05.py::test_eq4_35_4_36_4_38_targets_and_the_sin_domain
  implemented_in: thesis_lib.experiments.ch04_cmac.fsin
- eq: "4.37"
  printed: "E_square = sqrt(Σ(y^d - y)^2 / Σ(y^d)^2), called a mean squared error"
  verdict: "re-derived: correct"
  evidence:
    - tests/test_equations_ch03_05.py::test_eq4_37_4_39_4_40_metrics_against_numpy_and_sklearn
    - tests/test_equations_ch03_05.py::test_eq4_37_is_not_a_mean_squared_error
  implemented_in: thesis_lib.cmac.relative_rms_error
  erratum: "eq 4.37"
- eq: "4.38"
  printed: "y = sin x + cos x, -π ≤ x ≤ π"
  verdict: "definition"
  evidence:
    - tests/test_equations_ch03_05.py::test_eq4_35_4_36_4_38_targets_and_the_sin_domain
  implemented_in: thesis_lib.experiments.ch04_cmac.sin_cos
- eq: "4.39"
  printed: "TAE = Σ abs(Y^d - Y), n = total iteration number"
  verdict: "re-derived: correct"
  evidence:
    - tests/test_equations_ch03_05.py::test_eq4_37_4_39_4_40_metrics_against_numpy_and_sklearn
    - tests/test_cmac_albus.py::test_metrics
  implemented_in: thesis_lib.cmac.tae
  erratum: "eq 4.39 and eq 4.40"
- eq: "4.40"
  printed: "RMSE = sqrt((1/n) Σ (Y^d - Y)^2)"
  verdict: "re-derived: correct"
  evidence:
    - tests/test_equations_ch03_05.py::test_eq4_37_4_39_4_40_metrics_against_numpy_and_sklearn
    - tests/test_cmac_albus.py::test_metrics
  implemented_in: thesis_lib.cmac.rmse
  erratum: "eq 4.39 and eq 4.40"
- eq: "4.41"
  printed: "y(x1, x2) = sin(x1, x2), -1 ≤ x1, x2 ≤ 1"
  verdict: "not checkable"
  reason: "a sine of two arguments is undefined and the thesis gives no other hint; the companion picks one reading"
  evidence: []
  implemented_in: thesis_lib.experiments.ch04_cmac.sine_2d
  erratum: "eq 4.41"
- eq: "4.42"
  printed: "Ẋ = J(θ) θ̇"
  verdict: "re-derived: correct"
  evidence:
    - tests/test_arm.py::test_jacobian_equals_finite_differences
  implemented_in: thesis_lib.robots.arm.PlanarArm.jacobian
- eq: "4.43"
  printed: "θ̇ = J^{-1}(θ) Ẋ"
  verdict: "erratum: corrected"
  correction: "J is 2 × 5: use the pseudo-inverse J^+ (minimum-norm solution), or damped least squares"
  evidence:
    - tests/test_arm.py::test_pseudo_inverse_step_has_minimum_norm
  implemented_in: thesis_lib.robots.arm.resolved_rate_step
  erratum: "eq 4.43"
- eq: "4.44"
  printed: "θ̇ = J^+(θ) Ẋ + (1_J^+ J) q̇_a"
  verdict: "erratum: corrected"
  correction: "θ̇ = J^+ Ẋ + (I - J^+ J) q̇_a, with I - J^+ J the projector onto the null space of J"
  evidence:
    - tests/test_equations_ch03_05.py::test_eq4_44_null_space_projector
    - tests/test_arm.py::test_null_space_term_does_not_move_end_effector_to_first_order
  implemented_in: thesis_lib.robots.arm.resolved_rate_step
  erratum: "eq 4.44"
- eq: "4.45"
  printed: "Ẋ^{t+1} = Ẋ_d^{t+1} + K_e"
  verdict: "not checkable"
  reason: "K_e is never defined (neither a gain K nor an error e is given); read as a proportional correction K·e"
  evidence: []
  implemented_in: thesis_lib.robots.arm_control.LearnedIKController
  erratum: "eq 4.45"
- eq: "4.46"
  printed: "∂U/∂Δė = -α e^T J + β Δė^T"
  verdict: "erratum: corrected"
  correction: "the variable is the joint increment Δθ: ∂U/∂Δθ = -α e^T J + β Δθ^T for U = α/2 ‖e‖^2 + β/2 ‖Δθ‖^2"
  evidence:
    - tests/test_equations_ch03_05.py::test_eq4_46_gradient_equals_sympy
    - tests/test_arm_control.py::test_gradient_4_46_matches_finite_differences
    - book/ch04_arm_control.ipynb#the-correction-step-eqs-4-464-47
  implemented_in: thesis_lib.robots.arm_control.cost_gradient
  erratum: "eq 4.46 and eq 4.47"
- eq: "4.47"
  printed: "Δė_{k+1} = Δė_k - ∂U/∂Δė"
  verdict: "erratum: corrected"
  correction: "Δθ_{k+1} = Δθ_k - η ∂U/∂Δθ with a step η (a unit step diverges when α σ_max(J)^2 + β > 2)"
  evidence:
    - tests/test_equations_ch03_05.py::test_eq4_47_unit_gradient_step_diverges_iff_alpha_smax2_plus_beta_above_2
    - tests/test_arm_control.py::test_newton_refinement_reaches_target_and_gradient_descends
  implemented_in: thesis_lib.robots.arm_control.refine
  erratum: "eq 4.46 and eq 4.47"
- eq: "4.48"
  printed: "[X; Z] = [Σ l_i S_{1..i}; Σ l_i C_{1..i}], with garbled S_1234 and C_12345"
  verdict: "erratum: corrected"
  correction: "S_{1..i} = sin(q1 + ... + qi), C_{1..i} = cos(q1 + ... + qi); one vertical coordinate (Z = Y)"
  evidence:
    - tests/test_equations_ch03_05.py::test_eq4_48_4_50_4_52_jacobian_equals_sympy_derivative
    - tests/test_arm.py::test_fk_matches_printed_sums_and_zero_pose
    - tests/test_arm.py::test_fk_equals_dh_product
    - book/ch04_arm_control.ipynb#forward-kinematics-and-jacobian-derived-with-sympy
  implemented_in: thesis_lib.robots.arm.PlanarArm.fk
  erratum: "text after eq 4.48 (S and C abbreviations)"
- eq: "4.49"
  printed: "ẋ = J(q) q̇ (repeats 4.42)"
  verdict: "re-derived: correct"
  evidence:
    - tests/test_arm.py::test_jacobian_equals_finite_differences
  implemented_in: thesis_lib.robots.arm.PlanarArm.jacobian
- eq: "4.50"
  printed: "J = [∂X/∂q_1 ... ∂X/∂q_5; ∂Y/∂q_1 ... ∂Y/∂q_5]"
  verdict: "re-derived: correct"
  evidence:
    - tests/test_equations_ch03_05.py::test_eq4_48_4_50_4_52_jacobian_equals_sympy_derivative
    - tests/test_arm.py::test_jacobian_equals_finite_differences
  implemented_in: thesis_lib.robots.arm.PlanarArm.jacobian
  erratum: "eq 4.48 vs eqs 4.50-4.53"
- eq: "4.51"
  printed: "∂X/∂q_k = Σ_{i ≥ k} l_i C_{1..i}"
  verdict: "re-derived: correct"
  evidence:
    - tests/test_equations_ch03_05.py::test_eq4_48_4_50_4_52_jacobian_equals_sympy_derivative
  implemented_in: thesis_lib.robots.arm.PlanarArm.jacobian
- eq: "4.52"
  printed: "∂Y/∂q_k = -Σ_{i ≥ k} l_i S_{1..i}"
  verdict: "re-derived: correct"
  evidence:
    - tests/test_equations_ch03_05.py::test_eq4_48_4_50_4_52_jacobian_equals_sympy_derivative
  implemented_in: thesis_lib.robots.arm.PlanarArm.jacobian
  erratum: "eq 4.48 vs eqs 4.50-4.53"
- eq: "4.53"
  printed: "X_d = 0.47 - 0.25 cos(wt), Y_d = 0.23 + 0.25 sin(wt)"
  verdict: "definition"
  evidence:
    - tests/test_arm.py::test_trajectory_geometry_and_defaults
  implemented_in: thesis_lib.robots.arm.CircleTrajectory.position
  erratum: "§4.6.4 prose vs eq 4.53 (inventory C1)"
- eq: "4.54"
  printed: "E_norm = sqrt((X_d - X)^2 + (Y_d - Y)^2)"
  verdict: "definition"
  evidence:
    - tests/test_equations_ch03_05.py::test_eq4_54_norm_error_is_the_euclidean_distance
  implemented_in: thesis_lib.robots.arm_control.Rollout.norm_error
- eq: "4.55"
  printed: "E_av = Σ_{n=1}^{2π/(wΔt)} E_norm(nΔt) / (2π/(wΔt))"
  verdict: "definition"
  evidence:
    - tests/test_arm.py::test_average_error_is_mean_over_one_period
  implemented_in: thesis_lib.robots.arm_control.average_error
  erratum: "§4.6.4, cycle time (inventory C2)"

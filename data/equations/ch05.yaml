# Equation ledger, Chapter 5 (Q-learning path planning, FQL/SOFQL footstep planning). Schema and rules:
# thesis_lib/ledger.py, docs/CONTRACT.md. Eq 5.13 is cited but never printed; the two unnumbered reward rules of
# §5.7.2 and §5.7.3 have rows of their own.
- eq: "5.1"
  printed: "V_t(s_{t+1}) = max_{b ∈ a_{t+1}} Q(s_{t+1}, b)"
  verdict: "erratum: corrected"
  correction: "V(s') = max_{b ∈ A} Q(s', b), the maximum over the action set (0 at a terminal state)"
  evidence:
    - tests/test_rl_grid.py::test_single_learner_matches_equation_5_2
    - tests/test_equations_ch03_05.py::test_eq3_4_is_the_fixed_point_of_q_learning_with_beta_one
  implemented_in: thesis_lib.rl.QLearner.update
  erratum: "eq 5.1"
- eq: "5.2"
  printed: "Q(s_t, a_t) ← Q(s_t, a_t) + β[r_t + γ V(s_{t+1}) - Q(s_t, a_t)]"
  verdict: "re-derived: correct"
  evidence:
    - tests/test_rl_grid.py::test_single_learner_matches_equation_5_2
    - tests/test_rl_grid.py::test_q_learning_reaches_bfs_optimal_path
  implemented_in: thesis_lib.rl.QLearner.update
- eq: "5.3"
  printed: "Q(s_t, a_t) = r_t + γ max Q(s_{t+1}, ·)"
  verdict: "re-derived: correct"
  evidence:
    - tests/test_equations_ch03_05.py::test_eq3_4_is_the_fixed_point_of_q_learning_with_beta_one
  implemented_in: thesis_lib.rl.QLearner.update
  erratum: "§5.3.2, update rule and parameters"
- eq: "5.4"
  printed: "a = argmax_b Q(x, b)"
  verdict: "definition"
  evidence:
    - tests/test_rl_grid.py::test_greedy_breaks_ties_randomly
  implemented_in: thesis_lib.rl.greedy
- eq: "5.5"
  printed: "P(a|s) = exp(Q(s, a)/T) / Σ_b exp(Q(s, a)/T)"
  verdict: "erratum: corrected"
  correction: "denominator Σ_b exp(Q(s, b)/T) (a softmax of Q/T); as printed every action gets 1/|A|"
  evidence:
    - tests/test_equations_ch03_05.py::test_eq5_5_boltzmann_equals_softmax
    - tests/test_rl_grid.py::test_boltzmann_probabilities_sum_to_one
    - tests/test_rl_grid.py::test_boltzmann_tends_to_greedy
  implemented_in: thesis_lib.rl.boltzmann_probs
  erratum: "eq 5.5 (Boltzmann)"
- eq: "5.6"
  printed: "α_i(s) = μ_1^i μ_2^i ... μ_J^i"
  verdict: "re-derived: correct"
  evidence:
    - tests/test_equations_ch03_05.py::test_eq5_6_5_8_rule_strength_global_action_and_q_by_hand
    - tests/test_rl_fuzzy.py::test_rule_strengths_sum_to_one
  implemented_in: thesis_lib.rl.RuleBase.strengths
  erratum: "eqs 5.6-5.8"
- eq: "5.7"
  printed: "A(s) = Σ_i α_i(s) a[i, j]"
  verdict: "erratum: corrected"
  correction: "A(s) = Σ_i α_i(s) a[i, j_i], with j_i the local action elected in rule i"
  evidence:
    - tests/test_equations_ch03_05.py::test_eq5_6_5_8_rule_strength_global_action_and_q_by_hand
  implemented_in: thesis_lib.rl.FuzzyQLearner.select
  erratum: "eqs 5.6-5.8"
- eq: "5.8"
  printed: "Q(s) = Σ_i α_i(s) q[i, j]"
  verdict: "erratum: corrected"
  correction: "Q(s, A) = Σ_i α_i(s) q[i, j_i] (each rule's own elected action)"
  evidence:
    - tests/test_equations_ch03_05.py::test_eq5_6_5_8_rule_strength_global_action_and_q_by_hand
  implemented_in: thesis_lib.rl.FuzzyQLearner.select
  erratum: "eqs 5.6-5.8"
- eq: "5.9"
  printed: "ΔQ = β[r + γ V_max(s') - Q(S, A(S))], r called the discount factor"
  verdict: "re-derived: correct"
  evidence:
    - tests/test_equations_ch03_05.py::test_eq5_9_5_10_td_error_and_update_by_hand
  implemented_in: thesis_lib.rl.FuzzyQLearner.td_error
  erratum: "eq 5.9"
- eq: "5.10"
  printed: "Δq[i, j] = ΔQ α_i(s)"
  verdict: "re-derived: correct"
  evidence:
    - tests/test_equations_ch03_05.py::test_eq5_9_5_10_td_error_and_update_by_hand
    - tests/test_rl_fuzzy.py::test_fql_update_is_distributed_by_strength
    - tests/test_rl_fuzzy.py::test_fql_with_single_fully_active_rule_equals_tabular_q
  implemented_in: thesis_lib.rl.FuzzyQLearner.update
- eq: "5.11"
  printed: "(lhs missing) = -1 crash with equation; 1 arrive at the goal; R(x, y) in other positions"
  verdict: "erratum: corrected"
  correction: "r = -1 + R(x, y) on a crash (robot stays), +1 at the goal, R(x, y) otherwise; read literally,
    bumping into a wall forever is optimal"
  evidence:
    - tests/test_rl_grid.py::test_rewards_match_equations_5_11_5_12
    - tests/test_rl_grid.py::test_literal_eq5_11_prefers_crashing
    - book/ch05_footstep_planning.ipynb#reward-design-eqs-5-115-12
  implemented_in: thesis_lib.rl.GridWorld
  erratum: "eq 5.11 (with eq 5.12)"
- eq: "5.12"
  printed: "R(x, y) = -sqrt((x - x_G)^2 + (y - y_G)^2)"
  verdict: "definition"
  evidence:
    - tests/test_rl_grid.py::test_rewards_match_equations_5_11_5_12
  implemented_in: thesis_lib.rl.GridWorld
- eq: "5.13"
  printed: "(not printed; cited for the sum of the reinforcement signal per episode)"
  verdict: "absent"
  reason: "the number is referenced in §5.3.2 but no equation 5.13 appears; the companion uses Σ_t r_t per episode"
  evidence:
    - tests/test_rl_grid.py::test_convergence_episode_definition
  implemented_in: thesis_lib.rl.convergence_episode
  erratum: "§5.3.2, \"convergence after 518 / 358 episodes\"; eq 5.13"
- eq: "5.14"
  printed: "r = 0 if x_r ≤ x_r - 1.2 v_o Δt; 1 if between the 1.2 and 1.1 bounds; -1 if x_r > x_r - 1.1 v_o Δt"
  verdict: "erratum: corrected"
  correction: "thresholds on the gap to the obstacle after the step: d' ≥ 1.2 v_o Δt → 0, 1.1 v_o Δt ≤ d' < 1.2 v_o Δt
    → +1, d' < 1.1 v_o Δt → -1 (Δt = 1 s)"
  evidence:
    - tests/test_rl_stepover.py::test_reconstructed_thresholds_of_eq_5_14
    - tests/test_rl_stepover.py::test_outcomes_are_exhaustive_and_consistent
  implemented_in: thesis_lib.rl.transition
  erratum: "eq 5.14"
- eq: "5.15"
  printed: "r = -2 if (x_r > x_r - L_o) and (x_o ≥ x_r + L_o), +2 else"
  verdict: "erratum: corrected"
  correction: "+2 if the foot lands beyond the far edge x_o' + L_o with no crash; -2 if it lands on the obstacle, the
    obstacle reaches the stance foot, or the swing arc hits a raised obstacle"
  evidence:
    - tests/test_rl_stepover.py::test_reconstructed_eq_5_15_step_over_and_crash
    - tests/test_rl_stepover.py::test_outcomes_are_exhaustive_and_consistent
  implemented_in: thesis_lib.rl.transition
  erratum: "eq 5.15"
- eq: "5.16"
  printed: "ΔQ = β[r + γ V_max(s') - Q(S, A(S))] for the action pairs (L_S, T_S)"
  verdict: "re-derived: correct"
  evidence:
    - tests/test_equations_ch03_05.py::test_eq5_9_5_10_td_error_and_update_by_hand
  implemented_in: thesis_lib.rl.FuzzyQLearner.td_error
  erratum: "eq 5.9"
- eq: "§5.7.2"
  printed: "0 if x'_r ≤ x'_o n.T_s.v_o; suitable if between the n and m bounds; -1 beyond m; +2 if x'_r > x_o + L_o and
    x'_r > x_o L_S; otherwise crash"
  verdict: "erratum: corrected"
  correction: "the eq 5.14 thresholds with Δt = T_s, n = 1.2, m = 1.1, +1 for suitable, -2 for a crash"
  evidence:
    - tests/test_rl_stepover.py::test_reconstructed_thresholds_of_eq_5_14
  implemented_in: thesis_lib.rl.transition
  erratum: "§5.7.2 reward for (L_S, T_S) pairs"
- eq: "§5.7.3"
  printed: "r_h = +1 if P_y(t) > h_o over the obstacle; -1 if below; 0 if no overlap"
  verdict: "definition"
  evidence:
    - tests/test_rl_stepover.py::test_swing_arc_against_obstacle_height
  implemented_in: thesis_lib.rl.transition
  erratum: "§5.7.3 (step height)"

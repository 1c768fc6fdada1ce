# Equation ledger, Chapter 3 (CMAC §3.2, Q-learning §3.3). Schema and rules: thesis_lib/ledger.py, docs/CONTRACT.md.
# One row per numbered equation; verdicts: re-derived: correct | erratum: corrected | not checkable | definition | absent.
- eq: "3.1"
  printed: "U = a(X)^T W"
  verdict: "re-derived: correct"
  evidence:
    - tests/test_equations_ch03_05.py::test_eq3_1_3_3_output_is_association_vector_times_weights
  implemented_in: thesis_lib.cmac.AlbusCMAC.predict
- eq: "3.2"
  printed: "W_t = W_{t-1} + βe/N, β ∈ [0, 1]"
  verdict: "re-derived: correct"
  evidence:
    - tests/test_equations_ch03_05.py::test_eq3_2_lms_step_moves_output_by_beta_times_error
    - tests/test_cmac_albus.py::test_partial_fit_is_eq_3_2
  implemented_in: thesis_lib.cmac.AlbusCMAC.partial_fit
  erratum: "eq 3.2"
- eq: "3.3"
  printed: "Y_i = a_i w = Σ_{j=1}^{N_h} a_ij w_j (a_i with N_e ones)"
  verdict: "erratum: corrected"
  correction: "sum over all memory cells; a(x) holds exactly N_l ones, one per layer (not N_e)"
  evidence:
    - tests/test_equations_ch03_05.py::test_eq3_1_3_3_output_is_association_vector_times_weights
    - tests/test_cmac_albus.py::test_exactly_n_layers_active_cells
  implemented_in: thesis_lib.cmac.AlbusCMAC.association_vector
  erratum: "eq 3.3"
- eq: "3.4"
  printed: "Q(s, a) = R(s, a) + γ max Q(s', all actions)"
  verdict: "re-derived: correct"
  evidence:
    - tests/test_equations_ch03_05.py::test_eq3_4_is_the_fixed_point_of_q_learning_with_beta_one
    - book/ch03_q_lambda.ipynb#the-transition-rule-eq-3-4
  implemented_in: thesis_lib.rl.QLearner.update
  erratum: "eq 3.4 (\"Q-learning transition rule\")"
- eq: "3.5"
  printed: "P^a_{ss'} = Pr{s_{t+1} = s' | s_t = s, a_t = a}"
  verdict: "definition"
  evidence: []
- eq: "3.6"
  printed: "R^a_{ss'} = E{r_{t+1} | s_t = s, a_t = a, s_{t+1} = s'}"
  verdict: "definition"
  evidence: []

# Chapter 1 registry: no rows.
# Chapter 1 reports no number or result of its own. Its one testable statement, that a learning-convergence proof
# of HCFCMAC is given (§1.7, inventory C21), concerns Chapter 4 and belongs with the Chapter 4 rows.
[]

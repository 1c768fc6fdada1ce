# Chapter 7 registry: no rows.
# The §7.1 conclusions restate, without new numbers, results of Chapters 4-6. Each conclusion is mapped to the
# registry rows that test it in data/conclusions.yaml (field `evidence`), so no row is duplicated here.
[]

# Chapter 2 registry: no rows.
# Chapter 2 is a literature review; it reports no result of the thesis. Its dated milestones are in
# data/milestones.yaml (used for the Chapter 2 timeline figure).
[]

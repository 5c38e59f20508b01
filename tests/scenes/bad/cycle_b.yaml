# Helper for cycle_a.yaml (not a test case on its own): includes cycle_a.yaml back.
include: cycle_a.yaml

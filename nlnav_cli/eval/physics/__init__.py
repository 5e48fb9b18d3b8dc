"""Physics runs: corpora and generated cases on the simulated robot, the fault and
random-world tables, and how well the route graph agrees with them."""

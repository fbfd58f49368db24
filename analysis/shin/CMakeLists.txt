# analysis/shin: sources of blue::analysis (target_sources(blue_analysis PRIVATE ...)).
# The `shin:` section of the design (its topology-optimization inputs), the topopt Problem built
# from it (shin_problem.*), and the strength and stiffness checks of the result.
target_sources(blue_analysis PRIVATE shin_spec.cpp shin_problem.cpp shin_checks.cpp dynamics_cases.cpp)

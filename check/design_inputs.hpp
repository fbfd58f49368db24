#pragma once
/// The physics' entry points on a whole Design: each takes from the Design the specs its
/// section needs (belt::TransmissionSpec and design::Requirements, dynamics::DynamicsSpec,
/// mass::BodiesSpec, identify's logs) and calls the physics with them. These live here, in
/// check/, because analysis/ never includes the Design (analysis/design/design.hpp aggregates
/// the sections' specs; a physics file including it back would make a folder loop). The stages
/// (check/stages/), the subcommands of tools/cli/ and the Python bindings call them.
#include <string>
#include <vector>

#include "analysis/belt/belt_checks.hpp"
#include "analysis/design/design.hpp"
#include "analysis/dynamics/motors.hpp"
#include "analysis/identify/bench_test.hpp"
#include "analysis/identify/fit.hpp"
#include "analysis/loads/actuator_loads.hpp"
#include "analysis/mass/bodies.hpp"

namespace blue::check {

/// What the transmission checks read of `design` (its transmission, requirements, printed
/// parts, gravity and file name); the pointers refer into `design`.
belt::TransmissionInputs transmission_inputs(const design::Design& design);

/// Belt stages, table, audit and requirement checks (belt::run_belt_checks) on the design.
/// Throws InputError when the design has no transmission section.
belt::TransmissionResult run_belt_checks(const design::Design& design, const loads::ActuatorLoads* loads = nullptr);
/// run_belt_checks plus the shafts and the printed parts (belt::run_transmission_checks).
belt::TransmissionResult run_transmission_checks(const design::Design& design,
                                                 const loads::ActuatorLoads* loads = nullptr);

/// The belt reduction for the design: the transmission section's stages when present (belt
/// module), else the motor section's fallback tooth counts. `source` receives which. Throws
/// InputError when the design has neither a transmission nor a robot section.
double design_belt_reduction(const design::Design& design, std::string* source = nullptr);

/// Model and actuators from the design's dynamics spec and belt reduction (dynamics::build_robot;
/// inertials: the mass-properties extractor's per-body results, in q order, or nullptr for the
/// design's fallback values). Throws InputError when the design has no robot section.
dynamics::BuiltRobot build_robot(const design::Design& design,
                                 const std::vector<dynamics::NamedInertial>* inertials = nullptr);

/// build_robot and the verdict on it (dynamics::run_motor_verdict) with the design's requirements.
dynamics::MotorVerdict run_motor_verdict(const design::Design& design,
                                         const std::vector<dynamics::NamedInertial>* inertials = nullptr,
                                         const dynamics::VerdictOptions& options = {});

/// Mass properties of every body of `design.bodies` (mass::compute_body_mass_properties), mesh
/// paths relative to the design file's folder (the current folder for the embedded design), the
/// weight at the design's gravity; `optimized_shin_check` the mesh check of `optimized_shin`
/// when the caller has it (mass::compute_body_mass_properties). Throws InputError when the
/// design has no `bodies:` section.
mass::MassResult compute_body_mass_properties(const design::Design& design,
                                              const meshes::TriangleMesh* optimized_shin = nullptr,
                                              const meshes::MeshCheck* optimized_shin_check = nullptr);

/// The bench setup on the design's robot (build_robot, then identify::make_bench_setup).
identify::BenchSetup make_bench_setup(const design::Design& design, const identify::BenchLog& log,
                                      const std::vector<dynamics::NamedInertial>* inertials = nullptr);

/// The log read, the setup built on the design's robot and the fit (identify::fit_bench_log).
/// Throws InputError when the design has no robot section.
identify::BenchFit fit_bench_log(const design::Design& design, const identify::LogSpec& spec,
                                 const identify::FitOptions& options = {},
                                 const std::vector<dynamics::NamedInertial>* inertials = nullptr);

}  // namespace blue::check

// The physics' entry points on a whole Design: see design_inputs.hpp.
#include "check/design_inputs.hpp"

#include <filesystem>

#include "core/input_error.hpp"

namespace blue::check {

belt::TransmissionInputs transmission_inputs(const design::Design& design) {
  belt::TransmissionInputs in;
  in.transmission = design.transmission ? &*design.transmission : nullptr;
  in.requirements = design.requirements;
  in.printed_parts = design.printed_parts ? &*design.printed_parts : nullptr;
  in.gravity = design.gravity;
  in.where = design.source_file;
  return in;
}

belt::TransmissionResult run_belt_checks(const design::Design& design, const loads::ActuatorLoads* loads) {
  return belt::run_belt_checks(transmission_inputs(design), loads);
}

belt::TransmissionResult run_transmission_checks(const design::Design& design, const loads::ActuatorLoads* loads) {
  return belt::run_transmission_checks(transmission_inputs(design), loads);
}

double design_belt_reduction(const design::Design& d, std::string* source) {
  if (d.transmission && !d.transmission->stages.empty()) {
    double r = 1.0;
    for (const auto& st : d.transmission->stages) r *= st.ratio().ratio();  // belt module's StageRatio
    if (source) *source = "transmission.stages (belt module)";
    return r;
  }
  if (!d.dynamics) throw InputError(d.source_file + ": the design has no 'robot' section");
  if (source) *source = "motor.belt_stages (fallback tooth counts)";
  return dynamics::fallback_belt_reduction(d.dynamics->motor);
}

dynamics::BuiltRobot build_robot(const design::Design& d, const std::vector<dynamics::NamedInertial>* inertials) {
  if (!d.dynamics)
    throw InputError(d.source_file + ": the design has no 'robot' section (and motor, driver, control, trajectories); "
                     "the dynamics stage needs them");
  std::string source;
  const double reduction = design_belt_reduction(d, &source);
  return dynamics::build_robot(*d.dynamics, reduction, std::move(source), inertials);
}

dynamics::MotorVerdict run_motor_verdict(const design::Design& d, const std::vector<dynamics::NamedInertial>* inertials,
                                         const dynamics::VerdictOptions& options) {
  const dynamics::BuiltRobot b = build_robot(d, inertials);
  return dynamics::run_motor_verdict(b, *d.dynamics, d.requirements, inertials != nullptr, options);
}

mass::MassResult compute_body_mass_properties(const design::Design& design, const meshes::TriangleMesh* optimized_shin,
                                              const meshes::MeshCheck* optimized_shin_check) {
  if (!design.bodies)
    throw InputError(design.source_file + ": no bodies: section (the parts of each body), needed for mass properties");
  std::string base_dir;
  if (!design.source_file.empty() && design.source_file.front() != '<')
    base_dir = std::filesystem::path(design.source_file).parent_path().string();
  return mass::compute_body_mass_properties(*design.bodies, base_dir, optimized_shin, design.gravity, optimized_shin_check);
}

identify::BenchSetup make_bench_setup(const design::Design& design, const identify::BenchLog& log,
                                      const std::vector<dynamics::NamedInertial>* inertials) {
  return identify::make_bench_setup(build_robot(design, inertials), *design.dynamics, log, design.source_file);
}

identify::BenchFit fit_bench_log(const design::Design& design, const identify::LogSpec& spec,
                                 const identify::FitOptions& options,
                                 const std::vector<dynamics::NamedInertial>* inertials) {
  if (!design.dynamics)
    throw InputError(design.source_file + ": the design has no 'robot' section; a bench fit needs the dynamics model");
  return identify::fit_bench_log(build_robot(design, inertials), *design.dynamics, design.source_file, spec, options);
}

}  // namespace blue::check

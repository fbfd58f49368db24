#pragma once
/// The input entry points the fuzzers drive (tools/fuzz/fuzz_*.cpp, libFuzzer) and the replay
/// test replays (tests/tools/fuzz_replay.test.cpp): one function per target, taking the raw
/// bytes of one input. Each calls the toolkit's real reader on them and swallows exactly one
/// kind of failure, blue::InputError (bad input is expected to be refused with it). Anything
/// else — another exception, a crash, a sanitizer report, a leak, a hang — escapes and is a
/// finding. Besides not crashing, each also checks the reader's promises on what it accepted
/// (finite SI values, face indices in range) and aborts through `fuzz_violation` if one breaks.
#include <string>
#include <string_view>
#include <vector>

namespace blue::fuzz {

/// A broken promise on accepted input (not an InputError): thrown as std::logic_error, so that
/// it escapes and the fuzzer or the replay test reports it.
[[noreturn]] void fuzz_violation(const std::string& what);

/// blue::units::parse, parse_as (length, torque, angular velocity, dimensionless), factor and
/// to_si/from_si on the text of the input.
void units_input(std::string_view bytes);

/// blue::design::load_design_text on the input as a design file ("fuzz.yaml").
void design_input(std::string_view bytes);

/// blue::meshes::read_binary_stl on the input bytes (the fast in-memory binary STL reader).
void binary_stl_input(std::string_view bytes);

/// blue::meshes::read_mesh on the input written to a temporary ".stl" file (ASCII STL through
/// assimp, unless the size happens to be a well-formed binary STL size).
void ascii_stl_input(std::string_view bytes);

/// blue::meshes::read_mesh on the input written to a temporary file whose extension is chosen
/// from the content, as a user would name it: "PK" -> .3mf, "ply" -> .ply, "OFF" -> .off,
/// "solid" or a binary STL size -> .stl, anything else -> .obj.
void mesh_input(std::string_view bytes);

/// blue::design::evaluate_expression on the input as an expression over a fixed set of design
/// dimensions (femur, shin, foot_length as lengths, hip_mass as a mass, dt as a time), and
/// mentions_symbol. Promise: an accepted result is finite.
void expression_input(std::string_view bytes);

/// blue::identify::parse_bench_log on the input as a bench log of joint l_hip_flexion of BLUE's
/// six joints. Promises on an accepted log: at least 10 rows, strictly increasing finite times
/// within the duration limit, and every column as long as the time column and finite.
void bench_log_input(std::string_view bytes);

/// The names of the targets ("units", "design", "stl_binary", "stl_ascii", "mesh",
/// "expression", "bench_log") and their entry points, in that order.
struct Target {
  const char* name;
  void (*run)(std::string_view);
};
const std::vector<Target>& targets();

}  // namespace blue::fuzz

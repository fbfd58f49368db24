// The design check: see pipeline.hpp. The stages are one file each in check/stages/; this file
// holds their table and the loop that times each one, reports its progress and records it in
// the Run.
#include "check/pipeline.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "check/input_sources.hpp"
#include "check/stages/stage.hpp"
#include "core/atomic_file.hpp"
#include "core/input_error.hpp"
#include "meshes/io/write_stl.hpp"

namespace blue::check {

void Context::report(const std::string& stage, const std::string& text) const {
  if (options.quiet || !progress) return;
  ProgressEvent e;
  e.kind = ProgressEvent::Kind::iteration;
  e.stage = stage;
  e.text = text;
  progress(e);
}

void skip(StageRecord& rec, const std::string& why) {
  rec.status = StageStatus::skipped;
  rec.detail = why;
}

void add_notes(Context& ctx, const std::string& stage, const std::vector<std::string>& notes) {
  for (const std::string& n : notes) {
    const auto& all = ctx.results().notes;
    if (std::none_of(all.begin(), all.end(), [&](const Note& o) { return o.stage == stage && o.text == n; }))
      ctx.note(stage, n);
  }
}

std::optional<std::vector<dynamics::NamedInertial>> inertials(const Context& ctx) {
  if (!ctx.run.mass || !ctx.design.dynamics) return std::nullopt;
  return dynamics::inertials_from(*ctx.run.mass, *ctx.design.dynamics);
}

namespace {

// The stages in data-flow order: the dynamics needs the masses (and the shin mesh); the belts,
// shafts and printed parts are checked on the loads the dynamics found. A new stage is its file
// in stages/, its Run field (run.hpp) and its row here (declared in stages/stage.hpp).
const Stage* const kStages[] = {
    &kTopoptStage, &kShinMeshStage, &kMassStage, &kBenchStage,
    &kDynamicsStage, &kTransmissionStage, &kShinStage, &kUrdfStage,
};

std::string seconds_text(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f s", s);
  return buf;
}

}  // namespace

// Files the stages will read, looked for before the first stage runs (a missing bench log
// found after the shin optimization would cost the user its run time).
void check_input_files(const design::Design& design) {
  for (const identify::BenchTestSpec& t : design.tests) {
    const std::string path = identify::resolve_log_path(t, design.source_file);
    if (!std::filesystem::is_regular_file(path))
      throw InputError(t.where + ".log: " + path + ": cannot open bench log (no such file)");
  }
}

Run run_check(const design::Design& design, const Options& options, const Progress& progress) {
  Run r;
  r.provenance = current_provenance();
  r.provenance.design_name = design.name;
  r.provenance.design_file = design.source_file;
  r.provenance.design_sha256 = design.sha256;
  r.provenance.options = {{"topopt", options.topopt == TopoptMode::three_d ? "3d" : "2d"}};
  for (const design::Override& o : design.overrides) r.provenance.overrides.emplace_back(o.path, o.value);
  r.design_text = design.text;

  check_input_files(design);

  Context ctx{design, options, r, progress};
  const std::size_t n = sizeof kStages / sizeof kStages[0];
  auto send = [&](ProgressEvent::Kind kind, std::size_t i, double seconds, std::string text) {
    if (options.quiet || !progress) return;
    ProgressEvent e;
    e.kind = kind;
    e.stage = kStages[i]->key;
    e.index = i + 1;
    e.count = n;
    e.seconds = seconds;
    e.text = std::move(text);
    progress(e);
  };
  for (std::size_t i = 0; i < n; ++i) {
    const Stage& st = *kStages[i];
    StageRecord rec;
    rec.key = st.key;
    rec.title = st.title;
    rec.status = StageStatus::ran;
    const std::string tag = "[" + std::to_string(i + 1) + "/" + std::to_string(n) + "] " + st.key;
    send(ProgressEvent::Kind::stage_started, i, 0, tag + ": " + st.title + " ...");
    const auto t0 = std::chrono::steady_clock::now();
    st.run(ctx, rec);
    rec.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    send(ProgressEvent::Kind::stage_finished, i, rec.seconds,
         tag + ": " + to_string(rec.status) + (rec.detail.empty() ? "" : " (" + rec.detail + ")") + ", " +
             seconds_text(rec.seconds));
    r.stages.push_back(std::move(rec));
  }
  trace_sources(r);  // every card's inputs and limit, traced to the design line that states it
  return r;
}

std::vector<std::string> write_artifacts(const Run& run, const std::string& dir) {
  std::vector<std::string> names;
  const auto path = [&](const char* name) { return (std::filesystem::path(dir) / name).string(); };
  if (run.shin_mesh) {
    meshes::StlWriteOptions so;
    const std::string name = "blue shin (" + run.provenance.design_name + ")";
    so.name = name.size() > 70 ? name.substr(0, 70) : name;
    for (char& c : so.name)
      if (c == '\n' || c == '\r') c = ' ';
    meshes::write_stl(path("shin.stl"), run.shin_mesh->mesh, so);
    names.push_back("shin.stl");
  }
  if (run.urdf) {
    write_text_atomically(path("robot.urdf"), *run.urdf);
    names.push_back("robot.urdf");
  }
  if (run.mjcf) {
    write_text_atomically(path("robot.xml"), *run.mjcf);
    names.push_back("robot.xml");
  }
  return names;
}

}  // namespace blue::check

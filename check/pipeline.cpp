// The design check: see pipeline.hpp. The stages are one file each in check/stages/; this file
// holds their table and the loop that times each one, reports its progress and records it in
// the Run.
#include "check/pipeline.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "check/assumptions.hpp"
#include "check/causes.hpp"
#include "check/input_sources.hpp"
#include "check/source_paths.hpp"
#include "check/stage_cache.hpp"
#include "check/stages/stage.hpp"
#include "core/atomic_file.hpp"
#include "core/file_guard.hpp"
#include "core/units.hpp"
#include "core/utf8.hpp"
#include "analysis/identify/bench_log.hpp"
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

std::string Context::hash_of(const std::string& stage) const {
  if (!hashes) return "";
  const auto it = hashes->find(stage);
  return it == hashes->end() ? "" : it->second;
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
    &kGaitStage, &kDynamicsStage, &kTransmissionStage, &kShinStage, &kUrdfStage,
};

// A YAML subtree as text with the line of every node: what a stage reads of its section, after
// overrides (expressions are resolved by the sections' parsers from robot.dimensions, which
// every stage's hash includes), and where it stands (the lines its notes may name).
void yaml_text(const YAML::Node& n, std::string& out) {
  if (!n.IsDefined()) {
    out += "~absent";
    return;
  }
  out += "@" + std::to_string(n.Mark().line) + ":";
  switch (n.Type()) {
    case YAML::NodeType::Scalar:
      out += "s" + std::to_string(n.Scalar().size()) + ":" + n.Scalar();
      break;
    case YAML::NodeType::Sequence:
      out += "[";
      for (const YAML::Node& e : n) {
        yaml_text(e, out);
        out += ",";
      }
      out += "]";
      break;
    case YAML::NodeType::Map:
      out += "{";
      for (const auto& kv : n) {
        yaml_text(kv.first, out);
        out += "=";
        yaml_text(kv.second, out);
        out += ",";
      }
      out += "}";
      break;
    default:
      out += "~null";
  }
}

// The text of the subtree at the dotted path `segs[k..]` below `n`. A segment "*" stands for
// every element of a sequence (or value of a map), each under its index (or key), so that
// "transmission.stages.*.driver_teeth" reads the tooth counts of every stage and nothing else
// of them (the number of stages included).
void path_text(const YAML::Node& n, const std::vector<std::string>& segs, std::size_t k, std::string& out) {
  if (k == segs.size()) return yaml_text(n, out);
  if (segs[k] == "*") {
    if (n.IsSequence()) {
      out += "[";
      std::size_t i = 0;
      for (const YAML::Node& e : n) {
        out += std::to_string(i++) + ":";
        path_text(e, segs, k + 1, out);
        out += ",";
      }
      out += "]";
    } else if (n.IsMap()) {
      out += "{";
      for (const auto& kv : n) {
        yaml_text(kv.first, out);
        out += "=";
        path_text(kv.second, segs, k + 1, out);
        out += ",";
      }
      out += "}";
    } else {
      out += "~absent";
    }
    return;
  }
  if (!n.IsMap()) {
    out += "~absent";
    return;
  }
  const YAML::Node next = n[segs[k]];
  if (!next.IsDefined()) {
    out += "~absent";
    return;
  }
  path_text(next, segs, k + 1, out);
}

// The text of one declared input of a stage (Stage::reads).
std::string input_text(const design::Design& d, const Options& options, const std::string& what) {
  if (what == "options.topopt") return options.topopt == TopoptMode::three_d ? "3d" : "2d";
  if (what == "options.checks_only") return options.checks_only ? "checks only" : "full";
  // The design file's name: mesh and log paths are relative to its folder, and the `where` of a
  // part, a bench test or a custom motor (file:line) is part of a stage's output.
  if (what == "file") return d.source_file;
  if (!d.root) return "~no root";
  std::vector<std::string> segs;
  for (std::size_t start = 0;;) {
    const std::size_t dot = what.find('.', start);
    segs.push_back(what.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  YAML::Node root;
  root.reset(d.root->yaml());
  std::string out;
  path_text(root, segs, 0, out);
  return out;
}

// The hash of a stage's declared inputs: the tool's version and revision, the stage, each
// declared Design section's text, the named dimensions those texts mention, the upstream
// stages' hashes, and what an Options::reuse put in place of running it.
// `texts` keeps each input's text for the run's later stages (several read `robot`, `motor`, ...).
std::string stage_hash(const Stage& st, const design::Design& d, const Options& options,
                       const std::map<std::string, std::string>& hashes, const std::string& reuse,
                       std::vector<std::string>& reads, std::map<std::string, std::string>& texts) {
  reads.assign(st.reads.begin(), st.reads.end());
  std::string text = std::string("blue ") + tool_version() + " " + build_revision() + "\nstage " + st.key + "\n";
  std::string read_texts;
  for (const std::string& r : st.reads) {
    auto it = texts.find(r);
    if (it == texts.end()) it = texts.emplace(r, input_text(d, options, r)).first;
    read_texts += "read " + r + " = " + it->second + "\n";
  }
  text += read_texts;
  // The named dimensions the declared sections' texts mention (their expressions' names, as
  // resolved values: a dimension written from others carries them), not every one: a moved
  // femur length does not reach the shin's optimization.
  std::set<std::string, std::less<>> words;
  for (std::size_t i = 0; i < read_texts.size();) {
    const auto word_char = [&](std::size_t k, bool first) {
      const unsigned char c = static_cast<unsigned char>(read_texts[k]);
      return std::isalpha(c) || c == '_' || (!first && std::isdigit(c));
    };
    if (!word_char(i, true)) {
      ++i;
      continue;
    }
    std::size_t j = i + 1;
    while (j < read_texts.size() && word_char(j, false)) ++j;
    words.insert(read_texts.substr(i, j - i));
    i = j;
  }
  for (const auto& [name, q] : d.dimensions)
    if (words.count(name)) {
      text += fmt::format("dimension {} = {:a} {}\n", name, q.si, q.dimension.to_string());
      reads.push_back("robot.dimensions." + name);
    }
  // The design's own catalogue files (built-in ones are part of the tool's version): every stage
  // may resolve a name in them, so their contents are an input of every stage.
  if (d.catalogues)
    for (const auto& f : d.catalogues->files) {
      text += "read catalogue " + f.path + " = " + f.sha256 + "\n";
      reads.push_back("catalogue " + f.path);
    }
  for (const std::string& a : st.after) {
    const auto it = hashes.find(a);
    text += "after " + a + " = " + (it == hashes.end() ? std::string("~none") : it->second) + "\n";
  }
  text += "reuse " + reuse + "\n";
  return design::sha256_hex(text);
}

// What Options::reuse puts in place of running `stage` ("" when it runs): the reused run's hash.
std::string reuse_of(const Options& o, const std::string& stage) {
  if (!o.reuse) return "";
  const StageRecord* r = o.reuse->stage(stage);
  const std::string from = r ? r->input_hash : std::string("~unknown");
  if ((stage == "topopt" && o.reuse->topopt) || (stage == "shin_mesh" && o.reuse->shin_mesh) ||
      (stage == "mass" && o.reuse_mass && o.reuse->mass))
    return "reused " + from;
  return "";
}

// The outputs a stage put into the run, from `first_check` and `first_note` on.
std::shared_ptr<const StageOutput> output_of(const Stage& st, const Run& r, const StageRecord& rec,
                                             std::size_t first_check, std::size_t first_note) {
  auto o = std::make_shared<StageOutput>();
  o->record = rec;
  o->checks.assign(r.checks.begin() + static_cast<std::ptrdiff_t>(first_check), r.checks.end());
  o->notes.assign(r.notes.begin() + static_cast<std::ptrdiff_t>(first_note), r.notes.end());
  st.writes(r, o->fields);
  return o;
}

std::string seconds_text(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f s", s);
  return buf;
}

}  // namespace

// Files the stages will read, looked for before the first stage runs (a missing bench log
// found after the shin optimization would cost the user its run time).
void check_input_files(const design::Design& design, bool allow_outside_logs) {
  namespace fs = std::filesystem;
  for (const identify::BenchTestSpec& t : design.tests) {
    const std::string path = identify::resolve_log_path(t, design.source_file);
    try {
      (void)require_input_file(path, "bench log", identify::kMaxBenchLogBytes);
    } catch (const InputError& e) {
      throw InputError(t.where + ".log: " + e.what());
    }
    if (allow_outside_logs) continue;
    // The rule (default): a design's bench logs are read from its folder and below only, links
    // followed, so that a design from elsewhere cannot pull other files into its report.
    std::error_code ec;
    const bool embedded = design.source_file.empty() || design.source_file.front() == '<';
    const fs::path folder = fs::weakly_canonical(
        embedded ? fs::current_path() : fs::absolute(design.source_file).parent_path(), ec);
    const fs::path target = fs::weakly_canonical(fs::absolute(path), ec);
    const fs::path rel = target.lexically_relative(folder);
    if (rel.empty() || *rel.begin() == "..")
      throw InputError(t.where + ".log = " + printable_text(t.log) + ": is " + printable_text(target.string()) +
                       ", outside the design's folder " + printable_text(folder.string()) +
                       "; bench logs are read from the design's folder and below only (pass --allow-outside-logs "
                       "to read it)");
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

  check_input_files(design, options.allow_outside_logs);

  std::map<std::string, std::string> hashes;  // stage key -> hash of its declared inputs
  std::map<std::string, std::string> input_texts;  // declared input -> its text (stage_hash)
  // The stages whose output depends on the run's kind (they read options.checks_only, or read a
  // stage that does): such an output answers only a later run of the same kind.
  std::set<std::string> by_kind;
  Context ctx{design, options, r, progress};
  ctx.hashes = &hashes;
  // The stages that exist for this design (the shin's only with a shin), in table order.
  std::vector<const Stage*> stages;
  for (const Stage* st : kStages)
    if (!st->applies || st->applies(design)) stages.push_back(st);
  std::set<std::string> runs;  // the stages of this run, up to Options::until
  if (!options.until.empty()) {
    std::string names;
    bool found = false;
    for (const Stage* st : kStages) {
      names += std::string(names.empty() ? "" : ", ") + st->key;
      found = found || options.until == st->key;
    }
    if (!found) throw InputError("pipeline option until: no stage '" + options.until + "' (stages: " + names + ")");
    const auto last = std::find_if(stages.begin(), stages.end(), [&](const Stage* st) { return options.until == st->key; });
    if (last != stages.end()) stages.erase(last + 1, stages.end());
    for (const Stage* st : stages) runs.insert(st->key);
    ctx.later = &runs;
  }
  const std::size_t n = stages.size();
  auto send = [&](ProgressEvent::Kind kind, std::size_t i, double seconds, std::string text) {
    if (options.quiet || !progress) return;
    ProgressEvent e;
    e.kind = kind;
    e.stage = stages[i]->key;
    e.index = i + 1;
    e.count = n;
    e.seconds = seconds;
    e.text = std::move(text);
    progress(e);
  };
  for (std::size_t i = 0; i < n; ++i) {
    const Stage& st = *stages[i];
    StageRecord rec;
    rec.key = st.key;
    rec.title = st.title;
    rec.status = StageStatus::ran;
    const std::string tag = "[" + std::to_string(i + 1) + "/" + std::to_string(n) + "] " + st.key;
    send(ProgressEvent::Kind::stage_started, i, 0, tag + ": " + st.title + " ...");
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<std::string> reads;
    rec.input_hash = stage_hash(st, design, options, hashes, reuse_of(options, st.key), reads, input_texts);
    hashes[st.key] = rec.input_hash;
    if (std::find(st.reads.begin(), st.reads.end(), "options.checks_only") != st.reads.end() ||
        std::any_of(st.after.begin(), st.after.end(), [&](const std::string& a) { return by_kind.count(a) > 0; }))
      by_kind.insert(st.key);
    const bool store = options.checks_only || options.store_full_outputs || !by_kind.count(st.key);
    const std::shared_ptr<const StageOutput> hit = options.cache ? options.cache->find(st.key, rec.input_hash) : nullptr;
    if (hit) {  // the same inputs: the same outputs, without running it
      rec = hit->record;
      rec.reused = true;
      for (const Check& c : hit->checks) r.checks.push_back(c);
      for (const Note& n : hit->notes) r.notes.push_back(n);
      st.writes(hit->fields, r);
    } else {
      const std::size_t first_check = r.checks.size(), first_note = r.notes.size();
      st.run(ctx, rec);
      rec.reads = reads;
      for (const std::string& a : st.after)  // the earlier stages this design has
        if (hashes.count(a)) rec.after.push_back(a);
      if (options.cache && store) options.cache->store(st.key, rec.input_hash, output_of(st, r, rec, first_check, first_note));
    }
    rec.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    send(ProgressEvent::Kind::stage_finished, i, rec.seconds,
         tag + ": " + to_string(rec.status) + (rec.detail.empty() ? "" : " (" + rec.detail + ")") + ", " +
             seconds_text(rec.seconds) + (rec.reused ? " (inputs unchanged: cached result)" : ""));
    r.stages.push_back(std::move(rec));
  }
  // Every card's inputs and limit with its source as it flowed: the path the stage read (its
  // design line, a --set, a catalogue entry, the tool's default) or what it is computed from.
  if (!options.checks_only) {
    name_source_paths(r, design);
    trace_sources(r, tool_defaults(design));
  }
  // The failing checks grouped by the driver they share, each with a numeric action.
  if (!options.checks_only) r.causes = find_causes(r, &design);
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

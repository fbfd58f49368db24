// End-to-end tests of a design as one source: a link length moves everything that depends on
// it, loads flow from the dynamics into the belt, shaft and printed-part checks, a design
// without published values says nothing of a paper, contradictions are refused with
// file:line, and reductions of 1 and 3 belt stages run. The program under test is the built
// `blue` (BLUE_EXE).
#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <regex>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "analysis/design/design.hpp"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinRel;
using nlohmann::json;

namespace {

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("blue-flow-test-" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// Runs the built `blue` with `args`; stdout and stderr go to dir/<tag>.out and .err.
int run_blue(const std::string& args, const fs::path& dir, const std::string& tag = "run") {
  const std::string cmd = quote(BLUE_EXE) + " " + args + " >" + quote((dir / (tag + ".out")).string()) + " 2>" +
                          quote((dir / (tag + ".err")).string());
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

// The check of `id` in a results.json, or a null json.
json check_of(const json& results, const std::string& id) {
  for (const auto& c : results["checks"])
    if (c["id"] == id) return c;
  return json();
}

// Distance of the joint `name`'s origin from its parent link frame, from a URDF text.
double urdf_joint_offset(const std::string& urdf, const std::string& name) {
  const std::size_t at = urdf.find("<joint name=\"" + name + "\"");
  REQUIRE(at != std::string::npos);
  const std::size_t o = urdf.find("<origin", at);
  const std::size_t x = urdf.find("xyz=\"", o);
  std::istringstream in(urdf.substr(x + 5, urdf.find('"', x + 5) - x - 5));
  double a = 0, b = 0, c = 0;
  in >> a >> b >> c;
  return std::sqrt(a * a + b * b + c * c);
}

// Removes every key `key` in the tree (maps inside maps and lists).
void remove_key(YAML::Node n, const std::string& key) {
  if (n.IsMap()) {
    if (n[key]) n.remove(key);
    for (auto it = n.begin(); it != n.end(); ++it) remove_key(it->second, key);
  } else if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i) remove_key(n[i], key);
  }
}

// Replaces every text that speaks of the paper (descriptions, sources) by a neutral one.
void scrub_text(YAML::Node n) {
  if (n.IsMap()) {
    for (auto it = n.begin(); it != n.end(); ++it) {
      if (it->second.IsScalar() && it->second.Scalar().find("paper") != std::string::npos) it->second = "as designed";
      else scrub_text(it->second);
    }
  } else if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i) scrub_text(n[i]);
  }
}

// The embedded BLUE design as another team would write it: no published values (no `paper:`
// blocks), no text about the paper (the YAML is re-emitted, so comments go too).
YAML::Node design_without_paper() {
  YAML::Node y = YAML::Load(blue::design::embedded_design_text());
  remove_key(y, "paper");
  y["design"]["name"] = "Test biped";
  y["design"]["source"] = "test team";
  y["design"]["description"] = "a six-joint test biped";
  scrub_text(y);
  return y;
}

void write_yaml(const YAML::Node& y, const fs::path& p) {
  YAML::Emitter e;
  e << y;
  std::ofstream(p) << e.c_str() << '\n';
}

}  // namespace

TEST_CASE("blue check --set robot.dimensions.femur=250mm moves the URDF joint, the femur COM, the femur "
          "lever and the mass",
          "[tools][design][overrides]") {
  const fs::path a = scratch("femur-200"), b = scratch("femur-250");
  REQUIRE(run_blue("check --quiet --out " + quote(a.string()), a) <= 1);
  REQUIRE(run_blue("check --quiet --set robot.dimensions.femur=250mm --out " + quote(b.string()), b) <= 1);
  const json ra = json::parse(read(a / "results.json")), rb = json::parse(read(b / "results.json"));
  // The hip-flexion joint sits on the femur's far end: 0.20 m, then 0.25 m from the knee.
  CHECK_THAT(urdf_joint_offset(read(a / "robot.urdf"), "r_hip_flexion"), WithinRel(0.20, 1e-9));
  CHECK_THAT(urdf_joint_offset(read(b / "robot.urdf"), "r_hip_flexion"), WithinRel(0.25, 1e-9));
  CHECK_THAT(urdf_joint_offset(read(b / "robot.urdf"), "l_knee"), WithinRel(0.25, 1e-9));
  // The femur body's COM moves out with its parts (the plates are centred on femur/2).
  auto body_com_x = [](const json& r, const std::string& name) {
    for (const auto& body : r["mass"]["bodies"])
      if (body["name"] == name) return body["com_m"][0].get<double>();
    FAIL("no body " << name);
    return 0.0;
  };
  CHECK(body_com_x(rb, "A") > body_com_x(ra, "A") + 0.01);
  // The femur stress check's lever is femur - 10 mm: 0.19 m, then 0.24 m.
  auto lever = [](const json& r) {
    const json femur = check_of(r, "femur.allowable_force");
    for (const auto& q : femur["inputs"])
      if (q["name"] == "L") return q["value"].get<double>();
    FAIL("no lever input");
    return 0.0;
  };
  CHECK_THAT(lever(ra), WithinRel(0.19, 1e-9));
  CHECK_THAT(lever(rb), WithinRel(0.24, 1e-9));
  // Longer femur plates weigh more; the provenance names the override.
  CHECK(rb["mass"]["total_mass_kg"].get<double>() > ra["mass"]["total_mass_kg"].get<double>());
  REQUIRE(rb["provenance"]["overrides"].size() == 1);
  CHECK(rb["provenance"]["overrides"][0]["path"] == "robot.dimensions.femur");
  CHECK_THAT(read(b / "report.md"), Contains("--set robot.dimensions.femur=250mm"));
}

TEST_CASE("blue check: every belt, shaft and belt-loaded part check names its load case and torque, "
          "at least the dynamics peak and at most what the actuator delivers",
          "[tools][design][loads]") {
  const fs::path d = scratch("loads");
  REQUIRE(run_blue("check --quiet --json", d) <= 1);
  const json r = json::parse(read(d / "run.out"));
  const json& cases = r["belt"]["load_cases"];
  REQUIRE(cases.size() >= 3);
  double dynamics = -1, stall = -1, governing = -1;
  for (const auto& c : cases) {
    const std::string name = c["name"];
    if (name.rfind("dynamics peak", 0) == 0) dynamics = c["input_torque_Nm"];
    if (name == "motor torque at driver current limit") stall = c["input_torque_Nm"];
    if (c["governing"].get<bool>()) governing = c["input_torque_Nm"];
  }
  REQUIRE(dynamics > 0);
  REQUIRE(stall > 0);
  CHECK(governing >= dynamics);
  CHECK(governing <= stall * (1 + 1e-12));  // no check uses more than the actuator delivers
  int loaded = 0;
  for (const auto& c : r["checks"]) {
    const std::string id = c["id"];
    const bool needs = (id.rfind("belt.", 0) == 0 && id.find(".tension") != std::string::npos) ||
                       id.rfind("transmission_shaft.", 0) == 0 || id.rfind("internal_shaft.", 0) == 0 ||
                       id == "base.allowable_force";
    if (!needs) continue;
    ++loaded;
    INFO(id);
    REQUIRE(c.contains("load_case"));
    REQUIRE(c.contains("torque_Nm"));
    CHECK(c["torque_Nm"].get<double>() > 0);
  }
  CHECK(loaded >= 8);
  // The stage-1 tension uses the governing torque on the motor pulley.
  CHECK_THAT(check_of(r, "belt.stage1.tension")["torque_Nm"].get<double>(), WithinRel(governing, 1e-12));
  // One requirement, one verdict: the operating torque is judged once, on the dynamics demand.
  const json op = check_of(r, "requirement.operating_torque");
  CHECK_THAT(op["load_case"].get<std::string>(), Contains("dynamics peak"));
  for (const auto& c : r["checks"]) CHECK(c["id"].get<std::string>().find("paper_max_torque") == std::string::npos);
  // The design's operating point is checked against what the actuator delivers.
  CHECK(check_of(r, "transmission.operating_point").is_object());
}

TEST_CASE("blue check: a design without published values produces reports with no word 'paper'",
          "[tools][design][wording]") {
  const fs::path d = scratch("generic");
  write_yaml(design_without_paper(), d / "robot.yaml");
  const int rc = run_blue("check " + quote((d / "robot.yaml").string()) + " --quiet --out " + quote((d / "out").string()), d);
  INFO(read(d / "run.err"));
  REQUIRE(rc <= 1);
  auto lower = [](std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
  };
  for (const char* f : {"report.html", "report.md"}) {
    const std::string text = lower(read(d / "out" / f));
    const std::size_t at = text.find("paper");
    INFO(f << ": ..." << (at == std::string::npos ? "" : text.substr(at > 120 ? at - 120 : 0, 240)) << "...");
    CHECK(at == std::string::npos);
  }
  CHECK(lower(read(d / "run.out")).find("paper") == std::string::npos);
  // results.json keeps its keys (paper_value: null is part of its interface), but no text in it
  // speaks of a paper.
  std::function<void(const json&, const std::string&)> walk = [&](const json& j, const std::string& path) {
    if (j.is_string()) {
      INFO(path << " = " << j.get<std::string>());
      CHECK(lower(j.get<std::string>()).find("paper") == std::string::npos);
    } else if (j.is_object()) {
      for (auto it = j.begin(); it != j.end(); ++it) walk(it.value(), path + "." + it.key());
    } else if (j.is_array()) {
      for (std::size_t i = 0; i < j.size(); ++i) walk(j[i], path + "[" + std::to_string(i) + "]");
    }
  };
  walk(json::parse(read(d / "out" / "results.json")), "$");
}

TEST_CASE("blue check: reductions of one and of three belt stages run end to end", "[tools][design][belt]") {
  for (const int n : {1, 3}) {
    const fs::path d = scratch("stages-" + std::to_string(n));
    YAML::Node y = design_without_paper();
    YAML::Node t = y["transmission"];
    if (n == 1) {
      YAML::Node one = YAML::Clone(t["stages"][0]);
      one["belt"] = "116XL";
      one["driven_teeth"] = 40;
      YAML::Node stages(YAML::NodeType::Sequence);
      stages.push_back(one);
      t["stages"] = stages;
      t.remove("transmission_shaft");
      t.remove("internal_shaft");
      if (y["printed_parts"]["base"]) y["printed_parts"]["base"]["load_from_belt"] = "stage1";
    } else {
      YAML::Node third = YAML::Clone(t["stages"][0]);
      third["name"] = "stage3";
      third["driver_teeth"] = 20;
      third["driven_teeth"] = 20;
      t["stages"].push_back(third);
    }
    write_yaml(y, d / "robot.yaml");
    const int rc = run_blue("check " + quote((d / "robot.yaml").string()) + " --quiet --json", d);
    INFO(n << " stages: " << read(d / "run.err"));
    REQUIRE(rc <= 1);
    const json r = json::parse(read(d / "run.out"));
    CHECK(r["belt"]["stages"].size() == static_cast<std::size_t>(n));
    CHECK(check_of(r, "belt.stage" + std::to_string(n) + ".tension").is_object());
    CHECK(r["belt"]["rows"][0]["shaft_rpm"].size() == static_cast<std::size_t>(n + 1));
  }
}

TEST_CASE("blue check: contradictions between sections give exit 2 with file:line", "[tools][design][lint]") {
  const std::string text = blue::design::embedded_design_text();
  auto with = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    const std::size_t p = t.find(from);
    REQUIRE(p != std::string::npos);
    t.replace(p, from.size(), to);
    return t;
  };
  const fs::path d = scratch("lint");
  struct Case {
    const char* name;
    std::string text;
    const char* expect;
  };
  const Case cases[] = {
      {"duplicate key", with("  input_power: 8 W", "  input_power: 32 W\n  input_power: 8 W"), "appears twice"},
      {"hole outside the shin domain", with("    lower: {x: shin_width/2, y: shin_end_margin,", "    lower: {x: shin_width/2, y: shin,"),
       "lies outside the domain"},
  };
  for (const Case& c : cases) {
    std::ofstream(d / "d.yaml") << c.text;
    INFO(c.name);
    CHECK(run_blue("check " + quote((d / "d.yaml").string()) + " --quiet", d) == 2);
    const std::string err = read(d / "run.err");
    CHECK_THAT(err, Contains(c.expect));
    CHECK(std::regex_search(err, std::regex(R"(d\.yaml:[0-9]+:)")));
  }
  // The DH link made longer while the parts keep their literal 200 mm positions: the femur's
  // actuator parts no longer reach the hip joint.
  std::string longer = with("    - {name: r_hip_flexion,   body: B, a: femur,", "    - {name: r_hip_flexion,   body: B, a: 0.25 m,");
  std::ofstream(d / "d.yaml") << longer;
  CHECK(run_blue("check " + quote((d / "d.yaml").string()) + " --quiet", d) == 2);
  const std::string err = read(d / "run.err");
  CHECK_THAT(err, Contains("short of the joint it carries") && Contains("r_hip_flexion"));
  CHECK(std::regex_search(err, std::regex(R"(d\.yaml:[0-9]+:)")));
}

TEST_CASE("blue migrate: a design that states the belt stages twice becomes one source, comments kept",
          "[tools][design][migrate]") {
  // The earlier schema: motor.belt_efficiency and motor.belt_stages beside lossless stages.
  std::string old = blue::design::embedded_design_text();
  const std::string eff = "efficiency: 98 %";
  for (std::size_t p = old.find(eff); p != std::string::npos; p = old.find(eff, p))
    old.replace(p, eff.size(), "efficiency: 100 %");
  const std::size_t motor = old.find("\nmotor:\n");
  REQUIRE(motor != std::string::npos);
  old.insert(old.find('\n', motor + 8) + 1,
             "  belt_efficiency: 0.96             # assumed: 0.98 per stage\n"
             "  belt_stages:                      # fallback tooth counts\n"
             "    - {driver_teeth: 15, driven_teeth: 20}   # assumed\n"
             "    - {driver_teeth: 21, driven_teeth: 40}   # assumed\n");
  const fs::path d = scratch("migrate");
  std::ofstream(d / "old.yaml") << old;
  // As it is, the old file contradicts itself (0.96 vs two lossless stages): refused.
  CHECK(run_blue("check " + quote((d / "old.yaml").string()) + " --quiet", d, "old") == 2);
  CHECK_THAT(read(d / "old.err"), Contains("motor.belt_efficiency") && Contains("blue migrate"));
  REQUIRE(run_blue("migrate " + quote((d / "old.yaml").string()) + " " + quote((d / "new.yaml").string()), d) == 0);
  const std::string migrated = read(d / "new.yaml");
  CHECK(migrated.find("belt_stages") == std::string::npos);
  CHECK(migrated.find("belt_efficiency:") == std::string::npos);
  CHECK_THAT(migrated, Contains("# assumed: omega_axle/omega_int = 0.75"));  // a comment kept in place
  const auto design = blue::design::load_design_file((d / "new.yaml").string());
  double eta = 1.0;
  for (const auto& s : design.transmission->stages) eta *= s.efficiency;
  CHECK_THAT(eta, WithinRel(0.96, 1e-3));  // printed to 4 digits per stage
  CHECK(run_blue("migrate " + quote((d / "old.yaml").string()) + " " + quote((d / "old.yaml").string()), d, "same") == 2);
}

TEST_CASE("blue motors --list and blue materials --list print every catalogue field with its source",
          "[tools][design][catalogue]") {
  const fs::path d = scratch("catalogue");
  REQUIRE(run_blue("motors --list --json", d, "motors") == 0);
  const json m = json::parse(read(d / "motors.out"));
  REQUIRE(!m["motors"].empty());
  for (const auto& e : m["motors"])
    for (const char* k : {"name", "source", "rated_voltage_V", "gear_ratio", "no_load_speed_rpm", "stall_torque_Nm",
                          "stall_current_A", "continuous_current_A", "rotor_inertia_kg_m2"})
      CHECK(e.contains(k));
  REQUIRE(run_blue("motors --list", d, "motors_text") == 0);
  CHECK_THAT(read(d / "motors_text.out"), Contains("pololu_37d_12v_70") && Contains("stall_torque"));
  REQUIRE(run_blue("materials --list --json", d, "materials") == 0);
  const json mat = json::parse(read(d / "materials.out"));
  bool pla = false;
  for (const auto& e : mat["materials"]) pla |= e["name"] == "pla";
  CHECK(pla);
  REQUIRE(run_blue("materials --list", d, "materials_text") == 0);
  CHECK_THAT(read(d / "materials_text.out"), Contains("silver_steel"));
  // The same --set on the other subcommands that take a design.
  REQUIRE(run_blue("dynamics --q '0,0,0,0,0,0' --json --fallback-inertia --set robot.dimensions.femur=250mm", d,
                   "dyn") == 0);
  CHECK(run_blue("motors --set robot.dimensions.femr=250mm", d, "bad") == 2);
  CHECK_THAT(read(d / "bad.err"), Contains("did you mean 'femur'?"));
}

TEST_CASE("blue check: the shin is checked under the design's cases and the stance wrenches from the dynamics, "
          "and a shin loaded 30x beyond the paper's 150 N fails shin.strength",
          "[tools][design][shin]") {
  const fs::path d = scratch("shin");
  REQUIRE(run_blue("check --quiet --json", d) <= 1);
  const json r = json::parse(read(d / "run.out"));
  for (const char* id : {"shin.strength", "shin.stiffness", "shin.mass_saving", "shin.solid_strength"}) {
    INFO(id);
    CHECK(check_of(r, id).is_object());
  }
  // The embedded design's cases, then the `from: dynamics` ones, each with its source.
  const json& cases = r["shin"]["load_cases"];
  REQUIRE(cases.size() >= 4);
  CHECK(cases[0]["name"] == "axial");
  CHECK(cases[0]["source"] == "design");
  int from_dynamics = 0;
  const double weight = check_of(r, "mass.total_weight")["value"].get<double>();
  for (const auto& c : cases)
    if (c["source"].get<std::string>().rfind("dynamics:", 0) == 0) {
      ++from_dynamics;
      // The ground's force on the stance foot in the design's motions: loaded in every case
      // (double support shares the weight between the point feet, so a case may carry about half).
      CHECK(c["force_N"].get<double>() > 0.4 * weight);
      // The largest in-plane force is taken in single support: the whole weight on one point foot.
      if (c["name"] == "stance_peak_force") CHECK(c["force_N"].get<double>() >= 0.99 * weight);
    }
  CHECK(from_dynamics >= 2);
  // The solid domain is heavier and stiffer than the optimized shin.
  CHECK(r["shin"]["solid"]["mass_kg"].get<double>() > r["shin"]["optimized"]["mass_kg"].get<double>());
  CHECK(r["shin"]["solid"]["max_von_mises_Pa"].get<double>() < r["shin"]["optimized"]["max_von_mises_Pa"].get<double>());
  // 30 x the paper's 150 N: the optimized shin must fail its strength check (the issue's bad-load case).
  REQUIRE(run_blue("check --quiet --json --set shin.load_cases.axial.force=4500N", d, "heavy") == 1);
  const json h = json::parse(read(d / "heavy.out"));
  CHECK(check_of(h, "shin.strength")["verdict"] == "fail");
  CHECK(check_of(h, "shin.strength")["value"].get<double>() > check_of(h, "shin.strength")["limit"].get<double>());
}

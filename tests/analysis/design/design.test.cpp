#include "analysis/design/design.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "core/input_error.hpp"

using Catch::Matchers::Contains;
using Catch::Matchers::WithinRel;
using blue::design::load_design_text;

namespace {
const std::string kMinimal = R"(design:
  name: test
requirements:
  max_operating_torque: 2 N*m
  min_output_speed: 70 rpm
)";
}

TEST_CASE("design: the embedded BLUE design loads with the paper's requirements", "[analysis][design][paper]") {
  const auto d = blue::design::load_embedded_design();
  CHECK(d.name == "BLUE");
  // Paper, "Design requirements": operating torque <= 2 Nm, 70 RPM at each actuator output.
  CHECK_THAT(d.requirements.max_operating_torque, WithinRel(2.0, 1e-15));
  CHECK_THAT(d.requirements.min_output_speed, WithinRel(70 * 2 * M_PI / 60, 1e-15));
  CHECK(d.sha256.size() == 64);
  CHECK(d.materials.count("pla_90") == 1);
}

TEST_CASE("design: sha256 matches the FIPS 180-4 test vectors", "[analysis][design][closed-form]") {
  CHECK(blue::design::sha256_hex("abc") == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  CHECK(blue::design::sha256_hex("") == "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  CHECK(blue::design::sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq") ==
        "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}

TEST_CASE("design: errors name file, line, field path and value", "[analysis][design][errors]") {
  CHECK_THROWS_WITH(load_design_text(kMinimal + "environment:\n  gravity: 9.81\n", "d.yaml"),
                    Contains("d.yaml:7: environment.gravity = 9.81") && Contains("no unit"));
  CHECK_THROWS_WITH(load_design_text(kMinimal + "environment:\n  gravty: 9.81 m/s^2\n", "d.yaml"),
                    Contains("unknown key 'gravty'") && Contains("did you mean 'gravity'"));
  CHECK_THROWS_WITH(load_design_text(kMinimal + "envirnment:\n  gravity: 9.81 m/s^2\n", "d.yaml"),
                    Contains("did you mean 'environment'"));
  CHECK_THROWS_WITH(load_design_text(kMinimal + "environment:\n  gravity: -9.81 m/s^2\n", "d.yaml"),
                    Contains("must be > 0"));
  CHECK_THROWS_WITH(load_design_text(kMinimal + "environment:\n  gravity: nan m/s^2\n", "d.yaml"),
                    Contains("finite"));
  CHECK_THROWS_WITH(load_design_text(kMinimal + "environment:\n  gravity: 9.81 parsecs\n", "d.yaml"),
                    Contains("unknown unit"));
  CHECK_THROWS_WITH(load_design_text("design: [1, 2\n", "bad.yaml"), Contains("bad.yaml") && Contains("YAML"));
  CHECK_THROWS_WITH(load_design_text("design:\n  name: x\n", "d.yaml"), Contains("missing required field 'requirements'"));
}

TEST_CASE("design: a material may extend a built-in entry", "[analysis][design]") {
  const auto d = load_design_text(kMinimal + "materials:\n  myal:\n    base: aluminium_6061_t6\n    yield_strength: 250 MPa\n", "d.yaml");
  CHECK_THAT(d.materials.at("myal").yield_strength, WithinRel(250e6, 1e-15));
  CHECK_THAT(d.materials.at("myal").density, WithinRel(2700.0, 1e-15));
  CHECK_THROWS_WITH(load_design_text(kMinimal + "materials:\n  x:\n    base: alumnium_6061_t6\n", "d.yaml"),
                    Contains("did you mean 'aluminium_6061_t6'"));
}

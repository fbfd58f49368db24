"""blue.load_design: the design loader with `set=` overrides, against the file itself, an
independent SHA-256 and the `blue` program's own error messages."""
import hashlib

import pytest

import blue


def test_embedded_design_loads_with_its_dimensions():
    d = blue.load_design()
    assert d.source_file == "<embedded BLUE design>"
    assert d.sha256 == hashlib.sha256(d.text.encode()).hexdigest()
    assert d.overrides == []
    # robot.dimensions.femur is written "0.20 m" (or an equivalent) in the file: its SI value.
    assert d.quantity("robot.dimensions.femur") == pytest.approx(0.20, rel=1e-12)
    assert d.dimensions["femur"] == pytest.approx(0.20, rel=1e-12)


def test_design_file_loads_as_written(source_dir):
    path = source_dir / "examples" / "mini-biped.yaml"
    d = blue.load_design(str(path))
    text = path.read_bytes()
    assert d.text.encode() == text
    assert d.sha256 == hashlib.sha256(text).hexdigest()
    assert d.source_file == str(path)
    # os.PathLike works as well as str
    assert blue.load_design(path).sha256 == d.sha256


def test_set_changes_a_value_and_what_depends_on_it():
    d = blue.load_design(set={"robot.dimensions.femur": "250mm", "shin.volume_fraction": 0.4})
    assert d.overrides == [("robot.dimensions.femur", "250mm"), ("shin.volume_fraction", "0.4")]
    assert d.value("robot.dimensions.femur") == "250mm"
    assert d.dimensions["femur"] == pytest.approx(0.25, rel=1e-12)
    assert d.quantity("shin.volume_fraction") == pytest.approx(0.4, rel=1e-12)
    # the text is the file's: overrides are applied to the parsed file, not written into it
    assert d.text == blue.load_design().text
    # the list form is the CLI's KEY=VALUE
    d2 = blue.load_design(set=["robot.dimensions.femur=250mm"])
    assert d2.dimensions["femur"] == pytest.approx(0.25, rel=1e-12)


@pytest.mark.parametrize("key, value", [
    ("robot.dimensionz.femur", "250mm"),    # a misspelled key: the nearest one is suggested
    ("robot.dimensions.femur", "250 kg"),   # the wrong dimension
    ("shin.volume_fraction", "1.5"),        # outside the rule of the section
])
def test_bad_set_raises_the_cli_message(run_blue, key, value):
    code, doc = run_blue("check", "--set", f"{key}={value}")
    assert code == 2
    with pytest.raises(blue.InputError) as e:
        blue.load_design(set={key: value})
    assert isinstance(e.value, ValueError)
    assert str(e.value) == doc["error"]["message"]


def test_bad_path_and_bad_set_type_raise_input_error():
    with pytest.raises(blue.InputError, match="no-such-design.yaml: cannot open design file"):
        blue.load_design("no-such-design.yaml")
    with pytest.raises(blue.InputError, match="a value must be a str"):
        blue.load_design(set={"robot.dimensions.femur": [1, 2]})
    with pytest.raises(blue.InputError, match="no such value"):
        blue.load_design().value("robot.dimensions.no_such_length")

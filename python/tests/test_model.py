"""Loading, read-only attributes, pickling, and bad input as Python
exceptions carrying the command line's one-line messages."""
import os
import pickle
import subprocess

import numpy as np
import pytest

import eom
from conftest import EOM, example, random_state, robot


def test_attributes_of_a_urdf_robot():
    model = eom.load_model(robot("panda.urdf"))
    assert (model.name, model.nq, model.nv, model.nu) == ("panda", 9, 9, 9)
    assert model.coordinate_name[0] == "panda_joint1" and len(model.velocity_name) == 9
    assert model.joint_type[1] == "revolute"
    assert np.all(model.position_lower < model.position_upper)
    assert model.position_lower[0] == pytest.approx(-2.8973)  # panda.urdf's joint1 limit
    assert model.effort_limit[0] == pytest.approx(87)
    assert model.neutral().shape == (9,)
    with pytest.raises(AttributeError):
        model.nq = 3  # read-only
    arr = model.link_com
    arr[0, 0] = 99.0  # a copy: the model does not change
    assert model.link_com[0, 0] != 99.0


def test_floating_base_and_parameters():
    solo = eom.load_model(robot("solo12.urdf"), floating_base=True)
    assert (solo.nq, solo.nv) == (19, 18)
    assert solo.free_joint_count() == 1
    np.testing.assert_array_equal(solo.neutral()[3:7], [0, 0, 0, 1])
    heavy = eom.load_model(example("three_link.yaml"), set={"m_torso": 12})
    light = eom.load_model(example("three_link.yaml"))
    assert heavy.total_mass() - light.total_mass() == pytest.approx(2.0)


def test_models_pickle_with_every_field(rng):
    model = eom.load_model(example("three_link.yaml"))  # has contacts and a relabel map
    copy = pickle.loads(pickle.dumps(model))
    for name in ["name", "nq", "nv", "nu", "nlink", "ncontact", "ncontact_row", "link_name", "link_parent", "joint_type",
                 "coordinate_name", "velocity_name", "input_name", "contact_name", "frame_name", "link_mass", "has_relabel"]:
        assert getattr(copy, name) == getattr(model, name), name
    for name in ["link_com", "link_inertia", "joint_axis", "gravity", "input_matrix", "position_lower", "effort_limit"]:
        np.testing.assert_array_equal(getattr(copy, name), getattr(model, name))
    a, b = eom.Data(model), eom.Data(copy)
    q, qd, qdd = random_state(model, rng)
    for f, args in [(eom.compute_mass_matrix, (q,)), (eom.compute_inverse_dynamics, (q, qd, qdd)),
                    (eom.compute_coriolis_matrix, (q, qd)), (eom.compute_impact, (q, qd, ["foot2"]))]:
        np.testing.assert_array_equal(f(model, a, *args), f(copy, b, *args))
    np.testing.assert_array_equal(eom.apply_relabel(model, q, qd)[0], eom.apply_relabel(copy, q, qd)[0])
    solo = eom.load_model(robot("solo12.urdf"), floating_base=True)
    eom.add_contact(solo, "FL", "FL_FOOT", [0, 0, 0])
    solo2 = pickle.loads(pickle.dumps(solo))
    q, qd, _ = random_state(solo, rng)
    a, b = eom.Data(solo), eom.Data(solo2)
    eom.compute_contact_kinematics(solo, a, q, qd)
    eom.compute_contact_kinematics(solo2, b, q, qd)
    np.testing.assert_array_equal(a.contact_J, b.contact_J)
    np.testing.assert_array_equal(eom.compute_frame_jacobian(solo, a, q, "FL_FOOT"), eom.compute_frame_jacobian(solo2, b, q, "FL_FOOT"))


def test_a_tampered_pickle_is_refused():
    model = eom.load_model(example("three_link.yaml"))
    state = model.__getstate__()
    state[0]["link_parent"] = [5] * model.nlink
    broken = eom.Model.__new__(eom.Model)
    with pytest.raises(eom.ArgumentError, match="parents first"):
        broken.__setstate__(state)


def cli_error(*args):
    out = subprocess.run([EOM, *args], capture_output=True, text=True)
    assert out.returncode == 2
    return out.stderr.strip()


@pytest.mark.parametrize("text,where", [
    ("name: x\nlinks:\n  - name: a\n    parent: world\n    joint: {type: revolute, axis: [0, 0, 1]}\n    mass: -1\n", ":6:"),  # a negative mass, at its line
    ("name: x\nlinks: [\n", ":"),                                               # broken YAML
    ("\xff\xfe not utf-8", ":"),                                                # invalid UTF-8
])
def test_bad_model_files_raise_input_error_with_the_clis_message(tmp_path, text, where):
    path = tmp_path / "bad.yaml"
    path.write_bytes(text.encode("latin-1"))
    with pytest.raises(eom.InputError) as e:
        eom.load_model(str(path))
    assert isinstance(e.value, ValueError)
    assert str(e.value).startswith(str(path) + where)
    assert e.value.file == str(path) and "\n" not in str(e.value)
    cli = cli_error("eval", str(path), "--q", "0")
    assert cli == str(e.value)  # the same line the command line prints


def test_hostile_paths(tmp_path):
    for path in [str(tmp_path), "/dev/zero", str(tmp_path / "missing.urdf")]:
        with pytest.raises(eom.InputError) as e:
            eom.load_model(path)
        assert path in str(e.value)


def test_bad_arguments_raise_argument_error():
    model = eom.load_model(example("three_link.yaml"))
    data = eom.Data(model)
    with pytest.raises(eom.ArgumentError, match="q has 3 entries"):
        eom.compute_mass_matrix(model, data, np.zeros(3))
    with pytest.raises(eom.ArgumentError, match="no link 'torsoo'.*torso"):
        eom.compute_link_jacobian(model, data, np.zeros(5), "torsoo")
    with pytest.raises(eom.ArgumentError, match="out of range"):
        eom.compute_link_jacobian(model, data, np.zeros(5), 17)
    with pytest.raises(eom.ArgumentError, match="foot"):
        eom.compute_impact(model, data, np.zeros(5), np.zeros(5), ["foot3"])
    other = eom.load_model(robot("panda.urdf"))
    with pytest.raises(eom.ArgumentError, match="data was made for another model"):
        eom.compute_gravity(other, data, other.neutral())
    with pytest.raises(eom.InputError, match="unknown parameter|m_torsoo"):
        eom.load_model(example("three_link.yaml"), set={"m_torsoo": 3})
    with pytest.raises(TypeError):
        eom.compute_gravity(model, data, "not numbers")
    with pytest.raises(eom.ArgumentError):
        eom.compute_gravity(model, data, np.full(5, np.nan))


def test_urdf_warnings_become_python_warnings(tmp_path):
    urdf = tmp_path / "placeholder.urdf"
    urdf.write_text('<robot name="r"><link name="base"/><link name="a"><inertial><mass value="1"/>'
                    '<inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0.001"/></inertial></link>'
                    '<joint name="j" type="revolute"><parent link="base"/><child link="a"/><axis xyz="0 0 1"/>'
                    '<limit lower="-1" upper="1" effort="1" velocity="1"/></joint></robot>')
    with pytest.warns(UserWarning, match="placeholder.urdf"):
        eom.load_model(str(urdf))
    with pytest.raises(eom.InputError):
        eom.load_model(str(urdf), strict=True)


def test_help_reads_well():
    assert "Mass matrix" in eom.compute_mass_matrix.__doc__
    assert "model" in eom.compute_mass_matrix.__doc__ and "data" in eom.compute_mass_matrix.__doc__
    assert "no copy" in eom.Data.__doc__
    assert "load_model" in eom.__doc__

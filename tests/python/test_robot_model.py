"""braver.RobotModel equals `braver model --random SEED --json` (the C++ model behind the CLI)."""
import json

import numpy as np
import pytest

import braver


@pytest.mark.parametrize("seed", [1, 7, 42, 1234])
def test_model_equals_the_cli_json_at_seeded_states(run_cli, seed):
    ref = json.loads(run_cli("model", "--random", seed, "--json").stdout)
    m = braver.RobotModel()
    assert m.joint_names == ref["joint_names"]
    m.update(np.array(ref["q"]), np.array(ref["v"]))
    left, right = ref["foot_links"]
    # The JSON prints 17 significant digits: equal to the last bit up to that rounding.
    tol = dict(rtol=1e-15, atol=1e-15)
    assert m.mass == pytest.approx(ref["mass"], rel=1e-15)
    np.testing.assert_allclose(m.M, np.array(ref["M"]), **tol)
    np.testing.assert_allclose(m.h, np.array(ref["h"]), **tol)
    np.testing.assert_allclose(m.com, np.array(ref["com"]), **tol)
    np.testing.assert_allclose(m.J_com, np.array(ref["J_com"]), **tol)
    np.testing.assert_allclose(m.foot_position(left), ref["p_left_foot"], **tol)
    np.testing.assert_allclose(m.foot_position(right), ref["p_right_foot"], **tol)
    np.testing.assert_allclose(m.foot_jacobian(left), np.array(ref["J_left_foot"]), **tol)
    np.testing.assert_allclose(m.foot_jacobian(right), np.array(ref["J_right_foot"]), **tol)
    np.testing.assert_allclose(m.foot_jacobian_dot_v(left), ref["Jdotv_left_foot"], **tol)
    np.testing.assert_allclose(m.foot_jacobian_dot_v(right), ref["Jdotv_right_foot"], **tol)
    assert m.M.shape == (12, 12) and m.J_com.shape == (3, 12)


def test_model_physics_at_rest():
    # Independent of the C++: at rest h is gravity only, and the linear rows of h are m g z.
    m = braver.RobotModel()
    q = np.zeros(13)
    q[3] = 1.0
    q[7:] = [0.0, -0.7, 1.3, 0.0, -0.7, 1.3]
    m.update(q, np.zeros(12))
    assert m.mass == pytest.approx(8.6, abs=0.01)
    np.testing.assert_allclose(m.h[3:6], [0.0, 0.0, m.mass * 9.81], atol=1e-12)
    np.testing.assert_allclose(m.M, m.M.T, atol=1e-14)
    assert np.all(np.linalg.eigvalsh(m.M) > 0)
    np.testing.assert_allclose(m.M[3:6, 3:6], m.mass * np.eye(3), atol=1e-12)


def test_bad_inputs_are_errors():
    m = braver.RobotModel()
    with pytest.raises(braver.InputError, match=r"RobotModel.update: q: expected 13 numbers"):
        m.update(np.zeros(12), np.zeros(12))
    q = np.zeros(13)
    q[3] = 1.0
    with pytest.raises(braver.InputError, match=r"finite"):
        m.update(q, np.full(12, np.nan))
    with pytest.raises(braver.InputError, match=r"no foot 'toe'"):
        m.foot_position("toe")
    with pytest.raises(braver.InputError):
        braver.RobotModel("/no/such.urdf")

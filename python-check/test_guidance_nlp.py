"""Issue 5 (guidance): the harness's energy-optimal 6-DOF NLP solution vs an independent
scipy SLSQP solve of the same NLP on an independent numpy propagation.

``<repo>/target/release/harness --runs-dir <tmp> guidance nlp --phase closing --name nlp`` (or
``$HARNESS_BIN``) writes ``<tmp>/nlp/problem.json``: the problem (epoch, t_f, the 26-element
initial state, spacecraft, force switches, ephemeris file, parametrisation, terminal
conditions, bound nodes, speed path constraint) and the Rust solution ``result`` (p, cost,
dv, iterations, status, con_violation). A missing binary or subcommand is a FAILURE.
(``$GUIDANCE_NLP_JSON`` points the tests at a JSON file instead -- for development only,
e.g. the fixture written by ``reference.guidance.make_dev_problem``.)

Reference: reference.guidance (paper §3, eqs. 15-24; FER4BP through reference.dynamics,
attitude through reference.attitude; Earth/Sun from jplephem SPK on the problem's .bsp,
CubicSpline-interpolated). Checks:
  * the ephemeris interpolation error (< 1 mm) and the variational sensitivities used
    as SLSQP gradients (vs central differences);
  * the Rust p propagated here: terminal residuals < 1e-3 m, < 1e-6 m/s, H < 1e-8,
    |δω_ε| < 1e-7 rad/s, the control bounds and the path constraints hold (speed seen in
    the target body frame, keep-out sphere, corridor, at k interior nodes i/(k+1) as in
    fmus/rendezvous/src/nlp.rs), and its cost (closed-form / Gauss-Legendre quadrature
    here) equals result.cost to 1e-6;
  * our own SLSQP solve from zero coefficients: converged, its own terminal residuals are
    tiny, and its cost agrees with result.cost to < 1 %.
"""
from __future__ import annotations

import json
import os
import pathlib
import subprocess
import time

import numpy as np
import pytest

from reference import guidance as G

REPO = pathlib.Path(__file__).resolve().parent.parent
HARNESS = pathlib.Path(os.environ.get("HARNESS_BIN", REPO / "target" / "release" / "harness"))
DEV_JSON = os.environ.get("GUIDANCE_NLP_JSON")
BUILD = "run `cargo build --release -p harness`"

TOL_X = 1e-3       # m
TOL_V = 1e-6       # m/s
TOL_H = 1e-8
TOL_W = 1e-7       # rad/s (not in the issue; to be confirmed against the Rust tolerance)
TOL_COST_EVAL = 1e-6
# path rows c >= 0 scaled to O(1): speed 1 - |v_B|^2/v_max^2, keep-out |x|/R - 1,
# corridor 1 - |e|^2/r^2 (relative 1e-5 = 2 mm on the 200 m keep-out sphere)
TOL_PATH = 1e-5
TOL_COST_SOLVE = 1e-2


@pytest.fixture(scope="module")
def problem_json(tmp_path_factory):
    if DEV_JSON:
        return json.loads(pathlib.Path(DEV_JSON).read_text())
    if not HARNESS.is_file():
        pytest.fail(f"{HARNESS} not found: {BUILD}", pytrace=False)
    out = tmp_path_factory.mktemp("guidance_nlp")
    t = time.perf_counter()
    p = subprocess.run([str(HARNESS), "--runs-dir", str(out), "guidance", "nlp", "--phase", "closing", "--name", "nlp"],
                       capture_output=True, text=True, timeout=180)
    f = out / "nlp" / "problem.json"
    if p.returncode != 0 or not f.is_file():
        pytest.fail(f"`harness guidance nlp --phase closing` failed (rc {p.returncode}; "
                    f"{BUILD} with the guidance subcommand):\n{p.stderr[-2000:]}{p.stdout[-1000:]}",
                    pytrace=False)
    print(f"harness guidance nlp: {time.perf_counter() - t:.1f} s")
    return json.loads(f.read_text())


@pytest.fixture(scope="module")
def prob(problem_json):
    t = time.perf_counter()
    pr = G.Problem(problem_json)
    pr.target()
    print(f"problem setup + target propagation: {time.perf_counter() - t:.2f} s; "
          f"sunlit arc: {pr.sunlit}; notes: {problem_json.get('notes')!r}")
    return pr


@pytest.fixture(scope="module")
def rust_p(problem_json, prob):
    p = np.asarray(problem_json["result"]["p"], float)
    assert len(p) == prob.par.n, f"len(p) = {len(p)}, expected {prob.par.n}"
    return p


@pytest.fixture(scope="module")
def rust_eval(prob, rust_p):
    t = time.perf_counter()
    ev = prob.evaluate(rust_p)
    print(f"evaluation of the Rust p: {time.perf_counter() - t:.2f} s")
    return ev


@pytest.fixture(scope="module")
def own(prob):
    t = time.perf_counter()
    p, info = prob.solve()
    dt = time.perf_counter() - t
    ev = prob.evaluate(p)
    print(f"own SLSQP solve: {dt:.1f} s; translational block {info['trans']['nit']} iterations "
          f"({info['trans']['nprop']} propagations), rotational block {info['rot']['nit']} "
          f"iterations ({info['rot']['nprop']} propagations)")
    return p, info, ev


def _residual_msg(ev):
    return (f"|x_err| = {np.linalg.norm(ev['x_err']):.3e} m, |v_err| = "
            f"{np.linalg.norm(ev['v_err']):.3e} m/s, H = {ev['H']:.3e}, |dq_vec| = "
            f"{np.linalg.norm(ev['dq_vec']):.3e}, |dw_err| = {np.linalg.norm(ev['dw_err']):.3e} rad/s")


def _path_msg(ev):
    keys = ("path_min", "speed_max_nodes", "min_range_nodes", "corridor_max_nodes")
    return ", ".join(f"{k} {ev[k]:.6g}" for k in keys if k in ev) or "none"


def test_problem_json(problem_json, prob):
    js = problem_json
    assert len(js["state0"]) == 26
    assert js["tf_free"] is False
    assert prob.tf > 0
    res = js["result"]
    p = np.asarray(res["p"], float)
    assert len(p) == prob.par.n
    assert p[-1] == pytest.approx(prob.tf, rel=1e-12), "with tf fixed, p[-1] must equal tf"
    status = str(res["status"]).lower()
    print(f"result: status {res['status']!r}, {res['iterations']} iterations, "
          f"con_violation {res['con_violation']:.3e}, cost {res['cost']!r}, dv {res.get('dv')!r}")
    assert not any(w in status for w in ("fail", "error", "diverg", "infeas", "limit")), res["status"]
    for q in (prob.qT0, prob.qC0, prob.dq_d):
        assert abs(np.linalg.norm(q) - 1.0) < 1e-9


def test_ephemeris_interpolation(prob):
    """CubicSpline of the SPK positions vs jplephem itself at the mid-points (< 1 mm),
    and the SPK file vs the de421 package's legacy arrays (same DE421 data)."""
    from reference.ephem import legacy

    err = prob.eph.max_interp_error()
    ts = prob.t0 + prob.tf * np.linspace(0.0, 1.0, 5)
    d = max(np.max(np.abs(np.concatenate(legacy().earth_sun_rel_moon(prob.epoch, t))
                          - prob.eph.direct(t)[:, 0])) for t in ts)
    print(f"spline interpolation error {err:.2e} m; SPK vs de421 legacy {d:.2e} m")
    assert err < 1e-3
    assert d < 1e-3


def test_model_and_sensitivities(prob, rust_p):
    """Torque of reference.guidance = reference.dynamics.torque; the variational terminal
    sensitivities used as SLSQP gradients agree with central differences."""
    from reference import dynamics as D

    re, rs = prob.eph.earth_sun_rel_moon(prob.epoch, prob.t0)
    rC = prob.rT0 + prob.x0
    tau, _ = G.torque_and_jac(rC, prob.qC0, re, rs, prob.scC, prob.cfg)
    tau_ref = D.torque(rC, prob.qC0, re, rs, prob.scC, prob.cfg)
    if prob.cfg.sun_gravity:  # reference.dynamics.torque always has the Sun's gradient
        assert np.allclose(tau, tau_ref, rtol=1e-12, atol=1e-30)
    t = time.perf_counter()
    nb = prob.par.nb
    err = G.fd_check(prob, rust_p, cols_a=[0, 4, 8], cols_b=[0, 5, 13, 20, nb - 3, nb - 1])
    print(f"variational vs central differences: {err} ({time.perf_counter() - t:.1f} s)")
    assert err["trans"] < 1e-5 and err["att_q"] < 1e-5 and err["att_w"] < 1e-5, err


def test_rust_solution_feasible_and_cost(problem_json, prob, rust_p, rust_eval):
    ev = rust_eval
    res = problem_json["result"]
    msg = _residual_msg(ev)
    print(f"Rust p propagated here: {msg}; cost here {ev['cost']!r} (trans {ev['cost_trans']:.6e}, "
          f"rot {ev['cost_rot']:.6e}) vs result.cost {res['cost']!r}; dv here {ev['dv']!r}; "
          f"max|u(t_k)| {ev['u_max']:.3e}; path: {_path_msg(ev)}")
    assert np.linalg.norm(ev["x_err"]) < TOL_X, msg
    assert np.linalg.norm(ev["v_err"]) < TOL_V, msg
    assert abs(ev["H"]) < TOL_H, msg
    assert np.linalg.norm(ev["dw_err"]) < TOL_W, msg
    assert ev["u_max"] <= 1.0 + 1e-9
    if prob.att_free:
        print("attitude free: no attitude rows")
    if prob.path_k:
        assert ev["path_min"] >= -TOL_PATH, _path_msg(ev)
    rel = abs(ev["cost"] - res["cost"]) / abs(res["cost"])
    assert rel < TOL_COST_EVAL, f"cost of the Rust p here {ev['cost']!r} vs {res['cost']!r} (rel {rel:.2e})"
    if res.get("dv") is not None:
        # dv = ∫|a_C| dt (to be confirmed against the harness definition)
        rel_dv = abs(ev["dv"] - res["dv"]) / abs(res["dv"])
        assert rel_dv < 1e-4, f"dv here {ev['dv']!r} vs {res['dv']!r} (rel {rel_dv:.2e})"


def test_independent_slsqp_agrees_on_cost(problem_json, prob, own, rust_eval):
    p, info, ev = own
    res = problem_json["result"]
    msg = _residual_msg(ev)
    rel = abs(ev["cost"] - res["cost"]) / abs(res["cost"])
    print(f"own solve: {msg}; cost {ev['cost']!r} (trans {ev['cost_trans']:.6e}, rot "
          f"{ev['cost_rot']:.6e}) vs Rust {res['cost']!r} (trans {rust_eval['cost_trans']:.6e}, rot "
          f"{rust_eval['cost_rot']:.6e}): rel {rel:.2e}; tau = {p[-4:-1]}")
    assert info["success"], info
    assert np.linalg.norm(ev["x_err"]) < 1e-5, msg
    assert np.linalg.norm(ev["v_err"]) < 1e-8, msg
    assert abs(ev["H"]) < 1e-10, msg
    assert np.linalg.norm(ev["dw_err"]) < 1e-10, msg
    assert ev["u_max"] <= 1.0
    if prob.path_k:
        assert ev["path_min"] >= -1e-8, _path_msg(ev)
    assert rel < TOL_COST_SOLVE, f"own cost {ev['cost']!r} vs Rust {res['cost']!r} (rel {rel:.2e})"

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
    tiny, and its cost agrees with result.cost to < 1e-6 (measured 2.4e-8); the rotational
    cost (~1e-9 of the total) and the rotational and translational control profiles are
    compared separately;
  * the terminal state x_d/xdot_d (HP3, at rest in the target frame) is computed here from the
    scenario definition, the guidance FMU's docking parameters and the target propagated by
    reference.dynamics (and by the CislunarDynamics FMU), and used by every check above in place of
    problem.json's (which is compared with it).

Kind: replay -- runs the harness binary (``harness guidance nlp``) and checks the problem and
solution it writes against independent numpy/scipy references.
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
# own SLSQP optimum vs the Rust optimum. Total (dominated by the translation: F_rot ~ 1e-9 F): measured
# 2.4e-8 relative, bound 1e-6 (40x). The rotational cost and plan are compared on their own below, since the
# total cannot see them.
TOL_COST_SOLVE = 1e-6
# Rotational cost: measured 8.4e-4 relative (own 1.1820e-13 vs Rust 1.1810e-13): the own solve holds the Fourier
# frequencies at tau0 = 2 rad (reference.guidance docstring), the Rust plan has its own tau; bound 5e-3 (6x).
TOL_COST_ROT = 5e-3
# Rotational plan u_rot(s), 401 samples: max |u_own - u_rust| / max |u_rust|: measured 1.2e-2 (different
# Fourier frequencies: own tau = 2, Rust tau ~ 0.25 rad); bound 5e-2 (4x).
TOL_PLAN_ROT = 5e-2
# Translational plan u_trans(s), same basis on both sides: measured 2.4e-4 (the cost is stationary at the
# optimum, so a plan difference e moves it by ~e^2: consistent with the 2.4e-8 cost agreement); bound 1e-3.
TOL_PLAN_TRANS = 1e-3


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


GUIDANCE_FMU = REPO / "target" / "fmu" / "RendezvousGuidance.fmu"
DYNAMICS_FMU = REPO / "target" / "fmu" / "CislunarDynamics.fmu"
# own terminal state vs problem.json: the target attitude at t_f is propagated here (DOP853 rtol 1e-13) and
# by the harness (its own integrator). Measured 4.7e-14 m and 1.3e-18 m/s (the non-rotating target turns by
# only ~1e-4 rad in the hour); bounds 1e-9 m (5e-12 rad on the 213 m HP3 vector) and 1e-13 m/s.
TOL_HP3_X = 1e-9    # m
TOL_HP3_V = 1e-13   # m/s


def _guidance_defaults() -> dict:
    from fmpy import read_model_description

    if not GUIDANCE_FMU.is_file():
        pytest.fail(f"{GUIDANCE_FMU} not found: run `cargo xtask fmus` first", pytrace=False)
    md = read_model_description(str(GUIDANCE_FMU))
    return {v.name: v.start for v in md.modelVariables if v.causality == "parameter"}


def own_closing_scenario(js: dict) -> dict:
    """The closing-phase scenario rebuilt here from its definition (fmus/guidance/readme.md §Phases,
    harness/src/guidance_nlp.rs module doc), not from the harness's nlp::desired:
      * target at the 9:2 NRHO apolune mapped with the readme synodic map (reference.cr3bp), not rotating,
        attitude = LVLH turned 180 deg about V-bar (x_B = V-bar, z_B = -R-bar, the readme's R-bar approach);
      * HP3 in target body axes = dock.port_target + fas * dock.axis/|dock.axis| - dock.port_chaser (the
        guidance FMU's parameter defaults), at rest in the target frame, attitude aligned (dq = 1, dw = 0);
      * the target propagated to t_f by reference.dynamics (6-DOF, legacy DE421 arrays, the problem's
        switches and target spacecraft) and, independently, by the CislunarDynamics FMU;
      * x_d = R(q_T(t_f)) x_B, xdot_d = (R(q_T) w_T) x x_d (eq. 24's desired state, as the readme maps it)."""
    from reference import attitude as att
    from reference import cr3bp
    from reference import dynamics as D

    epoch, t0, tf = float(js["epoch_tdb_s"]), float(js.get("t0", 0.0)), float(js["tf"])
    r0, v0 = cr3bp.synodic_to_mci(cr3bp.NRHO_9_2, t0, epoch)
    C = D.lvlh_matrix(r0, v0)
    xb, zb = C[0], -C[2]
    R0 = np.column_stack([xb, np.cross(zb, xb), zb])
    # Quaternion of R0 (trace > 0 branch is not guaranteed: pick the largest diagonal term)
    q0 = _matrix_to_quat(R0)
    w0 = np.zeros(3)
    g = _guidance_defaults()
    vec = lambda n: np.array([float(g[f"{n}[{k}]"]) for k in (1, 2, 3)])
    axis = vec("dock.axis")
    x_body = vec("dock.port_target") + float(g["fas"]) * axis / np.linalg.norm(axis) - vec("dock.port_chaser")
    sw = js["switches"]
    cfg = D.Config(epoch=epoch, sun_gravity=bool(sw["sun_gravity"]), srp=bool(sw["srp"]),
                   eclipse=bool(sw["eclipse"]), gravity_gradient=bool(sw["gravity_gradient"]),
                   srp_torque=bool(sw["srp_torque"]))
    sc = G._spacecraft(js["target"])
    prop = D.propagate_6dof(r0, v0, q0, w0, np.array([t0, t0 + tf]), sc, cfg)
    qf, wf = prop["q"][-1], prop["w"][-1]
    M = att.dcm(qf)
    x_d = M @ x_body
    xdot_d = np.cross(M @ wf, x_d)
    # The same target through the plant FMU (its outputs at t_f).
    from fmucheck import simulate, vec as fvec

    if not DYNAMICS_FMU.is_file():
        pytest.fail(f"{DYNAMICS_FMU} not found: run `cargo xtask fmus` first", pytrace=False)
    sv = {"epoch": epoch, "enable.sun_gravity": cfg.sun_gravity, "enable.srp": cfg.srp,
          "enable.eclipse": cfg.eclipse, "enable.gravity_gradient": cfg.gravity_gradient,
          "enable.srp_torque": cfg.srp_torque, "target.mass": sc.mass, "target.srp.area": sc.area,
          "target.srp.cr": sc.cr}
    for k in range(4):
        sv[f"target.q0[{k + 1}]"] = float(q0[k])
    for k in range(3):
        sv[f"target.w0[{k + 1}]"] = 0.0
        sv[f"target.srp.cp[{k + 1}]"] = float(sc.cp[k])
    for n, (i, j) in zip(("xx", "yy", "zz", "xy", "xz", "yz"), ((0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2))):
        sv[f"target.inertia.{n}"] = float(sc.J[i, j])
    res = simulate(DYNAMICS_FMU, t0 + tf, tf, start_values=sv,
                   output=[f"target.{n}[{k}]" for n, m in (("r", 3), ("v", 3), ("q", 4), ("w", 3))
                           for k in range(1, m + 1)])
    q_fmu, w_fmu = fvec(res, "target.q", 4)[-1], fvec(res, "target.w", 3)[-1]
    r_fmu0 = fvec(res, "target.r", 3)[0]
    v_fmu0 = fvec(res, "target.v", 3)[0]
    M_f = att.dcm(q_fmu)
    x_d_fmu = M_f @ x_body
    xdot_d_fmu = np.cross(M_f @ w_fmu, x_d_fmu)
    return {"r0": r0, "v0": v0, "q0": q0, "x_body": x_body, "x_d": x_d, "xdot_d": xdot_d,
            "x_d_fmu": x_d_fmu, "xdot_d_fmu": xdot_d_fmu, "r_fmu0": r_fmu0, "v_fmu0": v_fmu0,
            "qf": qf, "qf_fmu": q_fmu}


def _matrix_to_quat(R):
    """Scalar-last Hamilton quaternion of a rotation matrix (branch on the largest of trace and diagonal)."""
    t = np.trace(R)
    i = int(np.argmax([t, R[0, 0], R[1, 1], R[2, 2]]))
    if i == 0:
        w = 0.5 * np.sqrt(1 + t)
        q = np.array([(R[2, 1] - R[1, 2]) / (4 * w), (R[0, 2] - R[2, 0]) / (4 * w), (R[1, 0] - R[0, 1]) / (4 * w), w])
    else:
        a, b, c = [(0, 1, 2), (1, 2, 0), (2, 0, 1)][i - 1]
        s = 0.5 * np.sqrt(1 + R[a, a] - R[b, b] - R[c, c])
        q = np.zeros(4)
        q[a] = s
        q[b] = (R[b, a] + R[a, b]) / (4 * s)
        q[c] = (R[c, a] + R[a, c]) / (4 * s)
        q[3] = (R[c, b] - R[b, c]) / (4 * s)
    return q / np.linalg.norm(q)


@pytest.fixture(scope="module")
def own_terminal(problem_json):
    if DEV_JSON:  # development fixture: not the closing scenario; its terminal is used as given
        return None
    return own_closing_scenario(problem_json)


@pytest.fixture(scope="module")
def prob(problem_json, own_terminal):
    t = time.perf_counter()
    pr = G.Problem(problem_json)
    # The terminal state comes from this suite's own construction, not from problem.json (checked against it
    # in test_terminal_state_is_hp3_computed_here).
    if own_terminal is not None:
        pr.x_d = own_terminal["x_d"].copy()
        pr.xdot_d = own_terminal["xdot_d"].copy()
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


def test_terminal_state_is_hp3_computed_here(problem_json, own_terminal):
    """problem.json's initial target state and its terminal x_d/xdot_d equal HP3 computed here from the
    scenario definition, the docking parameters and the propagated target (numpy and CislunarDynamics)."""
    js, o = problem_json, own_terminal
    if o is None:
        pytest.fail("needs the harness's closing problem, not $GUIDANCE_NLP_JSON", pytrace=False)
    st = np.asarray(js["state0"], float)
    from reference import attitude as att

    d_r0 = np.linalg.norm(st[0:3] - o["r0"])
    d_v0 = np.linalg.norm(st[3:6] - o["v0"])
    d_att0 = np.max(np.abs(att.dcm(st[6:10]) - att.dcm(o["q0"])))
    d_fmu0 = np.linalg.norm(o["r_fmu0"] - o["r0"])
    tm = js["terminal"]
    dx = np.linalg.norm(np.asarray(tm["x_d"]) - o["x_d"])
    dv = np.linalg.norm(np.asarray(tm["xdot_d"]) - o["xdot_d"])
    dx_f = np.linalg.norm(o["x_d_fmu"] - o["x_d"])
    dv_f = np.linalg.norm(o["xdot_d_fmu"] - o["xdot_d"])
    print(f"\nHP3 (target body) {o['x_body']} m, |HP3| = {np.linalg.norm(o['x_body']):.3f} m\n"
          f"initial target: |dr| {d_r0:.3e} m, |dv| {d_v0:.3e} m/s, attitude matrix {d_att0:.3e} "
          f"(FMU default r0 vs mapped apolune {d_fmu0:.3e} m)\n"
          f"x_d here {o['x_d']}, xdot_d here {o['xdot_d']}\n"
          f"problem.json - here: |dx_d| {dx:.3e} m, |dxdot_d| {dv:.3e} m/s; "
          f"CislunarDynamics-propagated target - numpy: |dx_d| {dx_f:.3e} m, |dxdot_d| {dv_f:.3e} m/s")
    assert abs(np.linalg.norm(o["x_body"]) - 213.0) < 1e-12  # readme: 200 m FAS + 10 m + 3 m ports
    assert d_r0 < 1e-3 and d_v0 < 1e-6 and d_att0 < 1e-12, (d_r0, d_v0, d_att0)
    assert np.all(st[10:13] == 0.0), "the target is not rotating at t0"
    assert dx < TOL_HP3_X and dv < TOL_HP3_V, (dx, dv)
    assert dx_f < TOL_HP3_X and dv_f < TOL_HP3_V, (dx_f, dv_f)
    assert tm["dq_d"] == [0.0, 0.0, 0.0, 1.0] and tm["dw_d"] == [0.0, 0.0, 0.0]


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


def test_rotational_cost_and_plan_agree_separately(problem_json, prob, own, rust_p, rust_eval):
    """The rotational part of the optimum is ~1e-9 of the total cost, so the total cannot see a poor rotational
    plan: compare F_rot of the two optima, and the rotational and translational control profiles."""
    p, info, ev = own
    rel_rot = abs(ev["cost_rot"] - rust_eval["cost_rot"]) / rust_eval["cost_rot"]
    rel_trans = abs(ev["cost_trans"] - rust_eval["cost_trans"]) / rust_eval["cost_trans"]
    a_o, b_o, _ = prob.par.split(p)
    a_r, b_r, _ = prob.par.split(rust_p)
    s = np.linspace(0.0, 1.0, 401)
    ur_o, ur_r = prob.par.u_rot(b_o, s), prob.par.u_rot(b_r, s)
    ut_o, ut_r = prob.par.u_trans(a_o, s), prob.par.u_trans(a_r, s)
    d_rot = float(np.max(np.abs(ur_o - ur_r)) / np.max(np.abs(ur_r)))
    d_trans = float(np.max(np.abs(ut_o - ut_r)) / np.max(np.abs(ut_r)))
    print(f"\nF_rot own {ev['cost_rot']:.6e} vs Rust {rust_eval['cost_rot']:.6e}: rel {rel_rot:.2e}; "
          f"F_trans rel {rel_trans:.2e}\nplans: rotational max|du|/max|u| {d_rot:.2e} (max|u_rot| Rust "
          f"{np.max(np.abs(ur_r)):.3e}), translational {d_trans:.2e}; tau own {b_o[-3:]}, Rust {b_r[-3:]}")
    if prob.att_free:
        pytest.fail("attitude-free problem: no rotational plan to compare", pytrace=False)
    assert rust_eval["cost_rot"] > 0 and np.max(np.abs(ur_r)) > 0
    assert rel_rot < TOL_COST_ROT, rel_rot
    # The Rust plan is not worse than the one found here (a poor rotational plan would be).
    assert rust_eval["cost_rot"] <= ev["cost_rot"] * (1 + TOL_COST_ROT)
    assert d_rot < TOL_PLAN_ROT, d_rot
    assert d_trans < TOL_PLAN_TRANS, d_trans

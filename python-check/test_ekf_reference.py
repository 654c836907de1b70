"""VisionNavigation against an independent numpy EKF (issue 15, item 1). Kind: independent.

The three FMUs are run closed-loop through fmpy with the parameters of harness/systems/nav.json and its
camera-to-filter connections (Gauss-Seidel CislunarDynamics -> StereoCamera -> VisionNavigation, 1 s steps,
300 s; the filter's chaser attitude, rate and target position come from the plant here, where nav.json takes them
from AttitudeSensors and RadiometricNavigation: the reference checks the filter's equations, not the sensors), with a known piecewise-constant commanded acceleration and angular acceleration fed both to the plant
(`chaser.u.a`, `chaser.u.alpha`) and to the filter (`u.a`, `u.alpha`), so the forced responses of the translational
and rotational predictions are exercised. As in `harness campaign nav`,
the target attitude is set so that the chaser's +z boresight sees the markers, and the initial estimate is
the t = 0 truth plus a fixed draw of the P0 sigmas. Cases: nav.json (chaser aligned and synchronised with
the target), tumbling (body rates and a relative rate), tight-gate (gate.chi2 = 6: gating exercised), fov-edge (camera mount turned 10.4 deg and offset: 5-8
markers out of view at every sample, i.e. invalid, and the mount in the measurement model). The navigation FMU's inputs are recorded as set before each doStep, and its outputs
after it. `reference/ekf.py` (numpy, written from the paper and the readmes; see its docstring) is run on the
recorded inputs, with the Earth position of eq. (14) taken from the plant's `earth.r` output at the end of each
step (the filter has no earth.r input: it reads the same DE421 excerpt at its own epoch + t, and nav.json leaves
both epochs at their default). Compared are the estimate (est.x, est.xdot, est.dq, est.dw), the 12 one-sigma
outputs (sigma.x/xdot/theta/dw = sqrt of the covariance diagonal), the full covariance (the 78 `cov[i,j]`
outputs, each difference relative to sqrt(P_ii P_jj)), nis, nis.dof, markers.used/gated/invalid and update.t.

Nothing here runs the harness or any project code: only the .fmu archives through fmpy.
"""
from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from fmpy import read_model_description

from conftest import FMU_DIR, REPO_ROOT
from reference import ekf as ref
from test_vision import PIX, Slave, _fmu

DYN = FMU_DIR / "CislunarDynamics.fmu"
CAMERA = FMU_DIR / "StereoCamera.fmu"
NAV = FMU_DIR / "VisionNavigation.fmu"

DURATION = 300


def _nav_json() -> dict:
    """harness/systems/nav.json (read as a configuration file: step and FMU parameters)."""
    import json

    return json.loads((REPO_ROOT / "harness" / "systems" / "nav.json").read_text())


def _flat(params: dict) -> dict:
    out = {}
    for k, v in params.items():
        if isinstance(v, list):
            out.update({f"{k}[{i + 1}]": x for i, x in enumerate(v)})
        else:
            out[k] = v
    return out


_SYS = _nav_json()
assert _SYS["step"] == 1.0
DYN_PARAMS = _flat(_SYS["fmus"]["dynamics"]["parameters"])
CAM_PARAMS = _flat(_SYS["fmus"]["camera"]["parameters"])
NAV_PARAMS = _flat(_SYS["fmus"]["navigation"]["parameters"])
N_MARKERS = int(NAV_PARAMS["markers.count"])
assert int(CAM_PARAMS["markers.count"]) == N_MARKERS
# The camera-to-filter wiring closed_loop() shares with nav.json. nav.json feeds the filter's chaser attitude
# and target position from AttitudeSensors and RadiometricNavigation; this rig feeds them from the plant (perfect
# sensors), so the reference is checked on the filter's equations alone.
SHARED = {("dynamics.rel.x", "camera.rel.x"), ("dynamics.chaser.q", "camera.chaser.q"),
          ("dynamics.target.q", "camera.target.q"), ("camera.meas.t", "navigation.meas.t"),
          ("camera.meas[*", "navigation.meas[*"), ("camera.markers.checksum", "navigation.markers.checksum")}
assert SHARED <= {(c["from"], c["to"]) for c in _SYS["connections"]}, "harness/systems/nav.json changed"
# A tumbling variant: target and chaser with body rates and a relative rate, so the rotational prediction
# (eq. 12, its transition matrix) is exercised, not only the translation.
TUMBLE = {"chaser.att_init": 1, "target.w0[1]": 2e-4, "target.w0[2]": -1e-4, "target.w0[3]": 3e-4,
          "chaser.q0[1]": 0.0, "chaser.q0[2]": 0.0, "chaser.q0[3]": 0.0, "chaser.q0[4]": 1.0,
          "chaser.w0[1]": 2e-4 + 1.5e-4, "chaser.w0[2]": -1e-4 - 1e-4, "chaser.w0[3]": 3e-4 + 0.5e-4}

# Stated tolerance: 1e-9 relative (per output block, relative to the block norm; sigma elementwise). Measured
# (max over the 4 cases): est.x 5e-14, est.dq 1e-14, est.xdot 1.5e-10, est.dw 2.1e-10, sigma 3.1e-11, nis 4.7e-11.
TOL = 1e-9


def u_command(k: int) -> np.ndarray:
    """Known commanded chaser acceleration (MCI, m/s^2) over step k -> k+1: piecewise constant, ~1e-5."""
    table = [np.zeros(3), np.array([1e-5, -2e-5, 0.5e-5]), np.array([-1.5e-5, 0.5e-5, 1e-5]), np.zeros(3)]
    return table[min(k // 75, 3)]


def alpha_command(k: int) -> np.ndarray:
    """Known commanded chaser angular acceleration (chaser axes, rad/s^2) over step k -> k+1: piecewise constant,
    ~3e-7 (the closed loop's shrinking-horizon replans command up to ~1e-6 near contact), +a then -a, so the chaser
    turns by ~0.1 deg and the fov-edge markers stay where that case puts them."""
    a = np.array([2e-7, -4e-7, 1e-7])
    table = [np.zeros(3), a, -a, np.zeros(3)]
    return table[min(k // 75, 3)]


EST = [f"est.x[{k}]" for k in (1, 2, 3)] + [f"est.xdot[{k}]" for k in (1, 2, 3)] + \
      [f"est.dq[{k}]" for k in (1, 2, 3, 4)] + [f"est.dw[{k}]" for k in (1, 2, 3)]
SIG = [f"sigma.{b}[{k}]" for b in ("x", "xdot", "theta", "dw") for k in (1, 2, 3)]
INTS = ["nis.dof", "markers.used", "markers.gated", "markers.invalid"]
COV = [f"cov[{i},{j}]" for i in range(1, 13) for j in range(i, 13)]
IU = np.triu_indices(12)  # row by row, the order of COV


@dataclasses.dataclass
class Run:
    params: dict          # all navigation parameter values (start values overridden by NAV_PARAMS)
    markers: np.ndarray
    inputs: list          # per step k = 1..N: inputs as set before doStep(k-1, 1)
    earth: list           # per step k = 1..N: the plant's earth.r at t = k (the filter's own ephemeris there)
    est: np.ndarray       # (N+1, 13) after init and after each doStep
    sig: np.ndarray       # (N+1, 12)
    cov: np.ndarray       # (N+1, 78) the cov[i,j] outputs
    nis: np.ndarray
    ints: np.ndarray      # (N+1, 4)
    update_t: np.ndarray


def _vec(s: Slave, name: str, n: int) -> np.ndarray:
    return s.real([f"{name}[{k}]" for k in range(1, n + 1)])


def matrix_to_quat(R):
    """Scalar-last Hamilton quaternion of a rotation matrix (Shepperd's branch on the largest component)."""
    t = np.trace(R)
    cands = [t, R[0, 0], R[1, 1], R[2, 2]]
    i = int(np.argmax(cands))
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


def facing_attitude(tmp, dyn_params):
    """Target attitude whose +z points from the chaser to the target at t = 0 (the chaser, aligned with the
    target or started at the same attitude, then sees the markers along its +z boresight), and the t = 0
    truth (rel.x, rel.xdot, rel.dq, rel.dw) of that run for the initial estimate."""
    probe = Slave(_fmu(DYN), tmp, "probe")
    probe.set(dyn_params)
    probe.fmu.exitInitializationMode()
    x = _vec(probe, "rel.x", 3)
    v_t = _vec(probe, "target.v", 3)
    probe.close()
    z = -x / np.linalg.norm(x)
    xb = np.cross(v_t, z)
    xb /= np.linalg.norm(xb)
    return matrix_to_quat(np.column_stack([xb, np.cross(z, xb), z]))


def closed_loop(tmp, dyn_extra=None, nav_extra=None, cam_extra=None) -> Run:
    dyn_params = {**DYN_PARAMS, **(dyn_extra or {})}
    q_t = facing_attitude(tmp, dyn_params)
    dyn_params.update({f"target.q0[{i + 1}]": q_t[i] for i in range(4)})
    if dyn_params["chaser.att_init"] == 1:
        dyn_params.update({f"chaser.q0[{i + 1}]": q_t[i] for i in range(4)})
    dyn = Slave(_fmu(DYN), tmp, "dyn")
    cam = Slave(_fmu(CAMERA), tmp, "cam")
    nav = Slave(_fmu(NAV), tmp, "nav")
    dyn.set(dyn_params)
    cam.set({**CAM_PARAMS, **(cam_extra or {})})
    dyn.fmu.exitInitializationMode()
    # Initial estimate = t = 0 truth + a fixed draw of the P0 sigmas (as the harness campaign does).
    rng = np.random.default_rng(15)
    sd = np.sqrt([1.0, 0.1, 4e-5, 0.1 * (np.pi / 180) ** 2])
    init = {"init.x": _vec(dyn, "rel.x", 3) + sd[0] * rng.normal(size=3),
            "init.xdot": _vec(dyn, "rel.xdot", 3) + sd[1] * rng.normal(size=3),
            "init.dq": ref.qmul(_vec(dyn, "rel.dq", 4), ref.qexp_half(sd[2] * rng.normal(size=3))),
            "init.dw": _vec(dyn, "rel.dw", 3) + sd[3] * rng.normal(size=3)}
    nav_params = {**NAV_PARAMS, **(nav_extra or {})}
    for name, val in init.items():
        nav_params.update({f"{name}[{i + 1}]": float(val[i]) for i in range(len(val))})
    nav.set(nav_params)
    md = read_model_description(str(NAV))
    params = {v.name: v.start for v in md.modelVariables if v.causality == "parameter"}
    params.update(nav_params)

    def nav_inputs(k):
        d = {}
        for name, n in (("chaser.q", 4), ("chaser.w", 3), ("target.r", 3)):
            vals = _vec(dyn, name, n)
            d.update({f"{name}[{i + 1}]": vals[i] for i in range(n)})
        for name, cmd in (("u.a", u_command), ("u.alpha", alpha_command)):
            d.update({f"{name}[{i + 1}]": cmd(k - 1)[i] if k > 0 else 0.0 for i in range(3)})
        d["meas.t"] = cam.real(["meas.t"])[0]
        names = [f"meas[{i}].{c}" for i in range(1, N_MARKERS + 1) for c in PIX]
        d.update(dict(zip(names, cam.real(names))))
        valid = cam.boolean([f"meas[{i}].valid" for i in range(1, N_MARKERS + 1)])
        d.update({f"meas[{i + 1}].valid": bool(valid[i]) for i in range(N_MARKERS)})
        return d

    def cam_inputs():
        d = {}
        for name, src, n in (("rel.x", "rel.x", 3), ("chaser.q", "chaser.q", 4), ("target.q", "target.q", 4)):
            vals = _vec(dyn, src, n)
            d.update({f"{name}[{i + 1}]": vals[i] for i in range(n)})
        return d

    def outputs():
        return (nav.real(EST), nav.real(SIG), nav.real(["nis"])[0],
                np.array(nav.fmu.getInteger(nav.vr(INTS))), nav.real(["update.t"])[0], nav.real(COV))

    cam.set(cam_inputs())
    cam.fmu.exitInitializationMode()
    nav.set(nav_inputs(0))
    # camera.markers.checksum -> navigation.markers.checksum (constant after initialisation, so set once): the
    # filter fails a step on a different marker map.
    checksum = cam.fmu.getInteger(cam.vr(["markers.checksum"]))
    nav.fmu.setInteger(nav.vr(["markers.checksum"]), checksum)
    nav.fmu.exitInitializationMode()
    assert nav.fmu.getInteger(nav.vr(["markers.checksum_map"])) == checksum
    markers = np.array([nav.real([f"marker[{i}].P[{k}]" for k in (1, 2, 3)]) for i in range(1, N_MARKERS + 1)])
    cam_markers = np.array([cam.real([f"marker[{i}].P[{k}]" for k in (1, 2, 3)]) for i in range(1, N_MARKERS + 1)])
    assert np.array_equal(markers, cam_markers)
    rec_inputs, rec_earth, out = [], [], [outputs()]
    for k in range(1, DURATION + 1):
        t0 = float(k - 1)
        dyn.set({f"chaser.u.a[{i + 1}]": u_command(k - 1)[i] for i in range(3)})
        dyn.set({f"chaser.u.alpha[{i + 1}]": alpha_command(k - 1)[i] for i in range(3)})
        dyn.fmu.doStep(currentCommunicationPoint=t0, communicationStepSize=1.0)
        cam.set(cam_inputs())
        cam.fmu.doStep(currentCommunicationPoint=t0, communicationStepSize=1.0)
        d = nav_inputs(k)
        nav.set(d)
        nav.fmu.doStep(currentCommunicationPoint=t0, communicationStepSize=1.0)
        rec_inputs.append(d)
        rec_earth.append(_vec(dyn, "earth.r", 3))
        out.append(outputs())
    for s in (nav, cam, dyn):
        s.close()
    return Run(params=params, markers=markers, inputs=rec_inputs, earth=rec_earth,
               est=np.array([o[0] for o in out]), sig=np.array([o[1] for o in out]),
               cov=np.array([o[5] for o in out]),
               nis=np.array([o[2] for o in out]), ints=np.array([o[3] for o in out]),
               update_t=np.array([o[4] for o in out]))


def run_reference(run: Run, ignore=(), **override):
    """The numpy EKF on the recorded inputs; the known controls named in `ignore` ("u.a", "u.alpha") are zeroed."""
    p = ref.params_from_fmu_values(run.params, run.markers)
    p = dataclasses.replace(p, **override)
    f = ref.EKF(p)
    est, sig, cov, nis, ints, upd = [], [], [], [], [], []

    def record():
        est.append(np.concatenate([f.x, f.v, f.dq, f.dw]))
        sig.append(f.sigma())
        cov.append(f.P[IU])
        r = f.report
        nis.append(r["nis"])
        ints.append([r["dof"], r["used"], r["gated"], r["invalid"]])
        upd.append(f.update_t)

    record()
    for k, d in enumerate(run.inputs, start=1):
        vec = lambda name, n: np.array([d[f"{name}[{i}]"] for i in range(1, n + 1)], float)
        ob = {"chaser.q": vec("chaser.q", 4), "chaser.w": vec("chaser.w", 3), "target.r": vec("target.r", 3),
              "earth.r": run.earth[k - 1],
              **{u: vec(u, 3) * (0.0 if u in ignore else 1.0) for u in ("u.a", "u.alpha")},
              "meas.t": float(d["meas.t"]),
              "z": np.array([[d[f"meas[{i}].{c}"] for c in PIX] for i in range(1, N_MARKERS + 1)], float),
              "valid": np.array([d[f"meas[{i}].valid"] for i in range(1, N_MARKERS + 1)], bool)}
        f.do_step(float(k - 1), 1.0, ob)
        record()
    return np.array(est), np.array(sig), np.array(nis), np.array(ints), np.array(upd), np.array(cov)


BLOCKS = {"est.x": slice(0, 3), "est.xdot": slice(3, 6), "est.dq": slice(6, 10), "est.dw": slice(10, 13)}


def _full(upper: np.ndarray) -> np.ndarray:
    """The symmetric 12x12 matrix of an upper triangle in COV order."""
    p = np.zeros((12, 12))
    p[IU] = upper
    return p + np.triu(p, 1).T


def compare(run: Run, refout) -> dict:
    """Max over time of the relative difference per block (|d|/|ref| of the block vector; sigma elementwise)."""
    est, sig, nis, ints, upd, cov = refout
    out = {}
    for name, s in BLOCKS.items():
        d = np.linalg.norm(run.est[:, s] - est[:, s], axis=1)
        n = np.linalg.norm(est[:, s], axis=1)
        # est.dw starts at exactly 0: relative to max(|ref|, the block's own sigma scale) there.
        out[name] = float(np.max(d / np.maximum(n, 1e-300)) if np.all(n > 0) else np.max(d[n > 0] / n[n > 0]))
        if not np.all(n > 0):
            out[name + " (abs at zero)"] = float(np.max(d[n == 0]))
    out["sigma (elementwise)"] = float(np.max(np.abs(run.sig - sig) / sig))
    # Full covariance: each entry's difference relative to sqrt(P_ii P_jj) of the reference.
    d = np.array([np.sqrt(np.diag(_full(c))) for c in cov])
    scale = d[:, IU[0]] * d[:, IU[1]]
    out["cov (relative to sqrt(P_ii P_jj))"] = float(np.max(np.abs(run.cov - cov) / scale))
    m = np.abs(nis) > 0
    out["nis"] = float(np.max(np.abs(run.nis[m] - nis[m]) / nis[m]))
    out["integer outputs differ at steps"] = int(np.sum(np.any(run.ints != ints, axis=1)))
    out["update.t differs at steps"] = int(np.sum(run.update_t != upd))
    return out


def _report(title, c):
    print(f"\n{title}:")
    for k, v in c.items():
        print(f"  {k:34s} {v:.3e}" if isinstance(v, float) else f"  {k:34s} {v}")


def _passes(c) -> bool:
    return all((v < TOL if isinstance(v, float) else v == 0) for v in c.values())


# The camera (and, identically, the filter's rig) turned 10.4 deg about body x and offset from the body origin:
# the target sits at the image edge, 5-8 markers per sample fall outside the field of view (invalid).
_TH = np.radians(10.4)
FOV_EDGE = {"mount.q[1]": np.sin(_TH / 2), "mount.q[2]": 0.0, "mount.q[3]": 0.0, "mount.q[4]": np.cos(_TH / 2),
            "mount.r[1]": 0.1, "mount.r[2]": 0.0, "mount.r[3]": 0.2}
# case -> (dynamics, navigation, camera parameters added to nav.json's)
CASES = {
    "nav.json": (None, None, None),
    "tumbling": (TUMBLE, None, None),
    # a tight per-marker gate (chi2_4 at ~80 %) so that gating decisions are exercised and compared
    "tight-gate": (None, {"gate.chi2": 6.0}, None),
    "fov-edge": (None, FOV_EDGE, FOV_EDGE),
}
_RUNS: dict = {}


def _get_run(case, tmp_path_factory) -> Run:
    if case not in _RUNS:
        r = closed_loop(tmp_path_factory.mktemp(f"ekf-{case}"), *CASES[case])
        r.case = case
        _RUNS[case] = r
    return _RUNS[case]


@pytest.fixture(scope="module", params=list(CASES))
def run(request, tmp_path_factory):
    return _get_run(request.param, tmp_path_factory)


@pytest.fixture(scope="module")
def tumbling_run(tmp_path_factory):
    return _get_run("tumbling", tmp_path_factory)


def test_run_is_a_real_navigation_run(run):
    """The recorded run exercises what the comparison claims: updates with many markers, a known control, a
    converging filter, (tumbling) relative rotation, (tight-gate) gated markers."""
    used = run.ints[1:, 1]
    print(f"\n{run.case}: markers used {used.sum()} (min {used.min()} per update), gated {run.ints[1:, 2].sum()}, "
          f"invalid {run.ints[1:, 3].sum()}; sigma.x[1] {run.sig[0, 0]:.3g} -> {run.sig[-1, 0]:.3g} m")
    assert np.all(used >= 10), used.min()
    assert np.all(run.update_t[1:] == np.arange(1, DURATION + 1))
    ua = np.array([[d[f"u.a[{i}]"] for i in (1, 2, 3)] for d in run.inputs])
    assert np.count_nonzero(np.linalg.norm(ua, axis=1)) >= 100
    ualpha = np.array([[d[f"u.alpha[{i}]"] for i in (1, 2, 3)] for d in run.inputs])
    assert np.count_nonzero(np.linalg.norm(ualpha, axis=1)) >= 100
    assert run.sig[-1, 0] < 0.1 * run.sig[0, 0]
    if run.case == "tumbling":
        assert np.max(np.abs(run.est[:, 10:13])) > 1e-4
    if run.case == "tight-gate":
        assert run.ints[1:, 2].sum() > 100, run.ints[1:, 2].sum()
    if run.case == "fov-edge":
        assert run.ints[1:, 3].min() > 0, run.ints[1:, 3].min()


def test_fmu_estimate_and_sigma_match_the_numpy_ekf(run):
    c = compare(run, run_reference(run))
    _report(f"VisionNavigation vs reference/ekf.py ({run.case}, {DURATION} s, max over steps)", c)
    assert _passes(c), c


def test_eq12_as_printed_equals_the_first_principles_rate(tumbling_run):
    run = tumbling_run
    p = ref.params_from_fmu_values(run.params, run.markers)
    f = ref.EKF(p)
    rng = np.random.default_rng(7)
    worst = 0.0
    for _ in range(20):
        dq = ref.qnormalise(rng.normal(size=4))
        dw = rng.normal(size=3) * 1e-2
        w_c = rng.normal(size=3) * 1e-2
        R = ref.rot(dq).T
        a = ref.eq12_as_printed(R, dw, R.T @ (w_c - dw), p.I_c, p.I_t)
        b = f.dw_rate(dq, dw, w_c, np.zeros(3))
        worst = max(worst, float(np.max(np.abs(a - b)) / np.max(np.abs(b))))
    print(f"\neq. (12) as printed vs first principles: max rel {worst:.2e}")
    assert worst < 1e-12


@pytest.mark.parametrize("override", [{"sigma_pix": 1.0 * (1 + 1e-6)}, {"q_acc": 7e-14 * 1.01},
                                      {"q_alpha": 3e-17 * 1.01}])
def test_comparison_is_sensitive_to_a_perturbed_filter_parameter(tumbling_run, override):
    """Perturb one parameter of the reference only (tumbling case, where every block is exercised): the
    comparison must then fail."""
    run = tumbling_run
    c = compare(run, run_reference(run, **override))
    _report(f"reference with {override} ({run.case})", c)
    assert not _passes(c), f"the comparison does not see {override}: {c}"


@pytest.mark.parametrize("control", ["u.a", "u.alpha"])
def test_comparison_sees_the_known_control(tumbling_run, control):
    """The reference without the commanded acceleration u.a, or without the commanded angular acceleration u.alpha
    (their forced responses), must disagree."""
    c = compare(tumbling_run, run_reference(tumbling_run, ignore=(control,)))
    _report(f"reference ignoring {control} (tumbling)", c)
    assert not _passes(c), c


def test_comparison_sees_the_gate(tmp_path_factory):
    """On the tight-gate run, the reference with the default gate (18.47) must disagree (gating decisions)."""
    run = _get_run("tight-gate", tmp_path_factory)
    c = compare(run, run_reference(run, gate=18.47))
    _report("reference with gate.chi2 = 18.47 on the tight-gate run", c)
    assert not _passes(c), c

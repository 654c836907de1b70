#!/usr/bin/env python3
"""Write a DE421 excerpt as a little-endian DAF/SPK type-2 kernel.

Usage:
    python-check/.venv/bin/python tools/make_de421_excerpt.py [OUTPUT.bsp]

    (default OUTPUT: cislunar/data/de421_2026_2036.bsp, relative to the repository root)

Needs numpy, jplephem and the PyPI package `de421` (pip install numpy jplephem de421).

The PyPI `de421` package ships no .bsp file, only the legacy NumPy arrays read by the
deprecated `jplephem.ephem.Ephemeris` API:

    jpl-moon.npy       Moon w.r.t. Earth (geocentric), km, shape (records, 3 axes, 13 coeffs), 4-day records
    jpl-earthmoon.npy  Earth-Moon barycentre w.r.t. the SSB, km, shape (records, 3, 13), 16-day records
    jpl-sun.npy        Sun w.r.t. the SSB, km, shape (records, 3, 11), 16-day records
    constants.npy      (name, value) pairs: EMRAT, AU, jalpha/jomega (first/last JD TDB) ...

The record length is (jomega - jalpha) / n_records; record i starts at jalpha + i * length.
This script checks those shapes and writes an SPK kernel with exactly four type-2 segments,
all in frame 1 (J2000) and all covering the same whole-record interval, which contains
2026-01-01 .. 2036-01-01 TDB (extended outwards to the 16-day record boundaries):

    0 -> 3    EMB w.r.t. SSB           (earthmoon array as is)
    0 -> 10   Sun w.r.t. SSB           (sun array as is)
    3 -> 301  Moon w.r.t. EMB          geo * EMRAT / (1 + EMRAT)
    3 -> 399  Earth w.r.t. EMB         -geo / (1 + EMRAT)

File layout (1024-byte records): 1 file record (LOCIDW "DAF/SPK", ND=2, NI=6, LOCFMT "LTL-IEEE",
FTPSTR), 1 comment record, 1 summary record, 1 name record, then the segment data; padded
with NULs to a whole number of records (CSPICE rejects a partial last record).

Afterwards the file is read back with jplephem.spk.SPK and compared with the legacy
jplephem.ephem.Ephemeris(de421) positions and velocities (Moon geocentric, Sun and EMB
w.r.t. the SSB) at many epochs; the script fails unless the position error is < 1e-6 km.
"""

import os
import struct
import sys

import numpy as np

import de421
from jplephem.ephem import Ephemeris
from jplephem.spk import SPK

J2000_JD = 2451545.0
DAY_S = 86400.0
RECORD = 1024
FTPSTR = b"FTPSTR:\r:\n:\r\n:\r\x00:\x81:\x10\xce:ENDFTP"
SEGMENT_NAME = b"DE-0421LE-0421"
FIRST_JD = 2461041.5  # 2026-01-01 00:00 TDB
LAST_JD = 2464693.5   # 2036-01-01 00:00 TDB
COMMENT = """\
JPL DE421 (Folkner et al. 2008), excerpt made by tools/make_de421_excerpt.py
from the PyPI package `de421` (legacy jplephem arrays). Four SPK type-2 segments, frame J2000, TDB:
  0->3 EMB wrt SSB, 0->10 Sun wrt SSB, 3->301 Moon wrt EMB, 3->399 Earth wrt EMB.
Moon and Earth wrt EMB are the geocentric Moon series scaled by EMRAT/(1+EMRAT)
and -1/(1+EMRAT), EMRAT = {emrat!r}.
Coverage: JD {jd0} .. JD {jd1} TDB (whole 16-day records around
2026-01-01 .. 2036-01-01).
Reference: W. M. Folkner, J. G. Williams, D. H. Boggs, "The Planetary and Lunar
Ephemeris DE 421", IPN Progress Report 42-178 (2009); JPL IOM 343R-08-003 (2008).
"""

TOL_KM = 1e-6
CREDIT = "JPL DE421 (Folkner et al. 2008), excerpt made by tools/make_de421_excerpt.py"


def repo_root():
    return os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def load_legacy():
    d = os.path.dirname(de421.__file__)
    consts = {k.decode("ascii"): float(v) for k, v in np.load(os.path.join(d, "constants.npy"))}
    arrays = {n: np.load(os.path.join(d, "jpl-%s.npy" % n)) for n in ("moon", "earthmoon", "sun")}
    return consts, arrays


def record_days(consts, arr):
    n = arr.shape[0]
    days = (consts["jomega"] - consts["jalpha"]) / n
    if days != round(days):
        raise SystemExit("unexpected record length %r d" % days)
    return days


def segment_data(arr, scale, jalpha, days, jd0, jd1):
    """Type-2 segment payload for records covering [jd0, jd1] (both on record boundaries)."""
    i0 = int(round((jd0 - jalpha) / days))
    i1 = int(round((jd1 - jalpha) / days))
    if not (0 <= i0 < i1 <= arr.shape[0]):
        raise SystemExit("requested interval outside the de421 arrays")
    n = i1 - i0
    ncoef = arr.shape[2]
    rsize = 2 + 3 * ncoef
    radius = days * DAY_S / 2.0
    out = np.empty((n, rsize))
    for k in range(n):
        start_jd = jalpha + (i0 + k) * days
        out[k, 0] = (start_jd - J2000_JD) * DAY_S + radius   # MID, TDB s past J2000
        out[k, 1] = radius
        out[k, 2:] = (arr[i0 + k] * scale).reshape(-1)      # X coeffs, Y coeffs, Z coeffs
    init = (jalpha + i0 * days - J2000_JD) * DAY_S
    directory = np.array([init, days * DAY_S, float(rsize), float(n)])
    return np.concatenate([out.reshape(-1), directory])


def comment_records(text):
    body = text.replace("\n", "\0").encode("ascii") + b"\x04"
    recs = []
    for i in range(0, len(body), 1000):
        recs.append(body[i:i + 1000].ljust(RECORD, b"\0"))
    return recs


def write_kernel(path, segments, comment):
    """segments: list of (target, center, frame, et0, et1, data ndarray)."""
    crecs = comment_records(comment)
    fward = 2 + len(crecs)         # summary record number
    first_data_word = (fward + 1) * (RECORD // 8) + 1
    summaries = b""
    names = b""
    word = first_data_word
    payload = b""
    for target, center, frame, et0, et1, data in segments:
        start, end = word, word + data.size - 1
        summaries += struct.pack("<2d6i", et0, et1, target, center, frame, 2, start, end)
        names += SEGMENT_NAME.ljust(40, b" ")
        payload += data.astype("<f8").tobytes()
        word = end + 1
    free = word
    assert len(segments) <= 25
    summary_rec = (struct.pack("<3d", 0.0, 0.0, float(len(segments))) + summaries).ljust(RECORD, b"\0")
    name_rec = names.ljust(RECORD, b" ")
    locifn = b"DE421 EXCERPT 2026-2036 (tools/make_de421_excerpt.py)".ljust(60, b" ")
    file_rec = struct.pack("<8sii60siii8s603s28s297s", b"DAF/SPK ", 2, 6, locifn, fward, fward, free,
                           b"LTL-IEEE", b"\0" * 603, FTPSTR, b"\0" * 297)
    assert len(file_rec) == RECORD
    blob = file_rec + b"".join(crecs) + summary_rec + name_rec + payload
    blob += b"\0" * (-len(blob) % RECORD)
    with open(path, "wb") as f:
        f.write(blob)
    return len(blob)


def verify(path, consts, jd0, jd1):
    legacy = Ephemeris(de421)
    kernel = SPK.open(path)
    try:
        pairs = sorted((s.center, s.target) for s in kernel.segments)
        if pairs != [(0, 3), (0, 10), (3, 301), (3, 399)]:
            raise SystemExit("unexpected segments %r" % pairs)
        for s in kernel.segments:
            if s.data_type != 2 or s.frame != 1:
                raise SystemExit("segment %r not type 2 / J2000" % s)
        comments = kernel.comments()
        if CREDIT not in comments:
            raise SystemExit("comment record missing the credit line")
        # Epochs on a 1/1024-day grid (84.375 s): both the legacy day-based argument and
        # jplephem's seconds-past-J2000 argument are then exact, so the comparison measures
        # the data, not the rounding of the time argument (1 ulp of 1e9 s is 1.2e-7 s, i.e.
        # 3.6e-6 km of EMB motion at 30 km/s).
        rng = np.random.default_rng(421)
        steps = int(round((jd1 - jd0) * 1024))
        jd = jd0 + np.concatenate([
            rng.integers(0, steps + 1, 20000),
            1024 * 4 * np.arange(steps // 4096 + 1),        # every 4-day record boundary
            np.array([0, steps, int((2461406.5 - jd0) * 1024)]),
        ]) / 1024.0
        km = lambda a, b: float(np.max(np.linalg.norm(a - b, axis=0)))
        moon_spk, moon_v_spk = kernel[3, 301].compute_and_differentiate(jd)
        earth_spk, earth_v_spk = kernel[3, 399].compute_and_differentiate(jd)
        sun_spk, sun_v_spk = kernel[0, 10].compute_and_differentiate(jd)
        emb_spk, emb_v_spk = kernel[0, 3].compute_and_differentiate(jd)
        moon_leg, moon_v_leg = legacy.position_and_velocity("moon", jd)
        sun_leg, sun_v_leg = legacy.position_and_velocity("sun", jd)
        emb_leg, emb_v_leg = legacy.position_and_velocity("earthmoon", jd)
        errs = {
            "Moon geocentric position (km)": km(moon_spk - earth_spk, moon_leg),
            "Sun wrt SSB position (km)": km(sun_spk, sun_leg),
            "EMB wrt SSB position (km)": km(emb_spk, emb_leg),
            "Moon geocentric velocity (km/s)": km(moon_v_spk - earth_v_spk, moon_v_leg) / DAY_S,
            "Sun wrt SSB velocity (km/s)": km(sun_v_spk, sun_v_leg) / DAY_S,
        }
        # Cross-check the Earth share: EMB-relative Earth = -Moon/EMRAT.
        errs["Earth + Moon/EMRAT (km)"] = km(earth_spk + moon_spk / consts["EMRAT"], 0.0 * moon_spk)
        print("verification against jplephem.ephem.Ephemeris(de421) at %d epochs" % jd.size)
        for k, v in errs.items():
            print("  max error %-34s %.3e" % (k, v))
        worst = max(errs[k] for k in errs if "(km)" in k)
        print("max position error: %.3e km (tolerance %.0e km)" % (worst, TOL_KM))
        if not worst < TOL_KM:
            raise SystemExit("verification FAILED")
        # 2027-01-01 00:00 TDB spot check (docs/constants.md §Ephemeris)
        t = 2461406.5
        geo = kernel[3, 301].compute(t) - kernel[3, 399].compute(t)
        print("2027-01-01 TDB: |Moon - Earth| = %.3f km" % np.linalg.norm(geo))
    finally:
        kernel.close()


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(repo_root(), "cislunar", "data",
                                                             "de421_2026_2036.bsp")
    consts, arrays = load_legacy()
    emrat = consts["EMRAT"]
    jalpha = consts["jalpha"]
    days_moon = record_days(consts, arrays["moon"])
    days_emb = record_days(consts, arrays["earthmoon"])
    days_sun = record_days(consts, arrays["sun"])
    for name, a in arrays.items():
        if a.ndim != 3 or a.shape[1] != 3:
            raise SystemExit("%s: unexpected shape %r" % (name, a.shape))
    print("arrays: moon %r (%g d), earthmoon %r (%g d), sun %r (%g d); EMRAT %r"
          % (arrays["moon"].shape, days_moon, arrays["earthmoon"].shape, days_emb,
             arrays["sun"].shape, days_sun, emrat))
    if (days_moon, days_emb, days_sun) != (4.0, 16.0, 16.0):
        raise SystemExit("unexpected record lengths")
    # Common interval on the coarsest (16-day) grid, which is also a 4-day boundary.
    big = max(days_emb, days_sun)
    jd0 = jalpha + np.floor((FIRST_JD - jalpha) / big) * big
    jd1 = jalpha + np.ceil((LAST_JD - jalpha) / big) * big
    et0 = (jd0 - J2000_JD) * DAY_S
    et1 = (jd1 - J2000_JD) * DAY_S
    moon_share = emrat / (1.0 + emrat)    # same expressions as jplephem.ephem
    earth_share = 1.0 / (1.0 + emrat)
    segments = [
        (3, 0, 1, et0, et1, segment_data(arrays["earthmoon"], 1.0, jalpha, days_emb, jd0, jd1)),
        (10, 0, 1, et0, et1, segment_data(arrays["sun"], 1.0, jalpha, days_sun, jd0, jd1)),
        (301, 3, 1, et0, et1, segment_data(arrays["moon"], moon_share, jalpha, days_moon, jd0, jd1)),
        (399, 3, 1, et0, et1, segment_data(arrays["moon"], -earth_share, jalpha, days_moon, jd0, jd1)),
    ]
    comment = COMMENT.format(emrat=emrat, jd0=jd0, jd1=jd1)
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    size = write_kernel(out, segments, comment)
    print("wrote %s: %d bytes (%.1f KiB, %d records), JD %.1f .. %.1f TDB, ET %.1f .. %.1f s"
          % (out, size, size / 1024.0, size // RECORD, jd0, jd1, et0, et1))
    verify(out, consts, jd0, jd1)


if __name__ == "__main__":
    main()

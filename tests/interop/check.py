"""Independent readers and an independent re-analysis of pdlab's published results.

Run by `make interop` (tests/interop/run.sh, which installs the pinned
readers into a virtual environment). For every `results/<name>/manifest.json`:

1. each table listed in the manifest has the blake3 the manifest says
   (the `blake3` package, not pdlab's code);
2. pyarrow, pandas (pyarrow engine) and DuckDB read each table, and give the
   same rows, columns and values (NaN where NaN);
3. `frf` and `fits` hold the columns issue 3 fixes;
4. `frf`: the frequency-by-frequency added mass and damping follow from the
   first harmonics in the same row, F/Z = m_add ω² − i ω c_add with
   Z = x_h1 e^{−i phase}, F = f_h1 e^{−i f_phase} (README, "Tables");
5. `fits`: every curve is fitted again with scipy's least_squares from a
   start of its own (not pdlab's), to Eq. 5 with the curve's K, U and C from
   the manifest's resolved scenes and the experiment's weights; M_eff and
   C_eff must agree, and the standard errors computed here from the sandwich
   covariance of weighted least squares (all-ones weights: s²(JᵀJ)⁻¹);
6. `frf` and `fits` as `pdlab show --csv` writes them (where the binary is
   built), read back by pandas: every float the same bits, every other
   value the same text;
7. particle frames (where the binary is built): `pdlab sim` of
   tests/fixtures/frames-scene.yaml writes `run.frames.parquet` and the
   LAMMPS text dump `run.lammpstrj`; ASE's LAMMPS dump reader and pyarrow
   must give the same frames: times, steps, box, ids, positions (lab frame)
   to the bit, velocities within ASE's unit conversion; and the same for
   tests/fixtures/frames-mixture.yaml, a bed of two species, whose dump's
   types (as ASE's atomic numbers) must be the table's species + 1 and whose
   radii (which ASE does not keep: read from the dump's text here) the
   table's, to the bit (one size: type 1 and one radius).

Exits 1 and names the table, row and column of any disagreement.
"""

import io
import json
import math
import subprocess
import sys
import tempfile
from pathlib import Path

import ase
import blake3
import duckdb
import numpy as np
import pandas as pd
import pyarrow.parquet as pq
from scipy.optimize import least_squares

# tolerances, relative
# (largest measured on the published results, 2026-12-14: 4.0e-8, 4.8e-8, 8.1e-16)
FIT_TOL = 1e-6  # M_eff, C_eff: two solvers' stopping points on a flat optimum
SE_TOL = 1e-6  # standard errors: the same formula at those two optima
ADD_TOL = 1e-12  # m_add, c_add from the harmonics: one formula, rounding only

FRF_COLUMNS = ["c", "lz", "f", "x", "x_pp", "x_h1", "phase", "m_add", "c_add", "steady", "spread"]
FIT_COLUMNS = ["c", "lz", "m_eff", "m_eff_se", "c_eff", "c_eff_se", "rms_residual", "n_points", "iterations", "termination"]

failures = []
quiet = False  # the self-test's failures are expected, and not printed


def fail(msg):
    failures.append(msg)
    if not quiet:
        print("FAIL", msg)


def same_values(a, b):
    """Column-wise equality of two frames, NaN equal to NaN."""
    if list(a.columns) != list(b.columns) or len(a) != len(b):
        return f"shape {a.shape} {list(a.columns)} vs {b.shape} {list(b.columns)}"
    for col in a.columns:
        x, y = a[col].to_numpy(), b[col].to_numpy()
        if x.dtype.kind == "f" or y.dtype.kind == "f":
            x, y = x.astype(float), y.astype(float)
            if not np.array_equal(x, y, equal_nan=True):
                return f"column {col}"
        elif not all(str(p) == str(q) for p, q in zip(x, y)):
            return f"column {col}"
    return None


def read_everywhere(path):
    """The table through pyarrow, pandas and DuckDB; checks they agree."""
    via_arrow = pq.read_table(path).to_pandas()
    via_pandas = pd.read_parquet(path, engine="pyarrow")
    con = duckdb.connect()
    via_duckdb = con.execute("SELECT * FROM read_parquet(?)", [str(path)]).df()
    con.close()
    for name, other in [("pandas", via_pandas), ("duckdb", via_duckdb)]:
        why = same_values(via_arrow, other)
        if why:
            fail(f"{path}: pyarrow and {name} disagree: {why}")
    return via_pandas


def check_added_mass(path, frf):
    omega = 2 * np.pi * frf["f"].to_numpy()
    ratio = frf["f_h1"].to_numpy() / frf["x_h1"].to_numpy()
    lag = frf["f_phase"].to_numpy() - frf["phase"].to_numpy()
    m_add = ratio * np.cos(lag) / omega**2
    c_add = ratio * np.sin(lag) / omega
    # relative to the size of F/Z, so a near-zero part is not a relative blow-up
    scale_m = ratio / omega**2
    scale_c = ratio / omega
    worst = 0.0
    for name, mine, theirs, scale in [("m_add", m_add, frf["m_add"].to_numpy(), scale_m), ("c_add", c_add, frf["c_add"].to_numpy(), scale_c)]:
        ok = np.isfinite(theirs)
        err = np.abs(mine[ok] - theirs[ok]) / np.maximum(scale[ok], 1e-300)
        worst = max(worst, float(err.max(initial=0.0)))
        for i in np.flatnonzero(ok)[err > ADD_TOL]:
            fail(f"{path} row {i}: {name} {theirs[i]!r}, from the harmonics {mine[i]!r}")
    return worst


def spacing_weights(f):
    order = np.argsort(f, kind="stable")
    fs = f[order]
    n = len(f)
    w = np.empty(n)
    w[0] = fs[1] - fs[0]
    w[-1] = fs[-1] - fs[-2]
    w[1:-1] = 0.5 * (fs[2:] - fs[:-2])
    out = np.empty(n)
    out[order] = w
    return out / out.mean()


def eq5(omega, m, c, k, u, c_num):
    """Paper Eq. 5 and its gradient in (m, c)."""
    cn = c if c_num is None else c_num
    n = k**2 + (cn * omega) ** 2
    d = (k - m * omega**2) ** 2 + (c * omega) ** 2
    x = u * np.sqrt(n / d)
    dx_dm = x * (k - m * omega**2) * omega**2 / d
    dx_dc = x * ((c * omega**2 / n if c_num is None else 0.0) - c * omega**2 / d)
    return x, dx_dm, dx_dc


def refit(f, x, k, u, c_primary, numerator, weighting):
    """M_eff, C_eff and their standard errors, by scipy, from a start of its own."""
    omega = 2 * np.pi * f
    w = spacing_weights(f) if weighting == "spacing" else np.ones_like(f)
    c_num = None if numerator == "effective" else c_primary
    sw = np.sqrt(w)

    def res(th):
        return sw * (eq5(omega, math.exp(th[0]), math.exp(th[1]), k, u, c_num)[0] - x) / u

    # start: the resonance of the largest point, then the best of a log grid
    m0 = k / omega[np.argmax(x)] ** 2
    grid = [(math.log(m0 * a), math.log(c_primary * b)) for a in (0.8, 0.9, 1.0, 1.1, 1.25) for b in (0.25, 0.5, 1, 2, 4, 8)]
    start = min(grid, key=lambda th: float(np.sum(res(th) ** 2)))
    sol = least_squares(res, start, method="lm", xtol=1e-15, ftol=1e-15, gtol=1e-15, max_nfev=20000)
    m, c = math.exp(sol.x[0]), math.exp(sol.x[1])
    xm, dm, dc = eq5(omega, m, c, k, u, c_num)
    j = np.stack([dm, dc], axis=1)
    a = j.T @ (w[:, None] * j)
    b = j.T @ ((w**2)[:, None] * j)
    g = j.T @ j
    ai = np.linalg.inv(a)
    cov_unit = ai @ b @ ai
    dof = len(f) - 4 + np.trace(cov_unit @ g)
    s2 = np.sum((xm - x) ** 2) / dof
    return m, c, math.sqrt(s2 * cov_unit[0, 0]), math.sqrt(s2 * cov_unit[1, 1])


def curve_constants(manifest):
    """curve label -> (K, U, C) from the resolved scene of its points."""
    out = {}
    for p in manifest["points"]:
        label = ",".join(part for part in p["label"].split(",") if not part.startswith("drive.f="))
        params = p["scene"]["params"]
        drive = params["drive"]
        if "Coupled" not in drive:
            continue
        const = (params["sdof"]["k"], drive["Coupled"]["u"], params["sdof"]["c"])
        if out.setdefault(label, const) != const:
            fail(f"curve {label}: points with different K, U, C {out[label]} {const}")
    return out


def check_fits(path, fits, frf, manifest):
    consts = curve_constants(manifest)
    weighting = manifest["resolved"]["analysis"]["weights"]
    worst_fit, worst_se = 0.0, 0.0
    for i, row in fits.iterrows():
        pts = frf[frf["curve"] == row["curve"]]
        if len(pts) != row["n_points"]:
            fail(f"{path} row {i}: n_points {row['n_points']}, the frf table has {len(pts)} points of {row['curve']}")
            continue
        k, u, c_primary = consts[row["curve"]]
        m, c, m_se, c_se = refit(pts["f"].to_numpy(), pts["x"].to_numpy(), k, u, c_primary, row["numerator"], weighting)
        for name, mine, theirs, tol in [("m_eff", m, row["m_eff"], FIT_TOL), ("c_eff", c, row["c_eff"], FIT_TOL), ("m_eff_se", m_se, row["m_eff_se"], SE_TOL), ("c_eff_se", c_se, row["c_eff_se"], SE_TOL)]:
            err = abs(mine - theirs) / abs(mine)
            if name.endswith("_se"):
                worst_se = max(worst_se, err)
            else:
                worst_fit = max(worst_fit, err)
            if not err <= tol:
                fail(f"{path} row {i} ({row['curve']}, {row['numerator']}): {name} {theirs!r}, scipy {mine!r} ({err:.2e} relative > {tol})")
    return worst_fit, worst_se


def self_test(root):
    """The checks catch what they are for: a fit off by 1e-5, an added mass
    off by 1e-9, a table whose bytes are not the manifest's."""
    d = Path(root) / "paper"
    manifest = json.loads((d / "manifest.json").read_text())
    frf = pd.read_parquet(d / "frf.parquet")
    fits = pd.read_parquet(d / "fits.parquet")
    cases = []
    bad = fits.copy()
    bad.loc[3, "m_eff"] *= 1 + 1e-5
    cases.append(("m_eff off by 1e-5", lambda: check_fits("fits", bad, frf, manifest)))
    bad_se = fits.copy()
    bad_se.loc[5, "c_eff_se"] *= 1 + 1e-5
    cases.append(("c_eff_se off by 1e-5", lambda: check_fits("fits", bad_se, frf, manifest)))
    bad_add = frf.copy()
    i = int(np.flatnonzero(~frf["rigid"].to_numpy())[0])
    bad_add.loc[i, "c_add"] += 1e-9 * bad_add.loc[i, "f_h1"] / bad_add.loc[i, "x_h1"] / (2 * np.pi * bad_add.loc[i, "f"])
    cases.append(("c_add off by 1e-9 of |F/Z|/ω", lambda: check_added_mass("frf", bad_add)))
    if CSV_EXE.is_file():
        bad_ulp = fits.copy()
        bad_ulp.loc[2, "c_eff"] = np.nextafter(bad_ulp.loc[2, "c_eff"], np.inf)
        cases.append(("c_eff one ulp off its CSV", lambda: check_csv(d / "fits.parquet", bad_ulp)))
        bad_text = fits.copy()
        bad_text.loc[1, "curve"] = bad_text.loc[1, "curve"] + " "
        cases.append(("a curve's name off its CSV by a space", lambda: check_csv(d / "fits.parquet", bad_text)))
        tmp = tempfile.TemporaryDirectory()
        table, dump = read_frames(CSV_EXE, tmp.name)
        if table is not None:
            bad_z = table.copy()
            bad_z.loc[len(bad_z) // 2, "z"] = np.nextafter(bad_z.loc[len(bad_z) // 2, "z"], np.inf)
            cases.append(("a sphere's z one ulp off the LAMMPS dump", lambda: check_frames(bad_z, dump)))
            cases.append(("a frame missing from the dump", lambda: check_frames(table, dump[:-1])))
        mix, mdump = read_frames(CSV_EXE, tmp.name, "frames-mixture.yaml")
        if mix is not None:
            bad_r = mix.copy()
            bad_r.loc[5, "radius"] = np.nextafter(bad_r.loc[5, "radius"], np.inf)
            cases.append(("a sphere's radius one ulp off the mixture's dump", lambda: check_frames(bad_r, mdump)))
            bad_s = mix.copy()
            bad_s.loc[2, "species"] = 1
            cases.append(("a sphere's species off the mixture's dump", lambda: check_frames(bad_s, mdump)))
    global quiet
    quiet, ok = True, True
    for what, run in cases:
        before = len(failures)
        run()
        caught = len(failures) - before
        del failures[before:]
        print(f"self-test: {what}: {'caught' if caught else 'MISSED'}")
        ok &= caught > 0
    quiet = False
    data = bytearray((d / "fits.parquet").read_bytes())
    data[len(data) // 2] ^= 1
    digest = dict(manifest["tables"])["fits.parquet"]
    caught = blake3.blake3(bytes(data)).hexdigest() != digest
    print(f"self-test: one bit flipped in fits.parquet: {'caught' if caught else 'MISSED'}")
    return ok and caught


# the binary `make test` builds; without it the CSV check is skipped (said so)
CSV_EXE = Path(__file__).resolve().parents[2] / "target" / "release" / "pdlab"


def check_csv(path, frame):
    """`pdlab show --csv` of the table read back by pandas as text: every
    float the same bits, every other value the same text; the largest
    difference (0 where they agree)."""
    if not CSV_EXE.is_file():
        return float("nan")
    out = subprocess.run([str(CSV_EXE), "show", "--csv", str(path)], capture_output=True, check=False)
    if out.returncode != 0:
        fail(f"{path}: pdlab show --csv failed: {out.stderr.decode(errors='replace')}")
        return float("nan")
    back = pd.read_csv(io.BytesIO(out.stdout), dtype=str, keep_default_na=False)
    if list(back.columns) != list(frame.columns) or len(back) != len(frame):
        fail(f"{path}: CSV shape {back.shape} {list(back.columns)} vs {frame.shape}")
        return float("nan")
    worst = 0.0
    for col in frame.columns:
        x = frame[col].to_numpy()
        if x.dtype.kind == "f":
            y = np.array([float(v) for v in back[col]])
            same = (x.view(np.uint64) == y.view(np.uint64)) | (np.isnan(x) & np.isnan(y))
            if not same.all():
                fail(f"{path}: CSV column {col} differs")
                worst = max(worst, float(np.nanmax(np.abs(x - y))))
        else:
            text = ["true" if v is True or v is np.True_ else "false" if v is False or v is np.False_ else str(v) for v in x]
            if text != list(back[col]):
                fail(f"{path}: CSV column {col} differs")
                worst = float("inf")
    return worst


def read_frames(exe, workdir, fixture="frames-scene.yaml"):
    """`pdlab sim` of a frames fixture in `workdir`: the Parquet table and
    the dump as ASE reads it."""
    from ase.io import read as ase_read

    scene = Path(__file__).resolve().parents[1] / "fixtures" / fixture
    out = Path(workdir) / "run.parquet"
    run = subprocess.run([str(exe), "sim", "--quiet", str(scene), "--out", str(out)], capture_output=True, check=False)
    if run.returncode != 0:
        fail(f"pdlab sim {scene}: {run.stderr.decode(errors='replace')}")
        return None, None
    table = pq.read_table(out.with_suffix(".frames.parquet")).to_pandas()
    path = out.with_suffix(".lammpstrj")
    dump = ase_read(path, index=":", format="lammps-dump-text", units="metal")
    for atoms, radii in zip(dump, dump_radii(path)):
        atoms.new_array("radius", radii)
    return table, dump


def dump_radii(path):
    """Each frame's `radius` column of a LAMMPS text dump, in id order, read
    from its text (ASE keeps only the columns of fixes, variables and
    computes)."""
    lines = Path(path).read_text().splitlines()
    out, k = [], 0
    while k < len(lines):
        if lines[k] == "ITEM: NUMBER OF ATOMS":
            n = int(lines[k + 1])
        if lines[k].startswith("ITEM: ATOMS "):
            cols = lines[k].split()[2:]
            rows = [lines[k + 1 + a].split() for a in range(n)]
            ids = np.array([int(r[cols.index("id")]) for r in rows])
            out.append(np.array([float(r[cols.index("radius")]) for r in rows])[np.argsort(ids)])
            k += n
        k += 1
    return out


def check_frames(table, dump):
    """The frames table against the dump as ASE reads it: the frame count,
    each frame's TIMESTEP, box (celldisp = floor, cell = lx, ly, lz), ids and
    lab-frame positions (box-frame z + box_z) to the bit; velocities to
    1e-14 after ASE's metal-unit conversion. The number of frames checked."""
    from ase.calculators.lammps import convert

    frames = sorted(table["frame"].unique())
    if len(frames) != len(dump) or not frames:
        fail(f"frames: {len(frames)} in run.frames.parquet, {len(dump)} read by ASE from run.lammpstrj")
        return 0
    vfac = convert(1.0, "velocity", "metal", "ASE")
    for k, atoms in zip(frames, dump):
        rows = table[table["frame"] == k].sort_values("id")
        zb = rows["box_z"].to_numpy()
        pos = np.column_stack([rows["x"], rows["y"], rows["z"].to_numpy() + zb])
        vel = np.column_stack([rows["vx"], rows["vy"], rows["vz"]]) * vfac
        if atoms.info.get("timestep") != int(rows["step"].iloc[0]):
            fail(f"frame {k}: TIMESTEP {atoms.info.get('timestep')}, step {rows['step'].iloc[0]}")
        if not np.array_equal(atoms.positions, pos):
            fail(f"frame {k}: positions differ by up to {np.abs(atoms.positions - pos).max():.3e} m")
        if not np.allclose(atoms.get_velocities(), vel, rtol=1e-14, atol=0):
            fail(f"frame {k}: velocities differ")
        if atoms.get_celldisp().ravel()[2] != zb[0]:
            fail(f"frame {k}: the box's floor {atoms.get_celldisp().ravel()[2]} in the dump, box_z {zb[0]}")
        radius = atoms.get_array("radius")
        if "radius" in rows.columns:
            if not np.array_equal(atoms.numbers, rows["species"].to_numpy() + 1):
                fail(f"frame {k}: the dump's types {list(atoms.numbers)}, the table's species + 1 {list(rows['species'] + 1)}")
            if not np.array_equal(radius, rows["radius"].to_numpy()):
                fail(f"frame {k}: radii differ by up to {np.abs(radius - rows['radius'].to_numpy()).max():.3e} m")
        elif not (np.all(atoms.numbers == 1) and np.all(radius == radius[0])):
            fail(f"frame {k}: a bed of one size with types {sorted(set(atoms.numbers))} and radii {sorted(set(radius))}")
    return len(frames)


def main(root):
    manifests = sorted(Path(root).glob("*/manifest.json"))
    if not manifests:
        fail(f"no results/<name>/manifest.json under {root}")
    w = max(len("experiment"), *(len(m.parent.name) for m in manifests))
    print(f"{'experiment':<{w}} {'tables':>6} {'rows':>7} {'fits':>5} {'fit err':>9} {'SE err':>9} {'add err':>9}")
    for mpath in manifests:
        manifest = json.loads(mpath.read_text())
        d = mpath.parent
        frames, rows = {}, 0
        for name, digest in manifest["tables"]:
            path = d / name
            got = blake3.blake3(path.read_bytes()).hexdigest()
            if got != digest:
                fail(f"{path}: blake3 {got}, the manifest says {digest}")
            frames[name] = read_everywhere(path)
            rows += len(frames[name])
        frf, fits = frames.get("frf.parquet"), frames.get("fits.parquet")
        for table, need in [(frf, FRF_COLUMNS), (fits, FIT_COLUMNS)]:
            if table is None:
                fail(f"{d}: frf.parquet or fits.parquet missing from the manifest")
            elif missing := [c for c in need if c not in table.columns]:
                fail(f"{d}: columns {missing} missing")
        if frf is None or fits is None:
            continue
        for name in ("frf.parquet", "fits.parquet"):
            check_csv(d / name, frames[name])
        add = check_added_mass(d / "frf.parquet", frf)
        fit, se = check_fits(d / "fits.parquet", fits, frf, manifest)
        print(f"{d.name:<{w}} {len(frames):>6} {rows:>7} {len(fits):>5} {fit:>9.1e} {se:>9.1e} {add:>9.1e}")
    print("CSV (pdlab show --csv): frf and fits checked" if CSV_EXE.is_file() else "CSV: skipped, target/release/pdlab not built")
    if CSV_EXE.is_file():
        with tempfile.TemporaryDirectory() as tmp:
            table, dump = read_frames(CSV_EXE, tmp)
            if table is not None:
                n = check_frames(table, dump)
                print(f"frames (pdlab sim, read by ASE {ase.__version__} and pyarrow): {n} frames of {table['id'].nunique()} spheres agree")
            table, dump = read_frames(CSV_EXE, tmp, "frames-mixture.yaml")
            if table is not None:
                n = check_frames(table, dump)
                print(f"frames of two species: {n} frames of {table['id'].nunique()} spheres agree, types and radii too")
    else:
        print("frames: skipped, target/release/pdlab not built")
    print(f"{len(failures)} failures" if failures else "all agree")
    return 1 if failures else 0


if __name__ == "__main__":
    root = sys.argv[1] if len(sys.argv) > 1 else "results"
    if not self_test(root):
        print("self-test failed: a check does not catch what it is for")
        sys.exit(1)
    sys.exit(main(root))

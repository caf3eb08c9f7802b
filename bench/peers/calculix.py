#!/usr/bin/env python3
"""stitchsim beside CalculiX 2.20 (Debian calculix-ccx) on the thesis's Table 5.5 string.

Not part of CI: a peer comparison that needs ccx, installed here when absent (it says so).

1. Frequencies. The string L = 100 mm, E = 73 GPa, rho = 1153 kg/m^3, A = 0.785 mm^2, fixed
   ends, N = 10, 25, 50, 100, 200 trusses, strains 1e-7, 1e-5, 1e-3, modes n = 1..5:
   CalculiX (T3D2 -> C3D8I bricks of side sqrt(A) joined by hinge knots, consistent mass,
   prestress by *INITIAL CONDITIONS, TYPE=STRESS, a no-load *STATIC step, then a
   *STEP, PERTURBATION with *FREQUENCY), its transverse modes identified by shape (not by
   order); stitchsim modal and explicit-FFT (`stitchsim modes --explicit`); the string oracle
   f_n = n/(2L) sqrt(T/(rho A)), the lumped-chain oracle (N c/(pi L)) sin(n pi/(2N)) and the
   consistent-mass chain with the brick section's rotary inertia,
   f_c = sqrt(6 (1 - cos t) / ((2 + cos t) t^2)) f_string (1 - (A/24) (n pi/L)^2), t = n pi/N.
2. Explicit cost. A bar of N = 1e3 and 1e4 elements of 1 mm, fixed at one end, started with a
   uniform axial velocity: stitchsim trusses against CalculiX C3D8R bricks (one per segment,
   square section sqrt(A)), both codes run to the same simulated times T and 2T, alternately,
   three pairs. CalculiX: the marginal wall time between T and 2T per element and increment (so
   start-up and input parsing cancel); stitchsim: its step loop's own timer over the 2T run
   (its runs last milliseconds, below the process start-up noise). The median ratio, and the
   increment each code chose against L_e/c.

Usage: bench/peers/calculix.py [--out DIR] [--quick]
Writes DIR/calculix.md (the tables docs/calculix.md quotes) and DIR/calculix_frequencies.csv,
DIR/calculix_cost.csv; DIR defaults to bench/peers/results (committed, so the README figures
have their source).
"""
import argparse
import csv
import json
import math
import os
import platform
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
L, E, RHO, AREA = 0.1, 73e9, 1153.0, 0.785e-6
ONE_CORE = dict(os.environ, OMP_NUM_THREADS="1", CCX_NPROC_EQUATION_SOLVER="1",
                CCX_NPROC_RESULTS="1", CCX_NPROC_STIFFNESS="1", NUMBER_OF_CPUS="1")


def ensure_ccx():
    if shutil.which("ccx"):
        return
    print("peer: ccx not found; installing Debian's calculix-ccx (not part of CI)", flush=True)
    sudo = [] if os.geteuid() == 0 else ["sudo"]
    subprocess.run(sudo + ["apt-get", "install", "-y", "-q", "calculix-ccx"], check=True,
                   env=dict(os.environ, DEBIAN_FRONTEND="noninteractive"))


def stitchsim_binary():
    # The launcher installs the packages and builds incrementally; then call the binary.
    subprocess.run([os.path.join(ROOT, "stitchsim"), "help"], check=True,
                   stdout=subprocess.DEVNULL)
    return os.path.join(ROOT, "build", "release", "app", "stitchsim")


def string_scene(n_el, strain):
    return f"""[scene]
name = "peer_string_N{n_el}_eps{strain:g}"
[[chain]]
name = "yarn"
start_m = [0.0, 0.0, 0.0]
end_m = [{L!r}, 0.0, 0.0]
elements = {n_el}
area_m2 = {AREA!r}
youngs_modulus_pa = {E!r}
density_kg_m3 = {RHO!r}
prestrain = {strain!r}
[[boundary]]
node_set = "yarn.start"
fix = ["x", "y", "z"]
[[boundary]]
node_set = "yarn.end"
fix = ["x", "y", "z"]
[solver]
duration_s = 1.0
"""


def ccx_string_deck(n_el, strain, modes):
    # CalculiX reads numeric fields of at most 20 characters: 12 significant digits.
    out = ["*HEADING", f"Table 5.5 string, N = {n_el}, strain {strain:g}", "*NODE, NSET=NALL"]
    out += [f"{i + 1}, {L * i / n_el:.12g}, 0.0, 0.0" for i in range(n_el + 1)]
    out.append("*ELEMENT, TYPE=T3D2, ELSET=EALL")
    out += [f"{e + 1}, {e + 1}, {e + 2}" for e in range(n_el)]
    out += ["*SOLID SECTION, ELSET=EALL, MATERIAL=YARN", f"{AREA:.12g}",
            "*MATERIAL, NAME=YARN", "*ELASTIC", f"{E:.12g}, 0.0", "*DENSITY", f"{RHO:.12g}",
            "*NSET, NSET=ENDS", "1,", f"{n_el + 1},", "*BOUNDARY", "ENDS, 1, 3",
            "*INITIAL CONDITIONS, TYPE=STRESS"]
    s = E * strain  # each truss is expanded to a C3D8I brick: 8 integration points
    out += [f"{e + 1}, {ip}, {s:.12g}, 0.0, 0.0, 0.0, 0.0, 0.0"
            for e in range(n_el) for ip in range(1, 9)]
    out += ["*STEP", "*STATIC", "*END STEP", "*STEP, PERTURBATION", "*FREQUENCY", str(modes),
            "*NODE PRINT, NSET=NALL", "U", "*END STEP"]
    return "\n".join(out) + "\n"


def parse_ccx_modes(dat_text):
    """[(frequency_hz, [(ux, uy, uz) per node])] from a *FREQUENCY .dat file."""
    head = dat_text.split("P A R T I C")[0]
    freqs = [float(m.group(1)) for m in
             re.finditer(r"^\s+\d+\s+\S+\s+\S+\s+(\S+)\s+\S+\s*$", head, re.M)]
    blocks = dat_text.split("displacements (vx,vy,vz)")[1:]
    shapes = []
    for b in blocks:
        rows = re.findall(r"^\s+\d+\s+(\S+)\s+(\S+)\s+(\S+)\s*$", b.split("E I G E N")[0], re.M)
        shapes.append([tuple(float(v) for v in r) for r in rows])
    return list(zip(freqs, shapes))


def transverse_order(shape):
    """Half-wave count n of a transverse mode, or None for an axial (or mixed) one."""
    ax = sum(u[0] ** 2 for u in shape)
    tr = sum(u[1] ** 2 + u[2] ** 2 for u in shape)
    if tr <= 0 or ax > 1e-6 * tr:
        return None
    # Principal transverse direction (a degenerate pair mixes y and z): largest eigenvector of
    # the 2x2 covariance of (uy, uz).
    syy = sum(u[1] ** 2 for u in shape)
    szz = sum(u[2] ** 2 for u in shape)
    syz = sum(u[1] * u[2] for u in shape)
    ang = 0.5 * math.atan2(2 * syz, syy - szz)
    w = [u[1] * math.cos(ang) + u[2] * math.sin(ang) for u in shape[1:-1]]
    peak = max(abs(x) for x in w)
    signs = [x > 0 for x in w if abs(x) > 1e-6 * peak]
    return 1 + sum(1 for a, b in zip(signs, signs[1:]) if a != b)


def ccx_frequencies(n_el, strain, work):
    deck = os.path.join(work, f"string_{n_el}_{strain:g}")
    with open(deck + ".inp", "w") as f:
        f.write(ccx_string_deck(n_el, strain, modes=min(14, 3 * (n_el - 1))))
    subprocess.run(["ccx", "-i", deck], cwd=work, env=ONE_CORE, check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    with open(deck + ".dat") as f:
        modes = parse_ccx_modes(f.read())
    by_order = {}
    for freq, shape in modes:
        n = transverse_order(shape)
        if n is not None and n not in by_order:
            by_order[n] = freq
    return by_order


def oracles(n, n_el, strain):
    tension, mu = E * AREA * strain, RHO * AREA
    f_string = n / (2 * L) * math.sqrt(tension / mu)
    f_lumped = n_el * math.sqrt(tension / mu) / (math.pi * L) * math.sin(n * math.pi / (2 * n_el))
    t = n * math.pi / n_el
    f_consistent = f_string * math.sqrt(6 * (1 - math.cos(t)) / ((2 + math.cos(t)) * t * t))
    rotary = (AREA / 24) * (n * math.pi / L) ** 2
    return f_string, f_lumped, f_consistent * (1 - rotary), rotary


def frequency_study(exe, work, quick):
    rows = []
    n_list = [10, 25, 50, 100] if quick else [10, 25, 50, 100, 200]
    strains = [1e-5, 1e-3] if quick else [1e-7, 1e-5, 1e-3]
    for strain in strains:
        for n_el in n_list:
            scene = os.path.join(work, f"string_{n_el}_{strain:g}.toml")
            with open(scene, "w") as f:
                f.write(string_scene(n_el, strain))
            js = scene + ".json"
            subprocess.run([exe, "modes", scene, "--count", "5", "--explicit", "--json", js],
                           check=True, stdout=subprocess.DEVNULL)
            with open(js) as f:
                ours = json.load(f)
            ccx = ccx_frequencies(n_el, strain, work)
            for n in range(1, 6):
                fs, fl, fcr, rot = oracles(n, n_el, strain)
                rows.append(dict(N=n_el, strain=strain, n=n, ccx=ccx.get(n, float("nan")),
                                 modal=ours["transverse_hz"][n - 1],
                                 explicit=ours["explicit_hz"][n - 1], string=fs, lumped=fl,
                                 consistent_rotary=fcr, rotary=rot))
            print(f"peer: frequencies N = {n_el}, strain {strain:g} done", flush=True)
    return rows


def bar_scene(n_el, duration):
    return f"""[scene]
name = "peer_bar_N{n_el}"
[[chain]]
name = "bar"
start_m = [0.0, 0.0, 0.0]
end_m = [{1e-3 * n_el!r}, 0.0, 0.0]
elements = {n_el}
area_m2 = {AREA!r}
youngs_modulus_pa = {E!r}
density_kg_m3 = {RHO!r}
[[boundary]]
node_set = "bar.start"
fix = ["x", "y", "z"]
[[initial]]
quantity = "velocity"
chain = "bar"
shape = "uniform"
direction = [1.0, 0.0, 0.0]
amplitude_m_s = 0.01
[solver]
duration_s = {duration!r}
[output]
history_interval_s = {duration!r}
vtk_frames = 0
"""


def ccx_bar_deck(n_el, duration):
    a, s = 1e-3, math.sqrt(AREA)
    corners = [(-s / 2, -s / 2), (s / 2, -s / 2), (s / 2, s / 2), (-s / 2, s / 2)]
    out = ["*HEADING", f"bar of {n_el} C3D8R bricks", "*NODE, NSET=NALL"]
    for i in range(n_el + 1):
        out += [f"{4 * i + k + 1}, {i * a:.12g}, {y:.12g}, {z:.12g}"
                for k, (y, z) in enumerate(corners)]
    out.append("*ELEMENT, TYPE=C3D8R, ELSET=EALL")
    for e in range(n_el):
        nodes = [4 * e + k + 1 for k in range(4)] + [4 * (e + 1) + k + 1 for k in range(4)]
        out.append(f"{e + 1}, " + ", ".join(map(str, nodes)))
    out += ["*SOLID SECTION, ELSET=EALL, MATERIAL=YARN", "*MATERIAL, NAME=YARN", "*ELASTIC",
            f"{E:.12g}, 0.0", "*DENSITY", f"{RHO:.12g}", "*NSET, NSET=FIX", "1, 2, 3, 4",
            "*BOUNDARY", "FIX, 1, 3", "*INITIAL CONDITIONS, TYPE=VELOCITY", "NALL, 1, 0.01",
            "*STEP, INC=100000000", "*DYNAMIC, EXPLICIT", f"{duration / 10:.12g}, {duration:.12g}",
            "*NODE FILE, FREQUENCY=100000000", "U", "*END STEP"]
    return "\n".join(out) + "\n"


def run_ccx_bar(n_el, duration, work):
    deck = os.path.join(work, f"bar_{n_el}_{duration:.3e}")
    with open(deck + ".inp", "w") as f:
        f.write(ccx_bar_deck(n_el, duration))
    t0 = time.perf_counter()
    p = subprocess.run(["ccx", "-i", deck], cwd=work, env=ONE_CORE, check=True,
                       capture_output=True, text=True)
    wall = time.perf_counter() - t0
    dt = float(re.search(r"SELECTED time increment:\s*(\S+)", p.stdout).group(1))
    return wall, dt, round(duration / dt)


def run_ours_bar(exe, n_el, duration, work):
    scene = os.path.join(work, f"bar_{n_el}_{duration:.3e}.toml")
    with open(scene, "w") as f:
        f.write(bar_scene(n_el, duration))
    out = scene + ".out"
    t0 = time.perf_counter()
    subprocess.run([exe, "run", scene, "--out", out, "--quiet"], check=True,
                   stdout=subprocess.DEVNULL, env=ONE_CORE)
    wall = time.perf_counter() - t0
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    # The solver's own timer of its step loop (no process start, no scene parsing).
    return wall, s["dt_initial_s"], s["steps"], s["wall_s"]


def cost_study(exe, work, quick):
    rows = []
    c = math.sqrt(E / RHO)
    transit = 1e-3 / c  # element transit time L_e / c
    for n_el in ([1000] if quick else [1000, 10000]):
        # T: about 400 CalculiX increments at its increment (~0.34 L_e/c, measured below).
        t1 = 400 * 0.34 * transit
        pairs = []
        for k in range(3):
            ccx1, ccx2 = run_ccx_bar(n_el, t1, work), run_ccx_bar(n_el, 2 * t1, work)
            our1, our2 = run_ours_bar(exe, n_el, t1, work), run_ours_bar(exe, n_el, 2 * t1, work)
            ns_ccx = 1e9 * (ccx2[0] - ccx1[0]) / (n_el * (ccx2[2] - ccx1[2]))
            # stitchsim's T-run lasts a few ms, below the noise of process start-up, so its
            # cost is its step loop's own timer over the 2T run (setup excluded, as in the
            # marginal CalculiX figure).
            ns_our = 1e9 * our2[3] / (n_el * our2[2])
            pairs.append((ns_ccx, ns_our, ccx1[1], our1[1]))
            print(f"peer: cost N = {n_el} pair {k + 1}: ccx {ns_ccx:.1f} ns, "
                  f"stitchsim {ns_our:.2f} ns per element-step", flush=True)
        rows.append(dict(N=n_el, ccx_ns=statistics.median(p[0] for p in pairs),
                         ours_ns=statistics.median(p[1] for p in pairs),
                         ratio=statistics.median(p[0] / p[1] for p in pairs),
                         ccx_dt_over_transit=pairs[0][2] / transit,
                         ours_dt_over_transit=pairs[0][3] / transit,
                         pairs=pairs))
    return rows


def write_report(out, freq, cost):
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, "calculix_frequencies.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(freq[0].keys()))
        w.writeheader()
        w.writerows(freq)
    with open(os.path.join(out, "calculix_cost.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["N", "pair", "ccx_ns_per_element_step", "stitchsim_ns_per_element_step"])
        for r in cost:
            for k, p in enumerate(r["pairs"]):
                w.writerow([r["N"], k + 1, p[0], p[1]])
    cpu = "?"
    try:
        with open("/proc/cpuinfo") as f:
            cpu = re.search(r"model name\s*:\s*(.*)", f.read()).group(1)
    except (OSError, AttributeError):
        pass
    lines = [f"Machine: {cpu}, {os.cpu_count()} cores, {platform.platform()}; one core used.",
             f"Rerun: `bench/peers/calculix.py` ({time.strftime('%Y-%m-%d')}).", "",
             "### Frequencies [Hz] (transverse mode n; CalculiX modes identified by shape)", "",
             "| N | strain | n | CalculiX | stitchsim modal | stitchsim explicit | string | lumped "
             "chain | consistent + rotary | CalculiX / (consistent + rotary) - 1 | modal / lumped "
             "- 1 | explicit / modal - 1 |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in freq:
        lines.append(
            f"| {r['N']} | {r['strain']:g} | {r['n']} | {r['ccx']:.7g} | {r['modal']:.10g} | "
            f"{r['explicit']:.10g} | {r['string']:.10g} | {r['lumped']:.10g} | "
            f"{r['consistent_rotary']:.7g} | {r['ccx'] / r['consistent_rotary'] - 1:.2e} | "
            f"{r['modal'] / r['lumped'] - 1:.1e} | {r['explicit'] / r['modal'] - 1:.1e} |")
    lines += ["", "### Explicit cost (marginal wall time between T and 2T, median of 3 pairs)", "",
              "| elements | CalculiX C3D8R (ns/element-step) | stitchsim truss (ns/element-step) "
              "| ratio | CalculiX dt / (L_e/c) | stitchsim dt / (L_e/c) |",
              "|---|---|---|---|---|---|"]
    for r in cost:
        lines.append(f"| {r['N']} | {r['ccx_ns']:.1f} | {r['ours_ns']:.2f} | {r['ratio']:.0f} | "
                     f"{r['ccx_dt_over_transit']:.3f} | {r['ours_dt_over_transit']:.3f} |")
    text = "\n".join(lines) + "\n"
    with open(os.path.join(out, "calculix.md"), "w") as f:
        f.write(text)
    print(text)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", default=os.path.join(ROOT, "bench", "peers", "results"))
    ap.add_argument("--quick", action="store_true", help="fewer meshes, strains and sizes")
    args = ap.parse_args()
    ensure_ccx()
    exe = stitchsim_binary()
    with tempfile.TemporaryDirectory(prefix="stitchsim-peer-") as work:
        freq = frequency_study(exe, work, args.quick)
        cost = cost_study(exe, work, args.quick)
    write_report(args.out, freq, cost)
    return 0


if __name__ == "__main__":
    sys.exit(main())

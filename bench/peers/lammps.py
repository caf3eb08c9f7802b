#!/usr/bin/env python3
"""stitchsim beside LAMMPS (Debian lammps) on a bead-spring chain: the same work, timed alternately.

Not part of CI: a peer comparison that needs LAMMPS, installed here (Debian's `lammps`, binary
`lmp`) when absent, and says so. Python standard library only.

The problem. A straight chain of N elements of L0 = 1 mm along x, E = 73 GPa, rho = 1153 kg/m^3,
A = 0.785 mm^2 (the bench_truss chain), both ends fixed, no prestrain, started at rest in its
position with the velocity of one standing mode along the chain, v_i = V sin(n pi i / N) with
n = N / 20 (a half-wave of 20 elements; the node 10 is an antinode), strain amplitude 1e-3.
- stitchsim: the chain as a scene (trusses, lumped mass rho A L0 per interior node, half at the
  ends), run by its CLI, `stitchsim run SCENE --threads T`; the increment is its stable one
  (safety factor 0.9) and stays fixed (`dt_update_interval` above the step count), so that
  LAMMPS can take the same one.
- LAMMPS: the same nodes as atoms (atom_style bond, units si), bond_style harmonic with LAMMPS's
  E = K (r - r0)^2, so K = E A / (2 L0) and r0 = L0 give the truss's force E A (r - L0) / L0;
  the same masses (two atom types: the interior's and the ends' half), no pair forces
  (pair_style none: no pair neighbour list is built; a communication cutoff of 3 L0 gives the
  ghost atoms a bond across two ranks needs), the two end atoms outside the fix nve group
  (velocity Verlet, the same positions as central differences), the same increment and number
  of steps, thermo output only at the first and the last step, no list rebuilt during the
  loop (checked: "Neighbor list builds = 0"). Two cores: `mpirun -np 2 lmp`
  (Open MPI, the box split along the chain); the Debian build has no OPENMP package.

What is timed: stitchsim's own timer of its step loop (summary.json `wall_s`: forces, the
node update, the energy ledger and guard every step; the scene reading and the model's set-up
are outside it), LAMMPS's "Loop time" (the run's steps; read_data and set-up outside it; its
energies are computed on the two thermo steps only). ns per element-step = time / (N steps).
Rounds alternate: stitchsim, LAMMPS, stitchsim, LAMMPS, ...; the table gives the medians.

The check that both did the same work. The lumped chain's mode is exact: its fully discrete
solution is u_i^k = b sin(omega_d k dt) sin(n pi i / N), with omega_s = 2 (c / L0) sin(theta / 2),
theta = n pi / N (the chain, exact in time) and sin(omega_d dt / 2) = omega_s dt / 2 (central
differences); b = V dt / sin(omega_d dt). The script computes omega_d, omega_s and the
continuum c n pi / L and checks:
1. frequency: a run of about 25 periods on the smallest size with the antinode's displacement
   every step, in both codes; the frequency from its zero crossings (linear interpolation) must
   equal omega_d / (2 pi) to within the interpolation's bound (each crossing within
   dt h tan(h) / 8, h = omega_d dt, plus the printed digits), for each code and between them,
   and that bound must be below a tenth of the central-difference period error
   omega_d / omega_s - 1, so that the check tells the integrator's dispersion apart; and the
   two histories must agree point by point within the tolerance of 2 at their end;
2. every timed run's final state: the antinode's displacement over b and the kinetic and bond
   energies over the mode's energy, against the fully discrete solution and between the codes,
   to within a hundredth of the phase the central-difference dispersion has made by then,
   k dt (omega_d - omega_s).
Either failing ends the script with exit status 1 and the differences.

Usage: bench/peers/lammps.py [--sizes 10000,100000,1000000] [--rounds 3] [--threads 1,2]
                             [--out DIR] [--dry-run] [--work DIR] [--stitchsim PATH]
Writes DIR/lammps.md and DIR/lammps.json; DIR defaults to bench/peers/results. --dry-run
installs and runs nothing: it checks the analysis on a pure-Python chain, writes both codes'
inputs for the sizes (into --work) and checks them (K, r0, masses, velocities, increment, steps).
"""
import argparse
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
import tomllib

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
E, RHO, AREA, L0 = 73e9, 1153.0, 0.785e-6, 1e-3  # Pa, kg/m^3, m^2, m
SAFETY = 0.9               # stitchsim's default safety factor on the stable increment
HALF_WAVE = 20             # elements per half-wave of the mode; its antinode is node 10
PROBE = HALF_WAVE // 2
STRAIN_AMPLITUDE = 1e-3    # the mode's largest element strain
ELEMENT_STEPS = 1e8        # per timed run: steps = ELEMENT_STEPS / N, at least 100
CHECK_PERIODS = 25         # the frequency check's run length
EPS = sys.float_info.epsilon
ONE_THREAD = dict(os.environ, OMP_NUM_THREADS="1")


class CheckFailed(Exception):
    pass


# ----------------------------------------------------------------------------------------------
# The problem and its fully discrete solution


def mass():
    """Lumped mass of an interior node [kg]; the end nodes carry half of it."""
    return RHO * AREA * L0


def bond_k():
    """LAMMPS's harmonic K [J/m^2]: K (r - r0)^2 = (1/2) (E A / L0) (r - L0)^2."""
    return E * AREA / (2.0 * L0)


def nominal_dt():
    return SAFETY * L0 / math.sqrt(E / RHO)


def mode_of(n_el):
    if n_el % HALF_WAVE:
        raise SystemExit(f"lammps.py: {n_el} elements: the size must be a multiple of {HALF_WAVE}")
    return n_el // HALF_WAVE


def frequencies(n_el, dt):
    """Angular frequencies [rad/s] of the mode: continuum, lumped chain, central differences."""
    c = math.sqrt(E / RHO)
    theta = mode_of(n_el) * math.pi / n_el
    w_continuum = c * theta / L0
    w_chain = 2.0 * c / L0 * math.sin(theta / 2.0)
    if w_chain * dt >= 2.0:
        raise SystemExit(f"lammps.py: dt = {dt:g} s is above the mode's stability limit")
    w_cd = 2.0 / dt * math.asin(w_chain * dt / 2.0)
    return w_continuum, w_chain, w_cd


def amplitude(n_el):
    """b [m]: the mode's displacement amplitude for the strain amplitude."""
    theta = mode_of(n_el) * math.pi / n_el
    return STRAIN_AMPLITUDE * L0 / (2.0 * math.sin(theta / 2.0))


def velocity_amplitude(n_el, dt):
    """V [m/s]: u^1 = dt V s_i makes u^k = b sin(omega_d k dt) s_i."""
    w_cd = frequencies(n_el, dt)[2]
    return amplitude(n_el) * math.sin(w_cd * dt) / dt


def node_velocity(n_el, i, v_amp):
    # As the scene builder evaluates it (core/model/scene.cc): value * sin(mode * pi * i / N).
    return v_amp * math.sin(mode_of(n_el) * math.pi * i / n_el)


def exact_state(n_el, dt, steps):
    """The fully discrete solution after `steps` steps: the antinode's u / b, and E_kinetic and
    E_bond over the mode's energy E_0 = (1/2) m V^2 N / 2."""
    w_cd = frequencies(n_el, dt)[2]
    phase = w_cd * dt * steps
    theta = mode_of(n_el) * math.pi / n_el
    b = amplitude(n_el)
    v_amp = velocity_amplitude(n_el, dt)
    e0 = 0.5 * mass() * v_amp ** 2 * n_el / 2.0  # sum of sin^2 over the interior nodes: N / 2
    # v_k = (u^(k+1) - u^(k-1)) / (2 dt) = V cos(phase); sum (s_(i+1) - s_i)^2 = N (1 - cos theta).
    kinetic = 0.5 * mass() * (v_amp * math.cos(phase)) ** 2 * n_el / 2.0
    bond = bond_k() * (b * math.sin(phase)) ** 2 * n_el * (1.0 - math.cos(theta))
    return dict(u=math.sin(phase) * math.sin(mode_of(n_el) * math.pi * PROBE / n_el),
                kinetic=kinetic / e0, bond=bond / e0, e0=e0)


def state_tolerance(n_el, dt, steps):
    """A hundredth of the phase the central-difference dispersion has made after `steps`."""
    _, w_chain, w_cd = frequencies(n_el, dt)
    return 0.01 * steps * dt * abs(w_cd - w_chain)


def steps_for(n_el, element_steps):
    return max(100, int(round(element_steps / n_el)))


def run_duration(dt, steps):
    """t after `steps` increments, summed as the solver sums them (t += dt), so that a run of
    this duration makes exactly `steps` full steps (its last test is t >= t_end (1 - 1e-14))."""
    t = 0.0
    for _ in range(steps):
        t += dt
    return t


# ----------------------------------------------------------------------------------------------
# Frequency from a displacement history


def zero_crossings(u):
    """Crossing times (in steps, linear interpolation) of a sampled signal u[k]."""
    out = []
    for k in range(len(u) - 1):
        a, b = u[k], u[k + 1]
        if a == 0.0:
            out.append(float(k))
        elif a * b < 0.0:
            out.append(k + a / (a - b))
    return out


def measured_frequency(u, dt):
    """(angular frequency [rad/s], time between first and last crossing [s]) from u[k]."""
    z = zero_crossings(u)
    if len(z) < 5:
        raise CheckFailed(f"the probe's history has {len(z)} zero crossings; 5 or more needed")
    span = (z[-1] - z[0]) * dt
    return math.pi * (len(z) - 1) / span, span


def frequency_bound(w_cd, dt, span, u_digits_rel):
    """Relative bound of the measured frequency's error: the linear interpolation puts a crossing
    of b sin(w t) within (dt^2 / 8) max|u''| / min|u'| = dt h tan(h) / 8 of the true one
    (h = w dt, within a step of a zero), the history's rounding (relative u_digits_rel of b)
    within u_digits_rel / (w cos h); the first and the last crossing each."""
    h = w_cd * dt
    per_crossing = dt * h * math.tan(h) / 8.0 + u_digits_rel / (w_cd * math.cos(h))
    return 2.0 * per_crossing / span


# ----------------------------------------------------------------------------------------------
# Inputs: our scene, the LAMMPS data file and input


def our_scene(n_el, v_amp, duration, history_interval):
    return f"""[scene]
name = "peer_lammps_chain_N{n_el}"
[[chain]]
name = "yarn"
start_m = [0.0, 0.0, 0.0]
end_m = [{L0 * n_el!r}, 0.0, 0.0]
elements = {n_el}
area_m2 = {AREA!r}
youngs_modulus_pa = {E!r}
density_kg_m3 = {RHO!r}
[[boundary]]
node_set = "yarn.start"
fix = ["x", "y", "z"]
[[boundary]]
node_set = "yarn.end"
fix = ["x", "y", "z"]
[[initial]]
quantity = "velocity"
chain = "yarn"
shape = "sine"
mode = {mode_of(n_el)}
direction = [1.0, 0.0, 0.0]
amplitude_m_s = {v_amp!r}
[solver]
duration_s = {duration!r}
safety_factor = {SAFETY!r}
dt_update_interval = 100000000
[output]
history_interval_s = {history_interval!r}
vtk_frames = 0
probes = ["yarn.{PROBE}"]
"""


def write_lammps_data(path, n_el, v_amp):
    m = mass()
    with open(path, "w") as f:
        f.write(f"bead-spring chain of {n_el} bonds (bench/peers/lammps.py)\n\n")
        f.write(f"{n_el + 1} atoms\n{n_el} bonds\n2 atom types\n1 bond types\n\n")
        f.write(f"{-L0!r} {L0 * (n_el + 1)!r} xlo xhi\n{-L0!r} {L0!r} ylo yhi\n"
                f"{-L0!r} {L0!r} zlo zhi\n\n")
        # Type 1: the two end atoms (half a node's mass), type 2: the interior ones.
        f.write(f"Masses\n\n1 {0.5 * m!r}\n2 {m!r}\n\nAtoms # bond\n\n")
        f.writelines(f"{i + 1} 1 {1 if i in (0, n_el) else 2} {L0 * i!r} 0.0 0.0\n"
                     for i in range(n_el + 1))
        f.write("\nVelocities\n\n")
        f.writelines(f"{i + 1} {node_velocity(n_el, i, v_amp) if 0 < i < n_el else 0.0!r} 0.0 0.0\n"
                     for i in range(n_el + 1))
        f.write("\nBonds\n\n")
        f.writelines(f"{i + 1} 1 {i + 1} {i + 2}\n" for i in range(n_el))


def lammps_input(data_file, n_el, dt, steps, thermo_every):
    return f"""# bench/peers/lammps.py: a chain of {n_el} harmonic bonds, {steps} steps of {dt!r} s
units si
dimension 3
boundary f f f
atom_style bond
atom_modify map array
processors * 1 1
read_data {data_file}
bond_style harmonic
bond_coeff 1 {bond_k()!r} {L0!r}
pair_style none
comm_modify cutoff {3 * L0!r}
neighbor {0.1 * L0!r} bin
neigh_modify delay 0 every 1 check yes
group ends id 1 {n_el + 1}
group mobile subtract all ends
fix verlet mobile nve
compute kinetic all ke
variable u_probe equal x[{PROBE + 1}]-{PROBE * L0!r}
timestep {dt!r}
thermo_style custom step c_kinetic ebond v_u_probe
thermo_modify norm no format float %.17g
thermo {thermo_every}
run {steps}
"""


# ----------------------------------------------------------------------------------------------
# Running the two codes


def ensure_lammps():
    for name in ("lmp", "lmp_serial", "lmp_mpi"):
        if shutil.which(name):
            return shutil.which(name)
    print("lammps.py: LAMMPS (lmp) not found; installing Debian's lammps (not part of CI)",
          flush=True)
    sudo = [] if os.geteuid() == 0 else ["sudo"]
    cmd = sudo + ["apt-get", "install", "-y", "-q", "lammps"]
    try:
        subprocess.run(cmd, check=True, env=dict(os.environ, DEBIAN_FRONTEND="noninteractive"))
    except (OSError, subprocess.CalledProcessError) as e:
        raise SystemExit(f"lammps.py: `{' '.join(cmd)}` failed ({e}); install LAMMPS yourself "
                         "(Debian: apt-get update, then apt-get install lammps) and rerun")
    if not shutil.which("lmp"):
        raise SystemExit("lammps.py: the lammps package is installed but `lmp` is not on PATH "
                         "(dpkg -L lammps lists its binaries)")
    return shutil.which("lmp")


def stitchsim_binary(given):
    if given:
        return os.path.abspath(given)
    # The launcher installs the packages and builds incrementally; then call the binary.
    subprocess.run([os.path.join(ROOT, "stitchsim"), "help"], check=True,
                   stdout=subprocess.DEVNULL)
    return os.path.join(ROOT, "build", "release", "app", "stitchsim")


def our_increment(exe, n_el, work):
    """The stable increment stitchsim takes for this chain [s] (a one-step run)."""
    scene = os.path.join(work, f"probe_{n_el}.toml")
    with open(scene, "w") as f:
        f.write(our_scene(n_el, 1.0, 1e-12, 1e-12))
    out = scene + ".out"
    subprocess.run([exe, "run", scene, "--out", out, "--quiet", "--threads", "1"], check=True,
                   stdout=subprocess.DEVNULL)
    with open(os.path.join(out, "summary.json")) as f:
        return json.load(f)["dt_initial_s"]


def read_history(path, column):
    with open(path) as f:
        head = f.readline().strip().split(",")
        ks, cs = head.index("step"), head.index(column)
        rows = [line.strip().split(",") for line in f if line.strip()]
    return [(int(r[ks]), float(r[cs])) for r in rows]


def run_ours(exe, scene_path, threads):
    out = scene_path + f".out{threads}"
    subprocess.run([exe, "run", scene_path, "--out", out, "--quiet", "--threads", str(threads)],
                   check=True, stdout=subprocess.DEVNULL, env=ONE_THREAD)
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    if s["status"] != "completed":
        raise CheckFailed(f"stitchsim {scene_path}: status {s['status']}: {s.get('message')}")
    hist = read_history(os.path.join(out, "history.csv"), f"yarn.{PROBE}[{PROBE}]_ux_m")
    return dict(wall_s=s["wall_s"], ns=s["ns_per_element_step"], steps=s["steps"],
                dt=s["dt_initial_s"], threads=s["threads"], kinetic=s["energy_J"]["kinetic"],
                bond=s["energy_J"]["internal"], history=hist)


def lammps_command(lmp, ranks):
    if ranks == 1:
        return [lmp]
    root = ["--allow-run-as-root"] if os.geteuid() == 0 else []
    return ["mpirun", "-np", str(ranks), "--bind-to", "none"] + root + [lmp]


def run_lammps(lmp, input_path, ranks):
    log = input_path + f".log{ranks}"
    cmd = lammps_command(lmp, ranks) + ["-in", input_path, "-log", log, "-screen", "none",
                                        "-nocite"]
    p = subprocess.run(cmd, cwd=os.path.dirname(input_path), env=ONE_THREAD, capture_output=True,
                       text=True)
    if p.returncode != 0:
        tail = ""
        if os.path.exists(log):
            with open(log) as f:
                tail = "".join(f.readlines()[-15:])
        raise CheckFailed(f"LAMMPS failed ({' '.join(cmd)}), exit {p.returncode}:\n"
                          f"{p.stderr[-2000:]}\n{tail}")
    with open(log) as f:
        text = f.read()
    m = re.search(r"Loop time of (\S+) on (\d+) procs for (\d+) steps with (\d+) atoms", text)
    if not m:
        raise CheckFailed(f"no 'Loop time' line in {log}")
    loop, procs, steps, atoms = float(m.group(1)), int(m.group(2)), int(m.group(3)), int(m.group(4))
    rows = []
    head = re.search(r"^\s*Step\s+c_kinetic\s+E_bond\s+v_u_probe\s*$", text, re.M)
    for line in text[head.end():m.start()].splitlines():
        parts = line.split()
        if len(parts) == 4 and parts[0].isdigit():
            rows.append((int(parts[0]), float(parts[1]), float(parts[2]), float(parts[3])))
    breakdown = {}
    for name in ("Pair", "Bond", "Neigh", "Comm", "Output", "Modify", "Other"):
        b = re.search(rf"^{name}\s*\|.*\|\s*(\S+)\s*$", text, re.M)
        if b:
            breakdown[name] = float(b.group(1))
    builds = re.search(r"^Neighbor list builds = (\d+)", text, re.M)
    # Topology lists are built once at set-up; a rebuild during the loop would be work stitchsim
    # does not do (its chains have no neighbour lists).
    if builds and int(builds.group(1)) != 0:
        raise CheckFailed(f"LAMMPS rebuilt its lists {builds.group(1)} times during the loop")
    return dict(loop_s=loop, procs=procs, steps=steps, atoms=atoms, rows=rows,
                breakdown_percent=breakdown)


# ----------------------------------------------------------------------------------------------
# The checks


def check_frequency(exe, lmp, n_el, dt, work):
    """Check 1: the mode's frequency in both codes against central differences' omega_d."""
    w_c, w_s, w_d = frequencies(n_el, dt)
    steps = int(math.ceil(CHECK_PERIODS * 2.0 * math.pi / (w_d * dt)))
    v_amp = velocity_amplitude(n_el, dt)
    scene = os.path.join(work, f"check_{n_el}.toml")
    with open(scene, "w") as f:
        f.write(our_scene(n_el, v_amp, run_duration(dt, steps), 0.5 * dt))
    ours = run_ours(exe, scene, 1)
    data = os.path.join(work, f"chain_{n_el}.data")
    write_lammps_data(data, n_el, v_amp)
    inp = os.path.join(work, f"check_{n_el}.in")
    with open(inp, "w") as f:
        f.write(lammps_input(data, n_el, dt, steps, 1))
    lmps = run_lammps(lmp, inp, 1)
    b = amplitude(n_el)
    u_ours = [u / b for k, u in sorted(dict(ours["history"]).items())]
    u_lmp = [r[3] / b for r in lmps["rows"]]
    if len(u_ours) != steps + 1 or len(u_lmp) != steps + 1:
        raise CheckFailed(f"frequency check: {len(u_ours)} and {len(u_lmp)} history rows, "
                          f"{steps + 1} expected")
    f_ours, span = measured_frequency(u_ours, dt)
    f_lmp, _ = measured_frequency(u_lmp, dt)
    # stitchsim prints u with 13 significant digits; LAMMPS's x is a double near x = 10 L0.
    tol = frequency_bound(w_d, dt, span, 1e-12 + 2.0 * EPS * (PROBE + 1) * L0 / b)
    dispersion = w_d / w_s - 1.0
    # The two histories point by point, against a hundredth of the dispersion's phase by the end.
    u_diff = max(abs(a - b) for a, b in zip(u_ours, u_lmp))
    u_tol = state_tolerance(n_el, dt, steps)
    res = dict(elements=n_el, mode=mode_of(n_el), steps=steps, dt_s=dt,
               f_continuum_hz=w_c / (2 * math.pi), f_chain_hz=w_s / (2 * math.pi),
               f_central_difference_hz=w_d / (2 * math.pi), f_stitchsim_hz=f_ours / (2 * math.pi),
               f_lammps_hz=f_lmp / (2 * math.pi), stitchsim_rel=f_ours / w_d - 1.0,
               lammps_rel=f_lmp / w_d - 1.0, between_rel=f_lmp / f_ours - 1.0,
               dispersion_rel=dispersion, tolerance_rel=tol, history_max_diff=u_diff,
               history_tolerance=u_tol)
    problems = []
    if tol > 0.1 * abs(dispersion):
        problems.append(f"the bound {tol:.2e} does not resolve the dispersion {dispersion:.2e}")
    for key in ("stitchsim_rel", "lammps_rel"):
        if not abs(res[key]) <= tol:
            problems.append(f"{key} = {res[key]:.3e} beyond {tol:.3e}")
    if not abs(res["between_rel"]) <= 2 * tol:
        problems.append(f"LAMMPS / stitchsim - 1 = {res['between_rel']:.3e} beyond {2 * tol:.3e}")
    if not u_diff <= u_tol:
        problems.append(f"the histories differ by {u_diff:.3e} b, beyond {u_tol:.3e} b")
    res["pass"] = not problems
    res["problems"] = problems
    return res


def compare_state(n_el, dt, steps, ours, lmps):
    """Check 2 on one pair of timed runs: the final state against the exact one and between."""
    exact = exact_state(n_el, dt, steps)
    b, e0 = amplitude(n_el), exact["e0"]
    last = lmps["rows"][-1]
    if last[0] != steps or ours["steps"] != steps:
        raise CheckFailed(f"N = {n_el}: LAMMPS ended at step {last[0]}, stitchsim after "
                          f"{ours['steps']} steps; {steps} asked")
    got = dict(stitchsim=dict(u=ours["history"][-1][1] / b, kinetic=ours["kinetic"] / e0,
                              bond=ours["bond"] / e0),
               lammps=dict(u=last[3] / b, kinetic=last[1] / e0, bond=last[2] / e0))
    tol = state_tolerance(n_el, dt, steps)
    worst = 0.0
    for q in ("u", "kinetic", "bond"):
        worst = max(worst, abs(got["stitchsim"][q] - exact[q]), abs(got["lammps"][q] - exact[q]),
                    abs(got["stitchsim"][q] - got["lammps"][q]))
    return dict(exact={q: exact[q] for q in ("u", "kinetic", "bond")}, got=got,
                tolerance=tol, worst=worst, pass_=worst <= tol)


# ----------------------------------------------------------------------------------------------
# Self-check of the analysis on a pure-Python chain (no code of ours, no LAMMPS)


def python_chain(n_el, dt, steps, k_factor=1.0):
    """Velocity Verlet of the lumped chain (both ends fixed): the probe's u[k] and the final
    kinetic and bond energies."""
    m, k = mass(), 2.0 * bond_k() * k_factor  # the spring E A / L0
    v_amp = velocity_amplitude(n_el, dt)
    u = [0.0] * (n_el + 1)
    v = [node_velocity(n_el, i, v_amp) if 0 < i < n_el else 0.0 for i in range(n_el + 1)]

    def accel():
        a = [0.0] * (n_el + 1)
        for i in range(1, n_el):
            a[i] = k * (u[i + 1] - 2.0 * u[i] + u[i - 1]) / m
        return a

    a = accel()
    probe = [u[PROBE]]
    for _ in range(steps):
        for i in range(n_el + 1):
            v[i] += 0.5 * dt * a[i]
            u[i] += dt * v[i]
        a = accel()
        for i in range(n_el + 1):
            v[i] += 0.5 * dt * a[i]
        probe.append(u[PROBE])
    kinetic = sum(0.5 * m * v[i] ** 2 for i in range(1, n_el))
    bond = sum(bond_k() * (u[i + 1] - u[i]) ** 2 for i in range(n_el))
    return probe, kinetic, bond


def self_check():
    n_el, dt = 2 * HALF_WAVE, nominal_dt()
    w_c, w_s, w_d = frequencies(n_el, dt)
    steps = int(math.ceil(CHECK_PERIODS * 2.0 * math.pi / (w_d * dt)))
    probe, kinetic, bond = python_chain(n_el, dt, steps)
    b = amplitude(n_el)
    f, span = measured_frequency([u / b for u in probe], dt)
    tol = frequency_bound(w_d, dt, span, 2.0 * EPS * n_el)
    lines = []
    if not abs(f / w_d - 1.0) <= tol:
        raise CheckFailed(f"self-check: frequency of the Python chain {f / w_d - 1:.2e} from "
                          f"omega_d, beyond the bound {tol:.2e}")
    if not abs(f / w_s - 1.0) > tol:
        raise CheckFailed("self-check: the frequency bound does not tell omega_d from omega_s")
    lines.append(f"frequency: measured / omega_d - 1 = {f / w_d - 1:.2e} (bound {tol:.2e}; "
                 f"omega_d / omega_s - 1 = {w_d / w_s - 1:.2e})")
    exact = exact_state(n_el, dt, steps)
    stol = state_tolerance(n_el, dt, steps)
    got = dict(u=probe[-1] / b, kinetic=kinetic / exact["e0"], bond=bond / exact["e0"])
    worst = max(abs(got[q] - exact[q]) for q in got)
    if not worst <= stol:
        raise CheckFailed(f"self-check: final state {worst:.2e} from the exact one, beyond "
                          f"{stol:.2e}")
    lines.append(f"final state: largest difference {worst:.2e} (tolerance {stol:.2e})")
    # The check must be able to fail: the spring of LAMMPS's convention misread (K = E A / L0,
    # twice the force) and the semi-discrete phase must both be caught.
    probe2, kinetic2, bond2 = python_chain(n_el, dt * 0.5, 2 * steps, k_factor=2.0)
    wrong = dict(u=probe2[-1] / b, kinetic=kinetic2 / exact["e0"], bond=bond2 / exact["e0"])
    if max(abs(wrong[q] - exact[q]) for q in wrong) <= stol:
        raise CheckFailed("self-check: a chain with twice the spring passes the state check")
    phase_s = w_s * dt * steps
    semi = math.sin(phase_s) * math.sin(mode_of(n_el) * math.pi * PROBE / n_el)
    if abs(semi - exact["u"]) <= stol:
        raise CheckFailed("self-check: the state check does not tell omega_d from omega_s")
    lines.append("a doubled spring and the semi-discrete phase are both caught")
    return lines


# ----------------------------------------------------------------------------------------------
# Dry run: both codes' inputs, written and read back


def check_inputs(n_el, dt, steps, work):
    """Writes the timed run's inputs for n_el and checks them; returns what was checked."""
    v_amp = velocity_amplitude(n_el, dt)
    duration = run_duration(dt, steps)
    scene_path = os.path.join(work, f"timed_{n_el}.toml")
    with open(scene_path, "w") as f:
        f.write(our_scene(n_el, v_amp, duration, duration))
    data = os.path.join(work, f"chain_{n_el}.data")
    write_lammps_data(data, n_el, v_amp)
    inp = os.path.join(work, f"timed_{n_el}.in")
    with open(inp, "w") as f:
        f.write(lammps_input(data, n_el, dt, steps, 0))

    def need(cond, what):
        if not cond:
            raise CheckFailed(f"dry run, N = {n_el}: {what}")

    with open(scene_path, "rb") as f:
        scene = tomllib.load(f)
    ch = scene["chain"][0]
    need(ch["elements"] == n_el and ch["end_m"][0] == L0 * n_el, "our chain's size")
    need((ch["youngs_modulus_pa"], ch["area_m2"], ch["density_kg_m3"]) == (E, AREA, RHO),
         "our chain's material")
    init = scene["initial"][0]
    need(init["mode"] == mode_of(n_el) and init["amplitude_m_s"] == v_amp, "our initial mode")
    need(scene["solver"]["dt_update_interval"] >= steps, "our increment stays fixed")
    with open(inp) as f:
        text = f.read()
    k_in = float(re.search(r"^bond_coeff 1 (\S+) (\S+)$", text, re.M).group(1))
    r0_in = float(re.search(r"^bond_coeff 1 (\S+) (\S+)$", text, re.M).group(2))
    # LAMMPS: E = K (r - r0)^2, F = 2 K (r - r0); the truss: F = E A (r - L0) / L0.
    need(abs(k_in - E * AREA / (2 * L0)) <= 4 * EPS * k_in, f"K = {k_in!r} is not E A / (2 L0)")
    need(abs(2 * k_in * (STRAIN_AMPLITUDE * L0) - E * AREA * STRAIN_AMPLITUDE)
         <= 8 * EPS * E * AREA * STRAIN_AMPLITUDE, "the bond's force is not the truss's")
    need(r0_in == L0, "r0 is not L0")
    need(float(re.search(r"^timestep (\S+)$", text, re.M).group(1)) == dt, "the timestep")
    need(int(re.search(r"^run (\d+)$", text, re.M).group(1)) == steps, "the step count")
    need(run_duration(dt, steps) == duration and run_duration(dt, steps - 1) + dt <= duration,
         "our duration does not make the same number of steps")
    with open(data) as f:
        lines = f.read().split("\n")
    sec = {name: lines.index(name) for name in ("Masses", "Atoms # bond", "Velocities", "Bonds")}
    masses = {int(t): float(m) for t, m in (lines[sec["Masses"] + 2 + j].split() for j in (0, 1))}
    need(masses[2] == RHO * AREA * L0, "the interior mass is not rho A L0")
    need(masses[1] == 0.5 * RHO * AREA * L0, "the end mass is not half of it")
    atoms = [lines[sec["Atoms # bond"] + 2 + i].split() for i in range(n_el + 1)]
    need(all(int(a[2]) == (1 if i in (0, n_el) else 2) for i, a in enumerate(atoms)),
         "the atom types")
    need(all(abs(float(a[3]) - L0 * i) <= EPS * L0 * n_el for i, a in enumerate(atoms)),
         "the atom positions")
    vel = [float(lines[sec["Velocities"] + 2 + i].split()[1]) for i in range(n_el + 1)]
    need(vel[0] == 0.0 and vel[-1] == 0.0, "the end atoms must start at rest")
    need(all(vel[i] == node_velocity(n_el, i, v_amp) for i in range(1, n_el)),
         "the atoms' velocities are not the scene's sine")
    bonds = [lines[sec["Bonds"] + 2 + i].split() for i in range(n_el)]
    need(all((int(x[2]), int(x[3])) == (i + 1, i + 2) for i, x in enumerate(bonds)), "the bonds")
    return (f"N = {n_el}: K = {k_in:.6g} J/m^2 = E A / (2 L0), r0 = L0 = {L0:g} m, masses "
            f"{masses[2]:.6g} kg (interior) and half at the ends, velocities = the scene's mode "
            f"{mode_of(n_el)}, dt = {dt!r} s, {steps} steps in both")


# ----------------------------------------------------------------------------------------------
# The report


def load():
    with open("/proc/loadavg") as f:
        return f.read().split()[:3]


def versions(exe, lmp):
    v = {}
    try:
        v["lammps"] = subprocess.run(["dpkg-query", "-W", "-f=${Version}", "lammps"],
                                     capture_output=True, text=True).stdout.strip()
        head = subprocess.run([lmp, "-h"], capture_output=True, text=True).stdout
        m = re.search(r"Large-scale Atomic/Molecular Massively Parallel Simulator - (.*)", head)
        v["lammps_release"] = m.group(1).strip() if m else "?"
        mpi = subprocess.run(["mpirun", "--version"], capture_output=True, text=True).stdout
        v["mpirun"] = mpi.splitlines()[0] if mpi else "?"
    except OSError:
        pass
    g = subprocess.run(["git", "-C", ROOT, "describe", "--always", "--dirty"],
                       capture_output=True, text=True)
    v["stitchsim"] = g.stdout.strip() or "?"
    v["stitchsim_binary"] = os.path.relpath(exe, ROOT) if exe.startswith(ROOT) else exe
    return v


def cpu_model():
    try:
        with open("/proc/cpuinfo") as f:
            return re.search(r"model name\s*:\s*(.*)", f.read()).group(1)
    except (OSError, AttributeError):
        return "?"


def write_report(out, meta, freq, rows):
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, "lammps.json"), "w") as f:
        json.dump(dict(meta=meta, frequency_check=freq, timings=rows), f, indent=1)
        f.write("\n")
    ok = freq["pass"] and all(r["state_check_pass"] for r in rows)
    v = meta["versions"]
    lines = [
        "# stitchsim beside LAMMPS: a bead-spring chain",
        "",
        f"*Written by `bench/peers/lammps.py` ({meta['date']}); rerun it rather than edit.*",
        "",
        f"- host: {meta['host']}, {meta['cpu']}, {meta['cores']} cores, {meta['platform']}",
        f"- load (/proc/loadavg, 1/5/15 min): {' '.join(meta['load_before'])} before, "
        f"{' '.join(meta['load_after'])} after: the machine was shared, so the times are noisy; "
        "the rounds alternate so that both codes see the same load, and only the ratios mean "
        "anything",
        f"- stitchsim {v.get('stitchsim')} (its CLI, `run --threads T`); LAMMPS "
        f"{v.get('lammps_release')} (Debian {v.get('lammps')}), 2 cores by `mpirun -np 2` "
        f"({v.get('mpirun')}); the Debian build has no OPENMP package",
        f"- the chain: elements of {L0 * 1e3:g} mm, E = {E / 1e9:g} GPa, rho = {RHO:g} kg/m^3, "
        f"A = {AREA * 1e6:g} mm^2, ends fixed, the standing mode n = N / {HALF_WAVE} started by "
        f"its velocity (strain amplitude {STRAIN_AMPLITUDE:g}); dt = {meta['dt_s']!r} s "
        f"(stitchsim's stable increment x {SAFETY:g}, fixed) in both; LAMMPS: harmonic bonds "
        "K = E A / (2 L0), r0 = L0, pair_style none, fix nve on the interior atoms",
        "- timed: stitchsim's step loop (summary.json wall_s: forces, node update, energy ledger "
        "and guard every step), LAMMPS's Loop time (its energies on two thermo steps only); "
        f"{meta['rounds']} rounds, each stitchsim then LAMMPS; medians",
        "",
        "| elements | steps | cores | stitchsim (ns/element-step) | LAMMPS (ns/element-step) "
        "| LAMMPS / stitchsim (median; range) | same final state (largest difference / "
        "tolerance) | load (1 min) |",
        "|---|---|---|---|---|---|---|---|",
    ]
    busiest = max(float(x) for x in meta["load_before"][:1] + meta["load_after"][:1]
                  + [l for r in rows for l in r["load_1min"]])
    if busiest > meta["cores"]:
        # Above the table: what the two-core rows can and cannot mean on such a day.
        lines.insert(len(lines) - 3, (
            f"- **the load ({busiest:g}) exceeded the {meta['cores']} cores**: a run on two "
            "cores then waits, every step, for whichever of its threads or ranks the scheduler "
            "has set aside, so the two-core rows measure the machine's load more than either "
            "code; the one-core rows, alternated, are the day's comparison, noisy as they "
            "are"))
    for r in rows:
        lines.append(
            f"| {r['elements']:,} | {r['steps']} | {r['threads']} | {r['stitchsim_ns']:.2f} | "
            f"{r['lammps_ns']:.2f} | {r['ratio']:.1f} ({min(r['ratios']):.1f} .. "
            f"{max(r['ratios']):.1f}) | {'yes' if r['state_check_pass'] else 'NO'} "
            f"({r['state_worst'] / r['state_tolerance']:.1e}) | "
            f"{min(map(float, r['load_1min'])):g} .. {max(map(float, r['load_1min'])):g} |")
    lines += [
        "",
        "Where LAMMPS's loop time goes (% of it, the last round; Pair is empty: no pair style):",
        "",
        "| elements | cores | " + " | ".join(rows[0]["lammps_breakdown_percent"].keys()) + " |",
        "|---|---|" + "---|" * len(rows[0]["lammps_breakdown_percent"]),
    ]
    for r in rows:
        lines.append(f"| {r['elements']:,} | {r['threads']} | "
                     + " | ".join(f"{x:.1f}" for x in r["lammps_breakdown_percent"].values())
                     + " |")
    fr = freq
    lines += [
        "",
        f"### Same work: the mode's frequency ({fr['elements']} elements, mode {fr['mode']}, "
        f"{fr['steps']} steps, the antinode's displacement every step)",
        "",
        "| continuum (Hz) | lumped chain, exact in time (Hz) | central differences (Hz) | "
        "stitchsim (Hz) | LAMMPS (Hz) | stitchsim / cd - 1 | LAMMPS / cd - 1 | "
        "LAMMPS / stitchsim - 1 | bound | cd / chain - 1 | histories: largest difference "
        "/ b (tolerance) |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
        f"| {fr['f_continuum_hz']:.10g} | {fr['f_chain_hz']:.10g} | "
        f"{fr['f_central_difference_hz']:.10g} | {fr['f_stitchsim_hz']:.10g} | "
        f"{fr['f_lammps_hz']:.10g} | {fr['stitchsim_rel']:.1e} | {fr['lammps_rel']:.1e} | "
        f"{fr['between_rel']:.1e} | {fr['tolerance_rel']:.1e} | {fr['dispersion_rel']:.2e} | "
        f"{fr['history_max_diff']:.1e} ({fr['history_tolerance']:.1e}) |",
        "",
        "The frequency from the zero crossings must equal central differences' (cd) within the "
        "linear interpolation's bound, in each code and between them, and the bound must be a "
        "tenth of the central-difference period error or less; the two histories must agree "
        "point by point within a hundredth of the phase that error has made by their end. The "
        "final state of every timed "
        "run (the antinode's u / b, E_kinetic and E_bond over the mode's energy) must equal the "
        "fully discrete solution and the other code's within a hundredth of the phase the "
        "central-difference dispersion has made by then.",
        "",
        f"Result: {'both checks pass' if ok else 'A CHECK FAILED'}.",
    ]
    text = "\n".join(lines) + "\n"
    with open(os.path.join(out, "lammps.md"), "w") as f:
        f.write(text)
    print(text)
    return ok


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter,
                                 epilog="\n".join(__doc__.split("\n")[1:]))
    ap.add_argument("--sizes", default="10000,100000,1000000", help="elements, comma-separated")
    ap.add_argument("--threads", default="1,2", help="cores: stitchsim threads, LAMMPS ranks")
    ap.add_argument("--rounds", type=int, default=3,
                    help="alternating rounds per size and core count (3 or more for a median)")
    ap.add_argument("--element-steps", type=float, default=ELEMENT_STEPS,
                    help="element-steps per timed run (steps = this / N, at least 100)")
    ap.add_argument("--out", default=os.path.join(ROOT, "bench", "peers", "results"),
                    help="folder of lammps.md and lammps.json")
    ap.add_argument("--work", help="folder for the inputs and outputs (default: a temporary one)")
    ap.add_argument("--stitchsim", help="the stitchsim binary (default: built by ./stitchsim)")
    ap.add_argument("--dry-run", action="store_true",
                    help="self-check the analysis and write and check the inputs; run nothing "
                         "but, with --stitchsim, the one-step run that gives the increment")
    args = ap.parse_args()
    sizes = [int(float(s)) for s in args.sizes.split(",")]
    threads = [int(t) for t in args.threads.split(",")]
    for n in sizes:
        mode_of(n)
    if args.rounds < 1:
        raise SystemExit("lammps.py: --rounds must be at least 1")
    work_tmp = None
    if args.work:
        os.makedirs(args.work, exist_ok=True)
        work = args.work
    else:
        work_tmp = tempfile.TemporaryDirectory(prefix="stitchsim-lammps-")
        work = work_tmp.name
    try:
        if args.dry_run:
            for line in self_check():
                print("lammps.py self-check:", line)
            exe = os.path.abspath(args.stitchsim) if args.stitchsim else None
            for n in sizes:
                dt = our_increment(exe, n, work) if exe else nominal_dt()
                print("lammps.py dry run:", check_inputs(n, dt, steps_for(n, args.element_steps),
                                                         work))
            print(f"lammps.py dry run: inputs in {work}; nothing timed")
            return 0
        return measure(args, sizes, threads, work)
    except CheckFailed as e:
        print(f"lammps.py: CHECK FAILED: {e}", file=sys.stderr)
        return 1
    finally:
        if work_tmp:
            work_tmp.cleanup()


def measure(args, sizes, threads, work):
    lmp = ensure_lammps()
    if any(t > 1 for t in threads) and not shutil.which("mpirun"):
        raise SystemExit("lammps.py: mpirun not found: LAMMPS's runs on more than one core need "
                         "it (Debian: openmpi-bin); or pass --threads 1")
    exe = stitchsim_binary(args.stitchsim)
    for line in self_check():
        print("lammps.py self-check:", line, flush=True)
    load_before = load()
    dts = {n: our_increment(exe, n, work) for n in sizes}
    n_check = min(sizes)
    freq = check_frequency(exe, lmp, n_check, dts[n_check], work)
    print(f"lammps.py: frequency check {'passed' if freq['pass'] else 'FAILED'}: stitchsim "
          f"{freq['stitchsim_rel']:.1e}, LAMMPS {freq['lammps_rel']:.1e} from central "
          f"differences (bound {freq['tolerance_rel']:.1e})", flush=True)
    if not freq["pass"]:
        raise CheckFailed("the two codes did not do the same work: " + "; ".join(freq["problems"]))
    rows = []
    for n in sizes:
        dt, steps = dts[n], steps_for(n, args.element_steps)
        print(f"lammps.py: {check_inputs(n, dt, steps, work)}", flush=True)
        scene = os.path.join(work, f"timed_{n}.toml")
        inp = os.path.join(work, f"timed_{n}.in")
        for t in threads:
            pairs, states, loads = [], [], []
            for k in range(args.rounds):
                ours = run_ours(exe, scene, t)
                lmps = run_lammps(lmp, inp, t)
                if ours["threads"] != t or lmps["procs"] != t:
                    raise CheckFailed(f"asked for {t} cores: stitchsim ran on {ours['threads']} "
                                      f"threads, LAMMPS on {lmps['procs']} ranks")
                if ours["dt"] != dt:
                    raise CheckFailed(f"stitchsim's increment {ours['dt']!r} is not {dt!r}")
                ns_l = 1e9 * lmps["loop_s"] / (n * lmps["steps"])
                pairs.append((ours["ns"], ns_l))
                states.append(compare_state(n, dt, steps, ours, lmps))
                loads.append(load()[0])
                print(f"lammps.py: N = {n}, {t} core(s), round {k + 1}: stitchsim "
                      f"{ours['ns']:.2f}, LAMMPS {ns_l:.2f} ns/element-step (load {loads[-1]})",
                      flush=True)
            ratios = [b / a for a, b in pairs]
            worst = max(states, key=lambda s: s["worst"] / s["tolerance"])
            rows.append(dict(
                elements=n, steps=steps, threads=t,
                stitchsim_ns=statistics.median(p[0] for p in pairs),
                lammps_ns=statistics.median(p[1] for p in pairs),
                ratio=statistics.median(ratios), ratios=ratios, rounds=pairs, load_1min=loads,
                state_check_pass=all(s["pass_"] for s in states),
                state_worst=worst["worst"], state_tolerance=worst["tolerance"],
                state_detail=worst, lammps_breakdown_percent=lmps["breakdown_percent"]))
    meta = dict(date=time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()), host=platform.node(),
                cpu=cpu_model(), cores=os.cpu_count(), platform=platform.platform(),
                load_before=load_before, load_after=load(), rounds=args.rounds,
                dt_s=dts[n_check], dt_s_by_size={str(n): dts[n] for n in sizes},
                versions=versions(exe, lmp), sizes=sizes, threads=threads)
    ok = write_report(args.out, meta, freq, rows)
    if not ok:
        failed = [f"N = {r['elements']}, {r['threads']} core(s): {r['state_worst']:.2e} beyond "
                  f"{r['state_tolerance']:.2e}" for r in rows if not r["state_check_pass"]]
        raise CheckFailed("the two codes did not do the same work: "
                          + "; ".join(freq["problems"] + failed))
    return 0


if __name__ == "__main__":
    sys.exit(main())

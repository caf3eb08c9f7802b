#!/usr/bin/python3
"""Opens every kind of VTK file `stitchsim run` writes with VTK's own readers.

ParaView reads our hand-written XML through vtkXMLPolyDataReader (.vtp) and
vtkXMLUnstructuredGridReader (.vtu); this runs a chain scene, an axisymmetric solid scene and
a block of hexahedra and checks
that those readers (Debian's python3-vtk9) accept every frame without an error or warning,
and that what they read is what the scene implies (io/run_output.cc is the writer):
  - chain.pvd / solid.pvd / hex.pvd (XML; VTK has no .pvd reader outside ParaView): vtk_frames + 1
    DataSets, one at t = 0 and one per vtk interval duration / vtk_frames, each at the first
    history.csv row at or after k * interval, the last at t = duration; times increasing;
    every file there, and no other frame files in vtk/;
  - points and cells: a chain of N elements has N + 1 points and N lines; an
    elements_r x elements_z disc (no damage, so no deleted elements) has
    (elements_r + 1)(elements_z + 1) points and elements_r * elements_z quads; a block of
    nx x ny x nz hexahedra (hex.pvd) has (nx + 1)(ny + 1)(nz + 1) points and nx ny nz
    VTK_HEXAHEDRON cells;
  - every point and cell array the writer writes, with its component count, one tuple per
    point or cell, all finite;
  - the last frame (t = duration, the last history.csv row) against history.csv: the chain's
    probe displacements, the disc's top nodes' displacements, and the block's top nodes'
    prescribed displacement.
Usage: vtk_read_test.py STITCHSIM SCRATCH_DIR SOURCE_DIR; exit 0 when all holds, else 1.
"""
import csv
import json
import math
import os
import subprocess
import sys
import tomllib
import xml.etree.ElementTree as ET

try:
    from vtkmodules.vtkCommonCore import vtkLogger, vtkOutputWindow
    from vtkmodules.vtkCommonCore import vtkStringOutputWindow
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLUnstructuredGridReader
except ImportError:
    # python3-vtk9 installs into Debian's interpreter; a python3 earlier on PATH (pyenv, a
    # venv) cannot import it, so run under /usr/bin/python3 instead.
    if os.path.exists("/usr/bin/python3") and os.path.realpath(sys.executable) != \
            os.path.realpath("/usr/bin/python3"):
        os.execv("/usr/bin/python3", ["/usr/bin/python3"] + sys.argv)
    sys.exit("vtk_read_test: cannot import vtk: install python3-vtk9 (deps/debian-packages.txt)")

CHAIN_POINT = {"displacement_m": 3, "velocity_m_s": 3}
CHAIN_CELL = {"axial_force_N": 1, "axial_stress_Pa": 1}
SOLID_POINT = CHAIN_POINT
SOLID_CELL = {n: 1 for n in ("pressure_Pa", "mises_Pa", "stress_rr_Pa", "stress_zz_Pa",
                             "stress_tt_Pa", "stress_rz_Pa")}
HEX_CELL = {n: 1 for n in ("pressure_Pa", "mises_Pa", "stress_xx_Pa", "stress_yy_Pa",
                           "stress_zz_Pa", "stress_xy_Pa", "stress_yz_Pa", "stress_zx_Pa",
                           "deleted")}
FOAM_STATE = ["eps_vol_pl", "PEEQ", "pc_Pa", "table_segment"]  # CrushableFoam::StateNames
FOAM_DAMAGE_STATE = ["damage_D", "damage_initiation", "u_pl_m", "sigma_y0_Pa"]


class Failure(Exception):
    pass


def check(ok, where, what):
    if not ok:
        raise Failure(f"{where}: {what}")


def close(a, b, tol=1e-9):
    return abs(a - b) <= tol * max(abs(a), abs(b), 1e-300)


def run(stitchsim, scene_path, out):
    p = subprocess.run([stitchsim, "run", scene_path, "--out", out, "--quiet"],
                       capture_output=True, text=True)
    check(p.returncode == 0, scene_path, f"run exited {p.returncode}: {p.stderr.strip()}")
    with open(os.path.join(out, "summary.json")) as f:
        status = json.load(f)["status"]
    check(status == "completed", scene_path, f"run status '{status}', not 'completed'")
    with open(os.path.join(out, "history.csv"), newline="") as f:
        return list(csv.DictReader(f))


def check_collection(out, stem, ext, scene, history):
    """The .pvd's frames (see the module comment); returns their file paths."""
    pvd = os.path.join(out, stem + ".pvd")
    frames = ET.parse(pvd).getroot().findall("./Collection/DataSet")
    n, duration = scene["output"]["vtk_frames"], scene["solver"]["duration_s"]
    check(len(frames) == n + 1, pvd, f"{len(frames)} DataSets, vtk_frames = {n} asks for {n + 1}")
    times = [float(d.get("timestep")) for d in frames]
    rows = [float(r["time_s"]) for r in history]
    check(times[0] == 0.0, pvd, f"first frame at t = {times[0]}, not 0")
    check(close(times[-1], duration), pvd, f"last frame at t = {times[-1]}, not {duration}")
    for k, t in enumerate(times):
        check(k == 0 or t > times[k - 1], pvd, f"frame {k} at t = {t} is not after frame {k - 1}")
        due = k * duration / n * (1.0 - 1e-12)
        first_row = next((r for r in rows if r >= due), math.nan)
        check(close(t, first_row), pvd, f"frame {k} at t = {t}, but the first history row "
              f"at or after {k} * {duration / n} s is at t = {first_row}")
    files = [d.get("file") for d in frames]
    for k, name in enumerate(files):
        check(name == f"vtk/{stem}_{k:06d}.{ext}", pvd, f"frame {k} is '{name}'")
        check(os.path.isfile(os.path.join(out, name)), pvd, f"'{name}' does not exist")
    extra = sorted(set(f for f in os.listdir(os.path.join(out, "vtk")) if f.startswith(stem + "_"))
                   - set(os.path.basename(f) for f in files))
    check(not extra, pvd, f"vtk/ holds frame files it does not list: {extra}")
    return [os.path.join(out, f) for f in files]


def read(reader_class, path):
    """Reads path with VTK's reader; any error or warning VTK reports is a failure."""
    # No ErrorEvent observer: VTK would hand it the message instead of the output window.
    window = vtkStringOutputWindow()
    vtkOutputWindow.SetInstance(window)
    reader = reader_class()
    reader.SetFileName(path)
    reader.Update()
    text = window.GetOutput().strip()
    check(not text and reader.GetErrorCode() == 0, path,
          f"{reader.GetClassName()} reported: {text}")
    data = reader.GetOutput()
    check(data.GetNumberOfPoints() > 0, path, "no points read")
    return data


def check_arrays(path, attributes, expected, tuples, kind):
    names = [attributes.GetArrayName(i) for i in range(attributes.GetNumberOfArrays())]
    check(sorted(names) == sorted(expected), path, f"{kind} arrays {names}, expected "
          f"{sorted(expected)}")
    for name, components in expected.items():
        a = attributes.GetArray(name)
        check(a.GetNumberOfComponents() == components, path,
              f"{kind} array {name} has {a.GetNumberOfComponents()} components, not {components}")
        check(a.GetNumberOfTuples() == tuples, path,
              f"{kind} array {name} has {a.GetNumberOfTuples()} tuples, not {tuples}")
        bad = next((i for i in range(tuples) if not all(map(math.isfinite, a.GetTuple(i)))), None)
        check(bad is None, path, f"{kind} array {name}: tuple {bad} is not finite")


def check_frames(paths, reader_class, points, cells, point_arrays, cell_arrays):
    for path in paths:
        data = read(reader_class, path)
        check(data.GetNumberOfPoints() == points, path,
              f"{data.GetNumberOfPoints()} points, expected {points}")
        check(data.GetNumberOfCells() == cells, path,
              f"{data.GetNumberOfCells()} cells, expected {cells}")
        check_arrays(path, data.GetPointData(), point_arrays, points, "point")
        check_arrays(path, data.GetCellData(), cell_arrays, cells, "cell")
    return read(reader_class, paths[0]), read(reader_class, paths[-1])


def probe_displacements(row):
    """{node: (ux, uy, uz)} of the probes in a history.csv row (columns set[node]_ux_m, ...)."""
    return {int(k[k.index("[") + 1:k.index("]")]):
            tuple(float(row[k[:-5] + f"_u{d}_m"]) for d in "xyz")
            for k in row if k.endswith("]_ux_m")}


def check_displacement(path, u_vtk, u_history, what):
    check(all(close(a, b, 1e-8) or abs(a - b) < 1e-15 for a, b in zip(u_vtk, u_history)),
          path, f"displacement of {what} {u_vtk}, history.csv's last row {u_history}")


def main(stitchsim, scratch, source):
    scenes = os.path.join(source, "data", "scenes")

    # A free chain: one [[chain]], so point j is node j, the index history.csv names.
    path = os.path.join(scenes, "free_chain_pulse.toml")
    with open(path, "rb") as f:
        scene = tomllib.load(f)
    out = os.path.join(scratch, "chain")
    history = run(stitchsim, path, out)
    frames = check_collection(out, "chain", "vtp", scene, history)
    elements = sum(c["elements"] for c in scene["chain"])
    _, last = check_frames(frames, vtkXMLPolyDataReader, elements + 1, elements,
                           CHAIN_POINT, CHAIN_CELL)
    check(last.GetNumberOfLines() == elements, frames[-1], "cells are not all lines")
    u = last.GetPointData().GetArray("displacement_m")
    for node, u_node in probe_displacements(history[-1]).items():
        check_displacement(frames[-1], u.GetTuple(node), u_node, f"point {node}")

    # An axisymmetric disc of crushable foam. Its points are numbered as the elements first
    # meet them, not as the nodes are, so its top nodes are found by position (frame 0: y = z
    # = height) and compared with history.csv's probes of disc.top as a set.
    path = os.path.join(scenes, "disc_compression_51wf.toml")
    with open(path, "rb") as f:
        scene = tomllib.load(f)
    (solid,) = scene["axisym_solid"]
    with open(os.path.join(scenes, solid["material_file"]), "rb") as f:
        damage = "damage" in tomllib.load(f)
    state = FOAM_STATE + (FOAM_DAMAGE_STATE if damage else [])
    out = os.path.join(scratch, "solid")
    history = run(stitchsim, path, out)
    frames = check_collection(out, "solid", "vtu", scene, history)
    nr, nz = solid["elements_r"], solid["elements_z"]
    first, last = check_frames(frames, vtkXMLUnstructuredGridReader, (nr + 1) * (nz + 1),
                               nr * nz, SOLID_POINT, {**SOLID_CELL, **{n: 1 for n in state}})
    check(all(last.GetCellType(c) == 9 for c in range(nr * nz)), frames[-1], "not all VTK_QUAD")
    height = solid["height_mm"] * 1e-3
    top = [i for i in range(first.GetNumberOfPoints()) if close(first.GetPoint(i)[1], height)]
    probes = probe_displacements(history[-1])
    check(len(top) == len(probes) == nr + 1, frames[0],
          f"{len(top)} points at y = {height} m, history.csv has {len(probes)} top probes")
    u = last.GetPointData().GetArray("displacement_m")
    for vtk_u, csv_u in zip(sorted(u.GetTuple(i) for i in top), sorted(probes.values())):
        check_displacement(frames[-1], vtk_u, csv_u, "a top node")

    # A block of 3D hexahedra (elastic, its bottom held, its top pushed down 1 um): hex.pvd.
    nx, ny, nz, drop = 3, 2, 2, 1e-6
    text = f"""[scene]
name = "hex_block"

[[solid]]
name = "block"
shape = "block"
origin_mm = [0.0, 0.0, 0.0]
size_mm = [3.0, 2.0, 2.0]
elements_x = {nx}
elements_y = {ny}
elements_z = {nz}
youngs_modulus_mpa = 100.0
poisson_ratio = 0.3
density_kg_m3 = 100.0

[[boundary]]
node_set = "block.zmin"
fix = ["x", "y", "z"]

[[prescribed]]
node_set = "block.zmax"
dof = "z"
displacement_m = {-drop}
amplitude = "smooth_step"
start_s = 0.0
end_s = 2.0e-5

[solver]
duration_s = 2.0e-5

[output]
vtk_frames = 4
"""
    path = os.path.join(scratch, "hex_block.toml")
    os.makedirs(scratch, exist_ok=True)
    with open(path, "w") as f:
        f.write(text)
    scene = tomllib.loads(text)
    out = os.path.join(scratch, "hex")
    history = run(stitchsim, path, out)
    frames = check_collection(out, "hex", "vtu", scene, history)
    cells = nx * ny * nz
    _, last = check_frames(frames, vtkXMLUnstructuredGridReader, (nx + 1) * (ny + 1) * (nz + 1),
                           cells, SOLID_POINT, HEX_CELL)
    check(all(last.GetCellType(c) == 12 for c in range(cells)), frames[-1],
          "not all VTK_HEXAHEDRON")
    u = last.GetPointData().GetArray("displacement_m")
    top = [i for i in range(last.GetNumberOfPoints())
           if close(last.GetPoint(i)[2] - u.GetTuple(i)[2], 2e-3)]
    check(len(top) == (nx + 1) * (ny + 1), frames[-1], f"{len(top)} points on the top")
    for i in top:
        check(close(u.GetTuple(i)[2], -drop, 1e-9), frames[-1],
              f"top point {i} moved {u.GetTuple(i)[2]} m in z, not {-drop}")


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit("usage: vtk_read_test.py STITCHSIM SCRATCH_DIR SOURCE_DIR")
    vtkLogger.SetStderrVerbosity(vtkLogger.VERBOSITY_OFF)  # its messages go into ours
    try:
        main(*sys.argv[1:])
    except Failure as e:
        print(f"vtk_read_test: FAIL: {e}", file=sys.stderr)
        sys.exit(1)
    print("vtk_read_test: all VTK files read and checked")

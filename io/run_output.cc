#include "io/run_output.h"

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "core/base/error.h"
#include "core/solver/operator.h"
#include "core/solver/quasi_static.h"
#include "io/json.h"

namespace stitchsim {

namespace fs = std::filesystem;

RunOutput::RunOutput(const std::string& dir, const Model& model, const SceneSpec& scene)
    : dir_(dir), model_(model), scene_(scene) {
  std::error_code ec;
  fs::create_directories(fs::path(dir) / "vtk", ec);
  if (ec) throw Error("cannot create output folder '" + dir + "': " + ec.message());
  RemoveEarlierRun();
  for (const std::string& set : scene.output.probes) {
    std::vector<int> nodes;
    try {
      nodes = model.NodeSet(set);
    } catch (const Error& e) {
      throw Error((scene.source.empty() ? std::string("scene") : scene.source) +
                  ": [output] probes: " + e.what());
    }
    for (int node : nodes) {
      probe_nodes_.push_back(node);
      probe_names_.push_back(set + "[" + std::to_string(node) + "]");
    }
  }
  const std::string path = (fs::path(dir) / "history.csv").string();
  history_ = std::fopen(path.c_str(), "w");
  if (!history_) throw Error("cannot write '" + path + "'");
  std::fprintf(history_,
               "time_s,step,dt_s,E_internal_J,E_kinetic_J,E_viscous_J,E_frictional_J,"
               "E_contact_J,E_artificial_J,E_eroded_J,E_external_work_J,E_total_J,"
               "balance_error_J,balance_error_rel");
  for (const std::string& label : model.constraint_labels)
    std::fprintf(history_, ",R_%s_N", label.c_str());
  for (const std::string& p : probe_names_)
    std::fprintf(history_, ",%s_ux_m,%s_uy_m,%s_uz_m,%s_vx_m_s,%s_vy_m_s,%s_vz_m_s", p.c_str(),
                 p.c_str(), p.c_str(), p.c_str(), p.c_str(), p.c_str());
  for (const auto& c : model.contributors)
    for (const std::string& name : c->HistoryNames()) std::fprintf(history_, ",%s", name.c_str());
  // Moving rigid surfaces: their displacement; with exactly one, the forces from the energy
  // balance along its path (thesis Eq. 6.7, F = dE_W/dy, and its parts dE_FD/dy, dE_I/dy).
  for (const auto& r : model.rigids) {
    const RigidSurface::Vec u = r->Offset(scene.solver.duration);
    if (u[0] == 0.0 && u[1] == 0.0 && u[2] == 0.0) continue;
    moving_.push_back(r.get());
    const char* n = r->name().c_str();
    std::fprintf(history_, ",%s_ux_m,%s_uy_m,%s_uz_m", n, n, n);
  }
  if (moving_.size() == 1)
    std::fprintf(history_, ",%s_travel_m,F_work_N,F_frictional_N,F_internal_N",
                 moving_[0]->name().c_str());
  if (!model.axisym.empty() || !model.hex.empty()) std::fprintf(history_, ",deleted_elements");
  std::fprintf(history_, "\n");
  CommitHistory(-1, 0.0);
  if (scene.output.vtk_frames > 0) vtk_interval_ = scene.solver.duration / scene.output.vtk_frames;
}

void RunOutput::RemoveEarlierRun() const {
  // What a run writes, and nothing else: history.csv, summary.json, the .pvd collections and
  // their frames (and a temporary an interrupted atomic write may have left).
  auto owned = [](const std::string& name, bool in_vtk) {
    auto ends = [&](const char* suffix) {
      const std::string s = suffix;
      return name.size() >= s.size() && name.compare(name.size() - s.size(), s.size(), s) == 0;
    };
    auto starts = [&](const char* prefix) { return name.rfind(prefix, 0) == 0; };
    if (in_vtk)
      return (starts("chain_") && (ends(".vtp") || ends(".vtp.tmp"))) ||
             (starts("solid_") && (ends(".vtu") || ends(".vtu.tmp"))) ||
             (starts("hex_") && (ends(".vtu") || ends(".vtu.tmp")));
    for (const char* f : {"history.csv", "summary.json", "chain.pvd", "solid.pvd", "hex.pvd"})
      if (name == f || name == std::string(f) + ".tmp") return true;
    return false;
  };
  for (const bool in_vtk : {false, true}) {
    std::error_code ec;
    const fs::path folder = in_vtk ? fs::path(dir_) / "vtk" : fs::path(dir_);
    std::vector<fs::path> doomed;
    for (const fs::directory_entry& e : fs::directory_iterator(folder, ec))
      if (e.is_regular_file() && owned(e.path().filename().string(), in_vtk))
        doomed.push_back(e.path());
    for (const fs::path& f : doomed) {
      fs::remove(f, ec);
      if (ec) throw Error("cannot remove the earlier run's '" + f.string() + "': " + ec.message());
    }
  }
}

void RunOutput::CommitHistory(long step, double t) {
  errno = 0;
  if (std::fflush(history_) == 0 && !std::ferror(history_)) {
    history_bytes_ = std::ftell(history_);
    return;
  }
  const int err = errno ? errno : EIO;
  // Close it (what is still buffered may or may not get out) and cut the line that did not get
  // through, so that the file holds complete lines only.
  std::fclose(history_);
  history_ = nullptr;
  const std::string path = (fs::path(dir_) / "history.csv").string();
  if (truncate(path.c_str(), history_bytes_) != 0) {
    // Nothing more can be done for the file; the error below says what happened.
  }
  char where[96];
  if (step < 0)
    std::snprintf(where, sizeof where, "its header");
  else
    std::snprintf(where, sizeof where, "step %ld, t = %.6e s", step, t);
  throw Error("writing '" + path + "' failed at " + where + ": " + std::strerror(err) +
              "; the run stops there (the file keeps the " + std::to_string(history_lines_) +
              " complete lines written before)");
}

RunOutput::~RunOutput() {
  if (history_) std::fclose(history_);
}

void RunOutput::Observe(const StepInfo& s) {
  const EnergyLedger& L = *s.ledger;
  std::fprintf(
      history_, "%.10e,%ld,%.6e,%.10e,%.10e,%.10e,%.10e,%.10e,%.10e,%.10e,%.10e,%.10e,%.6e,%.6e",
      s.time, s.step, s.dt, L.internal, L.kinetic, L.viscous, L.frictional, L.contact, L.artificial,
      L.eroded, L.external_work, L.total, L.balance_error, L.relative_error());
  std::vector<double> sums(model_.constraint_labels.size(), 0.0);
  for (std::size_t k = 0; k < model_.constraints.size() && k < s.reactions->size(); ++k)
    if (model_.constraints[k].label >= 0) sums[model_.constraints[k].label] += (*s.reactions)[k];
  for (double r : sums) std::fprintf(history_, ",%.10e", r);
  const Nodes& n = model_.nodes;
  for (int node : probe_nodes_)
    std::fprintf(history_, ",%.12e,%.12e,%.12e,%.10e,%.10e,%.10e", n.u[0][node], n.u[1][node],
                 n.u[2][node], (*s.velocity)[0][node], (*s.velocity)[1][node],
                 (*s.velocity)[2][node]);
  for (const auto& c : model_.contributors)
    for (double v : c->HistoryValues()) std::fprintf(history_, ",%.10e", v);
  for (const RigidSurface* r : moving_) {
    const RigidSurface::Vec u = r->Offset(s.time);
    std::fprintf(history_, ",%.12e,%.12e,%.12e", u[0], u[1], u[2]);
  }
  if (moving_.size() == 1) {
    // Difference quotients over the last output interval, against the distance travelled.
    const RigidSurface::Vec u = moving_[0]->Offset(s.time);
    const double travel = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    const double dy = travel - last_travel_;
    double fw = 0.0, ff = 0.0, fi = 0.0;
    if (history_lines_ > 0 && dy > 0.0) {
      fw = (L.external_work - last_work_) / dy;
      ff = (L.frictional - last_frictional_) / dy;
      fi = (L.internal - last_internal_) / dy;
    }
    std::fprintf(history_, ",%.12e,%.10e,%.10e,%.10e", travel, fw, ff, fi);
    last_travel_ = travel;
    last_work_ = L.external_work;
    last_frictional_ = L.frictional;
    last_internal_ = L.internal;
  }
  if (!model_.axisym.empty() || !model_.hex.empty()) {
    long deleted = 0;
    for (const AxisymQuadGroup& g : model_.axisym) deleted += g.num_deleted();
    for (const HexGroup& g : model_.hex) deleted += g.num_deleted();
    std::fprintf(history_, ",%ld", deleted);
  }
  std::fprintf(history_, "\n");
  CommitHistory(s.step, s.time);
  ++history_lines_;
  if (vtk_interval_ > 0.0 && (s.time >= next_vtk_ * (1.0 - 1e-12) || s.final)) {
    try {
      WriteVtkFrame(s);
    } catch (const Error& e) {
      char where[96];
      std::snprintf(where, sizeof where, " (step %ld, t = %.6e s)", s.step, s.time);
      throw Error(e.what() + std::string(where) + "; the run stops there");
    }
    next_vtk_ += vtk_interval_;
    if (next_vtk_ <= s.time) next_vtk_ = s.time + vtk_interval_;
  }
}

void RunOutput::WriteVtkFrame(const StepInfo& s) {
  const int frame = static_cast<int>(frame_times_.size());
  frame_times_.push_back(s.time);
  if (!model_.trusses.empty()) WriteChainFrame(s, frame);
  if (!model_.axisym.empty()) WriteSolidFrame(s, frame);
  if (!model_.hex.empty()) WriteHexFrame(s, frame);
}

void RunOutput::WriteCollection(const char* stem, const char* extension) const {
  char name[64];
  std::ostringstream p;
  p.precision(12);
  p << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
  for (std::size_t k = 0; k < frame_times_.size(); ++k) {
    std::snprintf(name, sizeof name, "vtk/%s_%06d.%s", stem, static_cast<int>(k), extension);
    p << "<DataSet timestep=\"" << frame_times_[k] << "\" file=\"" << name << "\"/>\n";
  }
  p << "</Collection>\n</VTKFile>\n";
  WriteFileAtomic((fs::path(dir_) / (std::string(stem) + ".pvd")).string(), p.str());
}

void RunOutput::WriteChainFrame(const StepInfo& s, int frame) {
  const Nodes& n = model_.nodes;
  std::ostringstream o;
  o.precision(12);
  int num_points = 0, num_lines = 0;
  for (const TrussGroup& g : model_.trusses) {
    for (const TrussGroup::Chain& c : g.chains()) {
      num_points += c.num_elements + 1;
      num_lines += c.num_elements;
    }
  }
  o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" "
       "byte_order=\"LittleEndian\">\n<PolyData>\n<Piece NumberOfPoints=\""
    << num_points << "\" NumberOfLines=\"" << num_lines << "\">\n";
  std::vector<int> nodes;
  std::vector<int> conn;
  std::vector<double> force, stress;
  for (const TrussGroup& g : model_.trusses) {
    const std::vector<double> N = g.AxialForces(n);
    for (const TrussGroup::Chain& c : g.chains()) {
      const int base = static_cast<int>(nodes.size());
      for (int j = 0; j <= c.num_elements; ++j) nodes.push_back(c.first_node + j);
      for (int j = 0; j < c.num_elements; ++j) {
        conn.push_back(base + j);
        conn.push_back(base + j + 1);
        force.push_back(N[c.first_element + j]);
        stress.push_back(N[c.first_element + j] / g.material().area);
      }
    }
  }
  auto vec_array = [&](const char* name, auto get) {
    o << "<DataArray type=\"Float64\" Name=\"" << name
      << "\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (int i : nodes) o << get(0, i) << ' ' << get(1, i) << ' ' << get(2, i) << '\n';
    o << "</DataArray>\n";
  };
  o << "<PointData Vectors=\"displacement_m\">\n";
  vec_array("displacement_m", [&](int d, int i) { return n.u[d][i]; });
  vec_array("velocity_m_s", [&](int d, int i) { return (*s.velocity)[d][i]; });
  o << "</PointData>\n<CellData Scalars=\"axial_force_N\">\n";
  auto cell_array = [&](const char* name, const std::vector<double>& v) {
    o << "<DataArray type=\"Float64\" Name=\"" << name << "\" format=\"ascii\">\n";
    for (double x : v) o << x << '\n';
    o << "</DataArray>\n";
  };
  cell_array("axial_force_N", force);
  cell_array("axial_stress_Pa", stress);
  o << "</CellData>\n<Points>\n";
  vec_array("position_m", [&](int d, int i) { return n.X[d][i] + n.u[d][i]; });
  o << "</Points>\n<Lines>\n<DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">\n";
  for (std::size_t k = 0; k < conn.size(); ++k) o << conn[k] << (k % 2 ? '\n' : ' ');
  o << "</DataArray>\n<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">\n";
  for (int k = 1; k <= num_lines; ++k) o << 2 * k << '\n';
  o << "</DataArray>\n</Lines>\n</Piece>\n</PolyData>\n</VTKFile>\n";

  char name[64];
  std::snprintf(name, sizeof name, "chain_%06d.vtp", frame);
  WriteFileAtomic((fs::path(dir_) / "vtk" / name).string(), o.str());
  WriteCollection("chain", "vtp");
}

namespace {

// The frame of one kind of solid group (axisymmetric quads or hexahedra) as a VTK XML
// unstructured grid: the cells of every group of that kind (deleted ones left out, or kept with
// a `deleted` flag), their nodes as points in the order the cells first meet them, the
// displacement and velocity per point (dims components, the rest written 0), and per cell the
// pressure, the Mises stress, the stress components, the flag, and the material's named state
// where every group's material names it the same.
template <class Group, std::size_t N>
std::string SolidGrid(const Nodes& n, const std::vector<Group>& groups, const StepInfo& s, int dims,
                      bool keep_deleted, const std::vector<const char*>& stress_names,
                      int vtk_type) {
  std::vector<int> point_of(n.size(), -1), points;
  std::vector<std::array<int, N>> cells;
  std::vector<const Group*> cell_group;
  std::vector<int> cell_element;
  for (const Group& g : groups)
    for (int e = 0; e < g.num_elements(); ++e) {
      if (!keep_deleted && g.deleted(e)) continue;
      std::array<int, N> c = g.element_nodes(e);
      for (int& node : c) {
        if (point_of[node] < 0) {
          point_of[node] = static_cast<int>(points.size());
          points.push_back(node);
        }
        node = point_of[node];
      }
      cells.push_back(c);
      cell_group.push_back(&g);
      cell_element.push_back(e);
    }
  std::ostringstream o;
  o.precision(12);
  o << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" "
       "byte_order=\"LittleEndian\">\n<UnstructuredGrid>\n<Piece NumberOfPoints=\""
    << points.size() << "\" NumberOfCells=\"" << cells.size() << "\">\n";
  auto vec_array = [&](const char* name, auto get) {
    o << "<DataArray type=\"Float64\" Name=\"" << name
      << "\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (int i : points) {
      o << get(0, i) << ' ' << get(1, i) << ' ';
      if (dims == 3)
        o << get(2, i);
      else
        o << '0';
      o << '\n';
    }
    o << "</DataArray>\n";
  };
  o << "<PointData Vectors=\"displacement_m\">\n";
  vec_array("displacement_m", [&](int d, int i) { return n.u[d][i]; });
  vec_array("velocity_m_s", [&](int d, int i) { return (*s.velocity)[d][i]; });
  o << "</PointData>\n<CellData Scalars=\"pressure_Pa\">\n";
  auto cell_array = [&](const std::string& name, auto get) {
    o << "<DataArray type=\"Float64\" Name=\"" << name << "\" format=\"ascii\">\n";
    for (std::size_t k = 0; k < cells.size(); ++k)
      o << get(*cell_group[k], cell_element[k]) << '\n';
    o << "</DataArray>\n";
  };
  cell_array("pressure_Pa", [](const Group& g, int e) { return g.pressure(e); });
  cell_array("mises_Pa", [](const Group& g, int e) { return g.mises(e); });
  for (std::size_t c = 0; c < stress_names.size(); ++c)
    cell_array(stress_names[c], [c](const Group& g, int e) { return g.stress(e)[c]; });
  if (keep_deleted)
    cell_array("deleted", [](const Group& g, int e) { return g.deleted(e) ? 1 : 0; });
  const std::vector<std::string> names = groups.front().material().StateNames();
  bool same = true;
  for (const Group& g : groups) same = same && g.material().StateNames() == names;
  if (same)
    for (std::size_t k = 0; k < names.size(); ++k)
      cell_array(names[k], [k](const Group& g, int e) { return g.state(e)[k]; });
  o << "</CellData>\n<Points>\n";
  vec_array("position_m", [&](int d, int i) { return n.X[d][i] + n.u[d][i]; });
  o << "</Points>\n<Cells>\n<DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">\n";
  for (const auto& c : cells)
    for (std::size_t a = 0; a < N; ++a) o << c[a] << (a + 1 == N ? '\n' : ' ');
  o << "</DataArray>\n<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t k = 1; k <= cells.size(); ++k) o << N * k << '\n';
  o << "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (std::size_t k = 0; k < cells.size(); ++k) o << vtk_type << '\n';
  o << "</DataArray>\n</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
  return o.str();
}

}  // namespace

void RunOutput::WriteSolidFrame(const StepInfo& s, int frame) {
  // The r-z meshes as one unstructured grid of quads (VTK_QUAD = 9) in the x-y plane (x = r,
  // y = z; ParaView's "Rotational Extrusion" about y revolves it); deleted elements are left
  // out, as ABAQUS leaves out eroded elements.
  const std::string grid = SolidGrid<AxisymQuadGroup, 4>(
      model_.nodes, model_.axisym, s, 2, false,
      {"stress_rr_Pa", "stress_zz_Pa", "stress_tt_Pa", "stress_rz_Pa"}, 9);
  char name[64];
  std::snprintf(name, sizeof name, "solid_%06d.vtu", frame);
  WriteFileAtomic((fs::path(dir_) / "vtk" / name).string(), grid);
  WriteCollection("solid", "vtu");
}

void RunOutput::WriteHexFrame(const StepInfo& s, int frame) {
  // The hexahedra of every hex group as one unstructured grid of VTK_HEXAHEDRON (12) cells (the
  // node order of ABAQUS C3D8 is VTK's), every element written with a `deleted` flag (0 / 1;
  // ParaView's Threshold on it hides the eroded ones).
  const std::string grid = SolidGrid<HexGroup, 8>(model_.nodes, model_.hex, s, 3, true,
                                                  {"stress_xx_Pa", "stress_yy_Pa", "stress_zz_Pa",
                                                   "stress_xy_Pa", "stress_yz_Pa", "stress_zx_Pa"},
                                                  12);
  char name[64];
  std::snprintf(name, sizeof name, "hex_%06d.vtu", frame);
  WriteFileAtomic((fs::path(dir_) / "vtk" / name).string(), grid);
  WriteCollection("hex", "vtu");
}

void RunOutput::Finish(const RunResult& r, const MassScalingReport& mass) {
  if (history_) {
    std::fclose(history_);
    history_ = nullptr;
  }
  long element_count = 0;
  for (const TrussGroup& g : model_.trusses) element_count += g.num_elements();
  long solid_elements = 0, deleted = 0;
  for (const AxisymQuadGroup& g : model_.axisym) {
    solid_elements += g.num_elements();
    deleted += g.num_deleted();
  }
  for (const HexGroup& g : model_.hex) {
    solid_elements += g.num_elements();
    deleted += g.num_deleted();
  }
  element_count += solid_elements;
  const EnergyLedger& L = r.ledger;
  Json j;
  j["scene"] = scene_.name;
  j["source"] = scene_.source;
  j["status"] = ToString(r.status);
  j["message"] = r.message;
  j["warnings"] = r.warnings;
  j["units"] = "SI: m, kg, s, N, Pa, J";
  j["steps"] = r.steps;
  j["end_time_s"] = r.end_time;
  j["duration_s"] = scene_.solver.duration;
  j["safety_factor"] = scene_.solver.safety_factor;
  j["dt_initial_s"] = r.dt_initial;
  j["dt_min_s"] = r.dt_min;
  j["dt_max_s"] = r.dt_max;
  j["critical_element"] = r.critical_element;
  j["critical_element_dt_s"] = r.critical_dt;
  j["nodes"] = static_cast<long>(model_.nodes.size());
  j["elements"] = element_count;
  j["solid_elements"] = solid_elements;
  j["deleted_elements"] = deleted;
  j["mass"] = {{"before_scaling_kg", mass.mass_before},
               {"total_kg", mass.mass_after},
               {"added_kg", mass.added_mass},
               {"added_fraction", mass.added_fraction},
               {"elements_scaled", mass.elements_scaled}};
  j["energy_J"] = {{"internal", L.internal}, {"kinetic", L.kinetic},
                   {"viscous", L.viscous},   {"frictional", L.frictional},
                   {"contact", L.contact},   {"artificial", L.artificial},
                   {"eroded", L.eroded},     {"external_work", L.external_work},
                   {"total", L.total},       {"balance_error", L.balance_error},
                   {"largest", L.largest}};
  j["balance_error_rel_final"] = L.relative_error();
  j["balance_error_rel_max"] = r.max_relative_error;
  // (dt^2 / 8) sum m a^2 at its largest [J]: the balance error the integrator itself can make.
  j["integrator_energy_J"] = r.integrator_energy;
  // The contacts' onset and release uncertainty [J]: the guard allows it too.
  j["contact_onset_energy_J"] = r.contact_onset_energy;
  j["quasi_static"] = Json::array();
  for (const QuasiStaticCheck& q : QuasiStaticChecks(r))
    j["quasi_static"].push_back({{"check", q.name},
                                 {"value", q.value},
                                 {"limit", q.limit},
                                 {"result", q.pass ? "PASS" : "WARN"}});
  j["history_lines"] = history_lines_;
  j["vtk_frames"] = vtk_frames_written();
  j["wall_s"] = r.wall_seconds;
  j["threads"] = r.threads;
  const double el_steps = static_cast<double>(element_count) * std::max<long>(r.steps, 1);
  j["ns_per_element_step"] = 1e9 * r.wall_seconds / el_steps;
  WriteFileAtomic((fs::path(dir_) / "summary.json").string(), DumpJson(j) + "\n");
}

}  // namespace stitchsim

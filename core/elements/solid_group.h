// What the two solid element groups share, AxisymQuadGroup (core/elements/axisymmetric/quad.h)
// and HexGroup (core/elements/hex/hex.h): the settings of hourglass control, bulk viscosity and
// deletion, the energies, the fields every inversion event has, and SolidGroup, the
// bookkeeping of a group of solid elements with one SolidMaterial: the node numbering, the
// per-element history and outputs, the lumped mass, element deletion, the rare events of a tile
// (an inverted element, a failed material point) found by the force kernels and replayed in
// element order, the pass's energies and the tile scratch. The force kernels, the geometry and
// the stable increment stay with each group; nothing here is called per element in a kernel's
// arithmetic passes.
#ifndef STITCHSIM_CORE_ELEMENTS_SOLID_GROUP_H_
#define STITCHSIM_CORE_ELEMENTS_SOLID_GROUP_H_

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "core/base/error.h"
#include "core/materials/solid_material.h"
#include "core/model/nodes.h"

namespace stitchsim {

// Hourglass control of the one-point elements (Flanagan and Belytschko 1981).
enum class HourglassForm {
  kStiffness,  // dQ_i = k dq_i, elastic: its energy is stored (and booked as artificial)
  kViscous,    // Q_i = c dq_i/dt, dissipative (its energy is booked as artificial too)
};

// The element settings both solid groups have, ABAQUS/Explicit-like defaults; each group's own
// settings (AxisymQuadSettings, HexSettings) add the integration and say how the hourglass
// coefficients are normalised for that element.
struct SolidSettings {
  // Hourglass settings apply to the one-point integration only (the fully integrated elements
  // have no hourglass mode).
  HourglassForm hourglass = HourglassForm::kStiffness;
  double hourglass_stiffness = 0.005;  // k = hourglass_stiffness * G * V * (b_ia b_ia) [N/m]
  double hourglass_viscosity = 0.1;    // the damping fraction of the modes (see each group)
  double bulk_linear = 0.06;           // b1 [-] (ABAQUS default)
  double bulk_quadratic = 1.2;         // b2 [-] (ABAQUS default), compression only
  // Delete an element whose material point (fully integrated: any of its points) reports
  // Failed() after its update (only looked at when the material has state variables).
  bool element_deletion = true;
  // An element that inverts is deleted with a warning when true (set it when the material has
  // damage, i.e. can fail), otherwise the run stops with an Error.
  bool delete_inverted = false;
};

// Cumulative energies of a group since t = 0 [J] (axisymmetric: the full 360 degrees).
struct SolidEnergies {
  double internal = 0.0;    // E_I: integral of sigma : d dV, elastic + plastic, eroded included
  double artificial = 0.0;  // E_AE: hourglass work
  double viscous = 0.0;     // E_VD share: bulk viscosity dissipation
  double eroded = 0.0;      // part of `internal` held by deleted elements at their deletion
};

// What every inversion event says (InversionEvent, HexInversionEvent add where the element was
// and its signed size): an element found inverted at a committed update.
struct SolidInversion {
  int element = -1;
  double time = 0.0;     // [s]
  bool deleted = false;  // true: deleted (delete_inverted); false: the run must stop
};

namespace solid_kernel {

// The tile's slice [first, first + count) of a committed per-element (or per-point) array: the
// array itself when committing, else a copy in the trial scratch (the history stays unchanged).
inline double* TileSlice(std::vector<double>& committed, std::vector<double>& trial,
                         std::size_t first, std::size_t count, bool commit) {
  if (commit) return committed.data() + first;
  std::copy(committed.data() + first, committed.data() + first + count, trial.data());
  return trial.data();
}

}  // namespace solid_kernel

// The bookkeeping of a group of solid elements of kNodes nodes each (the base of
// AxisymQuadGroup and HexGroup; each group documents its element, this is only the ledger).
// Settings derives from SolidSettings; Inversion from SolidInversion.
//
// Per element: its nodes in the group's local numbering (conn_, with global_ / local_of_),
// integral N_a dV per node (node_volume_, the lumped mass's row sums), the stress and material
// state (and, fully integrated, those of its points), the hourglass forces, the bulk viscosity
// stress and volumetric rate of the last commit, its internal energy, its mass scaling and
// damage length, and whether it is deleted.
// Deletion (Delete): zero stress, hourglass and bulk-viscosity force, the element skipped by the
// kernels and the stable increment; its mass stays on its nodes and its internal energy stays
// in E_I, counted as `eroded`.
// Rare events: a force kernel flags its tile's elements (0 active, 1 inverted, 2 deleted, 3
// failed now); DetectTileEvents records the inverted ones (at a commit) and those whose
// material point failed now, with the second halves of their trapezoids (deleted at t_n, their
// forces f_n are never applied: of each trapezoid only the half of the forces at t_(n-1) did
// work), and ReplayEvents applies them in element order: an inversion is recorded (and the
// element deleted with delete_inverted), a failed element's halves are taken back from the
// pass's energies and it is deleted at a commit.
template <int kNodes, class Settings, class Inversion>
class SolidGroup {
 public:
  const std::string& name() const { return name_; }
  const SolidMaterial& material() const { return *material_; }
  const Settings& settings() const { return settings_; }
  int num_elements() const { return static_cast<int>(deleted_.size()); }
  std::array<int, kNodes> element_nodes(int e) const;  // global node indices

  // Adds this group's lumped mass to nodes.mass: m_a = rho scale_e integral N_a dV.
  void AddLumpedMass(Nodes& nodes) const;
  // rho scale_e integral dV of element e [kg].
  double element_mass(int e) const;

  // Output hooks (the last committed update): the stress, Voigt order of the group [Pa], the
  // material state, and per point (fully integrated; one point: the element's whatever g).
  const double* stress(int e) const { return &stress_[6 * e]; }
  const double* state(int e) const { return num_state_ ? &state_[num_state_ * e] : nullptr; }
  int num_state() const { return num_state_; }
  int num_points() const { return points_; }
  const double* point_stress(int e, int g) const {
    return points_ > 1 ? &point_stress_[6 * (points_ * e + g)] : stress(e);
  }
  const double* point_state(int e, int g) const {
    return !num_state_   ? nullptr
           : points_ > 1 ? &point_state_[num_state_ * (points_ * e + g)]
                         : state(e);
  }
  double pressure(int e) const;                              // p = -tr(sigma) / 3 [Pa]
  double mises(int e) const;                                 // q = sqrt(3/2 s : s) [Pa]
  double element_energy(int e) const { return energy_[e]; }  // its share of E_I [J]

  bool deleted(int e) const { return deleted_[e] != 0; }
  int num_deleted() const { return num_deleted_; }
  std::vector<int> DeletedElements() const;
  const std::vector<Inversion>& inversions() const { return inversions_; }
  const SolidEnergies& energies() const { return energies_; }  // committed

  double char_length(int e) const { return char_length_[e]; }  // the damage length [m]
  double density_scale(int e) const { return density_scale_[e]; }
  void set_density_scale(int e, double s) {
    density_scale_[e] = s;
    sqrt_scale_[e] = std::sqrt(s);
  }

 protected:
  // Energy increments of a pass [J].
  struct PassEnergies {
    double internal = 0.0, artificial = 0.0, viscous = 0.0;
  };
  // A rare event of a tile: an inverted element (a commit only) or a failed one (the energies
  // it takes back).
  struct TileEvent {
    int element = -1;
    bool inverted = false;
    Inversion inversion;
    double back = 0.0, hourglass_back = 0.0, viscous_back = 0.0;
  };
  // What a tile's element j takes back if it fails now: the second halves of its internal
  // energy, hourglass (may be null) and bulk-viscosity trapezoids; and its number of points.
  struct FailureInputs {
    const double* back;
    const double* hourglass_back;
    const double* viscous_back;
    int points;
  };
  // The scratch of one tile (sized once, see SizeScratch) and the events its kernel found.
  struct TileScratch {
    std::vector<double> deps, work, stress, state, hg, length;
    std::vector<unsigned char> flag;
    std::vector<TileEvent> events;
  };

  // kind names the group in errors ("hex" gives "hex group 'name'"); points: material points
  // per element; hourglass_size: hourglass force components per element.
  SolidGroup(const std::string& kind, std::string name,
             std::shared_ptr<const SolidMaterial> material, const Settings& settings, int points,
             int hourglass_size);

  // The local index of a global node, added if new (the group then sizes its own per-node
  // arrays to global_.size()).
  int LocalNode(int global);
  // Adds an element over the global nodes n with integral N_a dV per node and damage length
  // char_length, its history zero (the material's initial state); returns its index.
  int AppendElement(const std::array<int, kNodes>& n, const double* node_volume,
                    double char_length);
  // Sizes a tile's scratch: tile elements of points_per_tile points in all, work_size doubles
  // of the kernel's own fields.
  void SizeScratch(TileScratch& s, int tile, std::size_t work_size, int points_per_tile) const;
  void Delete(int e);
  // The rare events of elements e0 .. e0 + n - 1 (flag above; a failed one's flag set to 3)
  // appended to events in element order; where(j, inversion) fills in what the group's
  // inversion event says of tile element j beyond element, time and deleted.
  template <class Where>
  void DetectTileEvents(double t, bool commit, int e0, int n, const FailureInputs& in,
                        const double* state, unsigned char* flag, std::vector<TileEvent>& events,
                        Where&& where) const;
  // Replays events[*next ..] of the elements before `end` in order (above), advancing *next.
  void ReplayEvents(const std::vector<TileEvent>& events, std::size_t* next, int end, bool commit,
                    PassEnergies& de);
  // The end of a pass, after the group committed its displacement: commits the time and the
  // energies (or returns the trial energies).
  SolidEnergies EndPass(double t, bool commit, const PassEnergies& de);

  std::string name_;
  std::shared_ptr<const SolidMaterial> material_;
  Settings settings_;
  int num_state_ = 0;
  int points_ = 1;                                 // material points per element
  int hourglass_size_ = 0;                         // hourglass force components per element
  double rho_ = 0.0, shear_ = 0.0, lambda_ = 0.0;  // density, G, Lame's lambda [kg/m^3, Pa]
  double wave_speed_ = 0.0;                        // c_d at rho [m/s]

  // Nodes: the group's local numbering (the groups keep the displacement of the last commit).
  std::vector<int> global_;    // local -> global node index
  std::vector<int> local_of_;  // global -> local (-1), grown on demand
  double t_committed_ = 0.0;
  bool has_committed_ = false;

  // Per element.
  std::vector<int> conn_;              // kNodes local node indices per element
  std::vector<double> node_volume_;    // integral N_a dV, kNodes per element (reference) [m^3]
  std::vector<double> stress_;         // 6 per element [Pa]
  std::vector<double> state_;          // num_state_ per element
  std::vector<double> hourglass_;      // hourglass_size_ per element [N]
  std::vector<double> bulk_stress_;    // q_bv of the last commit [Pa]
  std::vector<double> vol_rate_;       // eps_v of the last commit [1/s]
  std::vector<double> energy_;         // internal energy [J]
  std::vector<double> density_scale_;  // >= 1
  std::vector<double> sqrt_scale_;     // sqrt(density_scale_)
  std::vector<double> char_length_;    // damage length [m]
  std::vector<unsigned char> deleted_;
  int num_deleted_ = 0;
  SolidEnergies energies_;
  std::vector<Inversion> inversions_;

  // Fully integrated only: points_ points per element, point g of element e at points_ e + g.
  std::vector<double> point_stress_;  // 6 points_ per element [Pa]
  std::vector<double> point_state_;   // points_ num_state_ per element
};

// ---------------------------------------------------------------------------------------------
// Definitions (explicitly instantiated by quad.cc and hex.cc).

template <int kNodes, class Settings, class Inversion>
SolidGroup<kNodes, Settings, Inversion>::SolidGroup(const std::string& kind, std::string name,
                                                    std::shared_ptr<const SolidMaterial> material,
                                                    const Settings& settings, int points,
                                                    int hourglass_size)
    : name_(std::move(name)),
      material_(std::move(material)),
      settings_(settings),
      points_(points),
      hourglass_size_(hourglass_size) {
  const std::string where = kind + " group '" + name_ + "'";
  if (!material_) throw Error(where + ": no material");
  if (!(settings_.hourglass_stiffness >= 0.0) || !(settings_.hourglass_viscosity >= 0.0))
    throw Error(where + ": hourglass coefficients must be >= 0");
  if (!(settings_.bulk_linear >= 0.0) || !(settings_.bulk_quadratic >= 0.0))
    throw Error(where + ": bulk viscosity coefficients must be >= 0");
  num_state_ = material_->num_state();
  rho_ = material_->density();
  shear_ = material_->shear_modulus();
  lambda_ = material_->bulk_modulus() - 2.0 * shear_ / 3.0;
  wave_speed_ = material_->WaveSpeed(rho_);
  if (!(rho_ > 0.0) || !(wave_speed_ > 0.0) || !std::isfinite(wave_speed_))
    throw Error(where + ": the material '" + material_->name() +
                "' needs a density > 0 and a finite wave speed");
}

template <int kNodes, class Settings, class Inversion>
int SolidGroup<kNodes, Settings, Inversion>::LocalNode(int global) {
  if (global >= static_cast<int>(local_of_.size())) local_of_.resize(global + 1, -1);
  if (local_of_[global] < 0) {
    local_of_[global] = static_cast<int>(global_.size());
    global_.push_back(global);
  }
  return local_of_[global];
}

template <int kNodes, class Settings, class Inversion>
int SolidGroup<kNodes, Settings, Inversion>::AppendElement(const std::array<int, kNodes>& n,
                                                           const double* node_volume,
                                                           double char_length) {
  const int e = num_elements();
  for (int a = 0; a < kNodes; ++a) {
    conn_.push_back(LocalNode(n[a]));
    node_volume_.push_back(node_volume[a]);
  }
  stress_.insert(stress_.end(), 6, 0.0);
  const std::size_t s0 = state_.size();
  state_.resize(s0 + num_state_, 0.0);
  if (num_state_) material_->InitState(&state_[s0]);
  if (points_ > 1) {
    point_stress_.insert(point_stress_.end(), 6 * points_, 0.0);
    const std::size_t p0 = point_state_.size();
    point_state_.resize(p0 + points_ * num_state_, 0.0);
    for (int g = 0; g < points_ && num_state_; ++g)
      material_->InitState(&point_state_[p0 + g * num_state_]);
  }
  hourglass_.insert(hourglass_.end(), hourglass_size_, 0.0);
  bulk_stress_.push_back(0.0);
  vol_rate_.push_back(0.0);
  energy_.push_back(0.0);
  density_scale_.push_back(1.0);
  sqrt_scale_.push_back(1.0);
  char_length_.push_back(char_length);
  deleted_.push_back(0);
  return e;
}

template <int kNodes, class Settings, class Inversion>
std::array<int, kNodes> SolidGroup<kNodes, Settings, Inversion>::element_nodes(int e) const {
  std::array<int, kNodes> out;
  for (int a = 0; a < kNodes; ++a) out[a] = global_[conn_[kNodes * e + a]];
  return out;
}

template <int kNodes, class Settings, class Inversion>
void SolidGroup<kNodes, Settings, Inversion>::AddLumpedMass(Nodes& nodes) const {
  for (int e = 0; e < num_elements(); ++e) {
    const double f = rho_ * density_scale_[e];
    for (int a = 0; a < kNodes; ++a)
      nodes.mass[global_[conn_[kNodes * e + a]]] += f * node_volume_[kNodes * e + a];
  }
}

template <int kNodes, class Settings, class Inversion>
double SolidGroup<kNodes, Settings, Inversion>::element_mass(int e) const {
  double v = 0.0;
  for (int a = 0; a < kNodes; ++a) v += node_volume_[kNodes * e + a];
  return rho_ * density_scale_[e] * v;
}

template <int kNodes, class Settings, class Inversion>
double SolidGroup<kNodes, Settings, Inversion>::pressure(int e) const {
  const double* s = stress(e);
  return -(s[0] + s[1] + s[2]) / 3.0;
}

template <int kNodes, class Settings, class Inversion>
double SolidGroup<kNodes, Settings, Inversion>::mises(int e) const {
  const double* s = stress(e);
  const double p = (s[0] + s[1] + s[2]) / 3.0;
  const double a = s[0] - p, b = s[1] - p, c = s[2] - p;
  const double ss = a * a + b * b + c * c + 2.0 * (s[3] * s[3] + s[4] * s[4] + s[5] * s[5]);
  return std::sqrt(1.5 * ss);
}

template <int kNodes, class Settings, class Inversion>
std::vector<int> SolidGroup<kNodes, Settings, Inversion>::DeletedElements() const {
  std::vector<int> out;
  for (int e = 0; e < num_elements(); ++e)
    if (deleted_[e]) out.push_back(e);
  return out;
}

template <int kNodes, class Settings, class Inversion>
void SolidGroup<kNodes, Settings, Inversion>::SizeScratch(TileScratch& s, int tile,
                                                          std::size_t work_size,
                                                          int points_per_tile) const {
  const int pts = points_per_tile;
  s.deps.resize(6 * pts);
  s.work.resize(work_size);
  s.stress.resize(6 * pts);
  s.state.resize(std::max(1, num_state_) * pts);
  s.hg.resize(hourglass_size_ * tile);
  s.length.resize(pts);
  s.flag.resize(tile);
}

template <int kNodes, class Settings, class Inversion>
void SolidGroup<kNodes, Settings, Inversion>::Delete(int e) {
  deleted_[e] = 1;
  ++num_deleted_;
  std::fill(&stress_[6 * e], &stress_[6 * e] + 6, 0.0);
  if (points_ > 1)
    std::fill(&point_stress_[6 * points_ * e], &point_stress_[6 * points_ * e] + 6 * points_, 0.0);
  std::fill(&hourglass_[hourglass_size_ * e], &hourglass_[hourglass_size_ * e] + hourglass_size_,
            0.0);
  bulk_stress_[e] = vol_rate_[e] = 0.0;
  energies_.eroded += energy_[e];
}

template <int kNodes, class Settings, class Inversion>
template <class Where>
void SolidGroup<kNodes, Settings, Inversion>::DetectTileEvents(
    double t, bool commit, int e0, int n, const FailureInputs& in, const double* state,
    unsigned char* flag, std::vector<TileEvent>& events, Where&& where) const {
  const int ns = num_state_;
  const bool check_failure = settings_.element_deletion && ns > 0;
  for (int j = 0; j < n; ++j) {
    const int e = e0 + j;
    if (flag[j] == 1 && commit) {
      TileEvent te;
      te.element = e;
      te.inverted = true;
      te.inversion.element = e;
      te.inversion.time = t;
      where(j, te.inversion);
      te.inversion.deleted = settings_.delete_inverted;
      events.push_back(te);
    } else if (flag[j] == 0 && check_failure) {
      bool failed = false;
      for (int g = 0; g < in.points; ++g)
        failed = failed || material_->Failed(state + ns * (in.points * j + g));
      if (!failed) continue;
      flag[j] = 3;
      TileEvent te;
      te.element = e;
      te.back = in.back[j];
      if (in.hourglass_back) te.hourglass_back = in.hourglass_back[j];
      te.viscous_back = in.viscous_back[j];
      events.push_back(te);
    }
  }
}

template <int kNodes, class Settings, class Inversion>
void SolidGroup<kNodes, Settings, Inversion>::ReplayEvents(const std::vector<TileEvent>& events,
                                                           std::size_t* next, int end, bool commit,
                                                           PassEnergies& de) {
  std::size_t& k = *next;
  for (; k < events.size() && events[k].element < end; ++k) {
    const TileEvent& te = events[k];
    if (te.inverted) {
      inversions_.push_back(te.inversion);
      if (te.inversion.deleted) Delete(te.element);
      continue;
    }
    // Taking back a zero (no hourglass: the fully integrated elements) leaves the sum's bits.
    de.internal -= te.back;
    de.artificial -= te.hourglass_back;
    de.viscous -= te.viscous_back;
    if (commit) {
      energy_[te.element] -= te.back;
      Delete(te.element);
    }
  }
}

template <int kNodes, class Settings, class Inversion>
SolidEnergies SolidGroup<kNodes, Settings, Inversion>::EndPass(double t, bool commit,
                                                               const PassEnergies& de) {
  if (commit) {
    t_committed_ = t;
    has_committed_ = true;
  }
  SolidEnergies out = energies_;
  out.internal += de.internal;
  out.artificial += de.artificial;
  out.viscous += de.viscous;
  if (commit) energies_ = out;
  return out;
}

}  // namespace stitchsim

#endif  // STITCHSIM_CORE_ELEMENTS_SOLID_GROUP_H_

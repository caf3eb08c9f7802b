#include "core/model/scene.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <utility>

#include "core/base/error.h"
#include "core/contact/fibre.h"
#include "core/contact/rigid.h"
#include "core/contact/solid.h"
#include "core/contact/surface.h"
#include "core/model/chain_path.h"

namespace stitchsim {

namespace {

Vec3 Normalised(const Vec3& v, const std::string& where) {
  const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (!(n > 0.0)) throw Error(where + ": direction must be a non-zero vector");
  return {v[0] / n, v[1] / n, v[2] / n};
}

// A contact that starts with the bodies inside each other by more than 1 % of the fibre
// radius would shoot them apart with the penalty force: refuse it. what has one %g (the depth
// in mm).
void RefuseOverlap(const std::string& where, const char* what, const char* remedy, double gap,
                   double fibre_radius) {
  if (gap >= -0.01 * fibre_radius) return;
  char depth[96];
  std::snprintf(depth, sizeof depth, what, -gap * 1e3);
  char buf[256];
  std::snprintf(buf, sizeof buf, ": %s (more than 1 %% of the fibre radius %.4g mm); %s", depth,
                fibre_radius * 1e3, remedy);
  throw Error(where + buf);
}

// The truss group of each chain name, in order; an unknown name is an Error naming `where`.
std::vector<int> TrussGroupsNamed(const Model& model, const std::vector<std::string>& names,
                                  const std::string& where) {
  std::vector<int> groups;
  for (const std::string& name : names) {
    int group = -1;
    for (std::size_t g = 0; g < model.trusses.size(); ++g)
      if (model.trusses[g].name() == name) group = static_cast<int>(g);
    if (group < 0) throw Error(where + ": no chain named '" + name + "'");
    groups.push_back(group);
  }
  return groups;
}

void AddContacts(const SceneSpec& scene, const std::string& src, Model* model) {
  std::map<std::string, std::shared_ptr<const RigidSurface>> rigids;
  for (const RigidSpec& r : scene.rigids) {
    const std::string where = src + ": [[rigid]] '" + r.name + "'";
    if (rigids.count(r.name)) throw Error(where + ": the name is used twice");
    std::shared_ptr<const RigidSurface> surface;
    if (r.shape == RigidSpec::Shape::kPlane) {
      surface = std::make_shared<PlaneSurface>(r.name, r.point, Normalised(r.normal, where),
                                               r.displacement, r.amplitude);
    } else if (r.shape == RigidSpec::Shape::kNeedle) {
      try {
        surface = std::make_shared<NeedleSurface>(r.name, r.needle, r.displacement, r.amplitude);
      } catch (const Error& e) {
        throw Error(where + ": " + e.what());
      }
    } else {
      if (!(r.radius > 0.0)) throw Error(where + ": radius must be > 0");
      surface = std::make_shared<CapsuleSurface>(r.name, r.axis_start, r.axis_end, r.radius,
                                                 r.displacement, r.amplitude);
    }
    rigids[r.name] = surface;
    model->rigids.push_back(surface);
  }
  for (const ContactSpec& c : scene.contacts) {
    if (!c.node_set.empty()) {
      const std::string where = src + ": [[contact]] '" + c.node_set + "'-'" + c.rigid + "'";
      auto it = rigids.find(c.rigid);
      if (it == rigids.end()) throw Error(where + ": no [[rigid]] named '" + c.rigid + "'");
      // A needle entering an axisymmetric solid: it must fit inside the solid and be wider than
      // a predrilled hole (else it would not touch the foam).
      const std::string solid = c.node_set.substr(0, c.node_set.find('.'));
      for (const RigidSpec& r : scene.rigids) {
        if (r.name != c.rigid || r.shape != RigidSpec::Shape::kNeedle) continue;
        for (const AxisymSolidSpec& a : scene.solids) {
          if (a.mesh.name != solid) continue;
          if (r.needle.axis != NeedleProfile::Axis::kY)
            throw Error(where +
                        ": the needle's axis is z, an axisymmetric solid's axis is y "
                        "(omit axis, or mesh the foam as a [[solid]] about z)");
          char buf[300];
          if (r.needle.radius >= a.mesh.r_outer) {
            std::snprintf(buf, sizeof buf,
                          ": the needle's radius %.6g mm is not below the solid's outer radius "
                          "%.6g mm; it must fit inside the disc",
                          r.needle.radius * 1e3, a.mesh.r_outer * 1e3);
            throw Error(where + buf);
          }
          if (a.mesh.r_inner >= r.needle.radius) {
            std::snprintf(buf, sizeof buf,
                          ": the predrilled hole (r_inner %.6g mm) is not smaller than the "
                          "needle's radius %.6g mm; the needle would not touch the foam",
                          a.mesh.r_inner * 1e3, r.needle.radius * 1e3);
            throw Error(where + buf);
          }
        }
      }
      SolidNodeContact::Settings s;
      s.friction = c.friction;
      s.penalty_factor = c.penalty_factor;
      s.stick_factor = c.stick_factor;
      s.damping_ratio = c.damping_ratio;
      try {
        model->contributors.push_back(
            std::make_unique<SolidNodeContact>(*model, c.node_set, it->second, s));
      } catch (const Error& e) {
        throw Error(where + ": " + e.what());
      }
      continue;
    }
    const std::string where = src + ": [[contact]] '" + c.chain + "'-'" + c.rigid + "'";
    const int group = TrussGroupsNamed(*model, {c.chain}, where).front();
    auto it = rigids.find(c.rigid);
    if (it == rigids.end()) throw Error(where + ": no [[rigid]] named '" + c.rigid + "'");
    RigidContact::Settings s;
    s.variant = c.variant == ContactSpec::Variant::kNode ? RigidContact::Variant::kNode
                                                         : RigidContact::Variant::kSegment;
    s.fibre_radius = c.fibre_radius;
    s.friction = c.friction;
    s.penalty_factor = c.penalty_factor;
    s.stick_factor = c.stick_factor;
    s.damping_ratio = c.damping_ratio;
    s.samples_per_segment = c.samples_per_segment;
    auto contact = std::make_unique<RigidContact>(*model, group, it->second, s);
    RefuseOverlap(where, "the chain starts %.4g mm inside the surface", "move it out",
                  contact->SmallestGap(*model), c.fibre_radius);
    model->contributors.push_back(std::move(contact));
  }
  for (const SurfaceContactSpec& c : scene.surface_contacts) {
    const std::string where = src + ": [[surface_contact]] '" + c.solid + "'";
    const std::vector<int> groups = TrussGroupsNamed(*model, c.chains, where);
    int solid = -1;
    for (std::size_t g = 0; g < model->hex.size(); ++g)
      if (model->hex[g].name() == c.solid) solid = static_cast<int>(g);
    if (solid < 0) throw Error(where + ": no [[solid]] named '" + c.solid + "'");
    SurfaceContact::Settings s;
    s.yarn_radius = c.yarn_radius;
    s.friction = c.friction;
    s.penalty_factor = c.penalty_factor;
    s.stick_factor = c.stick_factor;
    s.damping_ratio = c.damping_ratio;
    s.samples_per_segment = c.samples_per_segment;
    s.passes = c.passes == SurfaceContactSpec::Passes::kYarn
                   ? SurfaceContact::Settings::Passes::kYarn
               : c.passes == SurfaceContactSpec::Passes::kSurface
                   ? SurfaceContact::Settings::Passes::kSurface
                   : SurfaceContact::Settings::Passes::kBoth;
    std::unique_ptr<SurfaceContact> contact;
    try {
      contact = std::make_unique<SurfaceContact>(*model, groups,
                                                 std::make_shared<HexGroupFaces>(*model, solid), s);
    } catch (const Error& e) {
      throw Error(where + ": " + e.what());
    }
    RefuseOverlap(where, "the yarn starts %.4g mm inside the solid", "move them apart",
                  contact->SmallestGap(*model), std::max(c.yarn_radius, 1e-9));
    model->contributors.push_back(std::move(contact));
  }
  for (const FibreContactSpec& c : scene.fibre_contacts) {
    const std::string where = src + ": [[fibre_contact]]";
    const std::vector<int> groups = TrussGroupsNamed(*model, c.chains, where);
    FibreContact::Settings s;
    s.fibre_radius = c.fibre_radius;
    s.friction = c.friction;
    s.penalty_factor = c.penalty_factor;
    s.stick_factor = c.stick_factor;
    s.damping_ratio = c.damping_ratio;
    auto contact = std::make_unique<FibreContact>(*model, groups, s);
    RefuseOverlap(where, "fibres overlap by %.4g mm at the start", "space them out",
                  contact->SmallestGap(*model), c.fibre_radius);
    model->contributors.push_back(std::move(contact));
  }
}

}  // namespace

PreparedRun PrepareRun(Model model, const MassScalingSettings& mass, ExplicitSettings settings) {
  PreparedRun run{std::move(model), {}, std::move(settings)};
  run.mass = ApplyMassScaling(run.model, mass);
  return run;
}

PreparedRun PrepareRun(const SceneSpec& scene) {
  ExplicitSettings settings = scene.solver;
  if (!(settings.output_interval > 0.0))
    settings.output_interval = scene.output.history_interval > 0.0 ? scene.output.history_interval
                                                                   : scene.solver.duration / 1000.0;
  return PrepareRun(BuildModel(scene), scene.mass_scaling, std::move(settings));
}

Model BuildModel(const SceneSpec& scene) {
  if (!scene.bundles.empty()) return BuildModel(ExpandBundles(scene));
  Model model;
  const std::string& src = scene.source.empty() ? std::string("scene") : scene.source;
  struct ChainInfo {
    int first_node;
    int elements;
    double length;
  };
  std::vector<ChainInfo> info;
  for (const ChainSpec& c : scene.chains) {
    if (c.elements < 1) throw Error(src + ": chain '" + c.name + "' needs >= 1 element");
    const int first = static_cast<int>(model.nodes.size());
    const std::vector<Vec3> points = PathPoints(c, src);
    model.nodes.Reserve(model.nodes.size() + points.size());
    for (const Vec3& x : points) model.nodes.Add(x[0], x[1], x[2]);
    TrussGroup g(c.name, c.material);
    g.AddChain(model.nodes, first, c.elements, c.prestrain);
    model.trusses.push_back(std::move(g));
    std::vector<int> all(c.elements + 1), interior(c.elements - 1 > 0 ? c.elements - 1 : 0);
    for (int i = 0; i <= c.elements; ++i) all[i] = first + i;
    for (std::size_t i = 0; i < interior.size(); ++i) interior[i] = first + 1 + static_cast<int>(i);
    model.node_sets[c.name + ".start"] = {first};
    model.node_sets[c.name + ".end"] = {first + c.elements};
    model.node_sets[c.name + ".all"] = std::move(all);
    model.node_sets[c.name + ".interior"] = std::move(interior);
    info.push_back({first, c.elements, PathLength(c)});
  }
  for (const AxisymSolidSpec& solid : scene.solids) {
    if (!solid.material)
      throw Error(src + ": axisymmetric solid '" + solid.mesh.name + "' has no material");
    AddAxisymMesh(model, solid.mesh, solid.material, solid.settings);
  }
  for (const HexSolidSpec& solid : scene.hex_solids) {
    if (!solid.material) throw Error(src + ": solid '" + solid.name + "' has no material");
    HexMesh mesh;
    switch (solid.shape) {
      case HexSolidSpec::Shape::kBlock:
        mesh = BuildHexBlock(solid.block);
        break;
      case HexSolidSpec::Shape::kHoleBlock:
        mesh = BuildHexHoleBlock(solid.hole_block);
        break;
      case HexSolidSpec::Shape::kTube:
        mesh = BuildHexTube(solid.tube);
        break;
      case HexSolidSpec::Shape::kQuarterCylinder:
        mesh = BuildHexQuarterCylinder(solid.cylinder);
        break;
    }
    AddHexMesh(model, solid.name, mesh, solid.material, solid.settings);
  }
  auto node_set = [&](const std::string& name, const std::string& where) {
    try {
      return model.NodeSet(name);
    } catch (const Error&) {
      throw Error(
          src + ": " + where + " names node set '" + name +
          "', which is not defined (sets are <chain>.start, .end, .all, .interior, .<i> and "
          "<solid>.axis, .inner, .outer, .bottom, .top, .all)");
    }
  };

  for (const BoundarySpec& b : scene.boundaries) {
    node_set(b.node_set, "[[boundary]]");  // a clear error for an unknown set
    for (int d = 0; d < 3; ++d) {
      try {
        if (b.fixed[d]) model.Fix(b.node_set, d);
      } catch (const Error& e) {
        throw Error(src + ": [[boundary]] on '" + b.node_set + "': " + e.what());
      }
    }
  }
  for (const PrescribedSpec& p : scene.prescribed) {
    node_set(p.node_set, "[[prescribed]]");
    try {
      model.Prescribe(p.node_set, p.dof, p.displacement, p.amplitude);
    } catch (const Error& e) {
      throw Error(src + ": [[prescribed]] on '" + p.node_set + "': " + e.what());
    }
  }
  for (const LoadSpec& l : scene.loads)
    for (int node : node_set(l.node_set, "[[load]]"))
      model.loads.push_back({node, l.force, l.amplitude});
  model.gravity = scene.gravity;
  model.damping_alpha = scene.damping_alpha;

  for (const InitialFieldSpec& f : scene.initial) {
    int k = -1;
    for (std::size_t i = 0; i < scene.chains.size(); ++i)
      if (scene.chains[i].name == f.chain) k = static_cast<int>(i);
    if (k < 0)
      throw Error(src + ": [[initial]] names chain '" + f.chain + "', which is not defined");
    const Vec3 dir = Normalised(f.direction, src + ": [[initial]] on chain '" + f.chain + "'");
    const ChainInfo& c = info[k];
    for (int i = 0; i <= c.elements; ++i) {
      const double s = c.length * i / c.elements;
      double w = f.value;
      if (f.shape == InitialFieldSpec::Shape::kSine)
        w *= std::sin(f.mode * M_PI * static_cast<double>(i) / c.elements);
      else if (f.shape == InitialFieldSpec::Shape::kHalfSinePulse)
        w = s < f.width ? w * std::sin(M_PI * s / f.width) : 0.0;
      auto& target =
          f.quantity == InitialFieldSpec::Quantity::kDisplacement ? model.nodes.u : model.nodes.v;
      for (int d = 0; d < 3; ++d) target[d][c.first_node + i] += w * dir[d];
    }
  }
  // Constrained DOFs start at rest and, if fixed, at zero displacement.
  for (const ConstrainedDof& c : model.constraints) {
    model.nodes.v[c.dof][c.node] = 0.0;
    if (!c.prescribed) model.nodes.u[c.dof][c.node] = 0.0;
  }
  model.AssembleMass();
  AddContacts(scene, src, &model);
  return model;
}

}  // namespace stitchsim

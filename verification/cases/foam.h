#ifndef STITCHSIM_VERIFICATION_CASES_FOAM_H_
#define STITCHSIM_VERIFICATION_CASES_FOAM_H_

// Internal to the foam verification case: foam.cc (uniaxial compression of one element and of
// the disc, the rows' oracle), foam_points.cc (hydrostatic yield, the wave, objectivity,
// damage) and foam_modes.cc (the element's hoop, hourglass and bulk-viscosity terms) share the
// foam data and the single-element mesh.
#include <string>
#include <vector>

#include "core/elements/axisymmetric/mesh.h"
#include "core/materials/crushable_foam.h"
#include "core/materials/foam_curve.h"
#include "core/model/model.h"
#include "verification/check.h"

namespace stitchsim::cases::foam {

inline constexpr char kName[] = "foam";

struct FoamData {
  std::string label;  // for row names and files
  CrushableFoamParameters par;
  FoamCurveLaw law;  // the Avalle law the table was generated from
  double b = 0.0;    // its densification coefficient [Pa]
};

// One element on the axis: nodes (0,0), (h,0), (h,h), (0,h), h = 1 mm.
inline AxisymMeshSpec SingleElement() {
  AxisymMeshSpec s;
  s.r_outer = 1e-3;
  s.height = 1e-3;
  return s;
}

// Sum of the reactions of the constraints labelled `label` (Model::Prescribe's return) [N].
inline double LabelSum(const Model& m, const std::vector<double>& reactions, int label) {
  double s = 0.0;
  for (std::size_t k = 0; k < m.constraints.size(); ++k)
    if (m.constraints[k].label == label) s += reactions[k];
  return s;
}

// Sections 3.-6. of the case (foam_points.cc), each appending its rows.
void HydrostaticRows(const FoamData& f, std::vector<CheckRow>& rows);
void WaveRows(const FoamData& f, std::vector<CheckRow>& rows);
void ObjectivityRows(const FoamData& f, std::vector<CheckRow>& rows);
void DamageRows(const FoamData& f, std::vector<CheckRow>& rows);
// Sections 7.-9. (foam_modes.cc): the hoop term, the hourglass law, the bulk viscosity.
void ElementTermRows(const FoamData& f, std::vector<CheckRow>& rows);

}  // namespace stitchsim::cases::foam

#endif  // STITCHSIM_VERIFICATION_CASES_FOAM_H_

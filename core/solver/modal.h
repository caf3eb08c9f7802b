#ifndef STITCHSIM_CORE_SOLVER_MODAL_H_
#define STITCHSIM_CORE_SOLVER_MODAL_H_

#include <vector>

#include "core/model/model.h"

namespace stitchsim {

// Small-vibration modes about the current (prestressed) state of a model:
//   K phi = omega^2 M phi,
// K the tangent stiffness of the truss groups (material E A / L0 along each element plus the
// geometric N / l across it), M the lumped mass, constrained DOFs removed.
// The free DOFs are split into blocks that K couples (connected components of its non-zero
// pattern): a straight chain along an axis gives one axial and two transverse blocks, each
// solved on its own, so the transverse eigenvalues (N / l ~ 1e-7 E A / l at strain 1e-7) keep
// full relative precision next to the axial ones.
struct Mode {
  double frequency = 0.0;            // [Hz]
  double transverse_fraction = 0.0;  // share of sum m |phi|^2 normal to the local chain tangent
};

struct ModalResult {
  std::vector<Mode> modes;  // all modes, ascending frequency
  // Distinct transverse frequencies, ascending; a degenerate pair (y and z) counts once.
  std::vector<double> transverse_frequencies;  // [Hz]
  int num_dofs = 0;
  int num_blocks = 0;
};

// Modes with transverse_fraction > transverse_threshold count as transverse; frequencies that
// agree to degenerate_tol (relative) are one frequency.
ModalResult ComputeModes(const Model& model, double transverse_threshold = 0.999,
                         double degenerate_tol = 1e-8);

}  // namespace stitchsim

#endif  // STITCHSIM_CORE_SOLVER_MODAL_H_

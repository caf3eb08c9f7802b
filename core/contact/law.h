#ifndef STITCHSIM_CORE_CONTACT_LAW_H_
#define STITCHSIM_CORE_CONTACT_LAW_H_

namespace stitchsim {

// The law of one penalty contact point, shared by rigid and fibre contact:
//   normal:   f_n = max(0, k_n <-g> - c v_n), c = 2 damping_ratio sqrt(k_n m), v_n = du.n / dt;
//   friction: elastic slip (return mapping): trial f_t* = f_t - k_t du_t; if |f_t*| > mu f_n then
//             f_t = mu f_n f_t*/|f_t*|, dissipating mu f_n (|f_t*| - mu f_n) / k_t;
//   stored:   0.5 k_n g^2 + 0.5 |f_t|^2 / k_t.
// du is the relative displacement of the two sides over the last step (dt), n the unit normal
// pointing to the side that receives +force. The damping force of a step acts over the half
// steps on either side of it, as the integrator applies it: half its work is booked with the
// displacement up to now, half at the next evaluation with the displacement that followed.
struct ContactLaw {
  double kn = 0.0;             // [N/m]
  double kt = 0.0;             // [N/m]
  double friction = 0.0;       // mu
  double damping_ratio = 0.0;  // fraction of critical
};

struct ContactPointState {
  double ft[3] = {0.0, 0.0, 0.0};  // tangential force [N]
  double fd = 0.0;                 // damping part of the normal force at the last step [N]
  double nd[3] = {0.0, 0.0, 0.0};  // its direction
  double fe = 0.0;                 // elastic normal force k_n <-g> at the last step, 0 if none [N]
};

struct ContactForce {
  double f[3] = {0.0, 0.0, 0.0};  // total force on the receiving side [N]
  double fn = 0.0;                // normal force, >= 0 [N]
  double stored = 0.0;            // [J]
  // A point that touches at this step and did not at the last: the energy uncertainty of its
  // onset [J]. The integrator does the work of a force that switches on within a step as if it
  // had acted over the step's whole approach, 0.5 f_e (-du.n), while the spring stores only
  // 0.5 f_e <-g>: 0.5 f_e max(0, -du.n - <-g>), at most 0.5 k_n (v_n dt)^2 (second order in dt,
  // like the integrator's own term), no booking error. The contacts add the same for a release.
  double onset = 0.0;
};

// Evaluates one contact point with gap < 0; mass is the point's (reduced) mass [kg]. Adds to
// *friction_energy and *viscous_energy.
ContactForce EvaluateContact(const ContactLaw& law, double gap, const double n[3],
                             const double du[3], double mass, double dt, ContactPointState* st,
                             double* friction_energy, double* viscous_energy);

}  // namespace stitchsim

#endif  // STITCHSIM_CORE_CONTACT_LAW_H_

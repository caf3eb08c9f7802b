// Verification case fig_5_16: the thesis's Figure 5.16 study (relative frequency against
// element length) for the Table 5.5 string at its tension T = 537 mN (prestrain T / (E A)),
// N = 5 .. 400 elements, modes n = 1 .. 5.
// Rows, and why each tolerance:
//  - for every (N, n) the modal frequency equals the exact lumped-chain formula: the largest
//    relative deviation over the study, tolerance 3 x the largest eigensolver round-off
//    estimate (ModalRoundOff, u / (2 sin^2(n pi / 2N)): 3.6e-12 at n = 1, N = 400; measured
//    1.4e-12);
//  - for each n, the observed order of the error against the continuous string,
//    p = log(e(N1)/e(N2)) / log(N2/N1) on the two finest chains (200, 400), against the chain
//    formula's own order over the same pair (its error is x^2/6 (1 + O(x^2)), x = n pi/(2N):
//    2 less 3e-6 .. 8e-5), two-sided; tolerance 3 x the round-off estimates of e(200) and
//    e(400) over e, carried through the logarithm (3e-6 at n = 1 .. 5e-9 at n = 5; measured
//    4e-7 .. 3e-11). Before: p >= 1.9, one-sided.
//  - the relative frequency at N = 100 for n = 5 (the thesis's "4th overtone", which it says
//    converges from about 100 elements on) against 1 - x^2/6, estimate the next term x^4/120
//    (3.2e-7) plus the modal round-off.
#include <cmath>
#include <cstdio>

#include "verification/cases/cases.h"
#include "verification/oracles/standing_wave.h"
#include "verification/support/common.h"

namespace stitchsim::cases {

std::vector<CheckRow> RunFig516() {
  const std::string name = "fig_5_16";
  const SceneSpec base = LoadDataScene("string_table_5_5.toml");
  const ChainSpec& chain = base.chains.at(0);
  const TrussMaterial& m = chain.material;
  const double L = std::abs(chain.end[0] - chain.start[0]);
  const double T = 0.537;  // [N], Table 5.5
  const double mu = m.density * m.area;
  const int kN[] = {5, 10, 20, 25, 50, 100, 200, 400};
  const int kModes = 5;
  std::vector<CheckRow> rows;
  Stopwatch w;
  double worst = 0.0, worst_estimate = 0.0;
  double err[8][kModes] = {};
  double err_estimate[8][kModes] = {};  // the modal round-off over the error e
  double rel100_n5 = 0.0;
  for (int k = 0; k < 8; ++k) {
    SceneSpec s = base;
    s.chains[0].elements = kN[k];
    s.chains[0].prestrain = T / (m.youngs_modulus * m.area);
    s.output.probes.clear();
    const std::vector<double> f = ModalTransverseFrequencies(s);
    for (int n = 1; n <= kModes && n < kN[k]; ++n) {
      const double fc = oracles::ChainFrequency(n, kN[k], L, T, mu);
      worst = std::max(worst, std::abs(f.at(n - 1) / fc - 1.0));
      const double e = ModalRoundOff(n, kN[k]);
      worst_estimate = std::max(worst_estimate, e);
      err[k][n - 1] = 1.0 - f.at(n - 1) / oracles::StringFrequency(n, L, T, mu);
      err_estimate[k][n - 1] = e / err[k][n - 1];
      if (kN[k] == 100 && n == 5) rel100_n5 = f.at(n - 1) / oracles::StringFrequency(n, L, T, mu);
    }
  }
  const double wall = w.Seconds();
  rows.push_back(MakeEstimatedRow(name, "max |f_modal/f_chain - 1|, N=5..400, n=1..5", 0.0, worst,
                                  worst_estimate, wall, 1.0));
  for (int n = 1; n <= kModes; ++n) {
    const double p = std::log(err[6][n - 1] / err[7][n - 1]) / std::log(400.0 / 200.0);
    // The chain formula's own order over the same pair: 2 less its x^2 correction.
    const double ec200 =
        1.0 - oracles::ChainFrequency(n, 200, L, T, mu) / oracles::StringFrequency(n, L, T, mu);
    const double ec400 =
        1.0 - oracles::ChainFrequency(n, 400, L, T, mu) / oracles::StringFrequency(n, L, T, mu);
    const double p_chain = std::log(ec200 / ec400) / std::log(2.0);
    char q[80];
    std::snprintf(q, sizeof q, "observed order, n=%d, N=200->400, vs the chain formula's", n);
    rows.push_back(MakeEstimatedRow(
        name, q, p_chain, p,
        (err_estimate[6][n - 1] + err_estimate[7][n - 1]) / std::log(2.0) / p_chain, 0.0));
  }
  // The series' next term, x^4/120, plus the modal round-off.
  const double x = 5.0 * M_PI / 200.0;
  rows.push_back(MakeEstimatedRow(name, "f5/f5_string at N=100 vs 1-x^2/6",
                                  1.0 - oracles::ChainDispersionLeading(5, 100), rel100_n5,
                                  std::pow(x, 4) / 120.0 + ModalRoundOff(5, 100), 0.0));
  return rows;
}

}  // namespace stitchsim::cases

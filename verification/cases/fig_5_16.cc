// Verification case fig_5_16: the thesis's Figure 5.16 study (relative frequency against
// element length) for the Table 5.5 string at its tension T = 537 mN (prestrain T / (E A)),
// N = 5 .. 400 elements, modes n = 1 .. 5.
// Rows, and why each tolerance:
//  - for every (N, n) the modal frequency equals the exact lumped-chain formula: the largest
//    relative deviation over the study must be <= 1e-9 (round-off only, see table_5_6);
//  - for each n, the observed order of the error against the continuous string,
//    p = log(e(N1)/e(N2)) / log(N2/N1) on the two finest chains (200, 400), must be >= 1.9
//    (the lumped chain's error is x^2/6 (1 + O(x^2)), x = n pi/(2N): order 2, and at N >= 200
//    the O(x^2) correction changes p by < 1e-3).
//  - the relative frequency at N = 100 for n = 5 (the thesis's "4th overtone", which it says
//    converges from about 100 elements on) against 1 - x^2/6, tol 1e-3 (next term x^2/20).
#include <cmath>
#include <cstdio>

#include "verification/cases/cases.h"
#include "verification/cases/common.h"
#include "verification/oracles/standing_wave.h"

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
  double worst = 0.0;
  double err[8][kModes] = {};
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
      err[k][n - 1] = 1.0 - f.at(n - 1) / oracles::StringFrequency(n, L, T, mu);
      if (kN[k] == 100 && n == 5) rel100_n5 = f.at(n - 1) / oracles::StringFrequency(n, L, T, mu);
    }
  }
  const double wall = w.Seconds();
  rows.push_back(
      MakeRow(name, "max |f_modal/f_chain - 1|, N=5..400, n=1..5", 0.0, worst, 1e-9, wall, 1.0));
  for (int n = 1; n <= kModes; ++n) {
    const double p = std::log(err[6][n - 1] / err[7][n - 1]) / std::log(400.0 / 200.0);
    char q[64];
    std::snprintf(q, sizeof q, "observed order, n=%d, N=200->400", n);
    rows.push_back(
        MakeAtLeastRow(name, q, 1.9, p, 0.0, RowKind::kBound, "one-sided; lumped chain: order 2"));
  }
  rows.push_back(MakeRow(name, "f5/f5_string at N=100 vs 1-x^2/6",
                         1.0 - oracles::ChainDispersionLeading(5, 100), rel100_n5,
                         1e-3 * oracles::ChainDispersionLeading(5, 100), 0.0));
  return rows;
}

}  // namespace stitchsim::cases

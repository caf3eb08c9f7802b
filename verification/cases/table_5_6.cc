// Verification case table_5_6: the thesis's Table 5.6 (Section 5.4), n = 4 transverse frequency
// of the Table 5.5 string (L = 100 mm, E = 73 GPa, rho = 1153 kg/m^3, A = 0.785 mm^2) with 100
// truss elements, fixed ends, strains 1e-7 .. 1e-3.
//
// Our scene: the string lies between supports 100 mm apart with prestrain eps, so T = E A eps,
// mass per length rho A, and the oracles take exactly these inputs.
// Rows per strain, and why each tolerance:
//  1. modal f4 against the exact lumped-chain formula (N c/(pi L)) sin(n pi/(2N)): the two are
//     the same discrete system, so only round-off separates them; the transverse block is
//     solved alone (see ComputeModes) and the strain comes from displacement differences, so
//     1e-9 relative holds even at eps = 1e-7 (round-off alone is ~1e-12).
//  2. the dispersion error 1 - f_modal / f_string (%) against its leading term x^2/6,
//     x = n pi/(2N): the next term of the series, x^4/120, is x^2/20 = 2e-4 of it; tol 1e-3.
//  3. the thesis's "theoretical" column: it equals n/(2 L0 (1 + eps)) sqrt(E eps / rho), the
//     string formula on the stretched length of an L0 = 100 mm string; tolerance = half a unit
//     of the last printed digit.
//  4. the thesis's "simulated" (ABAQUS) column: it equals the lumped-chain formula on the
//     stretched length with T / (rho A) = E ln(1 + eps) / rho, i.e. ABAQUS's logarithmic strain
//     in the truss; tolerance = half a unit of the last printed digit. The log strain lowers f
//     by about eps/4: 0.025 % at eps = 1e-3, which with the 0.066 % dispersion is the 0.09 % the
//     thesis shows. Our truss uses engineering strain (N = E A eps), so our error against our
//     own string oracle is the 0.066 % dispersion at every strain.
//  5. the time-domain frequency (explicit run started in the exact discrete mode shape, probe
//     near the antinode, least-squares sinusoid fit seeded by a GSL FFT) against the modal one:
//     central differences lengthen the period by (omega dt)^2/24 < 1e-6 here, the fit over 6
//     periods resolves ~1e-7, the 1e-9 m amplitude changes the tension by < 1e-8; tol 2e-5.
#include <cmath>
#include <cstdio>

#include "verification/cases/cases.h"
#include "verification/cases/common.h"
#include "verification/oracles/standing_wave.h"

namespace stitchsim::cases {

namespace {

struct ThesisRow {
  double strain;
  double theoretical;       // [Hz] as printed
  double theoretical_unit;  // last printed digit [Hz]
  double simulated;         // [Hz] as printed
  double simulated_unit;
};

constexpr ThesisRow kTable56[] = {
    {1e-7, 50.32, 0.01, 50.29, 0.01},   {1e-6, 159.14, 0.01, 159.03, 0.01},
    {1e-5, 503.24, 0.01, 502.90, 0.01}, {1e-4, 1591.23, 0.01, 1590.1, 0.1},
    {1e-3, 5027.39, 0.01, 5022.8, 0.1},
};

}  // namespace

std::vector<CheckRow> RunTable56() {
  const std::string name = "table_5_6";
  const int n = 4;
  const SceneSpec base = LoadDataScene("string_table_5_5.toml");
  const ChainSpec& chain = base.chains.at(0);
  const double L = std::abs(chain.end[0] - chain.start[0]);
  const TrussMaterial& m = chain.material;
  const int N = chain.elements;
  std::vector<CheckRow> rows;
  for (const ThesisRow& t : kTable56) {
    char tag[32];
    std::snprintf(tag, sizeof tag, " eps=%.0e", t.strain);
    SceneSpec s = base;
    s.chains[0].prestrain = t.strain;
    const double T = m.youngs_modulus * m.area * t.strain;
    const double mu = m.density * m.area;

    Stopwatch w;
    const double f_modal = ModalTransverseFrequencies(s).at(n - 1);
    const double wall_modal = w.Seconds();
    const double f_chain = oracles::ChainFrequency(n, N, L, T, mu);
    const double f_string = oracles::StringFrequency(n, L, T, mu);
    rows.push_back(MakeRow(name, std::string("f4 modal vs lumped chain [Hz]") + tag, f_chain,
                           f_modal, 1e-9, wall_modal));
    rows.push_back(MakeRow(name, std::string("f4 dispersion vs (n pi/2N)^2/6 [%]") + tag,
                           100.0 * oracles::ChainDispersionLeading(n, N),
                           100.0 * (1.0 - f_modal / f_string), 1e-3, 0.0));

    const double L_stretched = L * (1.0 + t.strain);  // the thesis's 100 mm was unstretched
    const double f_thesis_theory = oracles::StringFrequency(n, L_stretched, T, mu);
    rows.push_back(MakeRow(name, std::string("thesis theoretical f4 [Hz]") + tag, t.theoretical,
                           f_thesis_theory, 0.5 * t.theoretical_unit / t.theoretical, 0.0));
    const double T_log = m.youngs_modulus * m.area * std::log1p(t.strain);
    const double f_thesis_sim = oracles::ChainFrequency(n, N, L_stretched, T_log, mu);
    rows.push_back(MakeRow(name, std::string("thesis simulated f4, log strain [Hz]") + tag,
                           t.simulated, f_thesis_sim, 0.5 * t.simulated_unit / t.simulated, 0.0));

    // Time domain: 6 periods, 64 samples a period, started in the exact mode-4 shape.
    w.Restart();
    const FrequencyEstimate est = ExplicitModeFrequency(s, n, f_chain);
    rows.push_back(MakeRow(name, std::string("f4 time-domain vs modal [Hz]") + tag, f_modal,
                           est.fit, 2e-5, w.Seconds()));
  }
  return rows;
}

}  // namespace stitchsim::cases

// Verification case table_5_6: the thesis's Table 5.6 (Section 5.4), n = 4 transverse frequency
// of the Table 5.5 string (L = 100 mm, E = 73 GPa, rho = 1153 kg/m^3, A = 0.785 mm^2) with 100
// truss elements, fixed ends, strains 1e-7 .. 1e-3.
//
// Our scene: the string lies between supports 100 mm apart with prestrain eps, so T = E A eps,
// mass per length rho A, and the oracles take exactly these inputs.
// Rows per strain, and why each tolerance:
//  1. modal f4 against the exact lumped-chain formula (N c/(pi L)) sin(n pi/(2N)): the two are
//     the same discrete system, so only round-off separates them; the transverse block is
//     solved alone (see ComputeModes) and the prestrain is stored, not recomputed from lengths,
//     so the eigensolver's round-off is what is left: u lambda_max / lambda_4 in lambda_4, half
//     that in f4 (ModalRoundOff: 1.4e-14); tolerance 3 x that (measured 7e-16 .. 1.9e-14).
//  2. the dispersion error 1 - f_modal / f_string (%) against its leading term x^2/6,
//     x = n pi/(2N): estimate the next term of the series, x^4/120, i.e. x^2/20 = 1.2e-4 of it,
//     plus the modal round-off (row 1) over x^2/6.
//  3. the thesis's "theoretical" column: it equals n/(2 L0 (1 + eps)) sqrt(E eps / rho), the
//     string formula on the stretched length of an L0 = 100 mm string; estimate and tolerance =
//     half a unit of the last printed digit (the printing's rounding, a strict bound).
//  4. the thesis's "simulated" (ABAQUS) column: it equals the lumped-chain formula on the
//     stretched length with T / (rho A) = E ln(1 + eps) / rho, i.e. ABAQUS's logarithmic strain
//     in the truss; tolerance = half a unit of the last printed digit. The log strain lowers f
//     by about eps/4: 0.025 % at eps = 1e-3, which with the 0.066 % dispersion is the 0.09 % the
//     thesis shows. Our truss uses engineering strain (N = E A eps), so our error against our
//     own string oracle is the 0.066 % dispersion at every strain. Estimate and tolerance as 3.
//  5. the time-domain frequency (explicit run started in the exact discrete mode shape with
//     amplitude a = 1e-8 L, probe near the antinode, 6 periods sampled 64 times a period,
//     least-squares sinusoid fit) against the modal one with the two effects the explicit run
//     adds, both derived: central differences raise the frequency of a linear mode to
//     asin(pi f dt) / (pi dt), i.e. by (omega dt)^2 / 24 (5.3e-7 at eps = 1e-3); the amplitude
//     stretches the string (Kirchhoff-Carrier, a Duffing term) and raises f by 3/32 (a k)^2 /
//     eps (1.5e-8 at eps = 1e-7). Tolerance 3 x the estimate of what that leaves out: the fit's
//     resolution from its own residual (FitRelativeError: the residual is deterministic, the
//     Duffing third harmonic, so no 1/sqrt(N) averaging), the next central-difference term
//     3/640 (omega dt)^4, the chain's slopes instead of k in the amplitude term ((k h)^2 / 12
//     of it), its square, and the clock (a sum of n increments: n u). Measured 2.7e-13 ..
//     4.7e-11 against tolerances 6.2e-12 .. 7.5e-10 (the estimates 2.1e-12 .. 2.5e-10); a
//     factor 1 + 1e-8 on the explicit position update fails all five (4.8e-9 .. 5.0e-9).
#include <cfloat>
#include <cmath>
#include <cstdio>

#include "verification/cases/cases.h"
#include "verification/oracles/standing_wave.h"
#include "verification/support/common.h"

namespace stitchsim::cases {

namespace {

constexpr double kPeriods = 6.0;     // time-domain run [periods of f4]
constexpr double kAmplitude = 1e-8;  // its start amplitude / L (ExplicitModeFrequency)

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
    rows.push_back(MakeEstimatedRow(name, std::string("f4 modal vs lumped chain [Hz]") + tag,
                                    f_chain, f_modal, ModalRoundOff(n, N), wall_modal));
    // The series' next term x^4/120 is x^2/20 of the leading one, plus the eigensolver's
    // round-off carried to the dispersion (1 - f / f_string ~ x^2/6).
    const double x = n * M_PI / (2.0 * N);
    rows.push_back(MakeEstimatedRow(name, std::string("f4 dispersion vs (n pi/2N)^2/6 [%]") + tag,
                                    100.0 * oracles::ChainDispersionLeading(n, N),
                                    100.0 * (1.0 - f_modal / f_string),
                                    x * x / 20.0 + ModalRoundOff(n, N) / (x * x / 6.0), 0.0));

    const double L_stretched = L * (1.0 + t.strain);  // the thesis's 100 mm was unstretched
    const double f_thesis_theory = oracles::StringFrequency(n, L_stretched, T, mu);
    rows.push_back(MakePrintedValueRow(name, std::string("thesis theoretical f4 [Hz]") + tag,
                                       t.theoretical, f_thesis_theory, t.theoretical_unit, 0.0));
    const double T_log = m.youngs_modulus * m.area * std::log1p(t.strain);
    const double f_thesis_sim = oracles::ChainFrequency(n, N, L_stretched, T_log, mu);
    rows.push_back(MakePrintedValueRow(name,
                                       std::string("thesis simulated f4, log strain [Hz]") + tag,
                                       t.simulated, f_thesis_sim, t.simulated_unit, 0.0));

    // Time domain: 6 periods, 64 samples a period, started in the exact mode-4 shape.
    w.Restart();
    double dt = 0.0;
    const FrequencyEstimate est = ExplicitModeFrequency(s, n, f_chain, kPeriods, &dt);
    const double wdt = 2.0 * M_PI * f_modal * dt;
    const double k = n * M_PI / L, a = kAmplitude * L, h = L / N;
    // Central differences on a linear mode: sin(Omega dt / 2) = omega dt / 2; the amplitude
    // stretches the string (Kirchhoff-Carrier: T = T0 + E A <w_x^2> / 2, a Duffing term), which
    // raises f by 3/32 (a k)^2 / eps.
    const double amp = 3.0 / 32.0 * (a * k) * (a * k) / t.strain;
    const double f_expected = std::asin(M_PI * f_modal * dt) / (M_PI * dt) * (1.0 + amp);
    // What the expected value leaves out: the fit's resolution, the next term of the central
    // difference series (3/640 (omega dt)^4), the chain's slopes (2/h) sin(k h / 2) instead of k
    // (a change of the amplitude term by (k h)^2 / 12), its own next order (amp^2), and the
    // run's clock, a sum of n increments whose rounding accumulates to at most n u.
    const double e_fit = FitRelativeError(est);
    const double e_series = 3.0 / 640.0 * wdt * wdt * wdt * wdt;
    const double e_chain = amp * (k * h) * (k * h) / 12.0;
    const double e_clock = kPeriods / (f_modal * dt) * 0.5 * DBL_EPSILON;
    const double estimate = e_fit + e_series + e_chain + amp * amp + e_clock;
    std::fprintf(stderr,
                 "  eps %.0e: dt %.4g s, omega dt %.3g, f_fit %.12g Hz, modal %.12g, expected "
                 "%.12g (amplitude term %.3g); estimates: fit %.2g (sigma/a %.2g), series %.2g, "
                 "chain %.2g, clock %.2g\n",
                 t.strain, dt, wdt, est.fit, f_modal, f_expected, amp, e_fit,
                 est.rms_residual / est.amplitude, e_series, e_chain, e_clock);
    rows.push_back(MakeEstimatedRow(
        name, std::string("f4 time-domain vs modal + central differences + amplitude [Hz]") + tag,
        f_expected, est.fit, estimate, w.Seconds()));
  }
  return rows;
}

}  // namespace stitchsim::cases
